/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests of src/trial/trial.c: the whole-trial pipeline against analytic torques,
 * the paper's eq. 1.6 with the eq. 3.6 constants, filter behaviour, bad input,
 * allocation failures; and real-data evidence (when ../shared/data exists):
 * OpenSim subject01 left swing against OpenSim inverse dynamics, GTK
 * treadmill subject 7 swings against its reference moments. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/core/anthro.h"
#include "gaitdyn/core/dynamics.h"
#include "gaitdyn/core/filter.h"
#include "gaitdyn/gyro/filter_zerolag.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/core/kinematics.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/preset.h"
#include "gaitdyn/trial/trial.h"
#include "core/internal.h"
#include "test.h"

#define PI 3.14159265358979323846
#define N 2001

/* swing-like analytic motion: θt, θs and their derivatives */
static void motion(double t, double q[2], double qd[2], double qdd[2]) {
  const double w1 = 2 * PI * 0.9, w2 = 2 * PI * 1.3;
  q[0] = 0.2 + 0.35 * sin(w1 * t);
  q[1] = 0.5 + 0.45 * sin(w2 * t + 0.4);
  qd[0] = 0.35 * w1 * cos(w1 * t);
  qd[1] = 0.45 * w2 * cos(w2 * t + 0.4);
  qdd[0] = -0.35 * w1 * w1 * sin(w1 * t);
  qdd[1] = -0.45 * w2 * w2 * sin(w2 * t + 0.4);
}

static double t_[N], qt_[N], qs_[N], hip_[N], knee_[N];

/* analytic torques at rate hz into hip_/knee_; angles into qt_/qs_ */
static void make(const gdModel* m, size_t n, double hz) {
  for (size_t i = 0; i < n; i++) {
    gdData d;
    gd_data_init(&d);
    t_[i] = (double)i / hz;
    motion(t_[i], d.q, d.qd, d.qdd);
    qt_[i] = d.q[0];
    qs_[i] = d.q[1];
    gd_inverse(m, &d);
    hip_[i] = d.tau_hip;
    knee_[i] = d.tau_knee;
  }
}

/* unfiltered at 1 kHz: finite differences are O(h²): interior error tiny */
static void test_exact(void) {
  gdModel m;
  char err[256] = "";
  GD_CHECK(gd_model_preset(&m, "winter75", err, sizeof err) == GD_OK);
  make(&m, N, 1000.0);
  gdTrialSettings s = gd_trial_default_settings;
  s.cutoff_hz = 0;
  gdTrial tr;
  GD_CHECK_MSG(gd_trial_inverse(&tr, &m, &s, N, t_, qt_, qs_, NULL, err, sizeof err) == GD_OK,
               "%s", err);
  GD_CHECK_EQ_INT(tr.n, N);
  GD_CHECK_NEAR(tr.rate_hz, 1000.0, 1e-9);
  double emax = 0, peak = 0;
  for (size_t i = 2; i + 2 < N; i++) {
    emax = fmax(emax, fabs(tr.tau_knee[i] - knee_[i]));
    emax = fmax(emax, fabs(tr.tau_hip[i] - hip_[i]));
    peak = fmax(peak, fabs(hip_[i]));
    GD_CHECK_NEAR(tr.knee[i], qt_[i] + qs_[i], 1e-15);
  }
  GD_CHECK_MSG(emax < 1e-3 * peak, "max error %g N·m of peak %g", emax, peak);
  GD_CHECK_EQ_INT(tr.warning[GD_WARN_EDGE].count, 4);
  GD_CHECK_EQ_INT(tr.warning[GD_WARN_EDGE].last_index, N - 1);
  gd_trial_free(&tr);
  GD_CHECK(tr.time == NULL && tr.n == 0);
}

/* the paper preset: trial knee torque = eq. 1.6 written with the eq. 3.6 constants */
static void test_paper_eq16(void) {
  gdModel m;
  GD_CHECK(gd_model_preset(&m, "paper", NULL, 0) == GD_OK);
  make(&m, N, 1000.0);
  gdTrialSettings s = gd_trial_default_settings;
  s.cutoff_hz = 0;
  gdTrial tr;
  GD_CHECK(gd_trial_inverse(&tr, &m, &s, N, t_, qt_, qs_, NULL, NULL, 0) == GD_OK);
  double emax = 0;
  for (size_t i = 0; i < N; i++) {
    double q[2], qd[2], qdd[2];
    motion(t_[i], q, qd, qdd);
    const double k = q[0] + q[1];
    const double eq16 = 0.0804 * qdd[1] - 0.2553 * qdd[0] * cos(k) +
                        0.2553 * qd[0] * qd[0] * sin(k) + 0.032 * qdd[1] + 4.57168 * sin(q[1]);
    GD_CHECK_NEAR(knee_[i], eq16, 1e-11);
    if (i >= 2 && i + 2 < N) emax = fmax(emax, fabs(tr.tau_knee[i] - eq16));
  }
  GD_CHECK_MSG(emax < 2e-4, "trial vs eq. 1.6: %g N·m", emax);
  gd_trial_free(&tr);
}

/* 6 Hz zero-lag filter at 100 Hz on a 1 Hz-band motion: torques within 3 % of
   the peak, also at the ends (odd-reflection padding); noise is removed */
