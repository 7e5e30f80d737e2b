/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests of src/trial/constrain.c: the constrained thigh angle and its rates against
 * finite differences, exact recovery with the measured leg line, and the
 * knee-only torque estimate against full inverse dynamics on real walking
 * data (GTK treadmill markers: thigh GTRO->LEK, shank LEK->LM; OpenSim
 * gait2354 IK, left swing). The printed numbers are the evidence quoted in
 * docs/controller.md. */
#include <math.h>
#include <string.h>

#include "gaitdyn/core/anthro.h"
#include "gaitdyn/core/preset.h"
#include "gaitdyn/trial/constrain.h"
#include "gaitdyn/core/dynamics.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/core/kinematics.h"
#include "test.h"

#define DEG 0.017453292519943295
#define NMAX 400

/* chain-rule rates of the constrained state against central differences */
static void test_rates(const gdModel* m) {
  const double h = 1e-5;
  for (int i = 0; i < 50; i++) {
    double t = 0.02 * i, w = 6.0;
    /* knee and leg line along a smooth path, their exact rates */
    double k = 0.6 + 0.5 * sin(w * t), kd = 0.5 * w * cos(w * t), kdd = -0.5 * w * w * sin(w * t);
    double p = 0.3 * sin(0.5 * w * t), pd = 0.15 * w * cos(0.5 * w * t),
           pdd = -0.075 * w * w * sin(0.5 * w * t);
    double q[2], qd[2], qdd[2], qp[2], qm[2], qdp[2], qdm[2];
    GD_CHECK_EQ_INT(gd_constrain_state(m, k, kd, kdd, p, pd, pdd, q, qd, qdd), GD_OK);
    double tp = t + h, tm = t - h;
    gd_constrain_state(m, 0.6 + 0.5 * sin(w * tp), 0.5 * w * cos(w * tp), 0, 0.3 * sin(0.5 * w * tp),
                       0.15 * w * cos(0.5 * w * tp), 0, qp, qdp, NULL);
    gd_constrain_state(m, 0.6 + 0.5 * sin(w * tm), 0.5 * w * cos(w * tm), 0, 0.3 * sin(0.5 * w * tm),
                       0.15 * w * cos(0.5 * w * tm), 0, qm, qdm, NULL);
    for (int j = 0; j < 2; j++) {
      GD_CHECK_NEAR(qd[j], (qp[j] - qm[j]) / (2 * h), 1e-6);
      GD_CHECK_NEAR(qdd[j], (qdp[j] - qdm[j]) / (2 * h), 1e-4);
    }
    /* knee flexion is preserved, and the hip-ankle line is ψ */
    GD_CHECK_NEAR(q[0] + q[1], k, 1e-12);
    gdLeg leg;
    gd_kinematics_leg(&leg, m, q, qd);
    GD_CHECK_NEAR(leg.leg_line, p, 1e-12);
    GD_CHECK_NEAR(leg.leg_line_rate, pd, 1e-9);
  }
  /* vertical leg line: the ankle is straight below the hip */
  double q[2];
  gd_constrain_state(m, 1.0, 0, 0, 0, 0, 0, q, NULL, NULL);
  gdLeg leg;
  gd_kinematics_leg(&leg, m, q, NULL);
  GD_CHECK_NEAR(leg.ankle[0], 0, 1e-12);
  /* the per-sample torque equals gd_inverse on the constrained state */
  double tau, th;
  GD_CHECK_EQ_INT(gd_constrain_knee_torque(m, 0.8, 3.0, -20.0, 0.1, 1.0, -5.0, &tau, &th), GD_OK);
  gdData d;
  gd_data_init(&d);
  gd_constrain_state(m, 0.8, 3.0, -20.0, 0.1, 1.0, -5.0, d.q, d.qd, d.qdd);
  gd_inverse(m, &d);
  GD_CHECK_NEAR(tau, d.tau_knee + d.tau_damper, 1e-12);
  GD_CHECK_NEAR(th, d.q[0], 1e-15);
  GD_CHECK_EQ_INT(gd_constrain_knee_torque(m, NAN, 0, 0, 0, 0, 0, &tau, NULL), GD_ERR_NONFINITE);
}

/* statistics of a - b over the samples with mask set */
typedef struct stats {
  double rms, max, corr, ref_rms;
  int n;
} stats;

static stats compare(const double* a, const double* b, const int* mask, size_t n) {
  stats s = {0, 0, 0, 0, 0};
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (size_t i = 0; i < n; i++) {
    if (!mask[i]) continue;
    double d = a[i] - b[i];
    s.rms += d * d;
    if (fabs(d) > s.max) s.max = fabs(d);
    sa += a[i], sb += b[i], saa += a[i] * a[i], sbb += b[i] * b[i], sab += a[i] * b[i];
    s.n++;
  }
  if (!s.n) return s;
  s.rms = sqrt(s.rms / s.n);
  s.ref_rms = sqrt(sbb / s.n);
  double ca = saa - sa * sa / s.n, cb = sbb - sb * sb / s.n, cab = sab - sa * sb / s.n;
  s.corr = cab / sqrt(ca * cb);
  return s;
}

