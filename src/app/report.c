/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: HTML report of a results directory (report layer).
 *
 * Reads the files `gaitdyn analyze` writes (docs/results.md), draws the
 * figures with gd_plot_write() into DIR/figures, and writes one HTML page
 * with the figures embedded as base64 PNG (self-contained: no external file,
 * script or font) plus the summary and per-stride tables. CSV files are read
 * as text through libcsv because the tables mix numbers and labels (side,
 * event); summary.json is read with cJSON. gd_report() writes the same
 * content as an A4 PDF instead when the output ends in .pdf (report_pdf.c). */
#include <cjson/cJSON.h>
#include <csv.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "gaitdyn/io/io.h"
#include "gaitdyn/app/normative.h"
#include "gaitdyn/app/plot.h"
#include "gaitdyn/app/report.h"
#include "core/internal.h"
#include "io/io_internal.h"
#include "report_pdf.h"

const gdReportOptions gd_report_default_options = {.title = NULL, .figure_ext = "png", .max_table_rows = 200};

/* ------------------------------------------------------------ text tables */

/* a CSV file as text cells; row 0 is the header */
typedef struct textTable {
  size_t nrows, ncols, cap; /* rows including the header */
  char** cell;              /* nrows * ncols strings */
  size_t row_fill;          /* fields of the row being read */
  int bad;                  /* ragged or out of memory */
} textTable;

static void text_free(textTable* t) {
  if (!t->cell) return;
  /* complete rows, then the fields of a row cut short */
  size_t n = t->nrows ? t->nrows * t->ncols + t->row_fill : t->ncols;
  for (size_t i = 0; i < n; i++) gdi_free(t->cell[i]);
  gdi_free(t->cell);
  memset(t, 0, sizeof *t);
}

/* libcsv field callback: append a field to the current row */
static void on_field(void* s, size_t len, void* data) {
  textTable* t = data;
  if (t->bad) return;
  if (t->nrows == 0) {
    /* header: grow the column count */
    if (t->ncols + 1 > t->cap) {
      size_t cap = t->cap ? 2 * t->cap : 16;
      char** c = gdi_realloc(t->cell, cap * sizeof *c);
      if (!c) { t->bad = 1; return; }
      t->cell = c;
      t->cap = cap;
    }
  } else {
    if (t->row_fill >= t->ncols) { t->bad = 1; return; }
    size_t need = (t->nrows + 1) * t->ncols;
    if (need > t->cap) {
      size_t cap = t->cap * 2 > need ? t->cap * 2 : need;
      char** c = gdi_realloc(t->cell, cap * sizeof *c);
      if (!c) { t->bad = 1; return; }
      t->cell = c;
      t->cap = cap;
    }
  }
  char* v = gdi_malloc(len + 1);
  if (!v) { t->bad = 1; return; }
  memcpy(v, s, len);
  v[len] = 0;
  size_t idx = t->nrows == 0 ? t->ncols++ : t->nrows * t->ncols + t->row_fill;
  t->cell[idx] = v;
  t->row_fill++;
}

/* libcsv row callback: close the current row */
static void on_row(int c, void* data) {
  (void)c;
  textTable* t = data;
  if (t->bad) return;
  if (t->nrows > 0 && t->row_fill != t->ncols) {
    /* a ragged row: free what it holds and flag */
    for (size_t k = 0; k < t->row_fill; k++) gdi_free(t->cell[t->nrows * t->ncols + k]);
    t->row_fill = 0;
    t->bad = 1;
    return;
  }
  if (t->ncols == 0) return;
  t->nrows++;
  t->row_fill = 0;
}

/* read path into t, skipping '#' comment lines; 0 when absent, 1 when read,
 * -1 when malformed (message in err) */
static int text_read(const char* path, textTable* t, char* err, size_t err_sz) {
  memset(t, 0, sizeof *t);
  FILE* f = fopen(path, "rb");
  if (!f) return 0;
  struct csv_parser p;
  if (csv_init(&p, CSV_APPEND_NULL) != 0) {
    fclose(f);
    gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: cannot start the CSV parser", path);
    return -1;
  }
  char line[65536];
  long ln = 0;
  while (fgets(line, sizeof line, f)) {
    ln++;
    if (line[0] == '#') continue;
    if (csv_parse(&p, line, strlen(line), on_field, on_row, t) != strlen(line) || t->bad) {
      gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld: malformed CSV row (expected %zu fields)", path, ln, t->ncols);
      csv_free(&p);
      fclose(f);
      text_free(t);
      return -1;
    }
  }
  csv_fini(&p, on_field, on_row, t);
  csv_free(&p);
  fclose(f);
  if (t->bad || t->nrows == 0) {
    gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: malformed or empty CSV", path);
    text_free(t);
    return -1;
  }
  return 1;
}

static const char* cell(const textTable* t, size_t r, size_t c) { return t->cell[r * t->ncols + c]; }

static long text_col(const textTable* t, const char* name) {
  for (size_t c = 0; c < t->ncols; c++)
    if (!strcmp(cell(t, 0, c), name)) return (long)c;
  return -1;
}

/* numeric column c of rows 1.. into a new array (NaN where not a number) */
static double* text_numbers(const textTable* t, size_t c) {
  double* v = gdi_malloc((t->nrows ? t->nrows : 1) * sizeof *v);
  if (!v) return NULL;
  for (size_t r = 1; r < t->nrows; r++) {
    char* end;
    const char* s = cell(t, r, c);
    double x = strtod(s, &end);
    v[r - 1] = end != s && *end == 0 ? x : NAN;
  }
  return v;
}

/* --------------------------------------------------------------- output */

/* write s with HTML special characters escaped */
static void html_text(FILE* f, const char* s) {
  for (; *s; s++) {
    switch (*s) {
      case '<': fputs("&lt;", f); break;
      case '>': fputs("&gt;", f); break;
      case '&': fputs("&amp;", f); break;
      case '"': fputs("&quot;", f); break;
      default: fputc(*s, f);
    }
  }
}

/* base64 of a file's bytes (RFC 4648), written to f; 0 on failure */
static int base64_file(FILE* f, const char* path) {
  static const char b64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  FILE* in = fopen(path, "rb");
  if (!in) return 0;
  unsigned char b[3];
  size_t n;
  while ((n = fread(b, 1, 3, in)) > 0) {
    unsigned v = (unsigned)b[0] << 16 | (n > 1 ? (unsigned)b[1] << 8 : 0) | (n > 2 ? b[2] : 0);
    fputc(b64[v >> 18 & 63], f);
    fputc(b64[v >> 12 & 63], f);
    fputc(n > 1 ? b64[v >> 6 & 63] : '=', f);
    fputc(n > 2 ? b64[v & 63] : '=', f);
  }
  fclose(in);
  return 1;
}

/* readable unit text for an axis label */
static const char* unit_text(gdUnit u) {
  switch (u) {
    case GD_UNIT_DEG: return "deg";
    case GD_UNIT_RAD: return "rad";
    case GD_UNIT_RAD_S: return "rad/s";
    case GD_UNIT_DPS: return "deg/s";
    case GD_UNIT_NM: return "N·m";
    case GD_UNIT_NM_KG: return "N·m/kg";
    case GD_UNIT_W: return "W";
    case GD_UNIT_W_KG: return "W/kg";
    case GD_UNIT_J: return "J";
    case GD_UNIT_PCT: return "%";
    case GD_UNIT_M: return "m";
    case GD_UNIT_M_S: return "m/s";
    case GD_UNIT_S: return "s";
    default: return "";
  }
}

/* a figure made for the page */
typedef struct figure {
  char file[4096];    /* path of the separate figure file */
  char png[4096];     /* path of the PNG embedded in the page */
  char caption[2048];
} figure;

#define MAX_FIGURES 24

