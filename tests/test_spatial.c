/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests of stride length and velocity from thigh/shank gyroscopes
 * (src/gyro/spatial.c): pendulum geometry against hand-computed cases, exact
 * integration, drift removal on sine + bias + ramp, stride length on the
 * synthetic walker (exact truth) from gyroscope-only input, with realistic
 * sensor errors, with a wrong knee prior and an asymmetric stance, the
 * comparison of the methods, and bad input. */
#include "gaitdyn/gyro/spatial.h"

#include "gaitdyn/io/c3d.h"
#include "gaitdyn/core/filter.h"
#include "gaitdyn/gyro/filter_zerolag.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/gyro/synth.h"
#include "core/internal.h"
#include "test.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

static void test_geometry(void) {
  /* chord of a 60° turn of a 0.4 m segment: an equilateral triangle */
  GD_CHECK_NEAR(gd_spatial_chord(0.4, 60.0 * DEG), 0.4, 1e-15);
  GD_CHECK_NEAR(gd_spatial_chord(0.4, -60.0 * DEG), 0.4, 1e-15);
  GD_CHECK_NEAR(gd_spatial_chord(1.0, 0.0), 0.0, 0.0);
  /* ankle of lt 0.5, ls 0.4 with thigh 30° forward and shank 30° forward (θs = −30°) */
  double a[2];
  gd_spatial_ankle(a, 0.5, 0.4, 30.0 * DEG, -30.0 * DEG);
  GD_CHECK_NEAR(a[0], 0.45, 1e-15);
  GD_CHECK_NEAR(a[1], -0.9 * sqrt(3.0) / 2.0, 1e-15);
  /* straight leg (θs = −θt), 1 m, vaulting from 20° forward to 20° back: 2 sin 20° */
  double d = gd_spatial_hip_advance(0.5, 0.5, 20.0 * DEG, -20.0 * DEG, -20.0 * DEG, 20.0 * DEG);
  GD_CHECK_NEAR(d, 2.0 * sin(20.0 * DEG), 1e-15);
  GD_CHECK_NEAR(d, gd_spatial_chord(1.0, 40.0 * DEG), 1e-15); /* symmetric: chord = horizontal */
  /* the same 40° turn from 0° to 40° back: horizontal sin 40° < chord 2 sin 20° */
  d = gd_spatial_hip_advance(0.5, 0.5, 0.0, 0.0, -40.0 * DEG, 40.0 * DEG);
  GD_CHECK_NEAR(d, sin(40.0 * DEG), 1e-15);
  GD_CHECK(gd_spatial_chord(1.0, 40.0 * DEG) - d > 0.04);
  /* bent knee: thigh fixed at 20°, knee 0 -> 60° (θs −20° -> 40°), lt = ls = 0.5:
   * ankle x 0.5 sin20 + 0.5 sin20 -> 0.5 sin20 − 0.5 sin40, hip advance 0.5 (sin20 + sin40) */
  d = gd_spatial_hip_advance(0.5, 0.5, 20.0 * DEG, -20.0 * DEG, 20.0 * DEG, 40.0 * DEG);
  GD_CHECK_NEAR(d, 0.5 * (sin(20.0 * DEG) + sin(40.0 * DEG)), 1e-15);
}

static void test_integration(void) {
  /* constant and linear rates integrate exactly between sub-sample limits */
  double w[200];
  for (int i = 0; i < 200; i++) w[i] = 0.7;
  GD_CHECK_NEAR(gd_spatial_integral(w, 200, 1.0, 100.0, 1.0123, 2.7771), 0.7 * (2.7771 - 1.0123),
                1e-13);
  for (int i = 0; i < 200; i++) w[i] = 1.0 + i / 100.0; /* w = t at t0 = 1 */
  double ta = 1.0123, tb = 2.7771;
  GD_CHECK_NEAR(gd_spatial_integral(w, 200, 1.0, 100.0, ta, tb), 0.5 * (tb * tb - ta * ta), 1e-12);
  GD_CHECK_NEAR(gd_spatial_integral(w, 200, 1.0, 100.0, tb, ta), -0.5 * (tb * tb - ta * ta), 1e-12);
  GD_CHECK_NEAR(gd_spatial_integral(w, 200, 1.0, 100.0, 1.5031, 1.5072),
                0.5 * (1.5072 * 1.5072 - 1.5031 * 1.5031), 1e-13);
  double ang[200];
  GD_CHECK_EQ_INT(gd_spatial_angle(ang, NULL, w, 200, 1.0, 100.0, 0.5, 1.5, 1), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_spatial_angle(ang, NULL, w, 200, 1.0, 100.0, 1.5, 1.2, 1), GD_ERR_ARG);
}

/* drift removal: w = A Ω cos(Ω t) + bias + ramp·t over whole periods */
static void test_drift(void) {
  enum { N = 2001 };
  static double w[N], ang[N];
  double rate = 200.0, A = 0.6, P = 1.1, Om = 2.0 * PI / P, bias = 0.08, ramp = 0.01;
  for (int i = 0; i < N; i++) {
    double t = i / rate;
    w[i] = A * Om * cos(Om * t) + bias + ramp * t;
  }
  for (int k = 0; k < 8; k++) {
    double ta = 0.137 + k * P, tb = ta + P, m;
    GD_CHECK_EQ_INT(gd_spatial_angle(ang, &m, w, N, 0.0, rate, ta, tb, 1), GD_OK);
    /* the removed mean rate is the bias at mid-period */
    GD_CHECK_NEAR(m, bias + ramp * 0.5 * (ta + tb), 1e-4);
    double worst = 0.0;
    for (int i = 0; i < N; i++) {
      double t = i / rate;
      if (t < ta || t > tb) continue;
      /* truth: the periodic part; the ramp leaves the quadratic ramp/2 (t−ta)(t−tb) */
      double truth = A * (sin(Om * t) - sin(Om * ta)) + 0.5 * ramp * (t - ta) * (t - tb);
      double e = fabs(ang[i] - truth);
      if (e > worst) worst = e;
    }
    GD_CHECK_MSG(worst < 2e-4, "period %d: drift-free angle off by %.3g rad", k, worst);
    /* without the model of the ramp the error is bounded by ramp·P²/8 */
    GD_CHECK(0.125 * ramp * P * P < 0.0016);
  }
  /* without de-trending the bias accumulates: b·P after one period */
  double m;
  GD_CHECK_EQ_INT(gd_spatial_angle(ang, &m, w, N, 0.0, rate, 0.0, P, 0), GD_OK);
  size_t iend = (size_t)floor(P * rate);
  GD_CHECK(fabs(ang[iend]) > 0.5 * bias * P);
}

/* strides of both legs of a trial, in one array */
static size_t all_strides(gdStride* st, const gdSynthTrial* tr) {
  size_t n = 0;
  for (int k = 0; k < 2; k++)
    for (size_t j = 0; j < tr->leg[k].n_strides; j++) st[n++] = tr->leg[k].strides[j];
  return n;
}

static void input_of(gdSpatialInput* in, const gdSynthTrial* tr) {
  memset(in, 0, sizeof *in);
  for (int k = 0; k < 2; k++) {
    in->thigh_rate[k] = tr->leg[k].thigh.gyro;
    in->shank_rate[k] = tr->leg[k].shank.gyro;
    in->thigh_length[k] = tr->thigh_length;
    in->shank_length[k] = tr->shank_length;
  }
  in->n = tr->n;
  in->t0 = tr->t[0];
  in->rate_hz = tr->rate_hz;
}

typedef struct errs {
  double rms[4]; /* chord, fk, both, auto: relative RMS of stride length */
  double worst[4];
  double vrms; /* m/s, auto velocity RMS */
  size_t n;
} errs;

static void accumulate(errs* E, const gdSpatial* r, size_t n, double S, double v) {
  for (size_t j = 0; j < n; j++) {
    double x[4] = {r[j].length_chord, r[j].length_fk, r[j].length_both, r[j].stride_length};
    for (int m = 0; m < 4; m++) {
      if (!isfinite(x[m])) continue;
      double e = (x[m] - S) / S;
      E->rms[m] += e * e;
      if (fabs(e) > E->worst[m]) E->worst[m] = fabs(e);
    }
    E->vrms += (r[j].velocity - v) * (r[j].velocity - v);
    E->n++;
  }
}

