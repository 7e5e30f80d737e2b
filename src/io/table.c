/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn io: gdTable, the time-series container every reader fills and
 * every writer reads: named double columns with units, per-row source lines
 * and header metadata. All memory through gdi_malloc. */
#include <ctype.h>
#include <math.h>
#include <string.h>

#include "io_internal.h"

gdStatus gd_table_create(gdTable** out) {
  if (!out) return GD_ERR_ARG;
  *out = gdi_calloc(1, sizeof(gdTable));
  return *out ? GD_OK : GD_ERR_NOMEM;
}

void gd_table_free(gdTable* t) {
  if (!t) return;
  for (size_t j = 0; j < t->ncols; j++) {
    gdi_free(t->col[j].name);
    gdi_free(t->col[j].v);
  }
  gdi_free(t->col);
  gdi_free(t->line);
  for (size_t i = 0; i < t->nmeta; i++) {
    gdi_free(t->meta[i].key);
    gdi_free(t->meta[i].value);
  }
  gdi_free(t->meta);
  gdi_free(t->source);
  gdi_free(t);
}

gdStatus gd_table_add_column(gdTable* t, const char* name, size_t* index) {
  if (!t || !name || !*name) return GD_ERR_ARG;
  if (gd_table_find(t, name) >= 0) return GD_ERR_ARG;
  /* grow the column array */
  if (t->ncols == t->cap_cols) {
    size_t cap = t->cap_cols ? 2 * t->cap_cols : 8;
    gdColumn* c = gdi_realloc(t->col, cap * sizeof *c);
    if (!c) return GD_ERR_NOMEM;
    t->col = c;
    t->cap_cols = cap;
  }
  gdColumn col = {0};
  col.name = gdi_strdup(name);
  if (!col.name) return GD_ERR_NOMEM;
  col.unit = gd_unit_from_name(name, NULL);
  /* existing rows read NaN in the new column */
  if (t->cap_rows) {
    col.v = gdi_malloc(t->cap_rows * sizeof(double));
    if (!col.v) {
      gdi_free(col.name);
      return GD_ERR_NOMEM;
    }
    for (size_t i = 0; i < t->nrows; i++) col.v[i] = NAN;
  }
  t->col[t->ncols] = col;
  if (index) *index = t->ncols;
  t->ncols++;
  return GD_OK;
}

/* make room for at least one more row in every column and the line array */
static gdStatus grow_rows(gdTable* t) {
  if (t->nrows < t->cap_rows) return GD_OK;
  size_t cap = t->cap_rows ? 2 * t->cap_rows : 64;
  if (cap > ((size_t)-1) / sizeof(double) / 2) return GD_ERR_NOMEM;
  long* line = gdi_realloc(t->line, cap * sizeof *line);
  if (!line) return GD_ERR_NOMEM;
  t->line = line;
  /* columns one by one; a failure leaves the grown ones usable (capacity
   * is only raised once all have grown) */
  for (size_t j = 0; j < t->ncols; j++) {
    double* v = gdi_realloc(t->col[j].v, cap * sizeof *v);
    if (!v) return GD_ERR_NOMEM;
    t->col[j].v = v;
  }
  t->cap_rows = cap;
  return GD_OK;
}

gdStatus gd_table_append_row(gdTable* t, const double* values, long line) {
  if (!t || (!values && t->ncols)) return GD_ERR_ARG;
  GD_TRY(grow_rows(t));
  for (size_t j = 0; j < t->ncols; j++) t->col[j].v[t->nrows] = values[j];
  t->line[t->nrows] = line;
  t->nrows++;
  return GD_OK;
}

gdStatus gd_table_rename(gdTable* t, size_t col, const char* name) {
  if (!t || col >= t->ncols || !name || !*name) return GD_ERR_ARG;
  long other = gd_table_find(t, name);
  if (other >= 0 && (size_t)other != col) return GD_ERR_ARG;
  char* n = gdi_strdup(name);
  if (!n) return GD_ERR_NOMEM;
  gdi_free(t->col[col].name);
  t->col[col].name = n;
  t->col[col].unit = gd_unit_from_name(n, NULL);
  return GD_OK;
}