typedef struct report {
  const char* dir;
  const gdReportOptions* opt;
  figure fig[MAX_FIGURES];
  int nfig;
  const cJSON* sum;   /* summary.json (may be NULL) */
  gdNormative* norm;  /* normative data (may be NULL) */
  const char* cls;    /* its speed class */
  double to_pct[2];   /* mean toe-off per side, % of the cycle (NaN = unknown) */
  gdiPdf* pdf;        /* the PDF being written (NULL: the HTML page) */
  char* err;
  size_t err_sz;
} report;

/* the figure (curves p with extras xt, or the bar chart b when p is NULL)
 * as dir/figures/<name>.<ext>; for the HTML page also as PNG when ext is not
 * png, for the PDF drawn onto its page */
static gdStatus figure_file(const gdPlot* p, const gdPlotExtra* xt, const gdPlotBars* b, const char* path, char* err,
                            size_t err_sz) {
  return p ? gd_plot_write_ex(p, xt, path, err, err_sz) : gd_plot_bars(b, path, err, err_sz);
}

static gdStatus add_figure(report* r, const gdPlot* p, const gdPlotExtra* xt, const gdPlotBars* b, const char* name,
                           const char* caption) {
  if (r->nfig >= MAX_FIGURES) return GD_OK;
  figure* fg = &r->fig[r->nfig];
  snprintf(fg->file, sizeof fg->file, "%s/figures/%s.%s", r->dir, name, r->opt->figure_ext);
  snprintf(fg->png, sizeof fg->png, "%s/figures/%s.png", r->dir, name);
  snprintf(fg->caption, sizeof fg->caption, "%s", caption);
  GD_TRY(figure_file(p, xt, b, fg->file, r->err, r->err_sz));
  if (r->pdf) GD_TRY(gdi_pdf_figure(r->pdf, r->nfig ? NULL : "Figures", p, xt, b, caption, r->err, r->err_sz));
  else if (strcmp(r->opt->figure_ext, "png") != 0) GD_TRY(figure_file(p, xt, b, fg->png, r->err, r->err_sz));
  r->nfig++;
  return GD_OK;
}

static const cJSON* json_at(const cJSON* j, const char* path);

/* "left 2 strides, right 1" from the summary (kinetic: the clean strides) */
static void stride_counts(const report* r, int kinetic, char* out, size_t sz) {
  static const char* const side[2] = {"left", "right"};
  size_t k = 0;
  out[0] = 0;
  for (int i = 0; i < 2; i++) {
    char path[64];
    snprintf(path, sizeof path, kinetic ? "legs.%s.kinetics.clean_strides" : "legs.%s.strides_in_cycle", side[i]);
    const cJSON* v = r->sum ? json_at(r->sum, path) : NULL;
    if (!cJSON_IsNumber(v) || k >= sz) continue;
    int n = snprintf(out + k, sz - k, "%s%s %d stride%s", k ? ", " : "", side[i], v->valueint, v->valueint == 1 ? "" : "s");
    if (n > 0) k += (size_t)n;
  }
  if (!out[0]) snprintf(out, sz, "stride count not in the summary");
}

/* mean stance % per side from strides.csv, NaN where none */
static void toe_off_pct(report* r, const textTable* t, int have) {
  r->to_pct[0] = r->to_pct[1] = NAN;
  long sc = have > 0 ? text_col(t, "side") : -1, pc = have > 0 ? text_col(t, "stance_pct") : -1;
  if (sc < 0 || pc < 0) return;
  static const char* const side[2] = {"left", "right"};
  for (int k = 0; k < 2; k++) {
    double sum = 0;
    int n = 0;
    for (size_t i = 1; i < t->nrows; i++) {
      double v = strtod(cell(t, i, (size_t)pc), NULL);
      if (!strcmp(cell(t, i, (size_t)sc), side[k]) && isfinite(v)) sum += v, n++;
    }
    if (n) r->to_pct[k] = sum / n;
  }
}

/* the normative data named in the summary, else the default file; none
 * (no band) when neither can be read */
static void load_normative(report* r) {
  const cJSON* f = r->sum ? json_at(r->sum, "normative.file") : NULL;
  const cJSON* c = r->sum ? json_at(r->sum, "normative.speed_class") : NULL;
  const char* path = cJSON_IsString(f) ? f->valuestring : gd_normative_default_path();
  char err[256];
  if (!path || gd_normative_read(path, &r->norm, err, sizeof err) != GD_OK) {
    r->norm = NULL;
    return;
  }
  r->cls = cJSON_IsString(c) ? c->valuestring : gd_normative_class(r->norm, NAN);
}

/* the speed class as the captions name it, with the trial's dimensionless
 * speed that chose it (summary.json normative); full: also v and L */
static void speed_note(const report* r, int full, char* out, size_t sz) {
  const cJSON* vh = r->sum ? json_at(r->sum, "normative.dimensionless_speed") : NULL;
  const cJSON* v = r->sum ? json_at(r->sum, "normative.walking_speed_m_s") : NULL;
  const cJSON* leg = r->sum ? json_at(r->sum, "normative.leg_length_m") : NULL;
  const char* cls = r->cls ? r->cls : "?";
  if (!cJSON_IsNumber(vh))
    snprintf(out, sz, "speed class %s: the trial's walking speed is not known, so the default class", cls);
  else if (full && cJSON_IsNumber(v) && cJSON_IsNumber(leg))
    snprintf(out, sz, "speed class %s, the nearest to the trial's dimensionless speed v/√(g·L) = %.3f (v = %.3f m/s, "
             "L = %.3f m hip to ankle)", cls, vh->valuedouble, v->valuedouble, leg->valuedouble);
  else snprintf(out, sz, "speed class %s, trial v/√(g·L) = %.3f", cls, vh->valuedouble);
}

/* the movement analysis profile: GVS per joint and the GPS, per side */
static gdStatus map_figure(report* r) {
  const cJSON* gvs = r->sum ? json_at(r->sum, "gait_variable_scores_deg") : NULL;
  const cJSON* gps = r->sum ? json_at(r->sum, "gait_profile_score_deg") : NULL;
  if (!gvs) return GD_OK;
  static const char* const cat[4] = {"hip flexion", "knee flexion", "ankle plantarflexion", "GPS (sagittal)"};
  static const char* const key[3] = {"hip", "knee", "ankle"};
  static const char* const side[2] = {"left", "right"};
  static const int col[2] = {0, 1};
  double v[8];
  for (int g = 0; g < 2; g++) {
    const cJSON* o = cJSON_GetObjectItemCaseSensitive(gvs, side[g]);
    for (int c = 0; c < 3; c++) {
      const cJSON* x = cJSON_GetObjectItemCaseSensitive(o, key[c]);
      v[g * 4 + c] = cJSON_IsNumber(x) ? x->valuedouble : NAN;
    }
    const cJSON* x = cJSON_GetObjectItemCaseSensitive(gps, side[g]);
    v[g * 4 + 3] = cJSON_IsNumber(x) ? x->valuedouble : NAN;
  }
  gdPlotBars b = {"Movement analysis profile", "GVS, GPS (deg)", cat, 4, side, col, 2, v,
                  NAN, NULL, 0, 0};
  char caption[1024], speed[320];
  speed_note(r, 0, speed, sizeof speed);
  snprintf(caption, sizeof caption,
           "Movement analysis profile (Baker et al. 2009): Gait Variable Score of each sagittal joint angle = RMS "
           "difference of the side's mean curve from the normative mean over 0, 2, ..., 100 %% of the cycle (%s, %s); "
           "GPS = RMS of the GVS shown.", r->norm ? gd_normative_source(r->norm) : "normative data", speed);
  return add_figure(r, NULL, NULL, &b, "map", caption);
}

