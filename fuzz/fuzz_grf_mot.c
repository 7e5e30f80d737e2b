/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: ground reaction forces from a bare OpenSim .mot (the
 * conventional column names: gd_extloads_from_columns, then
 * gd_grf_from_opensim_table): missing or extra columns, prefixes of no known
 * foot, NaN, time going back or off its grid. A refused input leaves a
 * message and both feet empty; an accepted one gives the properties of
 * fuzz_grf_common.h (each foot's wrench = the loaded force sets' wrench). */
#include "fuzz_grf_common.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  gdTable* t = NULL;
  char err[512] = "";
  if (gd_opensim_read_mem((const char*)data, size, "fuzz.mot", &t, err, sizeof err) != GD_OK) return 0;
  static gdExternalLoads el;
  gdStatus s = gd_extloads_from_columns(t, &el, err, sizeof err);
  if (s != GD_OK) {
    GD_FUZZ_REQUIRE(err[0] != '\0' && el.n == 0);
  } else {
    gd_fuzz_check_loads(&el);
    for (size_t k = 0; k < el.n; k++) GD_FUZZ_REQUIRE(el.force[k].side >= 0 && el.force[k].line == 0);
    gd_fuzz_check_mapping(t, &el, NULL);
  }
  gd_table_free(t);
  return 0;
}
