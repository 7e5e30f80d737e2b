/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: ground reaction forces from a file, both feet at once (the
 * reading path behind `--grf FILE`). The format comes from the extension:
 *
 *   .xml       OpenSim ExternalLoads (which body, which columns, which frame)
 *              and the *_grf.mot it names (grf_opensim.h)
 *   .mot .sto  OpenSim forces without the XML: the conventional column
 *              names, the foot from the prefix (grf_opensim.h)
 *   .csv .tsv .txt
 *              named columns: time_s, <side>_grf_{x,y,z}_N,
 *              <side>_cop_{x,y,z}_m (mm and cm accepted and converted),
 *              optional <side>_free_moment_Nm (about the vertical through the
 *              COP); side is right or left; an optional "# up_axis: y"
 *              metadata line names the lab vertical
 *
 * Every source becomes one gdGrf per foot (grf.h): lab frame of the file,
 * force of the ground on the foot, centre of pressure on the ground plane,
 * free moment about the vertical. Several force sets applied to one foot
 * (two plates under the same foot, OpenSim ExternalForces on one body) are
 * added into one wrench; torques about horizontal axes (an OpenSim torque
 * column with x and z components) are folded into the centre of pressure,
 * so the moment of the wrench about every point is kept exactly (docs/grf.md).
 *
 * A foot is loaded at a sample when its vertical force exceeds
 * threshold_N; elsewhere its force is 0, its COP NaN and its free moment 0.
 * The samples must be uniformly spaced (within a quarter of a sample: .mot
 * files round their times) and the time must increase strictly.
 *
 * Errors name the file, the line and the column or XML element:
 * GD_ERR_IO, GD_ERR_FORMAT (bad XML, missing column, time going back or not
 * uniform, unknown foot), GD_ERR_NONFINITE (NaN force, or NaN COP/torque
 * where the foot is loaded), GD_ERR_UNSUPPORTED (an unknown extension, a
 * force expressed in a body frame), GD_ERR_UNITS, GD_ERR_NODATA (no force of
 * either foot), GD_ERR_NOMEM. On error both feet are left empty. */
#ifndef GAITDYN_GRF_READ_H
#define GAITDYN_GRF_READ_H

#include "gaitdyn/core/types.h"
#include "gaitdyn/io/grf.h"
#include "gaitdyn/io/io.h"

#ifdef __cplusplus
extern "C" {
#endif

/* index of each foot in the feet[2] arrays below (= gdGrf.side) */
enum { GD_GRF_RIGHT = 0, GD_GRF_LEFT = 1 };

typedef struct gdGrfOptions {
  double threshold_N; /* a foot is loaded where its vertical force exceeds this, N (>= 0) */
  int up_axis;        /* lab vertical 0 x, 1 y, 2 z; -1: the format's (OpenSim: y; CSV: its
                         "up_axis" metadata, else the axis that carries most of the force) */
} gdGrfOptions;

/* {20 N, -1} */
GD_API extern const gdGrfOptions gd_grf_default_options;

/* Read the ground reaction forces of a file (format by extension, above)
 * into feet[GD_GRF_RIGHT] and feet[GD_GRF_LEFT] (opts NULL: defaults). A foot
 * the file has no force for is returned empty (n 0, side -1); at least one
 * foot must be present. Free each foot with gd_grf_free. */
GD_API gdStatus gd_grf_read(const char* path, const gdGrfOptions* opts, gdGrf feet[2], char* err,
                            size_t err_sz);

/* The CSV layout above from a table already read (t->source names it in
 * messages). */
GD_API gdStatus gd_grf_from_csv_table(const gdTable* t, const gdGrfOptions* opts, gdGrf feet[2],
                                      char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_GRF_READ_H */
