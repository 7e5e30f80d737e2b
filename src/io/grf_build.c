/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn io: one foot's ground reaction force series from the columns of a
 * table (grf_internal.h), shared by the OpenSim and CSV readers.
 *
 * At each sample the loaded wrenches (vertical force above the threshold)
 * are added about a reference point Q0 (the first loaded wrench's point):
 *   F = sum F_i,   M = sum (P_i - Q0) x F_i + T_i
 * and reduced to the centre of pressure on the horizontal plane at the
 * force-weighted height h of the points, with a moment about the vertical
 * only: with Q = Q0 moved to height h, M_Q = M - (Q - Q0) x F, and (a, b, u)
 * the horizontal, horizontal and vertical axes in cyclic order,
 *   r_b = M_Q,a / F_u,  r_a = -M_Q,b / F_u,  COP = Q + r,
 *   free moment = M_Q,u - (r_a F_b - r_b F_a).
 * The wrench (F at the COP plus the free moment) has the same moment about
 * every point as the wrenches read; a single wrench without torque keeps its
 * point exactly. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "grf_internal.h"

const gdGrfOptions gd_grf_default_options = {20.0, -1};

void gdi_wrench_init(gdiWrench* w) {
  for (int k = 0; k < 3; k++) w->f[k] = w->p[k] = w->m[k] = -1;
  w->fm = -1;
  w->f_scale = w->p_scale = w->m_scale = 1.0;
}

void gdi_grf_feet_clear(gdGrf feet[2]) {
  for (int s = 0; s < 2; s++) {
    memset(&feet[s], 0, sizeof feet[s]);
    feet[s].side = -1;
  }
}

gdStatus gdi_grf_options(const gdGrfOptions* in, gdGrfOptions* o, char* err, size_t err_sz) {
  *o = in ? *in : gd_grf_default_options;
  GD_RETURN_IF(!(isfinite(o->threshold_N) && o->threshold_N >= 0), GD_ERR_ARG, err, err_sz,
               "ground reaction forces: threshold_N %g must be a finite number >= 0", o->threshold_N);
  GD_RETURN_IF(o->up_axis < -1 || o->up_axis > 2, GD_ERR_ARG, err, err_sz,
               "ground reaction forces: up_axis %d must be 0 (x), 1 (y), 2 (z) or -1 (the format's)",
               o->up_axis);
  return GD_OK;
}

int gdi_grf_guess_up(const gdTable* t, const gdiWrench* w, size_t nw) {
  double sum[3] = {0, 0, 0};
  for (size_t k = 0; k < nw; k++)
    for (int a = 0; a < 3; a++)
      for (size_t i = 0; w[k].f[a] >= 0 && i < t->nrows; i++) {
        double v = t->col[w[k].f[a]].v[i] * w[k].f_scale;
        if (isfinite(v)) sum[a] += fabs(v);
      }
  int up = 2;
  for (int a = 0; a < 3; a++)
    if (sum[a] > sum[up]) up = a;
  return up;
}

/* "file:line" of row i */
static void where(char* buf, size_t sz, const gdTable* t, size_t i) {
  const char* src = t->source ? t->source : "<table>";
  if (t->line && t->line[i] > 0) snprintf(buf, sz, "%s:%ld", src, t->line[i]);
  else snprintf(buf, sz, "%s: row %zu", src, i + 1);
}

/* time base: strictly increasing and uniform within a quarter sample */
static gdStatus uniform_time(const gdTable* t, size_t tc, double* t0, double* rate, char* err,
                             size_t err_sz) {
  GD_TRY(gd_table_check_time(t, tc, err, err_sz));
  const double* v = t->col[tc].v;
  size_t n = t->nrows;
  if (n < 2)
    return gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: %zu sample: a force series needs at least 2",
                    t->source ? t->source : "<table>", n);
  double dt = (v[n - 1] - v[0]) / (double)(n - 1);
  GD_RETURN_IF(!(isfinite(dt) && dt > 0), GD_ERR_FORMAT, err, err_sz,
               "%s: time from %g to %g s: no usable sampling interval", t->source ? t->source : "<table>",
               v[0], v[n - 1]);
  for (size_t i = 1; i < n; i++) {
    double off = (v[i] - (v[0] + (double)i * dt)) / dt;
    if (!(fabs(off) <= 0.25)) {
      char w[300];
      where(w, sizeof w, t, i);
      return gdi_errf(err, err_sz, GD_ERR_FORMAT,
                      "%s:%zu '%s': time %.10g s is %.2f samples off the uniform %.6g Hz grid from "
                      "%.10g s (forces must be uniformly sampled)",
                      w, tc + 1, t->col[tc].name, v[i], off, 1.0 / dt, v[0]);
    }
  }
  *t0 = v[0];
  *rate = 1.0 / dt;
  return GD_OK;
}

