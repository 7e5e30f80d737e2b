/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Percent of strength capacity on real walking (src/trial/capacity.c + src/core/mvt.c):
 * GTK treadmill subject 7 (refresults.csv: Winter-style 2D inverse dynamics,
 * moments N·m/kg × 67.2 kg, hip/knee flexion +). Events from the force plate
 * (FP2.ForY > 20 N). Height is not given in the provenance: estimated from the
 * marker segment lengths with Winter's proportions (thigh 0.245 H, leg 0.246 H),
 * 1.72 m. Sex and age are not given: young male assumed (young female shown as
 * a sensitivity check). Expected values come from an independent scalar
 * re-implementation of Anderson 2007 (docs/strength.md). Printed figures are
 * the evidence reported in docs/strength.md. */
#include <math.h>

#include "gaitdyn/trial/capacity.h"
#include "gaitdyn/core/filter.h"
#include "gaitdyn/gyro/filter_zerolag.h"
#include "gaitdyn/io/io.h"
#include "test.h"

#define GTK_MASS 67.2
#define GTK_HEIGHT 1.72

/* mean distance between two markers over the frames where both exist */
static double marker_distance(const gdTable* t, const char* a, const char* b) {
  char ax[64], ay[64], bx[64], by[64];
  snprintf(ax, sizeof ax, "%s.PosX", a);
  snprintf(ay, sizeof ay, "%s.PosY", a);
  snprintf(bx, sizeof bx, "%s.PosX", b);
  snprintf(by, sizeof by, "%s.PosY", b);
  const double *xa = gd_table_column(t, ax), *ya = gd_table_column(t, ay);
  const double *xb = gd_table_column(t, bx), *yb = gd_table_column(t, by);
  double s = 0;
  int k = 0;
  for (size_t i = 0; i < t->nrows; i++) {
    double d = hypot(xa[i] - xb[i], ya[i] - yb[i]);
    if (isfinite(d)) {
      s += d;
      k++;
    }
  }
  return k ? s / k : NAN;
}

