/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: virtual gyroscopes from segment angles — orientation of each
 * segment as a rotation matrix per sample, body angular velocity from the
 * log map of consecutive rotations, then sensor orientation, bias, bias
 * random walk and white noise (deterministic generator). */
#include "gaitdyn/gyro/virtual_imu.h"

#include <math.h>
#include <string.h>


const gdVirtualImuSettings gd_virtual_imu_default_settings = {
    .rotvec = {0, 0, 0},
    .noise_sd = 0.7 * GD_PI / 180.0,
    .bias = {0, 0, 0},
    .bias_walk = 0.0,
    .abduction_amp = 5.0 * GD_PI / 180.0,
    .axial_amp = 8.0 * GD_PI / 180.0,
    .stride_hz = 0.9,
    .seed = 1,
};

/* ------------------------------------------------------------------------ */
/* small rotation helpers (row-major 3×3) */

static void matmul(double C[9], const double A[9], const double B[9]) {
  double T[9];
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++) T[3 * r + c] = A[3 * r] * B[c] + A[3 * r + 1] * B[3 + c] + A[3 * r + 2] * B[6 + c];
  memcpy(C, T, sizeof T);
}

/* C = Aᵀ B */
static void matmul_tn(double C[9], const double A[9], const double B[9]) {
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++) C[3 * r + c] = A[r] * B[c] + A[3 + r] * B[3 + c] + A[6 + r] * B[6 + c];
}

static void rot_axis(double R[9], int axis, double a) {
  double c = cos(a), s = sin(a);
  memset(R, 0, 9 * sizeof *R);
  int i = (axis + 1) % 3, j = (axis + 2) % 3;
  R[3 * axis + axis] = 1;
  R[3 * i + i] = c, R[3 * i + j] = -s;
  R[3 * j + i] = s, R[3 * j + j] = c;
}

void gd_virtual_imu_rotation(double R[9], const double v[3]) {
  /* Rodrigues: R = I + sin θ K + (1 − cos θ) K² */
  double th = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (th < 1e-15) {
    memcpy(R, I, sizeof I);
    return;
  }
  double k[3] = {v[0] / th, v[1] / th, v[2] / th};
  double K[9] = {0, -k[2], k[1], k[2], 0, -k[0], -k[1], k[0], 0}, K2[9];
  matmul(K2, K, K);
  for (int i = 0; i < 9; i++) R[i] = I[i] + sin(th) * K[i] + (1 - cos(th)) * K2[i];
}

/* rotation vector of R (log map) */
static void rot_log(double v[3], const double R[9]) {
  double c = 0.5 * (R[0] + R[4] + R[8] - 1.0);
  if (c > 1) c = 1;
  if (c < -1) c = -1;
  double th = acos(c);
  double w[3] = {0.5 * (R[7] - R[5]), 0.5 * (R[2] - R[6]), 0.5 * (R[3] - R[1])};
  double f = th < 1e-8 ? 1.0 : th / sin(th);
  for (int k = 0; k < 3; k++) v[k] = f * w[k];
}

/* ------------------------------------------------------------------------ */
/* deterministic noise: xorshift64* and Box-Muller */

typedef struct rng {
  unsigned long long s;
} rng;

static double rng_uniform(rng* r) {
  r->s ^= r->s >> 12, r->s ^= r->s << 25, r->s ^= r->s >> 27;
  unsigned long long x = r->s * 2685821657736338717ULL;
  return ((double)(x >> 11) + 0.5) / 9007199254740992.0;
}

static double rng_normal(rng* r) {
  double u = rng_uniform(r), v = rng_uniform(r);
  return sqrt(-2.0 * log(u)) * cos(2.0 * GD_PI * v);
}

/* ------------------------------------------------------------------------ */

void gd_virtual_imu_segment_angle(double* theta, const double* px, const double* py,
                                  const double* dx, const double* dy, size_t n) {
  double prev = NAN;
  for (size_t i = 0; i < n; i++) {
    /* forward angle of the distal end from the downward vertical */
    double a = atan2(dx[i] - px[i], py[i] - dy[i]);
    if (!isfinite(a)) {
      theta[i] = NAN;
      continue;
    }
    /* unwrap against the last finite value */
    if (isfinite(prev)) a += 2.0 * GD_PI * round((prev - a) / (2.0 * GD_PI));
    theta[i] = prev = a;
  }
}

void gd_virtual_imu_axis(double axis[3], const gdVirtualImuSettings* s) {
  double R[9];
  gd_virtual_imu_rotation(R, s ? s->rotvec : gd_virtual_imu_default_settings.rotvec);
  axis[0] = R[2], axis[1] = R[5], axis[2] = R[8];
}