static void test_filtered(void) {
  gdModel m;
  GD_CHECK(gd_model_preset(&m, "winter75", NULL, 0) == GD_OK);
  const size_t n = 201;
  make(&m, n, 100.0);
  gdTrial clean, noisy;
  char err[256] = "";
  GD_CHECK(gd_trial_inverse(&clean, &m, NULL, n, t_, qt_, qs_, NULL, err, sizeof err) == GD_OK);
  double peak = 0, emax = 0, eedge = 0;
  for (size_t i = 0; i < n; i++) peak = fmax(peak, fabs(hip_[i]));
  for (size_t i = 0; i < n; i++) {
    double e = fmax(fabs(clean.tau_hip[i] - hip_[i]), fabs(clean.tau_knee[i] - knee_[i]));
    if (i >= 10 && i + 10 < n) emax = fmax(emax, e);
    else eedge = fmax(eedge, e);
  }
  GD_CHECK_MSG(emax < 0.03 * peak, "interior error %g of peak %g", emax, peak);
  GD_CHECK_MSG(eedge < 0.15 * peak, "edge error %g of peak %g", eedge, peak);
  /* white noise of 0.2° on the angles: unfiltered accelerations blow up, filtered do not */
  unsigned long r = 12345;
  for (size_t i = 0; i < n; i++) {
    r = r * 6364136223846793005UL + 1442695040888963407UL;
    double u = ((double)(r >> 11) / 9007199254740992.0 - 0.5) * 2 * 0.0035 * sqrt(3.0);
    qt_[i] += u;
    qs_[i] -= u;
  }
  gdTrialSettings off = gd_trial_default_settings;
  off.cutoff_hz = 0;
  GD_CHECK(gd_trial_inverse(&noisy, &m, NULL, n, t_, qt_, qs_, NULL, NULL, 0) == GD_OK);
  double ef = 0;
  for (size_t i = 10; i + 10 < n; i++) ef = fmax(ef, fabs(noisy.tau_knee[i] - knee_[i]));
  gd_trial_free(&noisy);
  GD_CHECK(gd_trial_inverse(&noisy, &m, &off, n, t_, qt_, qs_, NULL, NULL, 0) == GD_OK);
  double eu = 0;
  for (size_t i = 10; i + 10 < n; i++) eu = fmax(eu, fabs(noisy.tau_knee[i] - knee_[i]));
  GD_CHECK_MSG(ef < 0.2 * eu, "filtered error %g vs unfiltered %g", ef, eu);
  printf("100 Hz, 6 Hz filter: interior error %.3g, edge %.3g N·m (peak %.3g); noise 0.2 deg: "
         "filtered %.3g vs unfiltered %.3g N·m\n",
         emax, eedge, peak, ef, eu);
  gd_trial_free(&noisy);
  gd_trial_free(&clean);
}

/* joint-angle entry, moving hip, valve input */
static void test_joints(void) {
  gdModel m;
  GD_CHECK(gd_model_preset(&m, "winter75", NULL, 0) == GD_OK);
  const size_t n = 301;
  make(&m, n, 1000.0);
  double hip[301], knee[301], tilt[301], ax[301], ay[301];
  for (size_t i = 0; i < n; i++) {
    tilt[i] = 0.05 * sin(t_[i]);
    hip[i] = qt_[i] - tilt[i];
    knee[i] = qt_[i] + qs_[i];
    ax[i] = 1.0;
    ay[i] = -2.0;
  }
  gdTrialSettings off = gd_trial_default_settings;
  off.cutoff_hz = 0;
  gdTrial a, b;
  GD_CHECK(gd_trial_inverse(&a, &m, &off, n, t_, qt_, qs_, NULL, NULL, 0) == GD_OK);
  GD_CHECK(gd_trial_inverse_joints(&b, &m, &off, n, t_, hip, knee, tilt, NULL, NULL, 0) == GD_OK);
  for (size_t i = 0; i < n; i++) {
    GD_CHECK_NEAR(b.qt[i], qt_[i], 1e-14);
    GD_CHECK_NEAR(b.tau_knee[i], a.tau_knee[i], 1e-6);
  }
  gd_trial_free(&b);
  /* hip acceleration: matches gd_inverse with the same hip_acc at one sample */
  gdTrialInputs in = {ax, ay, NULL};
  GD_CHECK(gd_trial_inverse(&b, &m, &off, n, t_, qt_, qs_, &in, NULL, 0) == GD_OK);
  gdData d;
  gd_data_init(&d);
  d.q[0] = a.qt[150]; d.q[1] = a.qs[150]; d.qd[0] = a.qdt[150]; d.qd[1] = a.qds[150];
  d.qdd[0] = a.qddt[150]; d.qdd[1] = a.qdds[150]; d.hip_acc[0] = 1.0; d.hip_acc[1] = -2.0;
  gd_inverse(&m, &d);
  GD_CHECK_NEAR(b.tau_hip[150], d.tau_hip, 1e-12);
  GD_CHECK_NEAR(b.tau_knee[150], d.tau_knee, 1e-12);
  GD_CHECK(fabs(b.tau_knee[150] - a.tau_knee[150]) > 0.1);
  GD_CHECK_NEAR(b.hip_acc_x[150], 1.0, 0);
  GD_CHECK_NEAR(a.hip_acc_y[150], 0.0, 0);
  /* hip position 0.5 a t² through gd_trial_hip_acc: a back, unfiltered and filtered */
  double px[301], py[301], hax[301], hay[301];
  for (size_t i = 0; i < n; i++) {
    px[i] = 0.3 + 0.5 * 1.0 * t_[i] * t_[i];
    py[i] = 0.9 + 0.5 * -2.0 * t_[i] * t_[i];
  }
  for (int f = 0; f < 2; f++) {
    const gdTrialSettings* sp = f ? NULL : &off;
    GD_CHECK(gd_trial_hip_acc(hax, sp, n, t_, px, NULL, 0) == GD_OK);
    GD_CHECK(gd_trial_hip_acc(hay, sp, n, t_, py, NULL, 0) == GD_OK);
    double e = 0;
    for (size_t i = 0; i < n; i++) e = fmax(e, fabs(hax[i] - 1.0) + fabs(hay[i] + 2.0));
    /* exact for a quadratic without the filter; with it, the far ends of the
       padding add < 1 % */
    GD_CHECK_MSG(e < (f ? 0.02 : 1e-6), "hip position -> acceleration (%s): %g m/s2",
                 f ? "6 Hz" : "raw", e);
  }
  char err[256] = "";
  px[7] = NAN;
  GD_CHECK(gd_trial_hip_acc(hax, NULL, n, t_, px, err, sizeof err) == GD_ERR_NONFINITE);
  GD_CHECK(strstr(err, "sample 7") != NULL);
  GD_CHECK(gd_trial_hip_acc(hax, NULL, 3, t_, py, err, sizeof err) == GD_ERR_NODATA);
  gd_trial_free(&a);
  gd_trial_free(&b);
}