static void finish(errs* E) {
  for (int m = 0; m < 4; m++) E->rms[m] = sqrt(E->rms[m] / (double)E->n);
  E->vrms = sqrt(E->vrms / (double)E->n);
}

/* gyroscope-only stride length on the exact walker */
static void test_exact(void) {
  double speeds[3] = {0.8, 1.2, 1.6};
  for (int k = 0; k < 3; k++) {
    gdSynthSettings s = gd_synth_default_settings;
    s.speed = speeds[k];
    gdSynthTrial tr;
    GD_CHECK_EQ_INT(gd_synth_walk(&tr, &s), GD_OK);
    gdStride st[64];
    gdSpatial res[64];
    size_t n = all_strides(st, &tr);
    gdSpatialInput in;
    input_of(&in, &tr);
    GD_CHECK_EQ_INT(gd_spatial_compute(res, st, n, &in, NULL), GD_OK);
    errs E;
    memset(&E, 0, sizeof E);
    accumulate(&E, res, n, tr.stride_length, tr.speed);
    finish(&E);
    GD_CHECK(E.n >= 18);
    /* issue 3: within 1 % from gyroscope-only input */
    GD_CHECK_MSG(E.worst[1] < 0.01, "fk worst %.4f", E.worst[1]);
    GD_CHECK_MSG(E.worst[2] < 0.01, "both worst %.4f", E.worst[2]);
    GD_CHECK_MSG(E.worst[3] < 0.01, "auto worst %.4f", E.worst[3]);
    /* the chord form ignores the hip's motion in swing and the segments' directions */
    GD_CHECK(E.worst[0] > 0.1);
    size_t nboth = 0;
    for (size_t j = 0; j < n; j++) {
      nboth += res[j].method == GD_STRIDE_BOTH;
      /* rotations: thigh and shank turn back in stance, forward in swing, periodic */
      GD_CHECK(res[j].thigh_rot_stance < 0.0 && res[j].shank_rot_stance < 0.0);
      GD_CHECK_NEAR(res[j].thigh_rot_swing, -res[j].thigh_rot_stance, 1e-12);
      GD_CHECK(res[j].shank_range > res[j].thigh_range);
      /* anchored absolute angles close to the walker's */
      double q[4];
      gd_synth_state(&tr, st[j].hs_time, q, NULL, NULL, NULL);
      GD_CHECK_NEAR(res[j].thigh_hs, q[2 * st[j].side], 0.5 * DEG);
      GD_CHECK_NEAR(res[j].shank_hs, q[2 * st[j].side + 1], 0.5 * DEG);
      GD_CHECK_NEAR(res[j].thigh_drift, 0.0, 1e-3);
    }
    GD_CHECK(nboth >= n - 2);
    printf(
        "exact %.1f m/s, 100 Hz, %zu strides: |error| max chord %.2f %%, fk %.3f %%, both %.3f %%;"
        " velocity RMS %.4f m/s\n",
        tr.speed, E.n, 100 * E.worst[0], 100 * E.worst[1], 100 * E.worst[2], E.vrms);
    gd_synth_free(&tr);
  }
  /* at 1 kHz the discretisation error all but vanishes */
  gdSynthSettings s = gd_synth_default_settings;
  s.rate_hz = 1000.0;
  s.n_strides = 4;
  gdSynthTrial tr;
  GD_CHECK_EQ_INT(gd_synth_walk(&tr, &s), GD_OK);
  gdStride st[16];
  gdSpatial res[16];
  size_t n = all_strides(st, &tr);
  gdSpatialInput in;
  input_of(&in, &tr);
  GD_CHECK_EQ_INT(gd_spatial_compute(res, st, n, &in, NULL), GD_OK);
  for (size_t j = 0; j < n; j++) {
    GD_CHECK_NEAR(res[j].length_fk, tr.stride_length, 2e-4 * tr.stride_length);
    if (isfinite(res[j].length_both))
      GD_CHECK_NEAR(res[j].length_both, tr.stride_length, 2e-4 * tr.stride_length);
  }
  /* one-leg wrapper = the FK method of the full computation */
  gdSpatial one[16];
  const gdSynthLeg* R = &tr.leg[GD_RIGHT];
  GD_CHECK_EQ_INT(gd_spatial_strides(one, R->strides, R->n_strides, R->thigh.gyro, R->shank.gyro,
                                     tr.n, 0.0, tr.rate_hz, tr.thigh_length, tr.shank_length, NULL),
                  GD_OK);
  for (size_t j = 0; j < R->n_strides; j++) {
    GD_CHECK(one[j].method == GD_STRIDE_FK);
    GD_CHECK_EQ_INT(one[j].side, GD_RIGHT);
    GD_CHECK_NEAR(one[j].stride_length, tr.stride_length, 2e-4 * tr.stride_length);
  }
  gd_synth_free(&tr);
}

/* realistic sensor errors, several seeds and speeds */
static void test_noisy(void) {
  errs E;
  memset(&E, 0, sizeof E);
  double speeds[3] = {0.8, 1.2, 1.6};
  for (int k = 0; k < 12; k++) {
    gdSynthSettings s = gd_synth_default_settings;
    s.speed = speeds[k % 3];
    s.n_strides = 20;
    s.noise.seed = 1000u + (unsigned long)k;
    s.noise.gyro_noise = 1.0 * DEG;  /* white, per sample */
    s.noise.gyro_bias = 3.0 * DEG;   /* SD of each sensor's bias */
    s.noise.gyro_drift = 0.05 * DEG; /* SD of the bias ramp, per s */
    s.noise.gyro_scale = 0.01;       /* 1 % scale-factor error SD */
    gdSynthTrial tr;
    GD_CHECK_EQ_INT(gd_synth_walk(&tr, &s), GD_OK);
    gdStride st[64];
    gdSpatial res[64];
    size_t n = all_strides(st, &tr);
    gdSpatialInput in;
    input_of(&in, &tr);
    GD_CHECK_EQ_INT(gd_spatial_compute(res, st, n, &in, NULL), GD_OK);
    accumulate(&E, res, n, tr.stride_length, tr.speed);
    gd_synth_free(&tr);
  }
  finish(&E);
  /* issue 3 goals: RMS <= 3 % of stride length, velocity RMS <= 0.05 m/s */
  GD_CHECK_MSG(E.rms[3] <= 0.03, "auto RMS %.4f", E.rms[3]);
  GD_CHECK_MSG(E.vrms <= 0.05, "velocity RMS %.4f m/s", E.vrms);
  GD_CHECK(E.rms[1] <= 0.03 && E.rms[2] <= 0.03);
  printf(
      "noisy (1°/s noise, 3°/s bias, 0.05°/s² ramp, 1 %% scale; %zu strides): RMS chord %.2f %%,"
      " fk %.2f %%, both %.2f %%, auto %.2f %%; velocity RMS %.4f m/s\n",
      E.n, 100 * E.rms[0], 100 * E.rms[1], 100 * E.rms[2], 100 * E.rms[3], E.vrms);
}

/* model mismatch: the walker's knee minimum differs from the prior, the
 * stance is asymmetric about the ankle */
static void test_mismatch(void) {
  struct {
    double knee_min, midstance;
    double tol;
  } cases[] = {{2.0 * DEG, 0.5, 0.02},
               {8.0 * DEG, 0.5, 0.02},
               {5.0 * DEG, 0.45, 0.02},
               {5.0 * DEG, 0.55, 0.02}};
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    gdSynthSettings s = gd_synth_default_settings;
    s.knee_min = cases[c].knee_min;
    s.midstance_fraction = cases[c].midstance;
    gdSynthTrial tr;
    GD_CHECK_EQ_INT(gd_synth_walk(&tr, &s), GD_OK);
    gdStride st[64];
    gdSpatial res[64];
    size_t n = all_strides(st, &tr);
    gdSpatialInput in;
    input_of(&in, &tr);
    GD_CHECK_EQ_INT(gd_spatial_compute(res, st, n, &in, NULL), GD_OK);
    errs E;
    memset(&E, 0, sizeof E);
    accumulate(&E, res, n, tr.stride_length, tr.speed);
    finish(&E);
    GD_CHECK_MSG(E.worst[3] < cases[c].tol, "case %zu: worst %.4f", c, E.worst[3]);
    printf(
        "mismatch knee_min %.0f° (prior 5°), mid-stance at %.0f %% of stance: worst chord %.1f %%,"
        " fk %.2f %%, both %.2f %%\n",
        cases[c].knee_min / DEG, 100 * cases[c].midstance, 100 * E.worst[0], 100 * E.worst[1],
        100 * E.worst[2]);
    gd_synth_free(&tr);
  }
}

