/* SPDX-License-Identifier: MIT */
/* gaitdyn: forward dynamics of the two-link leg: θ̈ = D⁻¹(Γ − C θ̇ − G)
 * (paper eq. 1.1, the role of the paper's Simulink model). */
#include <math.h>

#include "gaitdyn/core/dynamics.h"
#include "internal.h"

/*---------------------------------------------------------------- forward */

/* lagrange → passive → closed-form 2x2 solve */
gdStatus gd_forward(const gdModel* m, gdData* d) {
  /* inputs must be finite (NaN would pass every comparison below) */
  if (!isfinite(d->q[0]) || !isfinite(d->q[1]) || !isfinite(d->qd[0]) || !isfinite(d->qd[1]) ||
      !isfinite(d->tau_hip) || !isfinite(d->tau_knee) || !isfinite(d->hip_acc[0]) ||
      !isfinite(d->hip_acc[1])) {
    gdi_warning(d->warning, GD_WARN_NONFINITE, d->index);
    return GD_ERR_NONFINITE;
  }

  /* the stages */
  gd_lagrange(m, d);
  gd_passive(m, d);

  /* right-hand side Γ − c − g, with Γ = [T1 + τk + τd, τk + τd] */
  const double tk = d->tau_knee + d->tau_damper;
  const double r0 = d->tau_hip + tk - d->c[0] - d->g[0];
  const double r1 = tk - d->c[1] - d->g[1];

  /* Cramer's rule, refused when det is tiny relative to the diagonal */
  const double* M = d->M;
  const double det = M[0] * M[3] - M[1] * M[2];
  if (!(det > 1e-12 * fabs(M[0] * M[3]))) {
    gdi_warning(d->warning, isfinite(det) ? GD_WARN_SINGULAR : GD_WARN_NONFINITE, d->index);
    return isfinite(det) ? GD_ERR_SINGULAR : GD_ERR_NONFINITE;
  }
  const double a0 = (M[3] * r0 - M[1] * r1) / det;
  const double a1 = (M[0] * r1 - M[2] * r0) / det;
  if (!isfinite(a0) || !isfinite(a1)) {
    gdi_warning(d->warning, GD_WARN_NONFINITE, d->index);
    return GD_ERR_NONFINITE;
  }
  d->qdd[0] = a0;
  d->qdd[1] = a1;
  return GD_OK;
}
