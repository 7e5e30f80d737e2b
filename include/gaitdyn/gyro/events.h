/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the offline gait-event detector and stride assembly, from a
 * segment's sagittal angular rate (shank or foot gyroscope).
 *
 * Input convention, event kinds (gdEventType, gdEvent) and the streaming
 * detector with the same rules (per sample, causal, O(1), no heap) are in
 * the core: gaitdyn/core/events_stream.h, included here. In short: the rate
 * about the medio-lateral axis, rad/s, forward swing positive (Aminian et
 * al. 2002); MS the positive peak, HS the first negative valley after it,
 * TO the last negative valley before it. See docs/gyro.md for the evidence
 * behind the choices.
 *
 * Offline detector (gd_events_detect): filtered-peak method after Salarian
 * et al. 2004 / Greene et al. 2010 — MS on a zero-lag low-passed rate,
 * HS/TO as valleys of a lightly filtered rate in windows around MS,
 * sub-sample timing by a parabola through the extremum; allocates scratch.
 *
 * Sample times: the detectors work on uniformly sampled signals; resample an
 * unevenly timed recording first (gd_imu_resample). */
#ifndef GAITDYN_EVENTS_H
#define GAITDYN_EVENTS_H

#include "gaitdyn/core/events_stream.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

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
  double swing_ref_rate;  /* rad/s, the slowest typical swing peak valley_prominence holds for
                             (220 deg/s: the young adults of docs/gyro.md §4.2 swing at 226-431).
                             When the walker's typical swing peak A (the median of the MS
                             candidates above swing_scale_min · ms_min_rate that reach half the
                             largest) is lower, the HS valley prominence is multiplied by
                             A / swing_ref_rate (slower, older walkers: docs/gyro.md §4.3); never
                             raised. 0 = off */
  double swing_scale_min; /* lowest such factor (0.5: HS prominence 10 deg/s); × ms_min_rate, the
                             lowest MS threshold (25 deg/s) */
  double ms_max_rel;      /* the MS threshold max(ms_min_rate, adaptive) stays below this fraction
                             of A, but not below swing_scale_min · ms_min_rate (0.15: the first
                             steps of the young walks swing at 0.31-0.8 A, and the adaptive
                             threshold grows with the share of walking in the recording); 0 = no
                             cap */
  double hs_min_stance;   /* s: a HS valley found less than this before the next MS is that
                             swing's pre-swing valley; the HS is then sought before it, the
                             prominence scaled by this swing's peak / A (0.4 s: the shortest
                             walking stance, ~0.35 s, plus TO -> MS); 0 = off */
  double ms_min_stride_rel; /* of two MS of one leg closer than this fraction of the walker's
                             typical MS-to-MS interval (of the swings that define A) the larger
                             wins (0.7: a walking stride varies by a few %, gaitmap's turn steps
                             come at 0.85 of it; the stance-phase bump of the synthetic walker's
                             shank at 0.61); 0 = off */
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

/* Optional refinement of the heel strikes of `side` in ev[0..nev) by the
 * impact of a shank accelerometer (docs/gyro.md §4.2). acc: n×3 specific
 * force, m/s^2, any sensor frame, on the samples of the rate the events
 * came from (sample i at t0 + i/rate_hz). Per HS: the peak of |acc| within
 * [HS − before_s, HS + after_s] (the impact transient of the contact, which
 * follows it by the heel pad's and shoe's compression); the leg's median
 * lag of those peaks behind their HS is then removed, so the gyroscope
 * keeps the absolute timing and the impact gives the timing from stride to
 * stride. A heel strike whose refined time would not lie strictly between
 * the leg's events before and after it in ev stays (a leg's events keep
 * their order). HS times and indices change; the events are re-sorted
 * (gd_events_sort) and strides must be assembled afterwards. *n_refined
 * (nullable): heel strikes refined. Errors: GD_ERR_ARG (NULL, n < 3, rate
 * or window not positive), GD_ERR_NONFINITE (NaN in acc in a window),
 * GD_ERR_NOMEM. gd_gait_analyze_acc applies it (gait.h; gd_gait_analyze
 * does not). On 19 real walks (shank only,
 * window −30/+60 ms, against the heel pressure): stride time 13.6 -> 10.1 ms
 * mean |error|, heel strike 19.5 -> 18.9 ms; 8.3-10.1 and 17.0-19.1 ms over
 * windows from ±40 ms to −30/+80 ms (docs/gyro.md §4.2). */
/* The impact window around a shank gyroscope's heel strike, s: the valley
 * lies within ~±30 ms of the contact (docs/gyro.md §3.1, §4.2) and the
 * shank's acceleration peaks as the heel pad and shoe compress, 10-50 ms
 * after the contact; so the peak lies within −30..+60 ms of the valley,
 * and the other foot's contact and this foot's push-off (both 0.3 s or
 * more away) stay outside. */
#define GD_HS_IMPACT_BEFORE_S 0.03
#define GD_HS_IMPACT_AFTER_S 0.06

GD_API gdStatus gd_events_refine_hs_impact(gdEvent* ev, size_t nev, int side, const double* acc, size_t n,
                                           double t0, double rate_hz, double before_s, double after_s,
                                           size_t* n_refined);