/* bad input: each class gives its status and names the sample */
static void test_bad(void) {
  gdModel m;
  GD_CHECK(gd_model_preset(&m, "winter75", NULL, 0) == GD_OK);
  const size_t n = 101;
  make(&m, n, 100.0);
  gdTrial tr;
  char err[256] = "";
  double save = qs_[40];
  qs_[40] = NAN;
  GD_CHECK(gd_trial_inverse(&tr, &m, NULL, n, t_, qt_, qs_, NULL, err, sizeof err) ==
           GD_ERR_NONFINITE);
  GD_CHECK(strstr(err, "sample 40") != NULL);
  qs_[40] = save;
  save = t_[30];
  t_[30] = t_[29];
  GD_CHECK(gd_trial_inverse(&tr, &m, NULL, n, t_, qt_, qs_, NULL, err, sizeof err) ==
           GD_ERR_DOMAIN);
  GD_CHECK(strstr(err, "sample 30") && strstr(err, "does not increase"));
  t_[30] = save;
  /* uneven sampling: fine unfiltered, refused when filtering */
  t_[30] += 0.004;
  GD_CHECK(gd_trial_inverse(&tr, &m, NULL, n, t_, qt_, qs_, NULL, err, sizeof err) ==
           GD_ERR_DOMAIN);
  GD_CHECK(strstr(err, "uniform") != NULL);
  gdTrialSettings off = gd_trial_default_settings;
  off.cutoff_hz = 0;
  GD_CHECK(gd_trial_inverse(&tr, &m, &off, n, t_, qt_, qs_, NULL, err, sizeof err) == GD_OK);
  gd_trial_free(&tr);
  t_[30] = save;
  gdTrialSettings hi = gd_trial_default_settings;
  hi.cutoff_hz = 50;
  GD_CHECK(gd_trial_inverse(&tr, &m, &hi, n, t_, qt_, qs_, NULL, err, sizeof err) ==
           GD_ERR_DOMAIN);
  GD_CHECK(strstr(err, "half the sampling rate") != NULL);
  hi.cutoff_hz = -1;
  GD_CHECK(gd_trial_inverse(&tr, &m, &hi, n, t_, qt_, qs_, NULL, err, sizeof err) == GD_ERR_ARG);
  GD_CHECK(gd_trial_inverse(&tr, &m, NULL, 4, t_, qt_, qs_, NULL, err, sizeof err) ==
           GD_ERR_NODATA);
  GD_CHECK(gd_trial_inverse(&tr, NULL, NULL, n, t_, qt_, qs_, NULL, err, sizeof err) ==
           GD_ERR_ARG);
  gd_trial_free(&tr);
  gd_trial_free(NULL);
}

/* every allocation failure returns GD_ERR_NOMEM and frees everything */
static void test_alloc(void) {
  gdModel m;
  GD_CHECK(gd_model_preset(&m, "winter75", NULL, 0) == GD_OK);
  const size_t n = 101;
  make(&m, n, 100.0);
  int ok = 0;
  for (long k = 1; k < 100 && !ok; k++) {
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(k);
    gdTrial tr;
    gdStatus s = gd_trial_inverse(&tr, &m, NULL, n, t_, qt_, qs_, NULL, NULL, 0);
    if (s == GD_OK) ok = 1;
    else GD_CHECK_MSG(s == GD_ERR_NOMEM, "fail at %ld: %d", k, (int)s);
    gd_trial_free(&tr);
    GD_CHECK_EQ_INT(gdi_alloc_outstanding(), 0);
  }
  GD_CHECK(ok);
  gdi_alloc_reset_counters();
}

/* ---- real data ------------------------------------------------------------ */

/* correlation and RMS difference of a and b over n samples; peak |b| */
static void compare(const double* a, const double* b, size_t n, double* corr, double* rms,
                    double* peak) {
  double ma = 0, mb = 0, sab = 0, saa = 0, sbb = 0, se = 0;
  *peak = 0;
  for (size_t i = 0; i < n; i++) ma += a[i] / (double)n, mb += b[i] / (double)n;
  for (size_t i = 0; i < n; i++) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
    se += (a[i] - b[i]) * (a[i] - b[i]);
    *peak = fmax(*peak, fabs(b[i]));
  }
  *corr = sab / sqrt(saa * sbb);
  *rms = sqrt(se / (double)n);
}

/* whole file into a NUL-terminated buffer (caller frees) */
static char* slurp(const char* path) {
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char* b = malloc((size_t)n + 1);
  if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
    free(b);
    b = NULL;
  }
  if (b) b[n] = '\0';
  fclose(f);
  return b;
}

/* numbers of the first <tag>...</tag> after start (and before end, if given) */
static int xml_numbers(const char* start, const char* end, const char* tag, double* v, int max) {
  char open[64];
  snprintf(open, sizeof open, "<%s>", tag);
  const char* p = strstr(start, open);
  if (!p || (end && p > end)) return 0;
  p += strlen(open);
  int n = 0;
  while (n < max) {
    char* e;
    double x = strtod(p, &e);
    if (e == p) break;
    v[n++] = x;
    p = e;
  }
  return n;
}

/* an element <kind name="name"> of the .osim and the position of its end */
static const char* xml_element(const char* text, const char* kind, const char* name,
                               const char** end) {
  char key[128], close[64];
  snprintf(key, sizeof key, "<%s name=\"%s\">", kind, name);
  snprintf(close, sizeof close, "</%s>", kind);
  const char* p = strstr(text, key);
  if (!p) return NULL;
  *end = strstr(p, close);
  return p;
}

