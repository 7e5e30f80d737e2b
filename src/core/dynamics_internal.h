/* SPDX-License-Identifier: MIT */
/* gaitdyn internals of the dynamics files: the RK4 step that takes the
 * sines and cosines of its start state from the caller and hands back those
 * of its end state, so a loop that also needs them (the swing simulation:
 * toe clearance, leg geometry) evaluates them once per state. Never
 * installed. */
#ifndef GAITDYN_DYNAMICS_INTERNAL_H
#define GAITDYN_DYNAMICS_INTERNAL_H

#include "gaitdyn/core/dynamics.h"
#include "inline_internal.h"
#include "trig_internal.h"

/* sc = [sin θt, cos θt, sin θs, cos θs] of q = [θt, θs] */
static inline void gdi_sincos_q(const double q[2], double sc[4]) {
  gdi_sincos(q[0], &sc[0], &sc[1]);
  gdi_sincos(q[1], &sc[2], &sc[3]);
}

/* gd_integrate_rk4 (same contract and results) with sc = gdi_sincos_q(d->q)
 * given; on GD_OK, sc_end (nullable; may be sc) receives the sines and
 * cosines of the new q: gdi_sincos_q, or with sc_end_rotate those of sc
 * rotated by the step's Δq as in stages 2-4 (about 0.5 ulp per rotation: a
 * caller that chains rotated values re-anchors them with gdi_sincos_q every
 * few steps). beta_sc (nullable: computed) = gdi_sincos of the damper's β. */
gdStatus gdi_integrate_rk4_sc(const gdModel* m, gdData* d, double dt, const double sc[4],
                              double sc_end[4], const double beta_sc[2], int sc_end_rotate);

#endif
