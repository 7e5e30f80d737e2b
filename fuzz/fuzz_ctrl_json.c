/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: controller settings from JSON (gd_ctrl_parse_json). A
 * failure leaves the settings unchanged and explains itself; a success
 * passes the controller's own check. */
#include <string.h>

#include "fuzz_common.h"
#include "gaitdyn/core/control.h"
#include "gaitdyn/io/controller_json.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  /* the parser takes NUL-terminated text */
  char* text = malloc(size + 1);
  if (!text) return 0;
  memcpy(text, data, size);
  text[size] = '\0';
  gdCtrlSettings s = gd_ctrl_default_settings;
  char err[512] = "";
  gdStatus st = gd_ctrl_parse_json(&s, text, "fuzz.json", err, sizeof err);
  if (st != GD_OK) {
    GD_FUZZ_REQUIRE(err[0] != '\0');
    GD_FUZZ_REQUIRE(memcmp(&s, &gd_ctrl_default_settings, sizeof s) == 0);
  } else {
    GD_FUZZ_REQUIRE(gd_ctrl_check(&s, err, sizeof err) == GD_OK);
    gdController c;
    GD_FUZZ_REQUIRE(gd_ctrl_init(&c, &s) == GD_OK);
  }
  free(text);
  return 0;
}
