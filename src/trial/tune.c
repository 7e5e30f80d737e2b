/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: valve openings tuned to the sound leg's knee and damper
 * identification (include/gaitdyn/trial/tune.h, docs/tune.md §2-3).
 *
 * Optimisers from GSL: Brent's method (gsl_min_fminimizer_brent) for one
 * bounded parameter, after a coarse scan that brackets the minimum (Brent
 * needs a triple with a lower middle value); the Nelder-Mead simplex
 * (gsl_multimin_fminimizer_nmsimplex2) for several, with the bounds removed
 * by a sine change of variable. Both need no derivatives: the objective
 * is a whole simulated swing and its error (a derivative would cost one
 * simulation per parameter by finite differences, and the objective is only
 * piecewise smooth where the flexion/extension valve switches). */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_multimin.h>
#include <math.h>
#include <string.h>

#include "gaitdyn/trial/tune.h"
#include "core/internal.h"

#define NSCAN 9

/* ------------------------------------------------------------------------ */
/* bounded minimisers                                                       */

typedef double (*objFn)(const double* x, void* p);

typedef struct objCtx {
  objFn f;
  void* p;
  long evals;
  long max_evals;
  int n;
} objCtx;

static double eval1(double x, void* c) {
  objCtx* o = c;
  o->evals++;
  return o->f(&x, o->p);
}

/* minimum of f on [lo, hi] to |Δx| <= tol: scan, then Brent inside the
 * bracket; an end of the interval when f falls toward it (at_bound) */
static gdStatus min1d(objCtx* o, double lo, double hi, double tol, double* xbest, double* fbest,
                      int* at_bound) {
  double xs[NSCAN], fs[NSCAN];
  int j = 0;
  for (int i = 0; i < NSCAN; i++) {
    xs[i] = lo + (hi - lo) * i / (NSCAN - 1);
    fs[i] = eval1(xs[i], o);
    if (fs[i] < fs[j]) j = i;
  }
  *at_bound = 0;
  double a, m, b, fm;
  if (j > 0 && j < NSCAN - 1) {
    a = xs[j - 1], m = xs[j], b = xs[j + 1], fm = fs[j];
  } else {
    /* the best is an end: halve toward it until a lower inner point brackets */
    const double end = xs[j], fend = fs[j];
    double inner = j == 0 ? xs[1] : xs[NSCAN - 2];
    for (;;) {
      const double mid = 0.5 * (end + inner), fmid = eval1(mid, o);
      if (fmid < fend) {
        a = fmin(end, inner), b = fmax(end, inner), m = mid, fm = fmid;
        break;
      }
      inner = mid;
      if (fabs(inner - end) <= tol) {
        *xbest = end, *fbest = fend, *at_bound = 1;
        return GD_OK;
      }
    }
  }
  gsl_function F = {eval1, o};
  gsl_min_fminimizer* s = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
  if (!s) return GD_ERR_NOMEM;
  int st = gsl_min_fminimizer_set_with_values(s, &F, m, fm, a, eval1(a, o), b, eval1(b, o));
  for (int it = 0; st == GSL_SUCCESS && it < 200 && o->evals < o->max_evals; it++) {
    st = gsl_min_fminimizer_iterate(s);
    if (st != GSL_SUCCESS) break;
    if (gsl_min_test_interval(gsl_min_fminimizer_x_lower(s), gsl_min_fminimizer_x_upper(s), tol,
                              0.0) == GSL_SUCCESS)
      break;
  }
  *xbest = gsl_min_fminimizer_x_minimum(s);
  *fbest = gsl_min_fminimizer_f_minimum(s);
  gsl_min_fminimizer_free(s);
  return st == GSL_SUCCESS ? GD_OK : GD_ERR_DOMAIN;
}

static double evaln(const gsl_vector* v, void* c) {
  objCtx* o = c;
  o->evals++;
  return o->f(v->data, o->p);
}

/* Nelder-Mead from x (n values, unbounded) with initial steps step; one
 * restart at convergence (a simplex can collapse before the minimum) */
