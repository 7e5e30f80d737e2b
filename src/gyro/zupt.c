/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: foot-IMU stride length by zero-velocity-update strapdown
 * integration (include/gaitdyn/gyro/zupt.h). */
#include "gaitdyn/gyro/zupt.h"
#include "gaitdyn/gyro/gait_read.h"

#include <math.h>
#include <string.h>

#include "core/internal.h"

const gdZuptSettings gd_zupt_default_settings = {
    .window = 0.1,
    .gravity = 9.80665,
    .max_stride_time = 2.5,
};

/* the centre sample of the window of w samples in [a, b] with the least Σ|ω|²; -1 if none */
static long quietest(const double* gyr, long a, long b, long w) {
  if (b - a + 1 < w) return -1;
  double e = 0, best = INFINITY;
  long at = -1;
  for (long i = a; i <= b; i++) {
    const double* g = gyr + 3 * i;
    e += g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
    if (i - a >= w) {
      const double* h = gyr + 3 * (i - w);
      e -= h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
    }
    if (i - a >= w - 1 && e < best) best = e, at = i - w / 2;
  }
  return at;
}

/* R (row-major 3×3) that turns the unit vector u onto +z (a level start, yaw free) */
static void level(double R[9], const double f[3]) {
  double n = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  double u[3] = {f[0] / n, f[1] / n, f[2] / n};
  /* axis u × z, angle acos(u·z) */
  double ax[3] = {u[1], -u[0], 0.0}, s = hypot(ax[0], ax[1]), c = u[2];
  if (s < 1e-12) {
    double sg = c > 0 ? 1.0 : -1.0;
    double I[9] = {1, 0, 0, 0, sg, 0, 0, 0, sg};
    memcpy(R, I, sizeof I);
    return;
  }
  double k[3] = {ax[0] / s, ax[1] / s, 0.0}, v = 1.0 - c;
  R[0] = c + k[0] * k[0] * v, R[1] = k[0] * k[1] * v - k[2] * s, R[2] = k[0] * k[2] * v + k[1] * s;
  R[3] = k[1] * k[0] * v + k[2] * s, R[4] = c + k[1] * k[1] * v, R[5] = k[1] * k[2] * v - k[0] * s;
  R[6] = k[2] * k[0] * v - k[1] * s, R[7] = k[2] * k[1] * v + k[0] * s, R[8] = c + k[2] * k[2] * v;
}

/* R ← R·exp([w dt]×) (body-frame rate), Rodrigues; re-orthonormalised by the exact rotation */
static void propagate(double R[9], const double w[3], double dt) {
  double th = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) * dt;
  if (th < 1e-15) return;
  double k[3] = {w[0] * dt / th, w[1] * dt / th, w[2] * dt / th}, c = cos(th), s = sin(th),
         v = 1 - c;
  double E[9] = {c + k[0] * k[0] * v,        k[0] * k[1] * v - k[2] * s, k[0] * k[2] * v + k[1] * s,
                 k[1] * k[0] * v + k[2] * s, c + k[1] * k[1] * v,        k[1] * k[2] * v - k[0] * s,
                 k[2] * k[0] * v - k[1] * s, k[2] * k[1] * v + k[0] * s, c + k[2] * k[2] * v};
  double P[9];
  for (int r = 0; r < 3; r++)
    for (int q = 0; q < 3; q++)
      P[3 * r + q] = R[3 * r] * E[q] + R[3 * r + 1] * E[3 + q] + R[3 * r + 2] * E[6 + q];
  memcpy(R, P, sizeof P);
}

/* rotation matrix of angle th about the unit axis k (row-major) */
static void axis_angle(double E[9], const double k[3], double th) {
  double c = cos(th), s = sin(th), v = 1 - c;
  E[0] = c + k[0] * k[0] * v, E[1] = k[0] * k[1] * v - k[2] * s, E[2] = k[0] * k[2] * v + k[1] * s;
  E[3] = k[1] * k[0] * v + k[2] * s, E[4] = c + k[1] * k[1] * v, E[5] = k[1] * k[2] * v - k[0] * s;
  E[6] = k[2] * k[0] * v - k[1] * s, E[7] = k[2] * k[1] * v + k[0] * s, E[8] = c + k[2] * k[2] * v;
}

/* mean specific force over the w-sample window centred on c */
static void mean_force(double f[3], const double* acc, long c, long w) {
  f[0] = f[1] = f[2] = 0;
  for (long i = c - w / 2; i <= c + w / 2; i++)
    for (int k = 0; k < 3; k++) f[k] += acc[3 * i + k];
}

