/* SPDX-License-Identifier: GPL-3.0-or-later */
/* anchor.h: absolute segment angles from the accelerometer's gravity
 * direction, and the accelerometer columns of the gyroscope CSV reader.
 *
 * Hand-made cases: a segment at a known constant tilt (noise, any sensor
 * axis); a segment rotating about a fixed pivot with exactly known
 * centripetal and tangential acceleration (the stride mean is exact over a
 * period; the inclinometer needs its quasi-static selection on a window).
 * Walker comparison (synth.h, exact truth): absolute angles at heel strike
 * and the stride length of spatial.h's FK/BOTH geometry with (a) the knee and
 * leg-line anchors, (b) the accelerometer anchors (stride mean, quasi-static),
 * on the footless and the human-like walker, 3 speeds × 4 seeds, realistic
 * sensor errors. The stride lengths use a copy of spatial.c's stance formula,
 * checked against gd_spatial_compute to 1e-9 m with the anchors of (a).
 * Reader: m_s2 and g columns, resampling with the gyroscopes, wrong unit
 * suffix, NaN run, out-of-range value, m/s^2 in a g column, an accelerometer
 * without its gyroscope (accepted, noted), files without accelerometers.
 * Environment (comparison variants, docs/stride-length.md §8): GD_ANCHOR_NOISEFREE=1
 * perfect sensors, GD_ANCHOR_HZ=1000 another sample rate, GD_ANCHOR_ORACLE=1 the
 * offsets from the true angles (a perfect standing calibration). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/gyro/anchor.h"
#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_read.h"
#include "gaitdyn/gyro/imu.h"
#include "gaitdyn/gyro/spatial.h"
#include "gaitdyn/gyro/synth.h"
#include "test.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define DEG (M_PI / 180.0)
#define G0 9.80665

/* simple reproducible normal noise (Box-Muller on an LCG) */
static unsigned long long rng_state = 12345;
static double urand(void) {
  rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
  return ((double)(rng_state >> 11) + 0.5) / 9007199254740992.0;
}
static double nrand(void) { return sqrt(-2.0 * log(urand())) * cos(2.0 * M_PI * urand()); }

static double wrap(double a) { return atan2(sin(a), cos(a)); }

/* 3×3 rotation matrix of a rotation vector (row-major), and Qᵀ v */
static void rotvec(double R[9], const double v[3]) {
  double th = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  double k[3] = {1, 0, 0};
  if (th > 0) k[0] = v[0] / th, k[1] = v[1] / th, k[2] = v[2] / th;
  double c = cos(th), s = sin(th), C = 1 - c;
  double M[9] = {c + k[0] * k[0] * C,        k[0] * k[1] * C - k[2] * s, k[0] * k[2] * C + k[1] * s,
                 k[1] * k[0] * C + k[2] * s, c + k[1] * k[1] * C,        k[1] * k[2] * C - k[0] * s,
                 k[2] * k[0] * C - k[1] * s, k[2] * k[1] * C + k[0] * s, c + k[2] * k[2] * C};
  memcpy(R, M, sizeof M);
}
static void mul_t(double out[3], const double R[9], const double v[3]) {
  for (int i = 0; i < 3; i++) out[i] = R[0 + i] * v[0] + R[3 + i] * v[1] + R[6 + i] * v[2];
}

/* ------------------------------------------------------------------------ */
/* hand-made cases */

static void test_basis(void) {
  double e1[3], e2[3], z[3] = {0, 0, 1};
  GD_CHECK(gd_anchor_acc_basis(e1, e2, z) == GD_OK);
  /* j = z: e2 = y, e1 = y × z = x, so α is the forward tilt itself */
  GD_CHECK_NEAR(e2[1], 1.0, 1e-15);
  GD_CHECK_NEAR(e1[0], 1.0, 1e-15);
  double bad[3] = {0, 0, 0}, nan3[3] = {NAN, 0, 1};
  GD_CHECK(gd_anchor_acc_basis(e1, e2, bad) == GD_ERR_ARG);
  GD_CHECK(gd_anchor_acc_basis(e1, e2, nan3) == GD_ERR_ARG);
  /* any axis: orthonormal, right-handed with the axis */
  double j[3] = {0.48, -0.6, 0.64};
  GD_CHECK(gd_anchor_acc_basis(e1, e2, j) == GD_OK);
  double d12 = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
  double dj = e2[0] * j[0] + e2[1] * j[1] + e2[2] * j[2];
  double n1 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
  double c3 = e1[1] * e2[2] - e1[2] * e2[1]; /* (e1 × e2)_x = j_x */
  GD_CHECK_NEAR(d12, 0.0, 1e-15);
  GD_CHECK_NEAR(dj, 0.0, 1e-15);
  GD_CHECK_NEAR(n1, 1.0, 1e-15);
  GD_CHECK_NEAR(c3, j[0], 1e-15);
}