/* Toe-offs timed by the knee's flexion rate, for a leg with a thigh and a shank sensor
 * (docs/gyro.md §4.2). Each toe-off of `side` in ev[0..nev) (as gd_events_detect gives it: its
 * index is the shank's pre-swing valley) moves to the peak of the thigh rate minus the shank rate,
 * searched from GD_TO_KNEE_BEFORE_S before the valley to the shank rate's upward zero crossing
 * after it (before this swing's MS in ev, within GD_TO_KNEE_AFTER_S); sub-sample by a parabola.
 * In pre-swing the push-off of the still-loaded foot drives the knee into flexion; once the toe
 * leaves, nothing drives it and the flexion slows, so the flexion rate peaks at toe-off. w_shank, w_thigh: the two sagittal rates,
 * rad/s, forward swing positive (the knee flexes when the shank turns back relative to the thigh),
 * n samples at rate_hz from t0, both low-passed as the detector does (s->ev_lowpass_hz; 0: used as
 * given; s NULL: defaults), each over its search window and GD_TO_KNEE_MARGIN_S either side (the
 * scratch is two such windows, not the recording). Toe-offs with no zero crossing before their MS
 * are left, and so are those whose peak would not lie strictly between the leg's events before
 * and after them in ev (a leg's events keep their order). The events are
 * re-sorted (gd_events_sort); assemble strides afterwards. *n_refined (nullable): toe-offs moved.
 * Errors: GD_ERR_ARG (NULL, n < 8, rate not positive), GD_ERR_NONFINITE (NaN in a rate),
 * GD_ERR_NOMEM. Measured (thigh + shank): on 19 real walks against the 30 % toe-pressure release,
 * bias / SD +5.4 / 22.5 ms (the valley −16.9 / 33.4 ms); against the foot IMU's toe-offs
 * −2.1 / 27.8 ms (valley −24.4 / 37.9); against force plates on marker-derived rates −15.2 / 19.7 ms
 * (valley −30.1 / 46.8). gd_gait_analyze calls it for every leg with a thigh whose events come from
 * its shank (gdGaitSettings.to_knee, gait.h). */
#define GD_TO_KNEE_BEFORE_S 0.1 /* s: on force-plate data the valley comes up to 30 ms after the toe-off */
#define GD_TO_KNEE_AFTER_S 2.0  /* s: the zero crossing is sought at most this long after the valley */
#define GD_TO_KNEE_MARGIN_S 1.0 /* s: each search window is filtered with this much either side */

GD_API gdStatus gd_events_refine_to_knee(gdEvent* ev, size_t nev, int side, const double* w_shank,
                                         const double* w_thigh, size_t n, double t0, double rate_hz,
                                         const gdEventSettings* s, size_t* n_refined);

/* Toe-offs timed by a foot sensor, for a leg whose events come from its shank and that has a foot
 * gyroscope but no thigh (docs/gyro.md §4.2). The foot's events are detected on w_foot (its
 * bias-free sagittal rate, rad/s, n samples at rate_hz from t0) with s (NULL:
 * gd_events_foot_settings: the foot's pre-swing valley, within 10 ms of motion capture on real
 * foot IMUs, docs/gyro.md §3.2), and each toe-off of `side` in ev[0..nev) moves to the foot's
 * toe-off nearest to it within GD_TO_FOOT_WINDOW_S, when that lies strictly between the leg's
 * events before and after it (a leg's events keep their order); the others are left. The events
 * are re-sorted (gd_events_sort); assemble strides afterwards. *n_refined (nullable): toe-offs
 * moved. Errors: GD_ERR_ARG (NULL, rate not positive), GD_ERR_NOMEM; a foot without a swing
 * moves nothing. Measured on 19 real walks against the 30 % toe-pressure release: see
 * docs/gyro.md §4.2 (the shank's pre-swing valley −18.9 / 35.0 ms there). */
#define GD_TO_FOOT_WINDOW_S 0.15 /* s: the shank's valley comes 26 ms (SD 38 ms) before the foot's toe-off */

GD_API gdStatus gd_events_refine_to_foot(gdEvent* ev, size_t nev, int side, const double* w_foot, size_t n,
                                         double t0, double rate_hz, const gdEventSettings* s, size_t* n_refined);

/* The same with the foot's toe-off weighted: each toe-off of `side` moves to (1 − weight)·t +
 * weight·t_foot, t_foot the foot's toe-off nearest to t within GD_TO_FOOT_WINDOW_S, when that time
 * lies strictly between the leg's events before and after it; weight in (0, 1] (1:
 * gd_events_refine_to_foot), else GD_ERR_ARG. For a leg whose toe-offs are already the knee's
 * flexion-rate peak (gd_events_refine_to_knee) gd_gait_analyze averages the two (weight 0.5:
 * two sensors on two segments, whose mounting offsets are independent): on 19 real walks against
 * the 30 % toe-pressure release, bias / SD +6.5 / 20.0 ms, the knee's alone +5.4 / 22.5 ms, the
 * foot's alone +7.5 / 26.0 ms (docs/gyro.md §4.2). */
GD_API gdStatus gd_events_fuse_to_foot(gdEvent* ev, size_t nev, int side, const double* w_foot, size_t n,
                                       double t0, double rate_hz, const gdEventSettings* s, double weight,
                                       size_t* n_refined);

/* Sort events by time (stable; for merging the legs). */
GD_API void gd_events_sort(gdEvent* ev, size_t n);

/* Assemble strides of side `side` from time-ordered events: each HS followed
 * by TO, MS and the next HS of the same side, with no other HS between; a
 * stride longer than max_stride_s (s; 0 = no limit) is dropped (a pause).
 * Writes up to cap strides; *nst gets the number written. bout = 0 and
 * flags = 0 (see gd_temporal_bouts). */
GD_API gdStatus gd_events_strides(gdStride* st, size_t cap, size_t* nst, const gdEvent* ev,
                                  size_t nev, int side, double max_stride_s);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_EVENTS_H */