/* the rolling-foot walker against the rolling-foot model (and the point foot) */
static void test_rocker(void) {
  double radii[3] = {0.1, 0.2, 0.3};
  for (int c = 0; c < 3; c++) {
    gdSynthSettings s = gd_synth_default_settings;
    s.foot_radius = radii[c];
    gdSynthTrial tr;
    GD_CHECK_EQ_INT(gd_synth_walk(&tr, &s), GD_OK);
    gdStride st[64];
    gdSpatial res[64], pf[64];
    size_t n = all_strides(st, &tr);
    gdSpatialInput in;
    input_of(&in, &tr);
    gdSpatialSettings ss = gd_spatial_default_settings;
    ss.rocker_radius = radii[c];
    ss.ankle_height = tr.ankle_height;
    GD_CHECK_EQ_INT(gd_spatial_compute(res, st, n, &in, &ss), GD_OK);
    GD_CHECK_EQ_INT(gd_spatial_compute(pf, st, n, &in, NULL), GD_OK);
    errs E, P;
    memset(&E, 0, sizeof E);
    memset(&P, 0, sizeof P);
    accumulate(&E, res, n, tr.stride_length, tr.speed);
    accumulate(&P, pf, n, tr.stride_length, tr.speed);
    finish(&E);
    finish(&P);
    GD_CHECK_MSG(E.worst[1] < 0.01 && E.worst[2] < 0.01, "rocker %.1f: fk %.4f both %.4f", radii[c],
                 E.worst[1], E.worst[2]);
    /* a point-foot model on rolling feet falls short */
    GD_CHECK(P.rms[3] > 0.05);
    printf(
        "rolling-foot walker rho %.1f m: worst chord %.1f %%, fk %.3f %%, both %.3f %%;"
        " point-foot model %.1f %% RMS\n",
        radii[c], 100 * E.worst[0], 100 * E.worst[1], 100 * E.worst[2], 100 * P.rms[3]);
    gd_synth_free(&tr);
  }
}

/* every field of two results the same double */
static int same_spatial(const gdSpatial* a, const gdSpatial* b, int alone) {
  const double x[] = {a->length_chord, a->length_fk, a->hip_stance, a->thigh_rot_stance, a->thigh_rot_swing,
                      a->shank_rot_stance, a->shank_rot_swing, a->thigh_range, a->shank_range,
                      a->thigh_drift, a->shank_drift, a->thigh_hs, a->shank_hs, a->length_both,
                      a->stride_length, a->velocity};
  const double y[] = {b->length_chord, b->length_fk, b->hip_stance, b->thigh_rot_stance, b->thigh_rot_swing,
                      b->shank_rot_stance, b->shank_rot_swing, b->thigh_range, b->shank_range,
                      b->thigh_drift, b->shank_drift, b->thigh_hs, b->shank_hs, b->length_both,
                      b->stride_length, b->velocity};
  size_t m = alone ? 13 : sizeof x / sizeof *x; /* a stride alone has no contralateral one */
  return !memcmp(x, y, m * sizeof *x);
}

/* The prefix integrals are kept as checkpoints and a moving window
 * (spatial.c): every result must be the same double whatever the order of
 * the strides, with each stride computed alone, and at 1 kHz (a stride
 * longer than the window) with a NaN gap between strides; and a stride's
 * rotations must agree with the direct integral (gd_spatial_integral). */
static void test_prefix_windows(void) {
  gdSynthSettings s = gd_synth_default_settings;
  s.rate_hz = 1000.0;
  s.n_strides = 12;
  gdSynthTrial tr;
  GD_CHECK_EQ_INT(gd_synth_walk(&tr, &s), GD_OK);
  /* a NaN gap between the right leg's 4th and 5th strides, outside every stride */
  const gdStride* r4 = &tr.leg[GD_RIGHT].strides[3];
  size_t gap = (size_t)((r4->next_hs_time - tr.t[0]) * tr.rate_hz) + 2;
  for (size_t i = gap; i < gap + 3; i++) tr.leg[GD_RIGHT].shank.gyro[i] = NAN;
  gdStride st[64], sh[64];
  gdSpatial a[64], b[64], c[64];
  size_t n = all_strides(st, &tr), keep = 0;
  for (size_t j = 0; j < n; j++) /* the strides around the gap would fail: left out */
    if (!(st[j].side == GD_RIGHT && st[j].hs_time < tr.t[gap + 3] && st[j].next_hs_time > tr.t[gap])) st[keep++] = st[j];
  n = keep;
  gdSpatialInput in;
  input_of(&in, &tr);
  GD_CHECK_EQ_INT(gd_spatial_compute(a, st, n, &in, NULL), GD_OK);
  for (size_t j = 0; j < n; j++) sh[j] = st[(j * 7 + 3) % n]; /* n is not a multiple of 7 */
  GD_CHECK(n % 7 != 0);
  GD_CHECK_EQ_INT(gd_spatial_compute(b, sh, n, &in, NULL), GD_OK);
  int order = 1, alone = 1, direct = 1;
  size_t valid = 0;
  for (size_t j = 0; j < n; j++) {
    order &= same_spatial(&a[(j * 7 + 3) % n], &b[j], 0);
    GD_CHECK_EQ_INT(gd_spatial_compute(&c[j], &st[j], 1, &in, NULL), GD_OK);
    alone &= same_spatial(&a[j], &c[j], 1);
    if (!isfinite(a[j].shank_rot_stance)) continue;
    valid++;
    const double* w = in.shank_rate[st[j].side];
    double I_st = gd_spatial_integral(w, in.n, in.t0, in.rate_hz, st[j].hs_time, st[j].to_time);
    double I_all = gd_spatial_integral(w, in.n, in.t0, in.rate_hz, st[j].hs_time, st[j].next_hs_time);
    double T = st[j].next_hs_time - st[j].hs_time, want = I_st - I_all / T * (st[j].to_time - st[j].hs_time);
    direct &= fabs(a[j].shank_rot_stance - want) < 1e-9 && fabs(a[j].shank_drift - I_all / T) < 1e-9;
  }
  GD_CHECK_MSG(order, "results depend on the order of the strides");
  GD_CHECK_MSG(alone, "a stride alone differs from the same stride among the others");
  GD_CHECK_MSG(direct, "rotations differ from the direct integrals");
  GD_CHECK_MSG(valid + 2 >= n, "%zu of %zu strides valid", valid, n);
  printf("prefix windows: %zu strides at 1 kHz (%.0f samples a stride), a NaN gap: the same doubles in "
         "shuffled order and alone, rotations equal to the direct integrals\n",
         n, (st[0].next_hs_time - st[0].hs_time) * tr.rate_hz);
  gd_synth_free(&tr);
}

