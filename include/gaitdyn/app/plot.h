/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: figures (PNG, SVG, PDF) through PLplot's cairo drivers.
 *
 * A gdPlot describes one figure: labelled axes with units, a title, line
 * series with optional ±SD bands, vertical markers (events) and a legend, on
 * a white background. gd_plot_write() renders it to a file whose extension
 * picks the format (.png, .svg, .pdf); the file is written under a temporary
 * name and renamed on success, so no partial figure is left behind. */
#ifndef GAITDYN_PLOT_H
#define GAITDYN_PLOT_H

#include <stddef.h>

#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GD_PLOT_MAX_SERIES 12

typedef enum gdLineStyle { GD_LINE_SOLID = 0, GD_LINE_DASHED, GD_LINE_DOTTED, GD_LINE_POINTS } gdLineStyle;

/* One curve. NaN samples break the line. */
typedef struct gdPlotSeries {
  const double* x;   /* abscissa (n) */
  const double* y;   /* ordinate (n) */
  const double* sd;  /* optional ±sd band around y (n), NULL = none */
  size_t n;          /* number of samples */
  const char* label; /* legend text, NULL = not in the legend */
  gdLineStyle style; /* line style */
  int color;         /* palette index 0..9 (-1 = next in turn) */
} gdPlotSeries;

/* One figure. Ranges set to NaN are chosen from the data. */
typedef struct gdPlot {
  const char* title;  /* figure title (may be NULL) */
  const char* xlabel; /* x-axis label with units, e.g. "gait cycle (%)" */
  const char* ylabel; /* y-axis label with units, e.g. "knee torque (N·m)" */
  const gdPlotSeries* series;
  int nseries;        /* 1..GD_PLOT_MAX_SERIES */
  double xmin, xmax, ymin, ymax; /* axis ranges, NaN = automatic */
  const double* vlines; /* x positions of vertical markers (may be NULL) */
  int nvlines;
  const char* vlines_label; /* legend text of the markers (may be NULL) */
  int width_px, height_px;  /* size; 0 = 900 x 560 */
} gdPlot;

/* What gd_plot_write_ex() adds to a figure: a reference band drawn in grey
 * behind every series (e.g. a normative mean ± 1 SD), and vertical markers
 * each with its own colour and style (e.g. each side's mean toe-off). */
typedef struct gdPlotExtra {
  const double* ref_x;  /* abscissa of the reference band (ref_n), NULL = none */
  const double* ref_lo; /* its lower and upper edges (ref_n) */
  const double* ref_hi;
  size_t ref_n;
  const char* ref_label; /* legend text of the band (may be NULL) */
  const double* mark_x;  /* x of the markers (nmarks) */
  const int* mark_color; /* palette index of each (nmarks) */
  const gdLineStyle* mark_style; /* line style of each (nmarks) */
  const char* const* mark_label; /* legend text of each (nmarks; entries may be NULL) */
  int nmarks;
} gdPlotExtra;

/* A grouped bar chart: ncat categories (e.g. hip, knee, ankle, GPS), one
 * bar per group in each (e.g. left, right); value[g * ncat + c], NaN = no bar. */
typedef struct gdPlotBars {
  const char* title;
  const char* ylabel;
  const char* const* category; /* ncat labels under the groups of bars */
  int ncat;
  const char* const* group;    /* ngroups legend labels */
  const int* group_color;      /* palette index per group */
  int ngroups;                 /* 1..4 */
  const double* value;
  double ref;                  /* a horizontal reference line (NaN = none) */
  const char* ref_label;
  int width_px, height_px;     /* 0 = 900 x 420 */
} gdPlotBars;

/* Render p to path (.png, .svg or .pdf). GD_ERR_ARG for a bad description
 * (no series, no finite data, unknown extension), GD_ERR_IO when the file
 * cannot be written. Not thread-safe (PLplot has global state). */
GD_API gdStatus gd_plot_write(const gdPlot* p, const char* path, char* err, size_t err_sz);

/* gd_plot_write() with a reference band and coloured markers (x NULL = none). */
GD_API gdStatus gd_plot_write_ex(const gdPlot* p, const gdPlotExtra* x, const char* path, char* err, size_t err_sz);

/* Render a grouped bar chart to path (.png, .svg or .pdf); GD_ERR_ARG when
 * it has no finite value or more than 4 groups, GD_ERR_IO when the file
 * cannot be written. */
GD_API gdStatus gd_plot_bars(const gdPlotBars* b, const char* path, char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_PLOT_H */
