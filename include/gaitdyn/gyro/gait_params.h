/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the stride parameters of a gyroscope analysis, by number, and
 * their per-side statistics over the walking strides (gyro layer). What
 * `gaitdyn gyro` prints and what every gyroscope summary.json holds
 * (docs/results.md). */
#ifndef GAITDYN_GAIT_PARAMS_H
#define GAITDYN_GAIT_PARAMS_H

#include <stddef.h>

#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/spatial.h"
#include "gaitdyn/gyro/temporal.h"

#ifdef __cplusplus
extern "C" {
#endif

/* parameters 0 .. GD_GAIT_NPARAM − 1: stride_time_s, stance_s, swing_s, stance_pct, swing_pct,
 * cadence_steps_min, step_time_s, double_support_s, double_support_pct (gdTemporal),
 * stride_length_m, velocity_m_s (gdSpatial) */
#define GD_GAIT_NPARAM 11

/* Name of parameter p with its unit ("stride_time_s", ...); NULL when p is out of range. */
GD_API const char* gd_gait_param_name(int p);

/* Parameter p of stride j of r (sp[j] for the spatial ones; sp NULL or p out of range: NaN). */
GD_API double gd_gait_param_value(const gdGaitResult* r, const gdSpatial* sp, size_t j, int p);

/* Mean, SD and CV (gd_temporal_stat) of parameter p over the strides of `side` that are neither
 * turns nor terminal (GD_STRIDE_TURN, GD_STRIDE_TERMINAL). Errors: GD_ERR_ARG, GD_ERR_NOMEM. */
GD_API gdStatus gd_gait_param_stat(gdStat* out, const gdGaitResult* r, const gdSpatial* sp, int p, int side);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_GAIT_PARAMS_H */
