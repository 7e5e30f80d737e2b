/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn io: ground reaction forces from named table columns and from the
 * GaitAnalysisToolKit FP<k> layout (include/gaitdyn/io/grf_table.h). The
 * columns are gathered, in SI, into a small table of their own (absent force
 * components as zeros) that the readers' shared reduction (gdi_grf_build)
 * turns into the foot's gdGrf. A moment about the origin is a wrench whose
 * point is the origin: the reduction moves it to the COP exactly. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/io/grf_table.h"
#include "grf_internal.h"

static const char* const TIME_NAMES[] = {"time_s", "time", "TimeStamp", "Time", NULL};

/* the SI unit a column of this kind must have */
enum { K_FORCE = 0, K_POINT, K_MOMENT, NKIND };
static const gdUnit KIND_SI[NKIND] = {GD_UNIT_N, GD_UNIT_M, GD_UNIT_NM};
static const char* const KIND_NAME[NKIND] = {"force", "position", "moment"};

/* append column `name` of t (kind k) to v in SI, or zeros under `absent` when
 * name is NULL; *idx gets its index in v */
static gdStatus add_col(gdTable* v, const gdTable* t, const char* name, int k, const char* absent, long* idx,
                        char* err, size_t err_sz) {
  const char* src = t->source ? t->source : "<table>";
  const double* x = NULL;
  double f = 1.0;
  if (name) {
    long c = gd_table_find(t, name);
    GD_RETURN_IF(c < 0, GD_ERR_FORMAT, err, err_sz, "%s: no %s column '%s'", src, KIND_NAME[k], name);
    gdUnit u = t->col[c].unit;
    if (u != GD_UNIT_NONE && gd_unit_factor(u, KIND_SI[k], &f) != GD_OK)
      return gdi_errf(err, err_sz, GD_ERR_UNITS, "%s:%ld '%s': unit '%s' is not a %s unit", src, c + 1, name,
                      gd_unit_suffix(u), KIND_NAME[k]);
    x = t->col[c].v;
  }
  size_t j;
  gdStatus st = gd_table_add_column(v, name ? name : absent, &j);
  GD_RETURN_IF(st != GD_OK, st, err, err_sz, "%s: column '%s': %s", src, name ? name : absent, gd_status_str(st));
  for (size_t i = 0; i < t->nrows; i++) v->col[j].v[i] = x ? f * x[i] : 0.0;
  *idx = (long)j;
  return GD_OK;
}

/* the view table: time, then the wrench's columns */
static gdStatus view(gdTable* v, const gdTable* t, const gdGrfColumns* c, gdiWrench* w, char* err, size_t err_sz) {
  static const char* const ZF[3] = {"(no Fx)", "(no Fy)", "(no Fz)"};
  const char* src = t->source ? t->source : "<table>";
  long tc = gd_table_find_any(t, TIME_NAMES);
  GD_RETURN_IF(tc < 0, GD_ERR_FORMAT, err, err_sz, "%s: no time column (expected time_s, time or TimeStamp)", src);
  const int use_cop = c->cop[0] || c->cop[1] || c->cop[2];
  const int use_mom = c->moment[0] || c->moment[1] || c->moment[2];
  GD_RETURN_IF(!use_cop && !use_mom, GD_ERR_ARG, err, err_sz,
               "%s: neither centre-of-pressure nor moment columns given for the force", src);
  GD_RETURN_IF(!c->force[c->up_axis], GD_ERR_ARG, err, err_sz, "%s: no vertical force column given", src);
  /* rows first (every column is appended with NaN rows, then filled) */
  for (size_t i = 0; i < t->nrows; i++) GD_TRY(gd_table_append_row(v, NULL, t->line ? t->line[i] : 0));
  size_t j;
  GD_RETURN_IF(gd_table_add_column(v, t->col[tc].name, &j) != GD_OK, GD_ERR_NOMEM, err, err_sz,
               "%s: out of memory", src);
  for (size_t i = 0; i < t->nrows; i++) v->col[j].v[i] = t->col[tc].v[i];
  gdi_wrench_init(w);
  for (int a = 0; a < 3; a++) GD_TRY(add_col(v, t, c->force[a], K_FORCE, ZF[a], &w->f[a], err, err_sz));
  for (int a = 0; a < 3; a++) {
    if (use_cop && c->cop[a]) GD_TRY(add_col(v, t, c->cop[a], K_POINT, "", &w->p[a], err, err_sz));
    if (!use_cop && c->moment[a]) GD_TRY(add_col(v, t, c->moment[a], K_MOMENT, "", &w->m[a], err, err_sz));
  }
  if (use_cop && c->free_moment) GD_TRY(add_col(v, t, c->free_moment, K_MOMENT, "", &w->fm, err, err_sz));
  return GD_OK;
}

