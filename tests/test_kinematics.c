/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests of src/core/kinematics.c: analytic poses, analytic rates against finite
 * differences, α and ψ against the ankle position, inverse kinematics round
 * trip, angle conversions, and the OpenSim signs on the subject01 left swing. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/core/kinematics.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/preset.h"
#include "test.h"

#define PI 3.14159265358979323846

static gdModel model(void) {
  gdModel m;
  gd_model_init(&m);
  m.thigh = (gdSegment){8.0, 0.42, 0.18, 0.14};
  m.shank = (gdSegment){3.5, 0.45, 0.25, 0.06};
  gd_model_finalize(&m, NULL, 0);
  return m;
}

/* straight vertical leg, straight inclined leg, right-angle knee */
static void test_analytic(void) {
  gdModel m = model();
  gdLeg k;
  double q[2] = {0, 0};
  GD_CHECK(gd_kinematics_leg(&k, &m, q, NULL) == GD_OK);
  GD_CHECK_NEAR(k.knee[0], 0, 1e-15);
  GD_CHECK_NEAR(k.knee[1], -0.42, 1e-15);
  GD_CHECK_NEAR(k.ankle[1], -0.87, 1e-15);
  GD_CHECK_NEAR(k.length, 0.87, 1e-15);
  GD_CHECK_NEAR(k.phi, 0, 1e-15);
  GD_CHECK_NEAR(k.alpha, PI / 2, 1e-15);
  GD_CHECK_NEAR(k.com[1], -(8.0 * 0.18 + 3.5 * (0.42 + 0.25)) / 11.5, 1e-15);
  /* straight leg swung forward 30°: θs = −30° */
  q[0] = PI / 6;
  q[1] = -PI / 6;
  GD_CHECK(gd_kinematics_leg(&k, &m, q, NULL) == GD_OK);
  GD_CHECK_NEAR(k.knee_angle, 0, 1e-15);
  GD_CHECK_NEAR(k.ankle[0], 0.87 * 0.5, 1e-15);
  GD_CHECK_NEAR(k.ankle[1], -0.87 * sqrt(3) / 2, 1e-15);
  GD_CHECK_NEAR(k.leg_line, PI / 6, 1e-15);
  GD_CHECK_NEAR(k.alpha, PI / 3, 1e-15);
  /* thigh vertical, knee at 90°: shank horizontal pointing backward */
  q[0] = 0;
  q[1] = PI / 2;
  GD_CHECK(gd_kinematics_leg(&k, &m, q, NULL) == GD_OK);
  GD_CHECK_NEAR(k.ankle[0], -0.45, 1e-15);
  GD_CHECK_NEAR(k.ankle[1], -0.42, 1e-15);
  GD_CHECK_NEAR(k.length, hypot(0.42, 0.45), 1e-15);
  GD_CHECK_NEAR(k.phi, atan2(0.45, 0.42), 1e-15);
  GD_CHECK_NEAR(k.leg_line, -atan2(0.45, 0.42), 1e-15);
  /* φ by atan2 also beyond 90° of knee flexion (the asin form cannot) */
  double len, phi;
  gd_kinematics_triangle(&len, &phi, 0.3, 0.5, 2.5);
  GD_CHECK(phi > PI / 2);
  GD_CHECK_NEAR(len, sqrt(0.09 + 0.25 + 0.3 * cos(2.5)), 1e-15);
  /* sine rule of eq. 3.1-3.5: sin(θk − φ)/lt = sin φ/ls (the angle at the ankle is θk − φ) */
  gd_kinematics_triangle(&len, &phi, 0.42, 0.45, 1.1);
  GD_CHECK_NEAR(sin(PI - 1.1) / len, sin(phi) / 0.45, 1e-14);
  GD_CHECK_NEAR(sin(1.1 - phi) / 0.42, sin(phi) / 0.45, 1e-14);
  /* ankle on the hip: lt = ls at θk = π */
  gdModel e = m;
  e.shank.length = e.thigh.length;
  q[0] = 0.3;
  q[1] = PI - 0.3;
  GD_CHECK(gd_kinematics_leg(&k, &e, q, NULL) == GD_ERR_DOMAIN);
  q[0] = NAN;
  GD_CHECK(gd_kinematics_leg(&k, &m, q, NULL) == GD_ERR_NONFINITE);
}