/* a static segment tilted forward by theta, sensor turned in plane by delta
 * and out of plane by a fixed 3-D rotation Q (its flexion axis Qᵀz), accelerometer
 * noise sd: both methods give theta + delta + κ(Q) with κ from the basis; with
 * Q = identity κ = 0 */
static void test_constant_tilt(void) {
  const size_t n = 400;
  const double hz = 100.0, theta = 0.3, delta = -0.2, sd = 0.05;
  double w[400], acc[1200];
  double Qv[2][3] = {{0, 0, 0}, {0.4, -0.7, 0.2}};
  for (int q = 0; q < 2; q++) {
    double Q[9], j[3], z[3] = {0, 0, 1};
    rotvec(Q, Qv[q]);
    mul_t(j, Q, z);
    double res[2][2];
    for (int tilt = 0; tilt < 2; tilt++) {
      double th = theta + delta + 0.25 * tilt;
      rng_state = 777;
      for (size_t i = 0; i < n; i++) {
        double fs[3] = {G0 * sin(th), G0 * cos(th), 0.0}, f[3];
        mul_t(f, Q, fs);
        for (int k = 0; k < 3; k++) acc[3 * i + k] = f[k] + sd * nrand();
        w[i] = 0.01 * nrand(); /* gyroscope noise at rest */
      }
      for (int m = 0; m < 2; m++) {
        gdAnchorAccSettings s = gd_anchor_acc_default_settings;
        s.method = m ? GD_ANCHOR_ACC_STATIC : GD_ANCHOR_ACC_STRIDE;
        double c;
        size_t used = 0;
        GD_CHECK(gd_anchor_acc_stride(&c, &used, w, acc, n, 0.0, hz, j, 0.505, 3.2, 1, &s) == GD_OK);
        GD_CHECK_MSG(used >= 269 && used <= 270, "%zu samples", used); /* 0.51 .. 3.20 s */
        res[tilt][m] = c;
        /* the noise of one sample is sd/g = 0.3°; 270 samples: 0.02° */
        if (q == 0) GD_CHECK_MSG(fabs(c - th) < 0.1 * DEG, "tilt %g: %g", th, c);
      }
    }
    /* any sensor axis: the tilt difference is exact (0.25 rad) */
    for (int m = 0; m < 2; m++)
      GD_CHECK_MSG(fabs(wrap(res[1][m] - res[0][m]) - 0.25) < 0.1 * DEG, "Q %d m %d: %g", q, m,
                   res[1][m] - res[0][m]);
  }
  /* hostile arguments */
  double c;
  double z[3] = {0, 0, 1};
  GD_CHECK(gd_anchor_acc_stride(&c, NULL, w, acc, n, 0.0, hz, z, 3.0, 2.0, 1, NULL) == GD_ERR_ARG);
  GD_CHECK(gd_anchor_acc_stride(&c, NULL, w, acc, n, 0.0, hz, z, 1.0, 9.0, 1, NULL) == GD_ERR_ARG);
  acc[3 * 150 + 1] = NAN;
  GD_CHECK(gd_anchor_acc_stride(&c, NULL, w, acc, n, 0.0, hz, z, 1.0, 2.0, 1, NULL) ==
           GD_ERR_NONFINITE);
  double d;
  GD_CHECK(gd_anchor_acc_offset(&d, NULL, NULL, NULL, 0) == GD_ERR_NODATA);
}

/* a segment turning about a fixed pivot below the sensor (the stance shank over a
 * pinned ankle): θ(t) = θ0 + A sin⁵(ωt) (nearly still around t = 0, T/2), sensor r
 * above the pivot; a = r(−θ̈ cos θ + θ̇² sin θ, −θ̈ sin θ − θ̇² cos θ), f = a + (0, g) in
 * the world, turned into the sensor frame by −θ */
