/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: figures through PLplot (report layer).
 *
 * PLplot's cairo drivers (pngcairo, svgcairo, pdfcairo) give antialiased
 * figures with UTF-8 text. Each call opens its own PLplot stream, draws on a
 * white page with a light grid, black axes and a colour-blind-safe palette
 * (Okabe-Ito), and closes the stream. The PDF report draws the same figures
 * into its own cairo context through PLplot's extcairo driver
 * (plot_internal.h). */
#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "gaitdyn/app/plot.h"
#include "core/internal.h"
#include "plot_internal.h"

/* Okabe-Ito colours, then two greys */
static const int palette[10][3] = {
  {0, 114, 178}, {213, 94, 0}, {0, 158, 115}, {204, 121, 167}, {230, 159, 0},
  {86, 180, 233}, {240, 228, 66}, {0, 0, 0}, {120, 120, 120}, {180, 180, 180},
};

/* palette slots in PLplot's cmap0: 0 background, 1 axes, 2 grid, 3.. lines */
enum { COL_BG = 0, COL_AXES = 1, COL_GRID = 2, COL_BAND = 3, COL_LINE0 = 4, COL_REF = 14 };

/* the PLplot device for a file name, or NULL */
static const char* device_for(const char* path) {
  const char* dot = strrchr(path, '.');
  if (!dot) return NULL;
  if (!strcmp(dot, ".png")) return "pngcairo";
  if (!strcmp(dot, ".svg")) return "svgcairo";
  if (!strcmp(dot, ".pdf")) return "pdfcairo";
  return NULL;
}

/* widen [lo, hi] by the finite values of v (n) */
static void range_of(const double* v, const double* sd, size_t n, double* lo, double* hi) {
  for (size_t i = 0; i < n; i++) {
    double a = v[i], s = sd && isfinite(sd[i]) ? fabs(sd[i]) : 0.0;
    if (!isfinite(a)) continue;
    if (a - s < *lo) *lo = a - s;
    if (a + s > *hi) *hi = a + s;
  }
}

/* points of a run drawn as the legend's glyph up to this many; more as dots
 * (plpoin code -1: a vector point): a glyph goes through the text renderer
 * (pango), ~14 µs a point, and a day's recording has 130 000 strides and
 * 390 000 events (`gaitdyn analyze` on 24 h: 16.8 s, 5.9 s with dots); that
 * many points read as a band, not as glyphs */
#define GLYPH_POINTS_MAX 20000

/* draw the finite runs of (x, y) as polylines, or as points */
static void draw_runs(const double* x, const double* y, size_t n, gdLineStyle style) {
  size_t i = 0;
  while (i < n) {
    while (i < n && !(isfinite(x[i]) && isfinite(y[i]))) i++;
    size_t j = i;
    while (j < n && isfinite(x[j]) && isfinite(y[j])) j++;
    if (j > i) {
      if (style == GD_LINE_POINTS && j - i > GLYPH_POINTS_MAX)
        plpoin((PLINT)(j - i), x + i, y + i, -1);
      else if (style == GD_LINE_POINTS)
        plstring((PLINT)(j - i), x + i, y + i, "#(728)"); /* the legend's glyph */
      else if (j - i > 1)
        plline((PLINT)(j - i), x + i, y + i);
    }
    i = j;
  }
}

/* fill the ±sd band of a series (finite runs only) */
static gdStatus draw_band(const gdPlotSeries* s) {
  double* px = gdi_malloc(2 * s->n * sizeof *px);
  double* py = gdi_malloc(2 * s->n * sizeof *py);
  if (!px || !py) {
    gdi_free(px);
    gdi_free(py);
    return GD_ERR_NOMEM;
  }
  size_t i = 0;
  while (i < s->n) {
    while (i < s->n && !(isfinite(s->x[i]) && isfinite(s->y[i]) && isfinite(s->sd[i]))) i++;
    size_t j = i;
    while (j < s->n && isfinite(s->x[j]) && isfinite(s->y[j]) && isfinite(s->sd[j])) j++;
    /* polygon: upper edge forward, lower edge backward */
    size_t m = 0;
    for (size_t k = i; k < j; k++, m++) px[m] = s->x[k], py[m] = s->y[k] + s->sd[k];
    for (size_t k = j; k-- > i; m++) px[m] = s->x[k], py[m] = s->y[k] - s->sd[k];
    if (m >= 3) plfill((PLINT)m, px, py);
    i = j;
  }
  gdi_free(px);
  gdi_free(py);
  return GD_OK;
}

