/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Candidate toe-off markers on a shank gyroscope's sagittal rate (and on the
 * knee's flexion rate when a thigh is measured), timed from the detector's
 * pre-swing valley, and error statistics grouped by foot or subject, for the
 * tests that compare them on the real walks, the force-plate marker data and
 * the normative curves (docs/gyro.md §4.2). None of them is a fixed deg/s
 * level: each is a point of the rate's own rise after the valley.
 *
 * Markers (rate forward swing positive; the valley is negative):
 *  - valley: the detector's toe-off (the shank's fastest backward rotation);
 *  - zc: the rate's upward zero crossing after it (the shank's most backward
 *    inclination, in early swing);
 *  - vz25/vz50/vz75: 25/50/75 % of the time from the valley to zc;
 *  - depth50/depth75: the rate has risen 50/75 % of the way from the valley
 *    to zero;
 *  - rise10/rise30: 10/30 % of the way from the valley to the swing peak;
 *  - steep: the steepest rise (largest angular acceleration) before the peak;
 *  - knee: gd_events_refine_to_knee (events.h), the peak of the knee's
 *    flexion rate (thigh rate − shank rate) from 0.1 s before the valley to
 *    zc. Physics: in pre-swing the push-off of the loaded foot drives the knee
 *    into flexion; once the toe leaves nothing drives it any more and the
 *    knee's flexion slows (it extends in late swing), so its flexion rate
 *    peaks at the toe-off. On the shank's rate it is where the shank's
 *    forward angular acceleration catches up with the thigh's: after the
 *    valley (zero there) on every set but OpenSim's, whose valley comes
 *    1-30 ms after the plate's toe-off.
 * Header-only, for tests. */
#ifndef GAITDYN_TESTS_TO_MARKERS_H
#define GAITDYN_TESTS_TO_MARKERS_H

#include <math.h>
#include <stddef.h>

#include "gaitdyn/gyro/events.h"

enum {
  TOM_VALLEY, TOM_ZC, TOM_VZ25, TOM_VZ50, TOM_VZ75, TOM_DEPTH50, TOM_DEPTH75,
  TOM_RISE10, TOM_RISE30, TOM_STEEP, TOM_KNEE, TOM_N
};
static const char* const tom_name[TOM_N] = {
    "valley (no thigh)", "zero crossing", "25 % valley->zc", "50 % valley->zc", "75 % valley->zc",
    "50 % of depth", "75 % of depth", "10 % of rise", "30 % of rise", "steepest rise",
    "knee peak (with thigh)"};

/* first upward crossing of level by y in samples [a, b], fractional sample; NaN: none */
static inline double tom_up(const double* y, size_t a, size_t b, double level) {
  for (size_t i = a; i < b; i++)
    if (y[i] < level && y[i + 1] >= level) return (double)i + (level - y[i]) / (y[i + 1] - y[i]);
  return NAN;
}

/* the markers of one toe-off: w the shank's rate as the detector sees it (rad/s, 30 Hz zero-lag
 * low-passed), wt the thigh's (same filter; NULL: no knee marker), sample i at t0 + i/rate; t_to
 * the detector's toe-off (valley), t_ms the mid-swing after it. out[TOM_N]: times, s (NaN: not
 * found) */
