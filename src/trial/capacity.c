/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Percent of strength capacity over the gait cycle: inverse-dynamics joint
 * torque over the Anderson et al. 2007 maximum voluntary torque (mvt.c) in the
 * direction of that torque; per-stride peaks and time above thresholds; the
 * curve normalised to 101 points of the gait cycle (docs/methods.md §7). */
#include <math.h>
#include <string.h>

#include <gsl/gsl_interp.h>
#include <gsl/gsl_statistics_double.h>

#include "gaitdyn/trial/capacity.h"
#include "core/internal.h"

const gdCapacitySettings gd_capacity_default_settings = {
    /* gd_mvt_default_settings */
    .mvt = {.clamp_cosine = 1, .eccentric = GD_MVT_ECC_MIRRORED, .include_passive = 1},
    .n_thresholds = 3,
    .thresholds = {25.0, 50.0, 75.0}, /* % */
    .n_points = 101,
    .min_capacity = 1.0,              /* N·m */
};

/* ------------------------------------------------------------ utilities -- */

/* linear interpolation of x(time) at t (t inside the data); GSL binary search */
static double interp(const double* time, const double* x, size_t n, double t) {
  if (t <= time[0]) return x[0];
  if (t >= time[n - 1]) return x[n - 1];
  size_t i = gsl_interp_bsearch(time, t, 0, n - 1);
  double u = (t - time[i]) / (time[i + 1] - time[i]);
  return x[i] + u * (x[i + 1] - x[i]);
}

gdStatus gd_capacity_normalize(double* res, int n_points, const double* time, const double* x,
                               size_t n, double t0, double t1) {
  if (!res || !time || !x || n < 2 || n_points < 2) return GD_ERR_ARG;
  if (!(t0 < t1) || t0 < time[0] || t1 > time[n - 1]) return GD_ERR_DOMAIN;
  /* n_points instants from t0 to t1 inclusive, each 1/(n_points-1) of the cycle */
  for (int k = 0; k < n_points; k++) {
    double t = t0 + (t1 - t0) * (double)k / (double)(n_points - 1);
    res[k] = interp(time, x, n, t);
  }
  return GD_OK;
}

double gd_capacity_time_above(const double* time, const double* x, size_t n, double level,
                              double t0, double t1) {
  if (!time || !x || n < 2) return 0.0;
  if (t0 < time[0]) t0 = time[0];
  if (t1 > time[n - 1]) t1 = time[n - 1];
  double total = 0.0;
  /* each linear segment clipped to [t0, t1]: the part of it at or above level */
  for (size_t i = 0; i + 1 < n; i++) {
    double ta = time[i] > t0 ? time[i] : t0;
    double tb = time[i + 1] < t1 ? time[i + 1] : t1;
    if (!(tb > ta)) continue;
    double a = interp(time, x, n, ta), b = interp(time, x, n, tb);
    if (a >= level && b >= level)
      total += tb - ta;
    else if (a >= level)
      total += (a - level) / (a - b) * (tb - ta);
    else if (b >= level)
      total += (b - level) / (b - a) * (tb - ta);
  }
  return total;
}

/* --------------------------------------------------------------- sample -- */

gdStatus gd_capacity_sample(const gdMvtSubject* s, gdMvtJoint joint, double angle,
                            double velocity, double torque, const gdCapacitySettings* settings,
                            double* percent, gdMvtResult* cap) {
  if (!percent) return GD_ERR_ARG;
  const gdCapacitySettings* st = settings ? settings : &gd_capacity_default_settings;
  gdMvtResult r;
  /* capacity in the direction of the torque, ω concentric + */
  GD_TRY(gd_mvt_capacity(s, joint, torque, angle, velocity, &st->mvt, NULL, &r));
  double den = r.total > st->min_capacity ? r.total : st->min_capacity;
  *percent = 100.0 * fabs(torque) / den;
  if (cap) *cap = r;
  return GD_OK;
}

/* ------------------------------------------------------------ whole run -- */