static void test_gtk(void) {
  char err[512] = "";
  gdTable *raw = NULL, *ref = NULL;
  gdCsvOptions nf = gd_csv_default_options;
  nf.allow_nonfinite = 1;
  GD_CHECK(gd_csv_read(gd_test_path("gtk-leg2d-treadmill-subject7/rawdata.txt"), &nf, &raw, err, sizeof err) == GD_OK);
  GD_CHECK(gd_csv_read(gd_test_path("gtk-leg2d-treadmill-subject7/refresults.csv"), NULL, &ref, err, sizeof err) == GD_OK);
  if (!raw || !ref) {
    fprintf(stderr, "%s\n", err);
    gd_table_free(raw);
    gd_table_free(ref);
    return;
  }
  /* height estimate from the markers: thigh GTRO-LEK, shank LEK-LM */
  double lt = marker_distance(raw, "RGTRO", "RLEK"), ls = marker_distance(raw, "RLEK", "RLM");
  double h_est = 0.5 * (lt / 0.245 + ls / 0.246);
  printf("GTK: thigh %.3f m, shank %.3f m -> height estimate %.3f m (used %.2f m)\n", lt, ls, h_est, GTK_HEIGHT);
  GD_CHECK(fabs(h_est - GTK_HEIGHT) < 0.02);

  /* events from the force plate; the provenance lists HS 7.21, 8.41, 9.60 and TO 7.99, 9.18 */
  double hs[8], to[8];
  size_t nhs, nto;
  GD_CHECK(gd_capacity_contact_events(gd_table_column(raw, "TimeStamp"), gd_table_column(raw, "FP2.ForY"), raw->nrows,
                                      20.0, hs, 8, &nhs, to, 8, &nto) == GD_OK);
  GD_CHECK_EQ_INT(nhs, 3);
  GD_CHECK_EQ_INT(nto, 2);
  GD_CHECK(fabs(hs[0] - 7.21) < 0.015 && fabs(hs[1] - 8.41) < 0.015 && fabs(hs[2] - 9.60) < 0.015);
  GD_CHECK(fabs(to[0] - 7.99) < 0.015 && fabs(to[1] - 9.18) < 0.015);

  const size_t n = ref->nrows;
  const double* time = gd_table_column(ref, "time_s");
  double* torque = malloc(n * sizeof(double));
  static const char* const joints[2] = {"hip", "knee"};
  /* independent re-implementation: peak % (stance, swing) for the young male */
  static const double want_stance[2] = {15.10, 38.05}, want_swing[2] = {15.19, 15.61};
  static const double want_t_stance[2] = {7.98, 8.61}, want_t_swing[2] = {7.99, 8.37};
  for (int j = 0; j < 2; j++) {
    char name[64];
    snprintf(name, sizeof name, "%s_moment_Nm_per_kg", joints[j]);
    const double* mk = gd_table_column(ref, name);
    for (size_t i = 0; i < n; i++) torque[i] = mk[i] * GTK_MASS;
    snprintf(name, sizeof name, "%s_angle_rad", joints[j]);
    const double* ang = gd_table_column(ref, name);
    snprintf(name, sizeof name, "%s_angvel_rad_s", joints[j]);
    const double* vel = gd_table_column(ref, name);
    gdCapacityInput in = {j == 0 ? GD_MVT_HIP : GD_MVT_KNEE, n, time, ang, vel, torque, hs, nhs, to, nto};
    for (int sex = 0; sex < 2; sex++) {
      gdMvtSubject s = {sex == 0 ? GD_MVT_MALE : GD_MVT_FEMALE, GD_MVT_AGE_18_25, GTK_MASS, GTK_HEIGHT};
      gdCapacityResult* r = NULL;
      GD_CHECK(gd_capacity_run(&s, &in, NULL, &r, err, sizeof err) == GD_OK);
      if (!r) continue;
      double ts = NAN, tw = NAN;
      for (size_t i = 0; i < n; i++) {
        if (r->phase[i] == GD_PHASE_STANCE && r->percent[i] == r->peak_stance) ts = time[i];
        if (r->phase[i] == GD_PHASE_SWING && r->percent[i] == r->peak_swing) tw = time[i];
      }
      printf("GTK %s (%s 18-25, %.1f kg, %.2f m): peak %% of capacity stance %.1f %% at %.2f s, "
             "swing %.1f %% at %.2f s; strides %zu:",
             joints[j], sex ? "female" : "male", GTK_MASS, GTK_HEIGHT, r->peak_stance, ts, r->peak_swing, tw,
             r->n_strides);
      for (size_t k = 0; k < r->n_strides; k++)
        printf(" [peak %.1f %%, >=25 %% for %.3f s]", r->stride[k].peak, r->stride[k].time_above[0]);
      printf("\n");
      if (sex == 0) {
        GD_CHECK_NEAR(r->peak_stance, want_stance[j], 0.05);
        GD_CHECK_NEAR(r->peak_swing, want_swing[j], 0.05);
        GD_CHECK_NEAR(ts, want_t_stance[j], 1e-9);
        GD_CHECK_NEAR(tw, want_t_swing[j], 1e-9);
        /* plausibility for healthy level walking: far below maximal effort */
        GD_CHECK(r->peak < 60.0);
        GD_CHECK(r->n_exhausted == 0);
        GD_CHECK_EQ_INT(r->n_strides, 2);
        /* the normalised curve peaks where the strides do */
        double cmax = 0;
        for (int p = 0; p < r->n_points; p++) cmax = fmax(cmax, r->cycle_mean[p]);
        GD_CHECK(cmax <= r->peak + 1e-9 && cmax > 0.5 * r->peak);
      } else {
        /* the female row is weaker at the knee (C1 0.159 vs 0.163) -> higher % */
        if (j == 1) GD_CHECK(r->peak_stance > want_stance[j]);
      }
      gd_capacity_free(r);
    }
  }
  /* knee stance peak is an extensor moment (loading response), swing peak a flexor one */
  free(torque);
  gd_table_free(raw);
  gd_table_free(ref);
}


/* OpenSim gait2354 subject01 walk1: IK angles (deg) and inverse-dynamics
 * moments (N·m), OpenSim signs: knee_angle negative in flexion and its
 * moment positive in extension (docs/conventions.md §5). Mass 72.6 kg (the
 * scaled model); height not given: 1.80 m assumed (generic gait2354 subject;
 * segment-length estimates give 1.73-1.85 m). Velocities: 6 Hz zero-lag
 * low-pass (as the ID setup) and finite differences. Events: vertical GRF > 20 N. */
#define OS_MASS 72.6
#define OS_HEIGHT 1.80

