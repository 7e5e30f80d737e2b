/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn io: ground reaction forces from any file (grf_read.h): the format
 * by extension, and the named-column CSV layout. */
#include <ctype.h>
#include <string.h>

#include "gaitdyn/io/grf_opensim.h"
#include "grf_internal.h"

/* column whose name without unit suffix is stem; its unit in *unit */
static long find_stem(const gdTable* t, const char* stem, gdUnit* unit) {
  size_t n = strlen(stem);
  for (size_t j = 0; j < t->ncols; j++) {
    size_t sl;
    gdUnit u = gd_unit_from_name(t->col[j].name, &sl);
    if (sl == n && !strncmp(t->col[j].name, stem, n)) {
      *unit = u;
      return (long)j;
    }
  }
  return -1;
}

/* column <side>_<what>_<axis> with a unit of quantity `si`; factor to si in *f */
static gdStatus csv_column(const gdTable* t, const char* side, const char* what, const char* axis, gdUnit si,
                           long* col, double* f, char* err, size_t err_sz) {
  char stem[64];
  snprintf(stem, sizeof stem, "%s_%s%s%s", side, what, axis[0] ? "_" : "", axis);
  gdUnit u = GD_UNIT_NONE;
  *col = find_stem(t, stem, &u);
  const char* src = t->source ? t->source : "<table>";
  GD_RETURN_IF(*col < 0, GD_ERR_FORMAT, err, err_sz, "%s: no column '%s_%s' (the %s ground reaction force needs it)",
               src, stem, gd_unit_suffix(si), side);
  if (gd_unit_factor(u, si, f) != GD_OK)
    return gdi_errf(err, err_sz, GD_ERR_UNITS, "%s: column %ld '%s': unit '%s' is not one of %s (e.g. %s_%s)", src,
                    *col + 1, t->col[*col].name, gd_unit_suffix(u), gd_unit_suffix(si), stem, gd_unit_suffix(si));
  return GD_OK;
}

/* one side's columns; *present 0 when the table has none of its force columns */
static gdStatus csv_side(const gdTable* t, const char* side, gdiWrench* w, int* present, char* err, size_t err_sz) {
  static const char* const ax[3] = {"x", "y", "z"};
  gdi_wrench_init(w);
  *present = 0;
  for (int a = 0; a < 3; a++) {
    char stem[64];
    gdUnit u;
    snprintf(stem, sizeof stem, "%s_grf_%s", side, ax[a]);
    *present |= find_stem(t, stem, &u) >= 0;
  }
  if (!*present) return GD_OK;
  double f, pf[3];
  for (int a = 0; a < 3; a++) {
    GD_TRY(csv_column(t, side, "grf", ax[a], GD_UNIT_N, &w->f[a], &f, err, err_sz));
    GD_RETURN_IF(f != 1.0, GD_ERR_UNITS, err, err_sz, "%s: column '%s': forces must be in N",
                 t->source ? t->source : "<table>", t->col[w->f[a]].name);
    GD_TRY(csv_column(t, side, "cop", ax[a], GD_UNIT_M, &w->p[a], &pf[a], err, err_sz));
  }
  GD_RETURN_IF(pf[0] != pf[1] || pf[1] != pf[2], GD_ERR_UNITS, err, err_sz,
               "%s: the %s centre of pressure columns have different units", t->source ? t->source : "<table>",
               side);
  w->p_scale = pf[0];
  char stem[64];
  gdUnit u;
  snprintf(stem, sizeof stem, "%s_free_moment", side);
  if (find_stem(t, stem, &u) >= 0) {
    GD_TRY(csv_column(t, side, "free_moment", "", GD_UNIT_NM, &w->fm, &f, err, err_sz));
    GD_RETURN_IF(f != 1.0, GD_ERR_UNITS, err, err_sz, "%s: column '%s': the free moment must be in Nm",
                 t->source ? t->source : "<table>", t->col[w->fm].name);
  }
  return GD_OK;
}

