/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The contact reference of the Marpino walks from the foot pressure, and the
 * scoring of detected events against it (docs/gyro.md §4.2), for the
 * tests that use it. Per foot, from the heel (Ext2) and toe (Ext1) pressure
 * (raw ADC counts, uncalibrated, drifting unloaded level):
 *  - swings: runs of at least 0.2 s where both sensors are within 15 % of
 *    their range (1st-99th percentile) above their running minimum over ±1 s
 *    and the foot IMU turns faster than 100 deg/s; runs less than 0.1 s apart
 *    are one swing; the first swing's start (lift-off from standing) and the
 *    last swing's end (final landing) are not scored;
 *  - heel strike after a swing: the start of the heel's rise (back from its
 *    10 %-of-rise crossing to within max(3 noise SD, 3 % of the rise) of the
 *    minimum before it), interpolated; a rise under 4 noise SD or 20 counts
 *    is not timed (NaN); for comparison, the same rise's crossings of 5, 20
 *    and 50 % of it (hs_at);
 *  - toe-off before a swing: the toe's fall after its push-off peak through
 *    a fraction (to_thr) of (peak − the toe's floor in that swing).
 * Windows are in seconds (the data are at 100 Hz; a resampled or
 * time-warped copy at the same rate uses the same windows).
 * Header-only, for tests; needs test.h and gaitdyn's headers. */
#ifndef GAITDYN_TESTS_MARPINO_REF_H
#define GAITDYN_TESTS_MARPINO_REF_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/gyro/gait.h"

#define MAXREF 16
#define MAXSW 24
#define NTHR 4
static const double to_thr[NTHR] = {0.10, 0.05, 0.20, 0.30}; /* [0] is the reference */
#define NHSQ 3
static const double hs_q[NHSQ] = {0.05, 0.20, 0.50}; /* the heel's rise timed at other levels, for comparison */

/* one foot's reference: swings [start, end) in samples, HS and TO times (NaN: not timed) */
typedef struct footRef {
  int nsw;
  double sw0[MAXSW], sw1[MAXSW];       /* samples: swing start (toe release run) and end */
  int nhs, nto;
  double hs[MAXREF], to[NTHR][MAXREF]; /* s */
  double hs_at[NHSQ][MAXREF];          /* s: the heel's crossing of hs_q of its rise (NaN where hs is) */
  double lift, land;                   /* s: first lift-off, final landing (not scored) */
  double first_land;                   /* s: end of the first swing (the initiation step's landing) */
  double last_lift;                    /* s: start of the final swing (its end is the final landing) */
  int untimed_hs;
} footRef;

static inline int cmp_dbl(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

/* the q-quantile of x[0..n) */
static inline double quantile(const double* x, size_t n, double q) {
  double* c = malloc(n * sizeof *c);
  memcpy(c, x, n * sizeof *c);
  qsort(c, n, sizeof *c, cmp_dbl);
  double v = c[(size_t)(q * (double)(n - 1))];
  free(c);
  return v;
}

/* running minimum over ±w samples */
static inline void running_min(const double* x, size_t n, size_t w, double* out) {
  for (size_t i = 0; i < n; i++) {
    size_t a = i > w ? i - w : 0, b = i + w < n ? i + w : n - 1;
    double m = x[a];
    for (size_t j = a; j <= b; j++) m = fmin(m, x[j]);
    out[i] = m;
  }
}

static inline double minv(const double* x, size_t a, size_t b) {
  double m = x[a];
  for (size_t i = a; i < b; i++) m = fmin(m, x[i]);
  return m;
}

/* noise SD from first differences over [a, b) */
static inline double noise_sd(const double* x, size_t a, size_t b) {
  double s = 0;
  size_t k = 0;
  for (size_t i = a + 1; i < b; i++, k++) s += (x[i] - x[i - 1]) * (x[i] - x[i - 1]);
  return k ? sqrt(s / (double)k / 2.0) : 0.0;
}

/* samples in t seconds at rate */
static inline size_t ref_samples(double t, double rate) { return (size_t)lround(t * rate); }

/* the heel's rise after a swing ending at e: its peak within −0.15..+0.35 s of e (*pk), the minimum
 * before it (*fl), from *a; 0 when the heel does not rise clearly (under 4 noise SD, sd, or 20
 * counts) */
static inline int heel_rise(const double* h, size_t n, size_t e, double sd, double rate, size_t* a, size_t* pk,
                            double* fl) {
  size_t wb = ref_samples(0.15, rate), wa = ref_samples(0.35, rate);
  size_t b = e + wa < n ? e + wa : n;
  *a = e > wb ? e - wb : 0, *pk = *a;
  for (size_t i = *a; i < b; i++)
    if (h[i] > h[*pk]) *pk = i;
  *fl = minv(h, *a, *pk + 1);
  double amp = h[*pk] - *fl;
  return amp > 4.0 * sd && amp >= 20.0;
}

/* the first sample c of the rise at or above level, back from the peak pk (not before a) */
static inline size_t rise_first(const double* h, size_t a, size_t pk, double level) {
  size_t c = pk;
  while (c > a && h[c - 1] >= level) c--;
  return c;
}

/* heel onset after a swing [s0, e) (heel_rise); NaN when the heel does not rise clearly */
static inline double heel_onset(const double* h, size_t n, size_t s0, size_t e, double rate, double t0) {
  double sd = noise_sd(h, s0, e), fl;
  size_t a, pk;
  if (!heel_rise(h, n, e, sd, rate, &a, &pk, &fl)) return NAN;
  double amp = h[pk] - fl;
  size_t c = rise_first(h, a, pk, fl + 0.1 * amp);
  double lo = fl + fmax(3.0 * sd, 0.03 * amp);
  size_t o = c;
  while (o > a && h[o] > lo) o--;
  if (o + 1 > c || h[o + 1] == h[o]) return t0 + (double)o / rate;
  double f = (lo - h[o]) / (h[o + 1] - h[o]);
  return t0 + ((double)o + fmin(fmax(f, 0.0), 1.0)) / rate;
}

/* the same rise's crossing of fl + q·(peak − fl), interpolated; NaN as heel_onset */
static inline double heel_crossing(const double* h, size_t n, size_t s0, size_t e, double q, double rate,
                                   double t0) {
  double sd = noise_sd(h, s0, e), fl;
  size_t a, pk;
  if (!heel_rise(h, n, e, sd, rate, &a, &pk, &fl)) return NAN;
  double lv = fl + q * (h[pk] - fl);
  size_t c = rise_first(h, a, pk, lv);
  if (c == a || h[c] == h[c - 1]) return t0 + (double)c / rate;
  return t0 + ((double)c - 1.0 + (lv - h[c - 1]) / (h[c] - h[c - 1])) / rate;
}

/* toe release before the swing [s0, s1): the fall after the push-off peak (within 0.8 s before
 * the swing to 0.1 s into it) through thr of the range */
static inline double toe_release(const double* p, size_t n, size_t s0, size_t s1, double thr, double rate,
                                 double t0) {
  size_t wb = ref_samples(0.8, rate), wa = ref_samples(0.1, rate);
  size_t a = s0 > wb ? s0 - wb : 0, b = s0 + wa < n ? s0 + wa : n;
  size_t pk = a;
  for (size_t i = a; i < b; i++)
    if (p[i] > p[pk]) pk = i;
  double fl = minv(p, s0, s1);
  double amp = p[pk] - fl;
  if (!(amp > 4.0 * noise_sd(p, s0, s1)) || amp < 20.0) return NAN;
  double lv = fl + thr * amp;
  for (size_t i = pk; i + 1 < s1; i++)
    if (p[i] >= lv && p[i + 1] < lv) return t0 + ((double)i + (p[i] - lv) / (p[i] - p[i + 1])) / rate;
  return NAN;
}

/* the reference of one foot from heel h, toe p and the foot IMU's rate wf (rad/s, n×3) */
static inline void foot_reference(footRef* R, const double* h, const double* p, const double* wf, size_t n,
                                  double rate, double t0) {
  memset(R, 0, sizeof *R);
  double *mh = malloc(n * sizeof *mh), *mp = malloc(n * sizeof *mp);
  size_t w = ref_samples(1.0, rate);
  running_min(h, n, w, mh);
  running_min(p, n, w, mp);
  double ah = quantile(h, n, 0.99) - quantile(h, n, 0.01), ap = quantile(p, n, 0.99) - quantile(p, n, 0.01);
  size_t i = 0;
  while (i < n && R->nsw < MAXSW) {
    int low = h[i] - mh[i] < 0.15 * ah && p[i] - mp[i] < 0.15 * ap;
    if (!low) {
      i++;
      continue;
    }
    size_t j = i;
    double peak = 0;
    while (j < n && h[j] - mh[j] < 0.15 * ah && p[j] - mp[j] < 0.15 * ap) {
      const double* g = wf + 3 * j;
      peak = fmax(peak, sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]) * 180.0 / GD_PI);
      j++;
    }
    if ((double)(j - i) >= 0.2 * rate && peak > 100.0 && j < n) {
      /* two swings less than 0.1 s apart are one (walking stances last 0.4 s or more): on a weak
       * sensor a single sample over the threshold would split a swing in two */
      if (R->nsw > 0 && (double)i - R->sw1[R->nsw - 1] < 0.1 * rate) R->sw1[R->nsw - 1] = (double)j;
      else R->sw0[R->nsw] = (double)i, R->sw1[R->nsw] = (double)j, R->nsw++;
    }
    i = j;
  }
  if (R->nsw >= 2) {
    R->lift = t0 + R->sw0[0] / rate;
    R->land = t0 + R->sw1[R->nsw - 1] / rate;
    R->first_land = t0 + R->sw1[0] / rate;
    R->last_lift = t0 + R->sw0[R->nsw - 1] / rate;
    for (int k = 0; k + 1 < R->nsw; k++) { /* HS after swings 0..nsw-2 */
      double t = heel_onset(h, n, (size_t)R->sw0[k], (size_t)R->sw1[k], rate, t0);
      if (isnan(t)) R->untimed_hs++;
      for (int q = 0; q < NHSQ; q++)
        R->hs_at[q][R->nhs] = heel_crossing(h, n, (size_t)R->sw0[k], (size_t)R->sw1[k], hs_q[q], rate, t0);
      R->hs[R->nhs++] = t;
    }
    for (int k = 1; k < R->nsw; k++) { /* TO before swings 1..nsw-1 */
      for (int q = 0; q < NTHR; q++)
        R->to[q][R->nto] = toe_release(p, n, (size_t)R->sw0[k], (size_t)R->sw1[k], to_thr[q], rate, t0);
      R->nto++;
    }
  }
  free(mh);
  free(mp);
}

