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
  GD_CHECK_EQ_INT(m.ntime_alt, 0);
  /* several clocks: the first is the time column, the others in order */
  const char* clocks = "{\"time\": {\"column\": [\"T2\", \"T3\", \"T1\"], \"unit\": \"ms\"}, \"sensors\": "
                       "{\"left_shank\": {\"gyr\": [\"gx\"], \"gyr_unit\": \"dps\"}}}";
  GD_CHECK(parse(clocks, &m, err, sizeof err) == GD_OK);
  GD_CHECK(!strcmp(m.time, "T2") && m.ntime_alt == 2 && !strcmp(m.time_alt[0], "T3") && !strcmp(m.time_alt[1], "T1"));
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
      {"{\"time\": {\"column\": [], \"unit\": \"s\"}}", "time.column: expected a column name or an array of 1-8"},
      {"{\"time\": {\"column\": [\"a\",\"b\",\"c\",\"d\",\"e\",\"f\",\"g\",\"h\",\"i\"], \"unit\": \"s\"}}",
       "array of 1-8 names"},
      {"{\"time\": {\"column\": [\"a\", \"b\", \"a\"], \"unit\": \"s\"}}", "time.column: 'a' is given twice"},
      {"{\"time\": {\"column\": [\"a\", 3], \"unit\": \"s\"}}", "time.column: expected a string"},
      {"{\"time\": {\"column\": [\"a\", \"\"], \"unit\": \"s\"}}", "time.column: name 2 is empty"},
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
  /* a sensor that stops sending: rows 101-130 repeat row 100, 0.3 s, more than a gap that is filled */
  len = (size_t)snprintf(csv, sizeof csv, "  Tm,  gx,  gy,  gz, rx, ry, rz\n");
  for (size_t i = 0; i < n; i++) {
    size_t j = i > 100 && i <= 130 ? 100 : i & ~(size_t)1;
    double tj = (double)j / 100.0, ti = (double)i / 100.0;
    len += (size_t)snprintf(csv + len, sizeof csv - len, "%zu,%.0f,%.0f,%.0f,%.6f,%.6f,%.6f\n", 1000000 + 10 * i,
                            10000.0 * sin(2 * GD_PI * tj), 500.0 * cos(2 * GD_PI * tj), 30.0 + tj,
                            sin(2 * GD_PI * ti), 0.1, 0.2 * cos(ti));
  }
  const char* fp = write_file("map_frozen.csv", csv);
  GD_CHECK_MSG(gd_gait_read_csv_map(&rec, fp, &m, NULL, err, sizeof err) == GD_ERR_NODATA &&
                   strstr(err, "map_frozen.csv:103: map sensors.left_shank: every channel repeats the row before on "
                               "30 rows from here") &&
                   strstr(err, "longer than the 0.1 s that are interpolated"),
               "%s", err);
  /* the same with gaps of up to 0.5 s filled: 300 - 15 + 30 - 1 repeats (row 131 no longer repeats 130) */
  gdGaitReadOptions ro = gd_gait_read_default_options;
  ro.max_gap_s = 0.5;
  st = gd_gait_read_csv_map(&rec, fp, &m, &ro, err, sizeof err);
  GD_CHECK_MSG(st == GD_OK && strstr(rec.note, "left_shank: 314 of 600 samples repeat"), "%s / %s", err, rec.note);
  if (st == GD_OK) gd_gait_recording_free(&rec);
  /* a sensor that was not recording (every row the same) is left out; with none left, no data */
  len = (size_t)snprintf(csv, sizeof csv, "  Tm,  gx,  gy,  gz, rx, ry, rz\n");
  for (size_t i = 0; i < n; i++)
    len += (size_t)snprintf(csv + len, sizeof csv - len, "%zu,%.0f,%.0f,%.0f,0,0.1,0\n", 1000000 + 10 * i,
                            10000.0 * sin(2 * GD_PI * (double)i / 100.0), 500.0, 30.0);
  const char* dp = write_file("map_dead.csv", csv);
  st = gd_gait_read_csv_map(&rec, dp, &m, NULL, err, sizeof err);
  GD_CHECK_MSG(st == GD_OK && strstr(rec.note, "shank_r: no data (each of its 600 rows the same: a sensor not "
                                               "recording): left out"),
               "%s", st == GD_OK ? rec.note : err);
  if (st == GD_OK) {
    GD_CHECK(rec.in.gyro[1][GD_SHANK] == NULL && rec.in.naxes[1][GD_SHANK] == 0 && rec.in.naxes[0][GD_SHANK] == 3);
    GD_CHECK_NEAR(rec.in.gyro[0][GD_SHANK][3 * 25], 100.0 * GD_PI / 180.0, 1e-9);
    gd_gait_recording_free(&rec);
  }
  len = (size_t)snprintf(csv, sizeof csv, "  Tm,  gx,  gy,  gz, rx, ry, rz\n");
  for (size_t i = 0; i < n; i++)
    len += (size_t)snprintf(csv + len, sizeof csv - len, "%zu,1,2,3,0,0.1,0\n", 1000000 + 10 * i);
  dp = write_file("map_dead2.csv", csv);
  GD_CHECK_MSG(gd_gait_read_csv_map(&rec, dp, &m, NULL, err, sizeof err) == GD_ERR_NODATA &&
                   strstr(err, "map_dead2.csv: no shank or foot gyroscope of the map has data (left_shank, "
                               "shank_r: each of the 600 rows the same)"),
               "%s", err);
  /* a map column the file does not have */
  m.sensor[1].gyr[2][0] = 'q';
  GD_CHECK(gd_gait_read_csv_map(&rec, p, &m, NULL, err, sizeof err) == GD_ERR_FORMAT &&
           strstr(err, "map sensors.shank_r: no column 'qz'"));
  /* not a leg segment */
  const char* bp =
      write_file("map_pelvis.json", "{\"sensors\": {\"pelvis\": {\"gyr\": [\"a\"], \"gyr_unit\": \"dps\"}}}");
  GD_CHECK(gd_gait_map_read(bp, &m, err, sizeof err) == GD_ERR_FORMAT && strstr(err, "sensors.pelvis: not a leg"));
}

