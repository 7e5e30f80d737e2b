/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: gyroscope pre-processing — resampling, sagittal axis (principal
 * direction, knee-hinge refinement), sign, bias and projection (analysis
 * layer; scratch through gdi_malloc). Methods and evidence: docs/gyro.md. */
#include "gaitdyn/gyro/imu.h"

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/gyro/filter_zerolag.h"
#include "imu_internal.h"
#include "core/internal.h"

const gdImuSettings gd_imu_default_settings = {
    .band_lo_hz = 0.3,
    .band_hi_hz = 3.0,
    .still_window = 0.5,
    .still_max_sd = 0.05,
    .still_max_mean_dev = 0.05,
    .hinge_iterations = 30,
};

const char* gd_imu_axis_method_str(gdAxisMethod m) {
  switch (m) {
    case GD_AXIS_GIVEN: return "given";
    case GD_AXIS_PCA: return "pca";
    case GD_AXIS_HINGE: return "hinge";
  }
  return "?";
}

const char* gd_imu_sign_method_str(gdSignMethod m) {
  switch (m) {
    case GD_SIGN_GIVEN: return "given";
    case GD_SIGN_SKEW: return "skew";
    case GD_SIGN_PARTNER: return "partner";
    case GD_SIGN_SKEW_FOOT: return "skew-foot";
    case GD_SIGN_STANCE: return "stance";
  }
  return "?";
}

const char* gd_imu_bias_method_str(gdBiasMethod m) {
  switch (m) {
    case GD_BIAS_NONE: return "none";
    case GD_BIAS_STATIONARY: return "stationary";
    case GD_BIAS_PERIODIC: return "periodic";
    case GD_BIAS_MEDIAN: return "median";
  }
  return "?";
}

void gd_imu_free(void* p) { gdi_free(p); }

/* ======================================================================== */
/* resampling */

/* k-th smallest of a[0..n) by partitioning in place (Wirth's selection,
 * O(n) expected): afterwards a[i] <= a[k] for i < k and a[i] >= a[k] for
 * i > k, so the value is the one a full sort would put at k */
static double select_kth(double* a, size_t n, size_t k) {
  ptrdiff_t l = 0, m = (ptrdiff_t)n - 1, kk = (ptrdiff_t)k;
  while (l < m) {
    double x = a[kk];
    ptrdiff_t i = l, j = m;
    do {
      while (a[i] < x) i++;
      while (x < a[j]) j--;
      if (i <= j) {
        double t = a[i];
        a[i] = a[j];
        a[j] = t;
        i++, j--;
      }
    } while (i <= j);
    if (j < kk) l = i;
    if (kk < i) m = j;
  }
  return a[kk];
}

/* median of a[0..n), n >= 1 (a is reordered): the middle value, or the
 * mean of the two middle values, exactly as from the sorted array */
static double median_inplace(double* a, size_t n) {
  double hi = select_kth(a, n, n / 2);
  if (n % 2) return hi;
  double lo = a[0];
  for (size_t i = 1; i < n / 2; i++)
    if (a[i] > lo) lo = a[i];
  return 0.5 * (lo + hi);
}

double gdi_imu_rate_from_steps(double* d, size_t m) {
  double med = median_inplace(d, m);
  return med > 0 ? 1.0 / med : NAN;
}

double gd_imu_rate_from_time(const double* t, size_t n) {
  if (!t || n < 2) return NAN;
  double* d = gdi_malloc((n - 1) * sizeof *d);
  if (!d) return NAN;
  for (size_t i = 0; i + 1 < n; i++) d[i] = t[i + 1] - t[i];
  double rate = gdi_imu_rate_from_steps(d, n - 1);
  gdi_free(d);
  return rate;
}

