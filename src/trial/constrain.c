/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: constrained kinematics and the knee-only torque estimate
 * (paper §IV, docs/paper-errata.md §6; include/gaitdyn/trial/constrain.h). */
#include <math.h>
#include <string.h>

#include "gaitdyn/trial/constrain.h"
#include "gaitdyn/core/dynamics.h"
#include "gaitdyn/core/kinematics.h"
#include "core/internal.h"

gdStatus gd_constrain_state(const gdModel* m, double knee, double knee_rate, double knee_acc,
                            double leg_line, double leg_line_rate, double leg_line_acc,
                            double q[2], double qd[2], double qdd[2]) {
  if (!m || !q) return GD_ERR_ARG;
  if (!isfinite(knee) || !isfinite(knee_rate) || !isfinite(knee_acc) || !isfinite(leg_line) ||
      !isfinite(leg_line_rate) || !isfinite(leg_line_acc))
    return GD_ERR_NONFINITE;
  const double lt = m->thigh.length, ls = m->shank.length;
  /* the triangle: φ(θk) and its first two derivatives in θk */
  double L, phi;
  gd_kinematics_triangle(&L, &phi, lt, ls, knee);
  if (!(L > 0)) return GD_ERR_DOMAIN;
  const double L2 = L * L, ck = cos(knee), sk = sin(knee);
  const double d1 = ls * (ls + lt * ck) / L2;
  const double d2 = -lt * ls * (lt * lt - ls * ls) * sk / (L2 * L2);
  /* thigh from the leg line, shank from the knee */
  q[0] = gd_kinematics_thigh_from_knee(m, knee, leg_line);
  q[1] = knee - q[0];
  const double wt = leg_line_rate + d1 * knee_rate;
  if (qd) {
    qd[0] = wt;
    qd[1] = knee_rate - wt;
  }
  if (qdd) {
    const double at = leg_line_acc + d1 * knee_acc + d2 * knee_rate * knee_rate;
    qdd[0] = at;
    qdd[1] = knee_acc - at;
  }
  return GD_OK;
}

gdStatus gd_constrain_knee_torque(const gdModel* m, double knee, double knee_rate,
                                  double knee_acc, double leg_line, double leg_line_rate,
                                  double leg_line_acc, double* tau, double* thigh) {
  if (!m || !tau) return GD_ERR_ARG;
  gdData d;
  gd_data_init(&d);
  GD_TRY(gd_constrain_state(m, knee, knee_rate, knee_acc, leg_line, leg_line_rate, leg_line_acc,
                            d.q, d.qd, d.qdd));
  /* knee row of the inverse dynamics: net knee torque incl. the damper */
  GD_TRY(gd_inverse(m, &d));
  *tau = d.tau_knee + d.tau_damper;
  if (thigh) *thigh = d.q[0];
  return GD_OK;
}

gdStatus gd_constrain_trial(gdTrial* res, const gdModel* m, const gdTrialSettings* s, size_t n,
                            const double* time, const double* knee, const double* leg_line,
                            char* err, size_t err_sz) {
  GD_RETURN_IF(!res || !m || !time || !knee, GD_ERR_ARG, err, err_sz,
               "constrained trial: NULL argument");
  memset(res, 0, sizeof *res);
  GD_RETURN_IF(n < 5, GD_ERR_NODATA, err, err_sz, "constrained trial: %zu samples, need >= 5", n);
  double* qt = gdi_malloc(2 * n * sizeof *qt);
  GD_RETURN_IF(!qt, GD_ERR_NOMEM, err, err_sz, "constrained trial: out of memory");
  double* qs = qt + n;
  /* constrained angles at every sample */
  for (size_t i = 0; i < n; i++) {
    const double psi = leg_line ? leg_line[i] : 0.0;
    if (!isfinite(knee[i]) || !isfinite(psi)) {
      gdi_free(qt);
      return gdi_errf(err, err_sz, GD_ERR_NONFINITE, "constrained trial: sample %zu: %s is not finite",
                      i + 1, isfinite(knee[i]) ? "leg line" : "knee angle");
    }
    qt[i] = gd_kinematics_thigh_from_knee(m, knee[i], psi);
    qs[i] = knee[i] - qt[i];
  }
  /* the full pipeline on them */
  gdStatus st = gd_trial_inverse(res, m, s, n, time, qt, qs, NULL, err, err_sz);
  gdi_free(qt);
  return st;
}
