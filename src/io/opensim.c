/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn io: OpenSim .mot/.sto files (the OpenSim documentation's "Storage
 * (.sto) Files" and "Motion (.mot) Files" pages, and opensim-core's readers;
 * Delp et al. 2007).
 *
 * Reading follows OpenSim's own tolerant rules: scan to the line that is
 * exactly "endheader" (trimmed); key=value lines (version 1 Storage, and the
 * TimeSeriesTable versions 2-3) and SIMM "key value" lines (datacolumns,
 * datarows, range, name) become metadata, other lines are description; the
 * first line without a key is the table name. Then one label line whose
 * first label is "time", and rows split on any whitespace with exactly one
 * value per label (OpenSim's RowLengthMismatch). Writing emits the version 1
 * Storage header exactly, tab separated, '.' decimal point. */
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "io_internal.h"

/* SIMM header keywords written as "key value" */
static const char* const simm_keys[] = {"datacolumns", "datarows", "range", "name", "wrap", "keys", "units", NULL};

/* case-insensitive equality */
static int ieq(const char* a, const char* b) {
  for (; *a && *b; a++, b++)
    if (tolower((unsigned char)*a) != tolower((unsigned char)*b)) return 0;
  return *a == *b;
}

/* parse one header line into metadata; first = this is the file's first line */
static gdStatus header_line(gdTable* t, char* s, int first) {
  s = (char*)gdi_lskip(s);
  gdi_rstrip(s, strlen(s));
  if (!*s) return GD_OK;
  char* eq = strchr(s, '=');
  if (eq && eq != s) {
    /* key=value */
    char* ke = eq;
    while (ke > s && (ke[-1] == ' ' || ke[-1] == '\t' || ke[-1] == '\r')) ke--;
    *ke = '\0';
    return gd_table_set_meta(t, s, gdi_lskip(eq + 1));
  }
  /* SIMM "key value" */
  size_t k = strcspn(s, " \t");
  for (const char* const* key = simm_keys; *key; key++)
    if (strlen(*key) == k && !strncmp(s, *key, k)) {
      const char* v = "";
      if (s[k]) {
        s[k] = '\0';
        v = gdi_lskip(s + k + 1);
      }
      return gd_table_set_meta(t, *key, v);
    }
  /* the first line without a key names the table */
  if (first && *s != '#') return gd_table_set_meta(t, "name", s);
  return GD_OK;
}

/* integer metadata value, or -1 */
static long meta_long(const gdTable* t, const char* key) {
  const char* v = gd_table_meta(t, key);
  if (!v || !*v) return -1;
  char* e;
  long n = strtol(v, &e, 10);
  return (*gdi_lskip(e) == '\0' && n >= 0) ? n : -1;
}

int gd_opensim_in_degrees(const gdTable* t) {
  const char* v = gd_table_meta(t, "inDegrees");
  return v && (ieq(v, "yes") || ieq(v, "true") || !strcmp(v, "1"));
}

/* append one field pointer */
static gdStatus push_field(gdiFields* f, char* v) {
  if (f->n == f->cap) {
    size_t cap = f->cap ? 2 * f->cap : 64;
    char** n = gdi_realloc(f->v, cap * sizeof *n);
    if (!n) return GD_ERR_NOMEM;
    f->v = n;
    f->cap = cap;
  }
  f->v[f->n++] = v;
  return GD_OK;
}

/* the reader behind gd_opensim_read and gd_opensim_read_mem */
static gdStatus read_lines(gdiLines* L, gdTable** out, char* err, size_t err_sz) {
  gdTable* t = NULL;
  gdiFields f = {0}, g = {0}, h = {0};
  double* row = NULL;
  gdStatus s = gd_table_create(&t);
  const char* nm = L->name;
  int got = 0;
  long nan_count = 0, nan_line = 0;
  size_t nan_col = 0;
  if (s != GD_OK) goto nomem;
  if (!(t->source = gdi_strdup(nm))) goto nomem;

  /* header up to endheader */
  int seen_endheader = 0, any_line = 0;
  for (;;) {
    if ((s = gdi_lines_next(L, &got, err, err_sz)) != GD_OK) goto fail;
    if (!got) break;
    any_line = 1;
    gdi_rstrip(L->buf, L->len);
    if (!strcmp(gdi_lskip(L->buf), "endheader")) {
      seen_endheader = 1;
      break;
    }
    if ((s = header_line(t, L->buf, L->lineno == 1)) != GD_OK) goto nomem;
  }
  if (!any_line) {
    s = gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: empty file (expected an OpenSim .mot/.sto header)", nm);
    goto fail;
  }
  if (!seen_endheader) {
    s = gdi_errf(err, err_sz, GD_ERR_FORMAT,
                 "%s:%ld: no 'endheader' line (not an OpenSim .mot/.sto file?)", nm, L->lineno);
    goto fail;
  }
  /* element type: double, or a vector type whose cells hold k comma-separated components */
  const char* dt = gd_table_meta(t, "DataType");
  const char* const* comp = NULL;
  size_t k = 1;
  static const char* const c_vec3[] = {"x", "y", "z"};
  static const char* const c_quat[] = {"w", "x", "y", "z"};
  static const char* const c_vec6[] = {"1", "2", "3", "4", "5", "6"};
  if (dt && (!strcmp(dt, "Vec3") || !strcmp(dt, "UnitVec3"))) comp = c_vec3, k = 3;
  else if (dt && !strcmp(dt, "Quaternion")) comp = c_quat, k = 4;
  else if (dt && (!strcmp(dt, "Vec6") || !strcmp(dt, "SpatialVec"))) comp = c_vec6, k = 6;
  else if (dt && strcmp(dt, "double")) {
    s = gdi_errf(err, err_sz, GD_ERR_UNSUPPORTED,
                 "%s: DataType=%s is not supported (double, Vec3, UnitVec3, Quaternion, Vec6, SpatialVec)", nm, dt);
    goto fail;
  }

  /* the label line: tab separated when it has tabs, else whitespace */
  for (;;) {
    if ((s = gdi_lines_next(L, &got, err, err_sz)) != GD_OK) goto fail;
    if (!got) {
      s = gdi_errf(err, err_sz, GD_ERR_NODATA, "%s:%ld: no column labels after 'endheader'", nm, L->lineno);
      goto fail;
    }
    size_t n = gdi_rstrip(L->buf, L->len);
    if (*gdi_lskip(L->buf)) {
      L->len = n;
      break;
    }
  }
  long label_line = L->lineno;
  if ((s = gdi_split(L->buf, strchr(L->buf, '\t') != NULL, &f)) != GD_OK) goto nomem;
  while (f.n > 0 && !*f.v[f.n - 1]) f.n--; /* trailing tabs */
  if (f.n == 0 || !ieq(f.v[0], "time")) {
    char q[64];
    gdi_quote_field(q, sizeof q, f.n ? f.v[0] : "");
    s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld:1: the first column label must be 'time', got '%s'", nm,
                 label_line, q);
    goto fail;
  }
  for (size_t j = 0; j < f.n; j++) {
    char q[64];
    gdi_quote_field(q, sizeof q, f.v[j]);
    if (!*f.v[j]) {
      s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld:%zu: empty column label", nm, label_line, j + 1);
      goto fail;
    }
    long dup = gd_table_find(t, f.v[j]);
    if (dup >= 0) {
      s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld: duplicated column label '%s' (columns %ld and %zu)",
                   nm, label_line, q, dup + 1, j + 1);
      goto fail;
    }
    /* a vector label becomes one column per component: label_x, label_y, ... */
    for (size_t c = 0; c < (j && comp ? k : 1); c++) {
      char* name = (char*)f.v[j];
      char buf[320];
      if (j && comp) {
        snprintf(buf, sizeof buf, "%.300s_%s", f.v[j], comp[c]);
        name = buf;
        if (gd_table_find(t, name) >= 0) {
          s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld:%zu: column '%s' made twice from the labels", nm,
                       label_line, j + 1, q);
          goto fail;
        }
      }
      if ((s = gd_table_add_column(t, name, NULL)) != GD_OK) goto nomem;
    }
  }
  size_t nlabels = f.n;
  t->col[0].unit = GD_UNIT_S;
  size_t nc = t->ncols;
  if (!(row = gdi_malloc(nc * sizeof *row))) goto nomem;

  /* rows: whitespace separated, one value per label */
  for (;;) {
    if ((s = gdi_lines_next(L, &got, err, err_sz)) != GD_OK) goto fail;
    if (!got) break;
    if ((s = gdi_split(L->buf, comp != NULL, &f)) != GD_OK) goto nomem;
    if (comp) {
      /* vector cells: "a,b,c" or "~[a,b,c]" (SpatialVec "~[a,b,c],[d,e,f]") -> components */
      while (f.n > 0 && !*f.v[f.n - 1]) f.n--;
      if (f.n == 0) continue;
      if (f.n != nlabels) {
        s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld: row has %zu cells, the labels line %ld has %zu%s", nm,
                     L->lineno, f.n, label_line, nlabels, f.n < nlabels ? " (truncated line?)" : "");
        goto fail;
      }
      g.n = 0;
      for (size_t j = 0; j < f.n; j++) {
        if (j == 0) {
          if ((s = push_field(&g, f.v[0])) != GD_OK) goto nomem;
          continue;
        }
        for (char* p = f.v[j]; *p; p++)
          if (*p == ',' || *p == '~' || *p == '[' || *p == ']') *p = ' ';
        if ((s = gdi_split(f.v[j], 0, &h)) != GD_OK) goto nomem;
        if (h.n != k) {
          s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld:%zu '%s': %s cell has %zu component%s, expected %zu",
                       nm, L->lineno, j + 1, t->col[1 + (j - 1) * k].name, dt, h.n, h.n == 1 ? "" : "s", k);
          goto fail;
        }
        for (size_t c = 0; c < k; c++)
          if ((s = push_field(&g, h.v[c])) != GD_OK) goto nomem;
      }
      gdiFields tmp = f;
      f = g;
      g = tmp;
    }
    if (f.n == 0) continue;
    if (f.n != nc) {
      s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld: row has %zu value%s, the labels line %ld has %zu%s", nm,
                   L->lineno, f.n, f.n == 1 ? "" : "s", label_line, nc,
                   f.n < nc ? " (truncated line?)" : "");
      goto fail;
    }
    for (size_t j = 0; j < nc; j++) {
      int r = gdi_parse_number(f.v[j], &row[j]);
      /* NaN (OpenSim writes "nan" for missing values) is kept and counted */
      if (r == GDI_NUM_NONFINITE && isnan(row[j])) {
        if (!nan_count++) {
          nan_line = L->lineno;
          nan_col = j + 1;
        }
        continue;
      }
      if (r != GDI_NUM_OK) {
        char q[64];
        gdi_quote_field(q, sizeof q, f.v[j]);
        /* the file's column: a vector cell holds k of the table's columns */
        size_t fc = comp && j ? 2 + (j - 1) / k : j + 1;
        s = gdi_errf(err, err_sz, r == GDI_NUM_BAD ? GD_ERR_FORMAT : GD_ERR_NONFINITE,
                     "%s:%ld:%zu '%s': expected a %snumber, got '%s'", nm, L->lineno, fc, t->col[j].name,
                     r == GDI_NUM_BAD ? "" : "finite ", q);
        goto fail;
      }
    }
    if ((s = gd_table_append_row(t, row, L->lineno)) != GD_OK) goto nomem;
  }

  /* header counts that disagree with the data are a warning, as in OpenSim */
  long nrows = meta_long(t, "nRows");
  if (nrows < 0) nrows = meta_long(t, "datarows");
  long ncols = meta_long(t, "nColumns");
  if (ncols < 0) ncols = meta_long(t, "datacolumns");
  if (nrows >= 0 && (size_t)nrows != t->nrows)
    snprintf(t->warning, sizeof t->warning, "%s: the header says %ld rows but the file has %zu", nm, nrows,
             t->nrows);
  else if (ncols >= 0 && (size_t)ncols != nlabels)
    snprintf(t->warning, sizeof t->warning, "%s: the header says %ld columns but the labels line has %zu", nm,
             ncols, nlabels);
  else if (nan_count)
    snprintf(t->warning, sizeof t->warning, "%s: %ld NaN value%s, the first at line %ld column %zu '%s'", nm,
             nan_count, nan_count == 1 ? "" : "s", nan_line, comp && nan_col > 1 ? 2 + (nan_col - 2) / k : nan_col,
             t->col[nan_col - 1].name);
  gdi_fields_free(&f);
  gdi_fields_free(&g);
  gdi_fields_free(&h);
  gdi_free(row);
  *out = t;
  return GD_OK;