/* error statistics of one variant */
typedef struct stats {
  double sum_abs, sum, sum2;
  int n, missed, extra;
  double st_abs;
  int st_n;
} stats;

static inline void add_err(stats* s, double e) {
  s->sum_abs += fabs(e), s->sum += e, s->sum2 += e * e, s->n++;
}

/* match the detected events of a type and side to reference times ref[0..nref) (NaN: untimed,
 * matched but not scored) within win s; events between lo and hi that match nothing are extra */
static inline void score(stats* s, const gdGaitResult* r, int side, gdEventType type, const double* ref,
                         int nref, double lo, double hi, double win, double* matched) {
  int used[1024] = {0};
  for (int k = 0; k < nref; k++) {
    matched[k] = NAN;
    double best = win;
    long bi = -1;
    double rk = ref[k];
    for (size_t e = 0; e < r->nev && e < 1024; e++) {
      const gdEvent* ev = &r->ev[e];
      if (ev->side != side || ev->type != type || used[e]) continue;
      double d = isnan(rk) ? NAN : fabs(ev->time - rk);
      if (!isnan(rk) && d < best) best = d, bi = (long)e;
    }
    if (isnan(rk)) continue;
    if (bi < 0) {
      s->missed++;
      continue;
    }
    used[bi] = 1;
    matched[k] = r->ev[bi].time;
    if (getenv("GD_MARPINO_VERBOSE"))
      printf("    %s %s %+.1f ms\n", side ? "right" : "left", type == GD_EVENT_HS ? "HS" : "TO",
             1e3 * (r->ev[bi].time - rk));
    add_err(s, r->ev[bi].time - rk);
  }
  /* events near an untimed reference are not extra: they belong to a contact */
  for (size_t e = 0; e < r->nev && e < 1024; e++) {
    const gdEvent* ev = &r->ev[e];
    if (ev->side != side || ev->type != type || used[e] || ev->time <= lo || ev->time >= hi) continue;
    int near_untimed = 0;
    for (int k = 0; k < nref; k++) near_untimed |= isnan(ref[k]);
    if (!near_untimed) s->extra++;
  }
}

