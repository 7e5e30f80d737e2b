/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: temporal gait parameters per stride, walking bouts, turn flags
 * and summary statistics (analysis layer). Definitions: temporal.h. */
#include "gaitdyn/gyro/temporal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"

const gdTemporalSettings gd_temporal_default_settings = {
    .max_stride_time = 2.5,
    .max_gap = 0.5,
    .turn_threshold = 0.35,
};

/* ======================================================================== */
/* bouts */

static const gdStride* sort_base;

static int cmp_by_hs(const void* a, const void* b) {
  double x = sort_base[*(const size_t*)a].hs_time, y = sort_base[*(const size_t*)b].hs_time;
  return (x > y) - (x < y);
}

gdStatus gd_temporal_bouts(gdStride* st, size_t n, const gdTemporalSettings* s, int* nbout) {
  if ((!st && n) || !nbout) return GD_ERR_ARG;
  if (!s) s = &gd_temporal_default_settings;
  *nbout = 0;
  if (n == 0) return GD_OK;
  size_t* ord = gdi_malloc(n * sizeof *ord);
  if (!ord) return GD_ERR_NOMEM;
  for (size_t i = 0; i < n; i++) ord[i] = i;
  sort_base = st;
  qsort(ord, n, sizeof *ord, cmp_by_hs);

  /* a bout continues while each stride starts within max_gap of the latest
   * stride end seen so far (strides of both legs overlap in walking) */
  int bout = -1;
  double reach = -HUGE_VAL;
  for (size_t k = 0; k < n; k++) {
    gdStride* x = &st[ord[k]];
    if (x->hs_time > reach + s->max_gap) bout++;
    x->bout = bout;
    x->flags &= ~(GD_STRIDE_BOUT_START | GD_STRIDE_BOUT_END);
    if (x->next_hs_time > reach) reach = x->next_hs_time;
  }

  /* first and last stride of each side within each bout */
  for (size_t k = 0; k < n; k++) {
    gdStride* x = &st[ord[k]];
    int first = 1, last = 1;
    for (size_t j = k; j-- > 0;) {
      const gdStride* y = &st[ord[j]];
      if (y->bout != x->bout) break;
      if (y->side == x->side) {
        first = 0;
        break;
      }
    }
    for (size_t j = k + 1; j < n; j++) {
      const gdStride* y = &st[ord[j]];
      if (y->bout != x->bout) break;
      if (y->side == x->side) {
        last = 0;
        break;
      }
    }
    if (first) x->flags |= GD_STRIDE_BOUT_START;
    if (last) x->flags |= GD_STRIDE_BOUT_END;
  }
  gdi_free(ord);
  *nbout = bout + 1;
  return GD_OK;
}

/* ======================================================================== */
/* turns */

gdStatus gd_temporal_turns(gdStride* st, size_t n, const double* xyz, size_t nsamp,
                           const double axis[3], const double bias[3], double rate_hz,
                           const gdTemporalSettings* s, double* net_rot) {
  if ((!st && n) || !xyz || !axis || !(rate_hz > 0)) return GD_ERR_ARG;
  if (!s) s = &gd_temporal_default_settings;
  double b[3] = {bias ? bias[0] : 0, bias ? bias[1] : 0, bias ? bias[2] : 0};
  for (size_t k = 0; k < n; k++) {
    long i0 = st[k].hs, i1 = st[k].next_hs;
    if (i0 < 0 || i1 <= i0 || (size_t)i1 > nsamp) {
      if (net_rot) net_rot[k] = NAN;
      continue;
    }
    /* net rotation over the stride, trapezoid-free sum of rate·dt */
    double v[3] = {0, 0, 0};
    for (long i = i0; i < i1; i++)
      for (int a = 0; a < 3; a++) v[a] += (xyz[3 * i + a] - b[a]) / rate_hz;
    /* part orthogonal to the sagittal axis: heading change in a turn */
    double p = v[0] * axis[0] + v[1] * axis[1] + v[2] * axis[2];
    double q[3] = {v[0] - p * axis[0], v[1] - p * axis[1], v[2] - p * axis[2]};
    double r = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    if (net_rot) net_rot[k] = r;
    if (r > s->turn_threshold) st[k].flags |= GD_STRIDE_TURN;
    else st[k].flags &= ~GD_STRIDE_TURN;
  }
  return GD_OK;
}

