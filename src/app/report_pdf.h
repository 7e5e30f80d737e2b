/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the report as a PDF document (app layer, private; report_pdf.c).
 *
 * report.c feeds the document in reading order: headings, paragraphs,
 * key/value rows, tables and figures. The pages are A4 portrait (595.28 x 841.89 pt),
 * laid out top to bottom with cairo and pango: text wraps to the column,
 * a heading is never left alone at the foot of a page, a figure and its
 * caption are never split, a table's header is repeated on every page it
 * runs over, each page carries "title — page N of M". The
 * figures are drawn by PLplot's extcairo driver into the page (vector lines,
 * real text). The file is written atomically: nothing is left at the path
 * when the document is abandoned or fails. */
#ifndef GAITDYN_REPORT_PDF_H
#define GAITDYN_REPORT_PDF_H

#include <stddef.h>

#include "gaitdyn/app/plot.h"

typedef struct gdiPdf gdiPdf;

/* start the document that will be written to path */
gdStatus gdi_pdf_open(gdiPdf** out, const char* path, const char* title, char* err, size_t err_sz);

/* a section heading, a paragraph (small: nonzero for the grey note style) */
void gdi_pdf_heading(gdiPdf* d, const char* text);
void gdi_pdf_text(gdiPdf* d, const char* text, int small);

/* one row of a two-column key/value table */
void gdi_pdf_row(gdiPdf* d, const char* key, const char* value);

/* a table of nrows rows of ncols text cells (cell[r * ncols + c]) under the
 * header labels head[ncols] (they wrap between words): each column as wide
 * as its widest cell; columns that do not fit across the page continue in a
 * further block that repeats column 0 (the row's key); rows run on over
 * pages, the header repeated at the top of each; a narrow table runs in up
 * to three stripes side by side, each under its own header */
void gdi_pdf_table(gdiPdf* d, const char* const* head, size_t ncols, const char* const* cell, size_t nrows);

/* a figure (curves p with extras xt, or the bar chart b when p is NULL),
 * 92 % of the column wide, with "Figure N. caption" under it and the section
 * heading (NULL: none) over it on the same page */
gdStatus gdi_pdf_figure(gdiPdf* d, const char* heading, const gdPlot* p, const gdPlotExtra* xt, const gdPlotBars* b,
                        const char* caption, char* err, size_t err_sz);

/* record a failure of the caller's (e.g. out of memory): the document is
 * then abandoned at close */
void gdi_pdf_fail(gdiPdf* d, gdStatus st);

/* st GD_OK: finish the pages and move the file into place; otherwise (or
 * when that fails) remove everything. Frees d; returns the final status. */
gdStatus gdi_pdf_close(gdiPdf* d, gdStatus st, char* err, size_t err_sz);

#endif /* GAITDYN_REPORT_PDF_H */