/* open a fresh PLplot stream on a white page of w x h device units: with cr
 * NULL writing to a temporary file beside path (tmp, tmp_sz), else drawing
 * into the cairo context cr (tmp left empty; path only names the figure in
 * messages); *cur receives the stream to restore */
static gdStatus page_open(const char* path, cairo_t* cr, int w, int h, char* tmp, size_t tmp_sz, PLINT* cur,
                          char* err, size_t err_sz) {
  const char* dev = cr ? "extcairo" : device_for(path);
  GD_RETURN_IF(!dev, GD_ERR_ARG, err, err_sz, "%s: unknown figure format (expected .png, .svg or .pdf)", path);
  tmp[0] = 0;
  if (!cr) {
    int nt = snprintf(tmp, tmp_sz, "%s.tmp%ld%s", path, (long)getpid(), strrchr(path, '.'));
    GD_RETURN_IF(nt < 0 || (size_t)nt >= tmp_sz, GD_ERR_ARG, err, err_sz, "%s: path too long", path);
    FILE* probe = fopen(tmp, "wb");
    GD_RETURN_IF(!probe, GD_ERR_IO, err, err_sz, "%s: cannot write the figure", path);
    fclose(probe);
  }
  PLINT strm;
  plgstrm(cur);
  plmkstrm(&strm);
  plsdev(dev);
  if (!cr) plsfnam(tmp);
  plspage(0, 0, w, h, 0, 0);
  plscmap0n(16);
  plscol0(COL_BG, 255, 255, 255);
  plscol0(COL_AXES, 0, 0, 0);
  plscol0(COL_GRID, 225, 225, 225);
  for (int c = 0; c < 10 && COL_LINE0 + c < 16; c++)
    plscol0(COL_LINE0 + c, palette[c][0], palette[c][1], palette[c][2]);
  plinit();
  if (cr) pl_cmd(PLESC_DEVINIT, cr);
  pladv(0);
  plscol0a(COL_REF, 150, 150, 150, 0.35);
  plschr(0, 1.0);
  return GD_OK;
}

/* end the stream, then rename the temporary file to path (or remove it);
 * nothing to rename when the stream drew into a cairo context (tmp empty) */
static gdStatus page_close(const char* tmp, const char* path, PLINT cur, gdStatus st, char* err, size_t err_sz) {
  plend1();
  plsstrm(cur);
  if (st != GD_OK) {
    if (tmp[0]) remove(tmp);
    return gdi_errf(err, err_sz, st, "%s: %s", path, gd_status_str(st));
  }
  if (!tmp[0]) return GD_OK;
  if (rename(tmp, path) != 0) {
    remove(tmp);
    return gdi_errf(err, err_sz, GD_ERR_IO, "%s: cannot write the figure", path);
  }
  return GD_OK;
}

/* light grid, then black axes with labels (NULL = none) */
static void axes(const char* xgrid, const char* xopt, const char* xlabel, const char* ylabel, const char* title) {
  plcol0(COL_GRID);
  plwidth(0.5);
  plbox(xgrid, 0, 0, "g", 0, 0);
  plcol0(COL_AXES);
  plwidth(1.0);
  plbox(xopt, 0, 0, "bcnstv", 0, 0);
  pllab(xlabel ? xlabel : "", ylabel ? ylabel : "", title ? title : "");
}

