/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: OpenSim .trc marker trajectories (PathFileType 4), mm or m.
 * src/io/trc.c. */
#ifndef GAITDYN_TRC_H
#define GAITDYN_TRC_H

#include <stddef.h>

#include "gaitdyn/core/types.h"
#include "gaitdyn/io/table.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Read an OpenSim .trc marker file (PathFileType 4): the 8 keys of lines
 * 2-3 become metadata (DataRate, Units, ...), markers come from line 4 and
 * the X1/Y1/Z1 labels from line 5. The table has "frame", "time_s" and, per
 * marker M, columns "M_x_<u>", "M_y_<u>", "M_z_<u>" with u the file's Units
 * (mm or m). Empty cells (marker gaps) read as NaN. Errors as for
 * gd_opensim_read; GD_ERR_UNITS for Units other than mm, cm or m. */
GD_API gdStatus gd_trc_read(const char* path, gdTable** out, char* err, size_t err_sz);

/* Parse .trc from memory (name used in messages). */
GD_API gdStatus gd_trc_read_mem(const char* data, size_t size, const char* name, gdTable** out,
                                char* err, size_t err_sz);

/* Write a .trc file atomically from a table with a time column (time_s or
 * time) and marker triples "M_x_<u>", "M_y_<u>", "M_z_<u>" (u mm or m, the
 * same for all markers; an optional "frame" column is used for Frame#,
 * otherwise frames count from 1). DataRate comes from the "DataRate"
 * metadata, else from the median time step (GD_ERR_NODATA when neither
 * exists, e.g. a single sample). GD_ERR_FORMAT when the columns do not form
 * triples, GD_ERR_UNITS for mixed units. */
GD_API gdStatus gd_trc_write(const gdTable* t, const char* path, const gdWriteOptions* opts,
                             char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_TRC_H */