/* body mass (kg), com [x, y] (m) and I_zz (kg·m², sagittal axis) */
static int osim_body(const char* text, const char* name, double* mass, double com[2],
                     double* izz) {
  const char *end, *b = xml_element(text, "Body", name, &end);
  double c[3], in[6];
  if (!b || xml_numbers(b, end, "mass", mass, 1) != 1 ||
      xml_numbers(b, end, "mass_center", c, 3) != 3 || xml_numbers(b, end, "inertia", in, 6) != 6)
    return 0;
  com[0] = c[0];
  com[1] = c[1];
  *izz = in[2];
  return 1;
}

/* translation [x, y] of the offset frame `frame` of joint `joint` */
static int osim_offset(const char* text, const char* joint, const char* frame, double t[2]) {
  const char *end, *j = xml_element(text, "CustomJoint", joint, &end);
  if (!j) return 0;
  const char *fend, *f = xml_element(j, "PhysicalOffsetFrame", frame, &fend);
  double v[3];
  if (!f || f > end || xml_numbers(f, fend, "translation", v, 3) != 3) return 0;
  t[0] = v[0];
  t[1] = v[1];
  return 1;
}

/* knee_l translation (tibia origin in the femur frame) at knee angle q (rad,
   OpenSim sign): the SimmSpline knots of translation1/2 times their scale,
   interpolated linearly (the knots are 0.1-0.4 rad apart; < 1 mm error) */
static int osim_knee(const char* text, double q, double t[2]) {
  const char *end, *j = xml_element(text, "CustomJoint", "knee_l", &end);
  if (!j) return 0;
  const char* names[2] = {"<TransformAxis name=\"translation1\">",
                          "<TransformAxis name=\"translation2\">"};
  for (int k = 0; k < 2; k++) {
    const char* a = strstr(j, names[k]);
    if (!a || a > end) return 0;
    const char* ae = strstr(a, "</TransformAxis>");
    double x[32], y[32], sc;
    int nx = xml_numbers(a, ae, "x", x, 32), ny = xml_numbers(a, ae, "y", y, 32);
    if (nx < 2 || nx != ny || xml_numbers(a, ae, "scale", &sc, 1) != 1) return 0;
    int i = 0;
    while (i + 2 < nx && q > x[i + 1]) i++;
    const double w = (q - x[i]) / (x[i + 1] - x[i]);
    t[k] = sc * (y[i] + w * (y[i + 1] - y[i]));
  }
  return 1;
}

/* column of a table by exact name, checked */
static const double* col(const gdTable* t, const char* name) {
  const double* v = gd_table_column(t, name);
  GD_CHECK_MSG(v != NULL, "column %s missing", name);
  return v;
}

/* OpenSim subject01, left swing 0.80-1.24 s: knee torque from the IK angles
   against OpenSim's inverse dynamics (knee_angle_l_moment, positive in
   extension, so compared with the sign flipped); goal r >= 0.97, RMS <= 20 %
   of the peak. Segment parameters from the scaled .osim, the foot (talus,
   calcn, toes in the neutral pose) lumped into the shank by the parallel-axis
   theorem; the hip's linear acceleration from pelvis_tx/ty/tilt and the hip
   joint offset. */