/* analytic rates equal central differences along a smooth trajectory */
static void test_rates(void) {
  gdModel m = model();
  const double h = 1e-6;
  for (int i = 0; i < 200; i++) {
    double t = i * 0.01;
    double q[2] = {0.5 * sin(2.1 * t) + 0.1, 0.7 * cos(1.3 * t + 0.2) + 0.4};
    double qd[2] = {0.5 * 2.1 * cos(2.1 * t), -0.7 * 1.3 * sin(1.3 * t + 0.2)};
    double qp[2] = {q[0] + h * qd[0], q[1] + h * qd[1]};
    double qm[2] = {q[0] - h * qd[0], q[1] - h * qd[1]};
    gdLeg k, kp, km;
    GD_CHECK(gd_kinematics_leg(&k, &m, q, qd) == GD_OK);
    gd_kinematics_leg(&kp, &m, qp, NULL);
    gd_kinematics_leg(&km, &m, qm, NULL);
    const double tol = 1e-7;
    for (int j = 0; j < 2; j++) {
      GD_CHECK_NEAR(k.knee_vel[j], (kp.knee[j] - km.knee[j]) / (2 * h), tol);
      GD_CHECK_NEAR(k.ankle_vel[j], (kp.ankle[j] - km.ankle[j]) / (2 * h), tol);
      GD_CHECK_NEAR(k.com_thigh_vel[j], (kp.com_thigh[j] - km.com_thigh[j]) / (2 * h), tol);
      GD_CHECK_NEAR(k.com_shank_vel[j], (kp.com_shank[j] - km.com_shank[j]) / (2 * h), tol);
      GD_CHECK_NEAR(k.com_vel[j], (kp.com[j] - km.com[j]) / (2 * h), tol);
    }
    GD_CHECK_NEAR(k.knee_rate, (kp.knee_angle - km.knee_angle) / (2 * h), tol);
    GD_CHECK_NEAR(k.length_rate, (kp.length - km.length) / (2 * h), tol);
    GD_CHECK_NEAR(k.phi_rate, (kp.phi - km.phi) / (2 * h), tol);
    GD_CHECK_NEAR(k.leg_line_rate, (kp.leg_line - km.leg_line) / (2 * h), tol);
    GD_CHECK_NEAR(k.alpha_rate, (kp.alpha - km.alpha) / (2 * h), tol);
    /* L̇ is the radial ankle velocity, ψ̇ L the tangential one */
    GD_CHECK_NEAR(k.length_rate,
                  (k.ankle[0] * k.ankle_vel[0] + k.ankle[1] * k.ankle_vel[1]) / k.length, 1e-12);
    GD_CHECK_NEAR(k.leg_line_rate * k.length * k.length,
                  -k.ankle[1] * k.ankle_vel[0] + k.ankle[0] * k.ankle_vel[1], 1e-12);
  }
}

/* α, ψ and L agree with the ankle position for all angles; IK round trip */
static void test_consistency(void) {
  gdModel m = model();
  int n = 0;
  for (double tt = -1.0; tt <= 1.2; tt += 0.05) {
    for (double kk = -0.15; kk <= 2.4; kk += 0.05) {
      double q[2] = {tt, kk - tt};
      gdLeg k;
      GD_CHECK(gd_kinematics_leg(&k, &m, q, NULL) == GD_OK);
      GD_CHECK_NEAR(k.length, hypot(k.ankle[0], k.ankle[1]), 1e-14);
      GD_CHECK_NEAR(k.leg_line, atan2(k.ankle[0], -k.ankle[1]), 1e-13);
      GD_CHECK_NEAR(remainder(k.alpha - atan2(-k.ankle[1], k.ankle[0]), 2 * PI), 0, 1e-13);
      GD_CHECK_NEAR(gd_kinematics_thigh_from_knee(&m, kk, k.leg_line), tt, 1e-13);
      if (kk >= 0) {
        double r[2];
        GD_CHECK(gd_kinematics_ik(r, &m, k.ankle) == GD_OK);
        GD_CHECK_NEAR(r[0], q[0], 1e-7);
        GD_CHECK_NEAR(r[1], q[1], 1e-7);
      }
      n++;
    }
  }
  GD_CHECK(n > 1000);
  double far[2] = {0.0, -0.9}, r[2];
  GD_CHECK(gd_kinematics_ik(r, &m, far) == GD_ERR_DOMAIN);
  double near_[2] = {0.0, -0.01};
  GD_CHECK(gd_kinematics_ik(r, &m, near_) == GD_ERR_DOMAIN);
}