/* cycle.csv: one figure per quantity, mean ± SD per side against % of cycle */
static gdStatus cycle_figures(report* r, const textTable* t) {
  long xc = text_col(t, "gait_cycle_pct");
  if (xc < 0) return gdi_errf(r->err, r->err_sz, GD_ERR_FORMAT, "%s/cycle.csv: no gait_cycle_pct column", r->dir);
  gdStatus st = GD_OK;
  double* x = text_numbers(t, (size_t)xc);
  if (!x) return GD_ERR_NOMEM;
  int* done = gdi_calloc(t->ncols, sizeof *done);
  if (!done) { gdi_free(x); return GD_ERR_NOMEM; }
  for (size_t c = 0; c < t->ncols && st == GD_OK; c++) {
    const char* name = cell(t, 0, c);
    const char* mean = strstr(name, "_mean");
    if (done[c] || !mean) continue;
    /* quantity stem without the side prefix, and the unit */
    const char* stem = name;
    if (!strncmp(stem, "left_", 5)) stem += 5;
    else if (!strncmp(stem, "right_", 6)) stem += 6;
    size_t stem_len = (size_t)(mean - stem);
    gdUnit u = gd_unit_from_name(name, NULL);
    gdPlotSeries s[4];
    double* buf[8] = {0};
    int ns = 0, nb = 0;
    const char* sides[3] = {"left_", "right_", ""};
    const char* labels[3] = {"left", "right", "mean"};
    for (int k = 0; k < 3; k++) {
      char mname[256], sname[256];
      snprintf(mname, sizeof mname, "%s%.*s_mean%s", sides[k], (int)stem_len, stem, mean + 5);
      snprintf(sname, sizeof sname, "%s%.*s_sd%s", sides[k], (int)stem_len, stem, mean + 5);
      long mc = text_col(t, mname), sc = text_col(t, sname);
      if (mc < 0) continue;
      done[mc] = 1;
      if (sc >= 0) done[sc] = 1;
      double* m = text_numbers(t, (size_t)mc);
      double* sd = sc >= 0 ? text_numbers(t, (size_t)sc) : NULL;
      buf[nb++] = m;
      buf[nb++] = sd;
      if (!m || (sc >= 0 && !sd)) { st = GD_ERR_NOMEM; break; }
      s[ns] = (gdPlotSeries){x, m, sd, t->nrows - 1, labels[k], k == 0 ? GD_LINE_DASHED : GD_LINE_SOLID, k};
      ns++;
    }
    if (st == GD_OK && ns > 0) {
      char title[256], ylabel[300], fname[256], caption[2048];
      snprintf(title, sizeof title, "%.*s", (int)stem_len, stem);
      for (char* q = title; *q; q++) if (*q == '_') *q = ' ';
      snprintf(ylabel, sizeof ylabel, "%s (%s)", title, unit_text(u));
      /* sentence case for the title: "Knee torque" */
      if (title[0] >= 'a' && title[0] <= 'z') title[0] = (char)(title[0] - 'a' + 'A');
      snprintf(fname, sizeof fname, "cycle_%.*s", (int)stem_len, stem);
      int kinetic = strstr(title, "moment") || (strstr(title, "power") && u == GD_UNIT_W_KG);
      char stemz[128], band_note[512] = "", ref_label[128], speed[320];
      snprintf(stemz, sizeof stemz, "%.*s", (int)stem_len, stem);
      double nm[GD_NORM_POINTS], nsd[GD_NORM_POINTS], nx[GD_NORM_POINTS], lo[GD_NORM_POINTS], hi[GD_NORM_POINTS];
      gdPlotExtra xt = {0};
      if (r->norm && gd_normative_band(r->norm, r->cls, stemz, mean[5] == '_' ? mean + 6 : mean + 5, nm, nsd)) {
        for (int i = 0; i < GD_NORM_POINTS; i++) nx[i] = 2.0 * i, lo[i] = nm[i] - nsd[i], hi[i] = nm[i] + nsd[i];
        xt.ref_x = nx, xt.ref_lo = lo, xt.ref_hi = hi, xt.ref_n = GD_NORM_POINTS;
        snprintf(ref_label, sizeof ref_label, "%s %s, mean ±1 SD", gd_normative_source(r->norm), r->cls);
        xt.ref_label = ref_label;
        speed_note(r, 0, speed, sizeof speed);
        snprintf(band_note, sizeof band_note, " Grey: normative mean ± 1 SD (%s, %s; typically developing children).",
                 gd_normative_source(r->norm), speed);
      }
      static const int mcol[2] = {0, 1};
      static const gdLineStyle msty[2] = {GD_LINE_DASHED, GD_LINE_SOLID};
      static const char* const mlab[2] = {"left toe-off", "right toe-off"};
      xt.mark_x = r->to_pct, xt.mark_color = mcol, xt.mark_style = msty, xt.mark_label = mlab, xt.nmarks = 2;
      char counts[120];
      stride_counts(r, kinetic, counts, sizeof counts);
      snprintf(caption, sizeof caption, "%s over the gait cycle (heel strike to heel strike, 101 points): mean ± SD across %s (%s; left dashed, right solid; vertical lines: mean toe-off).%s%s",
               title, kinetic ? "the clean force-plate strides" : "strides", counts, band_note,
               kinetic ? " Three-segment model (foot, shank, thigh) and measured ground reaction force; net internal "
                         "moment, positive as named; power = moment × joint angular velocity."
                       : "");
      gdPlot p = {title, "% gait cycle", ylabel, s, ns, 0, 100, NAN, NAN, NULL, 0, NULL, 0, 0};
      st = add_figure(r, &p, &xt, NULL, fname, caption);
    }
    for (int k = 0; k < nb; k++) gdi_free(buf[k]);
  }
  gdi_free(done);
  gdi_free(x);
  return st;
}

/* events.csv: a time line, one row of marks per side and event type */
static gdStatus event_figure(report* r, const textTable* t) {
  long tc = text_col(t, "time_s"), sc = text_col(t, "side"), ec = text_col(t, "event");
  if (tc < 0 || sc < 0 || ec < 0)
    return gdi_errf(r->err, r->err_sz, GD_ERR_FORMAT, "%s/events.csv: expected columns time_s, side, event", r->dir);
  size_t n = t->nrows - 1;
  if (n == 0) return GD_OK;
  double* tv = text_numbers(t, (size_t)tc);
  double* xs = gdi_malloc(6 * n * sizeof *xs);
  double* ys = gdi_malloc(6 * n * sizeof *ys);
  gdStatus st = GD_OK;
  if (!tv || !xs || !ys) st = GD_ERR_NOMEM;
  gdPlotSeries s[6];
  int ns = 0;
  const char* side[2] = {"left", "right"};
  const char* ev[3] = {"HS", "TO", "MS"};
  const char* evname[3] = {"heel strike", "toe-off", "mid-swing"};
  char labels[6][64];
  for (int a = 0; a < 2 && st == GD_OK; a++)
    for (int b = 0; b < 3; b++) {
      double* x = xs + (size_t)(a * 3 + b) * n;
      double* y = ys + (size_t)(a * 3 + b) * n;
      size_t m = 0;
      for (size_t i = 0; i < n; i++)
        if (!strcmp(cell(t, i + 1, (size_t)sc), side[a]) && !strcmp(cell(t, i + 1, (size_t)ec), ev[b])) {
          x[m] = tv[i];
          y[m] = (a ? 2.0 : 1.0) + 0.2 * (b - 1);
          m++;
        }
      if (!m) continue;
      snprintf(labels[ns], sizeof labels[ns], "%s %s", side[a], evname[b]);
      s[ns] = (gdPlotSeries){x, y, NULL, m, labels[ns], GD_LINE_POINTS, b};
      ns++;
    }
  if (st == GD_OK && ns > 0) {
    gdPlot p = {"Gait events", "time (s)", "left (1) / right (2)", s, ns, NAN, NAN, 0.4, 2.9, NULL, 0, NULL, 1000, 380};
    st = add_figure(r, &p, NULL, NULL, "events", "Detected gait events on a time line (heel strike, toe-off, mid-swing per side).");
  }
  gdi_free(tv);
  gdi_free(xs);
  gdi_free(ys);
  return st;
}