gdStatus gd_imu_resample(double** y, size_t* n_out, const double* t, const double* x, size_t n,
                         size_t m, double rate_hz, size_t* bad_index) {
  if (!y || !n_out || !t || !x || m == 0 || !(rate_hz > 0)) return GD_ERR_ARG;
  *y = NULL;
  *n_out = 0;
  if (n < 2) return GD_ERR_NODATA;

  /* timestamps must increase strictly */
  for (size_t i = 0; i + 1 < n; i++) {
    if (!(t[i + 1] > t[i])) {
      if (bad_index) *bad_index = i + 1;
      return GD_ERR_DOMAIN;
    }
  }

  /* uniform grid t0 + k/rate up to the last timestamp */
  double span = t[n - 1] - t[0];
  double cells = floor(span * rate_hz + 1e-9) + 1;
  /* refused before the conversion to size_t: non-finite times, and a grid
   * with more samples than memory can address */
  if (!isfinite(cells)) return GD_ERR_NONFINITE;
  if (cells > (double)(SIZE_MAX / sizeof(double)) / (double)m) return GD_ERR_NOMEM;
  size_t nn = (size_t)cells;
  double* out = gdi_malloc(nn * m * sizeof *out);
  if (!out) return GD_ERR_NOMEM;

  /* linear interpolation, one forward sweep */
  size_t j = 0;
  for (size_t k = 0; k < nn; k++) {
    double tk = t[0] + (double)k / rate_hz;
    while (j + 2 < n && t[j + 1] < tk) j++;
    double u = (tk - t[j]) / (t[j + 1] - t[j]);
    if (u < 0) u = 0;
    if (u > 1) u = 1;
    for (size_t c = 0; c < m; c++) out[k * m + c] = x[j * m + c] + u * (x[(j + 1) * m + c] - x[j * m + c]);
  }
  *y = out;
  *n_out = nn;
  return GD_OK;
}

/* ======================================================================== */
/* band-limited principal direction */

/* zero-lag band-pass of the three interleaved channels into bp[3n] */
static gdStatus bandpass3(double* bp, const double* xyz, size_t n, double rate_hz,
                          const gdImuSettings* s) {
  double* a = gdi_malloc(n * sizeof *a);
  if (!a) return GD_ERR_NOMEM;
  gdStatus st = GD_OK;
  double hi = s->band_hi_hz < 0.45 * rate_hz ? s->band_hi_hz : 0.45 * rate_hz;
  for (int k = 0; k < 3 && st == GD_OK; k++) {
    for (size_t i = 0; i < n; i++) a[i] = xyz[3 * i + k];
    /* high-pass removes bias and drift, low-pass removes impacts and noise */
    if (s->band_lo_hz > 0) st = gd_filter_zerolag(a, a, n, GD_HIGHPASS, 2, s->band_lo_hz, rate_hz);
    if (st == GD_OK) st = gd_filter_zerolag(a, a, n, GD_LOWPASS, 2, hi, rate_hz);
    for (size_t i = 0; i < n && st == GD_OK; i++) bp[3 * i + k] = a[i];
  }
  gdi_free(a);
  return st;
}