/* up axis from the "up_axis" metadata (x/y/z or 0/1/2); -1 when absent */
static gdStatus meta_up(const gdTable* t, int* up, char* err, size_t err_sz) {
  const char* v = gd_table_meta(t, "up_axis");
  *up = -1;
  if (!v) return GD_OK;
  char c = (char)tolower((unsigned char)v[0]);
  if (v[0] && !v[1]) *up = c == 'x' || c == '0' ? 0 : c == 'y' || c == '1' ? 1 : c == 'z' || c == '2' ? 2 : -1;
  GD_RETURN_IF(*up < 0, GD_ERR_FORMAT, err, err_sz, "%s: metadata up_axis '%s': expected x, y or z",
               t->source ? t->source : "<table>", v);
  return GD_OK;
}

gdStatus gd_grf_from_csv_table(const gdTable* t, const gdGrfOptions* opts, gdGrf feet[2], char* err,
                               size_t err_sz) {
  if (!t || !feet) return gdi_errf(err, err_sz, GD_ERR_ARG, "gd_grf_from_csv_table: NULL argument");
  gdi_grf_feet_clear(feet);
  gdGrfOptions o;
  GD_TRY(gdi_grf_options(opts, &o, err, err_sz));
  const char* src = t->source ? t->source : "<table>";
  static const char* const tnames[] = {"time_s", "time", NULL};
  long tc = gd_table_find_any(t, tnames);
  GD_RETURN_IF(tc < 0, GD_ERR_FORMAT, err, err_sz, "%s: no time column 'time_s'", src);
  static const char* const sides[2] = {"right", "left"};
  gdiWrench w[2];
  int present[2];
  for (int s = 0; s < 2; s++) GD_TRY(csv_side(t, sides[s], &w[s], &present[s], err, err_sz));
  GD_RETURN_IF(!present[0] && !present[1], GD_ERR_NODATA, err, err_sz,
               "%s: no ground reaction force columns (right_grf_x_N ... or left_grf_x_N ...)", src);
  int up = o.up_axis;
  if (up < 0) GD_TRY(meta_up(t, &up, err, err_sz));
  if (up < 0) {
    gdiWrench both[2];
    size_t nb = 0;
    for (int s = 0; s < 2; s++)
      if (present[s]) both[nb++] = w[s];
    up = gdi_grf_guess_up(t, both, nb);
  }
  for (int s = 0; s < 2; s++) {
    if (!present[s]) continue;
    char label[64];
    snprintf(label, sizeof label, "%s_grf (CSV)", sides[s]);
    gdStatus st = gdi_grf_build(t, (size_t)tc, &w[s], 1, up, o.threshold_N, s, label, &feet[s], err, err_sz);
    if (st != GD_OK) {
      gd_grf_free(&feet[0]);
      gd_grf_free(&feet[1]);
      return st;
    }
  }
  return GD_OK;
}

/* 1 when path ends with ext (case-insensitive) */
static int ends_with(const char* path, const char* ext) {
  size_t n = strlen(path), k = strlen(ext);
  if (n < k) return 0;
  for (size_t i = 0; i < k; i++)
    if (tolower((unsigned char)path[n - k + i]) != ext[i]) return 0;
  return 1;
}

gdStatus gd_grf_read(const char* path, const gdGrfOptions* opts, gdGrf feet[2], char* err, size_t err_sz) {
  if (!path || !feet) return gdi_errf(err, err_sz, GD_ERR_ARG, "gd_grf_read: NULL argument");
  gdi_grf_feet_clear(feet);
  if (ends_with(path, ".xml") || ends_with(path, ".mot") || ends_with(path, ".sto")) {
    return gd_grf_opensim_read(path, opts, feet, err, err_sz);
  }
  if (ends_with(path, ".csv") || ends_with(path, ".tsv") || ends_with(path, ".txt")) {
    gdCsvOptions co = gd_csv_default_options;
    co.empty = GD_CSV_EMPTY_NAN;
    co.allow_nonfinite = 1;
    gdTable* t = NULL;
    GD_TRY(gd_csv_read(path, &co, &t, err, err_sz));
    gdStatus s = gd_grf_from_csv_table(t, opts, feet, err, err_sz);
    gd_table_free(t);
    return s;
  }
  return gdi_errf(err, err_sz, GD_ERR_UNSUPPORTED,
                  "%s: unknown ground reaction force file type (expected .xml ExternalLoads, .mot/.sto or .csv)",
                  path);
}
