/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: zero-lag (forward + backward) Butterworth filtering of a whole
 * recording (gyro layer: allocates one small scratch buffer for the padding).
 *
 * The design is the causal one of gaitdyn/core/filter.h, with the cut-off
 * corrected by gd_filter_zerolag_cutoff() so that the two passes together
 * are −3 dB at the requested cut-off (Winter 2009). */
#ifndef GAITDYN_FILTER_ZEROLAG_H
#define GAITDYN_FILTER_ZEROLAG_H

#include "gaitdyn/core/filter.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Zero-lag filter of x[n] into y[n] (y may equal x): an order-N Butterworth
 * designed with gd_filter_zerolag_cutoff(), run forward then backward. The
 * ends are padded by odd reflection (3·(order+1)... up to n−1 samples) and the
 * state is started in steady state, so ends have no step transient. Needs
 * n >= 2; allocates a scratch buffer of 2·pad doubles (gdi_malloc).
 * Returns GD_ERR_NONFINITE if x holds NaN/Inf. */
GD_API gdStatus gd_filter_zerolag(double* y, const double* x, size_t n, gdFilterType type,
                                  int order, double cutoff_hz, double rate_hz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_FILTER_ZEROLAG_H */
