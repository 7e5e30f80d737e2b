/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn io: OpenSim .trc marker trajectories (PathFileType 4,
 * as the OpenSim documentation's "Marker (.trc) Files" page describes it;
 * Delp et al. 2007).
 *
 * Layout: line 1 "PathFileType 4 (X/Y/Z) file"; lines 2-3 the keys DataRate,
 * CameraRate, NumFrames, NumMarkers, Units, OrigDataRate, OrigDataStartFrame,
 * OrigNumFrames and their values; line 4 "Frame# Time M1 _ _ M2 _ _ ...";
 * line 5 "_ _ X1 Y1 Z1 X2 ..."; then (after an optional blank line) rows
 * "frame time x y z ...", all tab separated. Empty cells are marker gaps. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "io_internal.h"

/* unit of the Units key */
static gdUnit trc_unit(const char* u) {
  if (!u) return GD_UNIT_NONE;
  if (!strcmp(u, "mm")) return GD_UNIT_MM;
  if (!strcmp(u, "m")) return GD_UNIT_M;
  if (!strcmp(u, "cm")) return GD_UNIT_CM;
  return GD_UNIT_NONE;
}

/* next non-blank line, or an error naming what was expected */
static gdStatus need_line(gdiLines* L, const char* what, int skip_blank, char* err, size_t err_sz) {
  int got = 0;
  for (;;) {
    GD_TRY(gdi_lines_next(L, &got, err, err_sz));
    if (!got)
      return gdi_errf(err, err_sz, L->lineno == 0 ? GD_ERR_NODATA : GD_ERR_FORMAT,
                      "%s:%ld: the file ends before %s", L->name, L->lineno + 1, what);
    gdi_rstrip(L->buf, L->len);
    if (!skip_blank || *gdi_lskip(L->buf)) return GD_OK;
  }
}