static void rotating(double* w, double* acc, size_t n, double hz, double th0, double A, double om,
                     double r) {
  for (size_t i = 0; i < n; i++) {
    double t = (double)i / hz, s = sin(om * t), c = cos(om * t);
    double s3 = s * s * s;
    double th = th0 + A * s3 * s * s;
    double thd = 5.0 * A * om * s3 * s * c;
    double thdd = 5.0 * A * om * om * (4.0 * s3 * c * c - s3 * s * s);
    double ax = r * (-thdd * cos(th) + thd * thd * sin(th));
    double ay = r * (-thdd * sin(th) - thd * thd * cos(th));
    double fw[2] = {ax, ay + G0};
    /* world -> sensor: turn by −θ */
    acc[3 * i] = cos(th) * fw[0] + sin(th) * fw[1];
    acc[3 * i + 1] = -sin(th) * fw[0] + cos(th) * fw[1];
    acc[3 * i + 2] = 0.0;
    w[i] = thd;
  }
}

static void test_rotating(void) {
  enum { N = 1000 };
  static double w[N], acc[3 * N];
  const double hz = 200.0, T = 1.0, th0 = 0.1, A = 0.6, om = 2.0 * M_PI / T, r = 0.25;
  rotating(w, acc, N, hz, th0, A, om, r);
  double z[3] = {0, 0, 1};
  /* truth: the sensor's forward angle at the window start */
  double c;
  size_t used;
  /* whole periods: the stride mean is exact (trapezoid error only) */
  for (int k = 0; k < 3; k++) {
    double hs = 0.3 + 0.7 * k, nhs = hs + T;
    double s1 = sin(om * hs);
    double truth = th0 + A * pow(s1, 5.0);
    GD_CHECK(gd_anchor_acc_stride(&c, &used, w, acc, N, 0.0, hz, z, hs, nhs, 1, NULL) == GD_OK);
    GD_CHECK_MSG(fabs(c - truth) < 0.01 * DEG, "stride mean, period from %g: %g° off", hs,
                 (c - truth) / DEG);
  }
  /* a window that is not a period ([0.05, 0.45] s: the fast forward turn and the still
   * moment at t = 0.5 s cut): every sample as an inclinometer is off by degrees; the
   * quasi-static selection keeps only the near-still samples */
  gdAnchorAccSettings all = gd_anchor_acc_default_settings, sel = all;
  all.method = sel.method = GD_ANCHOR_ACC_STATIC;
  all.static_max_dev = all.static_max_rate = all.static_max_accel = 1e9;
  double hs = 0.35, nhs = 0.75, truth = th0 + A * pow(sin(om * hs), 5.0);
  double c_all, c_sel;
  size_t n_all, n_sel;
  GD_CHECK(gd_anchor_acc_stride(&c_all, &n_all, w, acc, N, 0.0, hz, z, hs, nhs, 0, &all) == GD_OK);
  GD_CHECK(gd_anchor_acc_stride(&c_sel, &n_sel, w, acc, N, 0.0, hz, z, hs, nhs, 0, &sel) == GD_OK);
  printf("rotating segment, window %.2f-%.2f s: all %zu samples %.2f° off, quasi-static %zu "
         "samples %.3f° off\n",
         hs, nhs, n_all, (c_all - truth) / DEG, n_sel, (c_sel - truth) / DEG);
  GD_CHECK_MSG(n_all == 81 && n_sel > 3 && n_sel < 40, "%zu %zu", n_all, n_sel);
  GD_CHECK_MSG(fabs(c_all - truth) > 1.0 * DEG, "%g", (c_all - truth) / DEG);
  GD_CHECK_MSG(fabs(c_sel - truth) < 0.1 * DEG, "%g", (c_sel - truth) / DEG);
  /* a window without any still sample: no quasi-static result */
  GD_CHECK(gd_anchor_acc_stride(&c, &used, w, acc, N, 0.0, hz, z, 0.15, 0.35, 0, &sel) == GD_OK);
  GD_CHECK(isnan(c) && used == 0);
}

/* ------------------------------------------------------------------------ */
/* the walker comparison */

typedef struct acc_stats {
  double se_t, se_s, se_len; /* sums of squared errors: rad², rad², relative² */
  double max_len;
  size_t n, n_len, n_acc; /* strides, with a stride length, with both accelerometer results */
} acc_stats;

