/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests for src/io/file.c: a whole file comes back byte for byte (NUL bytes
 * included) and NUL-terminated at every size around the buffer's growth
 * steps; a file one byte over the bound is refused with a message naming it;
 * a missing file names it and the reason; every allocation failure is
 * GD_ERR_NOMEM without a leak. */
#include <stdint.h>

#include "core/internal.h"
#include "io/io_internal.h"
#include "test.h"

#define PATH GD_TEST_TMPDIR "/test_file.bin"

/* n pseudo-random bytes (NUL bytes included) written to PATH */
static unsigned char* write_file(size_t n, uint32_t seed) {
  unsigned char* b = malloc(n ? n : 1);
  for (size_t i = 0; i < n; i++) {
    seed = seed * 1664525u + 1013904223u;
    b[i] = (unsigned char)(seed >> 24);
  }
  FILE* f = fopen(PATH, "wb");
  if (!f || fwrite(b, 1, n, f) != n) GD_CHECK(0);
  if (f) fclose(f);
  return b;
}

int main(void) {
  char err[512];
  static const size_t sizes[] = {0, 1, 4095, 65534, 65535, 65536, 65537, 131072, 300001};
  for (size_t k = 0; k < sizeof sizes / sizeof *sizes; k++) {
    const size_t n = sizes[k];
    unsigned char* want = write_file(n, (uint32_t)k + 1);
    /* bound = size and above: the bytes, then a NUL */
    const size_t bounds[] = {n, n + 1, 2 * n + 7, (size_t)1 << 30, SIZE_MAX};
    for (size_t j = 0; j < sizeof bounds / sizeof *bounds; j++) {
      char* data = NULL;
      size_t size = 1;
      GD_CHECK_EQ_INT(gdi_read_file(PATH, bounds[j], "test", &data, &size, err, sizeof err), GD_OK);
      GD_CHECK_MSG(size == n, "size %zu, file %zu bytes, bound %zu", size, n, bounds[j]);
      GD_CHECK(data && (n == 0 || memcmp(data, want, n) == 0) && data[n] == '\0');
      gdi_free(data);
    }
    /* one byte over the bound: refused, the file and the bound named */
    if (n > 0) {
      char* data = (char*)err;
      size_t size = 1;
      GD_CHECK_EQ_INT(gdi_read_file(PATH, n - 1, "test", &data, &size, err, sizeof err), GD_ERR_FORMAT);
      char expect[512];
      snprintf(expect, sizeof expect, "%s: larger than %zu bytes; not a test file", PATH, n - 1);
      GD_CHECK_MSG(!strcmp(err, expect), "%s", err);
      GD_CHECK(data == NULL && size == 0);
      GD_CHECK_EQ_INT(gdi_read_file(PATH, n - 1, NULL, &data, &size, err, sizeof err), GD_ERR_FORMAT);
      snprintf(expect, sizeof expect, "%s: larger than %zu bytes", PATH, n - 1);
      GD_CHECK_MSG(!strcmp(err, expect), "%s", err);
    }
    /* from an open stream: the same bytes */
    FILE* f = fopen(PATH, "rb");
    char* data = NULL;
    size_t size = 0;
    GD_CHECK_EQ_INT(gdi_read_stream(f, "stream", n, NULL, &data, &size, err, sizeof err), GD_OK);
    GD_CHECK(size == n && data && (n == 0 || memcmp(data, want, n) == 0));
    gdi_free(data);
    fclose(f);
    /* every allocation failing in turn: GD_ERR_NOMEM naming the file, nothing left allocated */
    long base = gdi_alloc_outstanding(), runs = 0;
    for (long fail = 1;; fail++) {
      gdi_alloc_fail_at(fail);
      gdStatus s = gdi_read_file(PATH, n, "test", &data, &size, err, sizeof err);
      gdi_alloc_fail_at(0);
      runs++;
      if (s == GD_OK) {
        gdi_free(data);
        break;
      }
      GD_CHECK_EQ_INT(s, GD_ERR_NOMEM);
      GD_CHECK_MSG(strstr(err, PATH ": out of memory") == err, "%s", err);
      GD_CHECK(data == NULL);
      GD_CHECK_EQ_INT(gdi_alloc_outstanding(), base);
      if (fail > 64) break;
    }
    GD_CHECK(runs >= 1 && runs <= 64);
    free(want);
  }
  /* a missing file: GD_ERR_IO, the path and the reason */
  char* data = (char*)err;
  size_t size = 1;
  GD_CHECK_EQ_INT(gdi_read_file(GD_TEST_TMPDIR "/no/such/file.json", 100, "test", &data, &size, err, sizeof err),
                  GD_ERR_IO);
  GD_CHECK_MSG(!strcmp(err, GD_TEST_TMPDIR "/no/such/file.json: cannot open: No such file or directory"), "%s", err);
  GD_CHECK(data == NULL && size == 0);
  remove(PATH);
  return gd_test_result();
}