static void test_bad_input(void) {
  gdSynthTrial tr;
  GD_CHECK_EQ_INT(gd_synth_walk(&tr, NULL), GD_OK);
  gdStride st[64];
  gdSpatial res[64];
  size_t n = all_strides(st, &tr);
  gdSpatialInput in;
  input_of(&in, &tr);
  GD_CHECK_EQ_INT(gd_spatial_compute(NULL, st, n, &in, NULL), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_spatial_compute(res, st, n, NULL, NULL), GD_ERR_ARG);
  gdSpatialSettings s = gd_spatial_default_settings;
  s.method = GD_NSTRIDEMETHOD;
  GD_CHECK_EQ_INT(gd_spatial_compute(res, st, n, &in, &s), GD_ERR_ARG);
  in.thigh_length[GD_LEFT] = 0.0;
  GD_CHECK_EQ_INT(gd_spatial_compute(res, st, n, &in, NULL), GD_ERR_ARG);
  input_of(&in, &tr);
  /* a NaN inside a stride */
  double keep = tr.leg[GD_RIGHT].shank.gyro[300];
  tr.leg[GD_RIGHT].shank.gyro[300] = NAN;
  GD_CHECK_EQ_INT(gd_spatial_compute(res, st, n, &in, NULL), GD_ERR_NONFINITE);
  tr.leg[GD_RIGHT].shank.gyro[300] = keep;
  /* a NaN outside every stride (before the first heel strike) is harmless */
  keep = tr.leg[GD_RIGHT].shank.gyro[2];
  tr.leg[GD_RIGHT].shank.gyro[2] = NAN;
  GD_CHECK_EQ_INT(gd_spatial_compute(res, st, n, &in, NULL), GD_OK);
  for (size_t j = 0; j < n; j++)
    GD_CHECK_NEAR(res[j].stride_length, tr.stride_length, 0.01 * tr.stride_length);
  tr.leg[GD_RIGHT].shank.gyro[2] = keep;
  /* a leg without thigh: its strides get NaN, the other leg falls back to FK */
  in.thigh_rate[GD_LEFT] = NULL;
  GD_CHECK_EQ_INT(gd_spatial_compute(res, st, n, &in, NULL), GD_OK);
  for (size_t j = 0; j < n; j++) {
    if (st[j].side == GD_LEFT)
      GD_CHECK(isnan(res[j].stride_length));
    else
      GD_CHECK(res[j].method == GD_STRIDE_FK && isfinite(res[j].stride_length));
  }
  input_of(&in, &tr);
  /* a stride beyond the signal and a too long stride: NaN, not an error */
  gdStride bad[2] = {st[0], st[0]};
  bad[0].next_hs_time = tr.t[tr.n - 1] + 1.0;
  bad[1].next_hs_time = bad[1].hs_time + 3.0;
  bad[1].to_time = bad[1].hs_time + 1.0;
  GD_CHECK_EQ_INT(gd_spatial_compute(res, bad, 2, &in, NULL), GD_OK);
  GD_CHECK(isnan(res[0].stride_length) && isnan(res[1].stride_length));
  /* forced methods */
  s = gd_spatial_default_settings;
  s.method = GD_STRIDE_CHORD;
  GD_CHECK_EQ_INT(gd_spatial_compute(res, st, n, &in, &s), GD_OK);
  GD_CHECK(res[3].method == GD_STRIDE_CHORD && res[3].stride_length == res[3].length_chord);
  /* allocation failures */
  for (long k = 1; k <= 3; k++) {
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(k);
    GD_CHECK_EQ_INT(gd_spatial_compute(res, st, n, &in, NULL), GD_ERR_NOMEM);
    gdi_alloc_fail_at(0);
    GD_CHECK_EQ_INT(gdi_alloc_outstanding(), 0);
  }
  GD_CHECK(strcmp(gd_spatial_method_str(GD_STRIDE_BOTH), "both") == 0);
  GD_CHECK(strcmp(gd_spatial_method_str(GD_NSTRIDEMETHOD), "?") == 0);
  gd_synth_free(&tr);
}

/* linear interpolation over NaN gaps (marker dropouts) */
static void fill_gaps(double* x, size_t n) {
  size_t i = 0;
  while (i < n) {
    if (isfinite(x[i])) {
      i++;
      continue;
    }
    size_t j = i;
    while (j < n && !isfinite(x[j])) j++;
    for (size_t k = i; k < j; k++) {
      if (i == 0)
        x[k] = j < n ? x[j] : 0.0;
      else if (j == n)
        x[k] = x[i - 1];
      else
        x[k] = x[i - 1] + (x[j] - x[i - 1]) * (double)(k - i + 1) / (double)(j - i + 1);
    }
    i = j;
  }
}

/* end to end on one real stride: the chord form (gd_spatial_human_settings)
 * with the reference events, with the events the detector finds on the
 * shank rate, and with the detected heel strikes but the reference toe-offs.
 * The stride-length goal (3 %) is checked where the detected heel strike is
 * within 15 ms of the reference; the rest must stay inside the envelope
 * measured when this was written (docs/stride-length.md §6: -12..+2 %,
 * almost all of it from heel strikes detected ~60 ms late on marker-derived
 * rates), so that a change of the detector or of the spatial code that
 * worsens it shows. */
static void end_to_end(const char* what, const gdStride* ref, const gdStride* det,
                       const gdSpatial* r_ref, const gdSpatial* r_det, const gdSpatial* r_mix,
                       double truth) {
  if (!isfinite(det->hs_time)) {
    printf("%s: no detected stride (the recording starts or ends inside it)\n", what);
    return;
  }
  double ehs = det->hs_time - ref->hs_time, eto = det->to_time - ref->to_time;
  double e_ref = r_ref->length_chord / truth - 1, e_det = r_det->length_chord / truth - 1;
  double e_mix = r_mix->length_chord / truth - 1;
  printf(
      "%s end to end: detected HS %+.0f ms, TO %+.0f ms; chord %+.1f %% (reference events "
      "%+.1f %%, detected HS only %+.1f %%)\n",
      what, 1e3 * ehs, 1e3 * eto, 100 * e_det, 100 * e_ref, 100 * e_mix);
  if (fabs(ehs) <= 0.015) GD_CHECK_MSG(fabs(e_det) < 0.03, "%s: %+.3f", what, e_det);
  GD_CHECK_MSG(e_det > -0.15 && e_det < 0.05, "%s: %+.3f", what, e_det);
}

/* sagittal rate of a foot line heel (or ankle) -> toe, toe up positive:
 * forward angle from the downward vertical, (x, up) columns in any length
 * unit, filtered as the segments (6 Hz zero-lag), then differentiated */
static void foot_rate_2d(double* w, const double* time, const double* hx, const double* hu,
                         const double* tx, const double* tu, size_t n, double rate) {
  double* ang = malloc(n * sizeof(double));
  for (size_t i = 0; i < n; i++) ang[i] = atan2(tx[i] - hx[i], -(tu[i] - hu[i]));
  fill_gaps(ang, n);
  gd_filter_zerolag(ang, ang, n, GD_LOWPASS, 2, 6.0, rate);
  gd_filter_derivative(w, time, ang, n);
  free(ang);
}

/* end to end with the events from a foot (foot rules on the marker-derived
 * foot rate) and the stride length from the thigh and shank (chord form):
 * printed, and checked inside the envelope measured when this was written
 * (docs/stride-length.md §6: -2.1..+6.4 %) */
static void foot_end_to_end(const char* what, const gdStride* ref, const gdStride* det,
                            const gdSpatial* r_det, double truth) {
  if (!isfinite(det->hs_time)) {
    printf("%s, foot events: no detected stride (the recording starts or ends inside it)\n", what);
    return;
  }
  double e = r_det->length_chord / truth - 1;
  printf("%s end to end, events from the foot: HS %+.0f ms, TO %+.0f ms; chord %+.1f %%\n", what,
         1e3 * (det->hs_time - ref->hs_time), 1e3 * (det->to_time - ref->to_time), 100 * e);
  GD_CHECK_MSG(fabs(e) < 0.08, "%s: %+.3f", what, e);
}

/* the strides st[ns] with the heel strikes of det[ns] and their own toe-offs
 * (how much of an end-to-end error the heel strikes alone cause) */
static void mix_strides(gdStride* mx, const gdStride* st, const gdStride* det, size_t ns) {
  for (size_t q = 0; q < ns; q++) {
    mx[q] = st[q];
    mx[q].hs_time = det[q].hs_time;
    mx[q].next_hs_time = det[q].next_hs_time;
  }
}

/* end to end: the strides st[ns] again with events detected on the shank
 * rates themselves (gd_events_detect, default settings, each side apart):
 * det[q] is the detected stride whose HS lies within 0.15 s of st[q]'s (side
 * kept). Returns the number of strides matched; unmatched ones get NaN times. */
static size_t detected_strides_on(gdStride* det, const gdStride* st, size_t ns,
                                  const gdSpatialInput* in, const double* const rate[2],
                                  const gdEventSettings* es);
static size_t detected_strides(gdStride* det, const gdStride* st, size_t ns,
                               const gdSpatialInput* in) {
  const double* const rate[2] = {in->shank_rate[0], in->shank_rate[1]};
  return detected_strides_on(det, st, ns, in, rate, NULL);
}