gdStatus gd_imu_axis_pca(gdImuAxis* res, const double* xyz, size_t n, double rate_hz,
                         const gdImuSettings* s) {
  if (!res || !xyz || !(rate_hz > 0)) return GD_ERR_ARG;
  if (!s) s = &gd_imu_default_settings;
  if ((double)n < 2.0 * rate_hz) return GD_ERR_ARG;
  for (size_t i = 0; i < 3 * n; i++)
    if (!isfinite(xyz[i])) return GD_ERR_NONFINITE;

  double* bp = gdi_malloc(3 * n * sizeof *bp);
  if (!bp) return GD_ERR_NOMEM;
  gdStatus st = bandpass3(bp, xyz, n, rate_hz, s);
  if (st != GD_OK) {
    gdi_free(bp);
    return st;
  }

  /* covariance of the band-passed rate (mean ~0 after the high-pass) */
  double c[9] = {0}, mu[3] = {0};
  for (size_t i = 0; i < n; i++)
    for (int k = 0; k < 3; k++) mu[k] += bp[3 * i + k] / (double)n;
  for (size_t i = 0; i < n; i++)
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) c[3 * a + b] += (bp[3 * i + a] - mu[a]) * (bp[3 * i + b] - mu[b]);
  gdi_free(bp);

  /* largest eigenvector (GSL symmetric eigensolver, workspace on the heap) */
  gsl_matrix_view cm = gsl_matrix_view_array(c, 3, 3);
  double eval[3], evec[9];
  gsl_vector_view ev = gsl_vector_view_array(eval, 3);
  gsl_matrix_view em = gsl_matrix_view_array(evec, 3, 3);
  gsl_eigen_symmv_workspace* w = gsl_eigen_symmv_alloc(3);
  if (!w) return GD_ERR_NOMEM;
  gsl_eigen_symmv(&cm.matrix, &ev.vector, &em.matrix, w);
  gsl_eigen_symmv_free(w);
  gsl_eigen_symmv_sort(&ev.vector, &em.matrix, GSL_EIGEN_SORT_VAL_DESC);

  double tot = eval[0] + eval[1] + eval[2];
  if (!(tot > 0)) return GD_ERR_NODATA;
  for (int k = 0; k < 3; k++) res->axis[k] = evec[3 * k + 0];

  /* canonical sign: largest component positive (fixed later by physics) */
  int kmax = 0;
  for (int k = 1; k < 3; k++)
    if (fabs(res->axis[k]) > fabs(res->axis[kmax])) kmax = k;
  if (res->axis[kmax] < 0)
    for (int k = 0; k < 3; k++) res->axis[k] = -res->axis[k];
  res->explained = eval[0] / tot;
  res->method = GD_AXIS_PCA;
  res->sign_method = GD_SIGN_GIVEN;
  return GD_OK;
}

/* ======================================================================== */
/* sign */

/* sign by the third moment of the projected rate in 0.3 Hz - lowpass_hz */
static gdStatus sign_skew(gdImuAxis* a, const double* xyz, size_t n, double rate_hz, double lowpass_hz,
                          gdSignMethod method, double* skew) {
  if (!a || !xyz || !(rate_hz > 0) || n < 3) return GD_ERR_ARG;
  double* w = gdi_malloc(n * sizeof *w);
  if (!w) return GD_ERR_NOMEM;
  gd_imu_project(w, xyz, n, a->axis, NULL);

  /* keep the stride fundamental and (some) harmonics: 0.3 Hz high-pass, then the low-pass */
  gdStatus st = gd_filter_zerolag(w, w, n, GD_HIGHPASS, 2, 0.3, rate_hz);
  if (st == GD_OK && lowpass_hz < 0.45 * rate_hz)
    st = gd_filter_zerolag(w, w, n, GD_LOWPASS, 2, lowpass_hz, rate_hz);
  if (st != GD_OK) {
    gdi_free(w);
    return st;
  }

  /* third standardised moment: mid-swing is a tall, short positive peak */
  double mu = 0, m2 = 0, m3 = 0;
  for (size_t i = 0; i < n; i++) mu += w[i] / (double)n;
  for (size_t i = 0; i < n; i++) {
    double d = w[i] - mu;
    m2 += d * d / (double)n;
    m3 += d * d * d / (double)n;
  }
  gdi_free(w);
  double g = m2 > 0 ? m3 / pow(m2, 1.5) : 0.0;
  if (g < 0)
    for (int k = 0; k < 3; k++) a->axis[k] = -a->axis[k];
  a->sign_method = method;
  if (skew) *skew = fabs(g);
  return GD_OK;
}

gdStatus gd_imu_axis_sign_shank(gdImuAxis* a, const double* xyz, size_t n, double rate_hz,
                                double* skew) {
  return sign_skew(a, xyz, n, rate_hz, 8.0, GD_SIGN_SKEW, skew);
}