static gdStatus minnd(objCtx* o, int n, double* x, double step, double tol, double* fbest) {
  gsl_multimin_function F = {evaln, (size_t)n, o};
  gsl_vector* x0 = gsl_vector_alloc((size_t)n);
  gsl_vector* ss = gsl_vector_alloc((size_t)n);
  gsl_multimin_fminimizer* s =
      gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, (size_t)n);
  if (!x0 || !ss || !s) {
    if (x0) gsl_vector_free(x0);
    if (ss) gsl_vector_free(ss);
    if (s) gsl_multimin_fminimizer_free(s);
    return GD_ERR_NOMEM;
  }
  for (int round = 0; round < 2; round++) {
    for (int i = 0; i < n; i++) gsl_vector_set(x0, (size_t)i, x[i]);
    gsl_vector_set_all(ss, round == 0 ? step : 0.1 * step);
    gsl_multimin_fminimizer_set(s, &F, x0, ss);
    while (o->evals < o->max_evals) {
      if (gsl_multimin_fminimizer_iterate(s) != GSL_SUCCESS) break;
      if (gsl_multimin_test_size(gsl_multimin_fminimizer_size(s), tol) == GSL_SUCCESS) break;
    }
    for (int i = 0; i < n; i++) x[i] = gsl_vector_get(s->x, (size_t)i);
    *fbest = s->fval;
  }
  gsl_multimin_fminimizer_free(s);
  gsl_vector_free(x0);
  gsl_vector_free(ss);
  return GD_OK;
}

/* ------------------------------------------------------------------------ */
/* tuning                                                                   */

typedef struct tuneCtx {
  const gdModel* m;
  const gdTuneSwing* sw;
  size_t nsw;
  const gdTuneSettings* s;
  double ln_lo;    /* ln(min_opening) */
  int n;           /* openings */
  int logistic;    /* x are the unbounded y of the simplex, ln u = ln lo (1 − σ(y)) (else ln u) */
  int failed;
} tuneCtx;

/* [0, 1] from an unbounded y: (1 + sin y) / 2 reaches both ends at finite
 * y, so a bound optimum leaves no plateau for the simplex to wander on
 * (the transformation of MINUIT for bounded parameters) */
static double sigm(double y) { return 0.5 * (1.0 + sin(y)); }

static void to_openings(const tuneCtx* c, const double* x, double* u) {
  for (int i = 0; i < c->n; i++)
    u[i] = c->logistic ? exp(c->ln_lo * (1.0 - sigm(x[i]))) : exp(x[i]);
}

/* the figures of the swings pooled: RMS over all their samples, the
 * smallest clearance, the mean of the rest */
static gdStatus simulate_all(const gdModel* m, const gdTuneSwing* sw, size_t nsw,
                             const gdTuneSettings* s, const double* u, gdTuneFigures* out,
                             char* err, size_t err_sz) {
  double sse = 0;
  size_t n = 0;
  memset(out, 0, sizeof *out);
  out->min_clearance = INFINITY;
  for (size_t i = 0; i < nsw; i++) {
    gdTuneFigures f;
    GD_TRY(gd_tune_simulate(m, &sw[i], s, u, &f, NULL, err, err_sz));
    sse += f.rms * f.rms * (double)sw[i].ntarget;
    n += sw[i].ntarget;
    out->peak += f.peak / (double)nsw;
    out->t_peak += f.t_peak / (double)nsw;
    out->peak_error += f.peak_error / (double)nsw;
    out->t_peak_error += f.t_peak_error / (double)nsw;
    out->knee_end += f.knee_end / (double)nsw;
    out->damper_energy += f.damper_energy / (double)nsw;
    out->min_clearance = fmin(out->min_clearance, f.min_clearance);
  }
  out->rms = sqrt(sse / (double)n);
  return GD_OK;
}

/* RMS knee error (rad) of the swings with the openings of x; a failed
 * simulation is worse than any swing (10 rad) */
static double tune_obj(const double* x, void* p) {
  tuneCtx* c = p;
  double u[GD_TUNE_MAX_POINTS];
  to_openings(c, x, u);
  gdTuneSettings s = *c->s;
  if (c->n == 1) s.schedule = GD_TUNE_SINGLE;
  gdTuneFigures fig;
  if (simulate_all(c->m, c->sw, c->nsw, &s, u, &fig, NULL, 0) != GD_OK) {
    c->failed = 1;
    return 10.0;
  }
  return fig.rms;
}