/* orientation of a free segment at sample i */
static void seg_rot(double R[9], double theta, double t, const gdVirtualImuSettings* s) {
  double w = 2.0 * GD_PI * s->stride_hz;
  double abd = s->abduction_amp * sin(w * t);
  double ax = s->axial_amp * (sin(w * t + 1.0) + 0.3 * sin(2.0 * w * t + 0.4));
  double A[9], B[9], C[9];
  rot_axis(A, 2, theta);
  rot_axis(B, 0, abd);
  rot_axis(C, 1, ax);
  matmul(R, A, B);
  matmul(R, R, C);
}

/* body rates from a rotation sequence given by a callback, then sensor output */
typedef void (*rot_fn)(double R[9], size_t i, const void* ctx);

static void body_rates(double* xyz, size_t n, double rate_hz, rot_fn f, const void* ctx,
                       const gdVirtualImuSettings* s) {
  double Rs[9];
  gd_virtual_imu_rotation(Rs, s->rotvec);
  rng r = {.s = 0x9E3779B97F4A7C15ULL ^ (unsigned long long)(s->seed * 0x100000001B3ULL + 1)};
  double drift[3] = {0, 0, 0};
  double dt = 1.0 / rate_hz;
  double sw = s->bias_walk * sqrt(dt);
  for (size_t i = 0; i < n; i++) {
    /* central difference of the rotations (one-sided at the ends) */
    size_t a = i > 0 ? i - 1 : 0, b = i + 1 < n ? i + 1 : n - 1;
    double Ra[9], Rb[9], D[9], v[3];
    f(Ra, a, ctx);
    f(Rb, b, ctx);
    matmul_tn(D, Ra, Rb);
    rot_log(v, D);
    double h = (double)(b - a) * dt;
    double wb[3] = {v[0] / h, v[1] / h, v[2] / h};
    /* sensor frame, bias, drift and noise */
    for (int k = 0; k < 3; k++) {
      drift[k] += sw * rng_normal(&r);
      xyz[3 * i + k] = Rs[3 * k] * wb[0] + Rs[3 * k + 1] * wb[1] + Rs[3 * k + 2] * wb[2] +
                       s->bias[k] + drift[k] + s->noise_sd * rng_normal(&r);
    }
  }
}

typedef struct seg_ctx {
  const double* theta;
  double rate_hz;
  const gdVirtualImuSettings* s;
} seg_ctx;

static void seg_cb(double R[9], size_t i, const void* ctx) {
  const seg_ctx* c = ctx;
  seg_rot(R, c->theta[i], (double)i / c->rate_hz, c->s);
}

typedef struct leg_ctx {
  const double* tt;
  const double* ts;
  double rate_hz;
  const gdVirtualImuSettings* s;
} leg_ctx;

static void shank_cb(double R[9], size_t i, const void* ctx) {
  const leg_ctx* c = ctx;
  double K[9];
  seg_rot(R, c->tt[i], (double)i / c->rate_hz, c->s);
  rot_axis(K, 2, c->ts[i] - c->tt[i]);
  matmul(R, R, K);
}

static void thigh_cb(double R[9], size_t i, const void* ctx) {
  const leg_ctx* c = ctx;
  seg_rot(R, c->tt[i], (double)i / c->rate_hz, c->s);
}

gdStatus gd_virtual_imu_make(double* xyz, const double* theta, size_t n, double rate_hz,
                             const gdVirtualImuSettings* s) {
  if (!xyz || !theta || !(rate_hz > 0) || n < 2) return GD_ERR_ARG;
  if (!s) s = &gd_virtual_imu_default_settings;
  for (size_t i = 0; i < n; i++)
    if (!isfinite(theta[i])) return GD_ERR_NONFINITE;
  seg_ctx c = {theta, rate_hz, s};
  body_rates(xyz, n, rate_hz, seg_cb, &c, s);
  return GD_OK;
}

gdStatus gd_virtual_imu_make_leg(double* thigh_xyz, double* shank_xyz, const double* theta_t,
                                 const double* theta_s, size_t n, double rate_hz,
                                 const gdVirtualImuSettings* st_thigh,
                                 const gdVirtualImuSettings* st_shank) {
  if (!thigh_xyz || !shank_xyz || !theta_t || !theta_s || !(rate_hz > 0) || n < 2) return GD_ERR_ARG;
  if (!st_thigh) st_thigh = &gd_virtual_imu_default_settings;
  if (!st_shank) st_shank = &gd_virtual_imu_default_settings;
  for (size_t i = 0; i < n; i++)
    if (!isfinite(theta_t[i]) || !isfinite(theta_s[i])) return GD_ERR_NONFINITE;
  leg_ctx c = {theta_t, theta_s, rate_hz, st_thigh};
  body_rates(thigh_xyz, n, rate_hz, thigh_cb, &c, st_thigh);
  body_rates(shank_xyz, n, rate_hz, shank_cb, &c, st_shank);
  return GD_OK;
}
