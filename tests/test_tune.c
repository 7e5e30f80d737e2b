/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests of src/trial/swing_prescribed.c, tune.c, tune_read.c and
 * src/core/knee_step.c (docs/tune.md): the knee-alone dynamics against the
 * two-link swing; openings recovered from swings simulated by the closed-loop
 * two-link swing (gd_swing_step) with known openings: single within 1 %,
 * flexion/extension within 2 %, both damper laws, at 1 kHz and 100 Hz;
 * the viscous coefficient and the discharge coefficient identified within
 * 2 % from knee angles with 0.5° noise; swings found in GTK subject 7
 * against its force plate; bad inputs refused with a message. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/core/damper.h"
#include "gaitdyn/core/knee_step.h"
#include "gaitdyn/trial/trial.h"
#include "gaitdyn/trial/tune.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/core/preset.h"
#include "test.h"

#define DEG 0.017453292519943295
#define NMAX 2000

static gdModel base;

/* a prosthetic leg: winter75 thigh, a 2.5 kg shank + foot, the damper of law */
static gdModel prosthetic(int law) {
  gdModel m = base;
  m.damper = gd_damper_default;
  m.damper.law = law;
  m.knee_min = -0.5 * m.damper.beta;
  GD_CHECK_EQ_INT(gd_model_finalize(&m, NULL, 0), GD_OK);
  return m;
}

/* a passive closed-loop swing (hip PD, passive controller) with the valve
 * uf while the knee flexes and ue while it extends, sampled every `every`
 * controller samples into a trial (no filter: the samples are exact) */
static size_t synth(const gdModel* m, double uf, double ue, int every, gdTrial* tr) {
  static gdSwingSim sim;
  static double t[NMAX], qt[NMAX], qs[NMAX];
  gdSwingSettings s = gd_swing_default_settings;
  s.valve = uf;
  gdCtrlSettings cs = gd_ctrl_default_settings;
  cs.type = GD_CTRL_PASSIVE;
  char err[256] = "";
  GD_CHECK_MSG(gd_swing_init(&sim, m, &s, &cs, err, sizeof err) == GD_OK, "%s", err);
  size_t n = 0;
  long k = 0;
  while (!sim.done && n < NMAX) {
    if (k++ % every == 0) {
      t[n] = sim.last.time, qt[n] = sim.last.thigh, qs[n] = sim.last.knee - sim.last.thigh;
      n++;
    }
    sim.d.valve = sim.last.knee_rate > 0 ? uf : ue;
    GD_CHECK_EQ_INT(gd_swing_step(&sim), GD_OK);
  }
  gdTrialSettings ts = gd_trial_default_settings;
  ts.cutoff_hz = 0;
  GD_CHECK_MSG(gd_trial_inverse(tr, m, &ts, n, t, qt, qs, NULL, err, sizeof err) == GD_OK, "%s",
               err);
  return n;
}

/* the knee-alone step reproduces the knee of the two-link leg when given
 * its thigh: the shank's equation holds along the two-link trajectory */
static void test_knee_step(void) {
  gdModel m = prosthetic(GD_DAMPER_ORIFICE);
  gdTrial tr;
  synth(&m, 0.3, 0.3, 1, &tr);
  gdTuneSwing sw;
  char err[256] = "";
  GD_CHECK_MSG(gd_tune_swing_prepare(&sw, &tr, &m, tr.time[0], tr.time[tr.n - 1], NULL, err,
                                     sizeof err) == GD_OK, "%s", err);
  /* the torque the knee needs to follow its own passive swing is the damper's */
  double worst = 0, peak = 0;
  for (size_t k = 2; k + 2 < sw.ntarget; k++) {
    const double td = gd_damper_torque(&m.damper, sw.target[k], sw.target_rate[k], 0.3);
    const double stop = sw.target[k] < 0 ? -300 * sw.target[k] - 5 * sw.target_rate[k] : 0;
    worst = fmax(worst, fabs(sw.need_torque[k] - td - stop));
    peak = fmax(peak, fabs(td));
  }
  printf("knee row along the two-link swing: needed torque = damper within %.3g N·m (peak %.2f)\n",
         worst, peak);
  GD_CHECK(worst < 0.02 * peak);
  /* and the simulation follows it */
  gdTuneFigures fig;
  const double u = 0.3;
  GD_CHECK_EQ_INT(gd_tune_simulate(&m, &sw, NULL, &u, &fig, NULL, err, sizeof err), GD_OK);
  printf("prescribed-thigh swing vs two-link swing: RMS %.4f deg, peak %+.4f deg\n",
         fig.rms / DEG, fig.peak_error / DEG);
  GD_CHECK(fig.rms < 0.05 * DEG);
  GD_CHECK(fig.damper_energy > 0);
  gd_tune_swing_free(&sw);
  gd_trial_free(&tr);
}