/* ======================================================================== */
/* temporal parameters */

gdStatus gd_temporal_compute(gdTemporal* res, const gdStride* st, size_t n, const gdEvent* ev,
                             size_t nev) {
  if ((!res || !st) && n) return GD_ERR_ARG;
  if (!ev && nev) return GD_ERR_ARG;
  for (size_t k = 0; k < n; k++) {
    const gdStride* x = &st[k];
    gdTemporal* r = &res[k];
    double T = x->next_hs_time - x->hs_time;
    r->side = x->side;
    r->hs_time = x->hs_time;
    r->stride_time = T;
    r->stance = x->to_time - x->hs_time;
    r->swing = x->next_hs_time - x->to_time;
    r->stance_pct = 100.0 * r->stance / T;
    r->swing_pct = 100.0 * r->swing / T;
    r->cadence = 120.0 / T;
    r->bout = x->bout;
    r->flags = x->flags;

    /* contralateral events: last HS before this HS; first TO and HS in
     * stance. ev is time-ordered: binary search for hs_time, then scan
     * back one stride and forward to this TO only (O(log nev) per stride) */
    double c_hs_before = NAN, c_to = NAN, c_hs = NAN;
    size_t lo = 0, hi = nev;
    while (lo < hi) {
      size_t mid = lo + (hi - lo) / 2;
      if (ev[mid].time < x->hs_time) lo = mid + 1;
      else hi = mid;
    }
    for (size_t i = lo; i-- > 0 && ev[i].time > x->hs_time - T;) {
      if (ev[i].side != x->side && ev[i].type == GD_EVENT_HS) {
        c_hs_before = ev[i].time;
        break;
      }
    }
    for (size_t i = lo; i < nev && ev[i].time < x->to_time; i++) {
      const gdEvent* e = &ev[i];
      if (e->side == x->side || !(e->time > x->hs_time)) continue;
      if (e->type == GD_EVENT_TO && isnan(c_to)) c_to = e->time;
      if (e->type == GD_EVENT_HS && isnan(c_hs)) c_hs = e->time;
    }
    r->step_time = x->hs_time - c_hs_before;
    /* initial double support: this HS to the other TO; terminal: other HS to this TO */
    if (!isnan(c_to) && !isnan(c_hs) && c_to < c_hs) {
      r->double_support = (c_to - x->hs_time) + (x->to_time - c_hs);
      r->double_support_pct = 100.0 * r->double_support / T;
    } else {
      r->double_support = NAN;
      r->double_support_pct = NAN;
    }
  }
  return GD_OK;
}

/* ======================================================================== */
/* statistics */

gdStat gd_temporal_stat(const double* x, size_t n, size_t stride_bytes) {
  gdStat r = {NAN, NAN, NAN, 0};
  if (!x) return r;
  if (stride_bytes == 0) stride_bytes = sizeof(double);
  const char* p = (const char*)x;
  double s = 0;
  size_t c = 0;
  for (size_t i = 0; i < n; i++) {
    double v;
    memcpy(&v, p + i * stride_bytes, sizeof v);
    if (isfinite(v)) s += v, c++;
  }
  r.n = c;
  if (c == 0) return r;
  r.mean = s / (double)c;
  if (c < 2) return r;
  double ss = 0;
  for (size_t i = 0; i < n; i++) {
    double v;
    memcpy(&v, p + i * stride_bytes, sizeof v);
    if (isfinite(v)) ss += (v - r.mean) * (v - r.mean);
  }
  r.sd = sqrt(ss / (double)(c - 1));
  r.cv = r.mean != 0 ? 100.0 * r.sd / fabs(r.mean) : NAN;
  return r;
}

double gd_temporal_asymmetry(double left, double right) {
  double m = 0.5 * (left + right);
  if (!isfinite(m) || m == 0) return NAN;
  return 100.0 * fabs(left - right) / fabs(m);
}
