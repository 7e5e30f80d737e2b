/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn fuzzing: helpers shared by the libFuzzer targets (fuzz/fuzz_*.c).
 * A failed property aborts, which libFuzzer (and the replay test) report. */
#ifndef GAITDYN_FUZZ_COMMON_H
#define GAITDYN_FUZZ_COMMON_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "gaitdyn/io/io.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

#define GD_FUZZ_REQUIRE(cond)                                                              \
  do {                                                                                     \
    if (!(cond)) {                                                                         \
      fprintf(stderr, "fuzz property failed: %s (%s:%d)\n", #cond, __FILE__, __LINE__);   \
      abort();                                                                             \
    }                                                                                      \
  } while (0)

/* equal doubles, NaN equal to NaN */
static inline int gd_fuzz_same(double a, double b) { return a == b || (isnan(a) && isnan(b)); }

/* same shape and values (names are not compared: readers trim blanks) */
static inline int gd_fuzz_same_table(const gdTable* a, const gdTable* b) {
  if (a->nrows != b->nrows || a->ncols != b->ncols) return 0;
  for (size_t j = 0; j < a->ncols; j++)
    for (size_t i = 0; i < a->nrows; i++)
      if (!gd_fuzz_same(a->col[j].v[i], b->col[j].v[i])) return 0;
  return 1;
}

/* invariants of every table a reader returns */
static inline void gd_fuzz_check_table(const gdTable* t) {
  GD_FUZZ_REQUIRE(t != NULL);
  GD_FUZZ_REQUIRE(t->ncols >= 1);
  for (size_t j = 0; j < t->ncols; j++) {
    GD_FUZZ_REQUIRE(t->col[j].name && t->col[j].name[0]);
    GD_FUZZ_REQUIRE(gd_table_find(t, t->col[j].name) == (long)j);
  }
  /* source lines never go back (0 = not from a text file; rows split by a bare CR share a line) */
  for (size_t i = 1; i < t->nrows; i++) GD_FUZZ_REQUIRE(t->line[i] == 0 || t->line[i] >= t->line[i - 1]);
}

#endif
