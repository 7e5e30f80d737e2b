/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: gait events from a segment's sagittal angular rate (shank gyroscope).
 *
 * Input is the angular rate about the medio-lateral (flexion) axis, rad/s,
 * signed so that the shank's forward swing is positive (Aminian et al. 2002):
 * mid-swing (MS) is a large positive peak, heel strike (HS, initial contact)
 * is the first negative valley after MS, toe-off (TO, final contact) is the
 * last negative valley before MS. See docs/gyro.md for the evidence behind the
 * choices.
 *
 * Two detectors share these rules:
 * - offline (gd_events_detect): filtered-peak method after Salarian et al.
 *   2004 / Greene et al. 2010 — MS on a zero-lag low-passed rate, HS/TO as
 *   valleys of a lightly filtered rate in windows around MS, sub-sample
 *   timing by a parabola through the extremum; allocates scratch.
 * - streaming (gd_events_stream_*): per-sample, causal, O(1), no heap; a
 *   causal low-pass followed by a hysteresis extremum tracker. Event times are
 *   corrected for the filter's group delay; the decision latency is bounded
 *   (gd_events_stream_max_delay()).
 *
 * Sample times: the detectors work on uniformly sampled signals; resample an
 * unevenly timed recording first (gd_imu_resample). */
#ifndef GAITDYN_EVENTS_H
#define GAITDYN_EVENTS_H

#include "gaitdyn/core/filter.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Event kinds. */
typedef enum gdEventType {
  GD_EVENT_HS = 0, /* heel strike, initial contact */
  GD_EVENT_TO = 1, /* toe-off, final contact */
  GD_EVENT_MS = 2  /* mid-swing: peak forward angular rate of the shank */
} gdEventType;

/* Body side. */
typedef enum gdSide { GD_LEFT = 0, GD_RIGHT = 1 } gdSide;

/* One event of one leg. */
typedef struct gdEvent {
  double time;      /* s, sub-sample (parabolic interpolation of the extremum) */
  long index;       /* nearest sample index of the signal the detector saw */
  gdEventType type; /* HS, TO or MS */
  int side;         /* GD_LEFT or GD_RIGHT */
} gdEvent;

/* Stride flags. */
#define GD_STRIDE_TURN 1u      /* net rotation about a non-sagittal axis above threshold */
#define GD_STRIDE_BOUT_START 2u/* first stride of a walking bout */
#define GD_STRIDE_BOUT_END 4u  /* last stride of a walking bout */

/* One stride of one leg: HS -> TO -> MS -> next HS of the same leg. Indices
 * are sample indices of the event signal (half-open use: [hs, next_hs)). */
typedef struct gdStride {
  int side;                 /* GD_LEFT or GD_RIGHT */
  long hs, to, ms, next_hs; /* sample indices of the events */
  double hs_time;           /* s, heel strike that starts the stride */
  double to_time;           /* s, toe-off of this stride */
  double ms_time;           /* s, mid-swing of this stride */
  double next_hs_time;      /* s, heel strike that ends it */
  int bout;                 /* walking bout number, 0-based (gd_temporal_bouts) */
  unsigned flags;           /* GD_STRIDE_* */
} gdStride;

/* Static name of an event type: "HS", "TO", "MS" ("?" if out of range). */
GD_API const char* gd_events_type_str(gdEventType t);

/* ------------------------------------------------------------------------ */
/* offline detector */

