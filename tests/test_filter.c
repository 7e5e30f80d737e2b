/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Butterworth design, causal filtering, zero-lag filtering and derivatives:
 * magnitude at known frequencies, zero phase, steady-state starts, exactness
 * of the three-point derivative on quadratics with uneven spacing. */
#include "gaitdyn/core/filter.h"
#include "gaitdyn/gyro/filter_zerolag.h"
#include "core/internal.h"
#include "test.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* amplitude and phase lag of a filtered sine, measured in the middle third */
static void sine_response(const double* y, const double* x, size_t n, double* amp, double* corr) {
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = n / 3; i < 2 * n / 3; i++) {
    sxy += x[i] * y[i];
    sxx += x[i] * x[i];
    syy += y[i] * y[i];
  }
  *amp = sqrt(syy / sxx);
  *corr = sxy / sqrt(sxx * syy);
}

int main(void) {
  const double fs = 100.0;

  /* design: −3 dB at the cut-off, Butterworth roll-off 1/sqrt(1 + (f/fc)^2N) in
   * the pre-warped frequency, unity dc gain, every order */
  for (int order = 1; order <= GD_FILTER_MAX_ORDER; order++) {
    gdFilter f;
    GD_CHECK(gd_filter_design(&f, GD_LOWPASS, order, 6.0, fs) == GD_OK);
    GD_CHECK_NEAR(gd_filter_gain(&f, 0.0, fs), 1.0, 1e-12);
    GD_CHECK_NEAR(gd_filter_gain(&f, 6.0, fs), 1.0 / sqrt(2.0), 1e-9);
    double wr = tan(M_PI * 20.0 / fs) / tan(M_PI * 6.0 / fs);
    GD_CHECK_NEAR(gd_filter_gain(&f, 20.0, fs), 1.0 / sqrt(1.0 + pow(wr, 2.0 * order)), 1e-9);
    GD_CHECK(gd_filter_design(&f, GD_HIGHPASS, order, 0.5, fs) == GD_OK);
    GD_CHECK_NEAR(gd_filter_gain(&f, 0.5, fs), 1.0 / sqrt(2.0), 1e-9);
    GD_CHECK(gd_filter_gain(&f, 0.0, fs) < 1e-9);
    GD_CHECK_NEAR(gd_filter_gain(&f, 0.5 * fs * 0.999, fs), 1.0, 1e-3);
  }

  /* bad designs */
  gdFilter f;
  GD_CHECK(gd_filter_design(&f, GD_LOWPASS, 0, 6.0, fs) == GD_ERR_ARG);
  GD_CHECK(gd_filter_design(&f, GD_LOWPASS, 9, 6.0, fs) == GD_ERR_ARG);
  GD_CHECK(gd_filter_design(&f, GD_LOWPASS, 2, 50.0, fs) == GD_ERR_DOMAIN);
  GD_CHECK(gd_filter_design(&f, GD_LOWPASS, 2, NAN, fs) == GD_ERR_ARG);

  /* the classic two-pass correction for a 2nd-order low-pass is 0.802 */
  double fd = gd_filter_zerolag_cutoff(GD_LOWPASS, 2, 6.0, 200.0);
  double C = tan(M_PI * 6.0 / 200.0) / tan(M_PI * fd / 200.0);
  GD_CHECK_NEAR(C, 0.802, 5e-4);

  /* steady-state reset: a constant input passes with no transient */
  GD_CHECK(gd_filter_design(&f, GD_LOWPASS, 4, 5.0, fs) == GD_OK);
  gd_filter_reset(&f, 3.0);
  double worst = 0;
  for (int i = 0; i < 100; i++) worst = fmax(worst, fabs(gd_filter_step(&f, 3.0) - 3.0));
  GD_CHECK(worst < 1e-12);

  /* causal filter measured on a sine at the cut-off: amplitude 1/sqrt(2) */
  enum { N = 3000 };
  static double x[N], y[N], d[N], t[N];
  for (int i = 0; i < N; i++) x[i] = sin(2 * M_PI * 6.0 * i / fs);
  GD_CHECK(gd_filter_design(&f, GD_LOWPASS, 2, 6.0, fs) == GD_OK);
  gd_filter_reset(&f, 0.0);
  for (int i = 0; i < N; i++) y[i] = gd_filter_step(&f, x[i]);
  double amp, corr;
  sine_response(y, x, N, &amp, &corr);
  GD_CHECK_NEAR(amp, 1.0 / sqrt(2.0), 2e-3);
  GD_CHECK(corr < 0.9); /* a causal filter lags */

  /* zero-lag: −3 dB at the requested cut-off (after correction) and no lag */
  GD_CHECK(gd_filter_zerolag(y, x, N, GD_LOWPASS, 2, 6.0, fs) == GD_OK);
  sine_response(y, x, N, &amp, &corr);
  GD_CHECK_NEAR(amp, 1.0 / sqrt(2.0), 2e-3);
  GD_CHECK(corr > 0.99999);

  /* zero-lag pass band and stop band */
  for (int i = 0; i < N; i++) x[i] = sin(2 * M_PI * 1.0 * i / fs);
  GD_CHECK(gd_filter_zerolag(y, x, N, GD_LOWPASS, 2, 6.0, fs) == GD_OK);
  sine_response(y, x, N, &amp, &corr);
  GD_CHECK_NEAR(amp, 1.0, 2e-3);
  for (int i = 0; i < N; i++) x[i] = sin(2 * M_PI * 30.0 * i / fs);
  GD_CHECK(gd_filter_zerolag(y, x, N, GD_LOWPASS, 2, 6.0, fs) == GD_OK);
  sine_response(y, x, N, &amp, &corr);
  GD_CHECK(amp < 0.02);

  /* zero-lag keeps a straight line exactly at both ends (odd reflection) */
  for (int i = 0; i < 200; i++) x[i] = 0.3 + 0.01 * i;
  GD_CHECK(gd_filter_zerolag(y, x, 200, GD_LOWPASS, 2, 5.0, fs) == GD_OK);
  worst = 0;
  for (int i = 0; i < 200; i++) worst = fmax(worst, fabs(y[i] - x[i]));
  GD_CHECK_MSG(worst < 1e-9, "line error %g", worst);

  /* zero-lag high-pass removes an offset and a slow drift */
  for (int i = 0; i < N; i++) x[i] = 5.0 + 0.001 * i + sin(2 * M_PI * 2.0 * i / fs);
  GD_CHECK(gd_filter_zerolag(y, x, N, GD_HIGHPASS, 2, 0.2, fs) == GD_OK);
  worst = 0;
  for (int i = N / 4; i < 3 * N / 4; i++) worst = fmax(worst, fabs(y[i] - sin(2 * M_PI * 2.0 * i / fs)));
  GD_CHECK_MSG(worst < 0.02, "high-pass residual %g", worst);

  /* in place, NaN rejected, allocation failure reported */
  for (int i = 0; i < 100; i++) x[i] = sin(0.1 * i);
  GD_CHECK(gd_filter_zerolag(x, x, 100, GD_LOWPASS, 2, 10.0, fs) == GD_OK);
  x[5] = NAN;
  GD_CHECK(gd_filter_zerolag(y, x, 100, GD_LOWPASS, 2, 10.0, fs) == GD_ERR_NONFINITE);
  x[5] = 0;
  GD_CHECK(gd_filter_zerolag(y, x, 1, GD_LOWPASS, 2, 10.0, fs) == GD_ERR_NODATA);
  gdi_alloc_fail_at(1);
  GD_CHECK(gd_filter_zerolag(y, x, 100, GD_LOWPASS, 2, 10.0, fs) == GD_ERR_NOMEM);
  gdi_alloc_reset_counters();

  /* derivative: exact for a quadratic on an uneven grid, ends included */
  for (int i = 0; i < 50; i++) {
    t[i] = 0.01 * i + 0.004 * sin(1.7 * i);
    x[i] = 2.0 - 3.0 * t[i] + 4.5 * t[i] * t[i];
  }
  GD_CHECK(gd_filter_derivative(d, t, x, 50) == GD_OK);
  worst = 0;
  for (int i = 0; i < 50; i++) worst = fmax(worst, fabs(d[i] - (-3.0 + 9.0 * t[i])));
  GD_CHECK_MSG(worst < 1e-9, "derivative error %g", worst);
  t[10] = t[9];
  GD_CHECK(gd_filter_derivative(d, t, x, 50) == GD_ERR_DOMAIN);
  GD_CHECK(gd_filter_derivative(d, t, x, 2) == GD_ERR_NODATA);
  return gd_test_result();
}
