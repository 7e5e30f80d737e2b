/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the single allocation choke point of the offline layers.
 *
 * Everything that allocates outside the per-sample core goes through these
 * functions, so tests can count allocations and make the n-th one fail. The
 * counters are plain globals: the offline layers are single-threaded per call,
 * and the hooks exist for tests only. */
#if defined(__linux__) && !defined(_DEFAULT_SOURCE)
#define _DEFAULT_SOURCE /* madvise */
#endif
#include <stdint.h>
#include <stdlib.h>
#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "core/internal.h"

static long fail_at = 0;      /* fail the n-th allocation from the reset, 0 = never */
static long n_alloc = 0;      /* allocations attempted since the reset */
static long n_live = 0;       /* allocations not yet freed */

/* decide whether this allocation attempt is made to fail */
static int should_fail(void) {
  n_alloc++;
  return fail_at > 0 && n_alloc == fail_at;
}

/* Large blocks (whole-recording signals: 69 MB per channel for 24 h at
 * 100 Hz) are backed by transparent huge pages where Linux offers them on
 * request (THP "madvise" mode): one fault per 2 MB instead of per 4 kB. Each
 * fault of a fresh page costs microseconds (much more in a virtual machine),
 * and the gyroscope pipeline writes 4 such signals, so this is most of its
 * system time. Only the 2 MB-aligned interior of the block is advised; the
 * memory used is the same. A no-op elsewhere. */
#define HUGE_MIN ((size_t)8 << 20)
#define HUGE_PAGE ((uintptr_t)2 << 20)
static void advise_huge(void* p, size_t size) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (!p || size < HUGE_MIN) return;
  uintptr_t a = ((uintptr_t)p + HUGE_PAGE - 1) & ~(HUGE_PAGE - 1);
  uintptr_t e = ((uintptr_t)p + size) & ~(HUGE_PAGE - 1);
  if (e > a) (void)madvise((void*)a, e - a, MADV_HUGEPAGE);
#else
  (void)p, (void)size;
#endif
}

void* gdi_malloc(size_t size) {
  if (should_fail()) return NULL;
  void* p = malloc(size ? size : 1);
  if (p) n_live++;
  advise_huge(p, size);
  return p;
}

void* gdi_calloc(size_t count, size_t size) {
  if (should_fail()) return NULL;
  void* p = calloc(count ? count : 1, size ? size : 1);
  if (p) n_live++;
  return p;
}

void* gdi_realloc(void* ptr, size_t size) {
  if (!ptr) return gdi_malloc(size);
  if (should_fail()) return NULL;
  return realloc(ptr, size ? size : 1);
}

void gdi_free(void* ptr) {
  if (!ptr) return;
  n_live--;
  free(ptr);
}

void gd_free(void* p) { gdi_free(p); }

void gdi_alloc_fail_at(long n) { fail_at = n; n_alloc = 0; }

void gdi_alloc_reset_counters(void) { n_alloc = 0; n_live = 0; fail_at = 0; }

long gdi_alloc_count(void) { return n_alloc; }

long gdi_alloc_outstanding(void) { return n_live; }
