/* SPDX-License-Identifier: MIT */
/* gaitdyn: hydraulic knee damper: geometry, force laws and knee torque
 * (include/gaitdyn/core/damper.h, docs/damper.md). */
#include <math.h>

#include "gaitdyn/core/damper.h"
#include "gaitdyn/core/dynamics.h"
#include "internal.h"

/* defaults: docs/damper.md gives the source (or the estimate) of each value */
const gdDamper gd_damper_default = {
    .law = GD_DAMPER_ORIFICE,
    .s = 0.035,              /* m */
    .b = 0.160,              /* m */
    .beta = 0.69813170079773180, /* rad (40°) */
    .viscous = 1500.0,       /* N·s/m */
    .piston_area = 3.1415926535897932e-4, /* m², 20 mm bore */
    .orifice_area = 3.1415926535897932e-6, /* m², 2 mm orifice */
    .discharge = 0.61,       /* -, sharp-edged orifice */
    .density = 870.0,        /* kg/m³, mineral hydraulic oil */
    .friction = 5.0,         /* N */
    .min_opening = 0.02,     /* - */
};

/* valve opening clamped to [min_opening, 1]; NaN -> min_opening */
static double clamp_opening(const gdDamper* dp, double u) {
  const double lo = dp->min_opening > 0.0 && dp->min_opening <= 1.0 ? dp->min_opening : 1e-3;
  if (!(u >= lo)) return lo; /* also catches NaN */
  return u > 1.0 ? 1.0 : u;
}

/*--------------------------------------------------------------- geometry */

/* law of cosines in the triangle pin–knee axis–pin, included angle β + θk */
double gd_damper_length(const gdDamper* dp, double theta_k) {
  const double gam = dp->beta + theta_k;
  const double l2 = dp->s * dp->s + dp->b * dp->b - 2.0 * dp->s * dp->b * cos(gam);
  return l2 > 0.0 ? sqrt(l2) : 0.0;
}

/* dℓ/dθk = s b sin γ / ℓ */
double gd_damper_moment_arm(const gdDamper* dp, double theta_k) {
  const double l = gd_damper_length(dp, theta_k);
  if (!(l > 0.0)) return 0.0;
  return dp->s * dp->b * sin(dp->beta + theta_k) / l;
}

/*------------------------------------------------------------------ force */

/* axial force opposing the piston speed: law + smoothed Coulomb friction */
double gd_damper_force(const gdDamper* dp, double xdot, double opening) {
  const double u = clamp_opening(dp, opening);
  double f = 0.0;
  switch (dp->law) {
    case GD_DAMPER_VISCOUS:
      /* linear: closing the valve scales the damping by 1/u */
      f = -dp->viscous / u * xdot;
      break;
    case GD_DAMPER_ORIFICE: {
      /* sharp-edged orifice: Δp = ρ Q² / (2 Cd² A²), Q = Ap ẋ, A = u Ao, F = Ap Δp */
      const double a = u * dp->orifice_area;
      const double k = dp->density * dp->piston_area * dp->piston_area * dp->piston_area /
                       (2.0 * dp->discharge * dp->discharge * a * a);
      f = -k * xdot * fabs(xdot);
      break;
    }
    default:
      return 0.0;
  }
  /* seal friction, tanh-smoothed over GD_DAMPER_FRICTION_SPEED */
  if (dp->friction > 0.0) f -= dp->friction * tanh(xdot / GD_DAMPER_FRICTION_SPEED);
  return f;
}

/*----------------------------------------------------------------- torque */

/* τd = F(r θ̇k) · r */
double gd_damper_torque(const gdDamper* dp, double theta_k, double theta_k_dot, double opening) {
  if (dp->law == GD_DAMPER_NONE) return 0.0;
  const double r = gd_damper_moment_arm(dp, theta_k);
  return gd_damper_force(dp, r * theta_k_dot, opening) * r + 0.0; /* no -0 at rest */
}

/* passive stage of the pipeline: damper torque at the state in d */
void gd_passive(const gdModel* m, gdData* d) {
  const gdDamper* dp = &m->damper;
  if (dp->law == GD_DAMPER_NONE) {
    d->tau_damper = 0.0;
    return;
  }
  /* an opening outside [min_opening, 1] is clamped and counted */
  const double u = clamp_opening(dp, d->valve);
  if (u != d->valve) gdi_warning(d->warning, GD_WARN_VALVE, d->index);
  d->tau_damper = gd_damper_torque(dp, d->q[0] + d->q[1], d->qd[0] + d->qd[1], u);
}