gdStatus gd_tune(const gdModel* m, const gdTuneSwing* sw, size_t nsw, const gdTuneSettings* s,
                 gdTuneResult* res, char* err, size_t err_sz) {
  GD_RETURN_IF(!m || !sw || !res || nsw == 0, GD_ERR_ARG, err, err_sz,
               "tune: expected a model and at least one swing");
  for (size_t i = 0; i < nsw; i++)
    GD_RETURN_IF(!sw[i].thigh, GD_ERR_ARG, err, err_sz, "tune: swing %zu is not prepared", i + 1);
  if (!s) s = &gd_tune_default_settings;
  GD_RETURN_IF(m->damper.law != GD_DAMPER_VISCOUS && m->damper.law != GD_DAMPER_ORIFICE,
               GD_ERR_ARG, err, err_sz, "tune: the model has no damper to tune");
  memset(res, 0, sizeof *res);
  const int n = s->schedule == GD_TUNE_SINGLE ? 1 : s->schedule == GD_TUNE_FLEX_EXT ? 2 : s->npoints;
  GD_RETURN_IF(n < 1 || n > GD_TUNE_MAX_POINTS, GD_ERR_ARG, err, err_sz,
               "tune: npoints: expected 2..%d", GD_TUNE_MAX_POINTS);
  const double lo = m->damper.min_opening > 0 && m->damper.min_opening <= 1 ? m->damper.min_opening
                                                                            : 1e-3;
  tuneCtx c = {m, sw, nsw, s, log(lo), 1, 0, 0};
  objCtx o = {tune_obj, &c, 0, s->max_evals, 1};
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  /* one opening: Brent on ln u in [ln lo, 0]; tol is relative in u */
  double x1, f1;
  int at_bound;
  gdStatus st = min1d(&o, c.ln_lo, 0.0, s->tol, &x1, &f1, &at_bound);
  res->single_rms = f1;
  res->schedule = s->schedule;
  res->nopen = n;
  for (int i = 0; i < n; i++) res->opening[i] = exp(x1);
  res->at_bound = at_bound;
  if (st == GD_OK && n > 1) {
    /* several: the simplex on y, from the single optimum */
    c.n = n, c.logistic = 1;
    double sg = 1.0 - x1 / c.ln_lo;
    sg = sg < 0.02 ? 0.02 : sg > 0.98 ? 0.98 : sg;
    double y[GD_TUNE_MAX_POINTS], fn;
    for (int i = 0; i < n; i++) y[i] = asin(2.0 * sg - 1.0);
    st = minnd(&o, n, y, 0.5, s->tol, &fn);
    if (st == GD_OK && fn <= f1) {
      to_openings(&c, y, res->opening);
      res->at_bound = 0;
      for (int i = 0; i < n; i++)
        res->at_bound |= res->opening[i] <= lo * (1 + 1e-3) || res->opening[i] >= 1 - 1e-3;
    }
  }
  gsl_set_error_handler(old);
  res->evals = o.evals;
  GD_RETURN_IF(st == GD_ERR_NOMEM, st, err, err_sz, "tune: out of memory");
  GD_RETURN_IF(st != GD_OK, st, err, err_sz, "tune: the minimiser failed");
  gdTuneSettings s2 = *s;
  if (n == 1) s2.schedule = GD_TUNE_SINGLE;
  GD_TRY(simulate_all(m, sw, nsw, &s2, res->opening, &res->fig, err, err_sz));
  GD_RETURN_IF(c.failed && !isfinite(res->fig.rms), GD_ERR_NONFINITE, err, err_sz,
               "tune: every simulated swing failed");
  return GD_OK;
}

/* ------------------------------------------------------------------------ */
/* identification                                                           */

typedef struct identCtx {
  const gdModel* m;
  const gdTuneSwing* sw;
  size_t nsw;
  double u;
  int np; /* parameters in x: 1 (coefficient) or 2 (and inertia) */
  const gdTuneSettings* s;
} identCtx;

/* the model with the coefficient and the inertia scaled by exp(x) */
static gdStatus scaled_model(const identCtx* c, const double* x, gdModel* m) {
  *m = *c->m;
  if (m->damper.law == GD_DAMPER_VISCOUS)
    m->damper.viscous *= exp(x[0]);
  else
    m->damper.discharge *= exp(x[0]);
  if (c->np > 1) m->shank.inertia *= exp(x[1]);
  return gd_model_finalize(m, NULL, 0);
}

/* summed squared knee error (rad²) over the swings */
static double ident_sse(const double* x, void* p) {
  const identCtx* c = p;
  gdModel m;
  if (scaled_model(c, x, &m) != GD_OK) return 1e6;
  gdTuneSettings s = *c->s;
  s.schedule = GD_TUNE_SINGLE;
  double sse = 0;
  for (size_t i = 0; i < c->nsw; i++) {
    gdTuneFigures fig;
    if (gd_tune_simulate(&m, &c->sw[i], &s, &c->u, &fig, NULL, NULL, 0) != GD_OK) return 1e6;
    sse += fig.rms * fig.rms * (double)c->sw[i].ntarget;
  }
  return sse;
}

