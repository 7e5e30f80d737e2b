/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: stride length and velocity from thigh and shank gyroscopes.
 *
 * See include/gaitdyn/gyro/spatial.h and docs/stride-length.md for the
 * derivation. Segment "forward angles" ψ are the integrals of the forward
 * rates: ψ_thigh = θt + const, ψ_shank = −θs + const (paper convention). */
#include "gaitdyn/gyro/spatial.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"


const gdSpatialSettings gd_spatial_default_settings = {
    .method = GD_STRIDE_AUTO,
    .knee_min = 5.0 * GD_PI / 180.0,
    .detrend = 1,
    .max_stride_time = 2.5,
    .rocker_radius = 0.0,
    .ankle_height = 0.08,
};

const gdSpatialSettings gd_spatial_human_settings = {
    .method = GD_STRIDE_CHORD,
    .knee_min = 5.0 * GD_PI / 180.0,
    .detrend = 1,
    .max_stride_time = 2.5,
    .rocker_radius = NAN,
    .ankle_height = 0.08,
};

const char* gd_spatial_method_str(gdStrideMethod m) {
  switch (m) {
    case GD_STRIDE_AUTO:
      return "auto";
    case GD_STRIDE_CHORD:
      return "chord";
    case GD_STRIDE_FK:
      return "fk";
    case GD_STRIDE_BOTH:
      return "both";
    default:
      return "?";
  }
}

/* ------------------------------------------------------------------------ */
/* pendulum geometry */

double gd_spatial_chord(double length, double dtheta) {
  return 2.0 * length * fabs(sin(0.5 * dtheta));
}

void gd_spatial_ankle(double res[2], double thigh_length, double shank_length, double theta_t,
                      double theta_s) {
  res[0] = thigh_length * sin(theta_t) - shank_length * sin(theta_s);
  res[1] = -thigh_length * cos(theta_t) - shank_length * cos(theta_s);
}

double gd_spatial_hip_advance(double thigh_length, double shank_length, double theta_t0,
                              double theta_s0, double theta_t1, double theta_s1) {
  double a0[2], a1[2];
  gd_spatial_ankle(a0, thigh_length, shank_length, theta_t0, theta_s0);
  gd_spatial_ankle(a1, thigh_length, shank_length, theta_t1, theta_s1);
  /* the ankle is the fixed point: the hip moves by minus the ankle's motion relative to it */
  return -(a1[0] - a0[0]);
}

/* ------------------------------------------------------------------------ */
/* integration of a uniformly sampled rate */

/* slope of the rate at sample i: central difference, one-sided at the ends */
static inline double slope(const double* w, size_t n, size_t i, double h) {
  if (i == 0) return (w[1] - w[0]) / h;
  if (i >= n - 1) return (w[n - 1] - w[n - 2]) / h;
  return (w[i + 1] - w[i - 1]) / (2.0 * h);
}

/* ∫ from t_i to t_i + f·h of the cubic Hermite interpolant of the rate
 * (values and central-difference slopes at samples i and i+1): fourth-order
 * accurate, exact for linear rates; over a whole interval it is the
 * trapezoid plus the Euler-Maclaurin end correction h²/12·(m_i − m_{i+1}) */
static double partial(const double* w, size_t n, size_t i, double f, double h) {
  if (f <= 0.0) return 0.0;
  if (i + 1 >= n) return h * f * w[i];
  double f2 = f * f, f3 = f2 * f, f4 = f3 * f;
  double H00 = 0.5 * f4 - f3 + f, H10 = 0.25 * f4 - 2.0 * f3 / 3.0 + 0.5 * f2;
  double H01 = -0.5 * f4 + f3, H11 = 0.25 * f4 - f3 / 3.0;
  double m0 = slope(w, n, i, h), m1 = slope(w, n, i + 1, h);
  return h * (w[i] * H00 + h * m0 * H10 + w[i + 1] * H01 + h * m1 * H11);
}

/* ∫ over the whole interval [t_i, t_i+1] from the slopes m0, m1 at its ends:
 * the trapezoid (half_h = h/2) plus the end correction (c = h²/12) */
