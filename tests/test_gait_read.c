/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gd_gait_read_csv: a gyroscope CSV into a ready gdGaitInput. Units (deg/s
 * and rad/s give the same rad/s), duplicated and unknown columns, NaN gaps
 * (short ones interpolated to the exact linear value, long ones refused with
 * their line and column), uneven time resampled onto the exact linear signal,
 * a given rate, the given axis and its flip, too short recordings, the header
 * probe; every error names the file and the line. End to end: the synthetic
 * walker's gyroscopes through the file give its exact stride length (1 %). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_read.h"
#include "gaitdyn/gyro/spatial.h"
#include "gaitdyn/gyro/synth.h"
#include "test.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static char path_buf[2048];

/* write text to GD_TEST_TMPDIR/name; returns the path */
static const char* put(const char* name, const char* text) {
  snprintf(path_buf, sizeof path_buf, "%s/%s", GD_TEST_TMPDIR, name);
  FILE* f = fopen(path_buf, "w");
  if (!f) return path_buf;
  fputs(text, f);
  fclose(f);
  return path_buf;
}

/* a recording of n rows at rate hz: time_s (every 5th stamp late by jitter) and a
 * right shank x (linear ramp a + b·t, in unit) and y (a / 2) */
static const char* make_ramp(const char* name, size_t n, double hz, int with_time, double jitter,
                             const char* unit, double a, double b) {
  static char text[1 << 20];
  size_t k = 0;
  k += (size_t)snprintf(text + k, sizeof text - k, "%sright_shank_gyr_x_%s,right_shank_gyr_y_%s\n",
                        with_time ? "time_s," : "", unit, unit);
  for (size_t i = 0; i < n && k < sizeof text - 100; i++) {
    double t = (double)i / hz + (i > 0 && i + 1 < n && i % 5 == 0 ? jitter : 0.0);
    if (with_time) k += (size_t)snprintf(text + k, sizeof text - k, "%.6f,", t);
    k += (size_t)snprintf(text + k, sizeof text - k, "%.9f,%.9f\n", a + b * t, 0.5 * a);
  }
  return put(name, text);
}

static void test_units(void) {
  gdGaitRecording d, r;
  char err[512] = "";
  GD_CHECK(gd_gait_read_csv(&d, make_ramp("u_dps.csv", 300, 100, 1, 0, "dps", 10, 20), NULL, err, sizeof err) ==
           GD_OK);
  GD_CHECK(gd_gait_read_csv(&r, make_ramp("u_rad.csv", 300, 100, 1, 0, "rad_s", 10 * M_PI / 180, 20 * M_PI / 180),
                            NULL, err, sizeof err) == GD_OK);
  GD_CHECK(d.in.n == 300 && r.in.n == 300 && d.rows == 300);
  GD_CHECK_NEAR(d.in.rate_hz, 100.0, 1e-9);
  GD_CHECK(!d.resampled);
  /* one sensor, two axes, z held at zero; the input points at the owned arrays */
  GD_CHECK(d.in.gyro[1][GD_SHANK] == d.gyro[1][GD_SHANK] && d.gyro[1][GD_SHANK]);
  GD_CHECK(!d.in.gyro[0][GD_SHANK] && !d.in.gyro[1][GD_THIGH] && !d.in.gyro[0][GD_THIGH]);
  GD_CHECK_EQ_INT(d.in.naxes[1][GD_SHANK], 2);
  double maxdiff = 0;
  for (size_t i = 0; i < 300; i++) {
    for (int k = 0; k < 3; k++) maxdiff = fmax(maxdiff, fabs(d.gyro[1][1][3 * i + k] - r.gyro[1][1][3 * i + k]));
    GD_CHECK(d.gyro[1][1][3 * i + 2] == 0.0);
  }
  GD_CHECK_MSG(maxdiff < 1e-8, "deg/s and rad/s differ by %g rad/s", maxdiff);
  /* 10 + 20 t deg/s at t = 1 s */
  GD_CHECK_NEAR(d.gyro[1][1][3 * 100], 30.0 * M_PI / 180.0, 1e-9);
  GD_CHECK_NEAR(d.gyro[1][1][3 * 100 + 1], 5.0 * M_PI / 180.0, 1e-12);
  gd_gait_recording_free(&d);
  gd_gait_recording_free(&r);
  GD_CHECK(d.gyro[1][1] == NULL && d.in.n == 0);
}

