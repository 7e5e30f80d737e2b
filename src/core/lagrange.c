/* SPDX-License-Identifier: MIT */
/* gaitdyn: closed-form Lagrangian terms of the two-link leg (paper eq. 1.1-1.5,
 * docs/conventions.md §3): mass matrix D(θ), Coriolis/centrifugal vector C(θ,θ̇)θ̇,
 * gravity G(θ) with the optional hip-acceleration pseudo-forces, and energy. */
#include <math.h>

#include "gaitdyn/core/dynamics.h"

/*------------------------------------------------------------------ terms */

/* D, C·θ̇ and G at the state in d (libm only, no branches on data) */
void gd_lagrange(const gdModel* m, gdData* d) {
  const double qt = d->q[0], qs = d->q[1];
  const double ck = cos(qt + qs), sk = sin(qt + qs);

  /* mass matrix: D12 = D21 = −m2 l1 a2 cos(θt+θs) */
  d->M[0] = m->d11;
  d->M[1] = -m->h * ck;
  d->M[2] = d->M[1];
  d->M[3] = m->d22;

  /* velocity product terms: [h sin(θt+θs) θ̇s², h sin(θt+θs) θ̇t²] */
  d->c[0] = m->h * sk * d->qd[1] * d->qd[1];
  d->c[1] = m->h * sk * d->qd[0] * d->qd[0];

  /* gravity, with the hip's linear acceleration (ax, ay) acting as an extra
   * uniform field: each mass feels (g + ay) downward and ax backward, so
   * V = Σ mi [ax xi + (g + ay) yi], xi, yi the centre-of-mass positions */
  const double ax = d->hip_acc[0], ay = d->hip_acc[1];
  if (ax == 0.0 && ay == 0.0) {
    d->g[0] = m->g1 * sin(qt);
    d->g[1] = m->g2 * sin(qs);
  } else {
    const double mom1 = m->thigh.mass * m->thigh.com + m->shank.mass * m->thigh.length; /* kg·m */
    const double mom2 = m->shank.mass * m->shank.com;                                   /* kg·m */
    const double gy = m->gravity + ay;
    d->g[0] = mom1 * (gy * sin(qt) + ax * cos(qt));
    d->g[1] = mom2 * (gy * sin(qs) - ax * cos(qs));
  }
}

/*----------------------------------------------------------------- energy */

/* kinetic ½ θ̇ᵀDθ̇ and potential energy relative to the hanging leg */
void gd_energy(const gdModel* m, const gdData* d, double energy[2]) {
  const double wt = d->qd[0], ws = d->qd[1];
  const double m12 = -m->h * cos(d->q[0] + d->q[1]);
  energy[0] = 0.5 * (m->d11 * wt * wt + 2.0 * m12 * wt * ws + m->d22 * ws * ws);
  energy[1] = m->g1 * (1.0 - cos(d->q[0])) + m->g2 * (1.0 - cos(d->q[1]));
}