static inline double interval(const double* w, size_t i, double half_h, double c, double m0, double m1) {
  return half_h * (w[i] + w[i + 1]) + c * (m0 - m1);
}

static double whole(const double* w, size_t n, size_t i, double h) {
  return interval(w, i, 0.5 * h, h * h / 12.0, slope(w, n, i, h), slope(w, n, i + 1, h));
}

/* sample position of time t: index i (clamped to [0, n−2]) and fraction f */
static void locate(size_t n, double t0, double rate_hz, double t, size_t* i, double* f) {
  double u = (t - t0) * rate_hz;
  double fi = floor(u);
  if (fi < 0.0) fi = 0.0;
  if (fi > (double)(n - 2)) fi = (double)(n - 2);
  *i = (size_t)fi;
  *f = u - fi;
}

double gd_spatial_integral(const double* w, size_t n, double t0, double rate_hz, double ta,
                           double tb) {
  if (!w || n < 2 || !(rate_hz > 0.0)) return NAN;
  size_t ia, ib;
  double fa, fb, h = 1.0 / rate_hz;
  locate(n, t0, rate_hz, ta, &ia, &fa);
  locate(n, t0, rate_hz, tb, &ib, &fb);
  if (ia == ib) return partial(w, n, ib, fb, h) - partial(w, n, ia, fa, h);
  if (ib < ia) return -gd_spatial_integral(w, n, t0, rate_hz, tb, ta);
  /* from ta to sample ia+1, whole trapezoids, then the tail to tb */
  double s = whole(w, n, ia, h) - partial(w, n, ia, fa, h);
  for (size_t j = ia + 1; j < ib; j++) s += whole(w, n, j, h);
  return s + partial(w, n, ib, fb, h);
}

gdStatus gd_spatial_angle(double* angle, double* mean_rate, const double* w, size_t n, double t0,
                          double rate_hz, double ta, double tb, int detrend) {
  if (!angle || !w || n < 2 || !(rate_hz > 0.0) || !(ta < tb)) return GD_ERR_ARG;
  double tend = t0 + (double)(n - 1) / rate_hz, h = 1.0 / rate_hz;
  if (ta < t0 - 1e-9 * h || tb > tend + 1e-9 * h) return GD_ERR_ARG;
  double total = gd_spatial_integral(w, n, t0, rate_hz, ta, tb);
  double m = total / (tb - ta);
  if (mean_rate) *mean_rate = m;
  /* first sample at or after ta; running trapezoid sum from there */
  size_t i0 = (size_t)ceil((ta - t0) * rate_hz - 1e-9);
  if (i0 >= n) return GD_OK;
  double ti = t0 + (double)i0 / rate_hz;
  double acc = gd_spatial_integral(w, n, t0, rate_hz, ta, ti);
  for (size_t i = i0; i < n; i++) {
    ti = t0 + (double)i / rate_hz;
    if (ti > tb + 1e-9 * h) break;
    if (i > i0) acc += whole(w, n, i - 1, h);
    /* linear de-trending: the angle returns to its start value at tb */
    angle[i] = acc - (detrend ? m * (ti - ta) : 0.0);
  }
  return GD_OK;
}

/* ------------------------------------------------------------------------ */
/* one stride of one leg: drift, rotations, anchored absolute angles */

typedef struct fit {
  int ok;             /* 1 when angles are available */
  double hs, to, nhs; /* s */
  double mt, ms;      /* rad/s, removed mean rates (thigh, shank) */
  double ct, cs;      /* rad, θt = ψt + ct, θs = −ψs + cs */
  double rot_t_st, rot_t_sw, rot_s_st, rot_s_sw;
  double range_t, range_s;
} fit;

/* The prefix integral P_i = ∫_t0^t_i w of a rate, without n doubles: P at
 * every PREFIX_STEP-th sample (the checkpoints, filled as the samples are
 * first reached) and a window of PREFIX_WIN values around the samples asked
 * for, filled from the window before it or the checkpoint below by the same
 * additions in the same order as the whole prefix, so every P_i is the same
 * double (a stride's integrals are differences of P at its ends; strides
 * come in time order, so a pass over them computes each P_i about once) */
