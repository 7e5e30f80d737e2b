/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn internals of the gyroscope pre-processing (never installed). */
#ifndef GAITDYN_IMU_INTERNAL_H
#define GAITDYN_IMU_INTERNAL_H

#include <stddef.h>

#include "gaitdyn/gyro/imu.h"

/* gd_imu_bias_stationary that also tells, from the same pass over the data,
 * whether all 3n samples are finite (*finite = 1) or any is NaN/Inf (0);
 * finite may be NULL. When *finite is 0 the bias is meaningless. A pipeline
 * thereby reads each long recording once for both. */
gdStatus gdi_imu_bias_stationary(double bias[3], size_t* n_still, int* finite, const double* xyz,
                                 size_t n, double rate_hz, const gdImuSettings* s);

/* The two steps of the still-window bias, for a caller that has the samples
 * one window at a time (gait_stream.c): a window xyz[3w] is still (1) or not
 * (0), its per-axis mean in mean[3] (fin as gdi_imu_bias_stationary's
 * accumulator); then, with mark[nw] the windows' flags and means[3·nstill]
 * the still windows' means in order, the median test (mark updated) and the
 * bias. GD_ERR_NODATA: no still window kept; GD_ERR_NOMEM. */
int gdi_imu_window_still(double mean[3], double* fin, const double* xyz, size_t w, const gdImuSettings* s);
gdStatus gdi_imu_still_finish(unsigned char* mark, size_t nw, const double* means, size_t nstill, double bias[3],
                              const gdImuSettings* s);

/* gd_imu_rate_from_time from the intervals d[m] (m >= 1, reordered): 1 / their median, NaN when not > 0 */
double gdi_imu_rate_from_steps(double* d, size_t m);

#endif /* GAITDYN_IMU_INTERNAL_H */