/* the stance part of spatial.c (a copy: point foot, or the rolling rocker) */
static double stance_adv(double lt, double ls, double rho, double ah, double tt0, double ts0,
                         double tt1, double ts1) {
  double d = rho > 0.0 ? rho - ah : 0.0;
  return rho * (ts1 - ts0) + gd_spatial_hip_advance(lt, ls - d, tt0, ts0, tt1, ts1);
}

/* one stride's angles at t from the drift-free forward angles and the HS constants */
typedef struct sfit {
  double hs, to, nhs, mt, ms, ct, cs; /* θt = ψt + ct, θs = −ψs + cs */
  const double *wt, *ws;
} sfit;

static void angles_at(const sfit* F, size_t n, double hz, double t, double* tt, double* ts) {
  *tt = gd_spatial_integral(F->wt, n, 0.0, hz, F->hs, t) - F->mt * (t - F->hs) + F->ct;
  *ts = -(gd_spatial_integral(F->ws, n, 0.0, hz, F->hs, t) - F->ms * (t - F->hs)) + F->cs;
}

/* stride length (AUTO: BOTH, else FK) with spatial.c's geometry */
static double stride_len(const sfit* F, const sfit* fits, const int* side_of, size_t nf, int side,
                         size_t n, double hz, double lt, double ls, double rho, double ah) {
  double t0a, s0a, t1a, s1a;
  angles_at(F, n, hz, F->hs, &t0a, &s0a);
  for (size_t q = 0; q < nf; q++) {
    const sfit* G = &fits[q];
    if (side_of[q] == side || !(G->hs > F->hs && G->hs < F->to && G->to >= F->nhs)) continue;
    angles_at(F, n, hz, G->hs, &t1a, &s1a);
    double own = stance_adv(lt, ls, rho, ah, t0a, s0a, t1a, s1a);
    double a0, b0;
    angles_at(G, n, hz, G->hs, &a0, &b0);
    angles_at(G, n, hz, F->nhs, &t1a, &s1a);
    return own + stance_adv(lt, ls, rho, ah, a0, b0, t1a, s1a);
  }
  double th = F->hs + 0.5 * (F->nhs - F->hs);
  if (th > F->to) return NAN;
  angles_at(F, n, hz, th, &t1a, &s1a);
  return 2.0 * stance_adv(lt, ls, rho, ah, t0a, s0a, t1a, s1a);
}

enum { M_ANCHOR = 0, M_ACC_STRIDE, M_ACC_STATIC, NM };
static const char* const mname[NM] = {"knee + leg-line anchors", "accelerometer, stride mean",
                                      "accelerometer, quasi-static"};

