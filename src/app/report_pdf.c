/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the report as an A4 PDF (app layer; report_pdf.h).
 *
 * Each page is first drawn into a cairo recording surface: text through
 * pango (wrapped to the column), figures through PLplot's extcairo driver
 * (plot_internal.h). Closing the document knows the page count, so it replays
 * the pages onto a cairo PDF surface with "title — page N of M" at the foot
 * of each, streaming into an atomic file (gaitdyn/io/atomic.h). */
#include <cairo-pdf.h>
#include <pango/pangocairo.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/io/atomic.h"
#include "core/internal.h"
#include "plot_internal.h"
#include "report_pdf.h"

/* A4 portrait in PostScript points, and the text column */
#define PAGE_W 595.28
#define PAGE_H 841.89
#define MARGIN_X 42.0
#define MARGIN_TOP 44.0
#define MARGIN_BOTTOM 56.0 /* the page footer sits in it */
#define COL_W (PAGE_W - 2 * MARGIN_X)
#define KEY_W (0.48 * COL_W) /* key column of the key/value tables */

struct gdiPdf {
  gdAtomicFile* af;
  char title[256];
  cairo_surface_t** page; /* recorded pages */
  int npages, cap;
  cairo_t* cr;            /* drawing on the last page */
  double y;               /* top of the free space on it */
  int nfig;               /* figures so far (their numbers) */
  int nrows;              /* rows of the table being written */
  gdStatus st;            /* the first failure */
};

/* a new empty page; on failure d->st is set and drawing continues on the
 * previous page (the document is then abandoned at close) */
static void new_page(gdiPdf* d) {
  if (d->st != GD_OK && d->cr) return;
  if (d->npages == d->cap) {
    int cap = d->cap ? 2 * d->cap : 8;
    cairo_surface_t** p = gdi_realloc(d->page, (size_t)cap * sizeof *p);
    if (!p) { d->st = GD_ERR_NOMEM; return; }
    d->page = p;
    d->cap = cap;
  }
  cairo_rectangle_t box = {0, 0, PAGE_W, PAGE_H};
  cairo_surface_t* s = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, &box);
  cairo_t* cr = cairo_create(s);
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    d->st = GD_ERR_NOMEM;
    return;
  }
  if (d->cr) cairo_destroy(d->cr);
  d->page[d->npages++] = s;
  d->cr = cr;
  d->y = MARGIN_TOP;
  d->nrows = 0;
}

/* text laid out in width pt (0: one line, unwrapped) with the font (pango
 * description, e.g. "DejaVu Sans Bold 12"; sizes in points: 72 units per
 * inch, as the page's) */
static PangoLayout* text_layout(cairo_t* cr, const char* text, const char* font, double width) {
  PangoLayout* l = pango_cairo_create_layout(cr);
  pango_cairo_context_set_resolution(pango_layout_get_context(l), 72);
  pango_layout_context_changed(l);
  PangoFontDescription* fd = pango_font_description_from_string(font);
  pango_layout_set_font_description(l, fd);
  pango_font_description_free(fd);
  pango_layout_set_width(l, width > 0 ? (int)(width * PANGO_SCALE) : -1);
  pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
  pango_layout_set_text(l, text, -1);
  return l;
}

static double layout_height(PangoLayout* l) {
  int w, h;
  pango_layout_get_size(l, &w, &h);
  return (double)h / PANGO_SCALE;
}

static double layout_width(PangoLayout* l) {
  int w, h;
  pango_layout_get_size(l, &w, &h);
  return (double)w / PANGO_SCALE;
}

/* make room for h pt (plus keep pt that must follow on the same page):
 * a new page when they do not fit below and the page is not empty */
static void room(gdiPdf* d, double h, double keep) {
  if (d->y + h + keep > PAGE_H - MARGIN_BOTTOM && d->y > MARGIN_TOP) new_page(d);
}

/* draw l at (x, y) in grey level g (0 black) */
static void show(gdiPdf* d, PangoLayout* l, double x, double y, double g) {
  pango_cairo_update_layout(d->cr, l);
  cairo_set_source_rgb(d->cr, g, g, g);
  cairo_move_to(d->cr, x, y);
  pango_cairo_show_layout(d->cr, l);
}

