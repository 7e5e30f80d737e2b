/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: OpenSim .mot/.sto tables: "Storage" version 1
 * (nRows/nColumns/inDegrees), TimeSeriesTable versions 2-3
 * (DataType/OpenSimVersion) and old SIMM headers (datacolumns/datarows/
 * range); writes version 1. src/io/opensim.c. */
#ifndef GAITDYN_OPENSIM_H
#define GAITDYN_OPENSIM_H

#include <stddef.h>

#include "gaitdyn/core/types.h"
#include "gaitdyn/io/table.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Read an OpenSim .mot/.sto file: version 1 ("Storage": name, version=1,
 * nRows=, nColumns=, inDegrees=, endheader), versions 2-3 (key=value lines,
 * DataType=double, OpenSimVersion=, endheader) and SIMM headers (name line,
 * datacolumns N, datarows N, range a b, endheader). Values are split on any
 * whitespace; CRLF accepted. The first label must be "time" (its unit is set
 * to seconds); every key=value / "key value" header line becomes metadata
 * (also "name" for the first line). Columns are NOT converted: with
 * inDegrees=yes the rotational coordinates are in degrees and translations
 * in metres, as in the file; the caller decides (gd_opensim_in_degrees).
 * nRows/datarows disagreeing with the data is a warning in t->warning.
 * Errors (file:line[:column]): GD_ERR_IO, GD_ERR_NODATA, GD_ERR_FORMAT (no
 * endheader, row length mismatch, not a number, first label not time),
 * GD_ERR_UNSUPPORTED (DataType other than double, Vec3, UnitVec3,
 * Quaternion, Vec6, SpatialVec), GD_ERR_NOMEM. Vector types (OpenSense
 * orientation files, marker .sto files) have cells "a,b,c" or "~[a,b,c]" and
 * become one column per component: label_x/_y/_z (Vec3, UnitVec3),
 * label_w/_x/_y/_z (Quaternion, scalar first), label_1.._6 (Vec6, SpatialVec). */
GD_API gdStatus gd_opensim_read(const char* path, gdTable** out, char* err, size_t err_sz);

/* Parse .mot/.sto from memory (name used in messages). */
GD_API gdStatus gd_opensim_read_mem(const char* data, size_t size, const char* name,
                                    gdTable** out, char* err, size_t err_sz);

/* 1 when the table's metadata says inDegrees=yes, 0 when no or absent. */
GD_API int gd_opensim_in_degrees(const gdTable* t);

/* Write a .mot/.sto "Storage" version 1 file atomically: name line,
 * version=1, nRows, nColumns, inDegrees, endheader, tab-separated labels and
 * values (opts->precision digits, '.' decimal separator). The time column
 * (found by gd_table_find_any {"time", "time_s"}) is written first as
 * "time"; GD_ERR_FORMAT if there is none. Other names are written unchanged. */
GD_API gdStatus gd_opensim_write(const gdTable* t, const char* path, const gdWriteOptions* opts,
                                 char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_OPENSIM_H */
