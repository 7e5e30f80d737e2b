/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: absolute segment angles from the accelerometer's gravity
 * direction (include/gaitdyn/gyro/anchor.h; derivation in
 * docs/stride-length.md §8). */
#include "gaitdyn/gyro/anchor.h"

#include <math.h>
#include <string.h>

#include "gaitdyn/gyro/spatial.h"
#include "core/internal.h"

const gdAnchorAccSettings gd_anchor_acc_default_settings = {
    .method = GD_ANCHOR_ACC_STRIDE,
    .gravity = 9.80665,
    .static_max_dev = 0.3,
    .static_max_rate = 1.0,
    .static_max_accel = 2.0,
    .static_min_samples = 3,
};

const char* gd_anchor_acc_method_str(gdAnchorAccMethod m) {
  switch (m) {
    case GD_ANCHOR_ACC_STRIDE:
      return "stride";
    case GD_ANCHOR_ACC_STATIC:
      return "static";
    default:
      return "?";
  }
}

static double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

gdStatus gd_anchor_acc_basis(double e1[3], double e2[3], const double axis[3]) {
  if (!e1 || !e2 || !axis) return GD_ERR_ARG;
  double nn = dot3(axis, axis);
  if (!isfinite(nn) || !(nn > 0.81 && nn < 1.21)) return GD_ERR_ARG;
  double j[3] = {axis[0], axis[1], axis[2]};
  double in = 1.0 / sqrt(nn);
  for (int k = 0; k < 3; k++) j[k] *= in;
  /* the sensor axis least aligned with j: y, then x, then z on ties */
  static const int order[3] = {1, 0, 2};
  int best = order[0];
  for (int q = 1; q < 3; q++)
    if (fabs(j[order[q]]) < fabs(j[best])) best = order[q];
  double u[3] = {0.0, 0.0, 0.0};
  u[best] = 1.0;
  double p = dot3(u, j);
  for (int k = 0; k < 3; k++) u[k] -= p * j[k];
  double un = sqrt(dot3(u, u));
  for (int k = 0; k < 3; k++) e2[k] = u[k] / un;
  /* e1 = e2 × j */
  e1[0] = e2[1] * j[2] - e2[2] * j[1];
  e1[1] = e2[2] * j[0] - e2[0] * j[2];
  e1[2] = e2[0] * j[1] - e2[1] * j[0];
  return GD_OK;
}

gdStatus gd_anchor_acc_inclination(double* alpha, double* mag, const double* acc3, size_t n,
                                   const double axis[3]) {
  if (!alpha || !acc3) return GD_ERR_ARG;
  double e1[3], e2[3];
  GD_TRY(gd_anchor_acc_basis(e1, e2, axis));
  for (size_t i = 0; i < n; i++) {
    const double* f = acc3 + 3 * i;
    alpha[i] = atan2(dot3(f, e1), dot3(f, e2));
    if (mag) mag[i] = sqrt(dot3(f, f));
  }
  return GD_OK;
}

/* in-plane components (f·e1, f·e2) of sample i */
static void plane(double v[2], const double* acc3, size_t i, const double e1[3],
                  const double e2[3]) {
  v[0] = dot3(acc3 + 3 * i, e1);
  v[1] = dot3(acc3 + 3 * i, e2);
}

/* v turned by φ (x towards y): sensor frame -> world */
static void turn(double out[2], const double v[2], double phi) {
  double c = cos(phi), s = sin(phi);
  out[0] = c * v[0] - s * v[1];
  out[1] = s * v[0] + c * v[1];
}

/* in-plane specific force at time t by linear interpolation of the samples */
static void plane_at(double v[2], const double* acc3, size_t n, double t0, double rate_hz,
                     double t, const double e1[3], const double e2[3]) {
  double u = (t - t0) * rate_hz, fi = floor(u);
  if (fi < 0.0) fi = 0.0;
  if (fi > (double)(n - 2)) fi = (double)(n - 2);
  size_t i = (size_t)fi;
  double f = u - fi, a[2], b[2];
  plane(a, acc3, i, e1, e2);
  plane(b, acc3, i + 1, e1, e2);
  v[0] = a[0] + f * (b[0] - a[0]);
  v[1] = a[1] + f * (b[1] - a[1]);
}