/* the normative stance of the class, % of the cycle (mean, SD): the
 * "Ipsilateral Foot Off" row of the cycle events file beside the normative
 * curves (<name>_cycle_events.csv: data/normative/schwartz2008_cycle_events.csv);
 * 0 when there is none */
static int normative_stance(const report* r, double* mean, double* sd) {
  if (!r->norm || !r->cls) return 0;
  char path[4096], err[256];
  const char* np = gd_normative_path(r->norm);
  size_t n = strlen(np);
  if (n < 4 || strcmp(np + n - 4, ".csv")) return 0;
  snprintf(path, sizeof path, "%.*s_cycle_events.csv", (int)(n - 4), np);
  textTable t;
  if (text_read(path, &t, err, sizeof err) <= 0) return 0;
  long cc = text_col(&t, "speed_class"), ec = text_col(&t, "event"), mc = text_col(&t, "mean_pct_cycle"),
       sc = text_col(&t, "sd_pct_cycle");
  int found = 0;
  for (size_t i = 1; cc >= 0 && ec >= 0 && mc >= 0 && sc >= 0 && i < t.nrows && !found; i++) {
    if (strcmp(cell(&t, i, (size_t)cc), r->cls) || strcmp(cell(&t, i, (size_t)ec), "Ipsilateral Foot Off")) continue;
    char *e1, *e2;
    *mean = strtod(cell(&t, i, (size_t)mc), &e1);
    *sd = strtod(cell(&t, i, (size_t)sc), &e2);
    found = !*e1 && !*e2 && isfinite(*mean) && isfinite(*sd);
  }
  text_free(&t);
  return found;
}

/* what a per-stride figure shows: strides.csv's column, the figure's words */
typedef struct strideQuantity {
  const char* col, *name, *title, *ylabel, *what, *unit;
} strideQuantity;

static const strideQuantity stride_quantities[3] = {
    {"stride_time_s", "stride time", "Stride time per stride", "stride time (s)",
     "heel strike to the next heel strike of the same foot", "s"},
    {"stride_length_m", "stride length", "Stride length per stride", "stride length (m)",
     "the foot's forward travel from heel strike to the next heel strike", "m"},
    {"stance_pct", "stance", "Stance per stride", "stance (% of the stride)",
     "heel strike to toe-off, in % of the stride time", "%"},
};

/* the caption of a per-stride figure: what it shows, the strides per side,
 * the summary's means, the normative band or why there is none */
static void stride_caption(const report* r, const strideQuantity* q, const int count[2], int nturn, int band, double nm,
                           double nsd, char* out, size_t sz) {
  static const char* const side[2] = {"left", "right"};
  char means[256] = "", extra[512] = "", speed[320], path[96];
  size_t k = 0;
  for (int i = 0; i < 2 && k < sizeof means; i++) {
    snprintf(path, sizeof path, "parameters.%s.%s", q->col, side[i]);
    const cJSON* m = r->sum ? json_at(r->sum, path) : NULL;
    const cJSON* mv = cJSON_GetObjectItemCaseSensitive(m, "mean");
    const cJSON* nv = cJSON_GetObjectItemCaseSensitive(m, "n");
    if (!cJSON_IsNumber(mv) || !cJSON_IsNumber(nv)) continue;
    int w = snprintf(means + k, sizeof means - k, "%s %s %.4g %s (%d strides)", k ? "," : " Mean of the strides that are neither "
                     "turns nor terminal (summary.json):", side[i], mv->valuedouble, q->unit, nv->valueint);
    if (w > 0) k += (size_t)w;
  }
  if (k && k < sizeof means) snprintf(means + k, sizeof means - k, ".");
  const cJSON* note = r->sum ? json_at(r->sum, "stride_length_note") : NULL;
  if (!strcmp(q->unit, "m") && cJSON_IsString(note)) snprintf(extra, sizeof extra, " Stride length from %s.", note->valuestring);
  speed_note(r, 0, speed, sizeof speed);
  char norm[768];
  if (band)
    snprintf(norm, sizeof norm, " Grey: normative stance, mean ± 1 SD, %.3g ± %.3g %% (%s ipsilateral foot off, %s; typically "
             "developing children).", nm, nsd, gd_normative_source(r->norm), speed);
  else snprintf(norm, sizeof norm, " No normative band: the normative data (%s) give none for %s.",
                r->norm ? gd_normative_source(r->norm) : "none read", q->name);
  char turns[96] = "";
  if (nturn) snprintf(turns, sizeof turns, "; %d turn stride%s of strides.csv left out", nturn, nturn > 1 ? "s" : "");
  snprintf(out, sz, "%s (%s, %s) of each stride against the time of its heel strike (s from the start of the recording): "
           "left dashed, right solid, a point per stride (left %d, right %d strides%s).%s%s%s",
           q->title, q->what, q->unit, count[0], count[1], turns, means, extra, norm);
}

/* strides.csv of a trial without gait-cycle curves (foot IMUs, gyroscopes):
 * stride time, stride length and stance of each straight stride over the
 * walk (turn strides, strides.csv's turn 1, left out), per side, stance
 * against the class's normative stance */
static gdStatus stride_figures(report* r, const textTable* t) {
  long sc = text_col(t, "side"), xc = text_col(t, "hs_s"), tc = text_col(t, "turn");
  if (sc < 0 || xc < 0 || t->nrows < 2) return GD_OK;
  size_t n = t->nrows - 1;
  double* x = text_numbers(t, (size_t)xc);
  double* xy = gdi_malloc(4 * n * sizeof *xy); /* x and y of the left strides, then of the right */
  gdStatus st = x && xy ? GD_OK : GD_ERR_NOMEM;
  for (int f = 0; f < 3 && st == GD_OK; f++) {
    const strideQuantity* q = &stride_quantities[f];
    long c = text_col(t, q->col);
    double* y = c >= 0 ? text_numbers(t, (size_t)c) : NULL;
    if (c >= 0 && !y) st = GD_ERR_NOMEM;
    if (!y) continue;
    int count[2] = {0, 0}, finite = 0, nturn = 0;
    gdPlotSeries s[4];
    int ns = 0;
    for (int k = 0; k < 2; k++) {
      double *sx = xy + 2 * (size_t)k * n, *sy = sx + n;
      for (size_t i = 0; i < n; i++)
        if (!strcmp(cell(t, i + 1, (size_t)sc), k ? "right" : "left")) {
          if (tc >= 0 && !strcmp(cell(t, i + 1, (size_t)tc), "1")) {
            nturn++;
            continue;
          }
          sx[count[k]] = x[i], sy[count[k]] = y[i];
          finite += isfinite(x[i]) && isfinite(y[i]);
          count[k]++;
        }
      if (!count[k]) continue;
      s[ns++] = (gdPlotSeries){sx, sy, NULL, (size_t)count[k], k ? "right" : "left", k ? GD_LINE_SOLID : GD_LINE_DASHED, k};
      s[ns++] = (gdPlotSeries){sx, sy, NULL, (size_t)count[k], NULL, GD_LINE_POINTS, k};
    }
    double nm = NAN, nsd = NAN, bx[2] = {INFINITY, -INFINITY}, lo[2], hi[2];
    int band = !strcmp(q->unit, "%") && normative_stance(r, &nm, &nsd);
    gdPlotExtra xt = {0};
    char ref_label[160], caption[2048], fname[64];
    if (band) {
      for (size_t i = 0; i < n; i++) if (isfinite(x[i])) bx[0] = fmin(bx[0], x[i]), bx[1] = fmax(bx[1], x[i]);
      lo[0] = lo[1] = nm - nsd, hi[0] = hi[1] = nm + nsd;
      snprintf(ref_label, sizeof ref_label, "%s %s stance, mean ±1 SD", gd_normative_source(r->norm), r->cls);
      xt = (gdPlotExtra){bx, lo, hi, 2, ref_label, NULL, NULL, NULL, NULL, 0};
    }
    if (finite) {
      stride_caption(r, q, count, nturn, band, nm, nsd, caption, sizeof caption);
      snprintf(fname, sizeof fname, "strides_%s", q->col);
      gdPlot p = {q->title, "heel strike time (s)", q->ylabel, s, ns, NAN, NAN, NAN, NAN, NULL, 0, NULL, 900, 470};
      st = add_figure(r, &p, band ? &xt : NULL, NULL, fname, caption);
    }
    gdi_free(y);
  }
  gdi_free(x);
  gdi_free(xy);
  return st;
}