void gd_capacity_free(gdCapacityResult* r) {
  if (!r) return;
  gdi_free(r->percent);
  gdi_free(r->capacity);
  gdi_free(r->direction);
  gdi_free(r->phase);
  gdi_free(r->flags);
  gdi_free(r->stride);
  gdi_free(r->cycle_mean);
  gdi_free(r->cycle_sd);
  gdi_free(r);
}

/* increasing (strictly) sequence check */
static int increasing(const double* v, size_t n) {
  for (size_t i = 1; i < n; i++)
    if (!(v[i] > v[i - 1])) return 0;
  return 1;
}

/* phase of time t from the last heel strike and toe-off before it; before
 * the first event the phase is the one that the first event ends */
static int phase_at(const gdCapacityInput* in, double t) {
  if (in->n_toe_off == 0 || in->n_heel_strike == 0) return GD_PHASE_UNKNOWN;
  double hs = -INFINITY, to = -INFINITY;
  for (size_t k = 0; k < in->n_heel_strike && in->heel_strike[k] <= t; k++) hs = in->heel_strike[k];
  for (size_t k = 0; k < in->n_toe_off && in->toe_off[k] <= t; k++) to = in->toe_off[k];
  if (isinf(hs) && isinf(to)) {
    /* before any event: the next event tells */
    return in->heel_strike[0] < in->toe_off[0] ? GD_PHASE_SWING : GD_PHASE_STANCE;
  }
  return hs > to ? GD_PHASE_STANCE : GD_PHASE_SWING;
}

static gdStatus check_input(const gdMvtSubject* s, const gdCapacityInput* in,
                            const gdCapacitySettings* st, char* err, size_t err_sz) {
  GD_RETURN_IF(!s || !in, GD_ERR_ARG, err, err_sz, "capacity: NULL subject or input");
  GD_RETURN_IF(in->n < 2 || !in->time || !in->angle || !in->velocity || !in->torque, GD_ERR_ARG,
               err, err_sz, "capacity: need at least 2 samples of time, angle, velocity, torque");
  GD_RETURN_IF((unsigned)in->joint >= GD_MVT_NJOINT, GD_ERR_ARG, err, err_sz,
               "capacity: unknown joint %d", (int)in->joint);
  GD_RETURN_IF(!(s->mass > 0) || !isfinite(s->mass) || !(s->height > 0) || !isfinite(s->height),
               GD_ERR_ARG, err, err_sz, "capacity: subject mass %g kg and height %g m must be positive",
               s->mass, s->height);
  GD_RETURN_IF(st->n_thresholds < 0 || st->n_thresholds > GD_CAPACITY_MAX_THRESHOLDS ||
                   st->n_points < 2 || !(st->min_capacity > 0),
               GD_ERR_ARG, err, err_sz,
               "capacity: settings need 0..%d thresholds, n_points >= 2, min_capacity > 0",
               GD_CAPACITY_MAX_THRESHOLDS);
  for (size_t i = 0; i < in->n; i++)
    GD_RETURN_IF(!isfinite(in->time[i]) || !isfinite(in->angle[i]) || !isfinite(in->velocity[i]) ||
                     !isfinite(in->torque[i]),
                 GD_ERR_NONFINITE, err, err_sz, "capacity: sample %zu (t = %g s) is not finite", i,
                 in->time[i]);
  GD_RETURN_IF(!increasing(in->time, in->n), GD_ERR_ARG, err, err_sz,
               "capacity: time must be strictly increasing");
  GD_RETURN_IF((in->n_heel_strike && !in->heel_strike) || (in->n_toe_off && !in->toe_off),
               GD_ERR_ARG, err, err_sz, "capacity: NULL event array with a non-zero count");
  GD_RETURN_IF(in->n_heel_strike && !increasing(in->heel_strike, in->n_heel_strike), GD_ERR_ARG,
               err, err_sz, "capacity: heel strikes must be strictly increasing");
  GD_RETURN_IF(in->n_toe_off && !increasing(in->toe_off, in->n_toe_off), GD_ERR_ARG, err, err_sz,
               "capacity: toe-offs must be strictly increasing");
  return GD_OK;
}