#define PREFIX_STEP 64
#define PREFIX_WIN 1024
typedef struct prefix {
  const double* w;
  size_t n;
  double h;
  double* cp;   /* n / PREFIX_STEP + 1 checkpoints, ncp of them known */
  size_t ncp;
  double* win;  /* P_lo .. P_lo+len−1 */
  size_t lo, len;
} prefix;

typedef struct leg {
  const double* wt;
  const double* ws;
  double lt, ls;
  prefix pt, ps; /* of wt and ws */
} leg;

typedef struct sig {
  size_t n;
  double t0, rate;
} sig;

/* P_j from P_i = v (i <= j < n), each P_k also into out[k − i] (out
 * nullable) and the checkpoints not yet known: P_k+1 = P_k + whole() of
 * interval k (each slope computed once: the same doubles); a gap (NaN)
 * outside the strides must not poison the later sums, so there the
 * trapezoid, or nothing (strides over it fail) */
static double prefix_run(prefix* P, size_t i, size_t j, double v, double* out) {
  const double* w = P->w;
  const double a = 0.5 * P->h, c = P->h * P->h / 12.0;
  double m0 = slope(w, P->n, i, P->h);
  for (size_t k = i;; k++) {
    if (out) out[k - i] = v;
    if (k % PREFIX_STEP == 0 && k / PREFIX_STEP == P->ncp) P->cp[P->ncp++] = v;
    if (k == j) return v;
    double m1 = slope(w, P->n, k + 1, P->h);
    double d = interval(w, k, a, c, m0, m1);
    if (!isfinite(d)) d = a * (w[k] + w[k + 1]);
    v = v + (isfinite(d) ? d : 0.0);
    m0 = m1;
  }
}

static void prefix_init(prefix* P, const double* w, size_t n, double h, double* cp, double* win) {
  *P = (prefix){w, n, h, cp, 1, win, 0, 0};
  cp[0] = 0.0;
}

/* P_i (i < n) */
static double prefix_at(prefix* P, size_t i) {
  if (i >= P->lo && i - P->lo < P->len) return P->win[i - P->lo];
  /* a window starting a little before i (earlier samples of the stride
   * follow): from the old window where they overlap, else from the last
   * checkpoint known at or below its start */
  size_t lo = i > PREFIX_WIN / 4 ? i - PREFIX_WIN / 4 : 0, keep = 1;
  if (P->len && lo >= P->lo && lo < P->lo + P->len) {
    keep = P->lo + P->len - lo;
    memmove(P->win, P->win + (lo - P->lo), keep * sizeof *P->win);
  } else {
    size_t c = lo / PREFIX_STEP < P->ncp ? lo / PREFIX_STEP : P->ncp - 1;
    P->win[0] = prefix_run(P, c * PREFIX_STEP, lo, P->cp[c], NULL);
  }
  P->lo = lo;
  P->len = P->n - lo < PREFIX_WIN ? P->n - lo : PREFIX_WIN;
  if (keep < P->len) prefix_run(P, lo + keep - 1, lo + P->len - 1, P->win[keep - 1], P->win + keep - 1);
  return P->win[i - P->lo];
}

/* ∫_t0^t w from the prefix and the sub-sample part */
static double prim(prefix* P, const sig* g, double t) {
  size_t i;
  double f;
  locate(g->n, g->t0, g->rate, t, &i, &f);
  return prefix_at(P, i) + partial(P->w, g->n, i, f, 1.0 / g->rate);
}

/* forward angle ψ(t) of a rate over a stride: ∫_hs^t w − m (t − hs) */
static double psi_at(prefix* P, const sig* g, double hs, double m, double t) {
  return prim(P, g, t) - prim(P, g, hs) - m * (t - hs);
}

static void fit_angles(const fit* F, leg* L, const sig* g, double t, double* tt, double* ts) {
  *tt = psi_at(&L->pt, g, F->hs, F->mt, t) + F->ct;
  *ts = -psi_at(&L->ps, g, F->hs, F->ms, t) + F->cs;
}

/* angle φ at the hip between thigh and hip-ankle line (docs/paper-errata.md §3) */
static double hip_phi(double lt, double ls, double knee) {
  return atan2(ls * sin(knee), lt + ls * cos(knee));
}