/* a recording with three time columns of one clock: Ta repeats its stamps in
 * pairs with its sensor's samples (50 Hz in 100 Hz rows, as a Marpino IMU at
 * half rate writes them), Tb increases, Tc repeats one stamp on row 300 */
static const char* clock_csv(void) {
  static char csv[200000];
  size_t len = (size_t)snprintf(csv, sizeof csv, "Ta,gx,gy,gz,Tb,rx,ry,rz,Tc\n");
  for (size_t i = 0; i < 600; i++) {
    size_t j = i & ~(size_t)1;
    double tj = (double)j / 100.0, ti = (double)i / 100.0;
    len += (size_t)snprintf(csv + len, sizeof csv - len, "%zu,%.0f,%.0f,%.0f,%zu,%.0f,%.0f,%.0f,%zu\n", 5000 + 10 * j,
                            20000.0 * sin(2 * GD_PI * tj), 100.0 * tj, -300.0, 5000 + 10 * i,
                            -20000.0 * sin(2 * GD_PI * ti + 1.0), 50.0, 200.0 * cos(ti),
                            5000 + 10 * (i == 300 ? i - 1 : i));
  }
  return write_file("map_clock.csv", csv);
}

/* the map of clock_csv's two shanks with "column": clocks */
static void clock_map(const char* clocks, gdSensorMap* m) {
  char text[1024], err[256] = "";
  snprintf(text, sizeof text,
           "{\"time\": {\"column\": %s, \"unit\": \"ms\"}, \"sensors\": {"
           "\"left_shank\": {\"gyr\": [\"gx\", \"gy\", \"gz\"], \"gyr_unit\": \"dps\", \"gyr_scale\": 0.01},"
           "\"right_shank\": {\"gyr\": [\"rx\", \"ry\", \"rz\"], \"gyr_unit\": \"dps\", \"gyr_scale\": 0.01}}}",
           clocks);
  GD_CHECK_MSG(parse(text, m, err, sizeof err) == GD_OK, "%s", err);
}

