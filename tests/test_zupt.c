/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests for src/gyro/zupt.c: stride length of a foot IMU by zero-velocity
 * updates. Exact: a synthetic foot that rests, rolls, lifts, pitches and
 * lands a known distance ahead, in an arbitrary mounting, with and without a
 * gyroscope/accelerometer bias. Real: gaitmap subject 5047's foot IMUs
 * against the motion-capture heel marker (57 strides, 2 x 20 m with a turn). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/io/io.h"
#include "gaitdyn/gyro/virtual_imu.h"
#include "gaitdyn/gyro/zupt.h"
#include "test.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define G 9.80665

/* one synthetic stride sequence at rate fs: 0.5 s still, then per stride
 * 0.7 s of motion and 0.5 s still. With s = phase of the motion (0..1):
 * forward x = L·(s − sin 2πs / 2π), up z = h·sin⁴ πs (h = 0.1 m), pitch
 * θ = 0.3·(1 − cos 2πs) rad about y: positions, rates and accelerations
 * start and end at rest, smoothly. The sensor frame is the foot frame turned
 * by the mounting M. Writes gyr/acc (plus constant biases), the strides
 * (stance = the still part), returns n. */
static size_t make_foot(double* gyr, double* acc, size_t cap, double fs, int strides, double L,
                        const double M[9], const double gbias[3], const double abias[3],
                        gdStride* st) {
  const double h = 0.1;
  size_t n = (size_t)((0.5 + strides * 1.2) * fs) + 1;
  if (n > cap) n = cap;
  for (size_t i = 0; i < n; i++) {
    double tt = (double)i / fs - 0.5, ax = 0, az = 0, th = 0, dth = 0;
    int k = tt < 0 ? -1 : (int)(tt / 1.2);
    double u = tt - 1.2 * k;
    if (k >= 0 && k < strides && u < 0.7) {
      double s = u / 0.7, ds = 1 / 0.7, sp = sin(M_PI * s), cp = cos(M_PI * s);
      ax = L * 2 * M_PI * sin(2 * M_PI * s) * ds * ds;
      az = h * 4 * M_PI * M_PI * (3 * sp * sp * cp * cp - sp * sp * sp * sp) * ds * ds;
      th = 0.3 * (1 - cos(2 * M_PI * s));
      dth = 0.3 * 2 * M_PI * sin(2 * M_PI * s) * ds;
    }
    /* world-from-foot rotation: pitch th about y; specific force a + g·up */
    double c = cos(th), sn = sin(th);
    double Rw[9] = {c, 0, sn, 0, 1, 0, -sn, 0, c};
    double fw[3] = {ax, 0, az + G}, ff[3], wf[3] = {0, dth, 0};
    for (int r = 0; r < 3; r++) ff[r] = Rw[r] * fw[0] + Rw[3 + r] * fw[1] + Rw[6 + r] * fw[2];
    for (int r = 0; r < 3; r++) {
      gyr[3 * i + r] = M[3 * r] * wf[0] + M[3 * r + 1] * wf[1] + M[3 * r + 2] * wf[2] + gbias[r];
      acc[3 * i + r] = M[3 * r] * ff[0] + M[3 * r + 1] * ff[1] + M[3 * r + 2] * ff[2] + abias[r];
    }
  }
  /* stance k: from the landing of motion k-1 (or 0.2 s) to the lift of motion k */
  for (int k = 0; k < strides; k++) {
    memset(&st[k], 0, sizeof st[k]);
    st[k].hs_time = k == 0 ? 0.2 : 0.5 + 1.2 * (k - 1) + 0.7 + 0.02;
    st[k].to_time = 0.5 + 1.2 * k - 0.02;
    st[k].ms_time = NAN;
    st[k].next_hs_time = 0.5 + 1.2 * k + 0.7 + 0.02;
  }
  return n;
}

