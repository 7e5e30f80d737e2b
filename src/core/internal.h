/* SPDX-License-Identifier: MIT */
/* gaitdyn internals shared across source files (never installed).
 *
 * - gdi_malloc/gdi_calloc/gdi_realloc/gdi_free: the one allocation choke
 *   point of the offline layers; tests count allocations and inject failures.
 *   Implemented in src/io/alloc.c, the lowest layer that allocates: nothing in
 *   the core calls them (tests/layers/layers.sh checks the core's symbols).
 * - gdi_errf: formats "what" into a caller's optional error buffer.
 * - gdi_warning/gdi_warning_add/gdi_warnings_clear: the warning counters.
 * - GD_RETURN_IF / GD_TRY: early-return helpers. */
#ifndef GAITDYN_INTERNAL_H
#define GAITDYN_INTERNAL_H

#include <stddef.h>

#include "gaitdyn/core/types.h"

/* allocation (alloc.c) */
void* gdi_malloc(size_t size);
void* gdi_calloc(size_t count, size_t size);
void* gdi_realloc(void* ptr, size_t size);
void gdi_free(void* ptr);

/* test hooks: fail the n-th allocation from now on (n >= 1; 0 = never) and
 * read how many allocations succeeded / are outstanding since the last reset */
void gdi_alloc_fail_at(long n);
void gdi_alloc_reset_counters(void);
long gdi_alloc_count(void);
long gdi_alloc_outstanding(void);

/* write a printf-style message into err (may be NULL or err_sz 0); returns s */
#if defined(__GNUC__)
__attribute__((format(printf, 4, 5)))
#endif
gdStatus gdi_errf(char* err, size_t err_sz, gdStatus s, const char* fmt, ...);

/* numerical-health warnings: stat is a gdWarningStat[GD_NWARNING] record
 * (gdData, gdTrial, ...). Inline and allocation-free: the per-sample
 * dynamics count with them. */

/* count one warning w at index (sample or step) */
static inline void gdi_warning(gdWarningStat* stat, gdWarning w, long index) {
  stat[w].count++;
  stat[w].last_index = index;
}

/* add n warnings w whose last was at index (n <= 0: nothing); merges records */
static inline void gdi_warning_add(gdWarningStat* stat, gdWarning w, long n, long index) {
  if (n <= 0) return;
  stat[w].count += n;
  if (index > stat[w].last_index) stat[w].last_index = index;
}

/* a record without warnings: counts 0, last indices -1 */
static inline void gdi_warnings_clear(gdWarningStat* stat) {
  for (int w = 0; w < GD_NWARNING; w++) {
    stat[w].count = 0;
    stat[w].last_index = -1;
  }
}

/* return status s with a message when cond holds */
#define GD_RETURN_IF(cond, s, err, err_sz, ...)          \
  do {                                                   \
    if (cond) return gdi_errf((err), (err_sz), (s), __VA_ARGS__); \
  } while (0)

/* evaluate a gdStatus expression and return it when it is not GD_OK */
#define GD_TRY(expr)                   \
  do {                                 \
    gdStatus gd_try_s_ = (expr);       \
    if (gd_try_s_ != GD_OK) return gd_try_s_; \
  } while (0)

#endif /* GAITDYN_INTERNAL_H */