/* actuator.csv: demand against walking speed */
static gdStatus actuator_figures(report* r, const textTable* t) {
  long vc = text_col(t, "speed_m_s");
  if (vc < 0) return GD_OK;
  double* v = text_numbers(t, (size_t)vc);
  if (!v) return GD_ERR_NOMEM;
  /* recorded trials of unknown speed: the table only, no figure */
  int finite = 0;
  for (size_t i = 0; i + 1 < t->nrows; i++) finite += isfinite(v[i]) != 0;
  if (finite < 2) {
    gdi_free(v);
    return GD_OK;
  }
  const char* torque[4] = {"knee_peak_torque_Nm", "knee_rms_torque_Nm", "hip_peak_torque_Nm", "motor_peak_torque_Nm"};
  const char* power[3] = {"knee_peak_positive_power_W", "knee_peak_negative_power_W", "hip_peak_positive_power_W"};
  gdStatus st = GD_OK;
  for (int fig = 0; fig < 2 && st == GD_OK; fig++) {
    const char** names = fig ? power : torque;
    int nn = fig ? 3 : 4;
    gdPlotSeries s[4];
    double* buf[4] = {0};
    int ns = 0;
    for (int k = 0; k < nn; k++) {
      long c = text_col(t, names[k]);
      if (c < 0) continue;
      buf[ns] = text_numbers(t, (size_t)c);
      if (!buf[ns]) { st = GD_ERR_NOMEM; break; }
      char* lab = gdi_malloc(64);
      if (!lab) { gdi_free(buf[ns]); st = GD_ERR_NOMEM; break; }
      snprintf(lab, 64, "%s", names[k]);
      for (char* q = lab; *q; q++) if (*q == '_') *q = ' ';
      s[ns] = (gdPlotSeries){v, buf[ns], NULL, t->nrows - 1, lab, k ? GD_LINE_DASHED : GD_LINE_SOLID, k};
      ns++;
    }
    if (st == GD_OK && ns > 0) {
      gdPlot p = {fig ? "Actuator power demand" : "Actuator torque demand", "walking speed (m/s)",
                  fig ? "power (W)" : "torque (N·m)", s, ns, NAN, NAN, NAN, NAN, NULL, 0, NULL, 0, 0};
      st = add_figure(r, &p, NULL, NULL, fig ? "actuator_power" : "actuator_torque",
                      fig ? "Peak joint power per stride against walking speed." : "Peak and RMS joint torque per stride against walking speed.");
    }
    for (int k = 0; k < ns; k++) {
      gdi_free(buf[k]);
      gdi_free((void*)s[k].label);
    }
  }
  gdi_free(v);
  return st;
}

/* a cell as the tables show it: a finite number to 4 significant digits
 * (in buf), any other text as it is */
static const char* cell_shown(const char* s, char buf[32]) {
  char* end;
  double x = strtod(s, &end);
  if (end == s || *end != 0 || !isfinite(x)) return s;
  snprintf(buf, 32, "%.4g", x);
  return buf;
}

/* the rows a table shows: all, or the first max (max > 0) */
static size_t rows_shown(const textTable* t, int max) {
  size_t rows = t->nrows - 1;
  return max > 0 && rows > (size_t)max ? (size_t)max : rows;
}

/* an HTML table of a text table (at most max rows) */
static void html_table(FILE* f, const textTable* t, int max) {
  fputs("<div class=\"tw\"><table><thead><tr>", f);
  for (size_t c = 0; c < t->ncols; c++) {
    fputs("<th>", f);
    html_text(f, cell(t, 0, c));
    fputs("</th>", f);
  }
  fputs("</tr></thead><tbody>\n", f);
  size_t rows = rows_shown(t, max);
  for (size_t r = 1; r <= rows; r++) {
    fputs("<tr>", f);
    for (size_t c = 0; c < t->ncols; c++) {
      char num[32];
      fputs("<td>", f);
      html_text(f, cell_shown(cell(t, r, c), num));
      fputs("</td>", f);
    }
    fputs("</tr>\n", f);
  }
  fputs("</tbody></table></div>\n", f);
  if (rows < t->nrows - 1) fprintf(f, "<p class=\"note\">%zu of %zu rows shown; all rows are in the CSV file.</p>\n", rows, t->nrows - 1);
}

/* a column's header in the PDF: its words and unit ("stride time (s)" for
 * stride_time_s), the event abbreviations spelled out */
static void column_label(const char* name, char* out, size_t sz) {
  static const char* const abbr[][2] = {{"hs", "heel strike"}, {"to", "toe-off"}, {"next_hs", "next heel strike"}};
  size_t stem;
  gdUnit u = gd_unit_from_name(name, &stem);
  char words[96];
  snprintf(words, sizeof words, "%.*s", (int)stem, name);
  for (size_t i = 0; i < sizeof abbr / sizeof abbr[0]; i++)
    if (!strcmp(words, abbr[i][0])) snprintf(words, sizeof words, "%s", abbr[i][1]);
  for (char* q = words; *q; q++) if (*q == '_') *q = ' ';
  if (unit_text(u)[0]) snprintf(out, sz, "%s (%s)", words, unit_text(u));
  else snprintf(out, sz, "%s", words);
}

/* a results table in the PDF: heading, what its rows are (note), the table
 * (the first max rows, as the HTML page), and how many rows the file has */
static void pdf_table(report* r, const textTable* t, const char* heading, const char* file, const char* note) {
  size_t nc = t->ncols, rows = rows_shown(t, r->opt->max_table_rows), ncell = rows * nc + 1;
  char (*head)[128] = gdi_malloc(nc * sizeof *head);
  char (*num)[32] = gdi_malloc(ncell * sizeof *num);
  const char** hp = gdi_malloc(nc * sizeof *hp);
  const char** cp = gdi_malloc(ncell * sizeof *cp);
  if (head && num && hp && cp) {
    for (size_t c = 0; c < nc; c++) column_label(cell(t, 0, c), head[c], sizeof head[c]), hp[c] = head[c];
    for (size_t i = 0; i < rows * nc; i++) cp[i] = cell_shown(cell(t, 1 + i / nc, i % nc), num[i]);
    char text[1024];
    if (rows < t->nrows - 1) snprintf(text, sizeof text, "%s Rows 1 to %zu of %zu; all rows are in %s.", note, rows, t->nrows - 1, file);
    else snprintf(text, sizeof text, "%s %zu row%s, all of %s.", note, rows, rows == 1 ? "" : "s", file);
    gdi_pdf_heading(r->pdf, heading);
    gdi_pdf_text(r->pdf, text, 1);
    gdi_pdf_table(r->pdf, hp, nc, cp, rows);
  } else gdi_pdf_fail(r->pdf, GD_ERR_NOMEM);
  gdi_free(head);
  gdi_free(num);
  gdi_free(hp);
  gdi_free(cp);
}

/* flatten a JSON object into key/value table rows */
static void json_rows(FILE* f, const cJSON* j, const char* prefix, int depth) {
  for (const cJSON* c = j->child; c; c = c->next) {
    char key[512];
    if (prefix[0]) snprintf(key, sizeof key, "%s.%s", prefix, c->string ? c->string : "?");
    else snprintf(key, sizeof key, "%s", c->string ? c->string : "?");
    if (cJSON_IsObject(c) && depth < 4) {
      json_rows(f, c, key, depth + 1);
      continue;
    }
    fputs("<tr><th>", f);
    html_text(f, key);
    fputs("</th><td>", f);
    if (cJSON_IsNumber(c)) fprintf(f, "%.5g", c->valuedouble);
    else if (cJSON_IsString(c)) html_text(f, c->valuestring);
    else if (cJSON_IsBool(c)) fputs(cJSON_IsTrue(c) ? "true" : "false", f);
    else {
      char* s = cJSON_PrintUnformatted(c);
      if (s) {
        if (strlen(s) > 400) strcpy(s + 397, "...");
        html_text(f, s);
        cJSON_free(s);
      }
    }
    fputs("</td></tr>\n", f);
  }
}

