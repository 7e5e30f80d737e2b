/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the JSON model loader (gd_model_parse_json). A model
 * read is written with gd_model_to_json and must read back the same. */
#include <string.h>

#include "fuzz_common.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/io/model_json.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  gdModel m, n;
  char err[512] = "";
  memset(&m, 0, sizeof m);
  gdStatus s = gd_model_parse_json(&m, (const char*)data, size, "fuzz.json", err, sizeof err);
  if (s != GD_OK) {
    GD_FUZZ_REQUIRE(err[0] != '\0');
    return 0;
  }
  /* a loaded model is finalized: finite derived constants */
  GD_FUZZ_REQUIRE(isfinite(m.d11) && isfinite(m.d22) && isfinite(m.h) && isfinite(m.g1) && isfinite(m.g2));
  char* text = NULL;
  s = gd_model_to_json(&m, &text, err, sizeof err);
  GD_FUZZ_REQUIRE(s == GD_OK && text);
  memset(&n, 0, sizeof n);
  s = gd_model_parse_json(&n, text, strlen(text), "back.json", err, sizeof err);
  if (s != GD_OK) fprintf(stderr, "re-read failed: %s\n%s\n", err, text);
  GD_FUZZ_REQUIRE(s == GD_OK);
  GD_FUZZ_REQUIRE(n.thigh.mass == m.thigh.mass && n.shank.length == m.shank.length);
  GD_FUZZ_REQUIRE(n.d11 == m.d11 && n.d22 == m.d22 && n.h == m.h && n.g1 == m.g1 && n.g2 == m.g2);
  GD_FUZZ_REQUIRE(n.damper.law == m.damper.law && n.knee_min == m.knee_min && n.knee_max == m.knee_max);
  gd_free(text);
  return 0;
}