/* the reading progress reaches the caller through gdGaitReadOptions */
static void count_progress(void* user, double f, const char* stage) {
  double* last = user;
  GD_CHECK(f >= last[0] && !strcmp(stage, "reading"));
  last[0] = f;
  last[1] += 1.0;
}

static void test_progress(void) {
  gdGaitRecording d;
  char err[512] = "";
  double log[2] = {0.0, 0.0}; /* last fraction, calls */
  gdGaitReadOptions o = gd_gait_read_default_options;
  o.progress = count_progress;
  o.progress_user = log;
  GD_CHECK_EQ_INT(gd_gait_read_csv(&d, make_ramp("p.csv", 3000, 100, 1, 0, "dps", 10, 20), &o, err, sizeof err),
                  GD_OK);
  GD_CHECK_MSG(log[0] == 1.0 && log[1] > 100, "last %g after %g calls", log[0], log[1]);
  gd_gait_recording_free(&d);
}

static void test_column_errors(void) {
  gdGaitRecording r;
  char err[512] = "";
  const char* p = put("dup.csv", "time_s,right_shank_gyr_x_dps,right_shank_gyr_x_rad_s\n0,1,1\n0.01,2,2\n");
  GD_CHECK(gd_gait_read_csv(&r, p, NULL, err, sizeof err) == GD_ERR_FORMAT);
  GD_CHECK_MSG(strstr(err, "dup.csv:1: column 'right_shank_gyr_x_rad_s': right shank axis x given twice") != NULL,
               "%s", err);
  GD_CHECK(r.gyro[1][1] == NULL);

  p = put("unit.csv", "time_s,left_thigh_gyr_z_rpm,right_shank_gyr_y_dps\n0,1,1\n0.01,2,2\n");
  GD_CHECK(gd_gait_read_csv(&r, p, NULL, err, sizeof err) == GD_ERR_UNITS);
  GD_CHECK_MSG(strstr(err, "unit.csv:1: column 'left_thigh_gyr_z_rpm': unknown unit 'rpm' (expected dps or rad_s)"),
               "%s", err);

  /* feet beside thighs and shanks: every channel lands in its sensor and axis (the
   * channels are packed by the sensors present) */
  {
    char text[1 << 16];
    size_t k = (size_t)snprintf(text, sizeof text,
                                "time_s,left_foot_gyr_y_dps,right_shank_gyr_x_dps,right_thigh_gyr_z_rad_s,"
                                "left_foot_acc_z_m_s2,right_foot_gyr_x_dps,left_foot_gyr_z_dps\n");
    for (int i = 0; i < 300 && k < sizeof text - 200; i++)
      k += (size_t)snprintf(text + k, sizeof text - k, "%.2f,%d,%d,%.3f,9.81,%d,%d\n", i / 100.0, i, 2 * i,
                            0.001 * i, 3 * i, -i);
    GD_CHECK_MSG(gd_gait_read_csv(&r, put("feet.csv", text), NULL, err, sizeof err) == GD_OK, "%s", err);
    double d = M_PI / 180.0;
    GD_CHECK(r.gyro[0][GD_FOOT] && r.gyro[1][GD_FOOT] && r.gyro[1][GD_SHANK] && r.gyro[1][GD_THIGH]);
    GD_CHECK(!r.gyro[0][GD_SHANK] && !r.gyro[0][GD_THIGH] && r.acc[0][GD_FOOT] && !r.acc[1][GD_FOOT]);
    GD_CHECK(r.in.naxes[0][GD_FOOT] == 2 && r.in.naxes[1][GD_FOOT] == 1 && r.acc_naxes[0][GD_FOOT] == 1);
    if (r.gyro[0][GD_FOOT] && r.gyro[1][GD_FOOT] && r.gyro[1][GD_SHANK] && r.gyro[1][GD_THIGH] && r.acc[0][GD_FOOT]) {
      size_t i = 123;
      GD_CHECK_NEAR(r.gyro[0][GD_FOOT][3 * i + 0], 0.0, 0);
      GD_CHECK_NEAR(r.gyro[0][GD_FOOT][3 * i + 1], 123 * d, 1e-12);
      GD_CHECK_NEAR(r.gyro[0][GD_FOOT][3 * i + 2], -123 * d, 1e-12);
      GD_CHECK_NEAR(r.gyro[1][GD_FOOT][3 * i + 0], 369 * d, 1e-12);
      GD_CHECK_NEAR(r.gyro[1][GD_SHANK][3 * i + 0], 246 * d, 1e-12);
      GD_CHECK_NEAR(r.gyro[1][GD_THIGH][3 * i + 2], 0.123, 1e-12);
      GD_CHECK_NEAR(r.acc[0][GD_FOOT][3 * i + 2], 9.81, 1e-12);
    }
    gd_gait_recording_free(&r);
  }

  p = put("noshank.csv", "time_s,right_thigh_gyr_x_dps\n0,1\n0.01,2\n0.02,3\n");
  GD_CHECK(gd_gait_read_csv(&r, p, NULL, err, sizeof err) == GD_ERR_NODATA);
  GD_CHECK_MSG(strstr(err, "noshank.csv:1: no shank or foot gyroscope column"), "%s", err);

  p = put("norows.csv", "time_s,right_shank_gyr_x_dps\n0,1\n");
  GD_CHECK(gd_gait_read_csv(&r, p, NULL, err, sizeof err) == GD_ERR_NODATA);
  GD_CHECK_MSG(strstr(err, "norows.csv: no data rows"), "%s", err);

  p = put("time.csv", "time_s,right_shank_gyr_x_dps\n0,1\n0.01,2\n0.01,3\n0.03,4\n");
  GD_CHECK(gd_gait_read_csv(&r, p, NULL, err, sizeof err) == GD_ERR_FORMAT);
  GD_CHECK_MSG(strstr(err, "time.csv:4:") != NULL, "%s", err);

  GD_CHECK(gd_gait_read_csv(&r, put("missing.csv", ""), NULL, err, sizeof err) != GD_OK);
  snprintf(path_buf, sizeof path_buf, "%s/no_such_file.csv", GD_TEST_TMPDIR);
  GD_CHECK(gd_gait_read_csv(&r, path_buf, NULL, err, sizeof err) == GD_ERR_IO);
  GD_CHECK(strstr(err, "no_such_file.csv") != NULL);
  GD_CHECK(gd_gait_read_csv(NULL, path_buf, NULL, NULL, 0) == GD_ERR_ARG);
}

