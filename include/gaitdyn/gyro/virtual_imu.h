/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: virtual gyroscopes — three-axis angular rate of a body-mounted
 * sensor made from a segment's sagittal angle (marker data or simulation),
 * with out-of-plane motion, an arbitrary sensor orientation, white noise,
 * constant bias and bias drift. Used to test axis detection and event
 * detection against force-plate truth (docs/gyro.md).
 *
 * Segment frame: z = medio-lateral flexion axis (positive rotation = distal
 * end forward), y = long axis (up), x = antero-posterior. The sensor reads
 * ω_s = R·ω_seg + b(t) + n, R = sensor-from-segment rotation. */
#ifndef GAITDYN_VIRTUAL_IMU_H
#define GAITDYN_VIRTUAL_IMU_H

#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Settings of the virtual sensor. Rates rad/s, angles rad. */
typedef struct gdVirtualImuSettings {
  double rotvec[3];     /* sensor-from-segment rotation as a rotation vector (axis·angle), rad */
  double noise_sd;      /* white noise SD per axis, rad/s (0.7 deg/s = 0.0122) */
  double bias[3];       /* constant bias per sensor axis, rad/s */
  double bias_walk;     /* bias random walk, rad/s/sqrt(s) (0 = none) */
  double abduction_amp; /* amplitude of the ab/adduction angle about x, rad (5 deg) */
  double axial_amp;     /* amplitude of the axial rotation angle about y, rad (8 deg) */
  double stride_hz;     /* stride frequency of the out-of-plane motion, Hz (0.9) */
  unsigned long seed;   /* random seed (deterministic output) */
} gdVirtualImuSettings;

GD_API extern const gdVirtualImuSettings gd_virtual_imu_default_settings;

/* Sagittal angle of a segment from its proximal (px, py) and distal (dx, dy)
 * marker coordinates (x forward, y up): θ = atan2(dx − px, py − dy), the
 * distal end's forward angle from the downward vertical, unwrapped. n
 * samples; NaN where a marker is NaN. */
GD_API void gd_virtual_imu_segment_angle(double* theta, const double* px, const double* py,
                                         const double* dx, const double* dy, size_t n);

/* Rotation matrix R[9] (row-major) of a rotation vector. */
GD_API void gd_virtual_imu_rotation(double R[9], const double rotvec[3]);

/* Make xyz[3n] (rad/s, sensor frame) of a single segment whose sagittal
 * angle is theta[n] (rad, distal end forward from the downward vertical,
 * uniform at rate_hz). The segment orientation is
 * R = Rz(θ)·Rx(abduction(t))·Ry(axial(t)) (world x forward, y up, z right;
 * out-of-plane angles sinusoids at stride_hz), the body rate is
 * vee(Rᵀ Ṙ) from central differences of the rotations (log map), then
 * turned into the sensor frame, plus bias, drift and noise. s may be NULL
 * (defaults). No allocation. GD_ERR_NONFINITE if theta holds NaN. */
GD_API gdStatus gd_virtual_imu_make(double* xyz, const double* theta, size_t n, double rate_hz,
                                    const gdVirtualImuSettings* s);

/* Make a thigh and a shank sensor of one leg joined by a knee hinge: thigh
 * R_t = Rz(θt)·Rx(abd)·Ry(axial) (out-of-plane motion from st_thigh), shank
 * R_s = R_t·Rz(θs − θt) (hinge about the thigh's z axis), so both sensors
 * see the same flexion axis as the hinge constraint assumes. theta_t,
 * theta_s: sagittal angles, rad, distal end forward (gd_virtual_imu_segment_angle).
 * Sensor orientation, noise and bias from each segment's settings. */
GD_API gdStatus gd_virtual_imu_make_leg(double* thigh_xyz, double* shank_xyz,
                                        const double* theta_t, const double* theta_s, size_t n,
                                        double rate_hz, const gdVirtualImuSettings* st_thigh,
                                        const gdVirtualImuSettings* st_shank);

/* The sensor-frame flexion axis of a segment: R_sensor·(0,0,1). */
GD_API void gd_virtual_imu_axis(double axis[3], const gdVirtualImuSettings* s);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_VIRTUAL_IMU_H */