/* one trial: all methods' errors into st[NM] */
static void compare_trial(const gdSynthSettings* base, double speed, unsigned long seed,
                          acc_stats st[NM], double* max_check) {
  gdSynthSettings s = *base;
  s.speed = speed;
  s.n_strides = 20;
  s.rate_hz = 100.0;
  s.noise.seed = seed;
  s.noise.gyro_noise = 1.0 * DEG;   /* white, per sample */
  s.noise.gyro_bias = 3.0 * DEG;    /* per channel */
  s.noise.gyro_drift = 0.05 * DEG;  /* bias ramp, per s */
  s.noise.gyro_scale = 0.01;        /* scale factor */
  s.noise.acc_noise = 0.05;         /* m/s², per sample (~0.5 mg/√Hz at 100 Hz) */
  s.noise.acc_bias = 0.15;          /* m/s² per axis (15 mg, a field-calibrated MEMS) */
  if (getenv("GD_ANCHOR_NOISEFREE")) memset(&s.noise, 0, sizeof s.noise);
  if (getenv("GD_ANCHOR_HZ")) s.rate_hz = atof(getenv("GD_ANCHOR_HZ"));
  /* sensors turned on their segments: in plane (the unknown offset) and out of it */
  rng_state = seed * 7919u + 17u;
  for (int k = 0; k < 3; k++) {
    s.mount_thigh[k] = (k == 2 ? 0.6 : 0.25) * (2.0 * urand() - 1.0);
    s.mount_shank[k] = (k == 2 ? 0.6 : 0.25) * (2.0 * urand() - 1.0);
  }
  gdSynthTrial tr;
  GD_CHECK(gd_synth_walk(&tr, &s) == GD_OK);
  if (!tr.n) return;
  size_t n = tr.n;
  double hz = tr.rate_hz, lt = tr.thigh_length, ls = tr.shank_length;
  /* sagittal axes of the sensors: the segment's z in the sensor frame (the gyroscope
   * hinge/PCA axis of imu.h; exact here: no out-of-plane rates) */
  double Rm[2][9], ax[2][3], zz[3] = {0, 0, 1};
  rotvec(Rm[0], s.mount_thigh);
  rotvec(Rm[1], s.mount_shank);
  mul_t(ax[0], Rm[0], zz);
  mul_t(ax[1], Rm[1], zz);
  static double wbuf[2][2][40000];
  GD_CHECK(n <= 40000);
  if (n > 40000) {
    gd_synth_free(&tr);
    return;
  }
  gdSpatialInput in;
  memset(&in, 0, sizeof in);
  for (int sd = 0; sd < 2; sd++) {
    gdSynthSegment* sg[2] = {&tr.leg[sd].thigh, &tr.leg[sd].shank};
    for (int g = 0; g < 2; g++) gd_imu_project(wbuf[sd][g], sg[g]->gyro3, n, ax[g], NULL);
    in.thigh_rate[sd] = wbuf[sd][0];
    in.shank_rate[sd] = wbuf[sd][1];
    in.thigh_length[sd] = lt;
    in.shank_length[sd] = ls;
  }
  in.n = n;
  in.t0 = 0.0;
  in.rate_hz = hz;
  gdStride str[64];
  int side_of[64];
  size_t nst = 0;
  for (int sd = 0; sd < 2; sd++)
    for (size_t k = 0; k < tr.leg[sd].n_strides && nst < 64; k++) {
      side_of[nst] = sd;
      str[nst++] = tr.leg[sd].strides[k];
    }
  gdSpatialSettings ss = gd_spatial_default_settings;
  if (tr.human_foot) ss.rocker_radius = NAN; /* FK/BOTH with the 0.22 H rocker */
  double rho = tr.human_foot ? GD_SPATIAL_ROCKER_STATURE * (lt + ls) / 0.491 : 0.0;
  gdSpatial res[64];
  GD_CHECK(gd_spatial_compute(res, str, nst, &in, &ss) == GD_OK);
  /* accelerometer constants per stride and the offsets per sensor */
  double cacc[NM][64][2], ref[64][2], delta[NM][2][2];
  for (int m = M_ACC_STRIDE; m < NM; m++) {
    gdAnchorAccSettings as = gd_anchor_acc_default_settings;
    as.method = m == M_ACC_STRIDE ? GD_ANCHOR_ACC_STRIDE : GD_ANCHOR_ACC_STATIC;
    for (size_t j = 0; j < nst; j++) {
      int sd = side_of[j];
      gdSynthSegment* sg[2] = {&tr.leg[sd].thigh, &tr.leg[sd].shank};
      for (int g = 0; g < 2; g++)
        GD_CHECK(gd_anchor_acc_stride(&cacc[m][j][g], NULL, wbuf[sd][g], sg[g]->acc3, n, 0.0, hz,
                                      ax[g], str[j].hs_time, str[j].next_hs_time, 1, &as) == GD_OK);
      ref[j][0] = res[j].thigh_hs;
      ref[j][1] = -res[j].shank_hs;
      /* GD_ANCHOR_ORACLE: the offset from the true angles (what a standing calibration
       * could give at best), to see what the anchors' common bias costs */
      double qo[4];
      if (getenv("GD_ANCHOR_ORACLE") && gd_synth_state(&tr, str[j].hs_time, qo, NULL, NULL, NULL) == GD_OK)
        ref[j][0] = qo[2 * sd], ref[j][1] = -qo[2 * sd + 1];
    }
    for (int sd = 0; sd < 2; sd++)
      for (int g = 0; g < 2; g++) {
        double ca[64], rf[64];
        size_t k = 0;
        for (size_t j = 0; j < nst; j++)
          if (side_of[j] == sd) ca[k] = cacc[m][j][g], rf[k++] = ref[j][g];
        delta[m][sd][g] = NAN;
        gd_anchor_acc_offset(&delta[m][sd][g], NULL, ca, rf, k);
      }
  }
  /* every method's fits, errors at HS and stride lengths */
  for (int m = 0; m < NM; m++) {
    sfit fits[64];
    for (size_t j = 0; j < nst; j++) {
      int sd = side_of[j];
      sfit* F = &fits[j];
      F->hs = str[j].hs_time, F->to = str[j].to_time, F->nhs = str[j].next_hs_time;
      F->mt = res[j].thigh_drift, F->ms = res[j].shank_drift;
      F->wt = wbuf[sd][0], F->ws = wbuf[sd][1];
      F->ct = res[j].thigh_hs, F->cs = res[j].shank_hs;
      if (m != M_ANCHOR) {
        double ct = cacc[m][j][0] - delta[m][sd][0], cs = -(cacc[m][j][1] - delta[m][sd][1]);
        /* a stride without an accelerometer result keeps the anchors */
        if (isfinite(ct)) F->ct = ct;
        if (isfinite(cs)) F->cs = cs;
        if (isfinite(ct) && isfinite(cs)) st[m].n_acc++;
      }
    }
    for (size_t j = 0; j < nst; j++) {
      int sd = side_of[j];
      double q[4];
      if (gd_synth_state(&tr, fits[j].hs, q, NULL, NULL, NULL) != GD_OK) continue;
      double et = fits[j].ct - q[2 * sd], es = fits[j].cs - q[2 * sd + 1];
      st[m].se_t += et * et;
      st[m].se_s += es * es;
      st[m].n++;
      double len = stride_len(&fits[j], fits, side_of, nst, sd, n, hz, lt, ls, rho, ss.ankle_height);
      if (m == M_ANCHOR && isfinite(res[j].stride_length))
        *max_check = fmax(*max_check, fabs(len - res[j].stride_length));
      if (!isfinite(len)) continue;
      double e = (len - tr.stride_length) / tr.stride_length;
      st[m].se_len += e * e;
      st[m].max_len = fmax(st[m].max_len, fabs(e));
      st[m].n_len++;
    }
  }
  gd_synth_free(&tr);
}

