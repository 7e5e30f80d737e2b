/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the table formats by file name, and every table module at once.
 *
 * One header per module (src/io/): unit.h (units from column-name
 * suffixes), table.h (gdTable, the writers' options), atomic.h (atomic
 * output files), csv.h (CSV), opensim.h (.mot/.sto), trc.h (.trc); C3D is
 * c3d.h. This header includes them all and adds reading and writing any of
 * the formats by its file name (src/io/io.c). */
#ifndef GAITDYN_IO_H
#define GAITDYN_IO_H

#include <stddef.h>

#include "gaitdyn/core/types.h"
#include "gaitdyn/io/atomic.h"
#include "gaitdyn/io/csv.h"
#include "gaitdyn/io/opensim.h"
#include "gaitdyn/io/table.h"
#include "gaitdyn/io/trc.h"
#include "gaitdyn/io/unit.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum gdFormat {
  GD_FORMAT_AUTO = 0, /* from the file name extension */
  GD_FORMAT_CSV,      /* .csv, .tsv, .txt */
  GD_FORMAT_MOT,      /* .mot, .sto (OpenSim Storage) */
  GD_FORMAT_TRC,      /* .trc */
  GD_FORMAT_C3D,      /* .c3d (read by the C3D module) */
  GD_NFORMAT
} gdFormat;

/* Format from a path's extension (case-insensitive); GD_FORMAT_AUTO when
 * unknown. */
GD_API gdFormat gd_io_format_from_path(const char* path);

/* Format from a name ("csv", "mot", "sto", "trc", "c3d"); GD_FORMAT_AUTO when unknown. */
GD_API gdFormat gd_io_format_from_name(const char* name);

/* Short name of a format ("csv", "mot", "trc", "c3d"; "auto"). */
GD_API const char* gd_io_format_name(gdFormat f);

/* Read any table format (fmt AUTO: from the extension; csv_opts used for
 * CSV, NULL = defaults). C3D gives the marker trajectories
 * (gd_c3d_points_table with markers_only = 1: frame, time_s, M_x_<u>...).
 * GD_ERR_UNSUPPORTED for an unknown extension. */
GD_API gdStatus gd_io_read(const char* path, gdFormat fmt, const gdCsvOptions* csv_opts,
                           gdTable** out, char* err, size_t err_sz);

/* Write a table in a format (AUTO: from the extension) atomically. */
GD_API gdStatus gd_io_write(const gdTable* t, const char* path, gdFormat fmt,
                            const gdWriteOptions* opts, char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_IO_H */