static gdStatus read_lines(gdiLines* L, gdTable** out, char* err, size_t err_sz) {
  gdTable* t = NULL;
  gdiFields f = {0}, keys = {0};
  char* keyline = NULL;
  double* row = NULL;
  const char* nm = L->name;
  gdStatus s = gd_table_create(&t);
  if (s != GD_OK) goto nomem;
  if (!(t->source = gdi_strdup(nm))) goto nomem;

  /* line 1: PathFileType */
  if ((s = need_line(L, "the 'PathFileType' line", 0, err, err_sz)) != GD_OK) {
    if (s == GD_ERR_NODATA) gdi_errf(err, err_sz, s, "%s: empty file (expected a .trc header)", nm);
    goto fail;
  }
  if ((s = gdi_split(L->buf, 1, &f)) != GD_OK) goto nomem;
  if (strcmp(f.v[0], "PathFileType")) {
    char q[64];
    gdi_quote_field(q, sizeof q, f.v[0]);
    s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:1: expected 'PathFileType' (a .trc file), got '%s'", nm, q);
    goto fail;
  }
  if (f.n > 1 && (s = gd_table_set_meta(t, "PathFileType", f.v[1])) != GD_OK) goto nomem;
  /* lines 2-3: keys and values */
  if ((s = need_line(L, "the DataRate/CameraRate/... keys (line 2)", 0, err, err_sz)) != GD_OK) goto fail;
  if (!(keyline = gdi_strdup(L->buf))) goto nomem;
  if ((s = gdi_split(keyline, 1, &keys)) != GD_OK) goto nomem;
  if ((s = need_line(L, "the values of the keys (line 3)", 0, err, err_sz)) != GD_OK) goto fail;
  if ((s = gdi_split(L->buf, 1, &f)) != GD_OK) goto nomem;
  for (size_t i = 0; i < keys.n && i < f.n; i++)
    if (*keys.v[i] && (s = gd_table_set_meta(t, keys.v[i], f.v[i])) != GD_OK) goto nomem;
  const char* units = gd_table_meta(t, "Units");
  gdUnit u = trc_unit(units);
  if (u == GD_UNIT_NONE) {
    char q[64];
    gdi_quote_field(q, sizeof q, units ? units : "");
    s = gdi_errf(err, err_sz, units ? GD_ERR_UNITS : GD_ERR_FORMAT,
                 units ? "%s:3: Units '%s' not supported (expected mm, cm or m)" : "%s:3: no 'Units' key%s", nm,
                 units ? q : "");
    goto fail;
  }
  /* line 4: Frame#, Time, marker names every third cell */
  if ((s = need_line(L, "the Frame#/Time/marker names line (line 4)", 0, err, err_sz)) != GD_OK) goto fail;
  long names_line = L->lineno;
  if ((s = gdi_split(L->buf, 1, &f)) != GD_OK) goto nomem;
  if (f.n < 2 || strcmp(f.v[0], "Frame#") || strcmp(f.v[1], "Time")) {
    s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld: expected 'Frame#<TAB>Time<TAB>marker names...'", nm,
                 names_line);
    goto fail;
  }
  if ((s = gd_table_add_column(t, "frame", NULL)) != GD_OK) goto nomem;
  if ((s = gd_table_add_column(t, "time_s", NULL)) != GD_OK) goto nomem;
  size_t nmk = 0;
  for (size_t i = 2; i < f.n; i++) {
    if (!*f.v[i]) continue;
    static const char ax[3] = {'x', 'y', 'z'};
    for (int k = 0; k < 3; k++) {
      size_t n = strlen(f.v[i]);
      char* name = gdi_malloc(n + 16);
      if (!name) goto nomem;
      snprintf(name, n + 16, "%s_%c_%s", f.v[i], ax[k], gd_unit_suffix(u));
      if (gd_table_find(t, name) >= 0) {
        char q[64];
        gdi_quote_field(q, sizeof q, f.v[i]);
        gdi_free(name);
        s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld:%zu: duplicated marker name '%s'", nm, names_line, i + 1, q);
        goto fail;
      }
      s = gd_table_add_column(t, name, NULL);
      gdi_free(name);
      if (s != GD_OK) goto nomem;
    }
    nmk++;
  }
  long declared = -1;
  const char* nmv = gd_table_meta(t, "NumMarkers");
  if (nmv) declared = strtol(nmv, NULL, 10);
  if (declared >= 0 && (size_t)declared != nmk)
    snprintf(t->warning, sizeof t->warning, "%s:%ld: NumMarkers=%ld but the names line has %zu markers", nm,
             names_line, declared, nmk);
  /* line 5: X1 Y1 Z1 ... labels */
  if ((s = need_line(L, "the X1/Y1/Z1 labels line (line 5)", 0, err, err_sz)) != GD_OK) goto fail;
  if ((s = gdi_split(L->buf, 1, &f)) != GD_OK) goto nomem;
  {
    size_t labels = 0;
    for (size_t i = 0; i < f.n; i++) labels += *f.v[i] != '\0';
    double dummy;
    if (f.n && gdi_parse_number(f.v[0], &dummy) == GDI_NUM_OK) {
      s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld: expected the X1<TAB>Y1<TAB>Z1... labels line, got data",
                   nm, L->lineno);
      goto fail;
    }
    if (labels != 3 * nmk) {
      s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld: %zu coordinate labels for %zu markers (expected %zu)", nm,
                   L->lineno, labels, nmk, 3 * nmk);
      goto fail;
    }
  }
  size_t nc = t->ncols;
  if (!(row = gdi_malloc(nc * sizeof *row))) goto nomem;

  /* rows; empty cells are gaps (NaN), trailing empty cells ignored */
  for (;;) {
    int got = 0;
    if ((s = gdi_lines_next(L, &got, err, err_sz)) != GD_OK) goto fail;
    if (!got) break;
    /* only the line end goes: trailing tabs are empty cells (gaps of the last markers) */
    size_t len = L->len;
    while (len && (L->buf[len - 1] == '\n' || L->buf[len - 1] == '\r')) L->buf[--len] = '\0';
    if (!*gdi_lskip(L->buf)) continue;
    if ((s = gdi_split(L->buf, 1, &f)) != GD_OK) goto nomem;
    size_t n = f.n;
    while (n > nc && !*f.v[n - 1]) n--;
    if (n != nc) {
      s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld: row has %zu cells, expected %zu (frame, time, 3 x %zu markers)%s",
                   nm, L->lineno, n, nc, nmk, n < nc ? " (truncated line?)" : "");
      goto fail;
    }
    for (size_t j = 0; j < nc; j++) {
      int r = gdi_parse_number(f.v[j], &row[j]);
      if (r == GDI_NUM_EMPTY && j >= 2) row[j] = NAN;
      else if (r == GDI_NUM_NONFINITE && isnan(row[j]) && j >= 2) row[j] = NAN;
      else if (r != GDI_NUM_OK) {
        char q[64];
        gdi_quote_field(q, sizeof q, f.v[j]);
        s = gdi_errf(err, err_sz, r == GDI_NUM_BAD || r == GDI_NUM_EMPTY ? GD_ERR_FORMAT : GD_ERR_NONFINITE,
                     "%s:%ld:%zu '%s': expected a %snumber, got '%s'", nm, L->lineno, j + 1, t->col[j].name,
                     r == GDI_NUM_BAD || r == GDI_NUM_EMPTY ? "" : "finite ", q);
        goto fail;
      }
    }
    if ((s = gd_table_append_row(t, row, L->lineno)) != GD_OK) goto nomem;
  }
  long nf = -1;
  const char* nfv = gd_table_meta(t, "NumFrames");
  if (nfv) nf = strtol(nfv, NULL, 10);
  if (nf >= 0 && (size_t)nf != t->nrows && !t->warning[0])
    snprintf(t->warning, sizeof t->warning, "%s: NumFrames=%ld but the file has %zu rows", nm, nf, t->nrows);
  gdi_fields_free(&f);
  gdi_fields_free(&keys);
  gdi_free(keyline);
  gdi_free(row);
  *out = t;
  return GD_OK;