/* the value at a dotted path of a JSON object, or NULL */
static const cJSON* json_at(const cJSON* j, const char* path) {
  char buf[256];
  snprintf(buf, sizeof buf, "%s", path);
  for (char* tok = strtok(buf, "."); tok && j; tok = strtok(NULL, ".")) j = cJSON_GetObjectItemCaseSensitive(j, tok);
  return j;
}

/* the built-in trial's self-checks against its exact truth */
static const char* const check_keys[][2] = {
    {"gyroscope_check.stride_length_rmse_m", "stride length from gyroscopes, detected events, RMS error (m)"},
    {"gyroscope_check.stride_length_rmse_true_events_m", "stride length from gyroscopes, exact events, RMS error (m)"},
    {"gyroscope_check.velocity_rmse_m_s", "stride velocity from gyroscopes, RMS error (m/s)"},
    {"gyroscope_check.heel_strike.mean_abs_error_ms", "heel strike from gyroscopes, mean |error| (ms)"},
    {"gyroscope_check.toe_off.mean_abs_error_ms", "toe-off from gyroscopes, mean |error| (ms)"},
};

/* the figures a reader looks for first, when the summary has them */
static const char* const result_keys[][2] = {
    {"input", "input"},
    {"trial.walking_speed_m_s|normative.walking_speed_m_s", "walking speed (m/s)"},
    {"normative.walking_speed_method", "walking speed from"},
    {"normative.dimensionless_speed", "dimensionless walking speed v/√(g·L), L hip to ankle"},
    {"trial.strides", "complete strides"},
    {"events.left.sensor", "left leg, the gyroscope its events come from"},
    {"events.right.sensor", "right leg, the gyroscope its events come from"},
    {"events.left.toe_offs", "left leg, what times its toe-offs"},
    {"events.right.toe_offs", "right leg, what times its toe-offs"},
    {"trial.stride_time_s", "stride time (s)"},
    {"trial.cadence_steps_min", "cadence (steps/min)"},
    {"trial.stride_length_m", "stride length (m)"},
    {"trial.stance_pct.left", "left stance (% of the stride)"},
    {"trial.stance_pct.right", "right stance (% of the stride)"},
    {"parameters.stride_time_s.left.mean", "left stride time, mean of the straight strides (s)"},
    {"parameters.stride_time_s.right.mean", "right stride time, mean of the straight strides (s)"},
    {"parameters.cadence_steps_min.left.mean", "left cadence, mean of the straight strides (steps/min)"},
    {"parameters.cadence_steps_min.right.mean", "right cadence, mean of the straight strides (steps/min)"},
    {"parameters.stride_length_m.left.mean", "left stride length, mean of the straight strides (m)"},
    {"parameters.stride_length_m.right.mean", "right stride length, mean of the straight strides (m)"},
    {"parameters.stance_pct.left.mean", "left stance, mean of the straight strides (% of the stride)"},
    {"parameters.stance_pct.right.mean", "right stance, mean of the straight strides (% of the stride)"},
    {"model.source", "segment parameters"},
    {"synthetic_truth.speed_m_s", "walking speed, truth (m/s)"},
    {"synthetic_truth.stride_length_m", "stride length, truth (m)"},
    {"normative.speed_class", "normative speed class (Schwartz et al. 2008)"},
    {"gait_profile_score_deg.left", "left, sagittal Gait Profile Score (deg)"},
    {"gait_profile_score_deg.right", "right, sagittal Gait Profile Score (deg)"},
    {"legs.right.knee.peak_torque_Nm", "right knee, peak torque in the actuator window (N·m)"},
    {"legs.right.knee.peak_negative_power_W", "right knee, mean peak negative power (W)"},
    {"legs.right.knee.peak_capacity_swing_pct", "right knee, peak % of strength capacity in swing"},
    {"legs.right.hip.peak_torque_Nm", "right hip, peak torque in the actuator window (N·m)"},
    {"legs.right.hip.peak_capacity_swing_pct", "right hip, peak % of strength capacity in swing"},
    {"legs.left.knee.peak_torque_Nm", "left knee, peak torque in the actuator window (N·m)"},
    {"legs.left.knee.peak_capacity_swing_pct", "left knee, peak % of strength capacity in swing"},
    {"legs.left.hip.peak_capacity_swing_pct", "left hip, peak % of strength capacity in swing"},
    {"forces.source", "ground reaction forces"},
    {"legs.right.kinetics.clean_strides", "right leg, clean force-plate strides"},
    {"legs.right.kinetics.knee.max_moment_Nm_per_kg", "right knee, peak flexion moment, mean clean stride (N·m/kg)"},
    {"legs.right.kinetics.knee.min_moment_Nm_per_kg", "right knee, peak extension moment, mean clean stride (N·m/kg, negative)"},
    {"legs.right.kinetics.ankle.max_moment_Nm_per_kg", "right ankle, peak plantarflexion moment, mean clean stride (N·m/kg)"},
    {"legs.right.kinetics.ankle.max_power_W_per_kg", "right ankle, peak power generation, mean clean stride (W/kg)"},
    {"legs.right.kinetics.hip.max_moment_Nm_per_kg", "right hip, peak flexion moment, mean clean stride (N·m/kg)"},
    {"legs.right.kinetics.hip.min_moment_Nm_per_kg", "right hip, peak extension moment, mean clean stride (N·m/kg, negative)"},
    {"legs.left.kinetics.clean_strides", "left leg, clean force-plate strides"},
    {"legs.left.kinetics.knee.min_moment_Nm_per_kg", "left knee, peak extension moment, mean clean stride (N·m/kg, negative)"},
    {"legs.left.kinetics.ankle.max_moment_Nm_per_kg", "left ankle, peak plantarflexion moment, mean clean stride (N·m/kg)"},
    {"legs.left.kinetics.ankle.max_power_W_per_kg", "left ankle, peak power generation, mean clean stride (W/kg)"},
    {"forces.note", "forces: note"},
    {"validity", "validity"},
};

/* the value at the first of the dotted paths "a.b|c.d" that the object has */
static const cJSON* json_first(const cJSON* j, const char* paths) {
  char buf[256];
  snprintf(buf, sizeof buf, "%s", paths);
  const cJSON* v = NULL;
  for (char *p = buf, *bar; p && !v; p = bar ? bar + 1 : NULL) {
    bar = strchr(p, '|');
    if (bar) *bar = 0;
    v = json_at(j, p);
  }
  return v;
}

/* table rows of the keys (path or paths "a|b", label) the summary has, into
 * the HTML page f and/or the PDF (both NULL: count only); the number of rows */
static int key_rows(FILE* f, gdiPdf* pdf, const cJSON* sum, const char* const (*keys)[2], size_t nkeys) {
  int n = 0;
  for (size_t k = 0; k < nkeys; k++) {
    const cJSON* v = json_first(sum, keys[k][0]);
    if (!v || !(cJSON_IsNumber(v) || cJSON_IsString(v))) continue;
    char num[32];
    if (cJSON_IsNumber(v)) snprintf(num, sizeof num, "%.4g", v->valuedouble);
    const char* text = cJSON_IsNumber(v) ? num : v->valuestring;
    n++;
    if (pdf) gdi_pdf_row(pdf, keys[k][1], text);
    if (!f) continue;
    fputs("<tr><th>", f);
    html_text(f, keys[k][1]);
    fputs("</th><td>", f);
    html_text(f, text);
    fputs("</td></tr>\n", f);
  }
  return n;
}