/* standard errors of x from the curvature of the SSE: cov = 2 s² H⁻¹,
 * s² = SSE / (n − p) (the Gauss-Newton approximation H ≈ 2 JᵀJ) */
static void curvature_se(const identCtx* c, const double* x, double sse, size_t n, double* se) {
  const double h = 1e-3;
  double H[2][2] = {{0, 0}, {0, 0}};
  for (int i = 0; i < c->np; i++) {
    double xp[2] = {x[0], c->np > 1 ? x[1] : 0}, xm[2] = {xp[0], xp[1]};
    xp[i] += h, xm[i] -= h;
    H[i][i] = (ident_sse(xp, (void*)c) - 2 * sse + ident_sse(xm, (void*)c)) / (h * h);
  }
  if (c->np > 1) {
    double a[2] = {x[0] + h, x[1] + h}, b[2] = {x[0] + h, x[1] - h};
    double d[2] = {x[0] - h, x[1] + h}, e[2] = {x[0] - h, x[1] - h};
    H[0][1] = H[1][0] = (ident_sse(a, (void*)c) - ident_sse(b, (void*)c) -
                         ident_sse(d, (void*)c) + ident_sse(e, (void*)c)) / (4 * h * h);
  }
  const double s2 = sse / (double)(n > (size_t)c->np ? n - (size_t)c->np : 1);
  if (c->np == 1) {
    se[0] = H[0][0] > 0 ? sqrt(2 * s2 / H[0][0]) : INFINITY;
    return;
  }
  const double det = H[0][0] * H[1][1] - H[0][1] * H[1][0];
  se[0] = det > 0 ? sqrt(2 * s2 * H[1][1] / det) : INFINITY;
  se[1] = det > 0 ? sqrt(2 * s2 * H[0][0] / det) : INFINITY;
}

gdStatus gd_tune_identify(const gdModel* m, const gdTuneSwing* sw, size_t nsw, double u,
                          int fit_inertia, const gdTuneSettings* s, gdTuneIdentify* res,
                          char* err, size_t err_sz) {
  GD_RETURN_IF(!m || !sw || !res || nsw == 0, GD_ERR_ARG, err, err_sz,
               "identify: expected a model and at least one swing");
  GD_RETURN_IF(m->damper.law != GD_DAMPER_VISCOUS && m->damper.law != GD_DAMPER_ORIFICE,
               GD_ERR_ARG, err, err_sz, "identify: the model has no damper law to fit");
  GD_RETURN_IF(!(u > 0 && u <= 1), GD_ERR_ARG, err, err_sz,
               "identify: opening %g: expected (0, 1]", u);
  if (!s) s = &gd_tune_default_settings;
  memset(res, 0, sizeof *res);
  /* the coefficient alone first (np = 1: x holds one value), then both */
  identCtx c = {m, sw, nsw, u, 1, s};
  objCtx o = {ident_sse, &c, 0, s->max_evals, 1};
  size_t n = 0;
  for (size_t i = 0; i < nsw; i++) n += sw[i].ntarget;
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  double x[2] = {0, 0}, f;
  int at_bound;
  gdStatus st = min1d(&o, -log(20.0), log(20.0), s->tol, &x[0], &f, &at_bound);
  if (st == GD_OK && fit_inertia) {
    /* from the coefficient alone (possibly at a bound: the inertia is wrong) */
    double y[2] = {x[0], 0}, fn;
    c.np = o.n = 2;
    st = minnd(&o, 2, y, 0.2, s->tol, &fn);
    if (st == GD_OK && fn <= f) x[0] = y[0], x[1] = y[1], f = fn;
    at_bound = fabs(x[0]) > log(20.0) || fabs(x[1]) > log(4.0);
  }
  gsl_set_error_handler(old);
  res->evals = o.evals;
  GD_RETURN_IF(st != GD_OK, st, err, err_sz, "identify: the minimiser failed");
  GD_RETURN_IF(f >= 1e6, GD_ERR_NONFINITE, err, err_sz,
               "identify: the simulated swings failed for every coefficient");
  GD_RETURN_IF(at_bound, GD_ERR_DOMAIN, err, err_sz,
               "identify: the best fit is at the end of the search range (coefficient 1/20..20, "
               "inertia 1/4..4 times the model's): the recording does not fit this damper law");
  double se[2] = {0, 0};
  curvature_se(&c, x, f, n, se);
  gdModel fm;
  scaled_model(&c, x, &fm);
  res->coefficient = m->damper.law == GD_DAMPER_VISCOUS ? fm.damper.viscous : fm.damper.discharge;
  res->coefficient_se = res->coefficient * se[0];
  res->inertia = fm.shank.inertia;
  res->inertia_se = fit_inertia ? fm.shank.inertia * se[1] : 0.0;
  res->rms = sqrt(f / (double)n);
  res->samples = n;
  return GD_OK;
}

