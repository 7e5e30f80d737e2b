/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The allocation choke point counts allocations and fails on request. */
#include "core/internal.h"
#include "test.h"

int main(void) {
  gdi_alloc_reset_counters();
  void* a = gdi_malloc(16);
  void* b = gdi_calloc(4, 8);
  GD_CHECK(a && b);
  GD_CHECK_EQ_INT(gdi_alloc_count(), 2);
  GD_CHECK_EQ_INT(gdi_alloc_outstanding(), 2);
  a = gdi_realloc(a, 64);
  GD_CHECK(a != NULL);
  gdi_free(a);
  gdi_free(b);
  gdi_free(NULL);
  GD_CHECK_EQ_INT(gdi_alloc_outstanding(), 0);

  /* the second allocation after arming fails, the others succeed */
  gdi_alloc_fail_at(2);
  void* c = gdi_malloc(8);
  void* d = gdi_malloc(8);
  void* e = gdi_malloc(8);
  GD_CHECK(c != NULL);
  GD_CHECK(d == NULL);
  GD_CHECK(e != NULL);
  gdi_free(c);
  gdi_free(e);
  gdi_alloc_reset_counters();

  /* error buffer formatting truncates safely and accepts NULL */
  char buf[8];
  GD_CHECK(gdi_errf(buf, sizeof buf, GD_ERR_IO, "%s", "a long message") == GD_ERR_IO);
  GD_CHECK(strlen(buf) == 7);
  GD_CHECK(gdi_errf(NULL, 0, GD_ERR_ARG, "x") == GD_ERR_ARG);
  return gd_test_result();
}
