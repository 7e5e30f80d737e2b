/* SPDX-License-Identifier: MIT */
/* gaitdyn: streaming gait-event detector (core layer: libm only, no heap,
 * O(1) per sample). A causal 2nd-order Butterworth low-pass feeds a
 * hysteresis extremum tracker; confirmed peaks and valleys are labelled MS,
 * TO and HS by the rules of the offline detector (Salarian et al. 2004):
 * MS = peak above ms_min_rate, HS = first valley after MS (foot sensors:
 * the first downward zero crossing), TO = last valley below to_max_rate
 * before MS. Event times are corrected for the filter's low-frequency group
 * delay. */
#include <math.h>

#include "gaitdyn/core/events_stream.h"
#include "gaitdyn/core/filter.h"


#define STREAM_RULES                                                                      \
  .rate_hz = 100.0, .lowpass_hz = 15.0, .hysteresis = 20.0 * GD_DEG, .max_confirm = 0.15,    \
  .ms_min_rate = 50.0 * GD_DEG, .to_max_rate = -20.0 * GD_DEG, .to_refine = 0.0, .hs_max_rate = 0.0, \
  .hs_min_delay = 0.05, .hs_window = 1.5, .to_window = 1.5, .ms_min_interval = 0.5

const gdEventStreamSettings gd_events_stream_default_settings = {STREAM_RULES, .hs_zero_crossing = 0};
const gdEventStreamSettings gd_events_stream_foot_settings = {STREAM_RULES, .hs_zero_crossing = 1};

/* low-frequency group delay of a biquad cascade, samples:
 * τ(0) = Σ k·b_k / Σ b_k − Σ k·a_k / Σ a_k per section */
static double group_delay0(const gdFilter* f) {
  double tau = 0;
  for (int k = 0; k < f->nsec; k++) {
    const gdBiquad* q = &f->sec[k];
    double sb = q->b0 + q->b1 + q->b2, sa = 1.0 + q->a1 + q->a2;
    tau += (q->b1 + 2.0 * q->b2) / sb - (q->a1 + 2.0 * q->a2) / sa;
  }
  return tau;
}

gdStatus gd_events_stream_init(gdEventStream* d, const gdEventStreamSettings* s) {
  if (!d) return GD_ERR_ARG;
  if (!s) s = &gd_events_stream_default_settings;
  if (!(s->rate_hz > 0) || !(s->hysteresis > 0) || s->max_confirm < 0 || s->hs_window < 0 ||
      s->to_window < 0 || s->ms_min_interval < 0 || s->hs_min_delay < 0)
    return GD_ERR_ARG;
  if (!(s->lowpass_hz > 0 && s->lowpass_hz < 0.45 * s->rate_hz)) return GD_ERR_ARG;
  d->s = *s;
  gdStatus st = gd_filter_design(&d->lp, GD_LOWPASS, 2, s->lowpass_hz, s->rate_hz);
  if (st != GD_OK) return st;
  d->delay = group_delay0(&d->lp);
  d->confirm_n = (long)lround(s->max_confirm * s->rate_hz);
  if (d->confirm_n < 1) d->confirm_n = 1;
  d->n = 0;
  d->y_prev = 0;
  d->seek_max = 1;
  d->ext_val = -HUGE_VAL;
  d->ext_idx = -1;
  d->ext_left = d->ext_right = 0;
  d->to_ok = 0;
  d->to_time = 0;
  d->to_idx = -1;
  d->to_valley_idx = -1;
  d->y_prev2 = 0;
  d->hs_pending = 0;
  d->ms_idx = -1;
  return GD_OK;
}

/* sub-sample offset of the candidate from a parabola through its neighbours */
static double refine(const gdEventStream* d) {
  double a = d->ext_left, b = d->ext_val, c = d->ext_right;
  double den = a - 2.0 * b + c;
  if (d->ext_idx <= 0 || fabs(den) < 1e-300) return 0.0;
  double x = 0.5 * (a - c) / den;
  return x > 0.5 ? 0.5 : x < -0.5 ? -0.5 : x;
}

static void emit(gdEventStream* d, gdEvent* e, gdEventType type, double pos) {
  double p = pos - d->delay;
  e->time = p / d->s.rate_hz;
  e->index = (long)lround(p);
  e->type = type;
  e->side = 0;
}