static inline void tom_markers(double out[TOM_N], const double* w, const double* wt, size_t n, double t0,
                               double rate, double t_to, double t_ms) {
  for (int k = 0; k < TOM_N; k++) out[k] = NAN;
  long c = lround((t_to - t0) * rate), m = lround((t_ms - t0) * rate);
  if (c < 3 || m <= c || (size_t)m + 4 >= n) return; /* the peak search and the knee's parabola stay inside */
  size_t iv = (size_t)c; /* the valley's sample (the detector's time is the parabola's) */
  for (size_t i = (size_t)c - 2; i <= (size_t)c + 2; i++)
    if (w[i] < w[iv]) iv = i;
  size_t ip = iv; /* the swing peak */
  for (size_t i = iv; i <= (size_t)m + 2; i++)
    if (w[i] > w[ip]) ip = i;
  double wv = w[iv], wp = w[ip];
  double zc = tom_up(w, iv, ip, 0.0);
  out[TOM_VALLEY] = t_to;
  out[TOM_ZC] = t0 + zc / rate;
  const double f[3] = {0.25, 0.5, 0.75};
  for (int k = 0; k < 3; k++) out[TOM_VZ25 + k] = t_to + f[k] * (out[TOM_ZC] - t_to);
  out[TOM_DEPTH50] = t0 + tom_up(w, iv, ip, 0.5 * wv) / rate;
  out[TOM_DEPTH75] = t0 + tom_up(w, iv, ip, 0.25 * wv) / rate;
  out[TOM_RISE10] = t0 + tom_up(w, iv, ip, wv + 0.1 * (wp - wv)) / rate;
  out[TOM_RISE30] = t0 + tom_up(w, iv, ip, wv + 0.3 * (wp - wv)) / rate;
  size_t is = iv + 1;
  for (size_t i = iv + 1; i < ip; i++)
    if (w[i + 1] - w[i - 1] > w[is + 1] - w[is - 1]) is = i;
  out[TOM_STEEP] = t0 + (double)is / rate;
  if (!wt) return;
  gdEvent ev[2] = {{.time = t_to, .index = (long)iv, .type = GD_EVENT_TO, .side = GD_RIGHT},
                   {.time = t_ms, .index = m, .type = GD_EVENT_MS, .side = GD_RIGHT}};
  gdEventSettings given = gd_events_default_settings;
  given.ev_lowpass_hz = 0; /* w and wt come filtered */
  size_t moved = 0;
  if (gd_events_refine_to_knee(ev, 2, GD_RIGHT, w, wt, n, t0, rate, &given, &moved) == GD_OK && moved == 1)
    out[TOM_KNEE] = ev[0].time;
}

/* errors of one marker against one reference, grouped (by foot, or by subject) */
#define TOM_MAXG 48
typedef struct tomStats {
  double s[TOM_MAXG], s2[TOM_MAXG];
  int n[TOM_MAXG], total;
  double emin, emax; /* the smallest and largest error */
} tomStats;

static inline void tom_add(tomStats* st, int g, double e) {
  if (g < 0 || g >= TOM_MAXG || isnan(e)) return;
  st->s[g] += e, st->s2[g] += e * e, st->n[g]++;
  st->emin = st->total ? fmin(st->emin, e) : e, st->emax = st->total ? fmax(st->emax, e) : e, st->total++;
}

/* summary of tomStats, s: n errors; bias, SD; the SD within a group (pooled) and of the groups'
 * means; the lowest and highest group mean */
typedef struct tomSummary {
  int n, ngroups;
  double bias, sd, within, across, lo, hi;
} tomSummary;

static inline tomSummary tom_summary(const tomStats* st) {
  tomSummary r = {0, 0, NAN, NAN, NAN, NAN, INFINITY, -INFINITY};
  double s = 0, s2 = 0, ss_within = 0, gm = 0, gm2 = 0;
  int df = 0;
  for (int g = 0; g < TOM_MAXG; g++) {
    if (!st->n[g]) continue;
    double m = st->s[g] / st->n[g];
    r.n += st->n[g], r.ngroups++;
    s += st->s[g], s2 += st->s2[g];
    ss_within += st->s2[g] - st->n[g] * m * m, df += st->n[g] - 1;
    gm += m, gm2 += m * m;
    r.lo = fmin(r.lo, m), r.hi = fmax(r.hi, m);
  }
  if (!r.n) return r;
  r.bias = s / r.n;
  if (r.n > 1) r.sd = sqrt(fmax(0.0, (s2 - r.n * r.bias * r.bias) / (r.n - 1)));
  if (df > 0) r.within = sqrt(fmax(0.0, ss_within / df));
  if (r.ngroups > 1) r.across = sqrt(fmax(0.0, (gm2 - gm * gm / r.ngroups) / (r.ngroups - 1)));
  return r;
}

#endif /* GAITDYN_TESTS_TO_MARKERS_H */