/* peak of r->percent over samples with t in [t0, t1) (and phase ph unless UNKNOWN) */
static double peak_in(const gdCapacityResult* r, const double* time, double t0, double t1, int ph,
                      double* t_at) {
  double best = NAN;
  for (size_t i = 0; i < r->n; i++) {
    if (time[i] < t0 || time[i] >= t1) continue;
    if (ph != GD_PHASE_UNKNOWN && r->phase[i] != ph) continue;
    if (isnan(best) || r->percent[i] > best) {
      best = r->percent[i];
      if (t_at) *t_at = time[i];
    }
  }
  return best;
}

/* per-stride figures and the normalised curve */
static gdStatus strides(gdCapacityResult* r, const gdCapacityInput* in,
                        const gdCapacitySettings* st) {
  const double* t = in->time;
  /* heel strikes inside the data give the strides */
  size_t first = 0, count = 0;
  for (size_t k = 0; k < in->n_heel_strike; k++) {
    if (in->heel_strike[k] < t[0] || in->heel_strike[k] > t[in->n - 1]) continue;
    if (count == 0) first = k;
    count++;
  }
  if (count < 2) return GD_OK;
  size_t ns = count - 1;
  r->stride = gdi_calloc(ns, sizeof *r->stride);
  double* curves = gdi_malloc(ns * (size_t)st->n_points * sizeof(double));
  r->cycle_mean = gdi_malloc((size_t)st->n_points * sizeof(double));
  r->cycle_sd = gdi_malloc((size_t)st->n_points * sizeof(double));
  if (!r->stride || !curves || !r->cycle_mean || !r->cycle_sd) {
    gdi_free(curves);
    return GD_ERR_NOMEM;
  }
  r->n_strides = ns;
  for (size_t k = 0; k < ns; k++) {
    gdCapacityStride* S = &r->stride[k];
    S->t_start = in->heel_strike[first + k];
    S->t_end = in->heel_strike[first + k + 1];
    S->t_toe_off = NAN;
    for (size_t j = 0; j < in->n_toe_off; j++)
      if (in->toe_off[j] > S->t_start && in->toe_off[j] < S->t_end) {
        S->t_toe_off = in->toe_off[j];
        break;
      }
    /* peaks over the stride, and in stance and swing */
    S->peak = peak_in(r, t, S->t_start, S->t_end, GD_PHASE_UNKNOWN, &S->t_peak);
    S->peak_stance = isnan(S->t_toe_off) ? NAN : peak_in(r, t, S->t_start, S->t_toe_off, GD_PHASE_UNKNOWN, NULL);
    S->peak_swing = isnan(S->t_toe_off) ? NAN : peak_in(r, t, S->t_toe_off, S->t_end, GD_PHASE_UNKNOWN, NULL);
    /* time at or above each threshold on the piecewise-linear curve */
    double dur = S->t_end - S->t_start;
    for (int j = 0; j < st->n_thresholds; j++) {
      S->time_above[j] = gd_capacity_time_above(t, r->percent, r->n, st->thresholds[j], S->t_start, S->t_end);
      S->frac_above[j] = S->time_above[j] / dur;
    }
    /* the stride on n_points of the cycle */
    gd_capacity_normalize(curves + k * (size_t)st->n_points, st->n_points, t, r->percent, r->n,
                          S->t_start, S->t_end);
  }
  /* mean and sample SD across strides at each cycle point (GSL statistics) */
  for (int p = 0; p < st->n_points; p++) {
    r->cycle_mean[p] = gsl_stats_mean(curves + p, (size_t)st->n_points, ns);
    r->cycle_sd[p] = ns > 1 ? gsl_stats_sd_m(curves + p, (size_t)st->n_points, ns, r->cycle_mean[p]) : 0.0;
  }
  gdi_free(curves);
  return GD_OK;
}