static void test_exact(void) {
  enum { CAP = 20000 };
  static double gyr[3 * CAP], acc[3 * CAP];
  gdStride st[8];
  gdZuptStride r[8];
  double M[9];
  double v[3] = {0.7, -1.9, 2.4};
  gd_virtual_imu_rotation(M, v);
  double zero[3] = {0, 0, 0};
  for (int rate = 0; rate < 2; rate++) {
    double fs = rate ? 204.8 : 100.0;
    size_t n = make_foot(gyr, acc, CAP, fs, 5, 1.30, M, zero, zero, st);
    /* the last stride has no next stance in st[] beyond index 4: add a stance after it */
    GD_CHECK_EQ_INT(gd_zupt_strides(r, st, 5, gyr, acc, n, 0.0, fs, NULL), GD_OK);
    double worst = 0;
    int got = 0;
    for (int k = 0; k < 5; k++) {
      if (!isfinite(r[k].length)) continue;
      got++;
      worst = fmax(worst, fabs(r[k].length - 1.30));
      GD_CHECK_NEAR(r[k].height, 0.0, 2e-3);
    }
    printf(
        "exact foot at %.1f Hz, mounted arbitrarily: %d strides, worst |error| %.2e m of 1.30 m\n",
        fs, got, worst);
    GD_CHECK_EQ_INT(got, 4); /* the fifth stride has no next stance */
    GD_CHECK(worst < 1e-3 * 1.30);
  }
  /* with a constant gyroscope bias (0.5 deg/s) and accelerometer bias (0.05 m/s^2): the
   * de-drift keeps the error small */
  double gb[3] = {0.5 * M_PI / 180, -0.3 * M_PI / 180, 0.2 * M_PI / 180},
         ab[3] = {0.05, -0.03, 0.04};
  size_t n = make_foot(gyr, acc, CAP, 100.0, 5, 1.30, M, gb, ab, st);
  GD_CHECK_EQ_INT(gd_zupt_strides(r, st, 5, gyr, acc, n, 0.0, 100.0, NULL), GD_OK);
  double worst = 0;
  for (int k = 0; k < 4; k++) worst = fmax(worst, fabs(r[k].length - 1.30));
  printf("with gyro bias 0.6 deg/s and acc bias 0.07 m/s^2: worst |error| %.4f m\n", worst);
  GD_CHECK(worst < 0.01 * 1.30);
  /* bad input */
  GD_CHECK_EQ_INT(gd_zupt_strides(NULL, st, 5, gyr, acc, n, 0.0, 100.0, NULL), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_zupt_strides(r, st, 5, gyr, acc, n, 0.0, 0.0, NULL), GD_ERR_ARG);
  acc[3 * 300] = NAN;
  GD_CHECK_EQ_INT(gd_zupt_strides(r, st, 5, gyr, acc, n, 0.0, 100.0, NULL), GD_ERR_NONFINITE);
}

/* the real foot IMUs: strides from the data set's mocap events (HS = pre_ic,
 * TO = tc, next HS = ic of each gaitmap stride), truth = the horizontal
 * displacement of the heel marker (FCC, mm, 100 Hz, synchronised) between
 * the two zero-velocity instants the integration used */
