/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the JSON summary of a gyroscope analysis (analysis layer).
 *
 * `gaitdyn gyro --json` writes it as it is; a gyroscope recording's
 * summary.json of `gaitdyn analyze` holds the same keys beside the job's own
 * (docs/results.md): rate_hz, resampled, duration_s, still_s, sensors (per
 * sensor: axis in the sensor frame, axis_method, hinge_rms_rad_s or
 * explained_variance, sign_method, bias_rad_s, bias_method), events (counts
 * per side and type, the event sensor), strides, bouts, turn_strides,
 * terminal_strides, stride_length_note (when given) and parameters (per
 * stride parameter of gait_params.h and side: mean, sd, cv_pct, n over the
 * strides that are neither turns nor terminal; asymmetry_pct). */
#ifndef GAITDYN_GAIT_SUMMARY_H
#define GAITDYN_GAIT_SUMMARY_H

#include <stddef.h>

#include "gaitdyn/core/types.h"
#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/spatial.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Write the summary of r (sp nullable: no stride lengths) to path, atomically (nothing is left
 * at path on error), with "input" (and "input_note" when non-empty) first. resampled: 1 when the
 * recording was resampled to even times. Errors: GD_ERR_ARG, GD_ERR_NOMEM, GD_ERR_IO (err says
 * which file). */
GD_API gdStatus gd_gait_summary_write(const char* path, const char* input, const char* input_note,
                                      const gdGaitResult* r, const gdSpatial* sp, const char* stride_length_note,
                                      int resampled, char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_GAIT_SUMMARY_H */
