/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: gait events from the sagittal shank rate — offline filtered-peak
 * detector (Salarian et al. 2004 rules with Greene et al. 2010 adaptive
 * thresholds; analysis layer, scratch through gdi_malloc) and stride
 * assembly. The streaming detector lives in events_stream.c (core layer). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/gyro/events.h"
#include "gaitdyn/gyro/filter_zerolag.h"
#include "events_internal.h"
#include "core/internal.h"


/* the rules both sensor kinds share (sources in events.h) */
#define EVENT_RULES                                                                            \
  .ms_lowpass_hz = 5.0, .ev_lowpass_hz = 30.0, .ms_min_rate = 50.0 * GD_DEG, .ms_adapt = 0.8,     \
  .ms_min_interval = 0.5, .ms_min_drop = 0.6, .hs_window = 1.5, .hs_min_delay = 0.05,          \
  .to_window = 1.5, .to_max_rate = -20.0 * GD_DEG, .to_refine = 0.0, .to_zero_crossing = 0,       \
  .valley_prominence = 0.35, .min_swing = 0.1, .max_swing = 1.5, .swing_ref_rate = 220.0 * GD_DEG,    \
  .swing_scale_min = 0.5, .ms_max_rel = 0.15, .hs_min_stance = 0.4, .ms_min_stride_rel = 0.7

/* shank: HS at the valley after mid-swing */
const gdEventSettings gd_events_default_settings = {EVENT_RULES, .hs_zero_crossing = 0};

/* foot: HS at the downward zero crossing before the foot-slap valley */
const gdEventSettings gd_events_foot_settings = {EVENT_RULES, .hs_zero_crossing = 1};

const char* gd_events_type_str(gdEventType t) {
  switch (t) {
    case GD_EVENT_HS: return "HS";
    case GD_EVENT_TO: return "TO";
    case GD_EVENT_MS: return "MS";
  }
  return "?";
}

size_t gd_events_capacity(size_t n, double rate_hz, const gdEventSettings* s) {
  if (!s) s = &gd_events_default_settings;
  double iv = s->ms_min_interval > 0 ? s->ms_min_interval : 1.0 / rate_hz;
  return 3 * ((size_t)((double)n / (rate_hz * iv)) + 1) + 3;
}

/* ======================================================================== */
/* helpers */

/* sub-sample offset of an extremum at i from a parabola through i−1, i, i+1 */
static double parabola(const double* y, size_t n, size_t i) {
  if (i == 0 || i + 1 >= n) return 0.0;
  double a = y[i - 1], b = y[i], c = y[i + 1];
  double den = a - 2.0 * b + c;
  if (fabs(den) < 1e-300) return 0.0;
  double d = 0.5 * (a - c) / den;
  return d > 0.5 ? 0.5 : d < -0.5 ? -0.5 : d;
}

static int is_valley(const double* y, size_t n, size_t i) {
  if (i == 0 || i + 1 >= n) return 0;
  return y[i] <= y[i - 1] && y[i] < y[i + 1];
}

/* rise of y above the valley at i towards direction dir (+1/−1) before the
 * signal goes below y[i] or leaves [lo, hi] */
static double valley_rise(const double* y, size_t i, int dir, size_t lo, size_t hi) {
  double top = y[i];
  for (long j = (long)i + dir; j >= (long)lo && j <= (long)hi; j += dir) {
    if (y[j] < y[i]) break;
    if (y[j] > top) top = y[j];
  }
  return top - y[i];
}

static int cmp_event(const void* a, const void* b) {
  const gdEvent* x = a;
  const gdEvent* y = b;
  if (x->time < y->time) return -1;
  if (x->time > y->time) return 1;
  return (x->type > y->type) - (x->type < y->type);
}

void gd_events_sort(gdEvent* ev, size_t n) {
  if (ev && n > 1) qsort(ev, n, sizeof *ev, cmp_event);
}

/* ======================================================================== */
/* offline detector */

/* candidate MS: local maxima above thr, greedy suppression within min_gap
 * samples (the larger peak wins, Salarian 2004) */