/* tune a synthetic swing; returns the relative errors */
static void recover(int law, double uf, double ue, int every, int schedule, double tol,
                    double* e_out) {
  gdModel m = prosthetic(law);
  gdTrial tr;
  synth(&m, uf, ue, every, &tr);
  gdTuneSwing sw;
  char err[256] = "";
  gdTuneSettings s = gd_tune_default_settings;
  s.schedule = schedule;
  GD_CHECK_MSG(gd_tune_swing_prepare(&sw, &tr, &m, tr.time[0], tr.time[tr.n - 1], &s, err,
                                     sizeof err) == GD_OK, "%s", err);
  gdTuneResult r;
  GD_CHECK_MSG(gd_tune(&m, &sw, 1, &s, &r, err, sizeof err) == GD_OK, "%s", err);
  const double e0 = r.opening[0] / uf - 1;
  const double e1 = schedule == GD_TUNE_FLEX_EXT ? r.opening[1] / ue - 1 : 0;
  printf("%s %s %3d Hz: true %.3f/%.3f tuned %.4f/%.4f (%+.3f %%, %+.3f %%), RMS %.4f deg, "
         "%ld evaluations\n",
         law == GD_DAMPER_VISCOUS ? "viscous" : "orifice", gd_tune_schedule_str(schedule),
         1000 / every, uf, ue, r.opening[0], schedule == GD_TUNE_FLEX_EXT ? r.opening[1] : r.opening[0],
         100 * e0, 100 * e1, r.fig.rms / DEG, r.evals);
  GD_CHECK(fabs(e0) < tol);
  GD_CHECK(fabs(e1) < tol);
  GD_CHECK(r.fig.rms <= r.single_rms + 1e-12);
  if (e_out) *e_out = fmax(fabs(e0), fabs(e1));
  gd_tune_swing_free(&sw);
  gd_trial_free(&tr);
}

static void test_recovery(void) {
  static const double us[3] = {0.15, 0.3, 0.6};
  for (int law = GD_DAMPER_VISCOUS; law <= GD_DAMPER_ORIFICE; law++)
    for (int i = 0; i < 3; i++) {
      /* at gaitdyn swing's 1 kHz within 1 %; sampled at 100 Hz (a motion
       * capture rate) the differentiated toe-off rate and thigh cost up to 3 % */
      recover(law, us[i], us[i], 1, GD_TUNE_SINGLE, 0.01, NULL);
      recover(law, us[i], us[i], 10, GD_TUNE_SINGLE, 0.03, NULL);
    }
  recover(GD_DAMPER_ORIFICE, 0.4, 0.2, 1, GD_TUNE_FLEX_EXT, 0.02, NULL);
  recover(GD_DAMPER_ORIFICE, 0.25, 0.5, 1, GD_TUNE_FLEX_EXT, 0.02, NULL);
  recover(GD_DAMPER_VISCOUS, 0.5, 0.2, 1, GD_TUNE_FLEX_EXT, 0.02, NULL);
  recover(GD_DAMPER_ORIFICE, 0.4, 0.2, 10, GD_TUNE_FLEX_EXT, 0.03, NULL);
}