/* a confirmed peak: MS when tall enough and far enough from the last MS */
static int on_peak(gdEventStream* d, double pos, gdEvent* out) {
  int k = 0;
  double r = d->s.rate_hz;
  /* the first sample is no peak: the rate may have been higher before it */
  if (!(d->ext_val > d->s.ms_min_rate) || d->ext_idx == 0) return 0;
  if (d->ms_idx >= 0 && (double)(d->ext_idx - d->ms_idx) < d->s.ms_min_interval * r) return 0;
  if (d->to_ok && (double)(d->ext_idx - d->to_idx) <= d->s.to_window * r)
    emit(d, &out[k++], GD_EVENT_TO, d->to_time);
  emit(d, &out[k++], GD_EVENT_MS, pos);
  d->ms_idx = d->ext_idx;
  d->hs_pending = 1;
  d->to_ok = 0;
  return k;
}

/* a confirmed valley: HS after MS (valley rule), else a TO candidate */
static int on_valley(gdEventStream* d, double pos, gdEvent* out) {
  double r = d->s.rate_hz;
  if (d->hs_pending && !d->s.hs_zero_crossing) {
    double dt = (double)(d->ext_idx - d->ms_idx) / r;
    if (dt >= d->s.hs_min_delay && dt <= d->s.hs_window && d->ext_val < d->s.hs_max_rate) {
      emit(d, out, GD_EVENT_HS, pos);
      d->hs_pending = 0;
      d->to_ok = 0;
      return 1;
    }
    if (dt < d->s.hs_min_delay || d->ext_val >= d->s.hs_max_rate) return 0;
  }
  if (d->ext_val < d->s.to_max_rate) {
    d->to_ok = 1;
    d->to_idx = d->ext_idx;
    d->to_valley_idx = d->ext_idx;
    d->to_time = pos;
  }
  return 0;
}

int gd_events_stream_step(gdEventStream* d, double w, gdEvent out[3]) {
  /* hold the last value over non-finite samples */
  double x = isfinite(w) ? w : d->y_prev;
  if (d->n == 0) gd_filter_reset(&d->lp, x);
  double y = gd_filter_step(&d->lp, x);
  long i = d->n;
  int k = 0;

  /* the sample after the candidate is its right neighbour */
  if (d->ext_idx == i - 1) d->ext_right = y;

  if (d->seek_max) {
    if (y > d->ext_val) {
      d->ext_val = y, d->ext_idx = i, d->ext_left = i > 0 ? d->y_prev : y, d->ext_right = y;
    } else if (d->ext_val - y >= d->s.hysteresis || i - d->ext_idx >= d->confirm_n) {
      /* peak confirmed: the rate fell back by the hysteresis, or timed out */
      k += on_peak(d, (double)d->ext_idx + refine(d), out + k);
      d->seek_max = 0;
      d->ext_val = y, d->ext_idx = i, d->ext_left = d->y_prev, d->ext_right = y;
    }
  } else {
    if (y < d->ext_val) {
      d->ext_val = y, d->ext_idx = i, d->ext_left = i > 0 ? d->y_prev : y, d->ext_right = y;
    } else if (y - d->ext_val >= d->s.hysteresis || i - d->ext_idx >= d->confirm_n) {
      /* valley confirmed */
      k += on_valley(d, (double)d->ext_idx + refine(d), out + k);
      d->seek_max = 1;
      d->ext_val = y, d->ext_idx = i, d->ext_left = d->y_prev, d->ext_right = y;
    }
  }

  /* foot rule: HS where the rate crosses zero downwards after MS (interpolated) */
  if (d->s.hs_zero_crossing && d->hs_pending && i >= 1 && d->y_prev >= 0 && y < 0 &&
      (double)(i - d->ms_idx) >= d->s.hs_min_delay * d->s.rate_hz) {
    emit(d, out + k++, GD_EVENT_HS, (double)(i - 1) + d->y_prev / (d->y_prev - y));
    d->hs_pending = 0;
    d->to_ok = 0;
  }

  /* TO refinement: a local minimum of the rising rate (toe-release dip)
   * below zero within to_refine after the TO valley moves the TO there */
  if (d->to_ok && i >= 2 && d->y_prev < d->y_prev2 && d->y_prev <= y && d->y_prev < 0 &&
      (double)(i - 1 - d->to_valley_idx) <= d->s.to_refine * d->s.rate_hz && i - 1 > d->to_valley_idx) {
    d->to_idx = i - 1;
    d->to_time = (double)(i - 1);
  }

  /* a heel strike that did not come within the window is given up */
  if (d->hs_pending && (double)(i - d->ms_idx) > d->s.hs_window * d->s.rate_hz) d->hs_pending = 0;

  d->y_prev2 = d->y_prev;
  d->y_prev = y;
  d->n++;
  return k;
}

double gd_events_stream_max_delay(const gdEventStream* d, gdEventType type) {
  double base = (d->delay + (double)d->confirm_n + 1.0) / d->s.rate_hz;
  return type == GD_EVENT_TO ? base + d->s.to_window : base;
}
