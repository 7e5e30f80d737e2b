/* SPDX-License-Identifier: MIT */
/* gaitdyn: Butterworth filter design, causal per-sample filtering and
 * numerical differentiation (per-sample core: libm only, no heap).
 *
 * GSL has no IIR filter design, so the Butterworth sections are designed
 * here: analog prototype poles p_k = exp(iπ(2k + N − 1)/(2N)), grouped in
 * conjugate pairs, mapped by the bilinear transform with frequency
 * pre-warping so the −3 dB point lands exactly on the requested cut-off. */
#include <math.h>

#include "gaitdyn/core/filter.h"


/* ----------------------------------------------------------------- design */

/* second-order section from the analog 1/(s² + a s + 1) (low-pass) or
 * s²/(s² + a s + 1) (high-pass), s = K (1 − z⁻¹)/(1 + z⁻¹) */
static void section2(gdBiquad* q, gdFilterType type, double a, double K) {
  double a0 = K * K + a * K + 1.0;
  q->a1 = (2.0 - 2.0 * K * K) / a0;
  q->a2 = (K * K - a * K + 1.0) / a0;
  if (type == GD_LOWPASS) {
    q->b0 = 1.0 / a0;
    q->b1 = 2.0 / a0;
    q->b2 = 1.0 / a0;
  } else {
    q->b0 = K * K / a0;
    q->b1 = -2.0 * K * K / a0;
    q->b2 = K * K / a0;
  }
  q->z1 = q->z2 = 0.0;
}

/* first-order section from 1/(s + 1) (low-pass) or s/(s + 1) (high-pass) */
static void section1(gdBiquad* q, gdFilterType type, double K) {
  double a0 = K + 1.0;
  q->a1 = (1.0 - K) / a0;
  q->a2 = 0.0;
  if (type == GD_LOWPASS) {
    q->b0 = 1.0 / a0;
    q->b1 = 1.0 / a0;
  } else {
    q->b0 = K / a0;
    q->b1 = -K / a0;
  }
  q->b2 = 0.0;
  q->z1 = q->z2 = 0.0;
}

gdStatus gd_filter_design(gdFilter* f, gdFilterType type, int order, double cutoff_hz,
                          double rate_hz) {
  if (!f || order < 1 || order > GD_FILTER_MAX_ORDER) return GD_ERR_ARG;
  if (type != GD_LOWPASS && type != GD_HIGHPASS) return GD_ERR_ARG;
  if (!isfinite(cutoff_hz) || !isfinite(rate_hz) || rate_hz <= 0.0) return GD_ERR_ARG;
  if (!(cutoff_hz > 0.0 && cutoff_hz < 0.5 * rate_hz)) return GD_ERR_DOMAIN;

  /* pre-warped bilinear constant: s = K (1 − z⁻¹)/(1 + z⁻¹) with ωc = 1 */
  double K = 1.0 / tan(GD_PI * cutoff_hz / rate_hz);

  /* one section per conjugate pole pair, a = −2 Re(p_k) = 2 sin(π(2k − 1)/(2N)) */
  f->nsec = 0;
  for (int k = 1; k <= order / 2; k++) {
    double a = 2.0 * sin(GD_PI * (2.0 * k - 1.0) / (2.0 * order));
    section2(&f->sec[f->nsec++], type, a, K);
  }
  /* odd order: the real pole −1 */
  if (order % 2) section1(&f->sec[f->nsec++], type, K);
  return GD_OK;
}

/* ------------------------------------------------------------- filtering */

void gd_filter_reset(gdFilter* f, double x0) {
  double x = x0;
  for (int i = 0; i < f->nsec; i++) {
    gdBiquad* q = &f->sec[i];
    /* dc gain of the section and its steady output */
    double y = x * (q->b0 + q->b1 + q->b2) / (1.0 + q->a1 + q->a2);
    /* transposed direct form II states for constant input x, output y */
    q->z2 = q->b2 * x - q->a2 * y;
    q->z1 = q->b1 * x - q->a1 * y + q->z2;
    x = y;
  }
}

double gd_filter_step(gdFilter* f, double x) {
  /* a non-finite sample passes through without touching the state, so one
   * bad sample does not turn every later output into NaN */
  if (!isfinite(x)) return x;
  for (int i = 0; i < f->nsec; i++) {
    gdBiquad* q = &f->sec[i];
    double y = q->b0 * x + q->z1;
    q->z1 = q->b1 * x - q->a1 * y + q->z2;
    q->z2 = q->b2 * x - q->a2 * y;
    x = y;
  }
  return x;
}

double gd_filter_gain(const gdFilter* f, double freq_hz, double rate_hz) {
  double w = 2.0 * GD_PI * freq_hz / rate_hz;
  double g = 1.0;
  for (int i = 0; i < f->nsec; i++) {
    const gdBiquad* q = &f->sec[i];
    /* |B(e^{iw})| / |A(e^{iw})| with z⁻¹ = e^{−iw} */
    double c1 = cos(w), s1 = sin(w), c2 = cos(2 * w), s2 = sin(2 * w);
    double br = q->b0 + q->b1 * c1 + q->b2 * c2, bi = -(q->b1 * s1 + q->b2 * s2);
    double ar = 1.0 + q->a1 * c1 + q->a2 * c2, ai = -(q->a1 * s1 + q->a2 * s2);
    g *= sqrt((br * br + bi * bi) / (ar * ar + ai * ai));
  }
  return g;
}

double gd_filter_zerolag_cutoff(gdFilterType type, int order, double cutoff_hz, double rate_hz) {
  if (order < 1) order = 1;
  /* two passes square the magnitude: solve (1 + (w/wc)^(2N))^2 = 2 */
  double C = pow(sqrt(2.0) - 1.0, 1.0 / (2.0 * order));
  double w = tan(GD_PI * cutoff_hz / rate_hz);
  w = type == GD_LOWPASS ? w / C : w * C;
  return rate_hz / GD_PI * atan(w);
}

/* --------------------------------------------------------- differentiation */

gdStatus gd_filter_derivative(double* res, const double* t, const double* x, size_t n) {
  if (!res || !t || !x || res == x) return GD_ERR_ARG;
  if (n < 3) return GD_ERR_NODATA;
  for (size_t i = 1; i < n; i++)
    if (!(t[i] > t[i - 1])) return GD_ERR_DOMAIN;

  /* one-sided three-point formula at the start */
  double h1 = t[1] - t[0], h2 = t[2] - t[1];
  res[0] = -(2 * h1 + h2) / (h1 * (h1 + h2)) * x[0] + (h1 + h2) / (h1 * h2) * x[1] -
           h1 / (h2 * (h1 + h2)) * x[2];

  /* central three-point formula for uneven spacing inside */
  for (size_t i = 1; i + 1 < n; i++) {
    h1 = t[i] - t[i - 1];
    h2 = t[i + 1] - t[i];
    res[i] = -h2 / (h1 * (h1 + h2)) * x[i - 1] + (h2 - h1) / (h1 * h2) * x[i] +
             h1 / (h2 * (h1 + h2)) * x[i + 1];
  }

  /* one-sided three-point formula at the end */
  h1 = t[n - 2] - t[n - 3];
  h2 = t[n - 1] - t[n - 2];
  res[n - 1] = h2 / (h1 * (h1 + h2)) * x[n - 3] - (h1 + h2) / (h1 * h2) * x[n - 2] +
               (2 * h2 + h1) / (h2 * (h1 + h2)) * x[n - 1];
  return GD_OK;
}