/* a horizontal rule across the column at y, grey level g */
static void rule(gdiPdf* d, double y, double g) {
  cairo_set_source_rgb(d->cr, g, g, g);
  cairo_set_line_width(d->cr, 0.5);
  cairo_move_to(d->cr, MARGIN_X, y);
  cairo_line_to(d->cr, MARGIN_X + COL_W, y);
  cairo_stroke(d->cr);
}

/* the gap after a table when other content follows it */
static void end_table(gdiPdf* d) {
  if (d->nrows) d->y += 8;
  d->nrows = 0;
}

gdStatus gdi_pdf_open(gdiPdf** out, const char* path, const char* title, char* err, size_t err_sz) {
  *out = NULL;
  gdiPdf* d = gdi_calloc(1, sizeof *d);
  if (!d) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", path);
  gdStatus st = gd_atomic_open(&d->af, path, err, err_sz);
  if (st != GD_OK) {
    gdi_free(d);
    return st;
  }
  snprintf(d->title, sizeof d->title, "%s", title);
  new_page(d);
  if (d->st != GD_OK) return gdi_pdf_close(d, d->st, err, err_sz);
  PangoLayout* l = text_layout(d->cr, title, "DejaVu Sans Bold 21", COL_W);
  show(d, l, MARGIN_X, d->y, 0.07);
  d->y += layout_height(l) + 6;
  g_object_unref(l);
  *out = d;
  return GD_OK;
}

/* a heading with keep pt of what follows on its page */
static void heading_keep(gdiPdf* d, const char* text, double keep) {
  end_table(d);
  PangoLayout* l = text_layout(d->cr, text, "DejaVu Sans Bold 14", COL_W);
  double h = layout_height(l);
  room(d, 10 + h + 5, keep);
  if (d->y > MARGIN_TOP) d->y += 10;
  show(d, l, MARGIN_X, d->y, 0.07);
  d->y += h + 2;
  rule(d, d->y, 0.8);
  d->y += 5;
  g_object_unref(l);
}

/* never alone at the foot of a page: 80 pt of what follows kept with it */
void gdi_pdf_heading(gdiPdf* d, const char* text) { heading_keep(d, text, 80); }

void gdi_pdf_text(gdiPdf* d, const char* text, int small) {
  end_table(d);
  PangoLayout* l = text_layout(d->cr, text, small ? "DejaVu Sans 9" : "DejaVu Sans 11", COL_W);
  double h = layout_height(l);
  room(d, h, 0);
  show(d, l, MARGIN_X, d->y, small ? 0.33 : 0.07);
  d->y += h + 6;
  g_object_unref(l);
}

void gdi_pdf_row(gdiPdf* d, const char* key, const char* value) {
  PangoLayout* k = text_layout(d->cr, key, "DejaVu Sans Bold 10", KEY_W - 8);
  PangoLayout* v = text_layout(d->cr, value, "DejaVu Sans 10", COL_W - KEY_W - 8);
  double hk = layout_height(k), hv = layout_height(v), h = (hk > hv ? hk : hv) + 5;
  room(d, h, 0);
  if (d->nrows == 0) rule(d, d->y, 0.8);
  if (d->nrows % 2 == 0) {
    /* banded rows, as the page's table headers */
    cairo_set_source_rgb(d->cr, 0.95, 0.95, 0.95);
    cairo_rectangle(d->cr, MARGIN_X, d->y, COL_W, h);
    cairo_fill(d->cr);
  }
  show(d, k, MARGIN_X + 4, d->y + 2.5, 0.07);
  show(d, v, MARGIN_X + KEY_W + 4, d->y + 2.5, 0.07);
  d->y += h;
  rule(d, d->y, 0.8);
  d->nrows++;
  g_object_unref(k);
  g_object_unref(v);
}

/* ------------------------------------------------------------- tables */

#define TABLE_FONT "DejaVu Sans 7.5"
#define TABLE_HEAD_FONT "DejaVu Sans Bold 7.5"
#define CELL_PAD 3.0  /* pt around a cell's text */
#define STRIPE_GAP 14.0 /* pt between the side-by-side stripes of a narrow table */