/* an N-point schedule fits at least as well as one opening */
static void test_points(void) {
  gdModel m = prosthetic(GD_DAMPER_ORIFICE);
  gdTrial tr;
  synth(&m, 0.4, 0.2, 1, &tr);
  gdTuneSwing sw;
  gdTuneSettings s = gd_tune_default_settings;
  s.schedule = GD_TUNE_POINTS;
  s.npoints = 4;
  char err[256] = "";
  GD_CHECK_EQ_INT(gd_tune_swing_prepare(&sw, &tr, &m, tr.time[0], tr.time[tr.n - 1], &s, err,
                                        sizeof err), GD_OK);
  gdTuneResult r;
  GD_CHECK_MSG(gd_tune(&m, &sw, 1, &s, &r, err, sizeof err) == GD_OK, "%s", err);
  printf("4 points on a flexion 0.4 / extension 0.2 swing: %.3f %.3f %.3f %.3f, RMS %.4f deg "
         "(single %.4f deg), %ld evaluations\n",
         r.opening[0], r.opening[1], r.opening[2], r.opening[3], r.fig.rms / DEG,
         r.single_rms / DEG, r.evals);
  GD_CHECK(r.nopen == 4);
  GD_CHECK(r.fig.rms < 0.5 * r.single_rms);
  for (int i = 0; i < 4; i++) GD_CHECK(r.opening[i] >= m.damper.min_opening && r.opening[i] <= 1);
  gd_tune_swing_free(&sw);
  gd_trial_free(&tr);
}

/* ending at the knee's return to extension: a swing at u = 0.6 reaches the extension stop and
 * bounces before heel strike; the window ends there and the opening still comes back */
static void test_end_at_extension(void) {
  gdModel m = prosthetic(GD_DAMPER_ORIFICE);
  gdTrial tr;
  synth(&m, 0.6, 0.6, 1, &tr);
  gdTuneSettings s = gd_tune_default_settings;
  s.end_at_extension = 1;
  gdTuneSwing sw;
  char err[256] = "";
  GD_CHECK_EQ_INT(gd_tune_swing_prepare(&sw, &tr, &m, tr.time[0], tr.time[tr.n - 1], &s, err,
                                        sizeof err), GD_OK);
  GD_CHECK(sw.ntarget < tr.n && sw.ntarget > tr.n / 2);
  GD_CHECK(sw.target_rate[sw.ntarget - 1] >= 0 && sw.target_rate[sw.ntarget - 2] < 0);
  gdTuneResult r;
  GD_CHECK_EQ_INT(gd_tune(&m, &sw, 1, &s, &r, err, sizeof err), GD_OK);
  printf("end at extension: %.3f s of %.3f s, opening %.4f (true 0.6)\n", sw.t_hs - sw.t_to,
         tr.time[tr.n - 1] - tr.time[0], r.opening[0]);
  GD_CHECK(fabs(r.opening[0] / 0.6 - 1) < 0.01);
  gd_tune_swing_free(&sw);
  gd_trial_free(&tr);
}

/* deterministic standard normal numbers (Box-Muller on an LCG) */
static double gauss(unsigned long* st) {
  *st = *st * 6364136223846793005UL + 1442695040888963407UL;
  const double a = ((*st >> 11) + 0.5) / 9007199254740992.0;
  *st = *st * 6364136223846793005UL + 1442695040888963407UL;
  const double b = ((*st >> 11) + 0.5) / 9007199254740992.0;
  return sqrt(-2 * log(a)) * cos(6.283185307179586 * b);
}

/* identification of the damper coefficient from a noisy prosthetic swing */
static void identify(int law, int fit_inertia) {
  gdModel m = prosthetic(law);
  const double u = 0.4;
  gdTrial tr[2];
  gdTuneSwing sw[2];
  char err[256] = "";
  unsigned long rng = 12345;
  for (int i = 0; i < 2; i++) {
    /* two recordings of the swing, each with its own noise */
    synth(&m, u, u, 1, &tr[i]);
    GD_CHECK_EQ_INT(gd_tune_swing_prepare(&sw[i], &tr[i], &m, tr[i].time[0],
                                          tr[i].time[tr[i].n - 1], NULL, err, sizeof err), GD_OK);
    for (size_t k = 1; k < sw[i].ntarget; k++) sw[i].target[k] += 0.5 * DEG * gauss(&rng);
  }
  /* start from a wrong coefficient and inertia */
  gdModel wrong = m;
  if (law == GD_DAMPER_VISCOUS) wrong.damper.viscous *= 0.4;
  else wrong.damper.discharge *= 0.6;
  if (fit_inertia) wrong.shank.inertia *= 1.5;
  GD_CHECK_MSG(gd_model_finalize(&wrong, err, sizeof err) == GD_OK, "%s", err);
  gdTuneIdentify r;
  GD_CHECK_MSG(gd_tune_identify(&wrong, sw, 2, u, fit_inertia, NULL, &r, err, sizeof err) == GD_OK,
               "%s", err);
  const double truth = law == GD_DAMPER_VISCOUS ? m.damper.viscous : m.damper.discharge;
  const double e = r.coefficient / truth - 1;
  printf("identify %s%s: %.5g ± %.2g (true %.5g, %+.3f %%), inertia %.4f ± %.4f (true %.4f), "
         "RMS %.3f deg over %zu samples, %ld evaluations\n",
         law == GD_DAMPER_VISCOUS ? "viscous c" : "orifice Cd", fit_inertia ? " + inertia" : "",
         r.coefficient, r.coefficient_se, truth, 100 * e, r.inertia, r.inertia_se,
         m.shank.inertia, r.rms / DEG, r.samples, r.evals);
  GD_CHECK(fabs(e) < 0.02);
  GD_CHECK(r.coefficient_se > 0 && fabs(r.coefficient - truth) < 4 * r.coefficient_se + 1e-3 * truth);
  GD_CHECK(r.rms > 0.4 * DEG && r.rms < 0.6 * DEG);
  if (fit_inertia) GD_CHECK(fabs(r.inertia / m.shank.inertia - 1) < 0.1);
  for (int i = 0; i < 2; i++) {
    gd_tune_swing_free(&sw[i]);
    gd_trial_free(&tr[i]);
  }
}