static void test_opensim(void) {
  const char* dir = "opensim-gait2354-subject01/OutputReference/";
  char path[512];
  snprintf(path, sizeof path, "%s%s", dir, "subject01_simbody.osim");
  char* osim = slurp(gd_test_path(path));
  GD_CHECK(osim != NULL);
  if (!osim) return;
  double mf, cf[2], izf, mt, ct[2], izt, ma, ca[2], iza, mc, cc[2], izc, mo, co[2], izo;
  double ankle[2], subtalar[2], mtp[2], hipoff[2];
  int ok = osim_body(osim, "femur_l", &mf, cf, &izf) && osim_body(osim, "tibia_l", &mt, ct, &izt) &&
           osim_body(osim, "talus_l", &ma, ca, &iza) && osim_body(osim, "calcn_l", &mc, cc, &izc) &&
           osim_body(osim, "toes_l", &mo, co, &izo) &&
           osim_offset(osim, "ankle_l", "tibia_l_offset", ankle) &&
           osim_offset(osim, "subtalar_l", "talus_l_offset", subtalar) &&
           osim_offset(osim, "mtp_l", "calcn_l_offset", mtp) &&
           osim_offset(osim, "hip_l", "pelvis_offset", hipoff);
  GD_CHECK(ok);
  GD_CHECK_NEAR(mf, 8.984, 1e-3);
  GD_CHECK_NEAR(ankle[1], -0.425065, 1e-6);

  /* IK angles and OpenSim ID moments */
  gdTable *ik = NULL, *id = NULL;
  char err[512] = "";
  snprintf(path, sizeof path, "%s%s", dir, "subject01_walk1_ik.mot");
  GD_CHECK_MSG(gd_opensim_read(gd_test_path(path), &ik, err, sizeof err) == GD_OK, "%s", err);
  snprintf(path, sizeof path, "%s%s", dir, "ResultsInverseDynamics/inverse_dynamics.sto");
  GD_CHECK_MSG(gd_opensim_read(gd_test_path(path), &id, err, sizeof err) == GD_OK, "%s", err);
  if (!ok || !ik || !id) {
    gd_table_free(ik), gd_table_free(id), free(osim);
    return;
  }
  const size_t n = ik->nrows;
  GD_CHECK_EQ_INT(id->nrows, n);
  GD_CHECK(gd_opensim_in_degrees(ik));
  const double *t = col(ik, "time"), *tilt = col(ik, "pelvis_tilt"), *tx = col(ik, "pelvis_tx"),
               *ty = col(ik, "pelvis_ty"), *hip = col(ik, "hip_flexion_l"),
               *kn = col(ik, "knee_angle_l"), *mk = col(id, "knee_angle_l_moment"),
               *mh = col(id, "hip_flexion_l_moment");
  if (!t || !tilt || !tx || !ty || !hip || !kn || !mk || !mh || n > 128) {
    gd_table_free(ik), gd_table_free(id), free(osim);
    return;
  }
  const double d2r = PI / 180;
  double qt[128], qs[128], hx[128], hy[128], ax[128], ay[128], w[128];
  double kmean = 0;
  size_t nsw = 0;
  for (size_t i = 0; i < n; i++) {
    /* θt = pelvis_tilt + hip_flexion, θk = −knee_angle (docs/conventions.md §5) */
    double q[2];
    gd_kinematics_from_opensim(q, tilt[i] * d2r, hip[i] * d2r, kn[i] * d2r);
    qt[i] = q[0];
    qs[i] = q[1];
    /* hip joint centre in the lab: pelvis origin + rotated hip offset */
    const double c = cos(tilt[i] * d2r), s = sin(tilt[i] * d2r);
    hx[i] = tx[i] + c * hipoff[0] - s * hipoff[1];
    hy[i] = ty[i] + s * hipoff[0] + c * hipoff[1];
    if (t[i] >= 0.80 && t[i] <= 1.24) kmean += kn[i] * d2r, nsw++;
  }
  kmean /= (double)nsw;

  /* thigh: femur, length = knee centre at the mean swing knee angle */
  double kt[2];
  GD_CHECK(osim_knee(osim, kmean, kt));
  gdModel m;
  gd_model_init(&m);
  snprintf(m.name, sizeof m.name, "subject01_simbody.osim left leg");
  snprintf(m.source, sizeof m.source, "osim");
  m.gravity = 9.80665;
  m.thigh = (gdSegment){mf, hypot(kt[0], kt[1]), hypot(cf[0], cf[1]), izf};
  /* shank: tibia + talus + calcn + toes (neutral foot) in the tibia frame,
     parallel-axis theorem about the combined centre of mass */
  const double pa[2] = {ankle[0] + ca[0], ankle[1] + ca[1]};
  const double pc[2] = {ankle[0] + subtalar[0] + cc[0], ankle[1] + subtalar[1] + cc[1]};
  const double po[2] = {ankle[0] + subtalar[0] + mtp[0] + co[0],
                        ankle[1] + subtalar[1] + mtp[1] + co[1]};
  const double ms = mt + ma + mc + mo;
  const double cs[2] = {(mt * ct[0] + ma * pa[0] + mc * pc[0] + mo * po[0]) / ms,
                        (mt * ct[1] + ma * pa[1] + mc * pc[1] + mo * po[1]) / ms};
  double is = 0;
  const double* pos[4] = {ct, pa, pc, po};
  const double mm[4] = {mt, ma, mc, mo}, ii[4] = {izt, iza, izc, izo};
  for (int k = 0; k < 4; k++)
    is += ii[k] + mm[k] * (pow(pos[k][0] - cs[0], 2) + pow(pos[k][1] - cs[1], 2));
  m.shank = (gdSegment){ms, hypot(ankle[0], ankle[1]), hypot(cs[0], cs[1]), is};
  GD_CHECK_MSG(gd_model_finalize(&m, err, sizeof err) == GD_OK, "%s", err);
  /* the lumped com lies forward of the tibia axis: the model's shank line
     runs knee -> com, delta = atan2(x, −y) ahead of the tibia */
  const double delta = atan2(cs[0], -cs[1]);
  for (size_t i = 0; i < n; i++) qs[i] -= delta;

  /* hip acceleration: zero-lag 6 Hz (as OpenSim's ID setup) and two derivatives */
  const double rate = (double)(n - 1) / (t[n - 1] - t[0]);
  GD_CHECK(gd_filter_zerolag(hx, hx, n, GD_LOWPASS, 2, 6.0, rate) == GD_OK);
  GD_CHECK(gd_filter_zerolag(hy, hy, n, GD_LOWPASS, 2, 6.0, rate) == GD_OK);
  gd_filter_derivative(w, t, hx, n);
  gd_filter_derivative(ax, t, w, n);
  gd_filter_derivative(w, t, hy, n);
  gd_filter_derivative(ay, t, w, n);

  gdTrialInputs in = {ax, ay, NULL};
  gdTrial tr, fixed;
  GD_CHECK_MSG(gd_trial_inverse(&tr, &m, NULL, n, t, qt, qs, &in, err, sizeof err) == GD_OK, "%s",
               err);
  GD_CHECK(gd_trial_inverse(&fixed, &m, NULL, n, t, qt, qs, NULL, err, sizeof err) == GD_OK);
  /* the CLI's default model (Winter, 75 kg, 1.75 m), tibia angles, fixed hip */
  gdModel w75;
  gdTrial dflt;
  GD_CHECK(gd_model_preset(&w75, "winter75", NULL, 0) == GD_OK);
  for (size_t i = 0; i < n; i++) qs[i] += delta;
  GD_CHECK(gd_trial_inverse(&dflt, &w75, NULL, n, t, qt, qs, NULL, err, sizeof err) == GD_OK);
  for (size_t i = 0; i < n; i++) qs[i] -= delta;
  double ok_[6][128];
  size_t k = 0;
  for (size_t i = 0; i < n && tr.n == n && fixed.n == n; i++) {
    if (t[i] < 0.80 || t[i] > 1.24) continue;
    ok_[0][k] = tr.tau_knee[i];
    ok_[1][k] = -mk[i];
    ok_[2][k] = tr.tau_hip[i];
    ok_[3][k] = mh[i];
    ok_[4][k] = fixed.tau_knee[i];
    ok_[5][k] = dflt.n == n ? dflt.tau_knee[i] : 0.0;
    if (getenv("GD_TRIAL_VERBOSE"))
      printf("  t %.3f knee %7.2f ref %7.2f fixed %7.2f | hip %7.2f ref %7.2f | acc %6.2f %6.2f\n", t[i],
             tr.tau_knee[i], -mk[i], fixed.tau_knee[i], tr.tau_hip[i], mh[i], ax[i], ay[i]);
    k++;
  }
  GD_CHECK_EQ_INT(k, 27);
  double r, rms, peak, rh, rmsh, peakh, rf, rmsf, peakf;
  compare(ok_[0], ok_[1], k, &r, &rms, &peak);
  compare(ok_[2], ok_[3], k, &rh, &rmsh, &peakh);
  compare(ok_[4], ok_[1], k, &rf, &rmsf, &peakf);
  double rd, rmsd, peakd;
  compare(ok_[5], ok_[1], k, &rd, &rmsd, &peakd);
  printf("OpenSim subject01 left swing 0.80-1.24 s (%zu samples), .osim segments (thigh %.3f kg "
         "l %.4f m, shank+foot %.3f kg a2 %.4f m I2 %.4f kg m2, delta %.2f deg):\n"
         "  knee torque vs -knee_angle_l_moment: r = %.4f, RMS = %.3f N m = %.1f %% of peak %.2f N m\n"
         "  (fixed hip: r = %.4f, RMS = %.3f N m = %.1f %%; default Winter 75 kg model, fixed hip: "
         "r = %.4f, RMS = %.3f N m = %.1f %%)\n"
         "  hip torque vs hip_flexion_l_moment:  r = %.4f, RMS = %.3f N m = %.1f %% of peak %.2f N m\n",
         k, m.thigh.mass, m.thigh.length, m.shank.mass, m.shank.com, m.shank.inertia,
         delta / d2r, r, rms, 100 * rms / peak, peak, rf, rmsf, 100 * rmsf / peakf, rd, rmsd,
         100 * rmsd / peakd, rh, rmsh,
         100 * rmsh / peakh, peakh);
  GD_CHECK_MSG(r >= 0.97, "knee correlation %.4f", r);
  GD_CHECK_MSG(rms <= 0.20 * peak, "knee RMS %.3f of peak %.3f", rms, peak);
  gd_trial_free(&tr);
  gd_trial_free(&fixed);
  gd_trial_free(&dflt);
  gd_table_free(ik);
  gd_table_free(id);
  free(osim);
}


