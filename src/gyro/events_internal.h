/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn internals of the offline event detector (never installed). */
#ifndef GAITDYN_EVENTS_INTERNAL_H
#define GAITDYN_EVENTS_INTERNAL_H

#include <stddef.h>

#include "gaitdyn/gyro/events.h"

/* gd_events_detect with caller-owned scratch: `scratch` n doubles for the
 * 30 Hz-filtered rate, `scratch_l` scratch_l_len doubles for the ~25 Hz
 * block-averaged rate (used when it holds n / max(1, rate/25) + 1; NULL:
 * allocated here). A pipeline that detects on several long signals lends
 * buffers it already has instead of faulting in fresh signal-length
 * allocations per call. Same results as gd_events_detect. */
gdStatus gdi_events_detect(gdEvent* ev, size_t cap, size_t* nev, const double* w, size_t n,
                           double t0, double rate_hz, int side, const gdEventSettings* s,
                           double* scratch, double* scratch_l, size_t scratch_l_len);

#endif /* GAITDYN_EVENTS_INTERNAL_H */