/* read a whole small file (below 64 MB) into a new string; NULL when it
 * cannot be read */
static char* slurp(const char* path) {
  char* s;
  size_t n;
  return gdi_read_file(path, ((size_t)1 << 26) - 1, NULL, &s, &n, NULL, 0) == GD_OK ? s : NULL;
}

/* what a clean stride is, after the forces' source */
static const char clean_text[] =
    ". A stride is clean when its whole stance was measured by a force plate under that foot alone; "
    "only clean strides enter the moment and power curves.";

/* which strides had a clean plate strike, per leg: a table on the HTML page
 * f, or rows of the PDF pdf */
static void force_rows(FILE* f, gdiPdf* pdf, const cJSON* sum) {
  const cJSON* forces = json_at(sum, "forces");
  if (!forces) return;
  const cJSON* src = cJSON_GetObjectItemCaseSensitive(forces, "source");
  const char* source = cJSON_IsString(src) ? src->valuestring : "";
  if (pdf) {
    char text[1024];
    snprintf(text, sizeof text, "%s%s", source, clean_text);
    gdi_pdf_heading(pdf, "Force plates and clean strides");
    gdi_pdf_text(pdf, text, 0);
  } else {
    fputs("<h2>Force plates and clean strides</h2>\n<p>", f);
    html_text(f, source);
    html_text(f, clean_text);
    fputs("</p>\n<div class=\"tw\"><table><thead><tr><th>leg</th><th>heel strike (s)</th><th>toe-off (s)</th>"
          "<th>next heel strike (s)</th><th>clean</th><th>why not</th></tr></thead><tbody>\n", f);
  }
  const char* side[2] = {"left", "right"};
  for (int k = 0; k < 2; k++) {
    char path[64];
    snprintf(path, sizeof path, "legs.%s.kinetics.stride_list", side[k]);
    const cJSON* list = json_at(sum, path);
    for (const cJSON* e = list ? list->child : NULL; e; e = e->next) {
      static const char* const at[3] = {"hs_s", "to_s", "next_hs_s"};
      char t[3][16], key[96], val[512];
      for (int i = 0; i < 3; i++) {
        const cJSON* v = cJSON_GetObjectItemCaseSensitive(e, at[i]);
        if (cJSON_IsNumber(v)) snprintf(t[i], sizeof t[i], "%.3f", v->valuedouble);
        else snprintf(t[i], sizeof t[i], "–");
      }
      const cJSON* why = cJSON_GetObjectItemCaseSensitive(e, "why_not");
      int clean = cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(e, "clean"));
      const char* whys = cJSON_IsString(why) ? why->valuestring : "";
      if (pdf) {
        snprintf(key, sizeof key, "%s, heel strike %s s, toe-off %s s, next heel strike %s s", side[k], t[0], t[1], t[2]);
        snprintf(val, sizeof val, "%s%s%s", clean ? "clean" : "not clean", whys[0] ? ": " : "", whys);
        gdi_pdf_row(pdf, key, val);
        continue;
      }
      fprintf(f, "<tr><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td style=\"text-align:left\">", side[k],
              t[0], t[1], t[2], clean ? "yes" : "no");
      html_text(f, whys);
      fputs("</td></tr>\n", f);
    }
  }
  if (!pdf) fputs("</tbody></table></div>\n", f);
}

/* the PDF's first page: title, the trial and its normative reference, where
 * the tables are, the key results; the figures follow as they are made */
static gdStatus pdf_begin(report* r, const char* path) {
  const char* title = r->opt->title ? r->opt->title : "gaitdyn report";
  GD_TRY(gdi_pdf_open(&r->pdf, path, title, r->err, r->err_sz));
  const cJSON* in = r->sum ? json_at(r->sum, "input") : NULL;
  char line[2048], ref[1024], speed[320];
  speed_note(r, 1, speed, sizeof speed);
  if (r->norm)
    snprintf(ref, sizeof ref, "%s, %s (mean ± 1 SD of typically developing children: the grey bands)",
             gd_normative_source(r->norm), speed);
  else snprintf(ref, sizeof ref, "none (no normative file could be read)");
  snprintf(line, sizeof line, "Trial: %s\nNormative reference: %s", cJSON_IsString(in) ? in->valuestring : "not named in the summary", ref);
  gdi_pdf_text(r->pdf, line, 0);
  gdi_pdf_text(r->pdf, "Made by gaitdyn from the results directory; the tables of strides, actuator demand and events "
                       "at the end are its CSV files (units in the column names, SI unless stated).", 1);
  if (r->sum) {
    gdi_pdf_heading(r->pdf, "Key results");
    key_rows(NULL, r->pdf, r->sum, result_keys, sizeof result_keys / sizeof result_keys[0]);
  }
  return GD_OK;
}

/* the results tables of the PDF, in the HTML page's order (NULL: absent) */
static void pdf_tables(report* r, const textTable* str, const textTable* act, const textTable* ev) {
  if (str) {
    char note[512];
    snprintf(note, sizeof note, "One row per stride: heel strike, toe-off and the next heel strike of the same foot in s from "
                                "the start of the recording; stance and swing in s and in %% of the stride; nan: not measured "
                                "by this input%s.", text_col(str, "terminal") >= 0 ? "; terminal 1: a stride into or out of "
                                "standing, left out of the means" : "");
    pdf_table(r, str, "Strides", "strides.csv", note);
  }
  if (act)
    pdf_table(r, act, "Actuator demand", "actuator.csv",
              "What a knee (and hip) actuator must supply per stride, one row per walking speed or per leg: peak and RMS "
              "torque, peak positive and negative power, positive and negative work, and the motor check when a motor "
              "was given.");
  if (ev)
    pdf_table(r, ev, "Events", "events.csv",
              "The detected gait events: HS heel strike, TO toe-off, MS mid-swing, per side, in s from the start of the "
              "recording.");
}

/* the PDF's end: the clean strides, the built-in trial's self-checks, the
 * results tables; then the file is committed (st GD_OK) or removed */
static gdStatus pdf_end(report* r, gdStatus st, const textTable* str, const textTable* act, const textTable* ev) {
  static const size_t nchk = sizeof check_keys / sizeof check_keys[0];
  if (st == GD_OK && r->sum) force_rows(NULL, r->pdf, r->sum);
  if (st == GD_OK && r->sum && key_rows(NULL, NULL, r->sum, check_keys, nchk)) {
    gdi_pdf_heading(r->pdf, "Validation of the built-in trial");
    gdi_pdf_text(r->pdf, "The synthetic walker's simulated gyroscopes analysed against its exact truth.", 1);
    key_rows(NULL, r->pdf, r->sum, check_keys, nchk);
  }
  if (st == GD_OK) pdf_tables(r, str, act, ev);
  st = gdi_pdf_close(r->pdf, st, r->err, r->err_sz);
  r->pdf = NULL;
  return st;
}