/* the width of text on one line in font, pt */
static double text_width(cairo_t* cr, const char* text, const char* font) {
  PangoLayout* l = text_layout(cr, text, font, 0);
  double w = layout_width(l);
  g_object_unref(l);
  return w;
}

/* the widest word of text (its words split at spaces) in font, pt */
static double widest_word(cairo_t* cr, const char* text, const char* font) {
  char word[256];
  double w = 0;
  for (const char* s = text; *s;) {
    size_t n = strcspn(s, " ");
    if (n >= sizeof word) n = sizeof word - 1;
    memcpy(word, s, n);
    word[n] = 0;
    double x = text_width(cr, word, font);
    if (x > w) w = x;
    s += n;
    s += strspn(s, " ");
  }
  return w;
}

/* one block of columns col[0..n) of a table (what fits across the page) */
typedef struct tableBlock {
  const char* const* head;
  const char* const* cell; /* row-major, ncols per row */
  size_t ncols, nrows;
  const size_t* col;       /* the block's columns */
  const double* w;         /* their widths, pt (text + padding) */
  size_t n;
} tableBlock;

/* the height of row r of block b (r SIZE_MAX: the header), pt */
static double block_row_height(gdiPdf* d, const tableBlock* b, size_t r) {
  double h = 0;
  for (size_t k = 0; k < b->n; k++) {
    const char* s = r == SIZE_MAX ? b->head[b->col[k]] : b->cell[r * b->ncols + b->col[k]];
    PangoLayout* l = text_layout(d->cr, s, r == SIZE_MAX ? TABLE_HEAD_FONT : TABLE_FONT, b->w[k] - 2 * CELL_PAD);
    double x = layout_height(l);
    g_object_unref(l);
    if (x > h) h = x;
  }
  return h + 2 * CELL_PAD;
}

/* row r of block b (SIZE_MAX: the header) at (x, y), h pt high; band: shaded */
static void block_row(gdiPdf* d, const tableBlock* b, size_t r, double x, double y, double h, int band) {
  double tw = 0;
  for (size_t k = 0; k < b->n; k++) tw += b->w[k];
  if (r == SIZE_MAX || band) {
    double g = r == SIZE_MAX ? 0.90 : 0.96;
    cairo_set_source_rgb(d->cr, g, g, g);
    cairo_rectangle(d->cr, x, y, tw, h);
    cairo_fill(d->cr);
  }
  double cx = x;
  for (size_t k = 0; k < b->n; k++) {
    const char* s = r == SIZE_MAX ? b->head[b->col[k]] : b->cell[r * b->ncols + b->col[k]];
    PangoLayout* l = text_layout(d->cr, s, r == SIZE_MAX ? TABLE_HEAD_FONT : TABLE_FONT, b->w[k] - 2 * CELL_PAD);
    pango_layout_set_alignment(l, PANGO_ALIGN_RIGHT); /* as the HTML page's cells */
    show(d, l, cx + CELL_PAD, y + CELL_PAD, 0.07);
    g_object_unref(l);
    cx += b->w[k];
  }
  cairo_set_source_rgb(d->cr, 0.75, 0.75, 0.75);
  cairo_set_line_width(d->cr, 0.5);
  cairo_move_to(d->cr, x, y + h);
  cairo_line_to(d->cr, x + tw, y + h);
  cairo_stroke(d->cr);
}

/* the rows of block b down the page, in stripes side by side when the block
 * is narrow; the header opens every stripe, so every page has it */