gdStatus gd_table_set_unit(gdTable* t, size_t col, gdUnit unit) {
  if (!t || col >= t->ncols || (int)unit < 0 || unit >= GD_NUNIT) return GD_ERR_ARG;
  t->col[col].unit = unit;
  return GD_OK;
}

gdStatus gd_table_convert(gdTable* t, size_t col, gdUnit to) {
  if (!t || col >= t->ncols) return GD_ERR_ARG;
  gdColumn* c = &t->col[col];
  double f;
  GD_TRY(gd_unit_factor(c->unit, to, &f));
  if (c->unit == to) return GD_OK;
  /* new name: the stem with the target suffix (a name whose unit was set
   * without a suffix keeps its whole name as the stem) */
  size_t stem;
  gdUnit named = gd_unit_from_name(c->name, &stem);
  if (named != c->unit) stem = strlen(c->name);
  const char* suf = gd_unit_suffix(to);
  size_t k = strlen(suf);
  char* n = gdi_malloc(stem + k + 2);
  if (!n) return GD_ERR_NOMEM;
  memcpy(n, c->name, stem);
  n[stem] = '_';
  memcpy(n + stem + 1, suf, k + 1);
  long other = gd_table_find(t, n);
  if (other >= 0 && (size_t)other != col) {
    gdi_free(n);
    return GD_ERR_ARG;
  }
  /* scale the values in one place */
  for (size_t i = 0; i < t->nrows; i++) c->v[i] *= f;
  gdi_free(c->name);
  c->name = n;
  c->unit = to;
  return GD_OK;
}

gdStatus gd_table_to_si(gdTable* t) {
  if (!t) return GD_ERR_ARG;
  for (size_t j = 0; j < t->ncols; j++) {
    gdUnit si = gd_unit_si(t->col[j].unit);
    if (si != t->col[j].unit) GD_TRY(gd_table_convert(t, j, si));
  }
  return GD_OK;
}

long gd_table_find(const gdTable* t, const char* name) {
  if (!t || !name) return -1;
  for (size_t j = 0; j < t->ncols; j++)
    if (!strcmp(t->col[j].name, name)) return (long)j;
  return -1;
}

/* case-insensitive comparison of the first n bytes of a and the whole of b */
static int ieq(const char* a, size_t n, const char* b) {
  if (strlen(b) != n) return 0;
  for (size_t i = 0; i < n; i++)
    if (tolower((unsigned char)a[i]) != tolower((unsigned char)b[i])) return 0;
  return 1;
}

long gd_table_find_any(const gdTable* t, const char* const* names) {
  if (!t || !names) return -1;
  for (const char* const* nm = names; *nm; nm++) {
    /* exact name, then case-insensitive, then the stem without unit */
    long j = gd_table_find(t, *nm);
    if (j >= 0) return j;
    for (size_t k = 0; k < t->ncols; k++)
      if (ieq(t->col[k].name, strlen(t->col[k].name), *nm)) return (long)k;
    for (size_t k = 0; k < t->ncols; k++) {
      size_t stem;
      gd_unit_from_name(t->col[k].name, &stem);
      if (ieq(t->col[k].name, stem, *nm)) return (long)k;
    }
  }
  return -1;
}

const double* gd_table_column(const gdTable* t, const char* name) {
  long j = gd_table_find(t, name);
  return j < 0 ? NULL : t->col[j].v;
}

