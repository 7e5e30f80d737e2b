/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of percent-of-capacity (src/trial/capacity.c): synthetic trials where the
 * answer is known in closed form (percent, time above thresholds, the
 * 101-point curve with its mean and SD, stance/swing split), error handling
 * and allocation failures. The real-data figures are in test_capacity_data.c. */
#include <math.h>

#include "gaitdyn/trial/capacity.h"
#include "core/internal.h"
#include "test.h"

#define PI 3.14159265358979323846

static const gdMvtSubject subj = {GD_MVT_MALE, GD_MVT_AGE_18_25, 75.0, 1.75};

/* percent(t) on a uniform grid: torque chosen as p(t)/100 · T_max so the
 * expected percent is p(t) exactly; the knee moves, so T_max varies */
typedef struct trial {
  size_t n;
  double t[4001], angle[4001], vel[4001], torque[4001], want[4001];
} trial;

static trial tr;

static double p_of(double t, double T, double a1, double a2) {
  /* stride 1 on [0, T): a1 sin; stride 2 on [T, 2T]: a2 sin */
  double amp = t < T ? a1 : a2;
  return amp * fabs(sin(PI * t / T));
}

static void make(double T, double a1, double a2, int sign_flip) {
  tr.n = 4001;
  for (size_t i = 0; i < tr.n; i++) {
    double t = 2.0 * T * (double)i / (double)(tr.n - 1);
    tr.t[i] = t;
    tr.angle[i] = 0.6 + 0.4 * sin(2 * PI * t / T);          /* knee flexion, rad */
    tr.vel[i] = 0.4 * 2 * PI / T * cos(2 * PI * t / T);      /* its exact rate */
    double sgn = sign_flip && sin(2 * PI * t / T) < 0 ? -1.0 : 1.0; /* flexor / extensor torque */
    gdMvtDirection dir = sgn > 0 ? GD_MVT_FLEXION : GD_MVT_EXTENSION;
    gdMvtResult r;
    gd_mvt_torque(&subj, GD_MVT_KNEE, dir, tr.angle[i], gd_mvt_omega(dir, tr.vel[i]), NULL, &r);
    tr.want[i] = p_of(t, T, a1, a2);
    tr.torque[i] = sgn * tr.want[i] / 100.0 * r.total;
  }
}

static gdCapacityInput input(const double* hs, size_t nhs, const double* to, size_t nto) {
  gdCapacityInput in = {GD_MVT_KNEE, tr.n, tr.t, tr.angle, tr.vel, tr.torque, hs, nhs, to, nto};
  return in;
}

static void test_known_curve(void) {
  const double T = 1.0;
  make(T, 80.0, 60.0, 1);
  double hs[] = {0.0, 1.0, 2.0}, to[] = {0.6, 1.6};
  gdCapacityInput in = input(hs, 3, to, 2);
  gdCapacityResult* r = NULL;
  char err[256] = "";
  GD_CHECK(gd_capacity_run(&subj, &in, NULL, &r, err, sizeof err) == GD_OK);
  if (!r) return;
  /* per-sample percent equals the constructed one, both torque signs */
  double maxerr = 0;
  for (size_t i = 0; i < tr.n; i++) maxerr = fmax(maxerr, fabs(r->percent[i] - tr.want[i]));
  GD_CHECK(maxerr < 1e-9);
  /* direction follows the torque sign */
  GD_CHECK(r->direction[100] == GD_MVT_FLEXION && r->direction[3500] == GD_MVT_EXTENSION);
  GD_CHECK_EQ_INT(r->n_strides, 2);
  GD_CHECK_NEAR(r->stride[0].peak, 80.0, 1e-3);
  GD_CHECK_NEAR(r->stride[0].t_peak, 0.5, 1e-3);
  GD_CHECK_NEAR(r->stride[1].peak, 60.0, 1e-3);
  /* time above L for amp·sin on [0, T]: T (1 − 2 asin(L/amp)/π) */
  for (int k = 0; k < 3; k++) {
    double L = r->thresholds[k];
    double w1 = L < 80 ? T * (1 - 2 * asin(L / 80.0) / PI) : 0.0;
    double w2 = L < 60 ? T * (1 - 2 * asin(L / 60.0) / PI) : 0.0;
    GD_CHECK_NEAR(r->stride[0].time_above[k], w1, 1e-4);
    GD_CHECK_NEAR(r->stride[1].time_above[k], w2, 1e-4);
    GD_CHECK_NEAR(r->stride[0].frac_above[k], w1 / T, 1e-4);
  }
  GD_CHECK(r->stride[1].time_above[2] == 0.0); /* 60 % never reaches 75 % */
  /* stance 0..0.6: peak 80 at 0.5; swing 0.6..1: sin falls from sin(0.6π) */
  GD_CHECK_NEAR(r->stride[0].peak_stance, 80.0, 1e-3);
  GD_CHECK_NEAR(r->stride[0].peak_swing, 80.0 * sin(0.6 * PI), 1e-2);
  GD_CHECK_NEAR(r->stride[0].t_toe_off, 0.6, 1e-12);
  GD_CHECK(r->phase[100] == GD_PHASE_STANCE && r->phase[1400] == GD_PHASE_SWING);
  GD_CHECK_NEAR(r->peak, 80.0, 1e-3);
  GD_CHECK_NEAR(r->peak_stance, 80.0, 1e-3);
  /* 101-point curve: mean 70 |sin|, sample SD sqrt(2)·10 |sin| */
  GD_CHECK_EQ_INT(r->n_points, 101);
  double me = 0, se = 0;
  for (int p = 0; p < 101; p++) {
    double s = sin(PI * p / 100.0);
    me = fmax(me, fabs(r->cycle_mean[p] - 70.0 * s));
    se = fmax(se, fabs(r->cycle_sd[p] - sqrt(200.0) * s));
  }
  GD_CHECK_MSG(me < 1e-3, "mean curve max error %g", me);
  GD_CHECK_MSG(se < 1e-3, "sd curve max error %g", se);
  GD_CHECK_NEAR(r->cycle_mean[50], 70.0, 1e-6);
  GD_CHECK_NEAR(r->cycle_mean[0], 0.0, 1e-9);
  gd_capacity_free(r);
}