nomem:
  s = gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s:%ld: out of memory", nm, L->lineno);
fail:
  gdi_fields_free(&f);
  gdi_fields_free(&g);
  gdi_fields_free(&h);
  gdi_free(row);
  gd_table_free(t);
  return s;
}

gdStatus gd_opensim_read(const char* path, gdTable** out, char* err, size_t err_sz) {
  return gdi_lines_parse_file(read_lines, path, out, err, err_sz);
}

gdStatus gd_opensim_read_mem(const char* data, size_t size, const char* name, gdTable** out, char* err,
                             size_t err_sz) {
  return gdi_lines_parse_mem(read_lines, data, size, name, out, err, err_sz);
}

/* ---- writer */

/* keys the version 1 header writes itself */
static int reserved(const char* k) {
  static const char* const r[] = {"name", "version", "nRows", "nColumns", "inDegrees", "endheader",
                                  "datacolumns", "datarows", "range", "DataType", NULL};
  for (const char* const* p = r; *p; p++)
    if (!strcmp(*p, k)) return 1;
  return 0;
}

/* text without line breaks, tabs or '=' for a header line */
static void put_clean(FILE* f, const char* s, int allow_eq) {
  for (; *s; s++) fputc((*s == '\n' || *s == '\r' || *s == '\t' || (!allow_eq && *s == '=')) ? ' ' : *s, f);
}