/* the same with the events detected on rate[side] (e.g. a foot) with es */
static size_t detected_strides_on(gdStride* det, const gdStride* st, size_t ns,
                                  const gdSpatialInput* in, const double* const rate[2],
                                  const gdEventSettings* es) {
  size_t matched = 0;
  for (size_t q = 0; q < ns; q++) {
    memset(&det[q], 0, sizeof det[q]);
    det[q].side = st[q].side;
    det[q].hs_time = det[q].to_time = det[q].ms_time = det[q].next_hs_time = NAN;
  }
  for (int sd = 0; sd < 2; sd++) {
    if (!rate[sd]) continue;
    size_t cap = gd_events_capacity(in->n, in->rate_hz, es), nev = 0, nst = 0;
    gdEvent* ev = malloc(cap * sizeof *ev);
    gdStride* ds = malloc(cap * sizeof *ds);
    if (ev && ds &&
        gd_events_detect(ev, cap, &nev, rate[sd], in->n, in->t0, in->rate_hz, sd, es) ==
            GD_OK &&
        gd_events_strides(ds, cap, &nst, ev, nev, sd, 2.5) == GD_OK)
      for (size_t q = 0; q < ns; q++) {
        if (st[q].side != sd) continue;
        for (size_t j = 0; j < nst; j++)
          if (fabs(ds[j].hs_time - st[q].hs_time) < 0.15) {
            det[q] = ds[j];
            matched++;
            break;
          }
      }
    free(ev);
    free(ds);
  }
  return matched;
}

/* real kinematics: virtual thigh/shank gyroscopes from the GTK treadmill
 * markers (GTRO-LEK thigh, LEK-LM shank, 6 Hz zero-lag, derivative, plus a
 * 2°/s bias), force-plate events; truth = the heel's displacement on the belt
 * between foot-flat instants (belt speed from the heel and 5th metatarsal
 * markers during foot flat) */
static void test_gtk(void) {
  if (!gd_test_data()) {
    printf("SKIP gtk: ../shared/data not found\n");
    return;
  }
  char err[512] = "";
  gdCsvOptions o = gd_csv_default_options;
  o.allow_nonfinite = 1;
  gdTable* t = NULL;
  GD_CHECK_EQ_INT(gd_csv_read(gd_test_path("gtk-leg2d-treadmill-subject7/rawdata.txt"), &o, &t, err,
                              sizeof err),
                  GD_OK);
  if (!t) return;
  enum { GX, GY, KX, KY, AX, AY, HX, MX, NM };
  static const char* const names[NM] = {"RGTRO.PosX", "RGTRO.PosY", "RLEK.PosX", "RLEK.PosY",
                                        "RLM.PosX",   "RLM.PosY",   "RHEE.PosX", "RMT5.PosX"};
  size_t n = t->nrows;
  double* m[NM];
  for (int k = 0; k < NM; k++) {
    m[k] = malloc(n * sizeof(double));
    memcpy(m[k], gd_table_column(t, names[k]), n * sizeof(double));
    fill_gaps(m[k], n);
    GD_CHECK_EQ_INT(gd_filter_zerolag(m[k], m[k], n, GD_LOWPASS, 2, 6.0, 100.0), GD_OK);
  }
  const double* time = gd_table_column(t, "TimeStamp");
  const double* fy = gd_table_column(t, "FP2.ForY");
  double *pt = malloc(n * sizeof(double)), *ps = malloc(n * sizeof(double));
  double *wt = malloc(n * sizeof(double)), *ws = malloc(n * sizeof(double));
  double lt = 0.0, ls = 0.0;
  for (size_t i = 0; i < n; i++) {
    pt[i] = atan2(m[KX][i] - m[GX][i], m[GY][i] - m[KY][i]); /* thigh forward angle */
    ps[i] = atan2(m[AX][i] - m[KX][i], m[KY][i] - m[AY][i]); /* shank forward angle */
    lt += hypot(m[KX][i] - m[GX][i], m[KY][i] - m[GY][i]) / (double)n;
    ls += hypot(m[AX][i] - m[KX][i], m[AY][i] - m[KY][i]) / (double)n;
  }
  gd_filter_derivative(wt, time, pt, n);
  gd_filter_derivative(ws, time, ps, n);
  for (size_t i = 0; i < n; i++) {
    wt[i] += 2.0 * DEG;
    ws[i] -= 2.0 * DEG;
  }
  /* force-plate events (20 N threshold, interpolated crossings) */
  double hs[4], to[4];
  int nhs = 0, nto = 0;
  for (size_t i = 1; i < n; i++) {
    double a = fy[i - 1] - 20.0, b = fy[i] - 20.0;
    if (a < 0 && b >= 0 && nhs < 4)
      hs[nhs++] = time[i - 1] + (time[i] - time[i - 1]) * (-a) / (b - a);
    if (a >= 0 && b < 0 && nto < 4) to[nto++] = time[i - 1] + (time[i] - time[i - 1]) * a / (a - b);
  }
  GD_CHECK_EQ_INT(nhs, 3);
  GD_CHECK_EQ_INT(nto, 2);
  if (nhs == 3 && nto == 2) {
    gdStride st[2];
    memset(st, 0, sizeof st);
    for (int k = 0; k < 2; k++) {
      st[k].side = GD_RIGHT;
      st[k].hs_time = hs[k];
      st[k].to_time = to[k];
      st[k].ms_time = NAN;
      st[k].next_hs_time = hs[k + 1];
    }
    /* belt speed: heel and 5th metatarsal during foot flat */
    double vb = 0.0;
    int cb = 0;
    for (int k = 0; k < 2; k++)
      for (size_t i = 1; i + 1 < n; i++)
        if (time[i] > hs[k] + 0.12 && time[i] < hs[k] + 0.35) {
          vb -= (m[HX][i + 1] - m[HX][i - 1] + m[MX][i + 1] - m[MX][i - 1]) /
                (time[i + 1] - time[i - 1]);
          cb += 2;
        }
    vb /= cb;
    gdSpatial pf[2], hu[2];
    gdSpatialSettings human = gd_spatial_human_settings;
    human.method = GD_STRIDE_AUTO; /* the rocker model (FK here) */
    GD_CHECK_EQ_INT(gd_spatial_strides(pf, st, 2, wt, ws, n, time[0], 100.0, lt, ls, NULL), GD_OK);
    GD_CHECK_EQ_INT(gd_spatial_strides(hu, st, 2, wt, ws, n, time[0], 100.0, lt, ls, &human),
                    GD_OK);
    /* end to end: events detected on the biased shank rate */
    gdSpatialInput in;
    memset(&in, 0, sizeof in);
    in.thigh_rate[GD_RIGHT] = wt;
    in.shank_rate[GD_RIGHT] = ws;
    in.thigh_length[GD_RIGHT] = lt;
    in.shank_length[GD_RIGHT] = ls;
    in.n = n;
    in.t0 = time[0];
    in.rate_hz = 100.0;
    gdStride ds[2];
    gdSpatial de[2];
    gdSpatialSettings chord = gd_spatial_human_settings;
    /* the first stride starts 0.21 s into the recording: no mid-swing before it */
    GD_CHECK_EQ_INT(detected_strides(ds, st, 2, &in), 1);
    GD_CHECK_EQ_INT(gd_spatial_compute(de, ds, 2, &in, &chord), GD_OK);
    gdStride mx[2];
    gdSpatial rm[2];
    mix_strides(mx, st, ds, 2);
    GD_CHECK_EQ_INT(gd_spatial_compute(rm, mx, 2, &in, &chord), GD_OK);
    /* events from the foot (heel -> 5th metatarsal markers) with the foot rules */
    double* wf = malloc(n * sizeof(double));
    foot_rate_2d(wf, time, gd_table_column(t, "RHEE.PosX"), gd_table_column(t, "RHEE.PosY"),
                 gd_table_column(t, "RMT5.PosX"), gd_table_column(t, "RMT5.PosY"), n, 100.0);
    const double* const wfr[2] = {NULL, wf};
    gdStride dfs[2];
    gdSpatial dfe[2];
    detected_strides_on(dfs, st, 2, &in, wfr, &gd_events_foot_settings);
    GD_CHECK_EQ_INT(gd_spatial_compute(dfe, dfs, 2, &in, &chord), GD_OK);
    free(wf);
    /* the same without the bias */
    gdSpatial h0[2];
    for (size_t i = 0; i < n; i++) {
      wt[i] -= 2.0 * DEG;
      ws[i] += 2.0 * DEG;
    }
    GD_CHECK_EQ_INT(gd_spatial_strides(h0, st, 2, wt, ws, n, time[0], 100.0, lt, ls, &human),
                    GD_OK);
    for (int k = 0; k < 2; k++) {
      size_t i1 = (size_t)lround((hs[k] + 0.25 - time[0]) * 100.0);
      size_t i2 = (size_t)lround((hs[k + 1] + 0.25 - time[0]) * 100.0);
      if (i2 >= n) i2 = n - 1;
      double truth = m[HX][i2] - m[HX][i1] + vb * (time[i2] - time[i1]);
      double T = hs[k + 1] - hs[k];
      printf(
          "GTK stride %d (belt %.3f m/s, T %.3f s): truth %.4f m; chord %+.1f %%, point-foot fk "
          "%+.1f %%,"
          " human (rocker %.3f m) fk %+.1f %%; velocity %.3f vs %.3f m/s\n",
          k, vb, T, truth, 100 * (pf[k].length_chord / truth - 1),
          100 * (pf[k].length_fk / truth - 1), GD_SPATIAL_ROCKER_STATURE * (lt + ls) / 0.491,
          100 * (hu[k].length_fk / truth - 1), hu[k].velocity, truth / T);
      char what[32];
      snprintf(what, sizeof what, "GTK stride %d", k);
      end_to_end(what, &st[k], &ds[k], &hu[k], &de[k], &rm[k], truth);
      foot_end_to_end(what, &st[k], &dfs[k], &dfe[k], truth);
      GD_CHECK(fabs(truth - 1.15) < 0.05);
      /* the foot's roll-over matters: the point foot falls short, the rocker is within 3 % */
      GD_CHECK(pf[k].length_fk < 0.95 * truth);
      GD_CHECK_MSG(fabs(hu[k].length_fk / truth - 1) < 0.03, "human fk %.4f vs %.4f",
                   hu[k].length_fk, truth);
      GD_CHECK(fabs(hu[k].velocity - truth / T) < 0.05);
      GD_CHECK(fabs(pf[k].length_chord / truth - 1) < 0.03);
      /* drift removal: the constant bias is removed exactly */
      GD_CHECK_NEAR(hu[k].thigh_drift - h0[k].thigh_drift, 2.0 * DEG, 1e-9);
      GD_CHECK_NEAR(hu[k].shank_drift - h0[k].shank_drift, -2.0 * DEG, 1e-9);
      GD_CHECK_NEAR(hu[k].stride_length, h0[k].stride_length, 1e-9);
    }
  }
  for (int k = 0; k < NM; k++) free(m[k]);
  free(pt);
  free(ps);
  free(wt);
  free(ws);
  gd_table_free(t);
}

