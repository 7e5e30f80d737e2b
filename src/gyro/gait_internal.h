/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn (private): the gyroscope pipeline of gait.c over a recording that
 * is not held in memory (gait_stream.c reads a CSV again for each pass). */
#ifndef GAITDYN_GAIT_INTERNAL_H
#define GAITDYN_GAIT_INTERNAL_H

#include "gaitdyn/gyro/gait.h"

/* Where the full-rate rates come from when gdGaitInput.gyro is not set: the
 * steps of gd_gait_analyze that read them, each done by the source with the
 * same arithmetic in the same order, so the result is the same bit for bit. */
typedef struct gdiGaitSource {
  void* user;
  int has[2][GD_NSEG]; /* [side][segment]: measured (gdGaitInput.naxes gives the axes) */
  /* the still-window bias of every sensor on a leg with a shank or foot
   * (gdi_imu_bias_stationary: r->sensor[][].bias, n_still, bias_method), the
   * rates known finite; a status as gd_gait_analyze's */
  gdStatus (*stats)(void* user, gdGaitResult* r, const gdImuSettings* is);
  /* sensor (side, seg) block-averaged by k as gait.c decimates it for the
   * axes (the chunks of gdi_gait_axis_chunks), into out; returns the blocks */
  size_t (*decimated)(void* user, int side, int seg, double* out, size_t k, double rate_d);
  /* every shank's and foot's sagittal rate into r->w (allocated; axes and
   * biases set), as gd_imu_project */
  gdStatus (*rates)(void* user, gdGaitResult* r);
  /* the thighs' sagittal rates into r->w, and the net rotation of every
   * stride r->st into r->net_rot with its GD_STRIDE_TURN flag and r->n_turn,
   * as gd_temporal_turns on gdi_gait_turn_segment's sensor (NaN: none) */
  gdStatus (*thighs_and_turns)(void* user, gdGaitResult* r, const gdTemporalSettings* ts);
} gdiGaitSource;

/* gd_gait_analyze_acc with the rates from src (NULL: in->gyro; else
 * in->gyro is not read, and acc must be NULL). GD_ERR_UNSUPPORTED: a sensor
 * without still windows (its periodic bias needs the rates in memory). */
gdStatus gdi_gait_analyze_src(gdGaitResult* r, const gdGaitInput* in, const gdiGaitSource* src, const gdGaitAcc* acc,
                              const gdGaitSettings* s);

/* the blocks of nd (decimated to rate_d Hz) the axis estimates use: chunk c
 * of the returned count is blocks [c·gap, c·gap + clen) */
size_t gdi_gait_axis_chunks(size_t nd, double rate_d, size_t* gap, size_t* clen);

/* the sensor whose rate gives a stride's net rotation on leg side: the
 * 3-axis shank, else the 3-axis foot; -1: none */
int gdi_gait_turn_segment(const gdGaitInput* in, int side);

#endif
