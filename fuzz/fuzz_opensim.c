/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the OpenSim .mot/.sto reader. A table read is written
 * as version 1 and must read back with the same values. */
#define _POSIX_C_SOURCE 200809L
#include <unistd.h>

#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  gdTable* t = NULL;
  char err[512] = "";
  gdStatus s = gd_opensim_read_mem((const char*)data, size, "fuzz.mot", &t, err, sizeof err);
  if (s != GD_OK) {
    GD_FUZZ_REQUIRE(t == NULL);
    GD_FUZZ_REQUIRE(err[0] != '\0');
    return 0;
  }
  gd_fuzz_check_table(t);
  GD_FUZZ_REQUIRE(t->col[0].unit == GD_UNIT_S);
  /* version 1 write -> read gives the same values */
  char path[64];
  snprintf(path, sizeof path, "/tmp/gd_fuzz_%ld.mot", (long)getpid());
  s = gd_opensim_write(t, path, NULL, err, sizeof err);
  if (s != GD_OK) fprintf(stderr, "write failed: %s\n", err);
  GD_FUZZ_REQUIRE(s == GD_OK);
  gdTable* u = NULL;
  s = gd_opensim_read(path, &u, err, sizeof err);
  if (s != GD_OK) fprintf(stderr, "re-read failed: %s\n", err);
  GD_FUZZ_REQUIRE(s == GD_OK);
  GD_FUZZ_REQUIRE(gd_fuzz_same_table(t, u));
  remove(path);
  gd_table_free(u);
  gd_table_free(t);
  return 0;
}