/* sagittal forward angle of the segment from point P to point D (C3D table,
 * mm), in the plane of progression fwd (horizontal unit vector), z up */
static void c3d_angle(double* ang, const gdTable* t, const char* p, const char* d,
                      const double fwd[2], size_t n) {
  char b[6][48];
  const char ax[3] = {'x', 'y', 'z'};
  for (int k = 0; k < 3; k++) {
    snprintf(b[k], sizeof b[k], "A22:%s_%c_mm", p, ax[k]);
    snprintf(b[3 + k], sizeof b[3 + k], "A22:%s_%c_mm", d, ax[k]);
  }
  const double* c[6];
  for (int k = 0; k < 6; k++) c[k] = gd_table_column(t, b[k]);
  for (size_t i = 0; i < n; i++) {
    if (!c[0] || !c[3]) {
      ang[i] = NAN;
      continue;
    }
    double vx = c[3][i] - c[0][i], vy = c[4][i] - c[1][i], vz = c[5][i] - c[2][i];
    ang[i] = atan2(vx * fwd[0] + vy * fwd[1], -vz);
  }
}

/* real kinematics with both legs: gait-pig.c3d (Plug-in Gait, 50 Hz), virtual
 * gyroscopes from the bone axes (knee/ankle joint centres FEO/TIO and the
 * proximal axis points FEP/TIP), events from the EVENT group; truth: the
 * file's ANALYSIS stride lengths (R 1.2714 m, L 1.3054 m). The bone
 * outputs end at frame 114 (2.26 s), so the strides inside that window are
 * used: L 0.570-1.520 s and R 1.036-2.000 s. */
