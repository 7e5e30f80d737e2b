/* SPDX-License-Identifier: MIT */
/* gaitdyn: gait events and the streaming event detector (core layer: no
 * heap, O(1) per sample, libm only; builds for a microcontroller).
 *
 * Input is the angular rate about the medio-lateral (flexion) axis, rad/s,
 * signed so that the shank's forward swing is positive (Aminian et al. 2002):
 * mid-swing (MS) is a large positive peak, heel strike (HS, initial contact)
 * is the first negative valley after MS, toe-off (TO, final contact) is the
 * last negative valley before MS. See docs/gyro.md for the evidence behind the
 * choices.
 *
 * The streaming detector (gd_events_stream_*) works per sample: a causal
 * low-pass followed by a hysteresis extremum tracker. Event times are
 * corrected for the filter's group delay; the decision latency is bounded
 * (gd_events_stream_max_delay()). The offline detector with the same rules
 * (gd_events_detect, strides) is in gaitdyn/gyro/events.h.
 *
 * Sample times: the detector works on uniformly sampled signals; resample an
 * unevenly timed recording first (gd_imu_resample, gaitdyn/gyro/imu.h). */
#ifndef GAITDYN_EVENTS_STREAM_H
#define GAITDYN_EVENTS_STREAM_H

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
#endif /* GAITDYN_EVENTS_STREAM_H */