/* GTK treadmill trial: constrained (vertical leg line) vs full inverse dynamics */
static void test_gtk(void) {
  gdCsvOptions o = gd_csv_default_options;
  o.allow_nonfinite = 1;
  gdTable* t = NULL;
  char err[512];
  GD_CHECK_MSG(gd_csv_read(gd_test_path("gtk-leg2d-treadmill-subject7/rawdata.txt"), &o, &t, err,
                           sizeof err) == GD_OK, "%s", err);
  if (!t) return;
  const char* need[] = {"TimeStamp", "RGTRO.PosX", "RGTRO.PosY", "RLEK.PosX", "RLEK.PosY",
                        "RLM.PosX", "RLM.PosY"};
  const double* c[7];
  for (int j = 0; j < 7; j++) {
    c[j] = gd_table_column(t, need[j]);
    GD_CHECK_MSG(c[j] != NULL, "column %s", need[j]);
    if (!c[j]) {
      gd_table_free(t);
      return;
    }
  }
  size_t n = t->nrows < NMAX ? t->nrows : NMAX;
  static double time[NMAX], qt[NMAX], qs[NMAX], knee[NMAX], psi[NMAX];
  static int ok[NMAX], swing[NMAX];
  double lt = 0, ls = 0;
  int nl = 0;
  /* segment angles from the markers; gaps filled linearly below */
  for (size_t i = 0; i < n; i++) {
    time[i] = c[0][i];
    double tx = c[3][i] - c[1][i], ty = c[4][i] - c[2][i], sx = c[5][i] - c[3][i],
           sy = c[6][i] - c[4][i];
    ok[i] = isfinite(tx + ty + sx + sy);
    if (!ok[i]) continue;
    qt[i] = atan2(tx, -ty);
    qs[i] = atan2(-sx, -sy);
    lt += sqrt(tx * tx + ty * ty), ls += sqrt(sx * sx + sy * sy), nl++;
  }
  for (size_t i = 0; i < n; i++) {
    if (ok[i]) continue;
    size_t a = i, b = i;
    while (a > 0 && !ok[a]) a--;
    while (b + 1 < n && !ok[b]) b++;
    double w = (b > a && ok[a] && ok[b]) ? (double)(i - a) / (double)(b - a) : 0;
    qt[i] = ok[a] ? qt[a] + w * ((ok[b] ? qt[b] : qt[a]) - qt[a]) : qt[b];
    qs[i] = ok[a] ? qs[a] + w * ((ok[b] ? qs[b] : qs[a]) - qs[a]) : qs[b];
  }
  /* model: Winter for the 67.2 kg subject with the marker segment lengths */
  gdAnthroInput in = gd_anthro_default_input;
  in.body_mass = 67.2;
  in.thigh_length = lt / nl;
  in.shank_length = ls / nl;
  gdModel m;
  GD_CHECK_MSG(gd_anthro_model(&m, &in, err, sizeof err) == GD_OK, "%s", err);
  for (size_t i = 0; i < n; i++) {
    knee[i] = qt[i] + qs[i];
    double phi;
    gd_kinematics_triangle(NULL, &phi, m.thigh.length, m.shank.length, knee[i]);
    psi[i] = qt[i] - phi; /* measured leg line */
    /* swing phases of PROVENANCE.md (force plate < 20 N), edges trimmed */
    swing[i] = (time[i] > 8.01 && time[i] < 8.39) || (time[i] > 9.20 && time[i] < 9.58);
  }
  gdTrial full, vert, meas;
  GD_CHECK_MSG(gd_trial_inverse(&full, &m, NULL, n, time, qt, qs, NULL, err, sizeof err) == GD_OK, "%s", err);
  GD_CHECK_MSG(gd_constrain_trial(&vert, &m, NULL, n, time, knee, NULL, err, sizeof err) == GD_OK, "%s", err);
  GD_CHECK_MSG(gd_constrain_trial(&meas, &m, NULL, n, time, knee, psi, err, sizeof err) == GD_OK, "%s", err);
  if (full.n == n && vert.n == n && meas.n == n) {
    /* with the measured leg line the constraint is exact */
    static double thdeg_v[NMAX], thdeg_f[NMAX];
    stats e = compare(meas.tau_knee, full.tau_knee, swing, n);
    GD_CHECK_MSG(e.max < 1e-9, "measured leg line: max |Δτ| %.3g N·m", e.max);
    for (size_t i = 0; i < n; i++) thdeg_v[i] = vert.qt[i] / DEG, thdeg_f[i] = full.qt[i] / DEG;
    static int all[NMAX];
    for (size_t i = 0; i < n; i++) all[i] = 1;
    stats th_all = compare(thdeg_v, thdeg_f, all, n);
    stats th_sw = compare(thdeg_v, thdeg_f, swing, n);
    stats tq = compare(vert.tau_knee, full.tau_knee, swing, n);
    /* leg line range in swing, and the samples where it is nearly vertical */
    double pmin = 1e9, pmax = -1e9;
    static int nearv[NMAX];
    for (size_t i = 0; i < n; i++) {
      if (swing[i]) pmin = fmin(pmin, psi[i]), pmax = fmax(pmax, psi[i]);
      nearv[i] = swing[i] && fabs(psi[i]) < 5 * DEG;
    }
    stats tq_v = compare(vert.tau_knee, full.tau_knee, nearv, n);
    printf("GTK subject 7 (lt %.3f m, ls %.3f m): leg line in swing %.1f..%.1f deg\n", m.thigh.length,
           m.shank.length, pmin / DEG, pmax / DEG);
    printf("  thigh angle, vertical leg line vs markers: RMS %.1f deg (whole trial), %.1f deg "
           "(swing), max %.1f deg\n", th_all.rms, th_sw.rms, th_sw.max);
    printf("  knee torque in swing, knee-only (vertical) vs full inverse dynamics: RMS %.2f N·m "
           "(full RMS %.2f N·m), max %.2f N·m, r = %.3f, n = %d\n", tq.rms, tq.ref_rms, tq.max,
           tq.corr, tq.n);
    printf("  the same where |leg line| < 5 deg: RMS %.2f N·m, n = %d\n", tq_v.rms, tq_v.n);
    /* the assumption really is violated in swing: the thigh error follows ψ */
    GD_CHECK_NEAR(th_sw.rms, 0, 30);
    GD_CHECK(th_sw.rms > 5); /* ψ spans tens of degrees in swing */
    GD_CHECK(pmax - pmin > 20 * DEG);
    GD_CHECK(tq.n > 50);
  }
  gd_trial_free(&full);
  gd_trial_free(&vert);
  gd_trial_free(&meas);
  gd_table_free(t);
}