/* the reference band as a grey polygon (finite runs only) */
static gdStatus draw_ref(const gdPlotExtra* x) {
  gdPlotSeries s = {x->ref_x, NULL, NULL, x->ref_n, NULL, GD_LINE_SOLID, 0};
  double* mid = gdi_malloc(2 * x->ref_n * sizeof *mid);
  if (!mid) return GD_ERR_NOMEM;
  double* half = mid + x->ref_n;
  for (size_t i = 0; i < x->ref_n; i++) mid[i] = 0.5 * (x->ref_lo[i] + x->ref_hi[i]), half[i] = 0.5 * (x->ref_hi[i] - x->ref_lo[i]);
  s.y = mid;
  s.sd = half;
  plcol0(COL_REF);
  gdStatus st = draw_band(&s);
  gdi_free(mid);
  return st;
}

gdStatus gd_plot_write(const gdPlot* p, const char* path, char* err, size_t err_sz) {
  return gd_plot_write_ex(p, NULL, path, err, err_sz);
}

void gdi_plot_size(const gdPlot* p, int* w, int* h) {
  *w = p->width_px > 0 ? p->width_px : 900;
  *h = p->height_px > 0 ? p->height_px : 560;
}

void gdi_plot_bars_size(const gdPlotBars* b, int* w, int* h) {
  *w = b->width_px > 0 ? b->width_px : 900;
  *h = b->height_px > 0 ? b->height_px : 420;
}