static void test_gaps(void) {
  gdGaitRecording r;
  char err[512] = "";
  /* 300 rows of a ramp; rows 100..104 (5 samples < 0.1 s) NaN, one empty field */
  char text[1 << 16];
  size_t k = (size_t)snprintf(text, sizeof text, "time_s,right_shank_gyr_x_rad_s,right_shank_gyr_y_rad_s\n");
  for (int i = 0; i < 300; i++) {
    double t = i / 100.0;
    if (i >= 100 && i < 105) k += (size_t)snprintf(text + k, sizeof text - k, "%.2f,nan,1\n", t);
    else if (i == 200) k += (size_t)snprintf(text + k, sizeof text - k, "%.2f,,1\n", t);
    else k += (size_t)snprintf(text + k, sizeof text - k, "%.2f,%.6f,1\n", t, 2.0 * t);
  }
  GD_CHECK(gd_gait_read_csv(&r, put("gap_short.csv", text), NULL, err, sizeof err) == GD_OK);
  GD_CHECK_NEAR(r.gyro[1][1][3 * 102], 2.0 * 1.02, 1e-9);
  GD_CHECK_NEAR(r.gyro[1][1][3 * 200], 2.0 * 2.00, 1e-9);
  gd_gait_recording_free(&r);

  /* 20 NaN samples from data row 150 (file line 152): longer than 0.1 s at 100 Hz */
  k = (size_t)snprintf(text, sizeof text, "time_s,right_shank_gyr_x_rad_s,right_shank_gyr_y_rad_s\n");
  for (int i = 0; i < 300; i++)
    k += (size_t)snprintf(text + k, sizeof text - k, i >= 150 && i < 170 ? "%.2f,1,nan\n" : "%.2f,1,2\n", i / 100.0);
  GD_CHECK(gd_gait_read_csv(&r, put("gap_long.csv", text), NULL, err, sizeof err) == GD_ERR_NONFINITE);
  GD_CHECK_MSG(strstr(err, "gap_long.csv:152: column 'right_shank_gyr_y_rad_s': 20 missing (NaN) samples from here"),
               "%s", err);
  GD_CHECK(r.gyro[1][1] == NULL);
  /* the same with a longer allowed gap passes */
  gdGaitReadOptions o = gd_gait_read_default_options;
  o.max_gap_s = 0.25;
  GD_CHECK(gd_gait_read_csv(&r, path_buf, &o, err, sizeof err) == GD_OK);
  GD_CHECK_NEAR(r.gyro[1][1][3 * 160 + 1], 2.0, 1e-12);
  gd_gait_recording_free(&r);
}

