/* SPDX-License-Identifier: MIT */
/* gaitdyn internals of the controller files: libm calls and literals in the
 * precision of gdReal (float with GD_USE_SINGLE), so a float build never
 * promotes to double; the leg geometry and the torque limiter shared (and
 * inlined) between the public functions and the controller step. Never
 * installed. */
#ifndef GAITDYN_CONTROL_INTERNAL_H
#define GAITDYN_CONTROL_INTERNAL_H

#include <math.h>

#include "gaitdyn/core/control.h"
#include "gaitdyn/core/types.h"
#include "inline_internal.h"
#ifndef GD_USE_SINGLE
#include "trig_internal.h"
#endif

#ifdef GD_USE_SINGLE
#define GDI_SQRT sqrtf
#define GDI_SIN sinf
#define GDI_COS cosf
#define GDI_ATAN2 atan2f
#define GDI_FABS fabsf
#else
#define GDI_SQRT sqrt
#define GDI_SIN sin
#define GDI_COS cos
#define GDI_ATAN2 gdi_atan2
#define GDI_FABS fabs
#endif

/* a literal in gdReal precision */
#define GDI_R(x) ((gdReal)(x))
#define GDI_PI_2 GDI_R(GD_PI / 2)
#define GDI_DEG GDI_R(GD_DEG) /* rad per degree */

/* finite test in both precisions (NaN and ±Inf give x − x = NaN) */
#define GDI_FINITE(x) ((x) - (x) == (x) - (x))

/* sin and cos of x in gdReal: the inlined kernel of trig_internal.h in
 * double, libm in float */
static GDI_ALWAYS_INLINE void gdi_ctrl_sincos(gdReal x, gdReal* s, gdReal* c) {
#ifdef GD_USE_SINGLE
  *s = sinf(x);
  *c = cosf(x);
#else
  gdi_sincos(x, s, c);
#endif
}

/* φ = atan2(ls sin θk, lt + ls cos θk), the angle at the hip of the
 * hip-knee-ankle triangle, from sk = sin θk, ck = cos θk. By the tangent
 * rule of that triangle (sides ls, lt opposite the angles at the hip and at
 * the ankle, which sum to θk),
 *     φ = θk/2 + atan(κ tan(θk/2)),   κ = (ls − lt)/(ls + lt),
 * equal to the atan2 form for |θk| < π, with tan(θk/2) = sk/(1 + ck). For
 * |θk| <= 2.5 rad and |u| = |κ tan(θk/2)| <= 1/16 atan u is its Taylor
 * series to u^13 (truncation below 1e-18 relative); otherwise atan2. With
 * the default lengths (0.45, 0.43 m, κ = −0.023) the series covers knee
 * angles up to 2.44 rad (140°), with Winter's 1.75 m leg (κ = 0.002) up to
 * 2.5 rad. */
static inline gdReal gdi_leg_phi(gdReal lt, gdReal ls, gdReal theta_k, gdReal sk, gdReal ck) {
  if (GDI_FABS(theta_k) <= GDI_R(2.5)) {
    const gdReal u = (ls - lt) * sk / ((ls + lt) * (GDI_R(1.0) + ck));
    if (GDI_FABS(u) <= GDI_R(0.0625)) {
      const gdReal z = u * u;
      return GDI_R(0.5) * theta_k +
             (u + u * z *
                      (GDI_R(-0x1.5555555555555p-2) +
                       z * (GDI_R(0x1.999999999999ap-3) +
                            z * (GDI_R(-0x1.2492492492492p-3) +
                                 z * (GDI_R(0x1.c71c71c71c71cp-4) +
                                      z * (GDI_R(-0x1.745d1745d1746p-4) +
                                           z * GDI_R(0x1.3b13b13b13b14p-4)))))));
    }
  }
  return GDI_ATAN2(ls * sk, lt + ls * ck);
}

/* leg geometry of control.h (shared by gd_ctrl_leg and the step, inlined) */
static inline void gdi_ctrl_leg(gdReal lt, gdReal ls, gdReal theta_t, gdReal rate_t,
                                gdReal theta_k, gdReal rate_k, gdReal* length, gdReal* alpha,
                                gdReal* alpha_rate) {
  /* hip-knee-ankle triangle (docs/paper-errata.md §3) */
  gdReal sk, ck;
  gdi_ctrl_sincos(theta_k, &sk, &ck);
  const gdReal L2 = lt * lt + ls * ls + GDI_R(2.0) * lt * ls * ck;
  const gdReal phi = gdi_leg_phi(lt, ls, theta_k, sk, ck);
  /* leg angle from the horizontal (item 4) and its analytic rate */
  *length = GDI_SQRT(L2);
  *alpha = GDI_PI_2 - theta_t + phi;
  *alpha_rate = -rate_t + ls * (ls + lt * ck) / L2 * rate_k;
}

/* gd_ctrl_step with the sample's leg geometry leg = [L, α, α̇] (gd_ctrl_leg)
 * given by a caller that has it already (the swing simulation, from the
 * sines and cosines it shares with its RK4 step) */
#ifdef GD_USE_SINGLE
#define gdi_ctrl_step_leg gdi_ctrlf_step_leg /* beside the double library in tests */
#endif
gdStatus gdi_ctrl_step_leg(gdController* c, const gdCtrlSample* in, gdCtrlCommand* out,
                           const gdReal leg[3]);

/* the limiter of gd_pdtrack_limit (shared with the controller step, inlined):
 * clip to ±torque_max, then slew to at most dtau_max from the last output */
static inline gdReal gdi_pdtrack_limit(gdPdTrack* p, gdReal tau) {
  unsigned sat = 0u;
  if (!GDI_FINITE(tau)) {
    p->saturated = 0u;
    return p->tau;
  }
  if (tau > p->torque_max) tau = p->torque_max, sat |= GD_SAT_TORQUE;
  if (tau < -p->torque_max) tau = -p->torque_max, sat |= GD_SAT_TORQUE;
  if (p->started) {
    const gdReal hi = p->tau + p->dtau_max, lo = p->tau - p->dtau_max;
    if (tau > hi) tau = hi, sat |= GD_SAT_RATE;
    if (tau < lo) tau = lo, sat |= GD_SAT_RATE;
  }
  p->started = 1;
  p->saturated = sat;
  p->tau = tau;
  return tau;
}

#endif