static void test_walker_comparison(void) {
  const double speeds[3] = {0.8, 1.2, 1.6};
  const gdSynthSettings* walkers[2] = {&gd_synth_default_settings, &gd_synth_human_settings};
  const char* wname[2] = {"footless (point foot, BOTH/FK)", "human-like (heel-flat-toe, BOTH/FK, rocker 0.22 H)"};
  acc_stats all[2][NM];
  memset(all, 0, sizeof all);
  for (int wk = 0; wk < 2; wk++) {
    double max_check = 0.0;
    printf("\n%s walker, 3 speeds x 4 seeds, 20 strides each leg\n", wname[wk]);
    printf("| method | strides anchored | thigh at HS RMS | shank at HS RMS | stride length RMS | max |\n");
    for (int v = 0; v < 3; v++)
      for (unsigned long seed = 1; seed <= 4; seed++)
        compare_trial(walkers[wk], speeds[v], seed + 100 * (unsigned long)wk, all[wk], &max_check);
    for (int m = 0; m < NM; m++) {
      acc_stats* a = &all[wk][m];
      printf("| %s | %zu | %.3f° | %.3f° | %.3f %% | %.3f %% |\n", mname[m], m ? a->n_acc : a->n,
             sqrt(a->se_t / (double)a->n) / DEG, sqrt(a->se_s / (double)a->n) / DEG,
             100.0 * sqrt(a->se_len / (double)a->n_len), 100.0 * a->max_len);
    }
    printf("(%zu strides; the copy of the stance formula matches gd_spatial_compute to %.1e m)\n",
           all[wk][0].n, max_check);
    GD_CHECK_MSG(max_check < 1e-9, "local FK copy differs from spatial.c by %g m", max_check);
    GD_CHECK(all[wk][0].n >= 400);
    /* measured: the accelerometer leaves the stride length as it is (the offset comes
     * from the anchors' mean; their per-stride error enters the stride length only
     * through the cosine of the leg-line error), within 0.01 % points */
    double r0 = sqrt(all[wk][0].se_len / (double)all[wk][0].n_len);
    double r1 = sqrt(all[wk][M_ACC_STRIDE].se_len / (double)all[wk][M_ACC_STRIDE].n_len);
    if (!getenv("GD_ANCHOR_ORACLE")) GD_CHECK_MSG(fabs(r1 - r0) < 1e-4, "stride length RMS %g vs %g", r1, r0);
    GD_CHECK(all[wk][M_ACC_STRIDE].n_acc >= all[wk][0].n); /* every stride has a stride mean */
  }
}

