/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sensor maps (io/sensor_map.h, gyro/gait_map.h): the JSON is checked key by
 * key; a file read through a map gives the rates its columns hold, scaled to
 * rad/s and m/s^2; a sensor written twice per sample is found and
 * interpolated; gaitmap's two-row header is read through examples/maps. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_map.h"
#include "gaitdyn/io/io.h"
#include "test.h"

#ifndef GD_SOURCE_DIR
#define GD_SOURCE_DIR "."
#endif

static gdStatus parse(const char* js, gdSensorMap* m, char* err, size_t n) {
  return gd_sensor_map_parse(js, strlen(js), "m.json", m, err, n);
}

static void test_parse(void) {
  gdSensorMap m;
  char err[256];
  const char* ok = "{\"time\": {\"column\": \"T\", \"unit\": \"ms\"}, \"sensors\": {\"left_shank\": {\"gyr\": "
                   "[\"gx\", null, \"gz\"], \"gyr_unit\": \"dps\", \"gyr_scale\": 0.01, \"acc\": [\"ax\"], "
                   "\"acc_unit\": \"g\", \"acc_scale\": 1e-4}}}";
  GD_CHECK(parse(ok, &m, err, sizeof err) == GD_OK);
  GD_CHECK_EQ_INT(m.nsensors, 1);
  GD_CHECK(!strcmp(m.time, "T"));
  GD_CHECK_NEAR(m.time_to_s, 1e-3, 1e-18);
  GD_CHECK(!strcmp(m.sensor[0].gyr[2], "gz") && !m.sensor[0].gyr[1][0]);
  GD_CHECK_NEAR(m.sensor[0].gyr_to_rad_s, 0.01 * GD_PI / 180.0, 1e-18);
  GD_CHECK_NEAR(m.sensor[0].acc_to_m_s2, 1e-4 * 9.80665, 1e-15);
  struct {
    const char* js;
    const char* msg;
  } bad[] = {
      {"{\"sensors\": {\"left_shank\": {\"gyr\": [\"a\"], \"gyr_unit\": \"rpm\"}}}", "unknown unit 'rpm'"},
      {"{\"sensors\": {\"left_shank\": {\"gyr\": [\"a\"], \"gyr_unit\": \"dps\", \"gyr_scale\": 0}}}",
       "gyr_scale: expected a number > 0"},
      {"{\"sensors\": {\"left_shank\": {\"gyr\": [\"a\"], \"gyr_unit\": \"dps\", \"colour\": 1}}}",
       "sensors.left_shank.colour: unknown key"},
      {"{\"sensors\": {\"left_shank\": {\"acc\": [\"a\"], \"acc_unit\": \"g\"}}}", "no gyroscope column"},
      {"{\"sensors\": {}}", "sensors: expected an object of one or more"},
      {"{\"sensors\": {\"left_shank\": {\"gyr\": [\"a\"], \"gyr_unit\": \"dps\"}}, \"time\": {\"column\": \"t\"}}",
       "time: needs both column and unit"},
      {"{\"sensors\": \n {\"left_shank\": [}", "m.json:2: not valid JSON"},
  };
  for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
    err[0] = '\0';
    GD_CHECK_MSG(parse(bad[k].js, &m, err, sizeof err) == GD_ERR_FORMAT && strstr(err, bad[k].msg), "%zu: '%s'",
                 k, err);
  }
}

static const char* write_file(const char* name, const char* text) {
  static char path[4096];
  snprintf(path, sizeof path, "%s/%s", GD_TEST_TMPDIR, name);
  FILE* f = fopen(path, "w");
  if (f) {
    fputs(text, f);
    fclose(f);
  }
  return path;
}

