/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: motor parameters from JSON (gd_motor_json_parse). A
 * failure explains itself; a success passes the motor check. */
#include <string.h>

#include "fuzz_common.h"
#include "gaitdyn/trial/actuator.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  gdMotor m;
  memset(&m, 0, sizeof m);
  char err[512] = "";
  gdStatus s = gd_motor_json_parse(&m, (const char*)data, size, "fuzz.json", err, sizeof err);
  if (s != GD_OK) {
    GD_FUZZ_REQUIRE(err[0] != '\0');
    return 0;
  }
  GD_FUZZ_REQUIRE(memchr(m.name, '\0', sizeof m.name) != NULL);
  GD_FUZZ_REQUIRE(gd_actuator_motor_check(&m, err, sizeof err) == GD_OK);
  return 0;
}