/* value of column c at row i, or 0 for an absent column */
static double val(const gdTable* t, long c, size_t i) { return c < 0 ? 0.0 : t->col[c].v[i]; }

/* message for a non-finite value of column c at row i where the foot is loaded */
static gdStatus bad_value(const gdTable* t, long c, size_t i, double fu, char* err, size_t err_sz) {
  char w[300];
  where(w, sizeof w, t, i);
  double x = t->col[c].v[i];
  return gdi_errf(err, err_sz, GD_ERR_NONFINITE, "%s:%ld '%s': value is %s where the foot is loaded (%.6g N up)",
                  w, c + 1, t->col[c].name, isnan(x) ? "NaN" : "infinite", fu);
}

/* force of a wrench at row i, N */
static void force_at(const gdTable* t, const gdiWrench* w, size_t i, double F[3]) {
  for (int a = 0; a < 3; a++) F[a] = val(t, w->f[a], i) * w->f_scale;
}

/* point (m) and torque (N·m) of a wrench at row i; GD_ERR_NONFINITE names the column */
static gdStatus wrench_at(const gdTable* t, const gdiWrench* w, size_t i, int up, const double F[3], double P[3],
                          double T[3], char* err, size_t err_sz) {
  for (int a = 0; a < 3; a++) {
    P[a] = val(t, w->p[a], i) * w->p_scale;
    T[a] = val(t, w->m[a], i) * w->m_scale;
    if (!isfinite(P[a])) return bad_value(t, w->p[a], i, F[up], err, err_sz);
    if (!isfinite(T[a])) return bad_value(t, w->m[a], i, F[up], err, err_sz);
  }
  if (w->fm >= 0) {
    double fm = t->col[w->fm].v[i] * w->m_scale;
    if (!isfinite(fm)) return bad_value(t, w->fm, i, F[up], err, err_sz);
    T[up] += fm;
  }
  return GD_OK;
}