static void test_time_base(void) {
  gdGaitRecording r;
  char err[512] = "";
  /* every 5th stamp 3 ms late at 100 Hz: resampled; the ramp 1 + 4 t rad/s is linear, so
   * the resampled values are exact */
  GD_CHECK(gd_gait_read_csv(&r, make_ramp("uneven.csv", 400, 100, 1, 0.003, "rad_s", 1, 4), NULL, err, sizeof err) ==
           GD_OK);
  GD_CHECK(r.resampled == 1);
  GD_CHECK_NEAR(r.in.rate_hz, 100.0, 1e-6);
  GD_CHECK(r.in.n >= 398 && r.in.n <= 400);
  double worst = 0;
  for (size_t i = 0; i < r.in.n; i++) worst = fmax(worst, fabs(r.gyro[1][1][3 * i] - (1 + 4 * (r.in.t0 + i / r.in.rate_hz))));
  GD_CHECK_MSG(worst < 1e-6, "resampled ramp off by %g rad/s", worst);
  gd_gait_recording_free(&r);

  /* even time re-rated to 50 Hz */
  gdGaitReadOptions o = gd_gait_read_default_options;
  o.rate_hz = 50;
  GD_CHECK(gd_gait_read_csv(&r, make_ramp("even.csv", 400, 100, 1, 0, "rad_s", 1, 4), &o, err, sizeof err) == GD_OK);
  GD_CHECK(r.resampled == 1 && r.in.rate_hz == 50);
  GD_CHECK(r.in.n >= 199 && r.in.n <= 200);
  GD_CHECK_NEAR(r.gyro[1][1][3 * 10], 1 + 4 * 0.2, 1e-6);
  gd_gait_recording_free(&r);

  /* no time column: the given rate, t0 = 0; without it GD_ERR_ARG */
  const char* p = make_ramp("rate.csv", 250, 100, 0, 0, "rad_s", 0, 1);
  GD_CHECK(gd_gait_read_csv(&r, p, NULL, err, sizeof err) == GD_ERR_ARG);
  GD_CHECK_MSG(strstr(err, "rate.csv:1: no time_s column; give --rate HZ"), "%s", err);
  o.rate_hz = 125;
  GD_CHECK(gd_gait_read_csv(&r, p, &o, err, sizeof err) == GD_OK);
  GD_CHECK(r.in.n == 250 && r.in.rate_hz == 125 && r.in.t0 == 0 && !r.resampled);
  GD_CHECK_NEAR(r.gyro[1][1][3 * 125], 1.25, 1e-6); /* the value of row 125 (its rate is given, not read) */
  gd_gait_recording_free(&r);

  /* 1.99 s < 2 s */
  GD_CHECK(gd_gait_read_csv(&r, make_ramp("short.csv", 199, 100, 1, 0, "dps", 0, 1), NULL, err, sizeof err) ==
           GD_ERR_NODATA);
  GD_CHECK_MSG(strstr(err, "short.csv: 1.99 s of data; at least 2 s are needed"), "%s", err);
}

static void test_axis(void) {
  gdGaitRecording r;
  char err[512] = "";
  gdGaitReadOptions o = gd_gait_read_default_options;
  const char* p = make_ramp("axis.csv", 300, 100, 1, 0, "dps", 0, 1);
  GD_CHECK(gd_gait_read_csv(&r, p, NULL, err, sizeof err) == GD_OK);
  GD_CHECK(!r.in.axis_given);
  gd_gait_recording_free(&r);
  o.axis = 1;
  o.flip = 1;
  GD_CHECK(gd_gait_read_csv(&r, p, &o, err, sizeof err) == GD_OK);
  GD_CHECK(r.in.axis_given && r.in.axis[0] == 0 && r.in.axis[1] == -1.0 && r.in.axis[2] == 0);
  gd_gait_recording_free(&r);
  o.axis = 2;
  GD_CHECK(gd_gait_read_csv(&r, p, &o, err, sizeof err) == GD_ERR_NODATA);
  GD_CHECK_MSG(strstr(err, "axis.csv:1: --axis z but there is no right_shank_gyr_z_* column"), "%s", err);
  o.axis = 3;
  GD_CHECK(gd_gait_read_csv(&r, p, &o, err, sizeof err) == GD_ERR_ARG);
}

