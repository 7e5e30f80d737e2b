/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: a gyroscope CSV read through a sensor map
 * (gd_gait_read_csv_map, gyro/gait_map.h) with one fixed map: three clocks
 * "ta", "tb", "tc" in ms (the first that increases is the time), a left shank
 * gx, gy, gz in deg/s x 100 with an accelerometer ax, ay, az in g x 10^4, and a
 * right foot fx, fy, fz in rad/s. The first byte picks the read options
 * (fuzz_gyro_common.h). A failure names the file and leaves the recording
 * empty; a recording has each sensor but those the note leaves out (not
 * recording), and at least one; the table reader alone
 * gives the same answer as the reader's own choice (the same recording bit for
 * bit, or the same error); and a recording timed by a later clock is the one
 * a map with that clock alone gives (its note aside). */
#include "gaitdyn/gyro/gait_map.h"
#include "fuzz_gyro_common.h"
#include "gyro/gait_read_internal.h"

static const char map_json[] =
    "{\"time\": {\"column\": [\"ta\", \"tb\", \"tc\"], \"unit\": \"ms\"}, \"sensors\": {"
    "\"left_shank\": {\"gyr\": [\"gx\", \"gy\", \"gz\"], \"gyr_unit\": \"dps\", \"gyr_scale\": 0.01,"
    " \"acc\": [\"ax\", \"ay\", \"az\"], \"acc_unit\": \"g\", \"acc_scale\": 0.0001},"
    "\"right_foot\": {\"gyr\": [\"fx\", \"fy\", \"fz\"], \"gyr_unit\": \"rad_s\"}}}";

/* the clock the note names ("time from 'X'"), or NULL */
static const char* clock_used(const char* note, char* name, size_t sz) {
  const char* p = strstr(note, "time from '");
  if (!p) return NULL;
  p += strlen("time from '");
  size_t n = strcspn(p, "'");
  GD_FUZZ_REQUIRE(n > 0 && n < sz && p[n] == '\'');
  memcpy(name, p, n);
  name[n] = '\0';
  return name;
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static gdSensorMap map, one;
  char err[1024] = "", err2[1024] = "";
  GD_FUZZ_REQUIRE(gd_sensor_map_parse(map_json, sizeof map_json - 1, "map.json", &map, err, sizeof err) == GD_OK);
  gdGaitReadOptions o = gd_fuzz_gyro_options(data[0], 0);
  const char* path = gd_fuzz_put("walk.csv", data + 1, size - 1);
  gdGaitRecording rec, tab;
  memset(&rec, 0xA5, sizeof rec);
  gdStatus s = gd_gait_read_csv_map(&rec, path, &map, &o, err, sizeof err);
  memset(&tab, 0x5A, sizeof tab);
  gdStatus s2 = gdi_gait_read_csv_mode(&tab, path, &map, &o, GDI_GAIT_READ_TABLE, err2, sizeof err2);
  if (s != s2 || (s != GD_OK && strcmp(err, err2)))
    fprintf(stderr, "auto %d '%s', table %d '%s'\n", (int)s, err, (int)s2, err2);
  GD_FUZZ_REQUIRE(s == s2);
#ifdef GD_FUZZ_VERBOSE /* -DGD_FUZZ_VERBOSE: what each input gave */
  fprintf(stderr, "%s: n %zu %s%s\n", gd_status_str(s), s == GD_OK ? rec.in.n : 0, err, s == GD_OK ? rec.note : "");
#endif
  if (s != GD_OK) {
    gd_fuzz_gyro_check_failure(&rec, path, err);
    GD_FUZZ_REQUIRE(strcmp(err, err2) == 0);
    return 0;
  }
  gd_fuzz_gyro_check(&rec, &o);
  /* each sensor is there unless the note says it was left out; one of them is */
  int no_shank = strstr(rec.note, "left_shank: no data") != NULL;
  int no_foot = strstr(rec.note, "right_foot: no data") != NULL;
  GD_FUZZ_REQUIRE(!(no_shank && no_foot));
  GD_FUZZ_REQUIRE((rec.gyro[0][GD_SHANK] == NULL) == no_shank && (rec.acc[0][GD_SHANK] == NULL) == no_shank);
  GD_FUZZ_REQUIRE((rec.gyro[1][GD_FOOT] == NULL) == no_foot && rec.acc[1][GD_FOOT] == NULL);
  gd_fuzz_gyro_same(&rec, &tab);
  gd_gait_recording_free(&tab);
  /* a later clock: the same recording with a map of that clock alone */
  char name[GD_MAP_NAME];
  if (clock_used(rec.note, name, sizeof name)) {
    GD_FUZZ_REQUIRE(strcmp(name, "tb") == 0 || strcmp(name, "tc") == 0);
    one = map;
    one.ntime_alt = 0;
    snprintf(one.time, sizeof one.time, "%s", name);
    gdGaitRecording alone;
    GD_FUZZ_REQUIRE(gd_gait_read_csv_map(&alone, path, &one, &o, err2, sizeof err2) == GD_OK);
    GD_FUZZ_REQUIRE(strstr(alone.note, "time from") == NULL);
    snprintf(alone.note, sizeof alone.note, "%s", rec.note);
    gd_fuzz_gyro_same(&rec, &alone);
    gd_gait_recording_free(&alone);
  }
  gd_gait_recording_free(&rec);
  return 0;
}
