/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn fuzzing: the properties of the feet an OpenSim force reader
 * returns (fuzz_grf_xml.c, fuzz_grf_mot.c), checked against the table and
 * the ExternalLoads description they were made from. */
#ifndef GAITDYN_FUZZ_GRF_COMMON_H
#define GAITDYN_FUZZ_GRF_COMMON_H

#include <string.h>

#include "fuzz_common.h"
#include "gaitdyn/io/grf_opensim.h"

/* column id + axis (x, y, z, else X, Y, Z: grf_opensim.h), or -1 */
static inline long gd_fuzz_id_col(const gdTable* t, const char* id, int a) {
  char nm[160];
  long c = -1;
  for (int u = 0; id[0] && u < 2 && c < 0; u++) {
    snprintf(nm, sizeof nm, "%s%c", id, (u ? "XYZ" : "xyz")[a]);
    c = gd_table_find(t, nm);
  }
  return c;
}

static inline void gd_fuzz_cross(const double a[3], const double b[3], double c[3]) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/* every field NUL-terminated, the required ones set */
static inline void gd_fuzz_check_loads(const gdExternalLoads* el) {
  GD_FUZZ_REQUIRE(el->n <= GD_EXTLOADS_MAX_FORCES);
  GD_FUZZ_REQUIRE(memchr(el->datafile, 0, sizeof el->datafile));
  for (size_t k = 0; k < el->n; k++) {
    const gdExternalForce* f = &el->force[k];
    GD_FUZZ_REQUIRE(memchr(f->name, 0, sizeof f->name) && memchr(f->body, 0, sizeof f->body));
    GD_FUZZ_REQUIRE(memchr(f->force_frame, 0, sizeof f->force_frame) && memchr(f->point_frame, 0, sizeof f->point_frame));
    GD_FUZZ_REQUIRE(memchr(f->force_id, 0, sizeof f->force_id) && memchr(f->point_id, 0, sizeof f->point_id));
    GD_FUZZ_REQUIRE(memchr(f->torque_id, 0, sizeof f->torque_id));
    GD_FUZZ_REQUIRE(f->body[0] && f->force_id[0] && f->force_frame[0] && f->point_frame[0]);
    GD_FUZZ_REQUIRE(f->side >= -1 && f->side <= 1 && f->line >= 0);
  }
}

/* the foot's wrench at row i has the force and the moment about the origin
 * of the loaded ExternalForces of that foot read from the table; unloaded:
 * none of them above the threshold */
static inline void gd_fuzz_check_wrench(const gdTable* t, const gdExternalLoads* el, const gdGrf* g, int side,
                                        size_t i) {
  double F[3] = {0, 0, 0}, M[3] = {0, 0, 0}, scale = 1;
  for (size_t k = 0; k < el->n; k++) {
    const gdExternalForce* f = &el->force[k];
    if (f->disabled || f->side != side) continue;
    double Fi[3], Pi[3], Ti[3], c[3];
    for (int a = 0; a < 3; a++) {
      long tc = gd_fuzz_id_col(t, f->torque_id, a);
      Fi[a] = t->col[gd_fuzz_id_col(t, f->force_id, a)].v[i];
      Pi[a] = t->col[gd_fuzz_id_col(t, f->point_id, a)].v[i];
      Ti[a] = tc >= 0 ? t->col[tc].v[i] : 0;
    }
    if (!(Fi[1] > gd_grf_default_options.threshold_N)) continue;
    gd_fuzz_cross(Pi, Fi, c);
    for (int a = 0; a < 3; a++) {
      F[a] += Fi[a];
      M[a] += c[a] + Ti[a];
      scale += fabs(c[a]) + fabs(Ti[a]) + fabs(Fi[a]);
    }
  }
  const double *G = &g->force[3 * i], *q = &g->cop[3 * i];
  if (isnan(q[0])) {
    GD_FUZZ_REQUIRE(F[0] == 0 && F[1] == 0 && F[2] == 0);
    return;
  }
  double N[3];
  gd_fuzz_cross(q, G, N);
  N[1] += g->free_moment ? g->free_moment[i] : 0;
  for (int a = 0; a < 3; a++) {
    GD_FUZZ_REQUIRE(fabs(G[a] - F[a]) <= 1e-12 * scale);
    GD_FUZZ_REQUIRE(fabs(N[a] - M[a]) <= 1e-9 * scale);
  }
}

/* one foot of gd_grf_from_opensim_table(t, el): empty, or t's rows on its
 * clock (uniform, first time t0), y up; each sample unloaded (force 0, COP
 * NaN, free moment 0) or loaded (vertical force above the threshold, finite
 * COP and free moment), its wrench the table's */
static inline void gd_fuzz_check_foot(const gdTable* t, const gdExternalLoads* el, const gdGrf* g, int side) {
  if (g->n == 0) {
    GD_FUZZ_REQUIRE(g->side == -1 && !g->force && !g->cop && !g->free_moment);
    return;
  }
  GD_FUZZ_REQUIRE(g->n == t->nrows && g->n >= 2 && g->side == side && g->up_axis == 1);
  GD_FUZZ_REQUIRE(isfinite(g->rate_hz) && g->rate_hz > 0 && g->t0 == t->col[0].v[0]);
  GD_FUZZ_REQUIRE(memchr(g->source, 0, sizeof g->source));
  for (size_t i = 0; i < g->n; i++) {
    const double *F = &g->force[3 * i], *c = &g->cop[3 * i];
    double fm = g->free_moment ? g->free_moment[i] : 0;
    if (isnan(c[0])) {
      GD_FUZZ_REQUIRE(isnan(c[1]) && isnan(c[2]) && F[0] == 0 && F[1] == 0 && F[2] == 0 && fm == 0);
    } else {
      GD_FUZZ_REQUIRE(F[1] > gd_grf_default_options.threshold_N);
      GD_FUZZ_REQUIRE(isfinite(c[1]) && isfinite(c[2]) && isfinite(fm));
    }
    gd_fuzz_check_wrench(t, el, g, side, i);
  }
}

/* map el onto t and check what comes back */
static inline void gd_fuzz_check_mapping(const gdTable* t, const gdExternalLoads* el, const char* xml_name) {
  gdGrf feet[2];
  char err[512] = "";
  gdStatus s = gd_grf_from_opensim_table(t, el, xml_name, NULL, feet, err, sizeof err);
  if (s != GD_OK) {
    GD_FUZZ_REQUIRE(err[0] != '\0');
    GD_FUZZ_REQUIRE(feet[0].n == 0 && feet[1].n == 0 && !feet[0].force && !feet[1].force);
    return;
  }
  for (int sd = 0; sd < 2; sd++) gd_fuzz_check_foot(t, el, &feet[sd], sd);
  GD_FUZZ_REQUIRE(feet[0].n || feet[1].n);
  gd_grf_free(&feet[0]);
  gd_grf_free(&feet[1]);
}

#endif