gdStatus gd_imu_axis_sign_foot(gdImuAxis* a, const double* xyz, size_t n, double rate_hz,
                               double* skew) {
  return sign_skew(a, xyz, n, rate_hz, 2.0, GD_SIGN_SKEW_FOOT, skew);
}

gdStatus gd_imu_axis_sign_partner(gdImuAxis* a, const double* xyz, const double* w_shank,
                                  size_t n, double* corr) {
  if (!a || !xyz || !w_shank || n < 3) return GD_ERR_ARG;

  /* correlation of the projected thigh rate with the shank rate */
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (size_t i = 0; i < n; i++) {
    double x = a->axis[0] * xyz[3 * i] + a->axis[1] * xyz[3 * i + 1] + a->axis[2] * xyz[3 * i + 2];
    double y = w_shank[i];
    sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
  }
  double nn = (double)n;
  double cov = sxy / nn - sx * sy / nn / nn;
  double vx = sxx / nn - sx * sx / nn / nn, vy = syy / nn - sy * sy / nn / nn;
  double r = (vx > 0 && vy > 0) ? cov / sqrt(vx * vy) : 0.0;
  if (r < 0)
    for (int k = 0; k < 3; k++) a->axis[k] = -a->axis[k];
  a->sign_method = GD_SIGN_PARTNER;
  if (corr) *corr = fabs(r);
  return GD_OK;
}

gdStatus gd_imu_axis_sign_stance(gdImuAxis* a, double* w, size_t n, double rate_hz, const long* hs,
                                 const long* to, size_t nstance, double* ext) {
  if (!a || !w || !(rate_hz > 0) || (nstance && (!hs || !to))) return GD_ERR_ARG;
  double sum = 0;
  size_t used = 0;
  for (size_t k = 0; k < nstance; k++) {
    if (hs[k] < 0 || to[k] <= hs[k] || (size_t)to[k] > n) continue;
    double rot = 0;
    for (long i = hs[k]; i < to[k]; i++) rot += w[i];
    sum += rot / rate_hz, used++;
  }
  if (!used) return GD_ERR_NODATA;
  if (sum > 0) {
    for (int k = 0; k < 3; k++) a->axis[k] = -a->axis[k];
    for (size_t i = 0; i < n; i++) w[i] = -w[i];
  }
  a->sign_method = GD_SIGN_STANCE;
  if (ext) *ext = fabs(sum) / (double)used;
  return GD_OK;
}

/* ======================================================================== */
/* knee-hinge refinement (Seel, Raisch, Schauer 2012) */

/* unit vector from spherical angles and its two partial derivatives */
static void sph(double j[3], double dph[3], double dth[3], double ph, double th) {
  j[0] = cos(ph) * cos(th), j[1] = cos(ph) * sin(th), j[2] = sin(ph);
  dph[0] = -sin(ph) * cos(th), dph[1] = -sin(ph) * sin(th), dph[2] = cos(ph);
  dth[0] = -cos(ph) * sin(th), dth[1] = cos(ph) * cos(th), dth[2] = 0;
}

/* |g × j| and, when grad is not NULL, its gradient with respect to j:
 * (|g|² j − (g·j) g) / |g × j| */
static double cross_norm(double grad[3], const double g[3], const double j[3]) {
  double gg = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
  double gj = g[0] * j[0] + g[1] * j[1] + g[2] * j[2];
  double c2 = gg - gj * gj;
  double c = c2 > 0 ? sqrt(c2) : 0.0;
  if (grad)
    for (int k = 0; k < 3; k++) grad[k] = c > 1e-9 ? (gg * j[k] - gj * g[k]) / c : 0.0;
  return c;
}

