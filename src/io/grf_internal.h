/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn io: what the ground reaction force readers share (never installed).
 *
 * A reader finds, for each foot, the column sets of the wrenches applied to
 * it (force, point of application, optional torque or free moment) and hands
 * them to gdi_grf_build, which checks the time base and the values and makes
 * the foot's gdGrf: the wrenches added and reduced to a force at the centre
 * of pressure on the ground plane plus a moment about the vertical. */
#ifndef GAITDYN_GRF_INTERNAL_H
#define GAITDYN_GRF_INTERNAL_H

#include "gaitdyn/io/grf_read.h"
#include "io_internal.h"

/* the columns of one wrench in a table; -1: absent, read as 0 (the vertical
 * force column is required). A moment about the lab origin is a wrench with
 * no point columns (the origin) and that moment as its torque. */
typedef struct gdiWrench {
  long f[3];      /* force x, y, z, lab frame */
  long p[3];      /* point of application x, y, z */
  long m[3];      /* torque x, y, z (OpenSim torque_identifier, or a moment about the origin) */
  long fm;        /* free moment about the vertical through p */
  double f_scale; /* factor taking the force columns to N */
  double p_scale; /* factor taking the point columns to m */
  double m_scale; /* factor taking the torque and free moment columns to N·m */
} gdiWrench;

/* an empty wrench (every column -1, scales 1) */
void gdi_wrench_init(gdiWrench* w);

/* Build one foot from nw wrenches of table t (time in column time_col):
 * up the lab vertical, a wrench counting where its vertical force exceeds
 * threshold. out receives the series (side, up_axis and source set); on error
 * it is left empty. Messages name t->source, the line and the column. */
gdStatus gdi_grf_build(const gdTable* t, size_t time_col, const gdiWrench* w, size_t nw, int up,
                       double threshold, int side, const char* source, gdGrf* out, char* err,
                       size_t err_sz);

/* the axis with the largest sum of |force| over the wrenches (2 when none) */
int gdi_grf_guess_up(const gdTable* t, const gdiWrench* w, size_t nw);

/* check the options (NULL: defaults) into *o: GD_ERR_ARG naming the field */
gdStatus gdi_grf_options(const gdGrfOptions* in, gdGrfOptions* o, char* err, size_t err_sz);

/* empty both feet (n 0, side -1) */
void gdi_grf_feet_clear(gdGrf feet[2]);

#endif
