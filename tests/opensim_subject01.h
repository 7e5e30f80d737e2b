/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The OpenSim gait2354 subject01 data set of ../shared/data, as the tests
 * that use it find it (test.h's gd_test_path). */
#ifndef GAITDYN_TEST_OPENSIM_SUBJECT01_H
#define GAITDYN_TEST_OPENSIM_SUBJECT01_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test.h"

#define S01 "opensim-gait2354-subject01/"

/* the subject's mass, kg, from its scale setup (the first <mass>: the total
 * the scaled model is given), NaN when unreadable */
static inline double s01_mass(void) {
  FILE* f = fopen(gd_test_path(S01 "subject01_Setup_Scale.xml"), "r");
  if (!f) return NAN;
  static char buf[1 << 16];
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  fclose(f);
  buf[n] = '\0';
  const char* m = strstr(buf, "<mass>");
  return m ? strtod(m + 6, NULL) : NAN;
}

#endif