gdStatus gd_grf_from_columns(gdGrf* g, const gdTable* t, const gdGrfColumns* c, const char* source, char* err,
                             size_t err_sz) {
  GD_RETURN_IF(!g || !t || !c, GD_ERR_ARG, err, err_sz, "gd_grf_from_columns: NULL argument");
  memset(g, 0, sizeof *g);
  g->side = -1;
  GD_RETURN_IF(c->up_axis < 0 || c->up_axis > 2, GD_ERR_ARG, err, err_sz, "GRF columns: up_axis %d (0, 1 or 2)",
               c->up_axis);
  GD_RETURN_IF(!(c->threshold_N >= 0.0) || !isfinite(c->threshold_N), GD_ERR_ARG, err, err_sz,
               "GRF columns: threshold %g N (must be >= 0)", c->threshold_N);
  gdTable* v = NULL;
  GD_RETURN_IF(gd_table_create(&v) != GD_OK, GD_ERR_NOMEM, err, err_sz, "GRF columns: out of memory");
  gdiWrench w;
  gdStatus st = view(v, t, c, &w, err, err_sz);
  if (st == GD_OK) {
    v->source = t->source; /* borrowed for messages, given back below */
    st = gdi_grf_build(v, 0, &w, 1, c->up_axis, c->threshold_N, c->side, source, g, err, err_sz);
    v->source = NULL;
  }
  gd_table_free(v);
  return st;
}

/* does t have column "FP<k>.<what>"? */
static int has_fp(const gdTable* t, int k, const char* what) {
  char nm[64];
  snprintf(nm, sizeof nm, "FP%d.%s", k, what);
  return gd_table_find(t, nm) >= 0;
}

int gd_grf_gtk_plates(const gdTable* t, int* plates, int max) {
  if (!t) return 0;
  int cnt = 0;
  for (size_t j = 0; j < t->ncols; j++) {
    int k = -1, len = 0;
    if (sscanf(t->col[j].name, "FP%d.ForX%n", &k, &len) != 1 || t->col[j].name[len] || k < 0) continue;
    if (!has_fp(t, k, "ForY") || !has_fp(t, k, "MomZ")) continue;
    int at = cnt < max ? cnt : max;
    while (at > 0 && plates && plates[at - 1] > k) { /* ascending */
      if (at < max) plates[at] = plates[at - 1];
      at--;
    }
    if (plates && at < max) plates[at] = k;
    cnt++;
  }
  return cnt;
}

gdStatus gd_grf_from_gtk(gdGrf* g, const gdTable* t, int plate, double threshold_N, char* err, size_t err_sz) {
  GD_RETURN_IF(!g || !t, GD_ERR_ARG, err, err_sz, "gd_grf_from_gtk: NULL argument");
  memset(g, 0, sizeof *g);
  g->side = -1;
  const char* src = t->source ? t->source : "<table>";
  int ks[8];
  int np = gd_grf_gtk_plates(t, ks, 8);
  if (plate <= 0) {
    GD_RETURN_IF(np == 0, GD_ERR_NODATA, err, err_sz,
                 "%s: no force plate columns (expected FP<k>.ForX, FP<k>.ForY, FP<k>.MomZ)", src);
    GD_RETURN_IF(np > 1, GD_ERR_ARG, err, err_sz, "%s: %d force plates (FP%d, FP%d%s): say which", src, np, ks[0],
                 ks[1], np > 2 ? ", ..." : "");
    plate = ks[0];
  }
  GD_RETURN_IF(!has_fp(t, plate, "ForX") || !has_fp(t, plate, "ForY") || !has_fp(t, plate, "MomZ"), GD_ERR_NODATA,
               err, err_sz, "%s: no force plate FP%d (expected FP%d.ForX, FP%d.ForY, FP%d.MomZ)", src, plate, plate,
               plate, plate);
  const int three = has_fp(t, plate, "ForZ") && has_fp(t, plate, "MomX") && has_fp(t, plate, "MomY");
  static const char* const F[3] = {"ForX", "ForY", "ForZ"};
  static const char* const M[3] = {"MomX", "MomY", "MomZ"};
  char fn[3][32], mn[3][32];
  gdGrfColumns c = {{NULL, NULL, NULL}, {NULL, NULL, NULL}, {NULL, NULL, NULL}, NULL, 1, threshold_N, -1};
  for (int a = 0; a < 3; a++) {
    snprintf(fn[a], sizeof fn[a], "FP%d.%s", plate, F[a]);
    snprintf(mn[a], sizeof mn[a], "FP%d.%s", plate, M[a]);
    if (a == 2 || three) c.moment[a] = mn[a];
    if (a < 2 || three) c.force[a] = fn[a];
  }
  char source[16];
  snprintf(source, sizeof source, "FP%d", plate);
  return gd_grf_from_columns(g, t, &c, source, err, err_sz);
}