static void test_gaitmap(void) {
  if (!gd_test_data()) {
    printf("SKIP gaitmap: ../shared/data not found\n");
    return;
  }
  const double fs = 204.8;
  char err[512] = "";
  gdCsvOptions co = gd_csv_default_options;
  co.header_rows = 2;
  gdTable *imu = NULL, *mc = NULL;
  GD_CHECK_EQ_INT(gd_csv_read(gd_test_path("gaitmap-foot-imu-mocap-5047/imu_sample.csv"), &co, &imu,
                              err, sizeof err),
                  GD_OK);
  GD_CHECK_EQ_INT(gd_csv_read(gd_test_path("gaitmap-foot-imu-mocap-5047/mocap_sample.csv"), &co,
                              &mc, err, sizeof err),
                  GD_OK);
  FILE* f = fopen(gd_test_path("gaitmap-foot-imu-mocap-5047/stride_events_sample.csv"), "r");
  GD_CHECK(imu && mc && f);
  if (!imu || !mc || !f) {
    if (f) fclose(f);
    gd_table_free(imu), gd_table_free(mc);
    return;
  }
  static gdStride st[2][64];
  int ns[2] = {0, 0};
  char line[512];
  if (!fgets(line, sizeof line, f)) line[0] = 0;
  while (fgets(line, sizeof line, f)) {
    int id;
    char foot[16];
    double a, b, ic, tc, mv, pre;
    if (sscanf(line, "%d,%15[^,],%lf,%lf,%lf,%lf,%lf,%lf", &id, foot, &a, &b, &ic, &tc, &mv,
               &pre) != 8)
      continue;
    int sd = !strcmp(foot, "right");
    if (ns[sd] >= 64) continue;
    gdStride* x = &st[sd][ns[sd]++];
    memset(x, 0, sizeof *x);
    x->hs_time = pre / fs, x->to_time = tc / fs, x->next_hs_time = ic / fs, x->ms_time = NAN;
  }
  fclose(f);
  size_t n = imu->nrows, nm = mc->nrows;
  static double gyr[3 * 8192], acc[3 * 8192];
  double sum2 = 0, sum = 0, vsum2 = 0;
  int cnt = 0, nturn = 0;
  for (int sd = 0; sd < 2; sd++) {
    const char* nm_s = sd ? "right_sensor" : "left_sensor";
    for (int k = 0; k < 3; k++) {
      char a[64], g[64];
      snprintf(a, sizeof a, "%s_acc_%c", nm_s, 'x' + k);
      snprintf(g, sizeof g, "%s_gyr_%c", nm_s, 'x' + k);
      const double *ca = gd_table_column(imu, a), *cg = gd_table_column(imu, g);
      GD_CHECK(ca && cg);
      for (size_t i = 0; i < n && ca && cg; i++)
        acc[3 * i + k] = ca[i], gyr[3 * i + k] = cg[i] * M_PI / 180.0;
    }
    gdZuptStride r[64];
    GD_CHECK_EQ_INT(gd_zupt_strides(r, st[sd], (size_t)ns[sd], gyr, acc, n, 0.0, fs, NULL), GD_OK);
    const char* heel = sd ? "R_FCC" : "L_FCC";
    char hx[32], hy[32];
    snprintf(hx, sizeof hx, "%s_x", heel);
    snprintf(hy, sizeof hy, "%s_y", heel);
    const double *px = gd_table_column(mc, hx), *py = gd_table_column(mc, hy);
    GD_CHECK(px && py);
    for (int j = 0; j < ns[sd] && px && py; j++) {
      if (!isfinite(r[j].length)) continue;
      /* the heel at the two instants (linear interpolation at 100 Hz) */
      double pos[2][2];
      int ok = 1;
      for (int e = 0; e < 2; e++) {
        double t = (e ? r[j].zv_end : r[j].zv_start) * 100.0;
        size_t i0 = (size_t)floor(t);
        if (i0 + 1 >= nm) ok = 0;
        if (!ok) break;
        double w = t - (double)i0;
        pos[e][0] = px[i0] + w * (px[i0 + 1] - px[i0]);
        pos[e][1] = py[i0] + w * (py[i0 + 1] - py[i0]);
      }
      if (!ok || !isfinite(pos[0][0] + pos[1][0] + pos[0][1] + pos[1][1])) continue;
      double truth = 1e-3 * hypot(pos[1][0] - pos[0][0], pos[1][1] - pos[0][1]);
      double T = r[j].zv_end - r[j].zv_start, e = r[j].length - truth;
      if (getenv("GD_ZUPT_VERBOSE"))
        printf(
            "  %s %.2f-%.2f s: %.3f vs %.3f m (%+.1f %%), end v %.2f m/s, tilt %.1f deg, heading "
            "%+.0f deg\n",
            sd ? "R" : "L", r[j].zv_start, r[j].zv_end, r[j].length, truth, 100 * e / truth,
            r[j].end_velocity, r[j].tilt * 180 / M_PI, r[j].heading_change * 180 / M_PI);

      /* straight walking only: a turn stride is a foot turning about its heel (the sensor's path is
       * not the heel's) */
      if (fabs(r[j].heading_change) > 20.0 * M_PI / 180) {
        nturn++;
        continue;
      }
      sum2 += e * e / (truth * truth), sum += e / truth, cnt++;
      vsum2 += (r[j].velocity - truth / T) * (r[j].velocity - truth / T);
    }
  }
  double rms = sqrt(sum2 / cnt), mean = sum / cnt, vrms = sqrt(vsum2 / cnt);
  printf(
      "gaitmap foot IMUs: %d straight strides (%d turn strides left out), stride length RMS error "
      "%.2f %% "
      "(mean %+.2f %%), velocity RMS %.3f m/s against the mocap heel marker\n",
      cnt, nturn, 100 * rms, 100 * mean, vrms);
  /* measured when this was written: 3.43 % RMS (mean -1.2 %), 0.043 m/s, on 51 straight
   * strides; the exact synthetic foot above is within 0.06 %, so what remains is the sensor's
   * (docs/gyro.md §3.2) */
  GD_CHECK(cnt >= 50);
  GD_CHECK_MSG(rms < 0.04, "RMS %.2f %%", 100 * rms);
  GD_CHECK_MSG(vrms < 0.05, "velocity RMS %.3f m/s", vrms);
  gd_table_free(imu);
  gd_table_free(mc);
}

int main(void) {
  test_exact();
  test_gaitmap();
  return gd_test_result();
}