static void test_pig(void) {
  if (!gd_test_data()) return;
  gdC3d* c = NULL;
  char err[256] = "";
  GD_CHECK_EQ_INT(
      gd_c3d_open(&c, gd_test_path("c3d-org-samples/sample_03/gait-pig.c3d"), err, sizeof err),
      GD_OK);
  if (!c) return;
  gdTable* t = NULL;
  GD_CHECK_EQ_INT(gd_c3d_points_table(c, 1, &t, err, sizeof err), GD_OK);
  double rate = gd_c3d_info(c)->point_rate;
  if (!t) {
    gd_c3d_close(c);
    return;
  }
  size_t n = t->nrows;
  const double* time = gd_table_column(t, "time_s");
  const double *sx = gd_table_column(t, "A22:SACR_x_mm"), *sy = gd_table_column(t, "A22:SACR_y_mm");
  GD_CHECK(sx && sy && time);
  if (!sx || !sy || !time) {
    gd_table_free(t);
    gd_c3d_close(c);
    return;
  }
  double fwd[2] = {sx[n - 1] - sx[0], sy[n - 1] - sy[0]}, fn = hypot(fwd[0], fwd[1]);
  fwd[0] /= fn;
  fwd[1] /= fn;
  /* usable window: frames where the bone outputs exist */
  const double* feo = gd_table_column(t, "A22:LFEO_x_mm");
  size_t nv = 0;
  while (feo && nv < n && isfinite(feo[nv])) nv++;
  GD_CHECK(nv > 100);
  double* w[2][2];
  double ls[2];
  static const char* const seg[2][4] = {{"LFEP", "LFEO", "LTIP", "LTIO"},
                                        {"RFEP", "RFEO", "RTIP", "RTIO"}};
  for (int k = 0; k < 2; k++) {
    for (int j = 0; j < 2; j++) {
      double* ang = malloc(nv * sizeof(double));
      w[k][j] = malloc(nv * sizeof(double));
      c3d_angle(ang, t, seg[k][2 * j], seg[k][2 * j + 1], fwd, nv);
      gd_filter_zerolag(ang, ang, nv, GD_LOWPASS, 2, 6.0, rate);
      gd_filter_derivative(w[k][j], time, ang, nv);
      free(ang);
    }
    /* shank = knee to ankle joint centre; thigh by the anthropometric ratio 0.245/0.246 */
    char bk[3][40], ba[3][40];
    const char ax[3] = {'x', 'y', 'z'};
    for (int q = 0; q < 3; q++) {
      snprintf(bk[q], sizeof bk[q], "A22:%s_%c_mm", seg[k][1], ax[q]);
      snprintf(ba[q], sizeof ba[q], "A22:%s_%c_mm", seg[k][3], ax[q]);
    }
    double L = 0.0;
    for (size_t i = 0; i < nv; i++) {
      double d2 = 0.0;
      for (int q = 0; q < 3; q++) {
        double dd = gd_table_column(t, bk[q])[i] - gd_table_column(t, ba[q])[i];
        d2 += dd * dd;
      }
      L += sqrt(d2) / 1000.0 / (double)nv;
    }
    ls[k] = L;
  }
  /* strides inside the window from the EVENT group (Left = 0, Right = 1 here) */
  double hs[2][4], to[2][4];
  int nh[2] = {0, 0}, nt[2] = {0, 0};
  for (int i = 0; i < gd_c3d_info(c)->event_count; i++) {
    gdC3dEvent e;
    if (gd_c3d_event(c, i, &e) != GD_OK) continue;
    int k = e.context[0] == 'L' ? 0 : 1;
    if (strstr(e.label, "Strike") && nh[k] < 4) hs[k][nh[k]++] = e.time;
    if (strstr(e.label, "Off") && nt[k] < 4) to[k][nt[k]++] = e.time;
  }
  double tend = time[nv - 1];
  gdStride st[8];
  size_t ns = 0;
  for (int k = 0; k < 2; k++)
    for (int a = 0; a + 1 < nh[k]; a++) {
      if (hs[k][a + 1] > tend) continue;
      memset(&st[ns], 0, sizeof st[ns]);
      st[ns].side = k == 0 ? GD_LEFT : GD_RIGHT;
      st[ns].hs_time = hs[k][a];
      st[ns].next_hs_time = hs[k][a + 1];
      st[ns].to_time = NAN;
      for (int b = 0; b < nt[k]; b++)
        if (to[k][b] > hs[k][a] && to[k][b] < hs[k][a + 1]) st[ns].to_time = to[k][b];
      st[ns].ms_time = NAN;
      ns++;
    }
  GD_CHECK_EQ_INT(ns, 2);
  gdSpatialInput in;
  memset(&in, 0, sizeof in);
  for (int k = 0; k < 2; k++) {
    int sd = k == 0 ? GD_LEFT : GD_RIGHT;
    in.thigh_rate[sd] = w[k][0];
    in.shank_rate[sd] = w[k][1];
    in.shank_length[sd] = ls[k];
    in.thigh_length[sd] = ls[k] * 0.245 / 0.246;
  }
  in.n = nv;
  in.t0 = time[0];
  in.rate_hz = rate;
  gdSpatial pf[8], hu[8];
  gdSpatialSettings human = gd_spatial_human_settings;
  GD_CHECK_EQ_INT(gd_spatial_compute(pf, st, ns, &in, NULL), GD_OK);
  GD_CHECK_EQ_INT(gd_spatial_compute(hu, st, ns, &in, &human), GD_OK);
  gdStride ds[8];
  gdSpatial de[8];
  GD_CHECK_EQ_INT(detected_strides(ds, st, ns, &in), ns);
  GD_CHECK_EQ_INT(gd_spatial_compute(de, ds, ns, &in, &human), GD_OK);
  gdStride mx[8];
  gdSpatial rm[8];
  mix_strides(mx, st, ds, ns);
  GD_CHECK_EQ_INT(gd_spatial_compute(rm, mx, ns, &in, &human), GD_OK);
  /* events from foot rates (ankle -> toe markers) with the foot rules */
  double* wf[2];
  for (int k = 0; k < 2; k++) {
    double* ang = malloc(nv * sizeof(double));
    wf[k] = malloc(nv * sizeof(double));
    c3d_angle(ang, t, k == 0 ? "LANK" : "RANK", k == 0 ? "LTOE" : "RTOE", fwd, nv);
    fill_gaps(ang, nv);
    gd_filter_zerolag(ang, ang, nv, GD_LOWPASS, 2, 6.0, rate);
    gd_filter_derivative(wf[k], time, ang, nv);
    free(ang);
  }
  const double* const wfr[2] = {wf[0], wf[1]};
  gdStride dfs[8];
  gdSpatial dfe[8];
  size_t nfm = detected_strides_on(dfs, st, ns, &in, wfr, &gd_events_foot_settings);
  GD_CHECK_EQ_INT(gd_spatial_compute(dfe, dfs, ns, &in, &human), GD_OK);
  GD_CHECK_EQ_INT(nfm, ns);
  for (size_t k = 0; k < ns; k++)
    foot_end_to_end(st[k].side == GD_LEFT ? "gait-pig L" : "gait-pig R", &st[k], &dfs[k], &dfe[k],
                    st[k].side == GD_LEFT ? 1.3054 : 1.2714);
  free(wf[0]), free(wf[1]);
  for (size_t k = 0; k < ns; k++) {
    double truth = st[k].side == GD_LEFT ? 1.3054 : 1.2714;
    end_to_end(st[k].side == GD_LEFT ? "gait-pig L" : "gait-pig R", &st[k], &ds[k], &hu[k], &de[k],
               &rm[k], truth);
    printf(
        "gait-pig %s stride %.3f-%.3f s: ANALYSIS %.4f m; chord %+.1f %%, point-foot %s %+.1f %%,"
        " human %s %+.1f %% (fk %+.1f %%)\n",
        st[k].side == GD_LEFT ? "L" : "R", st[k].hs_time, st[k].next_hs_time, truth,
        100 * (pf[k].length_chord / truth - 1), gd_spatial_method_str(pf[k].method),
        100 * (pf[k].stride_length / truth - 1), gd_spatial_method_str(hu[k].method),
        100 * (hu[k].stride_length / truth - 1), 100 * (hu[k].length_fk / truth - 1));
    GD_CHECK_MSG(fabs(hu[k].stride_length / truth - 1) < 0.03, "human %.4f vs %.4f",
                 hu[k].stride_length, truth);
    GD_CHECK(pf[k].stride_length < 0.95 * truth);
  }
  for (int k = 0; k < 2; k++)
    for (int j = 0; j < 2; j++) free(w[k][j]);
  gd_table_free(t);
  gd_c3d_close(c);
}

/* real kinematics, 3-D: OpenSim subject01_walk1.trc (60 Hz, both legs, on a
 * treadmill: the stance heel moves back at the belt speed). Virtual
 * gyroscopes as a strapped sensor sees them: each thigh/shank marker cluster
 * (Upper, Front, Rear; 6 Hz) gives a rotation matrix R(t), the world rate
 * is vee(Ṙ Rᵀ) and its medio-lateral (z) part is the sagittal rate (a plain
 * sagittal projection of one cluster line underestimates the rotation range
 * by 10-15 % against the IK angles). Events from the heel (HS: forward
 * velocity + -> −) and toe (TO: − -> +). Truth: belt speed (heel in foot
 * flat) × stride time. Segment lengths: tibia 0.4251 m (scaled model),
 * thigh by the ratio 0.245/0.246. */
