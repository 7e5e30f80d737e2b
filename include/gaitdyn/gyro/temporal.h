/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: temporal gait parameters from strides (events.h), walking bouts,
 * turn flags, and summary statistics across strides.
 *
 * Definitions (per stride of one leg, HS -> TO -> next HS):
 *   stride time  = next_hs − hs                       (s)
 *   stance       = to − hs, swing = next_hs − to      (s, and % of stride)
 *   cadence      = 120 / stride time                  (steps/min)
 * With both legs (the contralateral events inside the stride):
 *   step time    = hs − the last contralateral HS before it          (s)
 *   double support = (contralateral TO − hs) + (to − contralateral HS),
 *                    the initial and terminal double-support intervals (s, %)
 *   asymmetry    = 100·|L − R| / ((L + R)/2) of the side means (%). */
#ifndef GAITDYN_TEMPORAL_H
#define GAITDYN_TEMPORAL_H

#include "gaitdyn/gyro/events.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Temporal parameters of one stride (NaN where not defined). */
typedef struct gdTemporal {
  int side;              /* GD_LEFT / GD_RIGHT */
  double hs_time;        /* s */
  double stride_time;    /* s */
  double stance;         /* s */
  double swing;          /* s */
  double stance_pct;     /* % of stride */
  double swing_pct;      /* % of stride */
  double cadence;        /* steps/min */
  double step_time;      /* s, NaN with one leg */
  double double_support; /* s, NaN with one leg */
  double double_support_pct; /* % of stride, NaN with one leg */
  int bout;              /* bout number */
  unsigned flags;        /* GD_STRIDE_* */
} gdTemporal;

/* Settings of bouts and turns. */
typedef struct gdTemporalSettings {
  double max_stride_time; /* s; a longer stride (pause) is dropped and ends a bout (2.5 s) */
  double max_gap;         /* s; a gap between consecutive strides of one leg longer than this
                             ends a bout (0.5 s) */
  double turn_threshold;  /* rad; net non-sagittal rotation per stride above this flags a
                             turn (0.35 rad = 20 deg) */
} gdTemporalSettings;

GD_API extern const gdTemporalSettings gd_temporal_default_settings;

/* Number strides into bouts: strides of each side (sorted by hs) belong to
 * the same bout while each starts within max_gap of the previous one's end;
 * the two sides share bout numbers by time overlap. Sets bout and the
 * BOUT_START/BOUT_END flags. Returns the number of bouts in *nbout. */
GD_API gdStatus gd_temporal_bouts(gdStride* st, size_t n, const gdTemporalSettings* s,
                                  int* nbout);

/* Flag turns: for each stride, integrate the bias-free 3-D rate xyz[3·]
 * (rad/s, sensor frame, uniform at rate_hz) over [hs, next_hs) and take the
 * part orthogonal to the sagittal axis; over one stride of straight walking
 * it is ~0 (periodic), in a turn it is the heading change (the vertical lies
 * in that plane). Sets GD_STRIDE_TURN when its norm exceeds turn_threshold;
 * net_rot (nullable, n entries) gets the norm, rad. */
GD_API gdStatus gd_temporal_turns(gdStride* st, size_t n, const double* xyz, size_t nsamp,
                                  const double axis[3], const double bias[3], double rate_hz,
                                  const gdTemporalSettings* s, double* net_rot);

/* Temporal parameters of each stride. st[n] holds strides of one or both
 * legs (any order); contralateral events come from ev[nev] (all events,
 * time-ordered, gd_events_sort). res[n] parallel to st. O(n log nev). */
GD_API gdStatus gd_temporal_compute(gdTemporal* res, const gdStride* st, size_t n,
                                    const gdEvent* ev, size_t nev);

/* Mean, SD (n−1) and CV (% = 100·SD/|mean|) of finite values x[n] (stride
 * over `stride_bytes`, so a field of an array of structs can be passed).
 * n_used gets the count. NaN results when fewer than 1 (mean) / 2 (SD). */
typedef struct gdStat {
  double mean, sd, cv;
  size_t n;
} gdStat;

GD_API gdStat gd_temporal_stat(const double* x, size_t n, size_t stride_bytes);

/* Asymmetry index of two side means, % = 100·|l − r| / ((l + r)/2). */
GD_API double gd_temporal_asymmetry(double left, double right);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_TEMPORAL_H */