/* ------------------------------------------------------------------------ */
/* reader */


/* 300 rows at 100 Hz: right shank gyroscope x (dps) and accelerometer x, y, z in unit
 * ("m_s2" or "g"): a tilt of 0.1·t rad, f = g (sin, cos, 0); nan_from/nan_len: a NaN run
 * in acc y; jitter: every 5th time stamp late */
static const char* make_acc(const char* name, const char* unit, double scale, long nan_from,
                            long nan_len, double jitter, int gyro_side) {
  static char text[1 << 17];
  size_t k = (size_t)snprintf(text, sizeof text,
                              "time_s,%s_shank_gyr_x_dps,right_shank_acc_x_%s,right_shank_acc_y_%s,"
                              "right_shank_acc_z_%s\n",
                              gyro_side ? "right" : "left", unit, unit, unit);
  for (long i = 0; i < 300; i++) {
    double t = (double)i / 100.0 + (i > 0 && i < 299 && i % 5 == 0 ? jitter : 0.0);
    double th = 0.1 * t, fx = G0 * sin(th) / scale, fy = G0 * cos(th) / scale;
    if (i >= nan_from && i < nan_from + nan_len)
      k += (size_t)snprintf(text + k, sizeof text - k, "%.6f,1,%.9f,nan,0\n", t, fx);
    else
      k += (size_t)snprintf(text + k, sizeof text - k, "%.6f,1,%.9f,%.9f,0\n", t, fx, fy);
  }
  return gd_test_put(name, text);
}

