/* SPDX-License-Identifier: MIT */
/* gaitdyn: the knee alone with the thigh prescribed
 * (include/gaitdyn/core/knee_step.h, docs/tune.md §1). */
#include <math.h>

#include "gaitdyn/core/damper.h"
#include "gaitdyn/core/knee_step.h"
#include "trig_internal.h"

/* θ̈k with sb, cb = sin β, cos β of the damper: the trigonometry of θk is
 * shared by the knee row and the damper's moment arm (γ = β + θk by angle
 * addition; r = s b sin γ / ℓ as gd_damper_moment_arm), the force law is
 * gd_damper_force's */
static double accel(const gdModel* m, const gdKneeInput* in, double sb, double cb, double thigh,
                    double thigh_rate, double thigh_acc, double theta_k, double theta_k_dot) {
  double sk, ck, ss, cs;
  gdi_sincos(theta_k, &sk, &ck);
  gdi_sincos(theta_k - thigh, &ss, &cs);
  double tau = in->tau_knee;
  const gdDamper* dp = &m->damper;
  if (dp->law != GD_DAMPER_NONE) {
    const double cg = cb * ck - sb * sk, sg = sb * ck + cb * sk;
    const double l2 = dp->s * dp->s + dp->b * dp->b - 2.0 * dp->s * dp->b * cg;
    const double l = l2 > 0.0 ? sqrt(l2) : 0.0;
    const double r = l > 0.0 ? dp->s * dp->b * sg / l : 0.0;
    tau += gd_damper_force(dp, r * theta_k_dot, in->valve) * r;
  }
  if (theta_k < 0.0) tau += -in->stop_k * theta_k - in->stop_b * theta_k_dot;
  const double rhs = tau - m->h * sk * thigh_rate * thigh_rate - m->g2 * ss +
                     m->h * ck * thigh_acc;
  return thigh_acc + rhs / m->d22;
}

double gd_knee_accel(const gdModel* m, const gdKneeInput* in, double thigh, double thigh_rate,
                     double thigh_acc, double theta_k, double theta_k_dot) {
  double sb, cb;
  gdi_sincos(m->damper.beta, &sb, &cb);
  return accel(m, in, sb, cb, thigh, thigh_rate, thigh_acc, theta_k, theta_k_dot);
}

gdStatus gd_knee_step_rk4(const gdModel* m, const gdKneeInput* in, double x[2], double dt) {
  if (!m || !in || !x) return GD_ERR_ARG;
  if (!(dt > 0.0) || !isfinite(dt)) return GD_ERR_ARG;
  double sb, cb;
  gdi_sincos(m->damper.beta, &sb, &cb);
  const double k0 = x[0], v0 = x[1], h2 = 0.5 * dt;
  const double a1 = accel(m, in, sb, cb, in->thigh[0], in->thigh_rate[0], in->thigh_acc[0], k0, v0);
  const double k2 = k0 + h2 * v0, v2 = v0 + h2 * a1;
  const double a2 = accel(m, in, sb, cb, in->thigh[1], in->thigh_rate[1], in->thigh_acc[1], k2, v2);
  const double k3 = k0 + h2 * v2, v3 = v0 + h2 * a2;
  const double a3 = accel(m, in, sb, cb, in->thigh[1], in->thigh_rate[1], in->thigh_acc[1], k3, v3);
  const double k4 = k0 + dt * v3, v4 = v0 + dt * a3;
  const double a4 = accel(m, in, sb, cb, in->thigh[2], in->thigh_rate[2], in->thigh_acc[2], k4, v4);
  const double kn = k0 + dt / 6.0 * (v0 + 2.0 * v2 + 2.0 * v3 + v4);
  const double vn = v0 + dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  if (!isfinite(kn) || !isfinite(vn)) return GD_ERR_NONFINITE;
  x[0] = kn, x[1] = vn;
  return GD_OK;
}