static void block_draw(gdiPdf* d, const tableBlock* b, int stripes) {
  double tw = 0, bottom = PAGE_H - MARGIN_BOTTOM;
  for (size_t k = 0; k < b->n; k++) tw += b->w[k];
  double hh = block_row_height(d, b, SIZE_MAX);
  double* rh = gdi_malloc((b->nrows ? b->nrows : 1) * sizeof *rh);
  if (!rh) { d->st = GD_ERR_NOMEM; return; }
  for (size_t r = 0; r < b->nrows; r++) rh[r] = block_row_height(d, b, r);
  size_t r = 0;
  do {
    /* the header and the next three rows (or the rest) together */
    double keep = 0;
    for (size_t i = r; i < b->nrows && i < r + 3; i++) keep += rh[i];
    room(d, hh + keep, 0);
    double y_end = d->y;
    for (int s = 0; s < stripes && (s == 0 || r < b->nrows); s++) {
      double x = MARGIN_X + s * (tw + STRIPE_GAP), y = d->y;
      block_row(d, b, SIZE_MAX, x, y, hh, 0);
      y += hh;
      for (size_t i = 0; r < b->nrows && (i == 0 || y + rh[r] <= bottom); i++, r++) {
        block_row(d, b, r, x, y, rh[r], i % 2);
        y += rh[r];
      }
      if (y > y_end) y_end = y;
    }
    d->y = y_end;
    if (r < b->nrows) new_page(d);
  } while (r < b->nrows && d->st == GD_OK);
  d->y += 8;
  gdi_free(rh);
}

void gdi_pdf_table(gdiPdf* d, const char* const* head, size_t ncols, const char* const* cell, size_t nrows) {
  end_table(d);
  if (!ncols) return;
  double* w = gdi_malloc(2 * ncols * sizeof *w); /* the columns' widths, then a block's */
  size_t* col = gdi_malloc(ncols * sizeof *col);
  if (!w || !col) {
    gdi_free(w);
    gdi_free(col);
    d->st = GD_ERR_NOMEM;
    return;
  }
  double* bwid = w + ncols;
  /* each column as wide as its widest cell and its header's widest word
   * (headers wrap between words); then the room left shared among the
   * headers that wrap, in proportion to what they lack of their whole width */
  double total = 0;
  for (size_t c = 0; c < ncols; c++) {
    w[c] = widest_word(d->cr, head[c], TABLE_HEAD_FONT);
    for (size_t r = 0; r < nrows; r++) {
      double x = text_width(d->cr, cell[r * ncols + c], TABLE_FONT);
      if (x > w[c]) w[c] = x;
    }
    w[c] += 2 * CELL_PAD + 1;
    if (w[c] > 0.5 * COL_W) w[c] = 0.5 * COL_W; /* a long text wraps */
    total += w[c];
  }
  double need = 0;
  for (size_t c = 0; c < ncols; c++) {
    bwid[c] = text_width(d->cr, head[c], TABLE_HEAD_FONT) + 2 * CELL_PAD + 1 - w[c]; /* to its full width */
    if (bwid[c] > 0) need += bwid[c];
  }
  for (size_t c = 0; c < ncols && total < COL_W && need > 0; c++)
    if (bwid[c] > 0) w[c] += bwid[c] * (need <= COL_W - total ? 1.0 : (COL_W - total) / need);
  /* blocks of the columns that fit across the page, each after column 0 (the
   * row's key: side, label, time) when it does not start with it */
  size_t c = 0;
  while (c < ncols && d->st == GD_OK) {
    size_t n = 0;
    double bw = 0;
    if (c > 0) col[n++] = 0, bw = w[0];
    while (c < ncols && (n == 0 || (n == 1 && c > 0) || bw + w[c] <= COL_W)) bw += w[c], col[n++] = c++;
    for (size_t k = 0; k < n; k++) bwid[k] = w[col[k]];
    tableBlock b = {head, cell, ncols, nrows, col, bwid, n};
    int stripes = n == ncols ? (int)((COL_W + STRIPE_GAP) / (bw + STRIPE_GAP)) : 1;
    block_draw(d, &b, stripes < 1 ? 1 : stripes > 3 ? 3 : stripes);
  }
  gdi_free(w);
  gdi_free(col);
}

