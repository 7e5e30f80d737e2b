/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: absolute segment angles from a 3-axis accelerometer next to the
 * gyroscope (src/gyro/anchor_acc.c; derivation and comparison with the knee and
 * leg-line anchors of spatial.h: docs/stride-length.md §8).
 *
 * An accelerometer measures the specific force f = a − g_vec (m/s², sensor
 * frame; g_vec = (0, −g, 0) in a world with y up). With the sensor's flexion
 * axis j (the sagittal gyroscope axis of imu.h, sign applied: positive =
 * forward rotation), take the orthonormal basis (e1, e2) of the plane ⊥ j
 * with e1 = e2 × j. The in-plane angle of the specific force
 *     α = atan2(f·e1, f·e2)
 * equals the sensor's forward inclination θ_sensor wherever a is small
 * against g (a sensor at rest reads f = +g "up": f = g (sin θ, cos θ) in
 * (e1, e2)). θ_sensor = θ_segment + δ, with δ the unknown in-plane mounting
 * angle of the sensor on the segment, one constant per sensor. So the
 * accelerometer gives each stride's absolute angle up to the one constant δ:
 *
 *   per stride, θ_sensor(t) = ψ(t) + c, ψ the drift-free gyroscope angle from
 *   heel strike (spatial.h: ∫_hs^t w − m (t − hs)); c is found by
 *   - GD_ANCHOR_ACC_STRIDE (default): over a steady stride the sensor's
 *     velocity returns to its value, ∫ a dt = 0, so the stride mean of the
 *     world-frame specific force R(ψ + c) f is exactly (0, g): c turns
 *     u = mean R(ψ) f to the vertical, c = atan2(u_x, u_y); no quasi-static
 *     assumption, only steady walking (a speed change Δv over a stride T
 *     tilts the estimate by about Δv / (g T) rad);
 *   - GD_ANCHOR_ACC_STATIC: the circular mean of α − ψ over the quasi-static
 *     samples only (| |f| − g | <= static_max_dev, |w| <= static_max_rate,
 *     |dw/dt| <= static_max_accel): the classic inclinometer.
 *
 *   δ is then fixed once per sensor by the circular mean, over all strides,
 *   of c minus a reference absolute angle (the knee / leg-line anchors of
 *   spatial.h, whose per-stride errors then average out; or a standing
 *   period): gd_anchor_acc_offset.
 *
 * Rotation R(φ) turns x towards y (the forward angle: a hanging segment that
 * swings forward by φ). Analysis layer (allocates scratch through gdi_malloc);
 * never prints. */
#ifndef GAITDYN_ANCHOR_H
#define GAITDYN_ANCHOR_H

#include <stddef.h>

#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How a stride's constant is found from the accelerometer. */
typedef enum gdAnchorAccMethod {
  GD_ANCHOR_ACC_STRIDE = 0, /* stride mean of the world-frame specific force is (0, g) */
  GD_ANCHOR_ACC_STATIC      /* quasi-static samples: inclinometer */
} gdAnchorAccMethod;

/* Settings. */
typedef struct gdAnchorAccSettings {
  gdAnchorAccMethod method; /* GD_ANCHOR_ACC_STRIDE */
  double gravity;           /* m/s², g (9.80665) */
  double static_max_dev;    /* m/s², quasi-static: largest | |f| − g | (0.3) */
  double static_max_rate;   /* rad/s, quasi-static: largest |w| of the sagittal rate (1.0) */
  double static_max_accel;  /* rad/s², quasi-static: largest |dw/dt| (central difference) (2.0) */
  size_t static_min_samples; /* quasi-static: fewest samples for a result (3) */
} gdAnchorAccSettings;

GD_API extern const gdAnchorAccSettings gd_anchor_acc_default_settings;

/* Static name: "stride", "static" ("?" if out of range). */
GD_API const char* gd_anchor_acc_method_str(gdAnchorAccMethod m);

/* The basis of the plane ⊥ axis (unit vector, sensor frame): e2 = the sensor
 * axis least aligned with `axis` (y before x before z on ties), made
 * orthogonal to it; e1 = e2 × axis. GD_ERR_ARG (axis not finite or of norm
 * outside 0.9-1.1). */
GD_API gdStatus gd_anchor_acc_basis(double e1[3], double e2[3], const double axis[3]);

/* In-plane angle α[i] = atan2(f·e1, f·e2) of the specific force acc3[3n]
 * (interleaved xyz, m/s²) and, nullable, its full magnitude mag[i] = |f|. */
GD_API gdStatus gd_anchor_acc_inclination(double* alpha, double* mag, const double* acc3, size_t n,
                                          const double axis[3]);

/* One stride [hs, nhs] (s, inside the signal): *c (rad) such that the
 * sensor's forward inclination is θ_sensor(t) = ψ(t) + c, ψ(t) = ∫_hs^t w −
 * m (t − hs) with m the stride's mean rate when detrend != 0 (0 otherwise;
 * the same ψ as gd_spatial_angle). w[n] is the sagittal rate (rad/s, forward
 * +), acc3[3n] the accelerometer (m/s², sensor frame), on one uniform time
 * base (t0, rate_hz); axis the sagittal axis of that sensor. *nused
 * (nullable): samples used (all of the stride, or the quasi-static ones).
 * *c = NaN (GD_OK) when the quasi-static method finds fewer than
 * static_min_samples, or the stride mean is degenerate. s NULL: defaults.
 * Returns GD_ERR_ARG (bad arguments, stride outside the signal),
 * GD_ERR_NONFINITE (NaN inside the stride), GD_ERR_NOMEM. */
GD_API gdStatus gd_anchor_acc_stride(double* c, size_t* nused, const double* w, const double* acc3,
                                     size_t n, double t0, double rate_hz, const double axis[3],
                                     double hs, double nhs, int detrend,
                                     const gdAnchorAccSettings* s);

/* Mounting offset δ (rad, in (−π, π]) of one sensor: the circular mean over
 * the strides k with both values finite of c_acc[k] − ref[k], ref[k] being
 * a reference forward angle of the sensor's segment at the same instant
 * (e.g. spatial.h's anchored angle at HS: thigh θt, shank −θs). The
 * anchored forward angle of stride k at HS is then c_acc[k] − δ. *nused
 * (nullable): strides used. GD_ERR_NODATA when none. */
GD_API gdStatus gd_anchor_acc_offset(double* delta, size_t* nused, const double* c_acc,
                                     const double* ref, size_t n);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_ANCHOR_H */
