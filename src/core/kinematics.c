/* SPDX-License-Identifier: MIT */
/* gaitdyn: leg kinematics of the two-link model: positions, velocities, the
 * hip-knee-ankle triangle (leg length, hip angle, leg line, leg angle α and
 * their analytic rates), inverse kinematics and angle conversions.
 * See include/gaitdyn/core/kinematics.h. Core layer: libm only, no heap. */
#include <math.h>
#include <string.h>

#include "gaitdyn/core/kinematics.h"


/* ---- triangle ------------------------------------------------------------ */

void gd_kinematics_triangle(double* length, double* phi, double lt, double ls, double knee) {
  const double c = cos(knee), s = sin(knee);
  /* law of cosines in the hip-knee-ankle triangle; atan2 covers every angle */
  const double l2 = lt * lt + ls * ls + 2.0 * lt * ls * c;
  if (length) *length = sqrt(l2 > 0.0 ? l2 : 0.0);
  if (phi) *phi = atan2(ls * s, lt + ls * c);
}

double gd_kinematics_thigh_from_knee(const gdModel* m, double knee, double leg_line) {
  double phi;
  gd_kinematics_triangle(NULL, &phi, m->thigh.length, m->shank.length, knee);
  return leg_line + phi;
}

/* ---- positions and rates ------------------------------------------------- */

gdStatus gd_kinematics_leg(gdLeg* res, const gdModel* m, const double q[2], const double qd[2]) {
  if (!res || !m || !q) return GD_ERR_ARG;
  const double wt = qd ? qd[0] : 0.0, ws = qd ? qd[1] : 0.0;
  if (!isfinite(q[0]) || !isfinite(q[1]) || !isfinite(wt) || !isfinite(ws))
    return GD_ERR_NONFINITE;
  const double lt = m->thigh.length, ls = m->shank.length;
  const double a1 = m->thigh.com, a2 = m->shank.com;
  const double m1 = m->thigh.mass, m2 = m->shank.mass;
  const double st = sin(q[0]), ct = cos(q[0]), ss = sin(q[1]), cs = cos(q[1]);

  /* positions: thigh down-forward at θt, shank down-backward at θs */
  res->knee[0] = lt * st;
  res->knee[1] = -lt * ct;
  res->ankle[0] = res->knee[0] - ls * ss;
  res->ankle[1] = res->knee[1] - ls * cs;
  res->com_thigh[0] = a1 * st;
  res->com_thigh[1] = -a1 * ct;
  res->com_shank[0] = res->knee[0] - a2 * ss;
  res->com_shank[1] = res->knee[1] - a2 * cs;

  /* velocities: derivatives of the positions */
  res->knee_vel[0] = lt * ct * wt;
  res->knee_vel[1] = lt * st * wt;
  res->ankle_vel[0] = res->knee_vel[0] - ls * cs * ws;
  res->ankle_vel[1] = res->knee_vel[1] + ls * ss * ws;
  res->com_thigh_vel[0] = a1 * ct * wt;
  res->com_thigh_vel[1] = a1 * st * wt;
  res->com_shank_vel[0] = res->knee_vel[0] - a2 * cs * ws;
  res->com_shank_vel[1] = res->knee_vel[1] + a2 * ss * ws;

  /* centre of mass of the leg */
  const double mt = m1 + m2;
  for (int i = 0; i < 2; i++) {
    res->com[i] = (m1 * res->com_thigh[i] + m2 * res->com_shank[i]) / mt;
    res->com_vel[i] = (m1 * res->com_thigh_vel[i] + m2 * res->com_shank_vel[i]) / mt;
  }

  /* hip-knee-ankle triangle and the leg line */
  const double k = q[0] + q[1], kd = wt + ws;
  double len, phi;
  gd_kinematics_triangle(&len, &phi, lt, ls, k);
  res->knee_angle = k;
  res->knee_rate = kd;
  res->length = len;
  res->phi = phi;
  res->leg_line = q[0] - phi;
  res->alpha = 0.5 * GD_PI - q[0] + phi;
  if (!(len > 1e-12 * (lt + ls))) {
    res->length_rate = res->phi_rate = res->leg_line_rate = res->alpha_rate = 0.0;
    return GD_ERR_DOMAIN;
  }

  /* analytic rates: dL/dθk = −lt ls sin θk / L, dφ/dθk = ls (ls + lt cos θk) / L² */
  res->length_rate = -lt * ls * sin(k) * kd / len;
  res->phi_rate = ls * (ls + lt * cos(k)) * kd / (len * len);
  res->leg_line_rate = wt - res->phi_rate;
  res->alpha_rate = -res->leg_line_rate;
  return GD_OK;
}

/* ---- inverse kinematics --------------------------------------------------- */

gdStatus gd_kinematics_ik(double q[2], const gdModel* m, const double ankle[2]) {
  if (!q || !m || !ankle) return GD_ERR_ARG;
  if (!isfinite(ankle[0]) || !isfinite(ankle[1])) return GD_ERR_NONFINITE;
  const double lt = m->thigh.length, ls = m->shank.length;
  const double len = hypot(ankle[0], ankle[1]);
  /* reach of the two links */
  const double slack = 1e-12 * (lt + ls);
  if (len > lt + ls + slack || len < fabs(lt - ls) - slack || len == 0.0) return GD_ERR_DOMAIN;
  /* knee flexion from the law of cosines (the non-negative root) */
  double c = (len * len - lt * lt - ls * ls) / (2.0 * lt * ls);
  c = c > 1.0 ? 1.0 : c < -1.0 ? -1.0 : c;
  const double knee = acos(c);
  /* leg line from the vertical, then θt = ψ + φ */
  const double psi = atan2(ankle[0], -ankle[1]);
  double phi;
  gd_kinematics_triangle(NULL, &phi, lt, ls, knee);
  q[0] = psi + phi;
  q[1] = knee - q[0];
  return GD_OK;
}

/* ---- angle conversions ---------------------------------------------------- */

void gd_kinematics_from_joints(double q[2], double hip_flexion, double knee_flexion,
                               double pelvis_tilt) {
  q[0] = pelvis_tilt + hip_flexion;
  q[1] = knee_flexion - q[0];
}

void gd_kinematics_to_joints(double* hip_flexion, double* knee_flexion, const double q[2],
                             double pelvis_tilt) {
  if (hip_flexion) *hip_flexion = q[0] - pelvis_tilt;
  if (knee_flexion) *knee_flexion = q[0] + q[1];
}

void gd_kinematics_from_opensim(double q[2], double pelvis_tilt, double hip_flexion,
                                double knee_angle) {
  gd_kinematics_from_joints(q, hip_flexion, -knee_angle, pelvis_tilt);
}

void gd_kinematics_to_opensim(double* hip_flexion, double* knee_angle, const double q[2],
                              double pelvis_tilt) {
  double k;
  gd_kinematics_to_joints(hip_flexion, &k, q, pelvis_tilt);
  if (knee_angle) *knee_angle = -k;
}
