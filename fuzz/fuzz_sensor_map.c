/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the sensor map parser (gd_sensor_map_parse, io/sensor_map.h)
 * and its segment check (gd_gait_map_segment). A refused map leaves a message
 * and an empty map; an accepted one has 1..GD_MAP_MAX_SENSORS sensors, each
 * with a gyroscope column and finite positive factors, NUL-terminated names,
 * a time factor of s, ms or us, 1-8 header rows, at most GD_MAP_MAX_CLOCKS
 * time columns, all named and different, and parses the same twice. */
#include <math.h>
#include <string.h>

#include "fuzz_common.h"
#include "gaitdyn/gyro/gait_map.h"
#include "gaitdyn/io/sensor_map.h"

static int terminated(const char* s) { return memchr(s, '\0', GD_MAP_NAME) != NULL; }

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static gdSensorMap m, n;
  char err[512] = "";
  gdStatus s = gd_sensor_map_parse((const char*)data, size, "fuzz.json", &m, err, sizeof err);
  if (s != GD_OK) {
    GD_FUZZ_REQUIRE(err[0] != '\0' && m.nsensors == 0);
    return 0;
  }
  GD_FUZZ_REQUIRE(m.nsensors >= 1 && m.nsensors <= GD_MAP_MAX_SENSORS);
  GD_FUZZ_REQUIRE(m.header_rows >= 1 && m.header_rows <= 8 && terminated(m.time));
  GD_FUZZ_REQUIRE(m.time_to_s == 1.0 || m.time_to_s == 1e-3 || m.time_to_s == 1e-6);
  GD_FUZZ_REQUIRE(m.rate_hz == 0.0 || (isfinite(m.rate_hz) && m.rate_hz > 0));
  GD_FUZZ_REQUIRE(m.ntime_alt < GD_MAP_MAX_CLOCKS && (m.ntime_alt == 0 || m.time[0] != '\0'));
  for (size_t k = 0; k < m.ntime_alt; k++) {
    GD_FUZZ_REQUIRE(terminated(m.time_alt[k]) && m.time_alt[k][0] != '\0' && strcmp(m.time_alt[k], m.time) != 0);
    for (size_t j = 0; j < k; j++) GD_FUZZ_REQUIRE(strcmp(m.time_alt[k], m.time_alt[j]) != 0);
  }
  for (size_t k = 0; k < m.nsensors; k++) {
    const gdSensorMapEntry* e = &m.sensor[k];
    GD_FUZZ_REQUIRE(terminated(e->sensor));
    int ng = 0, na = 0;
    for (int a = 0; a < 3; a++) {
      GD_FUZZ_REQUIRE(terminated(e->gyr[a]) && terminated(e->acc[a]));
      ng += e->gyr[a][0] != '\0', na += e->acc[a][0] != '\0';
    }
    GD_FUZZ_REQUIRE(ng >= 1 && isfinite(e->gyr_to_rad_s) && e->gyr_to_rad_s > 0);
    GD_FUZZ_REQUIRE(na == 0 ? e->acc_to_m_s2 == 0.0 : isfinite(e->acc_to_m_s2) && e->acc_to_m_s2 > 0);
    int side = -1, seg = -1;
    if (gd_gait_map_segment(e->sensor, &side, &seg)) GD_FUZZ_REQUIRE(side >= 0 && side <= 1 && seg >= 0 && seg <= 2);
  }
  s = gd_sensor_map_parse((const char*)data, size, "again.json", &n, err, sizeof err);
  GD_FUZZ_REQUIRE(s == GD_OK && memcmp(&m, &n, sizeof m) == 0);
  return 0;
}