gdStatus gd_table_set_meta(gdTable* t, const char* key, const char* value) {
  if (!t || !key || !value) return GD_ERR_ARG;
  char* v = gdi_strdup(value);
  if (!v) return GD_ERR_NOMEM;
  /* replace an existing key */
  for (size_t i = 0; i < t->nmeta; i++)
    if (!strcmp(t->meta[i].key, key)) {
      gdi_free(t->meta[i].value);
      t->meta[i].value = v;
      return GD_OK;
    }
  char* k = gdi_strdup(key);
  if (!k) {
    gdi_free(v);
    return GD_ERR_NOMEM;
  }
  if (t->nmeta == t->cap_meta) {
    size_t cap = t->cap_meta ? 2 * t->cap_meta : 8;
    gdMeta* m = gdi_realloc(t->meta, cap * sizeof *m);
    if (!m) {
      gdi_free(k);
      gdi_free(v);
      return GD_ERR_NOMEM;
    }
    t->meta = m;
    t->cap_meta = cap;
  }
  t->meta[t->nmeta].key = k;
  t->meta[t->nmeta].value = v;
  t->nmeta++;
  return GD_OK;
}

const char* gd_table_meta(const gdTable* t, const char* key) {
  if (!t || !key) return NULL;
  for (size_t i = 0; i < t->nmeta; i++)
    if (!strcmp(t->meta[i].key, key)) return t->meta[i].value;
  return NULL;
}

/* "file:line" prefix of row i for messages */
static void where(char* buf, size_t sz, const gdTable* t, size_t i) {
  const char* src = t->source ? t->source : "<table>";
  if (t->line && t->line[i] > 0) snprintf(buf, sz, "%s:%ld", src, t->line[i]);
  else snprintf(buf, sz, "%s: row %zu", src, i + 1);
}

gdStatus gd_table_check_time(const gdTable* t, size_t col, char* err, size_t err_sz) {
  if (!t || col >= t->ncols) return gdi_errf(err, err_sz, GD_ERR_ARG, "no such time column");
  const char* name = t->col[col].name;
  char w[300];
  if (t->nrows == 0)
    return gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: no data rows", t->source ? t->source : "<table>");
  const double* v = t->col[col].v;
  for (size_t i = 0; i < t->nrows; i++) {
    /* every time finite */
    if (!isfinite(v[i])) {
      where(w, sizeof w, t, i);
      return gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%zu '%s': time is not a finite number", w,
                      col + 1, name);
    }
    /* each strictly after the one before */
    if (i > 0 && !(v[i] > v[i - 1])) {
      where(w, sizeof w, t, i);
      char prev[300];
      where(prev, sizeof prev, t, i - 1);
      return gdi_errf(err, err_sz, GD_ERR_FORMAT,
                      "%s:%zu '%s': time %.10g is not after %.10g (%s); time must increase strictly",
                      w, col + 1, name, v[i], v[i - 1], v[i] == v[i - 1] ? "repeated" : "goes back");
    }
  }
  return GD_OK;
}

gdStatus gd_table_check_finite(const gdTable* t, const size_t* cols, size_t ncols, char* err,
                               size_t err_sz) {
  if (!t) return gdi_errf(err, err_sz, GD_ERR_ARG, "no table");
  size_t n = cols ? ncols : t->ncols;
  for (size_t k = 0; k < n; k++)
    if (cols && cols[k] >= t->ncols) return gdi_errf(err, err_sz, GD_ERR_ARG, "column %zu out of range", cols[k]);
  /* row-major scan so the first offending line is reported */
  for (size_t i = 0; i < t->nrows; i++)
    for (size_t k = 0; k < n; k++) {
      size_t j = cols ? cols[k] : k;
      double x = t->col[j].v[i];
      if (!isfinite(x)) {
        char w[300];
        where(w, sizeof w, t, i);
        return gdi_errf(err, err_sz, GD_ERR_NONFINITE, "%s:%zu '%s': value is %s%s", w, j + 1,
                        t->col[j].name, isnan(x) ? "NaN" : (x > 0 ? "+Inf" : "-Inf"),
                        isnan(x) ? " (empty or missing field?)" : "");
      }
    }
  return GD_OK;
}