/* the report of dir as the HTML page (pdf 0) or the PDF at out */
static gdStatus report_write(const char* dir, const char* out, const gdReportOptions* opt, int pdf,
                             int* nfigures, char* err, size_t err_sz) {
  GD_RETURN_IF(!dir || !out, GD_ERR_ARG, err, err_sz, "report: no results directory or output path");
  if (!opt) opt = &gd_report_default_options;
  GD_RETURN_IF(strcmp(opt->figure_ext, "png") && strcmp(opt->figure_ext, "svg") && strcmp(opt->figure_ext, "pdf"),
               GD_ERR_ARG, err, err_sz, "report: figure format '%s' (expected png, svg or pdf)", opt->figure_ext);
  struct stat sb;
  GD_RETURN_IF(stat(dir, &sb) != 0 || !S_ISDIR(sb.st_mode), GD_ERR_IO, err, err_sz,
               "%s: not a results directory (expected the output directory of gaitdyn analyze)", dir);

  report* r = gdi_calloc(1, sizeof *r);
  if (!r) return GD_ERR_NOMEM;
  r->dir = dir;
  r->opt = opt;
  r->err = err;
  r->err_sz = err_sz;

  /* the results files; each is optional, at least one must be there */
  char path[4096];
  textTable cyc, ev, str, act;
  int have_cyc, have_ev, have_str, have_act;
  gdStatus st = GD_OK;
  snprintf(path, sizeof path, "%s/cycle.csv", dir);
  have_cyc = text_read(path, &cyc, err, err_sz);
  snprintf(path, sizeof path, "%s/events.csv", dir);
  have_ev = have_cyc >= 0 ? text_read(path, &ev, err, err_sz) : 0;
  snprintf(path, sizeof path, "%s/strides.csv", dir);
  have_str = have_cyc >= 0 && have_ev >= 0 ? text_read(path, &str, err, err_sz) : 0;
  snprintf(path, sizeof path, "%s/actuator.csv", dir);
  have_act = have_cyc >= 0 && have_ev >= 0 && have_str >= 0 ? text_read(path, &act, err, err_sz) : 0;
  snprintf(path, sizeof path, "%s/summary.json", dir);
  char* js = slurp(path);
  cJSON* summary = js ? cJSON_Parse(js) : NULL;
  if (have_cyc < 0 || have_ev < 0 || have_str < 0 || have_act < 0) st = GD_ERR_FORMAT;
  else if (js && !summary) {
    /* where cJSON stopped, as line:column */
    const char* at = cJSON_GetErrorPtr();
    long line = 1, col = 1;
    for (const char* q = js; at && q < at && *q; q++) {
      if (*q == '\n') line++, col = 1;
      else col++;
    }
    st = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld:%ld: malformed JSON (expected the summary.json of gaitdyn analyze)",
                  path, line, col);
  }
  else if (!have_cyc && !have_ev && !have_str && !have_act && !summary)
    st = gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: no results files (summary.json, cycle.csv, events.csv, strides.csv, actuator.csv)", dir);

  /* figures */
  if (st == GD_OK) {
    snprintf(path, sizeof path, "%s/figures", dir);
    if (mkdir(path, 0777) != 0 && errno != EEXIST)
      st = gdi_errf(err, err_sz, GD_ERR_IO, "%s: cannot create the figures directory", path);
  }
  r->sum = summary;
  if (st == GD_OK) {
    load_normative(r);
    toe_off_pct(r, &str, have_str);
  }
  if (st == GD_OK && pdf) st = pdf_begin(r, out);
  if (st == GD_OK) st = map_figure(r);
  if (st == GD_OK && have_cyc > 0) st = cycle_figures(r, &cyc);
  if (st == GD_OK && have_cyc <= 0 && have_str > 0) st = stride_figures(r, &str);
  if (st == GD_OK && have_ev > 0) st = event_figure(r, &ev);
  if (st == GD_OK && have_act > 0) st = actuator_figures(r, &act);
  if (r->pdf)
    st = pdf_end(r, st, have_str > 0 ? &str : NULL, have_act > 0 ? &act : NULL, have_ev > 0 ? &ev : NULL);

  /* the page */
  gdAtomicFile* af = NULL;
  if (st == GD_OK && !pdf) st = gd_atomic_open(&af, out, err, err_sz);
  if (st == GD_OK && !pdf) {
    FILE* f = gd_atomic_stream(af);
    const char* title = opt->title ? opt->title : "gaitdyn report";
    fputs("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>", f);
    html_text(f, title);
    fputs("</title>\n<style>body{background:#fff;color:#111;font:15px/1.45 sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}"
          "h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:1.8em}"
          "figure{margin:1.2em 0}figure img{max-width:100%;border:1px solid #ddd}figcaption{color:#444;font-size:.92em}"
          "table{border-collapse:collapse;font-size:.88em}th,td{border:1px solid #ccc;padding:.2em .5em;text-align:right}"
          "th{background:#f3f3f3}.kv{width:100%}.kv th{text-align:left;width:42%}.kv td{text-align:left}.tw{overflow-x:auto}.note{color:#555;font-size:.9em}"
          "@media print{@page{size:A4;margin:14mm 12mm}body{max-width:none;margin:0;padding:0;font-size:10pt}"
          "h2{break-after:avoid}figure{break-inside:avoid;margin:.6em 0}figure img{max-width:100%;max-height:120mm;border:0}"
          "tr{break-inside:avoid}.tw{overflow:visible}details{display:none}table{font-size:8pt}.kv{font-size:9pt}}</style>\n</head><body>\n<h1>", f);
    html_text(f, title);
    fputs("</h1>\n", f);
    if (summary) {
      fputs("<h2>Key results</h2>\n<table class=\"kv\"><tbody>\n", f);
      key_rows(f, NULL, summary, result_keys, sizeof result_keys / sizeof result_keys[0]);
      fputs("</tbody></table>\n<details><summary>All summary values (summary.json)</summary>\n<table class=\"kv\"><tbody>\n", f);
      json_rows(f, summary, "", 0);
      fputs("</tbody></table></details>\n", f);
    }
    if (r->nfig) fputs("<h2>Figures</h2>\n", f);
    for (int i = 0; i < r->nfig && st == GD_OK; i++) {
      fprintf(f, "<figure id=\"fig%d\"><img alt=\"", i + 1);
      html_text(f, r->fig[i].caption);
      fputs("\" src=\"data:image/png;base64,", f);
      if (!base64_file(f, r->fig[i].png)) st = gdi_errf(err, err_sz, GD_ERR_IO, "%s: cannot read the figure", r->fig[i].png);
      fprintf(f, "\"><figcaption>Figure %d. ", i + 1);
      html_text(f, r->fig[i].caption);
      fputs("</figcaption></figure>\n", f);
    }
    if (summary) force_rows(f, NULL, summary);
    if (summary && key_rows(NULL, NULL, summary, check_keys, sizeof check_keys / sizeof check_keys[0])) {
      fputs("<h2>Validation of the built-in trial</h2>\n<p class=\"note\">The synthetic walker's simulated gyroscopes "
            "analysed against its exact truth.</p>\n<table class=\"kv\"><tbody>\n", f);
      key_rows(f, NULL, summary, check_keys, sizeof check_keys / sizeof check_keys[0]);
      fputs("</tbody></table>\n", f);
    }
    if (have_str > 0) {
      fputs("<h2>Strides</h2>\n", f);
      html_table(f, &str, opt->max_table_rows);
    }
    if (have_act > 0) {
      fputs("<h2>Actuator demand</h2>\n", f);
      html_table(f, &act, opt->max_table_rows);
    }
    if (have_ev > 0) {
      fputs("<h2>Events</h2>\n", f);
      html_table(f, &ev, opt->max_table_rows);
    }
    fputs("<p class=\"note\">Made by gaitdyn " "from the results directory; units are in the column names (SI unless stated).</p>\n</body></html>\n", f);
    if (st == GD_OK) st = gd_atomic_commit(af, err, err_sz);
    else gd_atomic_abort(af);
  }
  if (nfigures) *nfigures = r->nfig;
  if (have_cyc > 0) text_free(&cyc);
  if (have_ev > 0) text_free(&ev);
  if (have_str > 0) text_free(&str);
  if (have_act > 0) text_free(&act);
  cJSON_Delete(summary);
  gdi_free(js);
  gd_normative_free(r->norm);
  gdi_free(r);
  return st;
}

gdStatus gd_report_html(const char* dir, const char* html_path, const gdReportOptions* opt, int* nfigures, char* err,
                        size_t err_sz) {
  return report_write(dir, html_path, opt, 0, nfigures, err, err_sz);
}

gdStatus gd_report(const char* dir, const char* out_path, const gdReportOptions* opt, int* nfigures, char* err,
                   size_t err_sz) {
  size_t n = out_path ? strlen(out_path) : 0;
  int pdf = n > 4 && !strcmp(out_path + n - 4, ".pdf");
  return report_write(dir, out_path, opt, pdf, nfigures, err, err_sz);
}