static void test_osim(void) {
  if (!gd_test_data()) return;
  gdTable* t = NULL;
  char err[256] = "";
  GD_CHECK_EQ_INT(gd_trc_read(gd_test_path("opensim-gait2354-subject01/subject01_walk1.trc"), &t,
                              err, sizeof err),
                  GD_OK);
  if (!t) return;
  size_t n = t->nrows;
  const double* time = gd_table_column(t, "time_s");
  const double rate = 60.0;
  static const char* const side_name[2] = {"L", "R"};
  double* w[2][2] = {{NULL, NULL}, {NULL, NULL}};
  double hs[2][4], to[2][4], belt[2] = {0, 0};
  int nh[2] = {0, 0}, nt[2] = {0, 0}, ok = time != NULL;
  double(*R)[9] = malloc(n * sizeof *R);
  double* buf = malloc(n * sizeof(double));
  for (int k = 0; k < 2 && ok; k++) {
    for (int j = 0; j < 2 && ok; j++) {
      /* cluster frame: e1 = Rear -> Front, e3 = e1 × (Upper − mid), e2 = e3 × e1 */
      double* P[3][3];
      static const char* const part[3] = {"Upper", "Front", "Rear"};
      for (int m = 0; m < 3; m++)
        for (int d = 0; d < 3; d++) {
          char name[64];
          snprintf(name, sizeof name, "%s.%s.%s_%c_mm", side_name[k], j ? "Shank" : "Thigh",
                   part[m], "xyz"[d]);
          const double* c = gd_table_column(t, name);
          P[m][d] = malloc(n * sizeof(double));
          if (!c) {
            ok = 0;
            memset(P[m][d], 0, n * sizeof(double));
          } else {
            memcpy(P[m][d], c, n * sizeof(double));
            fill_gaps(P[m][d], n);
            gd_filter_zerolag(P[m][d], P[m][d], n, GD_LOWPASS, 2, 6.0, rate);
          }
        }
      for (size_t i = 0; i < n; i++) {
        double e1[3], e2[3], e3[3];
        for (int d = 0; d < 3; d++) {
          e1[d] = P[1][d][i] - P[2][d][i];
          e2[d] = P[0][d][i] - 0.5 * (P[1][d][i] + P[2][d][i]);
        }
        double nn = sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
        for (int d = 0; d < 3; d++) e1[d] /= nn;
        e3[0] = e1[1] * e2[2] - e1[2] * e2[1];
        e3[1] = e1[2] * e2[0] - e1[0] * e2[2];
        e3[2] = e1[0] * e2[1] - e1[1] * e2[0];
        nn = sqrt(e3[0] * e3[0] + e3[1] * e3[1] + e3[2] * e3[2]);
        for (int d = 0; d < 3; d++) e3[d] /= nn;
        e2[0] = e3[1] * e1[2] - e3[2] * e1[1];
        e2[1] = e3[2] * e1[0] - e3[0] * e1[2];
        e2[2] = e3[0] * e1[1] - e3[1] * e1[0];
        for (int d = 0; d < 3; d++) {
          R[i][3 * d] = e1[d];
          R[i][3 * d + 1] = e2[d];
          R[i][3 * d + 2] = e3[d];
        }
      }
      /* world rate about z (lateral; x forward, y up): (Ṙ Rᵀ)₁₀ */
      w[k][j] = malloc(n * sizeof(double));
      for (size_t i = 0; i < n; i++) {
        size_t a = i ? i - 1 : 0, b = i + 1 < n ? i + 1 : n - 1;
        double dt = time[b] - time[a], w10 = 0.0, w01 = 0.0;
        for (int m = 0; m < 3; m++) {
          w10 += (R[b][3 + m] - R[a][3 + m]) / dt * R[i][m];
          w01 += (R[b][m] - R[a][m]) / dt * R[i][3 + m];
        }
        w[k][j][i] = 0.5 * (w10 - w01);
      }
      for (int m = 0; m < 3; m++)
        for (int d = 0; d < 3; d++) free(P[m][d]);
    }
    /* events and belt speed from the heel and toe */
    char hn[32], tn[32];
    snprintf(hn, sizeof hn, "%s.Heel_x_mm", side_name[k]);
    snprintf(tn, sizeof tn, "%s.Toe.Tip_x_mm", side_name[k]);
    const double *hx = gd_table_column(t, hn), *tx = gd_table_column(t, tn);
    if (!hx || !tx) {
      ok = 0;
      break;
    }
    double* vh = malloc(n * sizeof(double));
    double* vt = malloc(n * sizeof(double));
    memcpy(buf, hx, n * sizeof(double));
    gd_filter_zerolag(buf, buf, n, GD_LOWPASS, 2, 6.0, rate);
    gd_filter_derivative(vh, time, buf, n);
    memcpy(buf, tx, n * sizeof(double));
    gd_filter_zerolag(buf, buf, n, GD_LOWPASS, 2, 6.0, rate);
    gd_filter_derivative(vt, time, buf, n);
    for (size_t i = 1; i < n; i++) {
      if (vh[i - 1] > 0 && vh[i] <= 0 && nh[k] < 4)
        hs[k][nh[k]++] = time[i - 1] + (time[i] - time[i - 1]) * vh[i - 1] / (vh[i - 1] - vh[i]);
      if (vt[i - 1] < 0 && vt[i] >= 0 && nt[k] < 4)
        to[k][nt[k]++] = time[i - 1] + (time[i] - time[i - 1]) * (-vt[i - 1]) / (vt[i] - vt[i - 1]);
    }
    int c = 0;
    for (int q = 0; q < nh[k]; q++)
      for (size_t i = 0; i < n; i++)
        if (time[i] > hs[k][q] + 0.1 && time[i] < hs[k][q] + 0.35) {
          belt[k] -= vh[i] / 1000.0;
          c++;
        }
    belt[k] = c ? belt[k] / c : NAN;
    free(vh);
    free(vt);
  }
  GD_CHECK(ok);
  gdStride st[8];
  size_t ns = 0;
  for (int k = 0; k < 2 && ok; k++)
    for (int q = 0; q + 1 < nh[k] && ns < 8; q++) {
      memset(&st[ns], 0, sizeof st[ns]);
      st[ns].side = k == 0 ? GD_LEFT : GD_RIGHT;
      st[ns].hs_time = hs[k][q];
      st[ns].next_hs_time = hs[k][q + 1];
      st[ns].to_time = NAN;
      st[ns].ms_time = NAN;
      for (int b = 0; b < nt[k]; b++)
        if (to[k][b] > hs[k][q] && to[k][b] < hs[k][q + 1]) st[ns].to_time = to[k][b];
      ns++;
    }
  GD_CHECK_EQ_INT(ns, 2);
  if (ok && ns == 2) {
    gdSpatialInput in;
    memset(&in, 0, sizeof in);
    for (int k = 0; k < 2; k++) {
      int sd = k == 0 ? GD_LEFT : GD_RIGHT;
      in.thigh_rate[sd] = w[k][0];
      in.shank_rate[sd] = w[k][1];
      in.shank_length[sd] = 0.4251;
      in.thigh_length[sd] = 0.4251 * 0.245 / 0.246;
    }
    in.n = n;
    in.t0 = time[0];
    in.rate_hz = rate;
    gdSpatial pf[8], hu[8];
    gdSpatialSettings human = gd_spatial_human_settings;
    GD_CHECK_EQ_INT(gd_spatial_compute(pf, st, ns, &in, NULL), GD_OK);
    GD_CHECK_EQ_INT(gd_spatial_compute(hu, st, ns, &in, &human), GD_OK);
    gdStride ds[8];
    gdSpatial de[8];
    GD_CHECK(detected_strides(ds, st, ns, &in) >= 1);
    GD_CHECK_EQ_INT(gd_spatial_compute(de, ds, ns, &in, &human), GD_OK);
    /* events from the feet (heel -> toe tip markers) with the foot rules */
    double* wf[2];
    for (int k = 0; k < 2; k++) {
      char a[4][48];
      snprintf(a[0], sizeof a[0], "%s.Heel_x_mm", side_name[k]);
      snprintf(a[1], sizeof a[1], "%s.Heel_y_mm", side_name[k]);
      snprintf(a[2], sizeof a[2], "%s.Toe.Tip_x_mm", side_name[k]);
      snprintf(a[3], sizeof a[3], "%s.Toe.Tip_y_mm", side_name[k]);
      wf[k] = malloc(n * sizeof(double));
      foot_rate_2d(wf[k], time, gd_table_column(t, a[0]), gd_table_column(t, a[1]), gd_table_column(t, a[2]),
                   gd_table_column(t, a[3]), n, rate);
    }
    const double* const wfr[2] = {wf[0], wf[1]};
    gdStride dfs[8];
    gdSpatial dfe[8];
    detected_strides_on(dfs, st, ns, &in, wfr, &gd_events_foot_settings);
    GD_CHECK_EQ_INT(gd_spatial_compute(dfe, dfs, ns, &in, &human), GD_OK);
    free(wf[0]), free(wf[1]);
    gdStride mx[8];
    gdSpatial rm[8];
    mix_strides(mx, st, ds, ns);
    GD_CHECK_EQ_INT(gd_spatial_compute(rm, mx, ns, &in, &human), GD_OK);
    for (size_t q = 0; q < ns; q++) {
      int k = st[q].side == GD_LEFT ? 0 : 1;
      double T = st[q].next_hs_time - st[q].hs_time, truth = belt[k] * T;
      end_to_end(k ? "subject01 R" : "subject01 L", &st[q], &ds[q], &hu[q], &de[q], &rm[q], truth);
      foot_end_to_end(k ? "subject01 R" : "subject01 L", &st[q], &dfs[q], &dfe[q], truth);
      printf(
          "subject01 %s stride %.3f-%.3f s (belt %.3f m/s): truth %.4f m; chord %+.1f %%, "
          "point-foot %s %+.1f %%,"
          " rocker fk %+.1f %%\n",
          side_name[k], st[q].hs_time, st[q].next_hs_time, belt[k], truth,
          100 * (pf[q].length_chord / truth - 1), gd_spatial_method_str(pf[q].method),
          100 * (pf[q].stride_length / truth - 1), 100 * (hu[q].length_fk / truth - 1));
      GD_CHECK(fabs(truth - 1.36) < 0.05);
      GD_CHECK_MSG(fabs(hu[q].stride_length / truth - 1) < 0.05, "human %.4f vs %.4f",
                   hu[q].stride_length, truth);
      GD_CHECK(pf[q].stride_length < 0.9 * truth);
    }
  }
  for (int k = 0; k < 2; k++)
    for (int j = 0; j < 2; j++) free(w[k][j]);
  free(R);
  free(buf);
  gd_table_free(t);
}

int main(void) {
  test_geometry();
  test_integration();
  test_drift();
  test_exact();
  test_noisy();
  test_mismatch();
  test_rocker();
  test_bad_input();
  test_prefix_windows();
  test_gtk();
  test_pig();
  test_osim();
  return gd_test_result();
}