/* the figure p into the file path (cr NULL) or the cairo context cr */
static gdStatus plot_lines(const gdPlot* p, const gdPlotExtra* xt, const char* path, cairo_t* cr, char* err,
                           size_t err_sz) {
  GD_RETURN_IF(!p || !path, GD_ERR_ARG, err, err_sz, "plot: no description or path");
  GD_RETURN_IF(!cr && !device_for(path), GD_ERR_ARG, err, err_sz, "%s: unknown figure format (expected .png, .svg or .pdf)", path);
  int ref = xt && xt->ref_x && xt->ref_lo && xt->ref_hi && xt->ref_n > 1;
  GD_RETURN_IF(p->nseries < 1 || p->nseries > GD_PLOT_MAX_SERIES || !p->series, GD_ERR_ARG, err,
               err_sz, "%s: a figure needs 1 to %d series", path, GD_PLOT_MAX_SERIES);

  /* axis ranges from the data where not given */
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (int k = 0; k < p->nseries; k++) {
    const gdPlotSeries* s = &p->series[k];
    GD_RETURN_IF(!s->x || !s->y, GD_ERR_ARG, err, err_sz, "%s: series %d has no data", path, k);
    range_of(s->x, NULL, s->n, &x0, &x1);
    range_of(s->y, s->sd, s->n, &y0, &y1);
  }
  if (ref) {
    range_of(xt->ref_lo, NULL, xt->ref_n, &y0, &y1);
    range_of(xt->ref_hi, NULL, xt->ref_n, &y0, &y1);
  }
  GD_RETURN_IF(!(x1 >= x0) || !(y1 >= y0), GD_ERR_ARG, err, err_sz, "%s: no finite data to plot", path);
  if (isfinite(p->xmin)) x0 = p->xmin;
  if (isfinite(p->xmax)) x1 = p->xmax;
  if (isfinite(p->ymin)) y0 = p->ymin;
  if (isfinite(p->ymax)) y1 = p->ymax;
  if (x1 - x0 <= 0) x0 -= 0.5, x1 += 0.5;
  double dy = y1 - y0 > 0 ? y1 - y0 : fmax(fabs(y0), 1.0);
  if (!isfinite(p->ymin)) y0 -= 0.06 * dy;
  if (!isfinite(p->ymax)) y1 += 0.06 * dy;

  char tmp[4096];
  PLINT cur;
  int w, h;
  gdi_plot_size(p, &w, &h);
  GD_TRY(page_open(path, cr, w, h, tmp, sizeof tmp, &cur, err, err_sz));

  /* viewport and grid, then black axes with labels; a legend goes under the
   * axes, where it cannot hide a curve */
  int nleg = ref && xt->ref_label;
  for (int k = 0; k < p->nseries; k++) nleg += p->series[k].label != NULL;
  nleg += p->vlines && p->nvlines > 0 && p->vlines_label;
  for (int i = 0; xt && xt->mark_x && xt->mark_label && i < xt->nmarks; i++)
    nleg += isfinite(xt->mark_x[i]) && xt->mark_label[i];
  /* in device units: 62 for the tick labels and the x label, 26 per legend row */
  double bottom = nleg ? (76.0 + 26.0 * ((nleg + 1) / 2)) / h : 0.12, legend_y = 62.0 / ((0.90 - bottom) * h);
  plvpor(0.10, 0.96, bottom, 0.90);
  plwind(x0, x1, y0, y1);
  axes("g", "bcnst", p->xlabel, p->ylabel, p->title);

  /* bands first (translucent), then the lines */
  PLINT lcol[GD_PLOT_MAX_SERIES + 6], lsty[GD_PLOT_MAX_SERIES + 6], lopt[GD_PLOT_MAX_SERIES + 6];
  PLFLT lwid[GD_PLOT_MAX_SERIES + 6];
  PLINT scol[GD_PLOT_MAX_SERIES + 6], snum[GD_PLOT_MAX_SERIES + 6];
  PLFLT ssc[GD_PLOT_MAX_SERIES + 6];
  const char* ltext[GD_PLOT_MAX_SERIES + 6];
  const char* lsym[GD_PLOT_MAX_SERIES + 6];
  int next = 0;
  nleg = 0;
  gdStatus st = ref ? draw_ref(xt) : GD_OK;
  if (ref && xt->ref_label) {
    ltext[nleg] = xt->ref_label;
    lopt[nleg] = PL_LEGEND_LINE;
    lcol[nleg] = COL_REF, lsty[nleg] = 1, lwid[nleg] = 9.0, scol[nleg] = COL_REF, snum[nleg] = 1, ssc[nleg] = 1.0;
    lsym[nleg] = "#(728)";
    nleg++;
  }
  for (int k = 0; k < p->nseries && st == GD_OK; k++) {
    const gdPlotSeries* s = &p->series[k];
    int c = s->color >= 0 && s->color < 10 ? s->color : next++ % 8;
    if (s->sd) {
      plscol0a(COL_BAND, palette[c][0], palette[c][1], palette[c][2], 0.22);
      plcol0(COL_BAND);
      st = draw_band(s);
    }
  }
  next = 0;
  for (int k = 0; k < p->nseries && st == GD_OK; k++) {
    const gdPlotSeries* s = &p->series[k];
    int c = s->color >= 0 && s->color < 10 ? s->color : next++ % 8;
    PLINT style = s->style == GD_LINE_DASHED ? 2 : s->style == GD_LINE_DOTTED ? 4 : 1;
    plcol0(COL_LINE0 + c);
    plwidth(2.0);
    pllsty(style);
    draw_runs(s->x, s->y, s->n, s->style);
    pllsty(1);
    if (s->label) {
      ltext[nleg] = s->label;
      lcol[nleg] = COL_LINE0 + c;
      lsty[nleg] = style;
      lwid[nleg] = 2.0;
      lopt[nleg] = s->style == GD_LINE_POINTS ? PL_LEGEND_SYMBOL : PL_LEGEND_LINE;
      scol[nleg] = COL_LINE0 + c;
      snum[nleg] = 1;
      ssc[nleg] = 1.0;
      lsym[nleg] = "#(728)";
      nleg++;
    }
  }

  /* vertical markers: dashed grey */
  if (st == GD_OK && p->vlines && p->nvlines > 0) {
    plcol0(COL_LINE0 + 8);
    plwidth(1.0);
    pllsty(3);
    for (int i = 0; i < p->nvlines; i++) {
      if (!isfinite(p->vlines[i])) continue;
      PLFLT vx[2] = {p->vlines[i], p->vlines[i]}, vy[2] = {y0, y1};
      plline(2, vx, vy);
    }
    pllsty(1);
    if (p->vlines_label) {
      ltext[nleg] = p->vlines_label;
      lcol[nleg] = COL_LINE0 + 8;
      lsty[nleg] = 3;
      lwid[nleg] = 1.0;
      lopt[nleg] = PL_LEGEND_LINE;
      scol[nleg] = COL_LINE0 + 8;
      snum[nleg] = 1;
      ssc[nleg] = 1.0;
      lsym[nleg] = "#(728)";
      nleg++;
    }
  }

  /* coloured markers, each in its own style */
  for (int i = 0; st == GD_OK && xt && xt->mark_x && i < xt->nmarks && nleg < GD_PLOT_MAX_SERIES + 4; i++) {
    if (!isfinite(xt->mark_x[i])) continue;
    int c = xt->mark_color && xt->mark_color[i] >= 0 && xt->mark_color[i] < 10 ? xt->mark_color[i] : 8;
    PLINT style = xt->mark_style && xt->mark_style[i] == GD_LINE_DASHED ? 2 : xt->mark_style && xt->mark_style[i] == GD_LINE_DOTTED ? 4 : 1;
    PLFLT vx[2] = {xt->mark_x[i], xt->mark_x[i]}, vy[2] = {y0, y1};
    plcol0(COL_LINE0 + c);
    plwidth(1.5);
    pllsty(style);
    plline(2, vx, vy);
    pllsty(1);
    if (xt->mark_label && xt->mark_label[i]) {
      ltext[nleg] = xt->mark_label[i];
      lcol[nleg] = COL_LINE0 + c, lsty[nleg] = style, lwid[nleg] = 1.5, lopt[nleg] = PL_LEGEND_LINE;
      scol[nleg] = COL_LINE0 + c, snum[nleg] = 1, ssc[nleg] = 1.0, lsym[nleg] = "#(728)";
      nleg++;
    }
  }

  /* legend under the x-axis label in two columns, on white with a frame */
  if (st == GD_OK && nleg > 0) {
    PLFLT lw, lh;
    PLINT tcol[GD_PLOT_MAX_SERIES + 6];
    for (int i = 0; i < nleg; i++) tcol[i] = COL_AXES;
    plcol0(COL_AXES);
    int ncol = nleg < 2 ? nleg : 2;
    pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
             PL_POSITION_OUTSIDE | PL_POSITION_BOTTOM, 0.0, legend_y, 0.05, COL_BG, COL_AXES, 1, (nleg + ncol - 1) / ncol, ncol,
             nleg, lopt, 1.0, 0.8, 1.8, 0.0, tcol,
             (const char* const*)ltext, NULL, NULL, NULL, NULL, lcol, lsty, lwid, scol, ssc, snum,
             (const char* const*)lsym);
  }
  return page_close(tmp, path, cur, st, err, err_sz);
}