/* linear interpolation over NaN gaps (ends held) */
static void fill_gaps(double* v, size_t n) {
  size_t i = 0;
  while (i < n) {
    if (!isnan(v[i])) {
      i++;
      continue;
    }
    size_t j = i;
    while (j < n && isnan(v[j])) j++;
    const double a = i > 0 ? v[i - 1] : (j < n ? v[j] : 0.0), b = j < n ? v[j] : a;
    for (size_t k = i; k < j; k++) v[k] = a + (b - a) * (double)(k - i + 1) / (double)(j - i + 1);
    i = j;
  }
}


/* angle of the vector (dx, dy) and its first two time derivatives from the
   derivatives of the components: θ = atan2(dy, dx), ω = (x ẏ − y ẋ)/r²,
   α = (x ÿ − y ẍ)/r² − 2 ω (x ẋ + y ẏ)/r² */
static double ang_acc(double x, double y, double vx, double vy, double ax_, double ay_) {
  const double r2 = x * x + y * y, w = (x * vy - y * vx) / r2;
  return (x * ay_ - y * ax_) / r2 - 2.0 * w * (x * vx + y * vy) / r2;
}

/* knee flexion moment on the shank + foot by Newton-Euler from the filtered
   marker trajectories p[c][i], velocities v, accelerations a (columns: GTRO
   x,y, LEK x,y, LM x,y, HEE x,y, MT5 x,y), with the foot a separate segment
   (heel-MT5, com at the midpoint) as in the GTK reference (Winter 2009:
   shank 0.0465/0.433/0.302, foot 0.0145/0.5/0.475); swing, no ground force:
   M_knee = Σ I α + (r − K) × m (a − g), flexion = −(counter-clockwise) */
static double ne_knee(double p[10][301], double v[10][301], double a[10][301], size_t i,
                      double body) {
  const double g = 9.81;
  const double ms = 0.0465 * body, mf = 0.0145 * body;
  const double sx = p[4][i] - p[2][i], sy = p[5][i] - p[3][i];
  const double ls = hypot(sx, sy), is = ms * pow(0.302 * ls, 2);
  const double als = ang_acc(sx, sy, v[4][i] - v[2][i], v[5][i] - v[3][i], a[4][i] - a[2][i],
                             a[5][i] - a[3][i]);
  const double cx = 0.433 * sx, cy = 0.433 * sy; /* shank com from the knee */
  const double cax = a[2][i] + 0.433 * (a[4][i] - a[2][i]), cay = a[3][i] + 0.433 * (a[5][i] - a[3][i]);
  const double fx = p[8][i] - p[6][i], fy = p[9][i] - p[7][i];
  const double lf = hypot(fx, fy), iff = mf * pow(0.475 * lf, 2);
  const double alf = ang_acc(fx, fy, v[8][i] - v[6][i], v[9][i] - v[7][i], a[8][i] - a[6][i],
                             a[9][i] - a[7][i]);
  const double dx = 0.5 * (p[6][i] + p[8][i]) - p[2][i], dy = 0.5 * (p[7][i] + p[9][i]) - p[3][i];
  const double fax = 0.5 * (a[6][i] + a[8][i]), fay = 0.5 * (a[7][i] + a[9][i]);
  const double ccw = is * als + cx * ms * (cay + g) - cy * ms * cax + iff * alf +
                     dx * mf * (fay + g) - dy * mf * fax;
  return -ccw;
}

/* hip flexion moment on thigh + shank + foot by Newton-Euler, the same way
   (thigh GTRO-LEK: Winter 0.100/0.433/0.323) about the hip (GTRO) */