/* OpenSim gait2354 subject01, left swing 0.788-1.247 s (IK angles) */
static void test_opensim(void) {
  gdTable* t = NULL;
  char err[512];
  GD_CHECK_MSG(gd_opensim_read(gd_test_path("opensim-gait2354-subject01/OutputReference/subject01_walk1_ik.mot"),
                               &t, err, sizeof err) == GD_OK, "%s", err);
  if (!t) return;
  const double *tm = gd_table_column(t, "time"), *tilt = gd_table_column(t, "pelvis_tilt"),
               *hip = gd_table_column(t, "hip_flexion_l"), *kn = gd_table_column(t, "knee_angle_l");
  GD_CHECK(tm && tilt && hip && kn);
  if (!(tm && tilt && hip && kn)) {
    gd_table_free(t);
    return;
  }
  const double f = gd_opensim_in_degrees(t) ? DEG : 1.0;
  size_t n = t->nrows < NMAX ? t->nrows : NMAX;
  static double qt[NMAX], qs[NMAX], knee[NMAX];
  static int swing[NMAX];
  for (size_t i = 0; i < n; i++) {
    double q[2];
    gd_kinematics_from_opensim(q, tilt[i] * f, hip[i] * f, kn[i] * f);
    qt[i] = q[0], qs[i] = q[1], knee[i] = q[0] + q[1];
    swing[i] = tm[i] > 0.81 && tm[i] < 1.23;
  }
  /* scaled gait2354 left leg: femur 8.984 kg, tibia 3.581 kg (PROVENANCE.md) */
  gdAnthroInput in = gd_anthro_default_input;
  in.body_mass = 72.6;
  in.height = 1.80;
  gdModel m;
  GD_CHECK_MSG(gd_anthro_model(&m, &in, err, sizeof err) == GD_OK, "%s", err);
  gdTrial full, vert;
  GD_CHECK_MSG(gd_trial_inverse(&full, &m, NULL, n, tm, qt, qs, NULL, err, sizeof err) == GD_OK, "%s", err);
  GD_CHECK_MSG(gd_constrain_trial(&vert, &m, NULL, n, tm, knee, NULL, err, sizeof err) == GD_OK, "%s", err);
  if (full.n == n && vert.n == n) {
    static double a[NMAX], b[NMAX];
    for (size_t i = 0; i < n; i++) a[i] = vert.qt[i] / DEG, b[i] = full.qt[i] / DEG;
    stats th = compare(a, b, swing, n);
    stats tq = compare(vert.tau_knee, full.tau_knee, swing, n);
    printf("OpenSim subject01 left swing: thigh RMS error %.1f deg; knee torque knee-only vs full: "
           "RMS %.2f N·m (full RMS %.2f N·m), r = %.3f, n = %d\n", th.rms, tq.rms, tq.ref_rms,
           tq.corr, tq.n);
    GD_CHECK(tq.n > 15);
    GD_CHECK(th.rms > 5);
  }
  gd_trial_free(&full);
  gd_trial_free(&vert);
  gd_table_free(t);
}

int main(void) {
  gdModel m;
  if (gd_model_preset(&m, "winter75", NULL, 0) != GD_OK) return 1;
  test_rates(&m);
  if (gd_test_data()) {
    test_gtk();
    test_opensim();
  } else {
    printf("SKIP real-data part: ../shared/data not found\n");
  }
  return gd_test_result();
}