/* one foot's heel strikes scored (score() from its first lift-off + lo until the final swing's
 * start or the final landing − hi, within win): the final swing's heel strikes are the termination
 * contact's, which is not scored (as the final landing is not): the first of them is that contact
 * (*term: its time, NaN: none), any other one is extra */
static inline void score_hs(stats* s, const gdGaitResult* r, int side, const footRef* R, double lo, double hi,
                            double win, double* matched, double* term) {
  score(s, r, side, GD_EVENT_HS, R->hs, R->nhs, R->lift + lo, fmin(R->land - hi, R->last_lift), win, matched);
  int nterm = 0;
  *term = NAN;
  for (size_t e = 0; e < r->nev; e++) {
    const gdEvent* ev = &r->ev[e];
    if (ev->side != side || ev->type != GD_EVENT_HS || ev->time <= R->last_lift || ev->time >= R->land + win) continue;
    if (nterm++ == 0) *term = ev->time;
  }
  s->extra += nterm > 1 ? nterm - 1 : 0;
}

static inline void merge(stats* a, const stats* b) {
  a->sum_abs += b->sum_abs, a->sum += b->sum, a->sum2 += b->sum2;
  a->n += b->n, a->missed += b->missed, a->extra += b->extra;
}

static inline double mean_abs(const stats* s) { return s->n ? s->sum_abs / s->n : NAN; }
static inline double bias(const stats* s) { return s->n ? s->sum / s->n : NAN; }
static inline double sd(const stats* s) {
  double m = bias(s);
  return s->n > 1 ? sqrt(fmax(0.0, (s->sum2 - s->n * m * m) / (s->n - 1))) : NAN;
}

/* one line of a variant's errors: n, mean |error|, bias, SD (ms), missed, extra */
static inline void print_stats(const char* indent, const char* what, const stats* s) {
  printf("%s%s: n %d, mean |error| %.1f ms, bias %+.1f ms, SD %.1f ms, missed %d, extra %d\n", indent, what, s->n,
         1e3 * mean_abs(s), 1e3 * bias(s), 1e3 * sd(s), s->missed, s->extra);
}

#endif /* GAITDYN_TESTS_MARPINO_REF_H */