static double ne_hip(double p[10][301], double v[10][301], double a[10][301], size_t i,
                     double body) {
  const double g = 9.81;
  const double mt = 0.100 * body, ms = 0.0465 * body, mf = 0.0145 * body;
  const double hx = p[0][i], hy = p[1][i];
  /* thigh */
  const double tx = p[2][i] - hx, ty = p[3][i] - hy, lt = hypot(tx, ty);
  const double alt = ang_acc(tx, ty, v[2][i] - v[0][i], v[3][i] - v[1][i], a[2][i] - a[0][i],
                             a[3][i] - a[1][i]);
  const double cx = 0.433 * tx, cy = 0.433 * ty;
  const double cax = a[0][i] + 0.433 * (a[2][i] - a[0][i]), cay = a[1][i] + 0.433 * (a[3][i] - a[1][i]);
  double ccw = mt * pow(0.323 * lt, 2) * alt + cx * mt * (cay + g) - cy * mt * cax;
  /* shank */
  const double sx = p[4][i] - p[2][i], sy = p[5][i] - p[3][i], ls = hypot(sx, sy);
  const double als = ang_acc(sx, sy, v[4][i] - v[2][i], v[5][i] - v[3][i], a[4][i] - a[2][i],
                             a[5][i] - a[3][i]);
  const double scx = p[2][i] + 0.433 * sx - hx, scy = p[3][i] + 0.433 * sy - hy;
  const double sax = a[2][i] + 0.433 * (a[4][i] - a[2][i]), say = a[3][i] + 0.433 * (a[5][i] - a[3][i]);
  ccw += ms * pow(0.302 * ls, 2) * als + scx * ms * (say + g) - scy * ms * sax;
  /* foot */
  const double fx = p[8][i] - p[6][i], fy = p[9][i] - p[7][i], lf = hypot(fx, fy);
  const double alf = ang_acc(fx, fy, v[8][i] - v[6][i], v[9][i] - v[7][i], a[8][i] - a[6][i],
                             a[9][i] - a[7][i]);
  const double fcx = 0.5 * (p[6][i] + p[8][i]) - hx, fcy = 0.5 * (p[7][i] + p[9][i]) - hy;
  const double fax = 0.5 * (a[6][i] + a[8][i]), fay = 0.5 * (a[7][i] + a[9][i]);
  ccw += mf * pow(0.475 * lf, 2) * alf + fcx * mf * (fay + g) - fcy * mf * fax;
  /* hip flexion swings the thigh forward: counter-clockwise seen with x
     forward, y up (the knee's flexion turns the shank clockwise) */
  return ccw;
}

/* GTK treadmill subject 7 (67.2 kg): thigh GTRO->LEK and shank LEK->LM
   angles from the markers, Winter (2009) foot + leg shank with the marker
   segment lengths, hip acceleration from GTRO; both swings (7.99-8.41 s,
   9.18-9.60 s) against the reference moments (N·m/kg, flexion +). The
   reference models the foot as a third segment with its own ankle motion
   and is a Newton-Euler solution from the same markers; its kinematics match
   a 5 Hz zero-lag filter. Thresholds are loose (r >= 0.9 for the knee): the
   figures go to the notes. */