/* integrate from sample a to b (both zero-velocity instants); d = displacement,
 * *vend = |v(b)| before the de-drift, *tilt = the attitude error found at b,
 * *yaw = the heading change from a to b, rad */
static void integrate(double d[3], double* vend, double* tilt, double* yaw, const double* gyr,
                      const double* acc, long a, long b, long w, double rate, double g) {
  double dt = 1.0 / rate, f[3], R0[9];
  /* start level from the mean specific force around a (yaw free) */
  mean_force(f, acc, a, w);
  level(R0, f);
  /* the attitude at b by the gyroscope alone; the foot is at rest there too,
   * so the accelerometer says where up is: the tilt between the two is the
   * gyroscope's attitude drift, removed linearly in time (about the axis
   * that carries the propagated up onto the measured one) */
  double R[9];
  memcpy(R, R0, sizeof R);
  for (long i = a; i < b; i++) {
    double wm[3];
    for (int k = 0; k < 3; k++) wm[k] = 0.5 * (gyr[3 * i + k] + gyr[3 * (i + 1) + k]);
    propagate(R, wm, dt);
  }
  mean_force(f, acc, b, w);
  double nf = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]), u[3];
  for (int r = 0; r < 3; r++)
    u[r] = (R[3 * r] * f[0] + R[3 * r + 1] * f[1] + R[3 * r + 2] * f[2]) / nf;
  double kx = u[1], ky = -u[0], sk = hypot(kx, ky); /* u × z */
  double kax[3] = {sk > 0 ? kx / sk : 1.0, sk > 0 ? ky / sk : 0.0, 0.0};
  double th = atan2(sk, u[2]);
  *tilt = th;
  /* two passes: the velocity's end value, then the position with its linear trend removed */
  double vend_v[3] = {0, 0, 0};
  for (int pass = 0; pass < 2; pass++) {
    double Rp[9], vv[3] = {0, 0, 0}, p[3] = {0, 0, 0}, vprev[3] = {0, 0, 0}, aw_prev[3] = {0, 0, 0};
    memcpy(Rp, R0, sizeof R0);
    for (long i = a; i <= b; i++) {
      double frac = (double)(i - a) / (double)(b - a), C[9], Rc[9];
      axis_angle(C, kax, frac * th);
      for (int r = 0; r < 3; r++)
        for (int q = 0; q < 3; q++)
          Rc[3 * r + q] = C[3 * r] * Rp[q] + C[3 * r + 1] * Rp[3 + q] + C[3 * r + 2] * Rp[6 + q];
      const double* fi = acc + 3 * i;
      double aw[3];
      for (int r = 0; r < 3; r++)
        aw[r] = Rc[3 * r] * fi[0] + Rc[3 * r + 1] * fi[1] + Rc[3 * r + 2] * fi[2];
      aw[2] -= g;
      if (i > a) {
        for (int k = 0; k < 3; k++) vv[k] += 0.5 * (aw[k] + aw_prev[k]) * dt;
        if (pass == 1)
          for (int k = 0; k < 3; k++) {
            double vc = vv[k] - frac * vend_v[k];
            p[k] += 0.5 * (vc + vprev[k]) * dt;
            vprev[k] = vc;
          }
      }
      memcpy(aw_prev, aw, sizeof aw);
      if (i < b) {
        double wm[3];
        for (int k = 0; k < 3; k++) wm[k] = 0.5 * (gyr[3 * i + k] + gyr[3 * (i + 1) + k]);
        propagate(Rp, wm, dt);
      }
    }
    if (pass == 0) {
      memcpy(vend_v, vv, sizeof vv);
      *vend = sqrt(vv[0] * vv[0] + vv[1] * vv[1] + vv[2] * vv[2]);
    } else {
      memcpy(d, p, sizeof p);
    }
  }
  /* heading change: the corrected end attitude is level, so C·R·R0ᵀ turns about the vertical */
  double C[9], Rc[9];
  axis_angle(C, kax, th);
  for (int r = 0; r < 3; r++)
    for (int q = 0; q < 3; q++)
      Rc[3 * r + q] = C[3 * r] * R[q] + C[3 * r + 1] * R[3 + q] + C[3 * r + 2] * R[6 + q];
  /* (Rc·R0ᵀ)[1][0] and [0][0] */
  double m10 = Rc[3] * R0[0] + Rc[4] * R0[1] + Rc[5] * R0[2],
         m00 = Rc[0] * R0[0] + Rc[1] * R0[1] + Rc[2] * R0[2];
  *yaw = atan2(m10, m00);
}

