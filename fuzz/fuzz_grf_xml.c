/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the OpenSim ExternalLoads XML (gd_extloads_parse) and
 * its mapping onto the columns of a fixed three-plate force table
 * (gd_grf_from_opensim_table). A refused input leaves a message and nothing
 * allocated; an accepted one gives NUL-terminated fields, feet whose samples
 * are either unloaded (force 0, COP NaN, free moment 0) or loaded (vertical
 * force above the threshold, finite COP), and each foot's wrench (force at
 * the COP plus the free moment) has the force and the moment about the
 * origin of the loaded ExternalForces on that foot. */
#include "fuzz_grf_common.h"

#define ROWS 16

/* time, the conventional columns of plates "" and "1_", and a short family
 * "a_" (force a_vx.., point a_px.., torque a_tx..) the dictionary names */
static gdTable* force_table(void) {
  static const char* const fam[][3] = {{"ground_force_v", "ground_force_p", "ground_torque_"},
                                       {"1_ground_force_v", "1_ground_force_p", "1_ground_torque_"},
                                       {"a_v", "a_p", "a_t"}};
  gdTable* t = NULL;
  if (gd_table_create(&t) != GD_OK) abort();
  t->source = NULL;
  gd_table_add_column(t, "time", NULL);
  for (int f = 0; f < 3; f++)
    for (int k = 0; k < 9; k++) {
      char nm[64];
      snprintf(nm, sizeof nm, "%s%c", fam[f][k / 3], "xyz"[k % 3]);
      gd_table_add_column(t, nm, NULL);
    }
  for (int i = 0; i < ROWS; i++) {
    double row[28];
    row[0] = i / 100.0;
    for (int f = 0; f < 3; f++) {
      double* v = &row[1 + 9 * f];
      double up = (i + 5 * f) % 7 < 3 ? 0 : 100.0 * ((i * (f + 2)) % 9) - 50; /* loaded, light, pulling */
      double F[3] = {0.1 * up, up, -0.05 * up}, P[3] = {0.1 * i, -0.0075 * f, 0.2 - 0.01 * i},
             T[3] = {0.5 * f, 2.0 - 0.1 * i, -0.3 * f};
      for (int a = 0; a < 3; a++) v[a] = F[a], v[3 + a] = P[a], v[6 + a] = T[a];
    }
    gd_table_append_row(t, row, i + 7);
  }
  return t;
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static gdTable* table = NULL;
  if (!table) table = force_table();
  static gdExternalLoads el;
  char err[512] = "";
  gdStatus s = gd_extloads_parse((const char*)data, size, "fuzz.xml", &el, err, sizeof err);
  if (s != GD_OK) {
    GD_FUZZ_REQUIRE(err[0] != '\0' && el.n == 0);
    return 0;
  }
  gd_fuzz_check_loads(&el);
  for (size_t k = 0; k < el.n; k++) GD_FUZZ_REQUIRE(el.force[k].line >= 1);
  gd_fuzz_check_mapping(table, &el, "fuzz.xml");
  return 0;
}