/* solve the 4×4 system A x = b in place by Gaussian elimination with pivoting */
static int solve4(double A[16], double b[4]) {
  for (int c = 0; c < 4; c++) {
    int p = c;
    for (int r = c + 1; r < 4; r++)
      if (fabs(A[4 * r + c]) > fabs(A[4 * p + c])) p = r;
    if (fabs(A[4 * p + c]) < 1e-300) return -1;
    if (p != c) {
      for (int k = 0; k < 4; k++) {
        double t = A[4 * c + k];
        A[4 * c + k] = A[4 * p + k];
        A[4 * p + k] = t;
      }
      double t = b[c];
      b[c] = b[p];
      b[p] = t;
    }
    for (int r = c + 1; r < 4; r++) {
      double f = A[4 * r + c] / A[4 * c + c];
      for (int k = c; k < 4; k++) A[4 * r + k] -= f * A[4 * c + k];
      b[r] -= f * b[c];
    }
  }
  for (int r = 3; r >= 0; r--) {
    for (int k = r + 1; k < 4; k++) b[r] -= A[4 * r + k] * b[k];
    b[r] /= A[4 * r + r];
  }
  return 0;
}

/* sum of squared hinge residuals, and optionally normal equations */
static double hinge_cost(const double* g1, const double* g2, size_t n, const double p[4],
                         double JtJ[16], double Jte[4]) {
  double j1[3], a1[3], b1[3], j2[3], a2[3], b2[3];
  sph(j1, a1, b1, p[0], p[1]);
  sph(j2, a2, b2, p[2], p[3]);
  if (JtJ) memset(JtJ, 0, 16 * sizeof *JtJ), memset(Jte, 0, 4 * sizeof *Jte);
  double cost = 0;
  if (!JtJ) {
    /* cost only (the line search): no gradients */
    for (size_t i = 0; i < n; i++) {
      double e = cross_norm(NULL, g1 + 3 * i, j1) - cross_norm(NULL, g2 + 3 * i, j2);
      cost += e * e;
    }
    return cost;
  }
  for (size_t i = 0; i < n; i++) {
    double d1[3], d2[3];
    double e = cross_norm(d1, g1 + 3 * i, j1) - cross_norm(d2, g2 + 3 * i, j2);
    cost += e * e;
    double J[4] = {d1[0] * a1[0] + d1[1] * a1[1] + d1[2] * a1[2],
                   d1[0] * b1[0] + d1[1] * b1[1] + d1[2] * b1[2],
                   -(d2[0] * a2[0] + d2[1] * a2[1] + d2[2] * a2[2]),
                   -(d2[0] * b2[0] + d2[1] * b2[1] + d2[2] * b2[2])};
    /* upper triangle; J[r]·J[c] = J[c]·J[r] exactly, mirrored below */
    for (int r = 0; r < 4; r++) {
      Jte[r] += J[r] * e;
      for (int c = r; c < 4; c++) JtJ[4 * r + c] += J[r] * J[c];
    }
  }
  for (int r = 1; r < 4; r++)
    for (int c = 0; c < r; c++) JtJ[4 * r + c] = JtJ[4 * c + r];
  return cost;
}

/* Levenberg-Marquardt on the four spherical angles p; returns the cost */
static double hinge_lm(double p[4], const double* g1, const double* g2, size_t n, int iters) {
  double cost = hinge_cost(g1, g2, n, p, NULL, NULL);
  double lambda = 1e-3;
  for (int it = 0; it < iters; it++) {
    double A[16], b[4];
    hinge_cost(g1, g2, n, p, A, b);
    int improved = 0;
    double gain = 0;
    for (int tries = 0; tries < 8 && !improved; tries++) {
      double M[16], r[4];
      memcpy(M, A, sizeof M);
      for (int k = 0; k < 4; k++) M[5 * k] += lambda * (A[5 * k] + 1e-12), r[k] = -b[k];
      if (solve4(M, r) != 0) break;
      double q[4] = {p[0] + r[0], p[1] + r[1], p[2] + r[2], p[3] + r[3]};
      double cq = hinge_cost(g1, g2, n, q, NULL, NULL);
      if (cq < cost) {
        gain = (cost - cq) / (cost + 1e-300);
        memcpy(p, q, 4 * sizeof *p);
        cost = cq;
        lambda *= 0.3;
        improved = 1;
      } else {
        lambda *= 10;
      }
    }
    if (!improved || gain < 1e-12) break;
  }
  return cost;
}