static void test_identify(void) {
  identify(GD_DAMPER_VISCOUS, 0);
  identify(GD_DAMPER_ORIFICE, 0);
  identify(GD_DAMPER_VISCOUS, 1);
}

/* bad inputs: a message and nothing allocated */
static void test_reject(void) {
  gdModel m = prosthetic(GD_DAMPER_ORIFICE);
  gdTrial tr;
  synth(&m, 0.3, 0.3, 1, &tr);
  gdTuneSwing sw;
  char err[256] = "";
  /* no swing: toe-off at heel strike, outside the recording */
  GD_CHECK_EQ_INT(gd_tune_swing_prepare(&sw, &tr, &m, 0.1, 0.1, NULL, err, sizeof err), GD_ERR_ARG);
  GD_CHECK(strstr(err, "toe-off before heel strike") != NULL);
  GD_CHECK(sw.thigh == NULL);
  GD_CHECK_EQ_INT(gd_tune_swing_prepare(&sw, &tr, &m, 0.1, 5.0, NULL, err, sizeof err), GD_ERR_DOMAIN);
  GD_CHECK(strstr(err, "not inside the recording") != NULL);
  GD_CHECK_EQ_INT(gd_tune_swing_prepare(&sw, &tr, &m, 0.1, 0.1015, NULL, err, sizeof err),
                  GD_ERR_NODATA);
  /* NaN in the kinematics */
  const double keep = tr.qt[50];
  tr.qt[50] = NAN;
  GD_CHECK_EQ_INT(gd_tune_swing_prepare(&sw, &tr, &m, tr.time[0], tr.time[tr.n - 1], NULL, err,
                                        sizeof err), GD_ERR_NONFINITE);
  GD_CHECK(strstr(err, "not finite") != NULL);
  tr.qt[50] = keep;
  /* a knee that never flexes: the shank follows the thigh */
  for (size_t i = 0; i < tr.n; i++) tr.qs[i] = -tr.qt[i], tr.qds[i] = -tr.qdt[i], tr.qdds[i] = -tr.qddt[i];
  GD_CHECK_EQ_INT(gd_tune_swing_prepare(&sw, &tr, &m, tr.time[0], tr.time[tr.n - 1], NULL, err,
                                        sizeof err), GD_ERR_DOMAIN);
  GD_CHECK(strstr(err, "never flexes") != NULL);
  printf("refused: %s\n", err);
  gd_trial_free(&tr);
  /* no damper, bad settings */
  synth(&m, 0.3, 0.3, 1, &tr);
  GD_CHECK_EQ_INT(gd_tune_swing_prepare(&sw, &tr, &m, tr.time[0], tr.time[tr.n - 1], NULL, err,
                                        sizeof err), GD_OK);
  gdModel none = base;
  gdTuneResult r;
  GD_CHECK_EQ_INT(gd_tune(&none, &sw, 1, NULL, &r, err, sizeof err), GD_ERR_ARG);
  GD_CHECK(strstr(err, "no damper") != NULL);
  gdTuneSettings s = gd_tune_default_settings;
  s.schedule = GD_TUNE_POINTS;
  s.npoints = 40;
  gdTuneSwing sw2;
  GD_CHECK_EQ_INT(gd_tune_swing_prepare(&sw2, &tr, &m, tr.time[0], tr.time[tr.n - 1], &s, err,
                                        sizeof err), GD_ERR_ARG);
  gdTuneIdentify id;
  GD_CHECK_EQ_INT(gd_tune_identify(&m, &sw, 1, 0.0, 0, NULL, &id, err, sizeof err), GD_ERR_ARG);
  gd_tune_swing_free(&sw);
  gd_trial_free(&tr);
  /* target files */
  gdTuneTarget t;
  GD_CHECK_EQ_INT(gd_tune_read_target(&t, "/nonexistent/x.csv", 0, err, sizeof err), GD_ERR_IO);
  const char* p = gd_test_put("tune_noangles.csv", "time_s,load_N\n0,1\n0.01,2\n");
  GD_CHECK(gd_tune_read_target(&t, p, 0, err, sizeof err) != GD_OK);
  GD_CHECK(strstr(err, "no leg angles") != NULL);
  GD_CHECK(t.time == NULL);
  p = gd_test_put("tune_nan.csv", "time_s,hip_flexion_deg,knee_flexion_deg\n0,1,2\n0.01,nan,3\n");
  GD_CHECK(gd_tune_read_target(&t, p, 0, err, sizeof err) != GD_OK);
  printf("refused: %s\n", err);
  p = gd_test_put("tune_ok.csv", "time_s,thigh_angle_deg,knee_flexion_deg,controller_state\n"
                                 "0,-10,40,1\n0.01,-8,45,1\n");
  GD_CHECK_EQ_INT(gd_tune_read_target(&t, p, 0, err, sizeof err), GD_OK);
  GD_CHECK(t.whole == 1 && t.n == 2);
  GD_CHECK_NEAR(t.shank[1], 53 * DEG, 1e-12);
  gd_tune_target_free(&t);
}