/* ------------------------------------------------------------------------ */
/* swings of a recording                                                    */

size_t gd_tune_pair_events(const double* to, size_t nto, const double* hs, size_t nhs,
                           double* pto, double* phs, size_t cap) {
  size_t k = 0;
  for (size_t i = 0; i < nto && k < cap; i++) {
    const double next = i + 1 < nto ? to[i + 1] : INFINITY;
    for (size_t j = 0; j < nhs; j++)
      if (hs[j] > to[i] && hs[j] < next) {
        pto[k] = to[i], phs[k] = hs[j], k++;
        break;
      }
  }
  return k;
}

/* times of the minima of sign·x that stand out by thr against the values
 * on both sides (so neither end counts), NaN skipped */
static size_t extremes(const double* t, const double* x, size_t n, double thr, double sign,
                       double* out, size_t cap) {
  size_t k = 0, ibest = 0;
  int look_min = 1;
  double best = INFINITY, pre = -INFINITY, runmax = -INFINITY, hmax = -INFINITY;
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(x[i])) continue;
    const double v = sign * x[i];
    if (look_min) {
      /* pre: the highest value before the candidate minimum */
      if (v < best) best = v, ibest = i, pre = runmax;
      runmax = fmax(runmax, v);
      if (v > best + thr) {
        if (pre >= best + thr && k < cap) out[k++] = t[ibest];
        look_min = 0, hmax = v;
      }
    } else {
      hmax = fmax(hmax, v);
      if (v < hmax - thr) look_min = 1, best = v, ibest = i, pre = runmax = hmax;
    }
  }
  return k;
}

/* toe-offs and heel strikes paired, kept when 0.2 to 1.2 s apart */
static size_t pair_swings(const double* to, size_t nto, const double* hs, size_t nhs,
                          double* pto, double* phs, size_t cap) {
  const size_t np = gd_tune_pair_events(to, nto, hs, nhs, pto, phs, cap);
  size_t k = 0;
  for (size_t i = 0; i < np; i++)
    if (phs[i] - pto[i] >= 0.2 && phs[i] - pto[i] <= 1.2) pto[k] = pto[i], phs[k] = phs[i], k++;
  return k;
}

#define MAX_EVENTS 256

gdStatus gd_tune_find_swings_feet(const double* time, const double* toe_x, const double* heel_x,
                                  size_t n, double thr, double* to, double* hs, size_t cap,
                                  size_t* nsw) {
  if (!time || !toe_x || !heel_x || !nsw || (cap && (!to || !hs)) || !(thr > 0)) return GD_ERR_ARG;
  double eto[MAX_EVENTS], ehs[MAX_EVENTS];
  const size_t nto = extremes(time, toe_x, n, thr, 1.0, eto, MAX_EVENTS);
  const size_t nhs = extremes(time, heel_x, n, thr, -1.0, ehs, MAX_EVENTS);
  *nsw = pair_swings(eto, nto, ehs, nhs, to, hs, cap);
  return GD_OK;
}

gdStatus gd_tune_find_swings(const gdTrial* tr, const gdModel* m, double* to, double* hs,
                             size_t cap, size_t* n) {
  if (!tr || !m || !n || (cap && (!to || !hs))) return GD_ERR_ARG;
  *n = 0;
  if (tr->n < 5) return GD_ERR_NODATA;
  const double lt = m->thigh.length, ls = m->shank.length;
  double* x = gdi_malloc(tr->n * sizeof *x);
  if (!x) return GD_ERR_NOMEM;
  for (size_t i = 0; i < tr->n; i++) x[i] = lt * sin(tr->qt[i]) - ls * sin(tr->qs[i]);
  const gdStatus st = gd_tune_find_swings_feet(tr->time, x, x, tr->n, 0.15 * (lt + ls), to, hs,
                                               cap, n);
  gdi_free(x);
  return st;
}