/* strides of different durations normalise onto the same curve */
static void test_normalize(void) {
  double t[300], x[300];
  /* two strides of 1.0 s and 1.5 s with the same shape in cycle % */
  size_t n = 0;
  for (int i = 0; i <= 100; i++, n++) {
    t[n] = i * 0.01;
    x[n] = sin(PI * i / 100.0);
  }
  for (int i = 1; i <= 150; i++, n++) {
    t[n] = 1.0 + i * 0.01;
    x[n] = sin(PI * i / 150.0);
  }
  double a[101], b[101];
  GD_CHECK(gd_capacity_normalize(a, 101, t, x, n, 0.0, 1.0) == GD_OK);
  GD_CHECK(gd_capacity_normalize(b, 101, t, x, n, 1.0, 2.5) == GD_OK);
  double d = 0;
  for (int k = 0; k < 101; k++) d = fmax(d, fabs(a[k] - b[k]));
  GD_CHECK(d < 2e-4); /* linear interpolation error of the 1.5 s stride */
  GD_CHECK_NEAR(a[37], sin(0.37 * PI), 1e-12);
  GD_CHECK(gd_capacity_normalize(a, 101, t, x, n, 0.5, 3.0) == GD_ERR_DOMAIN);
  GD_CHECK(gd_capacity_normalize(a, 1, t, x, n, 0.0, 1.0) == GD_ERR_ARG);
  /* time above on a triangle 0 -> 100 -> 0 over 2 s: above 25 for 1.5 s */
  double tt[3] = {0, 1, 2}, xx[3] = {0, 100, 0};
  GD_CHECK_NEAR(gd_capacity_time_above(tt, xx, 3, 25.0, 0, 2), 1.5, 1e-12);
  GD_CHECK_NEAR(gd_capacity_time_above(tt, xx, 3, 25.0, 0.5, 2), 1.25, 1e-12);
  GD_CHECK_NEAR(gd_capacity_time_above(tt, xx, 3, 100.0, 0, 2), 0.0, 1e-12);
}

/* concentric vs eccentric: the same flexor torque is a larger share of the
 * capacity when the knee flexes (concentric) than when it extends */
static void test_sample(void) {
  double pc, pe;
  gdMvtResult c;
  GD_CHECK(gd_capacity_sample(&subj, GD_MVT_KNEE, 0.5, +4.0, 20.0, NULL, &pc, &c) == GD_OK);
  GD_CHECK(gd_capacity_sample(&subj, GD_MVT_KNEE, 0.5, -4.0, 20.0, NULL, &pe, NULL) == GD_OK);
  GD_CHECK(pc > pe);
  GD_CHECK_NEAR(pc, 100.0 * 20.0 / c.total, 1e-12);
  /* beyond the cosine's range the capacity is 0: divided by min_capacity 1 N·m */
  double px;
  GD_CHECK(gd_capacity_sample(&subj, GD_MVT_KNEE, 3.0, 0.0, -2.0, NULL, &px, &c) == GD_OK);
  GD_CHECK(c.flags & GD_MVT_FLAG_COS_CLAMPED);
  GD_CHECK_NEAR(px, 200.0, 1e-9);
}

