/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn test harness: a few macros, no dependency (libsndfile style).
 *
 * Each tests/test_x.c is a standalone program that returns non-zero on
 * failure. GD_CHECK* report file:line and keep going; main returns
 * gd_test_result(). A test that needs ../shared/data calls gd_test_data()
 * and returns GD_TEST_SKIP (77, ctest SKIP_RETURN_CODE) when it is absent. */
#ifndef GAITDYN_TEST_H
#define GAITDYN_TEST_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define GD_TEST_SKIP 77

static int gd_test_failures = 0;
static int gd_test_checks = 0;

/* tolerance picked per precision of gdReal */
#ifdef GD_USE_SINGLE
#define GD_TOL(dbl, flt) (flt)
#else
#define GD_TOL(dbl, flt) (dbl)
#endif

#define GD_CHECK(cond)                                                        \
  do {                                                                        \
    gd_test_checks++;                                                         \
    if (!(cond)) {                                                            \
      gd_test_failures++;                                                     \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
    }                                                                         \
  } while (0)

#define GD_CHECK_MSG(cond, ...)                                        \
  do {                                                                 \
    gd_test_checks++;                                                  \
    if (!(cond)) {                                                     \
      gd_test_failures++;                                              \
      fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond); \
      fprintf(stderr, __VA_ARGS__);                                    \
      fputc('\n', stderr);                                             \
    }                                                                  \
  } while (0)

#define GD_CHECK_NEAR(a, b, tol)                                              \
  do {                                                                        \
    double gd_a_ = (double)(a), gd_b_ = (double)(b), gd_t_ = (double)(tol);   \
    gd_test_checks++;                                                         \
    if (!(fabs(gd_a_ - gd_b_) <= gd_t_)) {                                    \
      gd_test_failures++;                                                     \
      fprintf(stderr, "%s:%d: %s = %.12g, expected %s = %.12g (tol %.3g, diff %.3g)\n", \
              __FILE__, __LINE__, #a, gd_a_, #b, gd_b_, gd_t_, fabs(gd_a_ - gd_b_)); \
    }                                                                         \
  } while (0)

#define GD_CHECK_EQ_INT(a, b)                                                  \
  do {                                                                        \
    long gd_a_ = (long)(a), gd_b_ = (long)(b);                                \
    gd_test_checks++;                                                         \
    if (gd_a_ != gd_b_) {                                                     \
      gd_test_failures++;                                                     \
      fprintf(stderr, "%s:%d: %s = %ld, expected %s = %ld\n", __FILE__, __LINE__, #a, gd_a_, #b, gd_b_); \
    }                                                                         \
  } while (0)

/* directory of the shared data sets (../shared/data beside the clone), or
 * NULL when absent; the path comes from the build (GD_SHARED_DATA_DIR) and can
 * be overridden with the environment variable GAITDYN_DATA */
static inline const char* gd_test_data(void) {
  const char* env = getenv("GAITDYN_DATA");
  static char buf[4096];
#ifdef GD_SHARED_DATA_DIR
  const char* dir = env && *env ? env : GD_SHARED_DATA_DIR;
#else
  const char* dir = env;
#endif
  if (!dir) return NULL;
  snprintf(buf, sizeof buf, "%s/gtk-leg2d-treadmill-subject7/PROVENANCE.md", dir);
  FILE* f = fopen(buf, "r");
  if (!f) return NULL;
  fclose(f);
  return dir;
}

/* join the shared data directory with a relative path into a static buffer */
static inline const char* gd_test_path(const char* rel) {
  static char buf[4096];
  const char* dir = gd_test_data();
  snprintf(buf, sizeof buf, "%s/%s", dir ? dir : ".", rel);
  return buf;
}

#ifdef GD_TEST_TMPDIR
/* write text to GD_TEST_TMPDIR/name; returns the path (one of 8 static
 * buffers used in turn, so a test may hold several paths at once) */
static inline const char* gd_test_put(const char* name, const char* text) {
  static char paths[8][4096];
  static int k = 0;
  char* path = paths[k++ % 8];
  snprintf(path, sizeof paths[0], "%s/%s", GD_TEST_TMPDIR, name);
  FILE* f = fopen(path, "w");
  if (f) {
    fputs(text, f);
    fclose(f);
  }
  return path;
}
#endif

/* skip message and return code when the shared data are absent */
#define GD_REQUIRE_DATA()                                                      \
  do {                                                                        \
    if (!gd_test_data()) {                                                    \
      printf("SKIP: ../shared/data not found (set GAITDYN_DATA to its path)\n"); \
      return GD_TEST_SKIP;                                                    \
    }                                                                         \
  } while (0)

static inline int gd_test_result(void) {
  printf("%d checks, %d failed\n", gd_test_checks, gd_test_failures);
  return gd_test_failures ? 1 : 0;
}

#endif /* GAITDYN_TEST_H */