gdStatus gd_opensim_write(const gdTable* t, const char* path, const gdWriteOptions* opts, char* err,
                          size_t err_sz) {
  if (!t) return gdi_errf(err, err_sz, GD_ERR_ARG, "no table");
  gdWriteOptions o = opts ? *opts : gd_write_default_options;
  /* time first, written as "time" */
  static const char* const time_names[] = {"time", "time_s", NULL};
  long tc = gd_table_find_any(t, time_names);
  if (tc < 0)
    return gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: no time column ('time' or 'time_s') to write a .mot/.sto file",
                    path ? path : "");
  double f_time = 1.0;
  if (gd_unit_factor(t->col[tc].unit == GD_UNIT_NONE ? GD_UNIT_S : t->col[tc].unit, GD_UNIT_S, &f_time) != GD_OK)
    return gdi_errf(err, err_sz, GD_ERR_UNITS, "%s: time column '%s' is not in a time unit", path ? path : "",
                    t->col[tc].name);
  /* inDegrees: option, else metadata, else the units of the columns */
  int deg = o.in_degrees;
  if (deg < 0) {
    if (gd_table_meta(t, "inDegrees")) deg = gd_opensim_in_degrees(t);
    else {
      deg = 0;
      for (size_t j = 0; j < t->ncols; j++) deg |= t->col[j].unit == GD_UNIT_DEG;
    }
  }
  gdAtomicFile* a = NULL;
  GD_TRY(gd_atomic_open(&a, path, err, err_sz));
  FILE* f = gd_atomic_stream(a);
  /* the version 1 "Storage" header */
  const char* name = o.name ? o.name : gd_table_meta(t, "name");
  put_clean(f, name && *name ? name : "gaitdyn", 1);
  fprintf(f, "\nversion=1\nnRows=%zu\nnColumns=%zu\ninDegrees=%s\n", t->nrows, t->ncols, deg ? "yes" : "no");
  for (size_t i = 0; i < t->nmeta; i++) {
    if (reserved(t->meta[i].key)) continue;
    put_clean(f, t->meta[i].key, 0);
    fputc('=', f);
    put_clean(f, t->meta[i].value, 1);
    fputc('\n', f);
  }
  fputs("endheader\ntime", f);
  for (size_t j = 0; j < t->ncols; j++) {
    if ((long)j == tc) continue;
    fputc('\t', f);
    put_clean(f, t->col[j].name, 1);
  }
  fputc('\n', f);
  /* rows, tab separated; NaN as "nan" */
  for (size_t i = 0; i < t->nrows; i++) {
    gdi_write_number(f, t->col[tc].v[i] * f_time, o.precision);
    for (size_t j = 0; j < t->ncols; j++) {
      if ((long)j == tc) continue;
      fputc('\t', f);
      gdi_write_number(f, t->col[j].v[i], o.precision);
    }
    fputc('\n', f);
  }
  return gd_atomic_commit(a, err, err_sz);
}