static size_t find_ms(long* ms, const double* y, size_t n, double thr, size_t min_gap,
                      size_t drop_win, double drop) {
  size_t m = 0;
  for (size_t i = 1; i + 1 < n; i++) {
    if (!(y[i] > thr && y[i] >= y[i - 1] && y[i] > y[i + 1])) continue;
    /* Greene th1: the rate must have been well below the peak before it */
    size_t lo = i > drop_win ? i - drop_win : 0;
    double mn = y[i];
    for (size_t j = lo; j < i; j++)
      if (y[j] < mn) mn = y[j];
    if (y[i] - mn < drop * y[i]) continue;
    /* suppression against the last kept peak */
    if (m > 0 && i - (size_t)ms[m - 1] < min_gap) {
      if (y[i] > y[ms[m - 1]]) ms[m - 1] = (long)i;
      continue;
    }
    ms[m++] = (long)i;
  }
  return m;
}

static int cmp_double(const void* a, const void* b);

/* the first valley of y in [from, hi) below `below` that rises by prom after it before hi (or is
 * the window's last sample); -1: none. im: the MS the rise may not pass back over */
static long first_valley(const double* y, size_t n, size_t im, size_t from, size_t hi, double below,
                         double prom) {
  for (size_t i = from; i < hi; i++) {
    if (!is_valley(y, n, i) || !(y[i] < below)) continue;
    if (valley_rise(y, i, +1, im, hi) < prom && i + 1 < hi) continue;
    return (long)i;
  }
  return -1;
}

/* median of x[0..k), sorted in place; 0 when k = 0 */
static double median(double* x, size_t k) {
  if (k == 0) return 0.0;
  qsort(x, k, sizeof *x, cmp_double);
  return k % 2 ? x[k / 2] : 0.5 * (x[k / 2 - 1] + x[k / 2]);
}

/* MS-to-MS intervals of one leg longer than this are pauses, not strides (s; the strides'
 * max_stride_time of gd_temporal_default_settings) */
#define TYPICAL_STRIDE_MAX_S 2.5

/* the walker's typical swing (docs/gyro.md §4.3) from the MS candidates above swing_scale_min ·
 * ms_min_rate that reach at least half the largest (small first and last steps and stray peaks do
 * not count): *A their median peak, *T the median interval between consecutive ones that are
 * strides (at most max_iv samples), in samples (0 without such). 0 / 0 without candidates;
 * GD_ERR_NOMEM. ms: scratch. */
static gdStatus typical_swing(double* A, double* T, long* ms, const double* wl, size_t nl,
                              const gdEventSettings* s, size_t min_gap, size_t drop_win, double max_iv) {
  *A = 0.0, *T = 0.0;
  size_t m = find_ms(ms, wl, nl, s->swing_scale_min * s->ms_min_rate, min_gap, drop_win, s->ms_min_drop);
  if (m == 0) return GD_OK;
  double* pk = gdi_malloc(2 * m * sizeof *pk);
  if (!pk) return GD_ERR_NOMEM;
  double* iv = pk + m;
  double top = 0;
  for (size_t j = 0; j < m; j++) top = fmax(top, wl[ms[j]]);
  size_t k = 0, ni = 0;
  long last = -1;
  for (size_t j = 0; j < m; j++) {
    if (wl[ms[j]] < 0.5 * top) continue;
    pk[k++] = wl[ms[j]];
    if (last >= 0 && (double)(ms[j] - last) <= max_iv) iv[ni++] = (double)(ms[j] - last);
    last = ms[j];
  }
  *A = median(pk, k), *T = median(iv, ni);
  gdi_free(pk);
  return GD_OK;
}

gdStatus gd_events_detect(gdEvent* ev, size_t cap, size_t* nev, const double* w, size_t n,
                          double t0, double rate_hz, int side, const gdEventSettings* s) {
  return gdi_events_detect(ev, cap, nev, w, n, t0, rate_hz, side, s, NULL, NULL, 0);
}