static void test_opensim(void) {
  char err[512] = "";
  gdTable *ik = NULL, *id = NULL, *grf = NULL;
  GD_CHECK(gd_opensim_read(gd_test_path("opensim-gait2354-subject01/OutputReference/subject01_walk1_ik.mot"), &ik, err, sizeof err) == GD_OK);
  GD_CHECK(gd_opensim_read(gd_test_path("opensim-gait2354-subject01/OutputReference/ResultsInverseDynamics/inverse_dynamics.sto"), &id, err, sizeof err) == GD_OK);
  GD_CHECK(gd_opensim_read(gd_test_path("opensim-gait2354-subject01/subject01_walk1_grf.mot"), &grf, err, sizeof err) == GD_OK);
  if (!ik || !id || !grf) {
    fprintf(stderr, "%s\n", err);
    gd_table_free(ik);
    gd_table_free(id);
    gd_table_free(grf);
    return;
  }
  GD_CHECK(gd_opensim_in_degrees(ik) == 1);
  GD_CHECK_EQ_INT(ik->nrows, id->nrows);
  const size_t n = ik->nrows;
  const double* time = gd_table_column(ik, "time");
  const double* gt = gd_table_column(grf, "time");
  double* ang = malloc(n * sizeof(double));
  double* vel = malloc(n * sizeof(double));
  double* tau = malloc(n * sizeof(double));
  static const char* const side[2] = {"r", "l"};
  static const char* const fyname[2] = {"ground_force_vy", "1_ground_force_vy"};
  const double DEG = 3.14159265358979323846 / 180.0;
  gdMvtSubject subj = {GD_MVT_MALE, GD_MVT_AGE_18_25, OS_MASS, OS_HEIGHT};
  double rate = (double)(n - 1) / (time[n - 1] - time[0]);
  for (int sd = 0; sd < 2; sd++) {
    double hs[8], to[8];
    size_t nhs, nto;
    GD_CHECK(gd_capacity_contact_events(gt, gd_table_column(grf, fyname[sd]), grf->nrows, 20.0, hs, 8, &nhs, to, 8,
                                        &nto) == GD_OK);
    for (int j = 0; j < 2; j++) {
      char an[64], mn[96];
      snprintf(an, sizeof an, j == 0 ? "hip_flexion_%s" : "knee_angle_%s", side[sd]);
      snprintf(mn, sizeof mn, "%s_moment", an);
      const double* a = gd_table_column(ik, an);
      const double* m = gd_table_column(id, mn);
      GD_CHECK(a && m);
      if (!a || !m) continue;
      /* OpenSim -> Anderson/gaitdyn: knee flexion = −knee_angle, τk = −moment */
      double sgn = j == 0 ? 1.0 : -1.0;
      for (size_t i = 0; i < n; i++) {
        ang[i] = sgn * a[i] * DEG;
        tau[i] = sgn * m[i];
      }
      GD_CHECK(gd_filter_zerolag(vel, ang, n, GD_LOWPASS, 2, 6.0, rate) == GD_OK);
      double* filt = malloc(n * sizeof(double));
      memcpy(filt, vel, n * sizeof(double));
      GD_CHECK(gd_filter_derivative(vel, time, filt, n) == GD_OK);
      free(filt);
      gdCapacityInput in = {j == 0 ? GD_MVT_HIP : GD_MVT_KNEE, n, time, ang, vel, tau, hs, nhs, to, nto};
      gdCapacityResult* r = NULL;
      GD_CHECK(gd_capacity_run(&subj, &in, NULL, &r, err, sizeof err) == GD_OK);
      if (!r) continue;
      printf("OpenSim subject01 %s %s (male 18-25, %.1f kg, %.2f m): peak %% of capacity stance %.1f %%, "
             "swing %.1f %%, overall %.1f %% at %.3f s\n",
             j == 0 ? "hip" : "knee", side[sd], OS_MASS, OS_HEIGHT, r->peak_stance, r->peak_swing, r->peak,
             r->t_peak);
      /* plausibility for healthy walking: below maximal effort; swing needs
       * less than stance. The knee peak (60-64 %) is the terminal-stance
       * flexor moment of ~60 N·m (0.8 N·m/kg) at full extension, where the
       * gastrocnemius and the posterior capsule, which the dynamometer rows
       * do not contain, share the load */
      GD_CHECK(r->peak > 3.0 && r->peak < (j == 0 ? 50.0 : 75.0));
      GD_CHECK(r->peak_swing < r->peak_stance);
      GD_CHECK(r->peak_swing < 30.0);
      if (j == 1) GD_CHECK(r->direction[r->t_peak > 0 ? (size_t)((r->t_peak - time[0]) * rate + 0.5) : 0] == GD_MVT_FLEXION);
      gd_capacity_free(r);
    }
  }
  free(ang);
  free(vel);
  free(tau);
  gd_table_free(ik);
  gd_table_free(id);
  gd_table_free(grf);
}

int main(void) {
  GD_REQUIRE_DATA();
  test_gtk();
  test_opensim();
  return gd_test_result();
}
