/* SPDX-License-Identifier: MIT */
/* gaitdyn: low-level PD tracker with torque and torque-rate limits.
 *
 * τ = kp (θref − θ) + kd (θ̇ref − θ̇) + τff, clipped to ±torque_max and then
 * slew-limited to rate_max/sample_rate per step. Per-sample core: no heap,
 * no I/O, constant cost. */
#include "gaitdyn/core/control.h"

#include "control_internal.h"

const gdPdTrackSettings gd_pdtrack_default_settings = {
    .kp = GDI_R(100.0),          /* N·m/rad */
    .kd = GDI_R(2.0),            /* N·m·s/rad */
    .torque_max = GDI_R(100.0),  /* N·m */
    .rate_max = GDI_R(20000.0),  /* N·m/s */
    .sample_rate = GDI_R(1000.0) /* Hz */
};

/* a setting must be finite and >= 0 */
static int bad_nonneg(gdReal x) { return !GDI_FINITE(x) || x < GDI_R(0.0); }

gdStatus gd_pdtrack_init(gdPdTrack* p, const gdPdTrackSettings* s) {
  if (!p || !s) return GD_ERR_ARG;
  if (bad_nonneg(s->kp) || bad_nonneg(s->kd) || bad_nonneg(s->torque_max) ||
      bad_nonneg(s->rate_max) || !GDI_FINITE(s->sample_rate) || s->sample_rate <= GDI_R(0.0))
    return GD_ERR_ARG;
  /* a zero limit means "off": an unreachable bound */
  p->kp = s->kp;
  p->kd = s->kd;
  p->torque_max = s->torque_max > GDI_R(0.0) ? s->torque_max : GDI_R(1e30);
  p->dtau_max = s->rate_max > GDI_R(0.0) ? s->rate_max / s->sample_rate : GDI_R(1e30);
  p->tau = GDI_R(0.0);
  p->saturated = 0u;
  p->started = 0;
  return GD_OK;
}

gdReal gd_pdtrack_limit(gdPdTrack* p, gdReal tau_desired) {
  /* magnitude, then slew (control_internal.h); a non-finite request holds */
  return gdi_pdtrack_limit(p, tau_desired);
}

gdReal gd_pdtrack_step(gdPdTrack* p, gdReal theta_ref, gdReal rate_ref, gdReal theta,
                       gdReal rate, gdReal tau_ff) {
  /* pd law, then the limiter */
  gdReal tau = p->kp * (theta_ref - theta) + p->kd * (rate_ref - rate) + tau_ff;
  return gd_pdtrack_limit(p, tau);
}