gdStatus gd_anchor_acc_stride(double* c, size_t* nused, const double* w, const double* acc3,
                              size_t n, double t0, double rate_hz, const double axis[3], double hs,
                              double nhs, int detrend, const gdAnchorAccSettings* s) {
  if (!c || !w || !acc3 || !axis || n < 3 || !(rate_hz > 0.0) || !isfinite(t0) || !(hs < nhs))
    return GD_ERR_ARG;
  if (!s) s = &gd_anchor_acc_default_settings;
  if (!(s->method == GD_ANCHOR_ACC_STRIDE || s->method == GD_ANCHOR_ACC_STATIC) ||
      !(s->gravity > 0.0) || !(s->static_max_dev >= 0.0) || !(s->static_max_rate >= 0.0) ||
      !(s->static_max_accel >= 0.0))
    return GD_ERR_ARG;
  *c = NAN;
  if (nused) *nused = 0;
  double h = 1.0 / rate_hz, tend = t0 + (double)(n - 1) * h;
  if (hs < t0 - 1e-9 * h || nhs > tend + 1e-9 * h) return GD_ERR_ARG;
  double e1[3], e2[3];
  GD_TRY(gd_anchor_acc_basis(e1, e2, axis));
  /* samples of the stride, and one more on each side for the slopes and the ends */
  size_t a = (size_t)ceil((hs - t0) * rate_hz - 1e-9);
  size_t b = (size_t)floor((nhs - t0) * rate_hz + 1e-9);
  if (b >= n) b = n - 1;
  size_t lo = a > 0 ? a - 1 : 0, hi = b + 1 < n ? b + 1 : n - 1;
  for (size_t i = lo; i <= hi; i++)
    if (!isfinite(w[i]) || !isfinite(acc3[3 * i]) || !isfinite(acc3[3 * i + 1]) ||
        !isfinite(acc3[3 * i + 2]))
      return GD_ERR_NONFINITE;
  /* ψ at the stride's samples: spatial.h's drift-free angle on the sub-signal lo..hi
   * (the same quadrature and slopes inside the stride) */
  size_t m = hi - lo + 1;
  double* psi = gdi_malloc(m * sizeof *psi);
  if (!psi) return GD_ERR_NOMEM;
  for (size_t i = 0; i < m; i++) psi[i] = NAN;
  double t0s = t0 + (double)lo * h, mean_rate = 0.0;
  gdStatus rc = gd_spatial_angle(psi, &mean_rate, w + lo, m, t0s, rate_hz, hs, nhs, detrend);
  if (rc != GD_OK) {
    gdi_free(psi);
    return rc;
  }
  if (s->method == GD_ANCHOR_ACC_STRIDE) {
    /* ∫ R(ψ) f dt over [hs, nhs] by the trapezoid over hs, the samples, nhs */
    double psi_end = detrend ? 0.0 : gd_spatial_integral(w + lo, m, t0s, rate_hz, hs, nhs);
    double sx = 0.0, sy = 0.0, tp = hs, vp[2], v[2], f[2];
    plane_at(vp, acc3, n, t0, rate_hz, hs, e1, e2); /* ψ(hs) = 0 */
    size_t used = 0;
    for (size_t i = a; i <= b + 1; i++) {
      double ti;
      if (i <= b && i - lo < m && isfinite(psi[i - lo])) {
        ti = t0 + (double)i * h;
        plane(f, acc3, i, e1, e2);
        turn(v, f, psi[i - lo]);
        used++;
      } else {
        ti = nhs;
        plane_at(f, acc3, n, t0, rate_hz, nhs, e1, e2);
        turn(v, f, psi_end);
        i = b + 1;
      }
      sx += 0.5 * (ti - tp) * (vp[0] + v[0]);
      sy += 0.5 * (ti - tp) * (vp[1] + v[1]);
      tp = ti;
      vp[0] = v[0];
      vp[1] = v[1];
    }
    /* R(c)·u points up: c = atan2(u_x, u_y); u must be about g, not a degenerate mean */
    double T = nhs - hs, ux = sx / T, uy = sy / T;
    if (sqrt(ux * ux + uy * uy) > 0.25 * s->gravity) {
      *c = atan2(ux, uy);
      if (nused) *nused = used;
    }
  } else {
    /* circular mean of α − ψ over the quasi-static samples */
    double ss = 0.0, sc = 0.0;
    size_t used = 0;
    for (size_t i = a; i <= b; i++) {
      double p = psi[i - lo];
      if (!isfinite(p)) continue;
      const double* fv = acc3 + 3 * i;
      double mag = sqrt(dot3(fv, fv));
      double dw = i > 0 && i + 1 < n ? 0.5 * (w[i + 1] - w[i - 1]) * rate_hz
                                     : (i > 0 ? (w[i] - w[i - 1]) : (w[i + 1] - w[i])) * rate_hz;
      if (fabs(mag - s->gravity) > s->static_max_dev || fabs(w[i]) > s->static_max_rate ||
          fabs(dw) > s->static_max_accel)
        continue;
      double al = atan2(dot3(fv, e1), dot3(fv, e2));
      ss += sin(al - p);
      sc += cos(al - p);
      used++;
    }
    if (used >= s->static_min_samples && used > 0) {
      *c = atan2(ss, sc);
      if (nused) *nused = used;
    }
  }
  gdi_free(psi);
  return GD_OK;
}

gdStatus gd_anchor_acc_offset(double* delta, size_t* nused, const double* c_acc, const double* ref,
                              size_t n) {
  if (!delta || (n && (!c_acc || !ref))) return GD_ERR_ARG;
  *delta = NAN;
  if (nused) *nused = 0;
  double ss = 0.0, sc = 0.0;
  size_t used = 0;
  for (size_t k = 0; k < n; k++) {
    if (!isfinite(c_acc[k]) || !isfinite(ref[k])) continue;
    ss += sin(c_acc[k] - ref[k]);
    sc += cos(c_acc[k] - ref[k]);
    used++;
  }
  if (!used) return GD_ERR_NODATA;
  *delta = atan2(ss, sc);
  if (nused) *nused = used;
  return GD_OK;
}