/* a x b */
static void cross(const double a[3], const double b[3], double c[3]) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/* sample i of the foot: force, cop, free moment (loaded = 0: zero, NaN, 0) */
static gdStatus sample(const gdTable* t, const gdiWrench* w, size_t nw, int up, double thr, size_t i,
                       double F[3], double cop[3], double* fm, char* err, size_t err_sz) {
  double Q0[3] = {0, 0, 0}, M[3] = {0, 0, 0}, hsum = 0;
  int loaded = 0;
  F[0] = F[1] = F[2] = 0;
  for (size_t k = 0; k < nw; k++) {
    double Fi[3], Pi[3] = {0, 0, 0}, Ti[3] = {0, 0, 0}, r[3], c[3]; /* set by wrench_at when it succeeds */
    force_at(t, &w[k], i, Fi);
    if (!(Fi[up] > thr)) continue;
    GD_TRY(wrench_at(t, &w[k], i, up, Fi, Pi, Ti, err, err_sz));
    if (!loaded) memcpy(Q0, Pi, sizeof Q0);
    loaded = 1;
    for (int a = 0; a < 3; a++) r[a] = Pi[a] - Q0[a];
    cross(r, Fi, c);
    for (int a = 0; a < 3; a++) {
      F[a] += Fi[a];
      M[a] += c[a] + Ti[a];
    }
    hsum += Fi[up] * r[up];
  }
  *fm = 0;
  cop[0] = cop[1] = cop[2] = NAN;
  if (!loaded) return GD_OK;
  int a = (up + 1) % 3, b = (up + 2) % 3;
  double d[3] = {0, 0, 0}, c[3], MQ[3], r[3] = {0, 0, 0};
  d[up] = hsum / F[up];
  cross(d, F, c);
  for (int k = 0; k < 3; k++) MQ[k] = M[k] - c[k];
  r[b] = MQ[a] / F[up];
  r[a] = -MQ[b] / F[up];
  for (int k = 0; k < 3; k++) cop[k] = Q0[k] + d[k] + r[k];
  *fm = MQ[up] - (r[a] * F[b] - r[b] * F[a]);
  if (!(isfinite(cop[0]) && isfinite(cop[1]) && isfinite(cop[2]) && isfinite(*fm))) {
    char wh[300];
    where(wh, sizeof wh, t, i);
    return gdi_errf(err, err_sz, GD_ERR_NONFINITE,
                    "%s: the centre of pressure is not finite (%.6g N up): values out of range", wh, F[up]);
  }
  return GD_OK;
}

gdStatus gdi_grf_build(const gdTable* t, size_t time_col, const gdiWrench* w, size_t nw, int up,
                       double threshold, int side, const char* source, gdGrf* out, char* err,
                       size_t err_sz) {
  memset(out, 0, sizeof *out);
  out->side = -1;
  GD_RETURN_IF(up < 0 || up > 2 || nw == 0, GD_ERR_ARG, err, err_sz, "gdi_grf_build: bad arguments");
  for (size_t k = 0; k < nw; k++)
    GD_RETURN_IF(w[k].f[up] < 0 || w[k].f[up] >= (long)t->ncols, GD_ERR_ARG, err, err_sz,
                 "gdi_grf_build: wrench %zu has no vertical force column", k);
  double t0 = 0, rate = 0;
  GD_TRY(uniform_time(t, time_col, &t0, &rate, err, err_sz));
  /* forces finite everywhere (they decide where the foot is loaded) */
  for (size_t k = 0; k < nw; k++) {
    size_t cols[3], nc = 0;
    for (int a = 0; a < 3; a++)
      if (w[k].f[a] >= 0) cols[nc++] = (size_t)w[k].f[a];
    GD_TRY(gd_table_check_finite(t, cols, nc, err, err_sz));
  }
  int torque = nw > 1;
  for (size_t k = 0; k < nw; k++) torque |= w[k].m[0] >= 0 || w[k].fm >= 0;
  size_t n = t->nrows;
  gdGrf g = {0};
  g.force = gdi_malloc(3 * n * sizeof *g.force);
  g.cop = gdi_malloc(3 * n * sizeof *g.cop);
  g.free_moment = torque ? gdi_malloc(n * sizeof *g.free_moment) : NULL;
  gdStatus s = GD_OK;
  if (!g.force || !g.cop || (torque && !g.free_moment))
    s = gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory for %zu force samples",
                 t->source ? t->source : "<table>", n);
  for (size_t i = 0; s == GD_OK && i < n; i++) {
    double fm = 0;
    s = sample(t, w, nw, up, threshold, i, &g.force[3 * i], &g.cop[3 * i], &fm, err, err_sz);
    if (g.free_moment) g.free_moment[i] = fm;
  }
  if (s != GD_OK) {
    gd_grf_free(&g);
    return s;
  }
  g.n = n;
  g.rate_hz = rate;
  g.t0 = t0;
  g.side = side;
  g.up_axis = up;
  snprintf(g.source, sizeof g.source, "%s", source ? source : "");
  *out = g;
  return GD_OK;
}