gdStatus gdi_pdf_figure(gdiPdf* d, const char* heading, const gdPlot* p, const gdPlotExtra* xt, const gdPlotBars* b,
                        const char* caption, char* err, size_t err_sz) {
  end_table(d);
  int w, h;
  if (p) gdi_plot_size(p, &w, &h);
  else gdi_plot_bars_size(b, &w, &h);
  /* 92 % of the column: two curve figures and their captions fit a page */
  double fw = 0.92 * COL_W, scale = fw / w, fh = h * scale;
  char* text = gdi_malloc(strlen(caption) + 32);
  if (!text) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "PDF figure: out of memory");
  sprintf(text, "Figure %d. %s", d->nfig + 1, caption);
  PangoLayout* l = text_layout(d->cr, text, "DejaVu Sans 9", COL_W);
  gdi_free(text);
  double ch = layout_height(l);
  /* the figure and its caption on one page, with the heading over them (the
   * gap after the caption may fall in the page's foot margin) */
  if (heading) heading_keep(d, heading, fh + 3 + ch);
  room(d, fh + 3 + ch, 0);
  cairo_save(d->cr);
  cairo_translate(d->cr, MARGIN_X + 0.5 * (COL_W - fw), d->y);
  cairo_scale(d->cr, scale, scale);
  gdStatus st = p ? gdi_plot_cairo(p, xt, d->cr, err, err_sz) : gdi_plot_bars_cairo(b, d->cr, err, err_sz);
  cairo_restore(d->cr);
  d->y += fh + 3;
  show(d, l, MARGIN_X, d->y, 0.27);
  d->y += ch + 12;
  g_object_unref(l);
  d->nfig++;
  if (st != GD_OK && d->st == GD_OK) d->st = st;
  return st;
}

void gdi_pdf_fail(gdiPdf* d, gdStatus st) {
  if (d->st == GD_OK) d->st = st;
}

/* cairo's PDF output into the atomic file's stream */
static cairo_status_t write_stream(void* closure, const unsigned char* data, unsigned int n) {
  return fwrite(data, 1, n, closure) == n ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

/* replay the recorded pages onto a PDF surface, each with its footer */
static gdStatus write_pages(gdiPdf* d, char* err, size_t err_sz) {
  cairo_surface_t* pdf = cairo_pdf_surface_create_for_stream(write_stream, gd_atomic_stream(d->af), PAGE_W, PAGE_H);
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_TITLE, d->title);
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATOR, "gaitdyn report");
  cairo_t* cr = cairo_create(pdf);
  for (int i = 0; i < d->npages && cairo_status(cr) == CAIRO_STATUS_SUCCESS; i++) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_source_surface(cr, d->page[i], 0, 0);
    cairo_paint(cr);
    char foot[320];
    snprintf(foot, sizeof foot, "%s — page %d of %d", d->title, i + 1, d->npages);
    PangoLayout* l = text_layout(cr, foot, "DejaVu Sans 8.5", COL_W);
    pango_layout_set_alignment(l, PANGO_ALIGN_CENTER);
    cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
    cairo_move_to(cr, MARGIN_X, PAGE_H - MARGIN_BOTTOM + 24);
    pango_cairo_show_layout(cr, l);
    g_object_unref(l);
    cairo_show_page(cr);
  }
  cairo_status_t cs = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(pdf);
  if (cs == CAIRO_STATUS_SUCCESS) cs = cairo_surface_status(pdf);
  cairo_surface_destroy(pdf);
  if (cs != CAIRO_STATUS_SUCCESS)
    return gdi_errf(err, err_sz, GD_ERR_IO, "PDF report: %s", cairo_status_to_string(cs));
  return GD_OK;
}

gdStatus gdi_pdf_close(gdiPdf* d, gdStatus st, char* err, size_t err_sz) {
  if (!d) return st;
  if (st == GD_OK && d->st != GD_OK) st = gdi_errf(err, err_sz, d->st, "PDF report: %s", gd_status_str(d->st));
  if (d->cr) {
    cairo_status_t cs = cairo_status(d->cr);
    if (st == GD_OK && cs != CAIRO_STATUS_SUCCESS)
      st = gdi_errf(err, err_sz, GD_ERR_IO, "PDF report: %s", cairo_status_to_string(cs));
    cairo_destroy(d->cr);
  }
  if (st == GD_OK) st = write_pages(d, err, err_sz);
  if (st == GD_OK) st = gd_atomic_commit(d->af, err, err_sz);
  else gd_atomic_abort(d->af);
  for (int i = 0; i < d->npages; i++) cairo_surface_destroy(d->page[i]);
  gdi_free(d->page);
  gdi_free(d);
  return st;
}