/* Settings of the offline detector. Rates in rad/s, times in s. */
typedef struct gdEventSettings {
  double ms_lowpass_hz;   /* zero-lag low-pass for the MS search (Greene 2010: 5 Hz) */
  double ev_lowpass_hz;   /* zero-lag low-pass for the HS/TO valleys (Salarian 2004: 30 Hz); 0 = raw */
  double ms_min_rate;     /* MS peak must exceed this, rad/s (Salarian: 50 deg/s) */
  double ms_adapt;        /* adaptive MS threshold: fraction of the mean of the rate above
                             its mean (Greene th2 = 0.8); 0 = off */
  double ms_min_interval; /* s between MS peaks of one leg (Salarian 0.5 s) */
  double ms_min_drop;     /* MS peak must rise this far above the lowest rate in the
                             preceding window, as a fraction of the peak (Greene th1 0.6) */
  double hs_window;       /* s after MS within which HS is searched (1.5 s) */
  double hs_min_delay;    /* s, HS not earlier than this after MS (0.05 s) */
  double to_window;       /* s before MS within which TO is searched (1.5 s) */
  double to_max_rate;     /* TO valley must be below this, rad/s (Salarian: −20 deg/s) */
  double to_refine;       /* s: TO moves to the last local minimum of the rising rate (the
                             toe-release dip, still below 0) within this time after the TO
                             valley (Aminian/Kiernan refine 0-75 ms; default 0 = off) */
  int to_zero_crossing;   /* 1: TO at the upward zero crossing after the TO valley (foot-mounted
                             sensors, Rampp et al. 2015); 0: at the valley (shank, default) */
  int hs_zero_crossing;   /* 1: HS at the downward zero crossing before the HS valley (foot:
                             the contact comes before the foot-slap rotation); 0: at the valley */
  double valley_prominence; /* rad/s a valley must rise on both sides to count (0.35 = 20 deg/s) */
  double min_swing;       /* s, minimal TO->HS (0.1 s, Aminian/Kiernan) */
  double max_swing;       /* s, maximal TO->HS (1.5 s) */
} gdEventSettings;

/* Defaults (values and sources in the field comments above): shank sensors. */
GD_API extern const gdEventSettings gd_events_default_settings;

/* Foot sensors: the defaults with hs_zero_crossing = 1 (the contact comes
 * before the foot-slap rotation) and TO at the pre-swing valley; on the real
 * foot IMUs of docs/gyro.md §3.2 IC within 5.3 ms, TC within 9.8 ms (mean
 * absolute error against motion capture). */
GD_API extern const gdEventSettings gd_events_foot_settings;

/* An upper bound of the number of events the detector can return for n
 * samples at rate_hz with the given settings (3 per minimal MS interval + 3). */
GD_API size_t gd_events_capacity(size_t n, double rate_hz, const gdEventSettings* s);

/* Offline detection on w[n] (rad/s, forward swing positive, uniformly
 * sampled at rate_hz, sample i at time t0 + i/rate_hz). Writes the events of
 * side `side` in time order (TO, MS, HS of each swing) into ev[cap] and
 * their number into *nev. An MS whose HS or TO does not qualify still yields
 * its MS and whichever contact event was found (gd_events_strides keeps
 * only complete strides). s may be NULL (defaults). Allocates scratch
 * through gdi_malloc. Returns GD_ERR_ARG, GD_ERR_NONFINITE (NaN in w),
 * GD_ERR_WORKSPACE (cap too small: *nev then holds the number needed),
 * GD_ERR_NODATA (no MS found: no walking), GD_ERR_NOMEM. */
GD_API gdStatus gd_events_detect(gdEvent* ev, size_t cap, size_t* nev, const double* w, size_t n,
                                 double t0, double rate_hz, int side, const gdEventSettings* s);

/* Sort events by time (stable; for merging the legs). */
GD_API void gd_events_sort(gdEvent* ev, size_t n);

/* Assemble strides of side `side` from time-ordered events: each HS followed
 * by TO, MS and the next HS of the same side, with no other HS between; a
 * stride longer than max_stride_s (s; 0 = no limit) is dropped (a pause).
 * Writes up to cap strides; *nst gets the number written. bout = 0 and
 * flags = 0 (see gd_temporal_bouts). */
GD_API gdStatus gd_events_strides(gdStride* st, size_t cap, size_t* nst, const gdEvent* ev,
                                  size_t nev, int side, double max_stride_s);

/* ------------------------------------------------------------------------ */
/* streaming detector (per-sample core: no heap, O(1), libm only) */

