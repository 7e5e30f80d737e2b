/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: normative gait curves and deviation scores (report layer).
 *
 * A normative file is a CSV in the layout of data/normative/schwartz2008.csv
 * (docs/report.md §1): one row per point, columns source, speed_class (or
 * centre), variable (Plug-in Gait name: HipAngles, KneeMoment, ...), axis
 * (X, Y, Z), gait_cycle_pct (0, 2, ..., 100), mean, sd. gd_normative_band()
 * maps a band to gaitdyn's conventions (docs/conventions.md):
 *   hip_flexion (thigh from the vertical) = HipAngles X − PelvisAngles X
 *   knee_flexion = KneeAngles X, ankle_plantarflexion = −AnkleAngles X
 *   hip/knee_flexion_moment = −Hip/KneeMoment X (N·m/kg, internal, flexor +)
 *   ankle_plantarflexion_moment = +AnkleMoment X
 *   hip_power, knee_power_3seg, ankle_power = Hip/Knee/AnklePower Z (W/kg) */
#ifndef GAITDYN_NORMATIVE_H
#define GAITDYN_NORMATIVE_H

#include <stddef.h>

#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GD_NORM_POINTS 51 /* 0, 2, ..., 100 % of the gait cycle */

typedef struct gdNormative gdNormative;

/* Read a normative CSV. GD_ERR_IO when it cannot be opened, GD_ERR_FORMAT
 * naming file:line for a missing column, a bad number or a point off the
 * 2 % grid, GD_ERR_NODATA when a series lacks points. */
GD_API gdStatus gd_normative_read(const char* path, gdNormative** out, char* err, size_t err_sz);
GD_API void gd_normative_free(gdNormative* n);

/* The file's source column ("Schwartz2008") and its path. */
GD_API const char* gd_normative_source(const gdNormative* n);
GD_API const char* gd_normative_path(const gdNormative* n);

/* The default normative file: $GAITDYN_NORMATIVE when set, else the
 * installed data/normative/schwartz2008.csv, else the source tree's; NULL
 * when none can be read. */
GD_API const char* gd_normative_default_path(void);

/* Speed class for a dimensionless speed v/sqrt(g·leg length): the class of
 * the file whose mean dimensionless speed (Schwartz et al. 2008: VerySlow
 * 0.172, Slow 0.290, Free 0.429, Fast 0.560, VeryFast 0.694) is nearest;
 * "Free" (or the file's first class) when the speed is NaN or the file's
 * classes have other names. */
GD_API const char* gd_normative_class(const gdNormative* n, double dimensionless_speed);

/* Band of quantity stem (cycle.csv's name without side and unit, e.g.
 * "knee_flexion_moment") with unit suffix unit ("deg", "Nm_per_kg",
 * "W_per_kg") in class cls, in gaitdyn's conventions: 1 and mean/sd filled
 * (51 points), 0 when the file has no such series. */
GD_API int gd_normative_band(const gdNormative* n, const char* cls, const char* stem, const char* unit,
                             double mean[GD_NORM_POINTS], double sd[GD_NORM_POINTS]);

/* Gait Variable Score (Baker et al. 2009): RMS difference between a curve
 * at 1 % steps (101 points, 0..100 %) taken at 0, 2, ..., 100 % and the
 * normative mean; NaN when a point is not finite. */
GD_API double gd_normative_gvs(const double curve101[101], const double norm_mean[GD_NORM_POINTS]);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_NORMATIVE_H */