gdStatus gdi_events_detect(gdEvent* ev, size_t cap, size_t* nev, const double* w, size_t n,
                           double t0, double rate_hz, int side, const gdEventSettings* s,
                           double* scratch, double* scratch_l, size_t scratch_l_len) {
  if (!nev || !w || !(rate_hz > 0) || (!ev && cap)) return GD_ERR_ARG;
  if (!s) s = &gd_events_default_settings;
  *nev = 0;
  if (n < 8) return GD_ERR_NODATA;
  for (size_t i = 0; i < n; i++)
    if (!isfinite(w[i])) return GD_ERR_NONFINITE;

  /* the MS search runs on a block-averaged copy at ~25 Hz (a 5 Hz
   * low-pass needs no more; 4-8× fewer filter steps); each MS is then put
   * on the peak of the lightly filtered full-rate signal */
  size_t kd = rate_hz >= 50.0 ? (size_t)(rate_hz / 25.0) : 1;
  size_t nl = n / kd;
  double rate_l = rate_hz / (double)kd;
  int lend = scratch_l && scratch_l_len >= nl + 1;
  double* own_wl = lend ? NULL : gdi_malloc((nl + 1) * sizeof(double));
  double* wl = lend ? scratch_l : own_wl;
  double* we = scratch ? scratch : gdi_malloc(n * sizeof *we);
  long* ms = gdi_malloc((nl / 2 + 2) * sizeof *ms);
  gdStatus st = GD_OK;
  if (!wl || !we || !ms) {
    st = GD_ERR_NOMEM;
    goto done;
  }
  if (nl < 4) {
    st = GD_ERR_NODATA;
    goto done;
  }
  for (size_t j = 0; j < nl; j++) {
    double a = 0;
    for (size_t i = j * kd; i < (j + 1) * kd; i++) a += w[i];
    wl[j] = a / (double)kd;
  }

  /* smooth rate for MS (Greene 2010: zero-lag 5 Hz) */
  if (s->ms_lowpass_hz > 0 && s->ms_lowpass_hz < 0.45 * rate_l)
    st = gd_filter_zerolag(wl, wl, nl, GD_LOWPASS, 2, s->ms_lowpass_hz, rate_l);
  if (st != GD_OK) goto done;

  /* lightly filtered rate for HS/TO (Salarian 2004: 30 Hz low-pass) */
  if (s->ev_lowpass_hz > 0 && s->ev_lowpass_hz < 0.45 * rate_hz)
    st = gd_filter_zerolag(we, w, n, GD_LOWPASS, 2, s->ev_lowpass_hz, rate_hz);
  else
    memcpy(we, w, n * sizeof *we);
  if (st != GD_OK) goto done;

  /* adaptive MS threshold: Greene th2 = 0.8·mean(ω | ω > mean ω) */
  double mean = 0;
  for (size_t j = 0; j < nl; j++) mean += wl[j] / (double)nl;
  double adaptive = 0;
  if (s->ms_adapt > 0) {
    double acc = 0;
    size_t c = 0;
    for (size_t j = 0; j < nl; j++)
      if (wl[j] > mean) acc += wl[j], c++;
    if (c > 0) adaptive = s->ms_adapt * acc / (double)c;
  }

  size_t min_gap = (size_t)lround(s->ms_min_interval * rate_l);
  size_t drop_win = (size_t)lround(s->to_window * rate_l);
  /* the thresholds follow the walker's own swing speed A: the MS threshold stays below
   * ms_max_rel · A (the adaptive one grows with the share of walking in the recording, the fixed
   * floor does not follow a slow walker; a small first or last step is still a step), but above
   * swing_scale_min · ms_min_rate; the HS valley prominence shrinks with A below swing_ref_rate */
  double scale = 1.0, A = 0.0, T = 0.0;
  if (s->swing_ref_rate > 0 || s->ms_max_rel > 0) {
    st = typical_swing(&A, &T, ms, wl, nl, s, min_gap > 0 ? min_gap : 1, drop_win,
                       TYPICAL_STRIDE_MAX_S * rate_l);
    if (st != GD_OK) goto done;
  }
  /* one leg does not swing twice within a fraction of its stride: of two MS closer than
   * ms_min_stride_rel · T the larger wins (a lower threshold must not take a stance-phase bump
   * for a swing) */
  if (s->ms_min_stride_rel > 0 && (double)min_gap < s->ms_min_stride_rel * T)
    min_gap = (size_t)lround(s->ms_min_stride_rel * T);
  if (s->swing_ref_rate > 0 && A > 0) scale = fmin(1.0, fmax(s->swing_scale_min, A / s->swing_ref_rate));
  double thr = fmax(adaptive, s->ms_min_rate);
  if (s->ms_max_rel > 0 && A > 0)
    thr = fmax(s->swing_scale_min * s->ms_min_rate, fmin(thr, s->ms_max_rel * A));
  size_t nms = find_ms(ms, wl, nl, thr, min_gap > 0 ? min_gap : 1, drop_win, s->ms_min_drop);
  if (nms == 0) {
    st = GD_ERR_NODATA;
    goto done;
  }

  /* back to full rate: the peak of the lightly filtered rate in the block
   * and its neighbours */
  for (size_t m = 0; m < nms; m++) {
    size_t c = (size_t)ms[m] * kd;
    size_t a = c >= kd ? c - kd : 0, b = c + 2 * kd < n ? c + 2 * kd : n;
    size_t best = a;
    for (size_t i = a; i < b; i++)
      if (we[i] > we[best]) best = i;
    ms[m] = (long)best;
  }

  /* events of each MS: TO before, HS after */
  size_t k = 0;
  size_t hs_lo = 0; /* TO must come after the previous HS */
  size_t hs_delay = (size_t)lround(s->hs_min_delay * rate_hz);
  size_t hs_win = (size_t)lround(s->hs_window * rate_hz);
  size_t to_win = (size_t)lround(s->to_window * rate_hz);
  double prom = s->valley_prominence;
  double prom_hs = prom * scale;
  size_t stance = (size_t)lround(s->hs_min_stance * rate_hz);

  for (size_t m = 0; m < nms; m++) {
    /* search windows bounded by the neighbouring MS */
    size_t im = (size_t)ms[m];
    size_t next_ms = m + 1 < nms ? (size_t)ms[m + 1] : n - 1;
    size_t prev_ms = m > 0 ? (size_t)ms[m - 1] : 0;

    /* TO: last qualifying valley before MS (Salarian: minimum < −20 deg/s) */
    long ito = -1;
    size_t lo = im > to_win ? im - to_win : 0;
    if (lo < hs_lo) lo = hs_lo;
    if (lo < prev_ms) lo = prev_ms;
    for (size_t i = im; i-- > lo + 1;) {
      if (!is_valley(we, n, i) || !(we[i] < s->to_max_rate)) continue;
      if (valley_rise(we, i, +1, lo, im) < prom) continue;
      if (valley_rise(we, i, -1, lo, im) < prom && i > lo + 1) continue;
      ito = (long)i;
      break;
    }

    /* TO refinement: the toe-release dip on the rising edge (last local
     * minimum while the rate is still negative, within to_refine) */
    if (ito >= 0 && s->to_refine > 0) {
      size_t end = (size_t)ito + (size_t)lround(s->to_refine * rate_hz);
      if (end > im) end = im;
      for (size_t i = (size_t)ito + 1; i < end && we[i] < 0; i++)
        if (is_valley(we, n, i)) ito = (long)i;
    }

    /* HS: first valley after MS below the mean rate (Greene th5), prominent */
    size_t hi = im + hs_win < next_ms ? im + hs_win : next_ms;
    if (hi > n - 1) hi = n - 1;
    size_t from = im + (hs_delay > 0 ? hs_delay : 1);
    long ihs = first_valley(we, n, im, from, hi, mean, prom_hs);
    /* a contact starts a stance: with another swing to come, a valley less than hs_min_stance
     * before its MS is that swing's pre-swing valley, not this one's contact (after a small first
     * step whose contact valley is too shallow); the contact is then sought before that, with the
     * prominence in proportion to this swing's peak against the walker's typical one */
    if (m + 1 < nms && stance > 0 && (ihs < 0 || (size_t)ihs + stance > next_ms)) {
      size_t hi2 = next_ms > stance ? next_ms - stance : 0;
      double own = A > 0 ? fmin(1.0, fmax(s->swing_scale_min, we[im] / A)) : 1.0;
      ihs = first_valley(we, n, im, from, hi2 < hi ? hi2 : hi, mean, prom_hs * own);
    }

    /* foot sensors: contact ends where the pitch rate climbs through zero */
    double to_zc = NAN;
    if (ito >= 0 && s->to_zero_crossing) {
      for (size_t i = (size_t)ito; i < im; i++)
        if (we[i] < 0 && we[i + 1] >= 0) {
          to_zc = (double)i + we[i] / (we[i] - we[i + 1]);
          ito = lround(to_zc); /* the nearest sample (the crossing may round onto i + 1) */
          break;
        }
    }

    double hs_zc = NAN;
    if (ihs >= 0 && s->hs_zero_crossing) {
      for (size_t i = (size_t)ihs; i-- > im;)
        if (we[i] >= 0 && we[i + 1] < 0) {
          hs_zc = (double)i + we[i] / (we[i] - we[i + 1]);
          ihs = lround(hs_zc);
          break;
        }
    }

    /* plausible swing duration (Aminian/Kiernan pairing rule): of a pair too far apart, the one
     * further from its MS goes (a swing peaks between its toe-off and its contact; on a final
     * landing too shallow to time, the valley found in the standing after it is that one) */
    if (ito >= 0 && ihs >= 0) {
      double sw = (double)(ihs - ito) / rate_hz;
      if (sw < s->min_swing) ito = -1;
      else if (sw > s->max_swing) *((size_t)ihs - im > im - (size_t)ito ? &ihs : &ito) = -1;
    }

    /* emit in time order: TO, MS, HS */
    long idx[3] = {ito, (long)im, ihs};
    const double* src[3] = {we, we, we};
    gdEventType ty[3] = {GD_EVENT_TO, GD_EVENT_MS, GD_EVENT_HS};
    for (int e = 0; e < 3; e++) {
      if (idx[e] < 0) continue;
      if (k >= cap) {
        k++;
        continue;
      }
      double frac = parabola(src[e], n, (size_t)idx[e]);
      if (e == 0 && isfinite(to_zc)) frac = to_zc - (double)idx[e];
      if (e == 2 && isfinite(hs_zc)) frac = hs_zc - (double)idx[e];
      ev[k].time = t0 + ((double)idx[e] + frac) / rate_hz;
      ev[k].index = idx[e];
      ev[k].type = ty[e];
      ev[k].side = side;
      k++;
    }
    if (ihs >= 0) hs_lo = (size_t)ihs + 1;
  }
  *nev = k;
  if (k > cap) st = GD_ERR_WORKSPACE;

done:
  gdi_free(own_wl);
  if (we != scratch) gdi_free(we);
  gdi_free(ms);
  return st;
}