static void test_errors(void) {
  make(1.0, 50, 50, 0);
  double hs[] = {0.0, 1.0, 2.0}, bad_hs[] = {1.0, 0.5};
  gdCapacityInput in = input(hs, 3, NULL, 0);
  gdCapacityResult* r = (gdCapacityResult*)1;
  char err[256] = "";
  GD_CHECK(gd_capacity_run(NULL, &in, NULL, &r, err, sizeof err) == GD_ERR_ARG && r == NULL);
  in.heel_strike = bad_hs;
  in.n_heel_strike = 2;
  GD_CHECK(gd_capacity_run(&subj, &in, NULL, &r, err, sizeof err) == GD_ERR_ARG);
  GD_CHECK(strstr(err, "heel strikes") != NULL);
  in = input(hs, 3, NULL, 0);
  double keep = tr.torque[7];
  tr.torque[7] = NAN;
  GD_CHECK(gd_capacity_run(&subj, &in, NULL, &r, err, sizeof err) == GD_ERR_NONFINITE);
  GD_CHECK(strstr(err, "sample 7") != NULL);
  tr.torque[7] = keep;
  gdCapacitySettings st = gd_capacity_default_settings;
  st.n_points = 1;
  GD_CHECK(gd_capacity_run(&subj, &in, &st, &r, err, sizeof err) == GD_ERR_ARG);
  /* no toe-offs: phases unknown, stride peaks still there */
  GD_CHECK(gd_capacity_run(&subj, &in, NULL, &r, err, sizeof err) == GD_OK);
  GD_CHECK(r && isnan(r->peak_swing) && isnan(r->stride[0].peak_stance) && r->n_strides == 2);
  gd_capacity_free(r);
  /* one heel strike: no strides, no curve, per-sample figures only */
  in.n_heel_strike = 1;
  GD_CHECK(gd_capacity_run(&subj, &in, NULL, &r, err, sizeof err) == GD_OK);
  GD_CHECK(r && r->n_strides == 0 && r->cycle_mean == NULL && r->peak > 49.0);
  gd_capacity_free(r);
  /* every allocation failure is reported and leaks nothing */
  in.n_heel_strike = 3;
  for (long k = 1; k <= 12; k++) {
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(k);
    gdStatus s = gd_capacity_run(&subj, &in, NULL, &r, err, sizeof err);
    gdi_alloc_fail_at(0);
    if (s == GD_OK) gd_capacity_free(r);
    GD_CHECK(s == GD_OK || s == GD_ERR_NOMEM);
    GD_CHECK_EQ_INT(gdi_alloc_outstanding(), 0);
  }
}

/* contact events of a force that rises and falls through the threshold, with a gap */
static void test_contact_events(void) {
  double t[11], f[11], hs[4], to[4];
  size_t nhs, nto;
  for (int i = 0; i < 11; i++) {
    t[i] = 0.1 * i;
    f[i] = i < 3 || i > 7 ? 0.0 : 600.0; /* contact from between 0.2-0.3 to 0.7-0.8 s */
  }
  f[5] = NAN;
  GD_CHECK(gd_capacity_contact_events(t, f, 11, 20.0, hs, 4, &nhs, to, 4, &nto) == GD_OK);
  GD_CHECK_EQ_INT(nhs, 1);
  GD_CHECK_EQ_INT(nto, 1);
  GD_CHECK_NEAR(hs[0], 0.2 + 0.1 * 20.0 / 600.0, 1e-12);
  GD_CHECK_NEAR(to[0], 0.7 + 0.1 * (580.0 / 600.0), 1e-12);
  GD_CHECK(gd_capacity_contact_events(t, f, 11, NAN, hs, 4, &nhs, to, 4, &nto) == GD_ERR_ARG);
}

/* the capacity defaults carry the strength model's defaults */
static void test_defaults(void) {
  const gdMvtSettings* a = &gd_capacity_default_settings.mvt;
  GD_CHECK(a->clamp_cosine == gd_mvt_default_settings.clamp_cosine);
  GD_CHECK(a->eccentric == gd_mvt_default_settings.eccentric);
  GD_CHECK(a->include_passive == gd_mvt_default_settings.include_passive);
  GD_CHECK(gd_capacity_default_settings.n_points == 101 && gd_capacity_default_settings.n_thresholds == 3);
}

int main(void) {
  test_defaults();
  test_contact_events();
  test_known_curve();
  test_normalize();
  test_sample();
  test_errors();
  return gd_test_result();
}
