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

#endif /* GAITDYN_IMU_INTERNAL_H */
