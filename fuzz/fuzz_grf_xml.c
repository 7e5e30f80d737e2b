/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the OpenSim ExternalLoads XML (gd_extloads_parse) and
 * its mapping onto the columns of a fixed two-plate force table
 * (gd_grf_from_opensim_table). A refused input leaves a message and nothing
 * allocated; an accepted one gives NUL-terminated fields, feet whose samples
 * are either unloaded (force 0, COP NaN, free moment 0) or loaded (vertical
 * force above the threshold, finite COP), and each foot's wrench (force at
 * the COP plus the free moment) has the force and the moment about the
 * origin of the loaded ExternalForces on that foot. */
#include <string.h>

#include "fuzz_common.h"
#include "gaitdyn/io/grf_opensim.h"

#define ROWS 16

/* time, the conventional columns of plates "" and "1_", and a short family
 * "a_" (force a_vx.., point a_px.., torque a_tx..) the dictionary names */
static gdTable* force_table(void) {
  static const char* const fam[][3] = {{"ground_force_v", "ground_force_p", "ground_torque_"},
                                       {"1_ground_force_v", "1_ground_force_p", "1_ground_torque_"},
                                       {"a_v", "a_p", "a_t"}};
  gdTable* t = NULL;
  if (gd_table_create(&t) != GD_OK) abort();
  t->source = NULL;
  gd_table_add_column(t, "time", NULL);
  for (int f = 0; f < 3; f++)
    for (int k = 0; k < 9; k++) {
      char nm[64];
      snprintf(nm, sizeof nm, "%s%c", fam[f][k / 3], "xyz"[k % 3]);
      gd_table_add_column(t, nm, NULL);
    }
  for (int i = 0; i < ROWS; i++) {
    double row[28];
    row[0] = i / 100.0;
    for (int f = 0; f < 3; f++) {
      double* v = &row[1 + 9 * f];
      double up = (i + 5 * f) % 7 < 3 ? 0 : 100.0 * ((i * (f + 2)) % 9) - 50; /* loaded, light, pulling */
      double F[3] = {0.1 * up, up, -0.05 * up}, P[3] = {0.1 * i, -0.0075 * f, 0.2 - 0.01 * i},
             T[3] = {0.5 * f, 2.0 - 0.1 * i, -0.3 * f};
      for (int a = 0; a < 3; a++) v[a] = F[a], v[3 + a] = P[a], v[6 + a] = T[a];
    }
    gd_table_append_row(t, row, i + 7);
  }
  return t;
}

static void check_loads(const gdExternalLoads* el) {
  GD_FUZZ_REQUIRE(el->n <= GD_EXTLOADS_MAX_FORCES);
  GD_FUZZ_REQUIRE(memchr(el->datafile, 0, sizeof el->datafile));
  for (size_t k = 0; k < el->n; k++) {
    const gdExternalForce* f = &el->force[k];
    GD_FUZZ_REQUIRE(memchr(f->name, 0, sizeof f->name) && memchr(f->body, 0, sizeof f->body));
    GD_FUZZ_REQUIRE(memchr(f->force_frame, 0, sizeof f->force_frame) && memchr(f->point_frame, 0, sizeof f->point_frame));
    GD_FUZZ_REQUIRE(memchr(f->force_id, 0, sizeof f->force_id) && memchr(f->point_id, 0, sizeof f->point_id));
    GD_FUZZ_REQUIRE(memchr(f->torque_id, 0, sizeof f->torque_id));
    GD_FUZZ_REQUIRE(f->body[0] && f->force_id[0] && f->force_frame[0] && f->point_frame[0]);
    GD_FUZZ_REQUIRE(f->side >= -1 && f->side <= 1 && f->line >= 1);
  }
}

/* column id + axis, or -1 */
static long id_col(const gdTable* t, const char* id, int a) {
  char nm[160];
  snprintf(nm, sizeof nm, "%s%c", id, "xyz"[a]);
  return id[0] ? gd_table_find(t, nm) : -1;
}

/* a x b */
static void cross(const double a[3], const double b[3], double c[3]) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/* the foot's wrench at row i has the force and the moment about the origin of
 * the loaded ExternalForces of that foot read from the table */
static void check_wrench(const gdTable* t, const gdExternalLoads* el, const gdGrf* g, int side, size_t i) {
  double F[3] = {0, 0, 0}, M[3] = {0, 0, 0}, scale = 1;
  for (size_t k = 0; k < el->n; k++) {
    const gdExternalForce* f = &el->force[k];
    if (f->disabled || f->side != side) continue;
    double Fi[3], Pi[3], Ti[3], c[3];
    for (int a = 0; a < 3; a++) {
      long tc = id_col(t, f->torque_id, a);
      Fi[a] = t->col[id_col(t, f->force_id, a)].v[i];
      Pi[a] = t->col[id_col(t, f->point_id, a)].v[i];
      Ti[a] = tc >= 0 ? t->col[tc].v[i] : 0;
    }
    if (!(Fi[1] > gd_grf_default_options.threshold_N)) continue;
    cross(Pi, Fi, c);
    for (int a = 0; a < 3; a++) {
      F[a] += Fi[a];
      M[a] += c[a] + Ti[a];
      scale += fabs(c[a]) + fabs(Ti[a]) + fabs(Fi[a]);
    }
  }
  const double *G = &g->force[3 * i], *q = &g->cop[3 * i];
  if (isnan(q[0])) { /* unloaded: no ExternalForce of the foot above the threshold */
    GD_FUZZ_REQUIRE(F[0] == 0 && F[1] == 0 && F[2] == 0);
    return;
  }
  double fm = g->free_moment ? g->free_moment[i] : 0, N[3];
  cross(q, G, N);
  N[1] += fm;
  for (int a = 0; a < 3; a++) {
    GD_FUZZ_REQUIRE(fabs(G[a] - F[a]) <= 1e-12 * scale);
    GD_FUZZ_REQUIRE(fabs(N[a] - M[a]) <= 1e-9 * scale);
  }
}

static void check_foot(const gdTable* t, const gdExternalLoads* el, const gdGrf* g, int side) {
  if (g->n == 0) {
    GD_FUZZ_REQUIRE(g->side == -1 && !g->force && !g->cop && !g->free_moment);
    return;
  }
  GD_FUZZ_REQUIRE(g->n == ROWS && g->side == side && g->up_axis == 1);
  GD_FUZZ_REQUIRE(fabs(g->rate_hz - 100) < 1e-9 && g->t0 == 0);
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
    check_wrench(t, el, g, side, i);
  }
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static gdTable* table = NULL;
  if (!table) table = force_table();
  static gdExternalLoads el;
  char err[512] = "";
  gdStatus s = gd_extloads_parse((const char*)data, size, "fuzz.xml", &el, err, sizeof err);
  if (s != GD_OK) {
    GD_FUZZ_REQUIRE(err[0] != '\0' && el.n == 0);
    return 0;
  }
  check_loads(&el);
  gdGrf feet[2];
  err[0] = '\0';
  s = gd_grf_from_opensim_table(table, &el, "fuzz.xml", NULL, feet, err, sizeof err);
  if (s != GD_OK) {
    GD_FUZZ_REQUIRE(err[0] != '\0');
    GD_FUZZ_REQUIRE(feet[0].n == 0 && feet[1].n == 0 && !feet[0].force && !feet[1].force);
    return 0;
  }
  for (int sd = 0; sd < 2; sd++) check_foot(table, &el, &feet[sd], sd);
  GD_FUZZ_REQUIRE(feet[0].n || feet[1].n);
  gd_grf_free(&feet[0]);
  gd_grf_free(&feet[1]);
  return 0;
}