gdStatus gd_plot_write_ex(const gdPlot* p, const gdPlotExtra* xt, const char* path, char* err, size_t err_sz) {
  return plot_lines(p, xt, path, NULL, err, err_sz);
}

gdStatus gdi_plot_cairo(const gdPlot* p, const gdPlotExtra* xt, cairo_t* cr, char* err, size_t err_sz) {
  GD_RETURN_IF(!cr, GD_ERR_ARG, err, err_sz, "plot: no cairo context");
  return plot_lines(p, xt, "PDF figure", cr, err, err_sz);
}

/* the bar chart b into the file path (cr NULL) or the cairo context cr */
static gdStatus plot_bars(const gdPlotBars* b, const char* path, cairo_t* cr, char* err, size_t err_sz) {
  GD_RETURN_IF(!b || !path || !b->value || !b->category || b->ncat < 1, GD_ERR_ARG, err, err_sz, "plot: no bar chart or path");
  GD_RETURN_IF(b->ngroups < 1 || b->ngroups > 4, GD_ERR_ARG, err, err_sz, "%s: a bar chart needs 1 to 4 groups", path);
  double top = isfinite(b->ref) ? b->ref : 0.0;
  int any = 0;
  for (int i = 0; i < b->ncat * b->ngroups; i++)
    if (isfinite(b->value[i])) top = fmax(top, b->value[i]), any = 1;
  GD_RETURN_IF(!any || !(top > 0), GD_ERR_ARG, err, err_sz, "%s: no positive finite value to plot", path);
  char tmp[4096];
  PLINT cur;
  int w, h;
  gdi_plot_bars_size(b, &w, &h);
  GD_TRY(page_open(path, cr, w, h, tmp, sizeof tmp, &cur, err, err_sz));
  plvpor(0.10, 0.96, 0.14, 0.88);
  plwind(0, b->ncat, 0, 1.15 * top);
  axes("", "bc", NULL, b->ylabel, b->title);
  double wbar = 0.8 / b->ngroups;
  for (int c = 0; c < b->ncat; c++) {
    plcol0(COL_AXES);
    plmtex("b", 1.5, (c + 0.5) / b->ncat, 0.5, b->category[c]);
    for (int g = 0; g < b->ngroups; g++) {
      double v = b->value[g * b->ncat + c];
      if (!isfinite(v)) continue;
      int col = b->group_color && b->group_color[g] >= 0 && b->group_color[g] < 10 ? b->group_color[g] : g;
      PLFLT x0 = c + 0.1 + g * wbar, x1 = x0 + 0.9 * wbar;
      PLFLT px[4] = {x0, x1, x1, x0}, py[4] = {0, 0, v, v};
      plcol0(COL_LINE0 + col);
      plfill(4, px, py);
      char lab[32];
      snprintf(lab, sizeof lab, "%.1f", v);
      plcol0(COL_AXES);
      plptex(0.5 * (x0 + x1), v + 0.035 * top, 1, 0, 0.5, lab);
    }
  }
  if (isfinite(b->ref)) {
    PLFLT rx[2] = {0, b->ncat}, ry[2] = {b->ref, b->ref};
    plcol0(COL_LINE0 + 8);
    pllsty(2);
    plline(2, rx, ry);
    pllsty(1);
  }
  /* legend: the groups, then the reference line */
  PLINT opt[5], col[5], tcol[5], sty[5], bpat[5];
  PLFLT wid[5], bsc[5], bwid[5];
  const char* text[5];
  int n = 0;
  for (int g = 0; g < b->ngroups; g++) {
    /* a group without any bar (e.g. a side the trial lacks) stays out of the legend */
    int bars = 0;
    for (int c = 0; c < b->ncat; c++) bars += isfinite(b->value[g * b->ncat + c]) != 0;
    if (!bars) continue;
    int cg = b->group_color && b->group_color[g] >= 0 && b->group_color[g] < 10 ? b->group_color[g] : g;
    opt[n] = PL_LEGEND_COLOR_BOX, col[n] = COL_LINE0 + cg, tcol[n] = COL_AXES, sty[n] = 1, wid[n] = 1;
    bpat[n] = 0, bsc[n] = 0.8, bwid[n] = 1;
    text[n] = b->group && b->group[g] ? b->group[g] : "";
    n++;
  }
  if (isfinite(b->ref) && b->ref_label) {
    opt[n] = PL_LEGEND_LINE, col[n] = COL_LINE0 + 8, tcol[n] = COL_AXES, sty[n] = 2, wid[n] = 1;
    bpat[n] = 0, bsc[n] = 0.8, bwid[n] = 1, text[n] = b->ref_label;
    n++;
  }
  PLFLT lw, lh;
  pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_INSIDE | PL_POSITION_TOP | PL_POSITION_LEFT,
           0.01, 0.01, 0.08, COL_BG, COL_AXES, 1, 0, 0, n, opt, 1.0, 0.8, 1.8, 0.0, tcol, (const char* const*)text, col,
           bpat, bsc, bwid, col, sty, wid, NULL, NULL, NULL, NULL);
  return page_close(tmp, path, cur, GD_OK, err, err_sz);
}

gdStatus gd_plot_bars(const gdPlotBars* b, const char* path, char* err, size_t err_sz) {
  return plot_bars(b, path, NULL, err, err_sz);
}

gdStatus gdi_plot_bars_cairo(const gdPlotBars* b, cairo_t* cr, char* err, size_t err_sz) {
  GD_RETURN_IF(!cr, GD_ERR_ARG, err, err_sz, "plot: no cairo context");
  return plot_bars(b, "PDF figure", cr, err, err_sz);
}