gdStatus gd_imu_axis_hinge(gdImuAxis* thigh, gdImuAxis* shank, const double* thigh_xyz,
                           const double* shank_xyz, size_t n, const gdImuSettings* s) {
  if (!thigh || !shank || !thigh_xyz || !shank_xyz || n < 10) return GD_ERR_ARG;
  if (!s) s = &gd_imu_default_settings;
  for (size_t i = 0; i < 3 * n; i++)
    if (!isfinite(thigh_xyz[i]) || !isfinite(shank_xyz[i])) return GD_ERR_NONFINITE;

  /* multi-start Levenberg-Marquardt: the given axes, and the given shank
   * axis with the thigh axis started at each sensor axis (the cost has local
   * minima on short recordings); the lowest cost wins */
  double starts[4][3] = {{thigh->axis[0], thigh->axis[1], thigh->axis[2]}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double best[4] = {0, 0, 0, 0}, cost = HUGE_VAL;
  for (int k = 0; k < 4; k++) {
    double p[4] = {asin(fmax(-1, fmin(1, starts[k][2]))), atan2(starts[k][1], starts[k][0]),
                   asin(fmax(-1, fmin(1, shank->axis[2]))), atan2(shank->axis[1], shank->axis[0])};
    double c = hinge_lm(p, thigh_xyz, shank_xyz, n, s->hinge_iterations);
    if (c < cost) cost = c, memcpy(best, p, sizeof best);
  }
  double* p = best;

  /* back to unit vectors, keeping the starting signs */
  double j1[3], j2[3], da[3], db[3];
  sph(j1, da, db, p[0], p[1]);
  sph(j2, da, db, p[2], p[3]);
  double s1 = j1[0] * thigh->axis[0] + j1[1] * thigh->axis[1] + j1[2] * thigh->axis[2];
  double s2 = j2[0] * shank->axis[0] + j2[1] * shank->axis[1] + j2[2] * shank->axis[2];
  for (int k = 0; k < 3; k++) {
    thigh->axis[k] = s1 < 0 ? -j1[k] : j1[k];
    shank->axis[k] = s2 < 0 ? -j2[k] : j2[k];
  }
  double rms = sqrt(cost / (double)n);
  thigh->method = shank->method = GD_AXIS_HINGE;
  thigh->explained = shank->explained = rms;
  return GD_OK;
}

/* ======================================================================== */
/* bias */

/* window statistics: per-axis mean and SD of samples [i0, i0+w), one pass
 * (shifted sums: the first sample as the shift keeps the variance exact).
 * *fin accumulates x·0 over the samples: NaN once any sample is NaN or Inf. */
static void window_stats(double mean[3], double sd[3], double* fin, const double* xyz, size_t i0,
                         size_t w) {
  const double* x0 = xyz + 3 * i0;
  const double c0 = x0[0], c1 = x0[1], c2 = x0[2];
  double s0 = 0, s1 = 0, s2 = 0, q0 = 0, q1 = 0, q2 = 0, f = *fin;
  for (size_t i = 0; i < w; i++) {
    const double* x = x0 + 3 * i;
    double d0 = x[0] - c0, d1 = x[1] - c1, d2 = x[2] - c2;
    s0 += d0, q0 += d0 * d0;
    s1 += d1, q1 += d1 * d1;
    s2 += d2, q2 += d2 * d2;
    f += x[0] * 0.0 + x[1] * 0.0 + x[2] * 0.0;
  }
  *fin = f;
  const double s[3] = {s0, s1, s2}, ss[3] = {q0, q1, q2}, c[3] = {c0, c1, c2};
  for (int k = 0; k < 3; k++) {
    double m = s[k] / (double)w;
    mean[k] = c[k] + m;
    double v = w > 1 ? (ss[k] - (double)w * m * m) / (double)(w - 1) : 0.0;
    sd[k] = v > 0 ? sqrt(v) : 0.0;
  }
}

int gdi_imu_window_still(double mean[3], double* fin, const double* xyz, size_t w, const gdImuSettings* s) {
  double sd[3];
  window_stats(mean, sd, fin, xyz, 0, w);
  return sd[0] < s->still_max_sd && sd[1] < s->still_max_sd && sd[2] < s->still_max_sd;
}

gdStatus gdi_imu_still_finish(unsigned char* mark, size_t nw, const double* means, size_t nstill, double bias[3],
                              const gdImuSettings* s) {
  if (nstill == 0) return GD_ERR_NODATA;
  double* tmp = gdi_malloc(nstill * sizeof *tmp);
  if (!tmp) return GD_ERR_NOMEM;
  /* median of the still means per axis */
  double med[3];
  for (int a = 0; a < 3; a++) {
    for (size_t k = 0; k < nstill; k++) tmp[k] = means[3 * k + a];
    med[a] = median_inplace(tmp, nstill);
  }
  gdi_free(tmp);

  /* keep windows near the median; bias = mean over them */
  double acc[3] = {0};
  size_t kept = 0, j = 0;
  for (size_t k = 0; k < nw; k++) {
    if (!mark[k]) continue;
    const double* m = means + 3 * j++;
    if (fabs(m[0] - med[0]) > s->still_max_mean_dev || fabs(m[1] - med[1]) > s->still_max_mean_dev ||
        fabs(m[2] - med[2]) > s->still_max_mean_dev) {
      mark[k] = 0;
      continue;
    }
    for (int a = 0; a < 3; a++) acc[a] += m[a];
    kept++;
  }
  if (kept == 0) return GD_ERR_NODATA;
  for (int a = 0; a < 3; a++) bias[a] = acc[a] / (double)kept;
  return GD_OK;
}

/* mark still windows: per-axis SD below the limit, and the window mean close
 * to the median of the still-window means (slow constant rotation excluded) */
static gdStatus still_windows(unsigned char* mark, size_t* nwin_out, size_t* wlen_out,
                              double bias[3], double* fin, const double* xyz, size_t n,
                              double rate_hz, const gdImuSettings* s) {
  size_t w = (size_t)lround(s->still_window * rate_hz);
  if (w < 2) w = 2;
  size_t nw = n / w;
  *nwin_out = nw;
  *wlen_out = w;
  if (nw == 0) return GD_ERR_NODATA;
  double* means = gdi_malloc(3 * nw * sizeof *means);
  if (!means) return GD_ERR_NOMEM;
  size_t nstill = 0;
  for (size_t k = 0; k < nw; k++) {
    mark[k] = (unsigned char)gdi_imu_window_still(means + 3 * nstill, fin, xyz + 3 * k * w, w, s);
    nstill += mark[k];
  }
  gdStatus st = gdi_imu_still_finish(mark, nw, means, nstill, bias, s);
  gdi_free(means);
  return st;
}

gdStatus gd_imu_bias_stationary(double bias[3], size_t* n_still, const double* xyz, size_t n,
                                double rate_hz, const gdImuSettings* s) {
  return gdi_imu_bias_stationary(bias, n_still, NULL, xyz, n, rate_hz, s);
}

gdStatus gdi_imu_bias_stationary(double bias[3], size_t* n_still, int* finite, const double* xyz,
                                 size_t n, double rate_hz, const gdImuSettings* s) {
  if (!bias || !xyz || !(rate_hz > 0)) return GD_ERR_ARG;
  if (!s) s = &gd_imu_default_settings;
  if (n_still) *n_still = 0;
  size_t w = (size_t)lround(s->still_window * rate_hz);
  if (w < 2) w = 2;
  size_t nw = n / w;
  /* the samples after the last whole window (all of them when there is none)
   * are checked here, the rest in the window pass */
  double fin = 0;
  if (finite) {
    for (size_t i = 3 * nw * w; i < 3 * n; i++) fin += xyz[i] * 0.0;
    *finite = isfinite(fin);
  }
  if (nw == 0) return GD_ERR_NODATA;
  unsigned char* mark = gdi_malloc(nw);
  if (!mark) return GD_ERR_NOMEM;
  size_t nwin, wlen;
  double b[3];
  gdStatus st = still_windows(mark, &nwin, &wlen, b, &fin, xyz, n, rate_hz, s);
  if (finite) *finite = isfinite(fin);
  if (st == GD_OK) {
    size_t c = 0;
    for (size_t k = 0; k < nwin; k++) c += mark[k];
    if (n_still) *n_still = c * wlen;
    memcpy(bias, b, sizeof b);
  }
  gdi_free(mark);
  return st;
}

gdStatus gd_imu_still_mask(unsigned char* still, const double* xyz, size_t n, double rate_hz,
                           const gdImuSettings* s) {
  if (!still || !xyz || !(rate_hz > 0)) return GD_ERR_ARG;
  if (!s) s = &gd_imu_default_settings;
  memset(still, 0, n);
  size_t w = (size_t)lround(s->still_window * rate_hz);
  if (w < 2) w = 2;
  size_t nw = n / w;
  if (nw == 0) return GD_OK;
  unsigned char* mark = gdi_malloc(nw);
  if (!mark) return GD_ERR_NOMEM;
  size_t nwin, wlen;
  double b[3];
  double fin = 0;
  gdStatus st = still_windows(mark, &nwin, &wlen, b, &fin, xyz, n, rate_hz, s);
  if (st == GD_OK)
    for (size_t k = 0; k < nwin; k++)
      if (mark[k]) memset(still + k * wlen, 1, wlen);
  gdi_free(mark);
  return st == GD_ERR_NODATA ? GD_OK : st;
}

gdStatus gd_imu_bias_periodic(double bias[3], const double* xyz, const long* i0, const long* i1,
                              size_t nrange) {
  if (!bias || !xyz || (!i0 && nrange) || (!i1 && nrange)) return GD_ERR_ARG;

  /* mean rate over whole cycles */
  double acc[3] = {0};
  size_t cnt = 0;
  for (size_t r = 0; r < nrange; r++) {
    if (i0[r] < 0 || i1[r] <= i0[r]) continue;
    for (long i = i0[r]; i < i1[r]; i++)
      for (int k = 0; k < 3; k++) acc[k] += xyz[3 * i + k];
    cnt += (size_t)(i1[r] - i0[r]);
  }
  if (cnt == 0) return GD_ERR_NODATA;
  for (int k = 0; k < 3; k++) bias[k] = acc[k] / (double)cnt;
  return GD_OK;
}

gdStatus gd_imu_bias_median(double bias[3], const double* xyz, size_t n) {
  if (!bias || !xyz) return GD_ERR_ARG;
  if (n == 0) return GD_ERR_NODATA;
  double* tmp = gdi_malloc(n * sizeof *tmp);
  if (!tmp) return GD_ERR_NOMEM;
  for (int k = 0; k < 3; k++) {
    for (size_t i = 0; i < n; i++) tmp[i] = xyz[3 * i + k];
    bias[k] = median_inplace(tmp, n);
  }
  gdi_free(tmp);
  return GD_OK;
}

void gd_imu_project(double* w, const double* xyz, size_t n, const double axis[3],
                    const double bias[3]) {
  double b0 = bias ? bias[0] : 0, b1 = bias ? bias[1] : 0, b2 = bias ? bias[2] : 0;
  for (size_t i = 0; i < n; i++)
    w[i] = axis[0] * (xyz[3 * i] - b0) + axis[1] * (xyz[3 * i + 1] - b1) +
           axis[2] * (xyz[3 * i + 2] - b2);
}
