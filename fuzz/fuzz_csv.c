/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the CSV reader (gd_csv_read_mem). The first byte picks
 * the options; a table read is written back and must read back the same. */
#include <string.h>

#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  /* options from the first byte */
  gdCsvOptions o = gd_csv_default_options;
  uint8_t b = data[0];
  static const char delims[4] = {0, ',', '\t', ';'};
  o.delim = delims[b & 3];
  o.header_rows = 1 + ((b >> 2) & 1);
  o.empty = (b >> 3) & 1 ? GD_CSV_EMPTY_NAN : GD_CSV_EMPTY_ERROR;
  o.allow_nonfinite = (b >> 4) & 1;
  o.comment = (b >> 5) & 1 ? 0 : '#';
  gdTable* t = NULL;
  char err[512] = "";
  gdStatus s = gd_csv_read_mem((const char*)data + 1, size - 1, "fuzz.csv", &o, &t, err, sizeof err);
  if (s != GD_OK) {
    /* every failure explains itself and returns no table */
    GD_FUZZ_REQUIRE(t == NULL);
    GD_FUZZ_REQUIRE(err[0] != '\0');
    return 0;
  }
  gd_fuzz_check_table(t);
  /* write -> read gives the same values */
  FILE* f = tmpfile();
  if (f) {
    GD_FUZZ_REQUIRE(gd_csv_write_stream(t, f, NULL) == GD_OK);
    long n = ftell(f);
    rewind(f);
    char* buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, f) == (size_t)n) {
      gdCsvOptions back = gd_csv_default_options;
      back.delim = ',';
      back.empty = GD_CSV_EMPTY_NAN;
      back.allow_nonfinite = 1;
      gdTable* u = NULL;
      s = gd_csv_read_mem(buf, (size_t)n, "back.csv", &back, &u, err, sizeof err);
      if (s != GD_OK) fprintf(stderr, "re-read failed: %s\n", err);
      GD_FUZZ_REQUIRE(s == GD_OK);
      GD_FUZZ_REQUIRE(gd_fuzz_same_table(t, u));
      for (size_t j = 0; j < t->ncols; j++) GD_FUZZ_REQUIRE(!strcmp(t->col[j].name, u->col[j].name));
      gd_table_free(u);
    }
    free(buf);
    fclose(f);
  }
  gd_table_free(t);
  return 0;
}
