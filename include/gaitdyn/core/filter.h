/* SPDX-License-Identifier: MIT */
/* gaitdyn: causal Butterworth filters, the design cut-off of a zero-lag run
 * and numerical differentiation (core layer: libm only, no heap).
 *
 * Causal filters are cascades of second-order sections (gdBiquad, transposed
 * direct form II) in a caller-owned gdFilter: no heap, O(order) per sample.
 * The zero-lag offline filter (gd_filter_zerolag, gaitdyn/gyro/filter_zerolag.h)
 * runs the same design forward and backward (Winter 2009): the magnitude is
 * squared, so the design cut-off is corrected (gd_filter_zerolag_cutoff) by
 * C = (2^(1/2) − 1)^(1/4) = 0.802 for a low-pass (1/C for a high-pass) so
 * that the −3 dB point of the two passes lands on the requested cut-off. */
#ifndef GAITDYN_FILTER_H
#define GAITDYN_FILTER_H

#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GD_FILTER_MAX_ORDER 8
#define GD_FILTER_MAX_SECTIONS ((GD_FILTER_MAX_ORDER + 1) / 2)

typedef enum gdFilterType { GD_LOWPASS = 0, GD_HIGHPASS } gdFilterType;

/* One second-order section y = (b0 + b1 z⁻¹ + b2 z⁻²)/(1 + a1 z⁻¹ + a2 z⁻²). */
typedef struct gdBiquad {
  double b0, b1, b2, a1, a2; /* coefficients (a0 = 1) */
  double z1, z2;             /* state (private) */
} gdBiquad;

/* A Butterworth filter as a cascade of sections. */
typedef struct gdFilter {
  int nsec;                               /* number of sections in use */
  gdBiquad sec[GD_FILTER_MAX_SECTIONS];   /* sections (private) */
} gdFilter;

/* Design an order-N Butterworth (1 <= order <= GD_FILTER_MAX_ORDER) with
 * cut-off cutoff_hz (−3 dB) at sample rate rate_hz by the bilinear transform
 * with pre-warping. Requires 0 < cutoff_hz < rate_hz/2. State is zeroed. */
GD_API gdStatus gd_filter_design(gdFilter* f, gdFilterType type, int order, double cutoff_hz,
                                 double rate_hz);

/* Set the state so that a constant input x0 gives output y = H(0)·x0 from the
 * first sample (steady state); avoids the start-up transient. */
GD_API void gd_filter_reset(gdFilter* f, double x0);

/* Filter one sample. O(order), no allocation. A non-finite x (NaN, ±Inf) is
 * returned as it is and leaves the state unchanged: the caller sees the bad
 * sample, and the following finite samples are filtered as if it had been
 * skipped. */
GD_API double gd_filter_step(gdFilter* f, double x);

/* Magnitude of the filter's frequency response at freq_hz (for tests). */
GD_API double gd_filter_gain(const gdFilter* f, double freq_hz, double rate_hz);

/* The −3 dB design cut-off for a zero-lag (forward + backward) run of an
 * order-N Butterworth so that the combined response is −3 dB at cutoff_hz:
 * C = (2^(1/2) − 1)^(1/(2N)), ω = tan(π fc/fs)/C (low-pass) or ·C (high-pass),
 * f_design = fs/π · atan(ω). Returns a value < rate_hz/2. */
GD_API double gd_filter_zerolag_cutoff(gdFilterType type, int order, double cutoff_hz,
                                       double rate_hz);

/* Derivative dx/dt of samples x at times t (strictly increasing, uneven
 * spacing allowed) into res[n] (res must not alias x): second-order
 * three-point formulas, central inside and one-sided at the two ends. Needs
 * n >= 3. Returns GD_ERR_DOMAIN if t is not strictly increasing. */
GD_API gdStatus gd_filter_derivative(double* res, const double* t, const double* x, size_t n);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_FILTER_H */