static void test_probe(void) {
  int found = -1;
  GD_CHECK(gd_gait_csv_has_gyro(put("p1.csv", "# note: x\ntime_s, \"left_shank_gyr_y_dps\"\n0,1\n"), &found, NULL, 0) ==
           GD_OK);
  GD_CHECK(found == 1);
  GD_CHECK(gd_gait_csv_has_gyro(put("p2.csv", "time_s;right_thigh_gyr_x_rpm\n0;1\n"), &found, NULL, 0) == GD_OK);
  GD_CHECK(found == 1); /* a gyroscope column with a bad unit is still one: the reader names the unit */
  GD_CHECK(gd_gait_csv_has_gyro(put("p3.csv", "time_s,right_knee_angle_deg,right_gyr_x_dps\n0,1,2\n"), &found, NULL, 0) ==
           GD_OK);
  GD_CHECK(found == 0);
  char err[256] = "";
  snprintf(path_buf, sizeof path_buf, "%s/no_such_probe.csv", GD_TEST_TMPDIR);
  GD_CHECK(gd_gait_csv_has_gyro(path_buf, &found, err, sizeof err) == GD_ERR_IO);
  GD_CHECK(strstr(err, "no_such_probe.csv") != NULL);
}

/* exact truth: the synthetic walker's four sagittal gyroscopes (1.2 m/s) as
 * a deg/s CSV, read, through the pipeline, and stride length with the
 * walker's point-foot geometry (default spatial settings): the walker's
 * exact S = v·T within 1 % */
static void test_walker(void) {
  gdSynthSettings ss = gd_synth_default_settings;
  ss.n_strides = 12;
  gdSynthTrial tr;
  GD_CHECK(gd_synth_walk(&tr, &ss) == GD_OK);
  snprintf(path_buf, sizeof path_buf, "%s/walker_gyro.csv", GD_TEST_TMPDIR);
  FILE* f = fopen(path_buf, "w");
  GD_CHECK(f != NULL);
  if (!f) return;
  fputs("time_s,left_thigh_gyr_z_dps,left_shank_gyr_z_dps,right_thigh_gyr_z_dps,right_shank_gyr_z_dps\n", f);
  double k = 180.0 / M_PI;
  for (size_t i = 0; i < tr.n; i++)
    fprintf(f, "%.4f,%.6f,%.6f,%.6f,%.6f\n", tr.t[i], k * tr.leg[0].thigh.gyro[i], k * tr.leg[0].shank.gyro[i],
            k * tr.leg[1].thigh.gyro[i], k * tr.leg[1].shank.gyro[i]);
  fclose(f);
  gdGaitRecording rec;
  char err[512] = "";
  GD_CHECK(gd_gait_read_csv(&rec, path_buf, NULL, err, sizeof err) == GD_OK);
  GD_CHECK(rec.in.n == tr.n && !rec.resampled);
  gdGaitResult r;
  memset(&r, 0, sizeof r);
  GD_CHECK(gd_gait_analyze(&r, &rec.in, NULL) == GD_OK);
  gdSpatialInput si;
  memset(&si, 0, sizeof si);
  for (int s = 0; s < 2; s++) {
    si.thigh_rate[s] = r.w[s][GD_THIGH];
    si.shank_rate[s] = r.w[s][GD_SHANK];
    si.thigh_length[s] = tr.thigh_length;
    si.shank_length[s] = tr.shank_length;
  }
  si.n = r.n, si.t0 = r.t0, si.rate_hz = r.rate_hz;
  gdSpatial sp[64];
  double sum = 0;
  size_t m = 0;
  if (r.nst <= 64 && gd_spatial_compute(sp, r.st, r.nst, &si, NULL) == GD_OK)
    for (size_t j = 0; j < r.nst; j++)
      if (isfinite(sp[j].stride_length)) sum += sp[j].stride_length, m++;
  GD_CHECK_MSG(m >= 20, "%zu strides with a length (of %zu)", m, r.nst);
  double rel = m ? fabs(sum / m - tr.stride_length) / tr.stride_length : 1;
  printf("walker 1.2 m/s: %zu strides, mean stride length %.4f m, truth %.4f m (%.2f %%)\n", m, m ? sum / m : NAN,
         tr.stride_length, 100 * rel);
  GD_CHECK_MSG(rel < 0.01, "mean stride length %.2f %% off the walker's truth", 100 * rel);
  gd_gait_free(&r);
  gd_gait_recording_free(&rec);
  gd_synth_free(&tr);
}

int main(void) {
  test_progress();
  test_units();
  test_column_errors();
  test_gaps();
  test_time_base();
  test_axis();
  test_probe();
  test_walker();
  return gd_test_result();
}