/* a shank written twice per sample (50 Hz in 100 Hz rows) beside a 100 Hz one; time in ms */
static void test_repeats(void) {
  char mp[4096];
  snprintf(mp, sizeof mp, "%s",
           write_file("map_repeat.json",
                      "{\"time\": {\"column\": \" Tm\", \"unit\": \"ms\"}, \"sensors\": {\n"
                      " \"left_shank\": {\"gyr\": [\"gx\", \"gy\", \"gz\"], \"gyr_unit\": \"dps\", \"gyr_scale\": 0.01},\n"
                      " \"shank_r\": {\"gyr\": [\"rx\", \"ry\", \"rz\"], \"gyr_unit\": \"rad_s\"}}}\n"));
  gdSensorMap m;
  char err[512] = "";
  GD_CHECK_MSG(gd_gait_map_read(mp, &m, err, sizeof err) == GD_OK, "%s", err);
  static char csv[400000];
  size_t len = (size_t)snprintf(csv, sizeof csv, "  Tm,  gx,  gy,  gz, rx, ry, rz\n");
  const size_t n = 600; /* 6 s */
  for (size_t i = 0; i < n; i++) {
    size_t j = i & ~(size_t)1; /* the 50 Hz sample this row repeats */
    double tj = (double)j / 100.0, ti = (double)i / 100.0;
    len += (size_t)snprintf(csv + len, sizeof csv - len, "%zu,%.0f,%.0f,%.0f,%.6f,%.6f,%.6f\n", 1000000 + 10 * i,
                            10000.0 * sin(2 * GD_PI * tj), 500.0 * cos(2 * GD_PI * tj), 30.0 + tj,
                            sin(2 * GD_PI * ti), 0.1, 0.2 * cos(ti));
  }
  const char* p = write_file("map_repeat.csv", csv);
  gdGaitRecording rec;
  gdStatus st = gd_gait_read_csv_map(&rec, p, &m, NULL, err, sizeof err);
  GD_CHECK_MSG(st == GD_OK, "%s", err);
  if (st != GD_OK) return;
  GD_CHECK_EQ_INT(rec.in.n, n);
  GD_CHECK_NEAR(rec.in.rate_hz, 100.0, 1e-9);
  GD_CHECK_NEAR(rec.in.t0, 1000.0, 1e-9);
  GD_CHECK_MSG(strstr(rec.note, "left_shank: 300 of 600 samples repeat the previous one (true rate ~50 Hz)") &&
                   !strstr(rec.note, "shank_r"),
               "note '%s'", rec.note);
  /* the repeated rows are midway between the sensor's own samples; the other sensor is untouched */
  double worst = 0, worst_r = 0;
  for (size_t i = 1; i + 1 < n; i += 2) {
    double a = 0.01 * round(10000.0 * sin(2 * GD_PI * (double)(i - 1) / 100.0));
    double b = 0.01 * round(10000.0 * sin(2 * GD_PI * (double)(i + 1) / 100.0));
    worst = fmax(worst, fabs(rec.in.gyro[0][GD_SHANK][3 * i] - 0.5 * (a + b) * GD_PI / 180.0));
  }
  for (size_t i = 0; i < n; i++)
    worst_r = fmax(worst_r, fabs(rec.in.gyro[1][GD_SHANK][3 * i] - sin(2 * GD_PI * (double)i / 100.0)));
  GD_CHECK(worst < 1e-9);
  GD_CHECK(worst_r < 1e-6);
  gd_gait_recording_free(&rec);
  /* a map column the file does not have */
  m.sensor[1].gyr[2][0] = 'q';
  GD_CHECK(gd_gait_read_csv_map(&rec, p, &m, NULL, err, sizeof err) == GD_ERR_FORMAT &&
           strstr(err, "map sensors.shank_r: no column 'qz'"));
  /* not a leg segment */
  const char* bp =
      write_file("map_pelvis.json", "{\"sensors\": {\"pelvis\": {\"gyr\": [\"a\"], \"gyr_unit\": \"dps\"}}}");
  GD_CHECK(gd_gait_map_read(bp, &m, err, sizeof err) == GD_ERR_FORMAT && strstr(err, "sensors.pelvis: not a leg"));
}

/* gaitmap's imu_sample.csv (sensor row + axis row, deg/s, no time column) through examples/maps/gaitmap.json:
 * the same rates as the file's columns */
static void test_gaitmap(void) {
  if (!gd_test_data()) return;
  char mp[4096], err[512] = "";
  snprintf(mp, sizeof mp, "%s/examples/maps/gaitmap.json", GD_SOURCE_DIR);
  gdSensorMap m;
  GD_CHECK_MSG(gd_gait_map_read(mp, &m, err, sizeof err) == GD_OK, "%s", err);
  const char* p = gd_test_path("gaitmap-foot-imu-mocap-5047/imu_sample.csv");
  gdGaitRecording rec;
  gdStatus st = gd_gait_read_csv_map(&rec, p, &m, NULL, err, sizeof err);
  GD_CHECK_MSG(st == GD_OK, "%s", err);
  if (st != GD_OK) return;
  GD_CHECK_EQ_INT(rec.in.n, 7928);
  GD_CHECK_NEAR(rec.in.rate_hz, 204.8, 1e-9);
  gdCsvOptions co = gd_csv_default_options;
  co.header_rows = 2;
  gdTable* t = NULL;
  GD_CHECK(gd_csv_read(p, &co, &t, err, sizeof err) == GD_OK);
  long c = t ? gd_table_find(t, "right_sensor_gyr_y") : -1;
  GD_CHECK(c >= 0);
  double worst = 0;
  for (size_t i = 0; c >= 0 && i < t->nrows; i++)
    worst = fmax(worst, fabs(rec.in.gyro[1][GD_FOOT][3 * i + 1] - t->col[c].v[i] * GD_PI / 180.0));
  GD_CHECK(worst < 1e-12);
  GD_CHECK(rec.acc[1][GD_FOOT] != NULL);
  gd_table_free(t);
  gd_gait_recording_free(&rec);
}

int main(void) {
  test_parse();
  test_repeats();
  test_gaitmap();
  return gd_test_result();
}
