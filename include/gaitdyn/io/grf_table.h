/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: ground reaction forces from table columns: the
 * GaitAnalysisToolKit layout (FP<k>.ForX, FP<k>.ForY[, FP<k>.ForZ],
 * FP<k>.MomZ[, FP<k>.MomX, FP<k>.MomY] beside the markers, e.g. rawdata.txt)
 * and, generally, any CSV/table with named force and COP (or moment)
 * columns.
 *
 * Moment about the lab origin -> centre of pressure (docs/kinetics.md §2).
 * With y up and the plate surface at y = h (GTK: h = 0), a force F applied
 * at the COP r = (x, h, z) plus a free moment T about the vertical has the
 * moment about the origin M = r × F + (0, T, 0):
 *     Mx = h Fz − z Fy,   My = z Fx − x Fz + T,   Mz = x Fy − h Fx
 * hence
 *     x = (Mz + h Fx) / Fy,   z = (h Fz − Mx) / Fy,   T = My − z Fx + x Fz.
 * The 2-D layout (no ForZ/MomX/MomY) gives x = Mz / Fy (h = 0, z = 0) and no
 * free moment: in the sagittal plane F at (x, 0) has exactly the moment Mz
 * about the origin, so nothing is lost. Where Fy <= threshold the foot is
 * unloaded: force 0, COP NaN (grf.h). The reduction itself is the one every
 * GRF reader shares (src/io/grf_build.c): the wrench is kept exactly.
 *
 * Time: the table's time column (time_s, time, TimeStamp, Time) must be
 * uniform within 1 %; rate_hz and t0 come from it. */
#ifndef GAITDYN_GRF_TABLE_H
#define GAITDYN_GRF_TABLE_H

#include <stddef.h>

#include "gaitdyn/core/types.h"
#include "gaitdyn/io/grf.h"
#include "gaitdyn/io/io.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Column names of one foot's force in a table; NULL = absent. Either the
 * COP columns or the moment-about-origin columns must be given (COP wins).
 * Units from the name suffixes (gd_unit_from_name: _N, _m/_mm/_cm, _Nm);
 * no suffix = SI. Absent force/COP/moment components are 0. */
typedef struct gdGrfColumns {
  const char* force[3];    /* Fx, Fy, Fz (Fz NULL for a sagittal 2-D table) */
  const char* cop[3];      /* COP x, y, z (all NULL: from the moments) */
  const char* moment[3];   /* moment about the lab origin Mx, My, Mz (2-D: only Mz) */
  const char* free_moment; /* free moment about the vertical through the COP (with cop), or NULL */
  int up_axis;             /* lab vertical: 0 x, 1 y, 2 z (GTK and OpenSim: 1) */
  double threshold_N;      /* N, unloaded at or below this vertical force (>= 0) */
  int side;                /* 0 right, 1 left, -1 not assigned */
} gdGrfColumns;

/* The GRF of one foot from the columns c of t (the reduction to the COP is
 * the one of every GRF reader, grf_read.h). g is zeroed first and owns its
 * arrays on success (gd_grf_free). Errors name the column and the table's
 * source: GD_ERR_ARG, GD_ERR_FORMAT (a named column or the time column
 * missing; time not uniform), GD_ERR_UNITS (a unit suffix of another
 * quantity), GD_ERR_NONFINITE (a NaN force, or NaN COP/moment where the
 * foot is loaded), GD_ERR_NOMEM. source names the result (nullable). */
GD_API gdStatus gd_grf_from_columns(gdGrf* g, const gdTable* t, const gdGrfColumns* c, const char* source,
                                    char* err, size_t err_sz);

/* Force plates of the GTK layout present in t: writes up to max plate
 * numbers k (ascending) that have FP<k>.ForX, FP<k>.ForY and FP<k>.MomZ,
 * returns how many there are (may exceed max). */
GD_API int gd_grf_gtk_plates(const gdTable* t, int* plates, int max);

/* The GRF of plate k of the GTK layout (k <= 0: the only plate present;
 * GD_ERR_ARG when there are several). Uses ForZ/MomX/MomY when all three
 * exist (3-D formulas above), else the 2-D form. Lab frame y up, h = 0,
 * threshold_N as gdGrfColumns; side -1; source "FP<k>". Errors as
 * gd_grf_from_columns, GD_ERR_NODATA when t has no such plate. */
GD_API gdStatus gd_grf_from_gtk(gdGrf* g, const gdTable* t, int plate, double threshold_N, char* err,
                                size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_GRF_TABLE_H */