/* hip advance over a stance window (θt0, θs0) -> (θt1, θs1): inverted double
 * pendulum about the ankle (point foot), or, with a shank-fixed circular
 * rocker of radius ρ whose centre C sits d = ρ − h_ankle above the ankle on
 * the shank axis, rolling without slip: C advances ρ·(θs1 − θs0) and the hip
 * pivots about C with the shank shortened to ls − d */
static double stance_advance(const leg* L, const gdSpatialSettings* s, double tt0, double ts0,
                             double tt1, double ts1) {
  /* auto: 0.22 × stature (Hansen & Meier 2010), stature = (lt + ls)/0.491
   * (thigh 0.245 H + shank 0.246 H, Winter 2009 Table 4.1) */
  double rho = isnan(s->rocker_radius) ? GD_SPATIAL_ROCKER_STATURE * (L->lt + L->ls) / 0.491
                                       : s->rocker_radius;
  double d = rho > 0.0 ? rho - s->ankle_height : 0.0;
  return rho * (ts1 - ts0) + gd_spatial_hip_advance(L->lt, L->ls - d, tt0, ts0, tt1, ts1);
}

/* drift-free angles of a stride and the two anchors (knee minimum, symmetric
 * leg line), from the legs' prefix integrals */
static gdStatus stride_fit(fit* F, const gdStride* st, leg* L, const sig* g,
                           const gdSpatialSettings* s) {
  memset(F, 0, sizeof *F);
  F->hs = st->hs_time;
  F->to = st->to_time;
  F->nhs = st->next_hs_time;
  double tend = g->t0 + (double)(g->n - 1) / g->rate;
  if (!L->wt || !L->ws || !(F->hs < F->to && F->to < F->nhs) || F->hs < g->t0 || F->nhs > tend ||
      F->nhs - F->hs > s->max_stride_time)
    return GD_OK;
  /* non-finite rates inside the stride */
  size_t i0 = (size_t)floor((F->hs - g->t0) * g->rate);
  size_t i1 = (size_t)ceil((F->nhs - g->t0) * g->rate);
  if (i1 >= g->n) i1 = g->n - 1;
  for (size_t i = i0; i <= i1; i++)
    if (!isfinite(L->wt[i]) || !isfinite(L->ws[i])) return GD_ERR_NONFINITE;
  /* drift removal: linear de-trend of each angle over the stride (mean rate) */
  double T = F->nhs - F->hs;
  double qt0 = prim(&L->pt, g, F->hs), qs0 = prim(&L->ps, g, F->hs);
  F->mt = s->detrend ? (prim(&L->pt, g, F->nhs) - qt0) / T : 0.0;
  F->ms = s->detrend ? (prim(&L->ps, g, F->nhs) - qs0) / T : 0.0;
  /* rotations per phase (forward +) */
  double pt_to = psi_at(&L->pt, g, F->hs, F->mt, F->to);
  double pt_end = psi_at(&L->pt, g, F->hs, F->mt, F->nhs);
  double ps_to = psi_at(&L->ps, g, F->hs, F->ms, F->to);
  double ps_end = psi_at(&L->ps, g, F->hs, F->ms, F->nhs);
  F->rot_t_st = pt_to;
  F->rot_t_sw = pt_end - pt_to;
  F->rot_s_st = ps_to;
  F->rot_s_sw = ps_end - ps_to;
  /* ranges and the knee minimum over the samples inside the stride */
  size_t a = (size_t)ceil((F->hs - g->t0) * g->rate - 1e-9);
  size_t b = (size_t)floor((F->nhs - g->t0) * g->rate + 1e-9);
  if (b >= g->n) b = g->n - 1;
  double tmin = 0.0, tmax = 0.0, smin = 0.0, smax = 0.0;
  double kmin = 0.0; /* relative knee ψt − ψs at hs is 0 */
  size_t ik = (size_t)-1;
  /* sample angles ψ_i = P_i − P(hs) − m (t_i − hs) */
#define PSI_T(i) (prefix_at(&L->pt, i) - qt0 - F->mt * (g->t0 + (double)(i) / g->rate - F->hs))
#define PSI_S(i) (prefix_at(&L->ps, i) - qs0 - F->ms * (g->t0 + (double)(i) / g->rate - F->hs))
  for (size_t i = a; i <= b && b >= a; i++) {
    double pt = PSI_T(i), ps = PSI_S(i);
    if (pt < tmin) tmin = pt;
    if (pt > tmax) tmax = pt;
    if (ps < smin) smin = ps;
    if (ps > smax) smax = ps;
    double k = pt - ps;
    if (k < kmin) {
      kmin = k;
      ik = i;
    }
  }
  /* refine the knee minimum by a parabola through its neighbours */
  if (ik != (size_t)-1 && ik > a && ik < b) {
    double km1 = PSI_T(ik - 1) - PSI_S(ik - 1), kp1 = PSI_T(ik + 1) - PSI_S(ik + 1);
    double den = km1 - 2.0 * kmin + kp1;
    if (den > 0.0) kmin -= 0.125 * (kp1 - km1) * (kp1 - km1) / den;
  }
#undef PSI_T
#undef PSI_S
  {
    double kend = pt_end - ps_end; /* 0 when detrended */
    if (kend < kmin) kmin = kend;
  }
  F->range_t = tmax - tmin;
  F->range_s = smax - smin;
  /* knee anchor: θk = ψt − ψs + (ct + cs) has its minimum at knee_min */
  double ck = s->knee_min - kmin;
  /* leg-line anchor: λ = θt − φ(θk), λ(hs) = −λ(to) */
  double k_hs = ck, k_to = pt_to - ps_to + ck;
  F->ct = 0.5 * (hip_phi(L->lt, L->ls, k_hs) + hip_phi(L->lt, L->ls, k_to) - pt_to);
  F->cs = ck - F->ct;
  F->ok = 1;
  return GD_OK;
}