static void test_gtk(void) {
  gdCsvOptions o = gd_csv_default_options;
  o.allow_nonfinite = 1;
  gdTable *raw = NULL, *ref = NULL;
  char err[512] = "";
  GD_CHECK_MSG(gd_csv_read(gd_test_path("gtk-leg2d-treadmill-subject7/rawdata.txt"), &o, &raw, err,
                           sizeof err) == GD_OK, "%s", err);
  GD_CHECK_MSG(gd_csv_read(gd_test_path("gtk-leg2d-treadmill-subject7/refresults.csv"), NULL, &ref,
                           err, sizeof err) == GD_OK, "%s", err);
  if (!raw || !ref || raw->nrows != 301 || ref->nrows != 301) {
    GD_CHECK(0);
    gd_table_free(raw), gd_table_free(ref);
    return;
  }
  const size_t n = 301;
  const double* t = col(raw, "TimeStamp");
  const char* names[10] = {"RGTRO.PosX", "RGTRO.PosY", "RLEK.PosX", "RLEK.PosY", "RLM.PosX",
                           "RLM.PosY",   "RHEE.PosX",  "RHEE.PosY", "RMT5.PosX", "RMT5.PosY"};
  static double mk[10][301], fp[10][301], fv[10][301], fa[10][301];
  for (int c = 0; c < 10; c++) {
    const double* v = col(raw, names[c]);
    if (!v) {
      gd_table_free(raw), gd_table_free(ref);
      return;
    }
    memcpy(mk[c], v, n * sizeof(double));
    fill_gaps(mk[c], n);
  }
  const double *rh = col(ref, "hip_moment_Nm_per_kg"), *rk = col(ref, "knee_moment_Nm_per_kg"),
               *rka = col(ref, "knee_angle_rad");
  if (!t || !rh || !rk || !rka) {
    gd_table_free(raw), gd_table_free(ref);
    return;
  }
  /* segment angles and mean lengths from the markers */
  double qt[301], qs[301], lt = 0, ls = 0;
  for (size_t i = 0; i < n; i++) {
    const double tx = mk[2][i] - mk[0][i], ty = mk[3][i] - mk[1][i];
    const double sx = mk[4][i] - mk[2][i], sy = mk[5][i] - mk[3][i];
    qt[i] = atan2(tx, -ty);
    qs[i] = -atan2(sx, -sy);
    lt += hypot(tx, ty) / (double)n;
    ls += hypot(sx, sy) / (double)n;
  }
  gdAnthroInput in = gd_anthro_default_input;
  in.body_mass = 67.2;
  in.thigh_length = lt;
  in.shank_length = ls;
  gdModel m;
  GD_CHECK(gd_anthro_model(&m, &in, err, sizeof err) == GD_OK);
  m.gravity = 9.81;
  gd_model_finalize(&m, NULL, 0);
  const double rate = 100.0;
  for (int pass = 0; pass < 4; pass++) {
    const double fc = pass % 2 == 0 ? 5.0 : 6.0;
    const int moving = pass < 2; /* hip acceleration from GTRO, or a fixed hip */
    /* hip (GTRO) acceleration, zero-lag at the same cut-off */
    double hx[301], hy[301], w[301], ax[301], ay[301];
    GD_CHECK(gd_filter_zerolag(hx, mk[0], n, GD_LOWPASS, 2, fc, rate) == GD_OK);
    GD_CHECK(gd_filter_zerolag(hy, mk[1], n, GD_LOWPASS, 2, fc, rate) == GD_OK);
    gd_filter_derivative(w, t, hx, n);
    gd_filter_derivative(ax, t, w, n);
    gd_filter_derivative(w, t, hy, n);
    gd_filter_derivative(ay, t, w, n);
    gdTrialSettings set = gd_trial_default_settings;
    set.cutoff_hz = fc;
    gdTrialInputs hin = {ax, ay, NULL};
    if (!moving) hin.hip_acc_x = hin.hip_acc_y = NULL;
    gdTrial tr;
    GD_CHECK_MSG(gd_trial_inverse(&tr, &m, &set, n, t, qt, qs, &hin, err, sizeof err) == GD_OK,
                 "%s", err);
    if (tr.n != n) continue;
    /* the independent three-segment Newton-Euler on the same filtered markers */
    for (int c = 0; c < 10; c++) {
      gd_filter_zerolag(fp[c], mk[c], n, GD_LOWPASS, 2, fc, rate);
      gd_filter_derivative(fv[c], t, fp[c], n);
      gd_filter_derivative(fa[c], t, fv[c], n);
    }
    const double win[2][2] = {{7.99, 8.41}, {9.18, 9.60}};
    for (int s = 0; s < 2; s++) {
      double a[6][64];
      size_t k = 0;
      double dk = 0;
      for (size_t i = 0; i < n && k < 64; i++) {
        if (t[i] < win[s][0] - 1e-9 || t[i] > win[s][1] + 1e-9) continue;
        a[0][k] = tr.tau_knee[i];
        a[1][k] = rk[i] * 67.2;
        a[2][k] = tr.tau_hip[i];
        a[3][k] = rh[i] * 67.2;
        a[4][k] = ne_knee(fp, fv, fa, i, 67.2);
        a[5][k] = ne_hip(fp, fv, fa, i, 67.2);
        dk = fmax(dk, fabs(tr.knee[i] - rka[i]));
        if (getenv("GD_TRIAL_VERBOSE") && pass == 0)
          printf("  t %.2f knee %7.2f ref %7.2f | hip %7.2f ref %7.2f | kang %6.1f ref %6.1f | "
                 "krate %6.2f ref %6.2f | hrate %6.2f ref %6.2f\n", t[i],
                 tr.tau_knee[i], rk[i] * 67.2, tr.tau_hip[i], rh[i] * 67.2, tr.knee[i] * 180 / PI,
                 rka[i] * 180 / PI, tr.qdt[i] + tr.qds[i], gd_table_column(ref, "knee_angvel_rad_s")[i],
                 tr.qdt[i], gd_table_column(ref, "hip_angvel_rad_s")[i]);
        k++;
      }
      double r, rms, peak, r2, rms2, peak2, ri, rmsi, peaki;
      compare(a[0], a[1], k, &r, &rms, &peak);
      compare(a[2], a[3], k, &r2, &rms2, &peak2);
      /* interior: 4 samples off each end, where the reference's filtered
         force-plate data leak into the swing */
      compare(a[0] + 4, a[1] + 4, k - 8, &ri, &rmsi, &peaki);
      double rn, rmsn, peakn, rr, rmsr, peakr;
      compare(a[0], a[4], k, &rn, &rmsn, &peakn);
      compare(a[1], a[4], k, &rr, &rmsr, &peakr);
      double rnh, rmsnh, peaknh, rrh, rmsrh, peakrh;
      compare(a[2], a[5], k, &rnh, &rmsnh, &peaknh);
      compare(a[3], a[5], k, &rrh, &rmsrh, &peakrh);
      printf("GTK subject 7 swing %.2f-%.2f s, %g Hz, %s hip (%zu samples, Winter 67.2 kg, lt %.3f ls %.3f m): "
             "knee r = %.3f RMS %.2f N m (%.0f %% of %.1f); hip r = %.3f RMS %.2f N m (%.0f %% of "
             "%.1f); knee angle vs reference max %.2f deg; interior knee r = %.3f RMS %.2f N m\n",
             win[s][0], win[s][1], fc, moving ? "moving" : "fixed", k, lt, ls, r, rms, 100 * rms / peak, peak, r2, rms2,
             100 * rms2 / peak2, peak2, dk / PI * 180, ri, rmsi);
      printf("    3-segment Newton-Euler (foot separate) on the same markers: vs gaitdyn knee r = %.3f "
             "RMS %.2f N m, hip r = %.3f RMS %.2f N m; vs reference knee r = %.3f RMS %.2f N m, "
             "hip r = %.3f RMS %.2f N m\n",
             rn, rmsn, rnh, rmsnh, rr, rmsr, rrh, rmsrh);
      if (moving) {
        GD_CHECK_MSG(rnh >= 0.95, "Newton-Euler vs two-link hip r %.3f", rnh);
        GD_CHECK_MSG(rn >= 0.98, "Newton-Euler vs two-link knee r %.3f", rn);
        GD_CHECK_MSG(rmsn <= 0.15 * peakn, "Newton-Euler vs two-link knee RMS %.2f of %.2f", rmsn,
                     peakn);
      }
      GD_CHECK_MSG(r >= 0.85, "GTK knee correlation %.3f", r);
      GD_CHECK_MSG(ri >= 0.9, "GTK knee correlation (interior) %.3f", ri);
      GD_CHECK_MSG(dk < 5 * PI / 180, "knee angle differs from the reference by %.2f deg",
                   dk / PI * 180);
    }
    gd_trial_free(&tr);
  }
  gd_table_free(raw);
  gd_table_free(ref);
}

int main(void) {
  if (gd_test_data()) {
    test_opensim();
    test_gtk();
  } else {
    printf("real-data checks skipped: ../shared/data not found\n");
  }
  test_exact();
  test_paper_eq16();
  test_filtered();
  test_joints();
  test_bad();
  test_alloc();
  return gd_test_result();
}