gdStatus gd_zupt_strides(gdZuptStride* res, const gdStride* st, size_t nst, const double* gyr,
                         const double* acc, size_t n, double t0, double rate_hz,
                         const gdZuptSettings* s) {
  if (!s) s = &gd_zupt_default_settings;
  if (!res || (!st && nst) || !gyr || !acc || n < 2 || !(rate_hz > 0) || !(s->window > 0) ||
      !(s->gravity > 0))
    return GD_ERR_ARG;
  long w = (long)lround(s->window * rate_hz);
  if (w < 2) w = 2;
  for (size_t j = 0; j < nst; j++) {
    gdZuptStride* r = &res[j];
    r->zv_start = r->zv_end = r->length = r->velocity = r->height = r->end_velocity = NAN;
    r->tilt = r->heading_change = NAN;
    /* the next stride of this foot: its HS is this one's next HS */
    const gdStride* nx = NULL;
    for (size_t q = 0; q < nst && !nx; q++)
      if (st[q].hs_time == st[j].next_hs_time && q != j) nx = &st[q];
    if (!nx || st[j].next_hs_time - st[j].hs_time > s->max_stride_time) continue;
    long a0 = (long)ceil((st[j].hs_time - t0) * rate_hz),
         a1 = (long)floor((st[j].to_time - t0) * rate_hz);
    long b0 = (long)ceil((nx->hs_time - t0) * rate_hz),
         b1 = (long)floor((nx->to_time - t0) * rate_hz);
    if (a0 < w || b1 + w >= (long)n) continue;
    long za = quietest(gyr, a0, a1, w), zb = quietest(gyr, b0, b1, w);
    if (za < w || zb < 0 || zb <= za || zb + w / 2 >= (long)n) continue;
    for (long i = za - w / 2; i <= zb + w / 2; i++)
      for (int k = 0; k < 3; k++)
        if (!isfinite(gyr[3 * i + k]) || !isfinite(acc[3 * i + k])) return GD_ERR_NONFINITE;
    double d[3], vend = NAN, tilt = NAN, yaw = NAN;
    integrate(d, &vend, &tilt, &yaw, gyr, acc, za, zb, w, rate_hz, s->gravity);
    r->tilt = tilt;
    r->heading_change = yaw;
    r->zv_start = t0 + (double)za / rate_hz;
    r->zv_end = t0 + (double)zb / rate_hz;
    r->length = hypot(d[0], d[1]);
    r->height = d[2];
    r->velocity = r->length / (r->zv_end - r->zv_start);
    r->end_velocity = vend;
  }
  return GD_OK;
}

gdStatus gd_zupt_gait(gdSpatial* res, size_t* count, const gdGaitResult* r,
                      const gdGaitRecording* rec, const gdZuptSettings* s) {
  if (count) *count = 0;
  if (!res || !r || !rec) return GD_ERR_ARG;
  const gdGaitInput* in = &rec->in;
  gdStatus st = GD_OK;
  size_t measured = 0, n = r->n;
  for (int side = 0; side < 2 && st == GD_OK; side++) {
    const double* acc = rec->acc[side][GD_FOOT];
    /* a leg with a thigh and a shank has its stride length from them (spatial.h); the others, with
     * a 3-axis foot IMU, from the foot over the leg's strides, whichever sensor timed them */
    if (r->w[side][GD_THIGH] || !r->w[side][GD_FOOT] || in->naxes[side][GD_FOOT] != 3 || !acc ||
        rec->acc_naxes[side][GD_FOOT] != 3)
      continue;
    gdStride* fs = gdi_malloc((r->nst + 1) * sizeof *fs);
    size_t* at = gdi_malloc((r->nst + 1) * sizeof *at);
    gdZuptStride* zr = gdi_malloc((r->nst + 1) * sizeof *zr);
    double* g = gdi_malloc(3 * n * sizeof *g);
    if (!fs || !at || !zr || !g) st = GD_ERR_NOMEM;
    size_t m = 0;
    for (size_t j = 0; st == GD_OK && j < r->nst; j++)
      if (r->st[j].side == side) fs[m] = r->st[j], at[m++] = j;
    for (size_t i = 0; st == GD_OK && i < 3 * n; i++)
      g[i] = in->gyro[side][GD_FOOT][i] - r->sensor[side][GD_FOOT].bias[i % 3];
    if (st == GD_OK) st = gd_zupt_strides(zr, fs, m, g, acc, n, r->t0, r->rate_hz, s);
    for (size_t q = 0; st == GD_OK && q < m; q++) {
      res[at[q]].stride_length = zr[q].length;
      res[at[q]].velocity = zr[q].length / (fs[q].next_hs_time - fs[q].hs_time);
      measured += isfinite(zr[q].length);
    }
    gdi_free(fs), gdi_free(at), gdi_free(zr), gdi_free(g);
  }
  if (count) *count = measured;
  return st;
}
