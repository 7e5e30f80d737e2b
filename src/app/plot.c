/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: figures through PLplot (report layer).
 *
 * PLplot's cairo drivers (pngcairo, svgcairo, pdfcairo) give antialiased
 * figures with UTF-8 text. Each call opens its own PLplot stream, draws on a
 * white page with a light grid, black axes and a colour-blind-safe palette
 * (Okabe-Ito), and closes the stream. */
#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "gaitdyn/app/plot.h"
#include "core/internal.h"

/* Okabe-Ito colours, then two greys */
static const int palette[10][3] = {
  {0, 114, 178}, {213, 94, 0}, {0, 158, 115}, {204, 121, 167}, {230, 159, 0},
  {86, 180, 233}, {240, 228, 66}, {0, 0, 0}, {120, 120, 120}, {180, 180, 180},
};

/* palette slots in PLplot's cmap0: 0 background, 1 axes, 2 grid, 3.. lines */
enum { COL_BG = 0, COL_AXES = 1, COL_GRID = 2, COL_BAND = 3, COL_LINE0 = 4 };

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

/* draw the finite runs of (x, y) as polylines, or as points */
static void draw_runs(const double* x, const double* y, size_t n, gdLineStyle style) {
  size_t i = 0;
  while (i < n) {
    while (i < n && !(isfinite(x[i]) && isfinite(y[i]))) i++;
    size_t j = i;
    while (j < n && isfinite(x[j]) && isfinite(y[j])) j++;
    if (j > i) {
      if (style == GD_LINE_POINTS)
        plpoin((PLINT)(j - i), x + i, y + i, 17);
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

gdStatus gd_plot_write(const gdPlot* p, const char* path, char* err, size_t err_sz) {
  GD_RETURN_IF(!p || !path, GD_ERR_ARG, err, err_sz, "plot: no description or path");
  const char* dev = device_for(path);
  GD_RETURN_IF(!dev, GD_ERR_ARG, err, err_sz, "%s: unknown figure format (expected .png, .svg or .pdf)", path);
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
  GD_RETURN_IF(!(x1 >= x0) || !(y1 >= y0), GD_ERR_ARG, err, err_sz, "%s: no finite data to plot", path);
  if (isfinite(p->xmin)) x0 = p->xmin;
  if (isfinite(p->xmax)) x1 = p->xmax;
  if (isfinite(p->ymin)) y0 = p->ymin;
  if (isfinite(p->ymax)) y1 = p->ymax;
  if (x1 - x0 <= 0) x0 -= 0.5, x1 += 0.5;
  double dy = y1 - y0 > 0 ? y1 - y0 : fmax(fabs(y0), 1.0);
  if (!isfinite(p->ymin)) y0 -= 0.06 * dy;
  if (!isfinite(p->ymax)) y1 += 0.06 * dy;

  /* temporary file beside the target, renamed at the end */
  char tmp[4096];
  int nt = snprintf(tmp, sizeof tmp, "%s.tmp%ld%s", path, (long)getpid(), strrchr(path, '.'));
  GD_RETURN_IF(nt < 0 || (size_t)nt >= sizeof tmp, GD_ERR_ARG, err, err_sz, "%s: path too long", path);
  FILE* probe = fopen(tmp, "wb");
  GD_RETURN_IF(!probe, GD_ERR_IO, err, err_sz, "%s: cannot write the figure", path);
  fclose(probe);

  /* a fresh stream with a white page */
  PLINT cur, strm;
  plgstrm(&cur);
  plmkstrm(&strm);
  plsdev(dev);
  plsfnam(tmp);
  int w = p->width_px > 0 ? p->width_px : 900, h = p->height_px > 0 ? p->height_px : 560;
  plspage(0, 0, w, h, 0, 0);
  plscmap0n(16);
  plscol0(COL_BG, 255, 255, 255);
  plscol0(COL_AXES, 0, 0, 0);
  plscol0(COL_GRID, 225, 225, 225);
  for (int c = 0; c < 10 && COL_LINE0 + c < 16; c++)
    plscol0(COL_LINE0 + c, palette[c][0], palette[c][1], palette[c][2]);
  plinit();
  pladv(0);
  plschr(0, 1.0);

  /* viewport and grid, then black axes with labels */
  plvpor(0.10, 0.96, 0.12, 0.90);
  plwind(x0, x1, y0, y1);
  plcol0(COL_GRID);
  plwidth(0.5);
  plbox("g", 0, 0, "g", 0, 0);
  plcol0(COL_AXES);
  plwidth(1.0);
  plbox("bcnst", 0, 0, "bcnstv", 0, 0);
  pllab(p->xlabel ? p->xlabel : "", p->ylabel ? p->ylabel : "", p->title ? p->title : "");

  /* bands first (translucent), then the lines */
  PLINT lcol[GD_PLOT_MAX_SERIES + 1], lsty[GD_PLOT_MAX_SERIES + 1], lopt[GD_PLOT_MAX_SERIES + 1];
  PLFLT lwid[GD_PLOT_MAX_SERIES + 1];
  PLINT scol[GD_PLOT_MAX_SERIES + 1], snum[GD_PLOT_MAX_SERIES + 1];
  PLFLT ssc[GD_PLOT_MAX_SERIES + 1];
  const char* ltext[GD_PLOT_MAX_SERIES + 1];
  const char* lsym[GD_PLOT_MAX_SERIES + 1];
  int nleg = 0, next = 0;
  gdStatus st = GD_OK;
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

  /* legend inside the top right corner, on white with a frame */
  if (st == GD_OK && nleg > 0) {
    PLFLT lw, lh;
    plcol0(COL_AXES);
    pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_INSIDE | PL_POSITION_TOP | PL_POSITION_RIGHT,
             0.01, 0.01, 0.08, COL_BG, COL_AXES, 1, 0, 0, nleg, lopt, 1.0, 0.8, 1.8, 0.0, lcol,
             (const char* const*)ltext, NULL, NULL, NULL, NULL, lcol, lsty, lwid, scol, ssc, snum,
             (const char* const*)lsym);
  }
  plend1();
  plsstrm(cur);

  if (st != GD_OK) {
    remove(tmp);
    return gdi_errf(err, err_sz, st, "%s: %s", path, gd_status_str(st));
  }
  if (rename(tmp, path) != 0) {
    remove(tmp);
    return gdi_errf(err, err_sz, GD_ERR_IO, "%s: cannot write the figure", path);
  }
  return GD_OK;
}