/* Settings of the streaming detector. */
typedef struct gdEventStreamSettings {
  double rate_hz;         /* sample rate, Hz (required) */
  double lowpass_hz;      /* causal 2nd-order Butterworth cut-off, Hz (15 Hz) */
  double hysteresis;      /* rad/s: an extremum is confirmed when the rate has moved this far
                             back from it (0.35 rad/s = 20 deg/s) */
  double max_confirm;     /* s: an extremum is also confirmed after this time without a new
                             extreme (bounds the delay; 0.15 s) */
  double ms_min_rate;     /* rad/s, minimal MS peak (50 deg/s) */
  double to_max_rate;     /* rad/s, TO valley below this (−20 deg/s) */
  double to_refine;       /* s, toe-release dip search after the TO valley (0.12 s; 0 = off) */
  double hs_max_rate;     /* rad/s, HS valley below this (0) */
  double hs_min_delay;    /* s, HS not earlier than this after MS (0.05 s) */
  double hs_window;       /* s after MS within which HS must come (1.5 s) */
  double to_window;       /* s before MS within which TO must lie (1.5 s) */
  double ms_min_interval; /* s between MS peaks (0.5 s) */
  int hs_zero_crossing;   /* 1: HS where the filtered rate crosses zero downwards after MS (foot
                             sensors: the contact comes before the foot-slap valley; reported at
                             the crossing, the filter's delay being the only latency); 0: HS at
                             the first valley after MS (shank, default) */
} gdEventStreamSettings;

/* Defaults (shank sensors); rate_hz = 100 (set it). */
GD_API extern const gdEventStreamSettings gd_events_stream_default_settings;

/* Foot sensors: the defaults with hs_zero_crossing = 1, as the offline foot
 * rules (gd_events_foot_settings). */
GD_API extern const gdEventStreamSettings gd_events_stream_foot_settings;

/* Caller-owned state (members private). */
typedef struct gdEventStream {
  gdEventStreamSettings s; /* copy of the settings */
  gdFilter lp;             /* causal low-pass */
  double delay;            /* low-frequency group delay of lp, samples */
  long confirm_n;          /* max_confirm in samples */
  long n;                  /* samples seen */
  double y_prev;           /* last filtered sample */
  /* hysteresis extremum tracker */
  int seek_max;            /* 1 = tracking a maximum, 0 = a minimum */
  double ext_val;          /* candidate extremum, rad/s */
  long ext_idx;            /* its sample index */
  double ext_left, ext_right; /* its neighbours (parabolic refinement) */
  /* gait state */
  int to_ok;               /* a TO candidate (valley below to_max_rate) is held */
  double to_time;          /* its refined sample position */
  long to_idx;
  long to_valley_idx;      /* index of the TO valley (start of the refinement window) */
  double y_prev2;          /* filtered sample before y_prev */
  int hs_pending;          /* an MS was reported, its HS not yet */
  long ms_idx;             /* sample index of the last MS */
} gdEventStream;

/* Validate settings, design the filter, reset the state. GD_ERR_ARG on bad
 * settings (rate <= 0, cut-off >= 0.45·rate, negative windows). */
GD_API gdStatus gd_events_stream_init(gdEventStream* d, const gdEventStreamSettings* s);

/* Feed one sample w (rad/s, forward swing positive). Writes 0..3 newly
 * confirmed events into out[] (time in s since the first sample, corrected
 * for the filter's group delay; index likewise; side = 0, set it yourself)
 * and returns their number. O(1), no allocation, no loops over history. A
 * non-finite sample is replaced by the previous filtered value (hold).
 * Decision rules: an extremum of the filtered rate is confirmed once the rate
 * has moved `hysteresis` back from it or after max_confirm; a confirmed peak
 * above ms_min_rate (and ms_min_interval after the last) is MS, and the last
 * valley below to_max_rate since the previous HS becomes its TO (reported
 * together); the first valley confirmed between MS and MS + hs_window is HS
 * (with hs_zero_crossing: the first downward zero crossing there, at once). */
GD_API int gd_events_stream_step(gdEventStream* d, double w, gdEvent out[3]);

/* Upper bound of the latency, s, between an event (at its reported time)
 * and the step() call that returns it: group delay + max_confirm + one
 * sample for MS and HS; for TO add to_window (TO is returned with its MS). */
GD_API double gd_events_stream_max_delay(const gdEventStream* d, gdEventType type);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_EVENTS_H */
