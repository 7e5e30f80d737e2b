/* SPDX-License-Identifier: MIT */
/* gaitdyn: inverse dynamics of the two-link leg: Γ = D θ̈ + C θ̇ + G, split
 * into hip torque T1 and knee actuation τk (paper eq. 1.1-1.6, with the
 * damper entering both rows: docs/paper-errata.md item 2). */
#include <math.h>

#include "gaitdyn/core/dynamics.h"
#include "internal.h"

/*---------------------------------------------------------------- inverse */

/* lagrange → passive → Γ → (T1, τk) */
gdStatus gd_inverse(const gdModel* m, gdData* d) {
  /* inputs must be finite */
  if (!isfinite(d->q[0]) || !isfinite(d->q[1]) || !isfinite(d->qd[0]) || !isfinite(d->qd[1]) ||
      !isfinite(d->qdd[0]) || !isfinite(d->qdd[1]) || !isfinite(d->hip_acc[0]) ||
      !isfinite(d->hip_acc[1])) {
    gdi_warning(d->warning, GD_WARN_NONFINITE, d->index);
    return GD_ERR_NONFINITE;
  }

  /* the knee against the model's valid range: counted, never an error */
  const double knee = d->q[0] + d->q[1];
  if (knee < m->knee_min || knee > m->knee_max)
    gdi_warning(d->warning, GD_WARN_KNEE_RANGE, d->index);
  if (knee < 0.0) gdi_warning(d->warning, GD_WARN_HYPEREXTENSION, d->index);

  /* the stages */
  gd_lagrange(m, d);
  gd_passive(m, d);

  /* generalised forces Γ = D θ̈ + c + g */
  const double G0 = d->M[0] * d->qdd[0] + d->M[1] * d->qdd[1] + d->c[0] + d->g[0];
  const double G1 = d->M[2] * d->qdd[0] + d->M[3] * d->qdd[1] + d->c[1] + d->g[1];

  /* Γ2 = τk + τd (eq. 1.6), Γ1 − Γ2 = T1 */
  const double tk = G1 - d->tau_damper;
  const double th = G0 - G1;
  if (!isfinite(tk) || !isfinite(th)) {
    gdi_warning(d->warning, GD_WARN_NONFINITE, d->index);
    return GD_ERR_NONFINITE;
  }
  d->tau_hip = th;
  d->tau_knee = tk;
  return GD_OK;
}

/*------------------------------------------------------------ self-check */

/* forward on a copy, inverse of its accelerations, torque residual */
gdStatus gd_check_fwdinv(const gdModel* m, gdData* d) {
  gdData f = *d;
  gdStatus s = gd_forward(m, &f);
  if (s != GD_OK) return s;
  gdData i = f;
  s = gd_inverse(m, &i);
  if (s != GD_OK) return s;
  d->fwdinv[0] = i.tau_hip - d->tau_hip;
  d->fwdinv[1] = i.tau_knee - d->tau_knee;
  return GD_OK;
}
