/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: zero-lag (forward + backward) Butterworth filtering of a whole
 * recording (analysis layer; allocates one small scratch buffer for the
 * padding).
 *
 * Winter (2009): a low-pass run forward then backward has zero phase and the
 * squared magnitude, so the design cut-off is corrected (0.802 for a
 * 2nd-order low-pass) to keep −3 dB at the requested cut-off. The ends are
 * padded by odd reflection about the end samples and both passes start in
 * steady state, so constant or linear ends produce no transient.
 *
 * The padded signal is never built: the forward pass runs over the leading
 * pad (for its state only), then x into y, then the trailing pad; the
 * backward pass runs over the trailing pad (state only), then y in place.
 * The backward pass over the leading pad would only give outputs that are
 * thrown away, so it is skipped. Every sample sees the same arithmetic, in
 * the same order, as gd_filter_step on the padded copy. */
#include <math.h>
#include <stddef.h>

#include "gaitdyn/core/filter.h"
#include "gaitdyn/gyro/filter_zerolag.h"
#include "core/internal.h"

/* run f over n samples in[i·d] into out[i·d] (d = +1 or −1, out may equal
 * in, out NULL: state only). One section (order 1-2, the common case) keeps
 * its coefficients and state in registers; the operations are those of
 * gd_filter_step, so the results are identical to calling it per sample.
 * GCC's basic-block vectoriser packs z1 and z2 into one vector register and
 * puts a shuffle on the recursion's critical path (measurably slower:
 * docs/benchmarks.md §7), so it is switched off for this function. */
#if defined(__GNUC__) && !defined(__clang__)
__attribute__((optimize("no-tree-slp-vectorize")))
#endif
static void run(gdFilter* f, double* out, const double* in, size_t n, ptrdiff_t d) {
  if (f->nsec != 1) {
    for (size_t i = 0; i < n; i++) {
      double v = gd_filter_step(f, in[(ptrdiff_t)i * d]);
      if (out) out[(ptrdiff_t)i * d] = v;
    }
    return;
  }
  gdBiquad* q = &f->sec[0];
  const double b0 = q->b0, b1 = q->b1, b2 = q->b2, a1 = q->a1, a2 = q->a2;
  double z1 = q->z1, z2 = q->z2;
  for (size_t i = 0; i < n; i++) {
    double x = in[(ptrdiff_t)i * d];
    double y = x;
    /* gd_filter_step: a non-finite sample passes, the state is untouched */
    if (isfinite(x)) {
      y = b0 * x + z1;
      z1 = b1 * x - a1 * y + z2;
      z2 = b2 * x - a2 * y;
    }
    if (out) out[(ptrdiff_t)i * d] = y;
  }
  q->z1 = z1, q->z2 = z2;
}

gdStatus gd_filter_zerolag(double* y, const double* x, size_t n, gdFilterType type, int order,
                           double cutoff_hz, double rate_hz) {
  if (!y || !x) return GD_ERR_ARG;
  if (n < 2) return GD_ERR_NODATA;
  for (size_t i = 0; i < n; i++)
    if (!isfinite(x[i])) return GD_ERR_NONFINITE;

  /* design with the two-pass cut-off correction */
  gdFilter f;
  double fd = gd_filter_zerolag_cutoff(type, order, cutoff_hz, rate_hz);
  GD_TRY(gd_filter_design(&f, type, order, fd, rate_hz));

  /* padding: long enough for the impulse response to decay, at most n − 1 */
  size_t pad = (size_t)(3.0 * rate_hz / cutoff_hz) + 3 * (size_t)(order + 1);
  if (pad > n - 1) pad = n - 1;
  double* pre = gdi_malloc(2 * pad * sizeof *pre);
  if (!pre) return GD_ERR_NOMEM;
  double* post = pre + pad;

  /* odd reflection about the first and last samples (before y overwrites
   * x when they are the same array) */
  for (size_t i = 0; i < pad; i++) {
    pre[pad - 1 - i] = 2.0 * x[0] - x[i + 1];
    post[i] = 2.0 * x[n - 1] - x[n - 2 - i];
  }

  /* forward pass from steady state at the first padded value */
  gd_filter_reset(&f, pre[0]);
  run(&f, NULL, pre, pad, 1);
  run(&f, y, x, n, 1);
  run(&f, post, post, pad, 1);

  /* backward pass from steady state at the last forward output */
  gd_filter_reset(&f, post[pad - 1]);
  run(&f, NULL, post + pad - 1, pad, -1);
  run(&f, y + n - 1, y + n - 1, n, -1);

  gdi_free(pre);
  return GD_OK;
}