/* swings found in GTK subject 7 (right leg, markers) against its force
 * plate: heel strike where FP2's vertical force rises past 50 N, toe-off
 * where it falls below */
static void test_gtk_swings(void) {
  if (!gd_test_data()) {
    printf("SKIP test_gtk_swings: ../shared/data not found (set GAITDYN_DATA to its path)\n");
    return;
  }
  const char* path = gd_test_path("gtk-leg2d-treadmill-subject7/rawdata.txt");
  gdTuneTarget t;
  char err[512] = "";
  GD_CHECK_MSG(gd_tune_read_target(&t, path, 0, err, sizeof err) == GD_OK, "%s", err);
  gdTrial tr;
  GD_CHECK_MSG(gd_trial_inverse(&tr, &base, NULL, t.n, t.time, t.thigh, t.shank, NULL, err,
                                sizeof err) == GD_OK, "%s", err);
  double to[8], hs[8];
  size_t n = 0;
  GD_CHECK_EQ_INT(gd_tune_find_swings(&tr, &base, to, hs, 8, &n), GD_OK);
  gdTable* raw = NULL;
  gdCsvOptions o = gd_csv_default_options;
  o.allow_nonfinite = 1;
  GD_CHECK_EQ_INT(gd_csv_read(path, &o, &raw, err, sizeof err), GD_OK);
  const double* ft = raw ? gd_table_column(raw, "TimeStamp") : NULL;
  const double* fy = raw ? gd_table_column(raw, "FP2.ForY") : NULL;
  GD_CHECK(n >= 2 && ft && fy);
  for (size_t i = 0; ft && fy && i < n; i++) {
    /* the force plate's events nearest to the kinematic ones */
    double best_to = INFINITY, best_hs = INFINITY;
    for (size_t k = 1; k < raw->nrows; k++) {
      if (fy[k - 1] >= 50 && fy[k] < 50 && fabs(ft[k] - to[i]) < fabs(best_to)) best_to = ft[k] - to[i];
      if (fy[k - 1] < 50 && fy[k] >= 50 && fabs(ft[k] - hs[i]) < fabs(best_hs)) best_hs = ft[k] - hs[i];
    }
    printf("GTK swing %zu: %.2f..%.2f s (%.2f s); force plate toe-off %+.3f s, heel strike %+.3f s "
           "from the kinematic events\n", i + 1, to[i], hs[i], hs[i] - to[i], best_to, best_hs);
    GD_CHECK(fabs(best_to) < 0.1);
    GD_CHECK(fabs(best_hs) < 0.1);
  }
  /* the feet (Zeni et al. 2008): RMT5 most backward, RHEE most forward relative to RGTRO */
  GD_CHECK(t.nfoot == raw->nrows);
  size_t nf = 0;
  GD_CHECK_EQ_INT(gd_tune_find_swings_feet(t.foot_time, t.toe_x, t.heel_x, t.nfoot, 0.13, to, hs, 8,
                                           &nf), GD_OK);
  GD_CHECK(nf >= 2);
  for (size_t i = 0; ft && fy && i < nf; i++) {
    double best_to = INFINITY, best_hs = INFINITY;
    for (size_t k = 1; k < raw->nrows; k++) {
      if (fy[k - 1] >= 50 && fy[k] < 50 && fabs(ft[k] - to[i]) < fabs(best_to)) best_to = ft[k] - to[i];
      if (fy[k - 1] < 50 && fy[k] >= 50 && fabs(ft[k] - hs[i]) < fabs(best_hs)) best_hs = ft[k] - hs[i];
    }
    printf("GTK swing %zu from the feet: %.2f..%.2f s; force plate toe-off %+.3f s, heel strike "
           "%+.3f s from them\n", i + 1, to[i], hs[i], best_to, best_hs);
    GD_CHECK(fabs(best_to) <= 0.0101);
    GD_CHECK(fabs(best_hs) < 0.1);
  }
  gd_table_free(raw);
  gd_trial_free(&tr);
  gd_tune_target_free(&t);
}