static void test_conversions(void) {
  double q[2], hip, knee;
  gd_kinematics_from_joints(q, 0.3, 0.5, 0.1);
  GD_CHECK_NEAR(q[0], 0.4, 1e-15);
  GD_CHECK_NEAR(q[1], 0.1, 1e-15);
  gd_kinematics_to_joints(&hip, &knee, q, 0.1);
  GD_CHECK_NEAR(hip, 0.3, 1e-15);
  GD_CHECK_NEAR(knee, 0.5, 1e-15);
  /* OpenSim: knee_angle negative in flexion */
  gd_kinematics_from_opensim(q, 0.1, 0.3, -0.5);
  GD_CHECK_NEAR(q[0], 0.4, 1e-15);
  GD_CHECK_NEAR(q[0] + q[1], 0.5, 1e-15);
  gd_kinematics_to_opensim(&hip, &knee, q, 0.1);
  GD_CHECK_NEAR(hip, 0.3, 1e-15);
  GD_CHECK_NEAR(knee, -0.5, 1e-15);
}

/* read time, pelvis_tilt, hip_flexion_l, knee_angle_l (deg) of the IK file */
static int read_ik(const char* path, double* t, double* tilt, double* hip, double* knee, int max) {
  FILE* f = fopen(path, "r");
  if (!f) return -1;
  char line[8192];
  int col_t = -1, col_p = -1, col_h = -1, col_k = -1, n = 0, header = 1;
  while (fgets(line, sizeof line, f)) {
    if (header) {
      if (!strncmp(line, "endheader", 9)) header = 0;
      continue;
    }
    if (col_t < 0) {
      int c = 0;
      for (char* tok = strtok(line, "\t\r\n"); tok; tok = strtok(NULL, "\t\r\n"), c++) {
        if (!strcmp(tok, "time")) col_t = c;
        if (!strcmp(tok, "pelvis_tilt")) col_p = c;
        if (!strcmp(tok, "hip_flexion_l")) col_h = c;
        if (!strcmp(tok, "knee_angle_l")) col_k = c;
      }
      continue;
    }
    if (n >= max) break;
    int c = 0;
    for (char* tok = strtok(line, " \t\r\n"); tok; tok = strtok(NULL, " \t\r\n"), c++) {
      double v = atof(tok);
      if (c == col_t) t[n] = v;
      if (c == col_p) tilt[n] = v;
      if (c == col_h) hip[n] = v;
      if (c == col_k) knee[n] = v;
    }
    n++;
  }
  fclose(f);
  return col_k >= 0 && col_h >= 0 && col_p >= 0 ? n : -1;
}

/* OpenSim signs on real data: in the left swing (0.80-1.24 s) the knee flexes
   to about 60° (θk > 0), the thigh swings forward (θt rises by > 25°), and
   the ankle travels forward relative to the hip by more than 0.5 m */
static int test_opensim_signs(void) {
  if (!gd_test_data()) return 0;
  double t[128], tilt[128], hip[128], knee[128];
  int n = read_ik(gd_test_path("opensim-gait2354-subject01/OutputReference/subject01_walk1_ik.mot"),
                  t, tilt, hip, knee, 128);
  GD_CHECK(n == 73);
  if (n != 73) return 0;
  gdModel m;
  gd_model_preset(&m, "winter75", NULL, 0);
  double kmax = -10, tmin = 10, tmax = -10, xmin = 10, xmax = -10;
  for (int i = 0; i < n; i++) {
    if (t[i] < 0.80 || t[i] > 1.24) continue;
    double q[2];
    const double d = PI / 180;
    gd_kinematics_from_opensim(q, tilt[i] * d, hip[i] * d, knee[i] * d);
    gdLeg k;
    GD_CHECK(gd_kinematics_leg(&k, &m, q, NULL) == GD_OK);
    kmax = fmax(kmax, k.knee_angle);
    tmin = fmin(tmin, q[0]);
    tmax = fmax(tmax, q[0]);
    xmin = fmin(xmin, k.ankle[0]);
    xmax = fmax(xmax, k.ankle[0]);
    GD_CHECK(k.knee_angle > -0.1);
  }
  GD_CHECK_MSG(kmax > 50 * PI / 180 && kmax < 75 * PI / 180, "peak swing knee flexion %g deg",
               kmax * 180 / PI);
  GD_CHECK_MSG(tmax - tmin > 25 * PI / 180, "thigh excursion %g deg", (tmax - tmin) * 180 / PI);
  GD_CHECK_MSG(xmax - xmin > 0.5, "ankle travel %g m", xmax - xmin);
  printf("subject01 left swing: peak knee flexion %.1f deg, thigh %.1f..%.1f deg, ankle x %.3f..%.3f m\n",
         kmax * 180 / PI, tmin * 180 / PI, tmax * 180 / PI, xmin, xmax);
  return 0;
}

int main(void) {
  test_analytic();
  test_rates();
  test_consistency();
  test_conversions();
  test_opensim_signs();
  return gd_test_result();
}
