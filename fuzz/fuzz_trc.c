/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the .trc reader. A table read is written back (when the
 * writer accepts it) and must read back with the same values. */
#define _POSIX_C_SOURCE 200809L
#include <unistd.h>

#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  gdTable* t = NULL;
  char err[512] = "";
  gdStatus s = gd_trc_read_mem((const char*)data, size, "fuzz.trc", &t, err, sizeof err);
  if (s != GD_OK) {
    GD_FUZZ_REQUIRE(t == NULL);
    GD_FUZZ_REQUIRE(err[0] != '\0');
    return 0;
  }
  gd_fuzz_check_table(t);
  GD_FUZZ_REQUIRE(t->ncols >= 2 && (t->ncols - 2) % 3 == 0);
  char path[64];
  snprintf(path, sizeof path, "/tmp/gd_fuzz_%ld.trc", (long)getpid());
  s = gd_trc_write(t, path, NULL, err, sizeof err);
  if (s == GD_OK) {
    gdTable* u = NULL;
    s = gd_trc_read(path, &u, err, sizeof err);
    if (s != GD_OK) fprintf(stderr, "re-read failed: %s\n", err);
    GD_FUZZ_REQUIRE(s == GD_OK);
    GD_FUZZ_REQUIRE(gd_fuzz_same_table(t, u));
    gd_table_free(u);
    remove(path);
  } else {
    GD_FUZZ_REQUIRE(err[0] != '\0');
  }
  gd_table_free(t);
  return 0;
}