/* the readers on the real files: OpenSim IK (knee flexion = −knee_angle), C3D markers with
 * their Foot Off / Foot Strike events */
static void test_real_targets(void) {
  if (!gd_test_data()) {
    printf("SKIP test_real_targets: ../shared/data not found (set GAITDYN_DATA to its path)\n");
    return;
  }
  char mot[1024], pig[1024];
  const char* p = gd_test_path("opensim-gait2354-subject01/OutputReference/subject01_walk1_ik.mot");
  snprintf(mot, sizeof mot, "%s", p);
  p = gd_test_path("c3d-org-samples/sample_03/gait-pig.c3d");
  snprintf(pig, sizeof pig, "%s", p);
  gdTuneTarget t;
  char err[512] = "";
  GD_CHECK_MSG(gd_tune_read_target(&t, mot, 1, err, sizeof err) == GD_OK, "%s", err);
  gdTable* raw = NULL;
  GD_CHECK_EQ_INT(gd_opensim_read(mot, &raw, err, sizeof err), GD_OK);
  const double* ka = raw ? gd_table_column(raw, "knee_angle_l") : NULL;
  GD_CHECK(ka && t.n == raw->nrows);
  double worst = 0;
  for (size_t i = 0; ka && i < t.n; i++) worst = fmax(worst, fabs((t.thigh[i] + t.shank[i]) / DEG + ka[i]));
  printf("subject01 IK, left: %zu samples, knee flexion = -knee_angle_l within %.2g deg\n", t.n, worst);
  GD_CHECK(worst < 1e-9);
  gd_table_free(raw);
  gd_tune_target_free(&t);
  for (int side = 0; side < 2; side++) {
    GD_CHECK_MSG(gd_tune_read_target(&t, pig, side, err, sizeof err) == GD_OK, "%s", err);
    printf("gait-pig %s: %zu samples, %zu toe-offs, %zu heel strikes (%s)\n", side ? "left" : "right",
           t.n, t.nto, t.nhs, t.source);
    GD_CHECK(t.nto >= 1 && t.nhs >= 1 && t.n > 100);
    double pto[4], phs[4];
    const size_t np = gd_tune_pair_events(t.to, t.nto, t.hs, t.nhs, pto, phs, 4);
    GD_CHECK(np >= 1);
    for (size_t i = 0; i < np; i++) GD_CHECK(phs[i] - pto[i] > 0.3 && phs[i] - pto[i] < 0.5);
    gd_tune_target_free(&t);
  }
}

int main(void) {
  if (gd_model_preset(&base, "winter75", NULL, 0) != GD_OK) return 1;
  test_knee_step();
  test_recovery();
  test_points();
  test_end_at_extension();
  test_identify();
  test_reject();
  test_gtk_swings();
  test_real_targets();
  return gd_test_result();
}