gdStatus gd_capacity_run(const gdMvtSubject* s, const gdCapacityInput* in,
                         const gdCapacitySettings* settings, gdCapacityResult** out, char* err,
                         size_t err_sz) {
  GD_RETURN_IF(!out, GD_ERR_ARG, err, err_sz, "capacity: NULL output");
  *out = NULL;
  const gdCapacitySettings* st = settings ? settings : &gd_capacity_default_settings;
  GD_TRY(check_input(s, in, st, err, err_sz));

  gdCapacityResult* r = gdi_calloc(1, sizeof *r);
  if (!r) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "capacity: out of memory");
  r->joint = in->joint;
  r->n = in->n;
  r->n_points = st->n_points;
  r->n_thresholds = st->n_thresholds;
  memcpy(r->thresholds, st->thresholds, sizeof r->thresholds);
  r->percent = gdi_malloc(in->n * sizeof(double));
  r->capacity = gdi_malloc(in->n * sizeof(double));
  r->direction = gdi_malloc(in->n * sizeof(int));
  r->phase = gdi_malloc(in->n * sizeof(int));
  r->flags = gdi_malloc(in->n * sizeof(unsigned));
  if (!r->percent || !r->capacity || !r->direction || !r->phase || !r->flags) {
    gd_capacity_free(r);
    return gdi_errf(err, err_sz, GD_ERR_NOMEM, "capacity: out of memory");
  }

  /* per sample: capacity in the direction of the torque and the percent */
  for (size_t i = 0; i < in->n; i++) {
    gdMvtResult c;
    gdMvtDirection dir;
    gdStatus e = gd_mvt_capacity(s, in->joint, in->torque[i], in->angle[i], in->velocity[i], &st->mvt,
                                 &dir, &c);
    if (e != GD_OK) {
      gd_capacity_free(r);
      return gdi_errf(err, err_sz, e, "capacity: strength model failed at sample %zu (t = %g s): %s", i,
                      in->time[i], gd_status_str(e));
    }
    if (c.total < st->min_capacity) r->n_exhausted++;
    double den = c.total > st->min_capacity ? c.total : st->min_capacity;
    r->percent[i] = 100.0 * fabs(in->torque[i]) / den;
    r->capacity[i] = c.total;
    r->direction[i] = (int)dir;
    r->flags[i] = c.flags;
    r->phase[i] = phase_at(in, in->time[i]);
  }

  /* peaks over the whole trial and per phase */
  double tend = INFINITY;
  r->peak = peak_in(r, in->time, -INFINITY, tend, GD_PHASE_UNKNOWN, &r->t_peak);
  r->peak_stance = peak_in(r, in->time, -INFINITY, tend, GD_PHASE_STANCE, NULL);
  r->peak_swing = peak_in(r, in->time, -INFINITY, tend, GD_PHASE_SWING, NULL);

  gdStatus e = strides(r, in, st);
  if (e != GD_OK) {
    gd_capacity_free(r);
    return gdi_errf(err, err_sz, e, "capacity: out of memory");
  }
  *out = r;
  return GD_OK;
}

/* --------------------------------------------------------------- events -- */

gdStatus gd_capacity_contact_events(const double* t, const double* fy, size_t n, double threshold,
                                    double* hs, size_t hs_cap, size_t* nhs, double* to,
                                    size_t to_cap, size_t* nto) {
  if (!t || !fy || !hs || !to || !nhs || !nto || !isfinite(threshold)) return GD_ERR_ARG;
  *nhs = *nto = 0;
  /* crossings of the threshold between consecutive finite samples */
  size_t prev = n;
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(fy[i]) || !isfinite(t[i])) continue;
    if (prev < n) {
      int a = fy[prev] > threshold, b = fy[i] > threshold;
      if (a != b) {
        double tc = t[prev] + (threshold - fy[prev]) / (fy[i] - fy[prev]) * (t[i] - t[prev]);
        if (b && *nhs < hs_cap) hs[(*nhs)++] = tc;
        if (!b && *nto < to_cap) to[(*nto)++] = tc;
      }
    }
    prev = i;
  }
  return GD_OK;
}