/* ======================================================================== */
/* heel strikes refined by the shank accelerometer's impact (optional) */

static int cmp_double(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

static double acc_norm(const double* a, size_t i) {
  const double* v = a + 3 * i;
  return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/* time (s) of the largest |acc| in samples [lo, hi], sub-sample by a parabola; NaN: not finite */
static double impact_peak(const double* acc, size_t n, size_t lo, size_t hi, double t0, double rate_hz) {
  size_t best = lo;
  double top = -1.0;
  for (size_t i = lo; i <= hi; i++) {
    double m = acc_norm(acc, i);
    if (!isfinite(m)) return NAN;
    if (m > top) top = m, best = i;
  }
  double frac = 0.0;
  if (best > 0 && best + 1 < n) {
    double a = acc_norm(acc, best - 1), b = top, c = acc_norm(acc, best + 1);
    double den = a - 2.0 * b + c;
    if (isfinite(den) && fabs(den) > 1e-300) frac = fmax(-0.5, fmin(0.5, 0.5 * (a - c) / den));
  }
  return t0 + ((double)best + frac) / rate_hz;
}

/* the times of the leg's events just before and just after ev[e] in ev (−∞ / +∞: none) */
static void leg_neighbours(const gdEvent* ev, size_t nev, size_t e, int side, double* before, double* after) {
  *before = -INFINITY, *after = INFINITY;
  for (size_t j = e; j-- > 0;)
    if (ev[j].side == side) {
      *before = ev[j].time;
      break;
    }
  for (size_t j = e + 1; j < nev; j++)
    if (ev[j].side == side) {
      *after = ev[j].time;
      break;
    }
}

gdStatus gd_events_refine_hs_impact(gdEvent* ev, size_t nev, int side, const double* acc, size_t n,
                                    double t0, double rate_hz, double before_s, double after_s,
                                    size_t* n_refined) {
  if (n_refined) *n_refined = 0;
  if ((!ev && nev) || !acc || n < 3 || !(rate_hz > 0) || !(before_s >= 0) || !(after_s > 0))
    return GD_ERR_ARG;
  size_t nhs = 0;
  for (size_t e = 0; e < nev; e++) nhs += ev[e].side == side && ev[e].type == GD_EVENT_HS;
  if (nhs == 0) return GD_OK;
  double* peak = gdi_malloc(2 * nhs * sizeof *peak); /* per HS its impact time, then the lags */
  if (!peak) return GD_ERR_NOMEM;
  double* lag = peak + nhs;
  size_t k = 0, nl = 0;
  gdStatus st = GD_OK;
  for (size_t e = 0; e < nev; e++) {
    if (ev[e].side != side || ev[e].type != GD_EVENT_HS) continue;
    double c = (ev[e].time - t0) * rate_hz; /* fractional sample of the HS */
    double lo = ceil(c - before_s * rate_hz), hi = floor(c + after_s * rate_hz);
    peak[k] = NAN;
    if (lo < 0) lo = 0;
    if (hi > (double)(n - 1)) hi = (double)(n - 1);
    if (hi > lo) {
      peak[k] = impact_peak(acc, n, (size_t)lo, (size_t)hi, t0, rate_hz);
      if (isnan(peak[k])) {
        st = GD_ERR_NONFINITE;
        goto done;
      }
      lag[nl++] = peak[k] - ev[e].time;
    }
    k++;
  }
  if (nl == 0) goto done;
  qsort(lag, nl, sizeof *lag, cmp_double);
  double med = nl % 2 ? lag[nl / 2] : 0.5 * (lag[nl / 2 - 1] + lag[nl / 2]);
  k = 0;
  for (size_t e = 0; e < nev; e++) {
    if (ev[e].side != side || ev[e].type != GD_EVENT_HS) continue;
    double tb, ta;
    leg_neighbours(ev, nev, e, side, &tb, &ta);
    /* the leg's events keep their order (a heel strike next to another event of the leg, as on a
     * stance or a swing shorter than the window, stays) */
    if (!isnan(peak[k]) && peak[k] - med > tb && peak[k] - med < ta) {
      ev[e].time = peak[k] - med;
      double idx = floor((ev[e].time - t0) * rate_hz + 0.5);
      ev[e].index = idx < 0 ? 0 : idx > (double)(n - 1) ? (long)(n - 1) : (long)idx;
      if (n_refined) (*n_refined)++;
    }
    k++;
  }
  gd_events_sort(ev, nev);
done:
  gdi_free(peak);
  return st;
}

/* ======================================================================== */
/* toe-offs timed by the knee's flexion rate (optional, with a thigh sensor) */

/* fractional sample of the peak of the knee's flexion rate wt − ws from `before` samples before
 * the toe-off's valley ito to the shank rate's upward zero crossing after it (searched up to
 * end); NaN: no crossing. ws, wt: filtered rates, end + 1 < n. */
static double knee_peak(const double* ws, const double* wt, size_t ito, size_t end, size_t before) {
  size_t zc = ito;
  while (zc < end && !(ws[zc] < 0 && ws[zc + 1] >= 0)) zc++;
  if (zc >= end) return NAN;
  size_t a = ito > before ? ito - before : 1, ik = a;
  for (size_t i = a; i <= zc + 1; i++)
    if (wt[i] - ws[i] > wt[ik] - ws[ik]) ik = i;
  double y0 = wt[ik - 1] - ws[ik - 1], y1 = wt[ik] - ws[ik], y2 = wt[ik + 1] - ws[ik + 1];
  double den = y0 - 2.0 * y1 + y2, frac = 0.0; /* a parabola through a true maximum only */
  if (den < 0) frac = fmax(-0.5, fmin(0.5, 0.5 * (y0 - y2) / den));
  return (double)ik + frac;
}

/* the last sample a toe-off's search may reach: before this swing's mid-swing (the next MS of
 * the leg in ev after e), within GD_TO_KNEE_AFTER_S, and inside the recording */
static size_t knee_search_end(const gdEvent* ev, size_t nev, size_t e, int side, size_t n, double rate_hz) {
  size_t end = n - 2, cap = (size_t)ev[e].index + (size_t)lround(GD_TO_KNEE_AFTER_S * rate_hz);
  if (cap < end) end = cap;
  for (size_t j = e + 1; j < nev; j++)
    if (ev[j].side == side && ev[j].type == GD_EVENT_MS) {
      if (ev[j].index > ev[e].index && (size_t)ev[j].index < end) end = (size_t)ev[j].index;
      break;
    }
  return end;
}

/* the rates of samples [lo, hi) low-passed as the detector sees the shank (s->ev_lowpass_hz; as
 * given when 0) into ws, wt */
static gdStatus knee_window(double* ws, double* wt, const double* w_shank, const double* w_thigh, size_t lo,
                            size_t hi, double rate_hz, const gdEventSettings* s) {
  size_t m = hi - lo;
  if (s->ev_lowpass_hz > 0 && s->ev_lowpass_hz < 0.45 * rate_hz) {
    GD_TRY(gd_filter_zerolag(ws, w_shank + lo, m, GD_LOWPASS, 2, s->ev_lowpass_hz, rate_hz));
    return gd_filter_zerolag(wt, w_thigh + lo, m, GD_LOWPASS, 2, s->ev_lowpass_hz, rate_hz);
  }
  memcpy(ws, w_shank + lo, m * sizeof *ws);
  memcpy(wt, w_thigh + lo, m * sizeof *wt);
  return GD_OK;
}

gdStatus gd_events_refine_to_knee(gdEvent* ev, size_t nev, int side, const double* w_shank,
                                  const double* w_thigh, size_t n, double t0, double rate_hz,
                                  const gdEventSettings* s, size_t* n_refined) {
  if (n_refined) *n_refined = 0;
  if ((!ev && nev) || !w_shank || !w_thigh || n < 8 || !(rate_hz > 0)) return GD_ERR_ARG;
  if (!s) s = &gd_events_default_settings;
  for (size_t i = 0; i < n; i++)
    if (!isfinite(w_shank[i]) || !isfinite(w_thigh[i])) return GD_ERR_NONFINITE;
  /* each toe-off's rates are filtered over its search window and GD_TO_KNEE_MARGIN_S either
   * side, where the zero-lag filter's end transients have died out: scratch of two windows,
   * not of the recording (a day at 100 Hz would need 138 MB) */
  size_t before = (size_t)lround(GD_TO_KNEE_BEFORE_S * rate_hz);
  size_t margin = (size_t)lround(GD_TO_KNEE_MARGIN_S * rate_hz) + 8, wmax = 0;
  for (size_t e = 0; e < nev; e++) {
    if (ev[e].side != side || ev[e].type != GD_EVENT_TO || ev[e].index < 1 || ev[e].index > (long)n - 3) continue;
    size_t i = (size_t)ev[e].index, end = knee_search_end(ev, nev, e, side, n, rate_hz);
    size_t lo = i > before + margin ? i - before - margin : 0, hi = end + 2 + margin < n ? end + 2 + margin : n;
    if (hi - lo > wmax) wmax = hi - lo;
  }
  if (wmax == 0) return GD_OK;
  double* ws = gdi_malloc(2 * wmax * sizeof *ws);
  if (!ws) return GD_ERR_NOMEM;
  double* wt = ws + wmax;
  gdStatus st = GD_OK;
  for (size_t e = 0; e < nev && st == GD_OK; e++) {
    if (ev[e].side != side || ev[e].type != GD_EVENT_TO || ev[e].index < 1 || ev[e].index > (long)n - 3) continue;
    size_t i = (size_t)ev[e].index, end = knee_search_end(ev, nev, e, side, n, rate_hz);
    size_t lo = i > before + margin ? i - before - margin : 0, hi = end + 2 + margin < n ? end + 2 + margin : n;
    st = knee_window(ws, wt, w_shank, w_thigh, lo, hi, rate_hz, s);
    if (st != GD_OK) break;
    double k = knee_peak(ws, wt, i - lo, end - lo, before), tb, ta;
    if (isnan(k)) continue;
    k += (double)lo;
    /* the leg's events keep their order: a peak at or before the previous one (the contact of a
     * stance shorter than the search's reach back) or at or after the next leaves the toe-off */
    leg_neighbours(ev, nev, e, side, &tb, &ta);
    if (!(t0 + k / rate_hz > tb && t0 + k / rate_hz < ta)) continue;
    ev[e].time = t0 + k / rate_hz;
    ev[e].index = lround(k);
    if (n_refined) (*n_refined)++;
  }
  gdi_free(ws);
  if (st == GD_OK) gd_events_sort(ev, nev);
  return st;
}

gdStatus gd_events_refine_to_foot(gdEvent* ev, size_t nev, int side, const double* w_foot, size_t n,
                                  double t0, double rate_hz, const gdEventSettings* s, size_t* n_refined) {
  return gd_events_fuse_to_foot(ev, nev, side, w_foot, n, t0, rate_hz, s, 1.0, n_refined);
}

gdStatus gd_events_fuse_to_foot(gdEvent* ev, size_t nev, int side, const double* w_foot, size_t n, double t0,
                                double rate_hz, const gdEventSettings* s, double weight, size_t* n_refined) {
  if (n_refined) *n_refined = 0;
  if ((!ev && nev) || !w_foot || !(rate_hz > 0) || !(weight > 0 && weight <= 1)) return GD_ERR_ARG;
  if (!s) s = &gd_events_foot_settings;
  size_t cap = gd_events_capacity(n, rate_hz, s), nf = 0;
  gdEvent* fe = gdi_malloc((cap + 1) * sizeof *fe);
  if (!fe) return GD_ERR_NOMEM;
  gdStatus st = gd_events_detect(fe, cap, &nf, w_foot, n, t0, rate_hz, side, s);
  if (st == GD_ERR_NODATA) st = GD_OK, nf = 0; /* a foot that does not swing: nothing to move */
  size_t nt = 0; /* the foot's toe-offs, in time order */
  for (size_t j = 0; j < nf; j++)
    if (fe[j].type == GD_EVENT_TO) fe[nt++] = fe[j];
  gd_events_sort(fe, nt);
  for (size_t e = 0; e < nev && st == GD_OK && nt > 0; e++) {
    if (ev[e].side != side || ev[e].type != GD_EVENT_TO) continue;
    size_t lo = 0, hi = nt; /* the first foot toe-off at or after this one (a day: 10^5 of them) */
    while (lo < hi) {
      size_t mid = lo + (hi - lo) / 2;
      if (fe[mid].time < ev[e].time) lo = mid + 1;
      else hi = mid;
    }
    /* the nearer of it and the one before (a tie: the later) */
    size_t j = lo == nt || (lo > 0 && ev[e].time - fe[lo - 1].time < fe[lo].time - ev[e].time) ? lo - 1 : lo;
    if (!(fabs(fe[j].time - ev[e].time) <= GD_TO_FOOT_WINDOW_S)) continue;
    /* weight 1: the foot's time and sample exactly */
    double t = weight == 1 ? fe[j].time : (1 - weight) * ev[e].time + weight * fe[j].time, tb, ta;
    leg_neighbours(ev, nev, e, side, &tb, &ta);
    if (!(t > tb && t < ta)) continue;
    ev[e].index = weight == 1 ? fe[j].index : lround((t - t0) * rate_hz);
    ev[e].time = t;
    if (n_refined) (*n_refined)++;
  }
  gdi_free(fe);
  if (st == GD_OK) gd_events_sort(ev, nev);
  return st;
}

/* ======================================================================== */
/* strides */

gdStatus gd_events_strides(gdStride* st, size_t cap, size_t* nst, const gdEvent* ev, size_t nev,
                           int side, double max_stride_s) {
  if (!nst || (!ev && nev) || (!st && cap)) return GD_ERR_ARG;
  *nst = 0;
  size_t k = 0;
  long hs = -1; /* position in ev of the open HS */
  long to = -1, ms = -1;
  int bad = 0;  /* the open stride has a repeated TO or MS, or MS before TO */
  for (size_t i = 0; i < nev; i++) {
    if (ev[i].side != side) continue;
    if (ev[i].type == GD_EVENT_TO) {
      if (hs >= 0 && to < 0 && ms < 0) to = (long)i;
      else bad = 1;
    } else if (ev[i].type == GD_EVENT_MS) {
      if (hs >= 0 && to >= 0 && ms < 0) ms = (long)i;
      else bad = 1;
    } else {
      /* a heel strike closes the open stride when it is complete */
      if (hs >= 0 && to >= 0 && ms >= 0 && !bad) {
        double T = ev[i].time - ev[hs].time;
        if (max_stride_s <= 0 || T <= max_stride_s) {
          if (k < cap) {
            gdStride* s = &st[k];
            s->side = side;
            s->hs = ev[hs].index, s->to = ev[to].index, s->ms = ev[ms].index, s->next_hs = ev[i].index;
            s->hs_time = ev[hs].time, s->to_time = ev[to].time, s->ms_time = ev[ms].time;
            s->next_hs_time = ev[i].time;
            s->bout = 0;
            s->flags = 0;
          }
          k++;
        }
      }
      hs = (long)i, to = -1, ms = -1, bad = 0;
    }
  }
  *nst = k < cap ? k : cap;
  return k > cap ? GD_ERR_WORKSPACE : GD_OK;
}
