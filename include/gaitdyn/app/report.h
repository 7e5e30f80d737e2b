/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: reports of an analysis results directory.
 *
 * `gaitdyn analyze` writes a results directory (layout in docs/results.md):
 *   summary.json     what was analysed, with which model, summary figures
 *   cycle.csv        quantities normalised to 101 points of the gait cycle,
 *                    mean and SD across strides: gait_cycle_pct and
 *                    [left_|right_]<quantity>_mean_<unit>, ..._sd_<unit>
 *   timeseries.csv   the per-sample results (time_s, angles, torques, ...)
 *   events.csv       time_s, side, event (HS, TO, MS)
 *   strides.csv      one row per stride
 *   actuator.csv     demand per walking speed (optional)
 * gd_report_html() turns it into figures (PNG, SVG or PDF, in DIR/figures)
 * and one self-contained HTML page (figures embedded) with the tables;
 * gd_report() writes that page, or an A4 PDF document when the output path
 * ends in .pdf (docs/report.md, "The PDF report"). */
#ifndef GAITDYN_REPORT_H
#define GAITDYN_REPORT_H

#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Report options. Start from gd_report_default_options. */
typedef struct gdReportOptions {
  const char* title;      /* page title; NULL: "gaitdyn report" */
  const char* figure_ext; /* extension of the separate figure files: "png", "svg" or "pdf" */
  int max_table_rows;     /* rows shown per table (0 = all) */
} gdReportOptions;

/* {NULL, "png", 200} */
GD_API extern const gdReportOptions gd_report_default_options;

/* Make the figures of results directory dir into dir/figures and write the
 * HTML page to html_path (atomically). A directory without any known results
 * file gives GD_ERR_NODATA; a malformed file GD_ERR_FORMAT naming it.
 * *nfigures (nullable) receives the number of figures made. */
GD_API gdStatus gd_report_html(const char* dir, const char* html_path, const gdReportOptions* opt,
                               int* nfigures, char* err, size_t err_sz);

/* As gd_report_html(), but the extension of out_path chooses the format: a
 * path ending in ".pdf" gets an A4 PDF (title, trial, normative reference,
 * key results, the figures as vector graphics with their captions, the
 * strides, actuator-demand and events tables (up to max_table_rows rows
 * each, headers repeated on every page), page numbers), any other the HTML
 * page. Written atomically: on error nothing
 * is left at out_path. */
GD_API gdStatus gd_report(const char* dir, const char* out_path, const gdReportOptions* opt, int* nfigures,
                          char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_REPORT_H */