/* read p through a map of clocks: its status, and the error's text in err */
static gdStatus read_clocks(const char* p, const char* clocks, gdGaitRecording* rec, char* err, size_t err_sz) {
  gdSensorMap m;
  clock_map(clocks, &m);
  return gd_gait_read_csv_map(rec, p, &m, NULL, err, err_sz);
}

static void test_clocks(void) {
  char p[4096], err[512] = "";
  snprintf(p, sizeof p, "%s", clock_csv());
  gdGaitRecording a, b;
  /* the first clock alone: refused, naming its line and column */
  GD_CHECK(read_clocks(p, "\"Ta\"", &a, err, sizeof err) == GD_ERR_FORMAT && strstr(err, "map_clock.csv:3:1 'Ta'") &&
           strstr(err, "repeated"));
  /* with a second one: read on it, the same recording bit for bit as with the second alone */
  gdStatus sa = read_clocks(p, "[\"Ta\", \"Tb\"]", &a, err, sizeof err);
  GD_CHECK_MSG(sa == GD_OK, "%s", err);
  gdStatus sb = read_clocks(p, "\"Tb\"", &b, err, sizeof err);
  GD_CHECK_MSG(sb == GD_OK, "%s", err);
  if (sa != GD_OK || sb != GD_OK) return;
  GD_CHECK_MSG(strstr(a.note, "time from 'Tb': the map's first clock, 'Ta', does not increase at line 3") &&
                   strstr(a.note, "left_shank: 300 of 600 samples repeat") && !strstr(b.note, "time from"),
               "note '%s'", a.note);
  GD_CHECK(a.in.n == 600 && a.in.n == b.in.n && a.in.rate_hz == b.in.rate_hz && a.in.t0 == b.in.t0);
  GD_CHECK(fabs(a.in.t0 - 5.0) < 1e-12);
  int same = 1;
  for (int s = 0; s < 2; s++)
    for (size_t i = 0; i < 3 * a.in.n; i++) same &= a.in.gyro[s][GD_SHANK][i] == b.in.gyro[s][GD_SHANK][i];
  GD_CHECK(same);
  gd_gait_recording_free(&a);
  gd_gait_recording_free(&b);
  /* the first of the others that increases, the line where the first clock stops */
  sa = read_clocks(p, "[\"Tc\", \"Ta\", \"Tb\"]", &a, err, sizeof err);
  GD_CHECK_MSG(sa == GD_OK &&
                   strstr(a.note, "time from 'Tb': the map's first clock, 'Tc', does not increase at line 302"),
               "%s / '%s'", err, sa == GD_OK ? a.note : "");
  if (sa == GD_OK) gd_gait_recording_free(&a);
  /* none increases: the first one's error */
  GD_CHECK(read_clocks(p, "[\"Ta\", \"Tc\"]", &a, err, sizeof err) == GD_ERR_FORMAT &&
           strstr(err, "map_clock.csv:3:1 'Ta'"));
  /* a clock that is a sensor's column, or not in the file */
  GD_CHECK(read_clocks(p, "[\"Ta\", \" gy\"]", &a, err, sizeof err) == GD_ERR_FORMAT &&
           strstr(err, "map time column ' gy' is also a sensor's gyr column"));
  GD_CHECK(read_clocks(p, "[\"Ta\", \"Td\"]", &a, err, sizeof err) == GD_ERR_FORMAT &&
           strstr(err, "map time column 'Td' is not in the file"));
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
  test_clocks();
  test_gaitmap();
  return gd_test_result();
}