/* ------------------------------------------------------------------------ */
/* public */

/* a stride's heel-strike time and index, sorted per side for the
 * contralateral look-up (O(log n) per stride) */
typedef struct hsIdx {
  double hs;
  size_t j;
} hsIdx;

static int by_hs(const void* a, const void* b) {
  double x = ((const hsIdx*)a)->hs, y = ((const hsIdx*)b)->hs;
  return (x > y) - (x < y);
}

gdStatus gd_spatial_compute(gdSpatial* res, const gdStride* st, size_t nst,
                            const gdSpatialInput* in, const gdSpatialSettings* s) {
  if (!res || (!st && nst) || !in || in->n < 2 || !(in->rate_hz > 0.0) || !isfinite(in->t0))
    return GD_ERR_ARG;
  if (!s) s = &gd_spatial_default_settings;
  if (!(s->method >= GD_STRIDE_AUTO && s->method < GD_NSTRIDEMETHOD) || !(s->knee_min >= 0.0) ||
      !(s->knee_min < 1.5) || !(s->max_stride_time > 0.0) ||
      !(s->rocker_radius >= 0.0 || isnan(s->rocker_radius)) || !(s->ankle_height >= 0.0))
    return GD_ERR_ARG;
  leg L[2];
  for (int k = 0; k < 2; k++) {
    L[k].wt = in->thigh_rate[k];
    L[k].ws = in->shank_rate[k];
    L[k].lt = in->thigh_length[k];
    L[k].ls = in->shank_length[k];
    L[k].pt = L[k].ps = (prefix){0};
    if (L[k].wt && L[k].ws && !(L[k].lt > 0.0 && L[k].ls > 0.0)) return GD_ERR_ARG;
  }
  for (size_t j = 0; j < nst; j++)
    if (st[j].side != GD_LEFT && st[j].side != GD_RIGHT) return GD_ERR_ARG;
  sig g = {in->n, in->t0, in->rate_hz};
  /* scratch: the prefix integrals' checkpoints and windows, 2 per measured leg */
  size_t npre = 0, ncp = in->n / PREFIX_STEP + 1;
  for (int k = 0; k < 2; k++) npre += (L[k].wt && L[k].ws) ? 2 : 0;
  double* at = gdi_malloc((npre ? npre : 1) * (ncp + PREFIX_WIN) * sizeof(double));
  fit* fits = gdi_calloc(nst ? nst : 1, sizeof(fit));
  hsIdx* ord = gdi_malloc((nst ? nst : 1) * sizeof(hsIdx));
  if (!at || !fits || !ord) {
    gdi_free(at);
    gdi_free(fits);
    gdi_free(ord);
    return GD_ERR_NOMEM;
  }
  {
    double* pp = at;
    for (int k = 0; k < 2; k++) {
      if (!(L[k].wt && L[k].ws)) continue;
      prefix_init(&L[k].pt, L[k].wt, in->n, 1.0 / in->rate_hz, pp, pp + ncp);
      pp += ncp + PREFIX_WIN;
      prefix_init(&L[k].ps, L[k].ws, in->n, 1.0 / in->rate_hz, pp, pp + ncp);
      pp += ncp + PREFIX_WIN;
    }
  }
  /* per side, strides by heel-strike time: left first, then right */
  size_t cnt[2] = {0, 0};
  for (size_t j = 0; j < nst; j++) cnt[st[j].side]++;
  hsIdx* side_ord[2] = {ord, ord + cnt[GD_LEFT]};
  size_t fill[2] = {0, 0};
  for (size_t j = 0; j < nst; j++) {
    int sd = st[j].side;
    side_ord[sd][fill[sd]].hs = st[j].hs_time;
    side_ord[sd][fill[sd]++].j = j;
  }
  for (int k = 0; k < 2; k++) qsort(side_ord[k], cnt[k], sizeof(hsIdx), by_hs);
  gdStatus rc = GD_OK;
  /* every stride's drift-free, anchored angles */
  for (size_t j = 0; j < nst && rc == GD_OK; j++)
    rc = stride_fit(&fits[j], &st[j], &L[st[j].side], &g, s);
  for (size_t j = 0; j < nst && rc == GD_OK; j++) {
    gdSpatial* r = &res[j];
    const fit* F = &fits[j];
    leg* X = &L[st[j].side];
    gd_spatial_init(r, &st[j], 1);
    r->method = s->method == GD_STRIDE_AUTO ? GD_STRIDE_FK : s->method;
    if (!F->ok) continue;
    r->thigh_rot_stance = F->rot_t_st;
    r->thigh_rot_swing = F->rot_t_sw;
    r->shank_rot_stance = F->rot_s_st;
    r->shank_rot_swing = F->rot_s_sw;
    r->thigh_range = F->range_t;
    r->shank_range = F->range_s;
    r->thigh_drift = F->mt;
    r->shank_drift = F->ms;
    r->thigh_hs = F->ct;
    r->shank_hs = F->cs;
    /* (a) chord form: 2L sin(|Δθ|/2) per segment and phase, summed */
    r->length_chord = gd_spatial_chord(X->lt, F->rot_t_sw) + gd_spatial_chord(X->ls, F->rot_s_sw) +
                      gd_spatial_chord(X->lt, F->rot_t_st) + gd_spatial_chord(X->ls, F->rot_s_st);
    /* hip advance over this leg's foot from HS to TO (reported) */
    double t0a, s0a, t1a, s1a;
    fit_angles(F, X, &g, F->hs, &t0a, &s0a);
    fit_angles(F, X, &g, F->to, &t1a, &s1a);
    r->hip_stance = stance_advance(X, s, t0a, s0a, t1a, s1a);
    /* (b) one leg: the stride is the hip advance from this heel strike to the
     * contralateral one (over this leg's stance foot, loading response and single
     * support) plus the same from the contralateral heel strike to the next one
     * (over the other foot), which by left-right symmetry is this leg's half
     * stride again: S = 2·A(hs -> hs + T/2); needs stance >= T/2 */
    double T = F->nhs - F->hs, th = F->hs + 0.5 * T;
    if (th <= F->to) {
      fit_angles(F, X, &g, th, &t1a, &s1a);
      r->length_fk = 2.0 * stance_advance(X, s, t0a, s0a, t1a, s1a);
    }
    /* (c) both legs: A_this(hs -> hs_c) + A_other(hs_c -> next hs), hs_c the
     * contralateral heel strike inside the stride, each leg used only from its
     * own heel strike to the opposite one */
    int other = st[j].side == GD_LEFT ? GD_RIGHT : GD_LEFT;
    leg* Y = &L[other];
    /* first contralateral heel strike after this one (binary search) */
    const hsIdx* oy = side_ord[other];
    size_t lo = 0, hi = cnt[other];
    while (lo < hi) {
      size_t mid = lo + (hi - lo) / 2;
      if (oy[mid].hs <= F->hs)
        lo = mid + 1;
      else
        hi = mid;
    }
    for (size_t q = lo; q < cnt[other] && oy[q].hs < F->to && Y->wt && Y->ws; q++) {
      size_t m = oy[q].j;
      const fit* G = &fits[m];
      if (!G->ok) continue;
      if (G->hs > F->hs && G->hs < F->to && G->to >= F->nhs) {
        double a0, b0, a1, b1;
        fit_angles(F, X, &g, G->hs, &a1, &b1);
        double own = stance_advance(X, s, t0a, s0a, a1, b1);
        fit_angles(G, Y, &g, G->hs, &a0, &b0);
        fit_angles(G, Y, &g, F->nhs, &a1, &b1);
        r->length_both = own + stance_advance(Y, s, a0, b0, a1, b1);
        break;
      }
    }
    /* the method's result; AUTO prefers both legs, then one leg, then the chord */
    gdStrideMethod m = s->method;
    if (m == GD_STRIDE_AUTO)
      m = isfinite(r->length_both) ? GD_STRIDE_BOTH
                                   : (isfinite(r->length_fk) ? GD_STRIDE_FK : GD_STRIDE_CHORD);
    r->method = m;
    r->stride_length = m == GD_STRIDE_CHORD ? r->length_chord
                       : m == GD_STRIDE_FK  ? r->length_fk
                                            : r->length_both;
    r->velocity = r->stride_length / r->stride_time;
  }
  gdi_free(at);
  gdi_free(fits);
  gdi_free(ord);
  return rc;
}