static void test_reader(void) {
  gdGaitRecording a, b;
  char err[512] = "";
  GD_CHECK(gd_gait_read_csv(&a, make_acc("acc_ms2.csv", "m_s2", 1.0, -1, 0, 0.0, 1), NULL, err,
                            sizeof err) == GD_OK);
  GD_CHECK(gd_gait_read_csv(&b, make_acc("acc_g.csv", "g", G0, -1, 0, 0.0, 1), NULL, err, sizeof err) ==
           GD_OK);
  GD_CHECK(a.acc[1][GD_SHANK] && b.acc[1][GD_SHANK] && !a.acc[0][GD_SHANK] && !a.acc[1][GD_THIGH]);
  GD_CHECK_EQ_INT(a.acc_naxes[1][GD_SHANK], 3);
  GD_CHECK(a.note[0] == '\0');
  double md = 0.0, me = 0.0;
  for (size_t i = 0; i < a.in.n; i++) {
    double t = (double)i / 100.0;
    for (int k = 0; k < 3; k++) md = fmax(md, fabs(a.acc[1][1][3 * i + k] - b.acc[1][1][3 * i + k]));
    me = fmax(me, fabs(a.acc[1][1][3 * i] - G0 * sin(0.1 * t)));
  }
  GD_CHECK_MSG(md < 1e-8 && me < 1e-8, "g vs m_s2 %g, value %g", md, me);
  /* the inclination of the read accelerometer is the written tilt */
  double al[300], z[3] = {0, 0, 1};
  GD_CHECK(gd_anchor_acc_inclination(al, NULL, a.acc[1][1], a.in.n, z) == GD_OK);
  GD_CHECK_NEAR(al[200], 0.2, 1e-9);
  gd_gait_recording_free(&a);
  gd_gait_recording_free(&b);
  GD_CHECK(a.acc[1][1] == NULL);

  /* uneven time: the accelerometer is resampled with the gyroscope onto the same grid */
  GD_CHECK(gd_gait_read_csv(&a, make_acc("acc_jit.csv", "m_s2", 1.0, -1, 0, 0.003, 1), NULL, err,
                            sizeof err) == GD_OK);
  GD_CHECK(a.resampled && a.acc[1][1] && a.in.n > 250);
  me = 0.0;
  for (size_t i = 0; i < a.in.n; i++) {
    double t = a.in.t0 + (double)i / a.in.rate_hz;
    me = fmax(me, fabs(a.acc[1][1][3 * i] - G0 * sin(0.1 * t)));
  }
  GD_CHECK_MSG(me < 1e-4, "resampled accelerometer off by %g", me); /* linear interpolation */
  gd_gait_recording_free(&a);

  /* short NaN run: interpolated; long: refused with line and column */
  GD_CHECK(gd_gait_read_csv(&a, make_acc("acc_gap.csv", "m_s2", 1.0, 100, 5, 0.0, 1), NULL, err,
                            sizeof err) == GD_OK);
  GD_CHECK_NEAR(a.acc[1][1][3 * 102 + 1], G0 * cos(0.102), 1e-4);
  gd_gait_recording_free(&a);
  GD_CHECK(gd_gait_read_csv(&a, make_acc("acc_nan.csv", "m_s2", 1.0, 100, 40, 0.0, 1), NULL, err,
                            sizeof err) == GD_ERR_NONFINITE);
  GD_CHECK_MSG(strstr(err, "acc_nan.csv:102: column 'right_shank_acc_y_m_s2': 40 missing (NaN) samples"),
               "%s", err);
  GD_CHECK(a.acc[1][1] == NULL && a.gyro[1][1] == NULL);

  /* wrong unit suffix */
  GD_CHECK(gd_gait_read_csv(&a, make_acc("acc_unit.csv", "m_s", 1.0, -1, 0, 0.0, 1), NULL, err,
                            sizeof err) == GD_ERR_UNITS);
  GD_CHECK_MSG(strstr(err, "acc_unit.csv:1: column 'right_shank_acc_x_m_s': unknown unit 'm_s' "
                           "(expected m_s2 or g)"),
               "%s", err);
  /* m/s^2 values under a g name: a mean of 9.8 g over the recording */
  GD_CHECK(gd_gait_read_csv(&a, make_acc("acc_scale.csv", "g", 1.0, -1, 0, 0.0, 1), NULL, err,
                            sizeof err) == GD_ERR_DOMAIN);
  GD_CHECK_MSG(strstr(err, "acc_scale.csv:1: columns right_shank_acc_{x,y,z}: mean specific force 96.17 m/s^2"),
               "%s", err);
  /* mg under a g name: beyond 100 g, the line and column named */
  GD_CHECK(gd_gait_read_csv(&a, make_acc("acc_mg.csv", "g", G0 / 1000.0, -1, 0, 0.0, 1), NULL, err,
                            sizeof err) == GD_ERR_DOMAIN);
  GD_CHECK_MSG(strstr(err, "acc_mg.csv:103: column 'right_shank_acc_x_g': 100.828 is not a specific force"), "%s",
               err);
  /* an axis twice */
  const char* p = gd_test_put("acc_dup.csv",
                      "time_s,right_shank_gyr_x_dps,right_shank_acc_x_g,right_shank_acc_x_m_s2\n0,1,0,0\n"
                      "0.01,1,0,0\n");
  GD_CHECK(gd_gait_read_csv(&a, p, NULL, err, sizeof err) == GD_ERR_FORMAT);
  GD_CHECK_MSG(strstr(err, "column 'right_shank_acc_x_m_s2': right shank accelerometer axis x given twice"),
               "%s", err);
  /* an accelerometer without its gyroscope (left shank gyroscope, right shank
   * accelerometer): read and noted */
  GD_CHECK(gd_gait_read_csv(&a, make_acc("acc_nogyr.csv", "m_s2", 1.0, -1, 0, 0.0, 0), NULL, err,
                            sizeof err) == GD_OK);
  GD_CHECK(a.acc[1][1] && !a.gyro[1][1] && a.gyro[0][1]);
  GD_CHECK_MSG(strstr(a.note, "right shank accelerometer without a gyroscope (not anchored)"), "%s", a.note);
  gd_gait_recording_free(&a);
  /* an accelerometer alone is no gyroscope recording */
  p = gd_test_put("acc_only.csv", "time_s,right_shank_acc_x_g\n0,1\n0.01,1\n0.02,1\n");
  GD_CHECK(gd_gait_read_csv(&a, p, NULL, err, sizeof err) == GD_ERR_NODATA);
  GD_CHECK_MSG(strstr(err, "no shank or foot gyroscope column"), "%s", err);
  int found = 1;
  GD_CHECK(gd_gait_csv_has_gyro(p, &found, err, sizeof err) == GD_OK && found == 0);
}

int main(void) {
  test_basis();
  test_constant_tilt();
  test_rotating();
  test_reader();
  test_walker_comparison();
  return gd_test_result();
}