nomem:
  s = gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s:%ld: out of memory", nm, L->lineno);
fail:
  gdi_fields_free(&f);
  gdi_fields_free(&keys);
  gdi_free(keyline);
  gdi_free(row);
  gd_table_free(t);
  return s;
}

gdStatus gd_trc_read(const char* path, gdTable** out, char* err, size_t err_sz) {
  return gdi_lines_parse_file(read_lines, path, out, err, err_sz);
}

gdStatus gd_trc_read_mem(const char* data, size_t size, const char* name, gdTable** out, char* err,
                         size_t err_sz) {
  return gdi_lines_parse_mem(read_lines, data, size, name, out, err, err_sz);
}

/* ---- writer */

static int cmp_double(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

gdStatus gd_trc_write(const gdTable* t, const char* path, const gdWriteOptions* opts, char* err, size_t err_sz) {
  if (!t) return gdi_errf(err, err_sz, GD_ERR_ARG, "no table");
  gdWriteOptions o = opts ? *opts : gd_write_default_options;
  const char* p = path ? path : "";
  static const char* const time_names[] = {"time_s", "time", NULL};
  long tc = gd_table_find_any(t, time_names);
  if (tc < 0) return gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: no time column ('time_s' or 'time') for a .trc file", p);
  long fc = gd_table_find(t, "frame");
  /* marker triples M_x_u, M_y_u, M_z_u; every other column is an error */
  size_t* mx = gdi_malloc(3 * (t->ncols + 1) * sizeof *mx); /* x, y, z column per marker */
  if (!mx) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", p);
  size_t nmk = 0, used = 1 + (fc >= 0);
  gdUnit u = GD_UNIT_NONE;
  gdStatus s = GD_OK;
  for (size_t j = 0; j < t->ncols && s == GD_OK; j++) {
    const char* n = t->col[j].name;
    size_t stem;
    gdUnit cu = gd_unit_from_name(n, &stem);
    if ((long)j == tc || (long)j == fc) continue;
    if ((cu != GD_UNIT_MM && cu != GD_UNIT_M && cu != GD_UNIT_CM) || stem < 3 || n[stem - 2] != '_' ||
        (n[stem - 1] != 'x' && n[stem - 1] != 'y' && n[stem - 1] != 'z')) {
      s = gdi_errf(err, err_sz, GD_ERR_FORMAT,
                   "%s: column '%s' is not a marker coordinate (expected M_x_mm, M_y_mm, M_z_mm or _m)", p, n);
      break;
    }
    if (u == GD_UNIT_NONE) u = cu;
    else if (cu != u) {
      s = gdi_errf(err, err_sz, GD_ERR_UNITS, "%s: column '%s' is in %s, others in %s (one unit per .trc file)", p, n,
                   gd_unit_suffix(cu), gd_unit_suffix(u));
      break;
    }
  }
  /* the y and z partners of each x column */
  for (size_t j = 0; j < t->ncols && s == GD_OK; j++) {
    const char* n = t->col[j].name;
    size_t stem;
    gd_unit_from_name(n, &stem);
    if ((long)j == tc || (long)j == fc || n[stem - 1] != 'x') continue;
    char* buf = gdi_malloc(strlen(n) + 1);
    if (!buf) {
      s = gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", p);
      break;
    }
    strcpy(buf, n);
    buf[stem - 1] = 'y';
    long yc = gd_table_find(t, buf);
    buf[stem - 1] = 'z';
    long zc = gd_table_find(t, buf);
    gdi_free(buf);
    if (yc < 0 || zc < 0) {
      s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: marker column '%s' has no %s partner", p, n, yc < 0 ? "y" : "z");
      break;
    }
    mx[3 * nmk] = j;
    mx[3 * nmk + 1] = (size_t)yc;
    mx[3 * nmk + 2] = (size_t)zc;
    nmk++;
    used += 3;
  }
  if (s == GD_OK && used != t->ncols)
    s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: marker columns do not form x/y/z triples", p);
  if (s == GD_OK && nmk == 0) s = gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: no marker columns (M_x_mm, M_y_mm, M_z_mm)", p);
  if (s != GD_OK) {
    gdi_free(mx);
    return s;
  }
  /* time in seconds; data rate from the metadata or the median time step */
  double ft = 1.0;
  gd_unit_factor(t->col[tc].unit == GD_UNIT_NONE ? GD_UNIT_S : t->col[tc].unit, GD_UNIT_S, &ft);
  const double* tv = t->col[tc].v;
  double rate = 0;
  const char* mr = gd_table_meta(t, "DataRate");
  if (mr) rate = strtod(mr, NULL);
  if (!(rate > 0) && t->nrows > 1) {
    double* d = gdi_malloc((t->nrows - 1) * sizeof *d);
    if (!d) {
      gdi_free(mx);
      return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", p);
    }
    for (size_t i = 1; i < t->nrows; i++) d[i - 1] = (tv[i] - tv[i - 1]) * ft;
    qsort(d, t->nrows - 1, sizeof *d, cmp_double);
    double med = d[(t->nrows - 1) / 2];
    gdi_free(d);
    if (med > 0) rate = 1.0 / med;
  }
  if (!(rate > 0) || !isfinite(rate)) {
    gdi_free(mx);
    return gdi_errf(err, err_sz, GD_ERR_NODATA,
                    "%s: cannot tell the data rate (%zu sample%s, no DataRate metadata); a .trc file needs it", p,
                    t->nrows, t->nrows == 1 ? "" : "s");
  }
  double first_frame = (fc >= 0 && t->nrows) ? t->col[fc].v[0] : 1;
  const char* cam = gd_table_meta(t, "CameraRate");
  double camera = cam ? strtod(cam, NULL) : rate;
  if (!(camera > 0)) camera = rate;

  gdAtomicFile* a = NULL;
  s = gd_atomic_open(&a, path, err, err_sz);
  if (s != GD_OK) {
    gdi_free(mx);
    return s;
  }
  FILE* f = gd_atomic_stream(a);
  const char* base = o.name;
  if (!base) {
    base = strrchr(p, '/');
    base = base ? base + 1 : p;
  }
  fprintf(f, "PathFileType\t4\t(X/Y/Z)\t%s\n", base);
  fprintf(f, "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n");
  fprintf(f, "%.10g\t%.10g\t%zu\t%zu\t%s\t%.10g\t", rate, camera, t->nrows, nmk, gd_unit_suffix(u), rate);
  gdi_write_number(f, first_frame, 0);
  fprintf(f, "\t%zu\n", t->nrows);
  fputs("Frame#\tTime", f);
  for (size_t k = 0; k < nmk; k++) {
    size_t stem;
    const char* n = t->col[mx[3 * k]].name;
    gd_unit_from_name(n, &stem);
    fprintf(f, "\t%.*s\t\t", (int)(stem - 2), n);
  }
  fputs("\n\t", f);
  for (size_t k = 0; k < nmk; k++) fprintf(f, "\tX%zu\tY%zu\tZ%zu", k + 1, k + 1, k + 1);
  fputs("\n\n", f);
  /* rows; gaps (NaN) as empty cells */
  for (size_t i = 0; i < t->nrows; i++) {
    gdi_write_number(f, fc >= 0 ? t->col[fc].v[i] : (double)(i + 1), 0);
    fputc('\t', f);
    gdi_write_number(f, tv[i] * ft, o.precision);
    for (size_t k = 0; k < 3 * nmk; k++) {
      double v = t->col[mx[k]].v[i];
      fputc('\t', f);
      if (!isnan(v)) gdi_write_number(f, v, o.precision);
    }
    fputc('\n', f);
  }
  gdi_free(mx);
  return gd_atomic_commit(a, err, err_sz);
}