void gd_spatial_init(gdSpatial* res, const gdStride* st, size_t nst) {
  for (size_t j = 0; res && st && j < nst; j++) {
    gdSpatial* r = &res[j];
    r->side = st[j].side;
    r->stride_time = st[j].next_hs_time - st[j].hs_time;
    r->method = GD_STRIDE_AUTO;
    r->stride_length = r->velocity = r->length_chord = r->length_fk = r->length_both = NAN;
    r->hip_stance = r->thigh_rot_stance = r->thigh_rot_swing = NAN;
    r->shank_rot_stance = r->shank_rot_swing = r->thigh_range = r->shank_range = NAN;
    r->thigh_drift = r->shank_drift = r->thigh_hs = r->shank_hs = NAN;
  }
}

gdStatus gd_spatial_strides(gdSpatial* res, const gdStride* st, size_t nst,
                            const double* thigh_rate, const double* shank_rate, size_t n, double t0,
                            double rate_hz, double thigh_length, double shank_length,
                            const gdSpatialSettings* s) {
  if (!res || (!st && nst) || !thigh_rate || !shank_rate) return GD_ERR_ARG;
  gdStride* cp = gdi_malloc((nst ? nst : 1) * sizeof(gdStride));
  if (!cp) return GD_ERR_NOMEM;
  if (nst) memcpy(cp, st, nst * sizeof(gdStride));
  for (size_t j = 0; j < nst; j++) cp[j].side = GD_RIGHT;
  gdSpatialInput in;
  memset(&in, 0, sizeof in);
  in.thigh_rate[GD_RIGHT] = thigh_rate;
  in.shank_rate[GD_RIGHT] = shank_rate;
  in.thigh_length[GD_RIGHT] = thigh_length;
  in.shank_length[GD_RIGHT] = shank_length;
  in.n = n;
  in.t0 = t0;
  in.rate_hz = rate_hz;
  gdStatus rc = gd_spatial_compute(res, cp, nst, &in, s);
  for (size_t j = 0; j < nst && rc == GD_OK; j++) res[j].side = st[j].side;
  gdi_free(cp);
  return rc;
}
