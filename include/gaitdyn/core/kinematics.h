/* SPDX-License-Identifier: MIT */
/* gaitdyn: leg kinematics of the two-link model (paper sections III-IV,
 * corrected: docs/paper-errata.md items 3, 4, 6).
 *
 * Frame: hip at the origin, x forward, y up. θt thigh from the downward
 * vertical, forward +; θs shank from the downward vertical, backward +;
 * knee flexion θk = θt + θs. So
 *   knee  = lt (sin θt, −cos θt)
 *   ankle = knee + ls (−sin θs, −cos θs)
 * and in the hip-knee-ankle triangle (docs/paper-errata.md §3)
 *   L = sqrt(lt² + ls² + 2 lt ls cos θk)                leg length, hip to ankle
 *   φ = atan2(ls sin θk, lt + ls cos θk)                 angle at the hip, thigh to leg line
 *   ψ = θt − φ                                           leg line from the vertical, forward +
 *   α = π/2 − θt + φ = π/2 − ψ                           leg angle from the horizontal (item 4):
 *                                                         the hip→ankle line below the forward horizontal
 * with the analytic rates
 *   L̇ = −lt ls sin θk θ̇k / L,   φ̇ = ls (ls + lt cos θk) θ̇k / L²,
 *   ψ̇ = θ̇t − φ̇,                 α̇ = −ψ̇.
 *
 * Joint angles and OpenSim (gait2354: pelvis_tilt, hip_flexion_*, knee_angle_*
 * are rotations about the lab z axis, z to the right; a positive rotation
 * moves a distal segment forward; knee_angle is negative in flexion):
 *   θt = pelvis_tilt + hip_flexion,   θk = knee_flexion = −knee_angle,   θs = θk − θt.
 * The same linear maps hold for rates and accelerations. Torques: the
 * OpenSim hip_flexion moment is T1; the knee_angle moment is −τk.
 * Core layer: libm only, no heap. */
#ifndef GAITDYN_KINEMATICS_H
#define GAITDYN_KINEMATICS_H

#include "gaitdyn/core/model.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Positions, velocities and the leg line of one state. */
typedef struct gdLeg {
  double knee[2];          /* m, knee position [x, y] */
  double ankle[2];         /* m, ankle position */
  double com_thigh[2];     /* m, thigh centre of mass */
  double com_shank[2];     /* m, shank (+ foot) centre of mass */
  double com[2];           /* m, centre of mass of thigh + shank */
  double knee_vel[2];      /* m/s */
  double ankle_vel[2];     /* m/s */
  double com_thigh_vel[2]; /* m/s */
  double com_shank_vel[2]; /* m/s */
  double com_vel[2];       /* m/s */
  double knee_angle;       /* rad, θk = θt + θs, flexion + */
  double knee_rate;        /* rad/s */
  double length;           /* m, L, hip to ankle */
  double length_rate;      /* m/s, dL/dt */
  double phi;              /* rad, φ, angle at the hip between the thigh and the hip-ankle line */
  double phi_rate;         /* rad/s */
  double leg_line;         /* rad, ψ = θt − φ, hip-ankle line from the downward vertical, forward + */
  double leg_line_rate;    /* rad/s */
  double alpha;            /* rad, α = π/2 − θt + φ, leg angle from the horizontal */
  double alpha_rate;       /* rad/s */
} gdLeg;

/* Kinematics of state q = [θt, θs] (rad), qd = [θ̇t, θ̇s] (rad/s; NULL = at
 * rest, all rates 0) for the finalized model m (uses the segment lengths and
 * centres of mass). Returns GD_ERR_NONFINITE for NaN/Inf input and
 * GD_ERR_DOMAIN when the ankle falls on the hip (L = 0, only possible with
 * lt = ls at θk = π; φ and the rates are undefined there). */
GD_API gdStatus gd_kinematics_leg(gdLeg* res, const gdModel* m, const double q[2],
                                  const double qd[2]);

/* Leg length L (m) and hip angle φ (rad) for thigh length lt, shank length ls
 * and knee flexion knee (rad). Either output may be NULL. */
GD_API void gd_kinematics_triangle(double* length, double* phi, double lt, double ls, double knee);

/* Thigh angle θt (rad) that puts the hip-ankle line at leg_line ψ (rad from
 * the downward vertical, forward +; 0 = the paper's "level walking"
 * assumption of a vertical leg line) for a knee flexion knee:
 * θt = ψ + φ(θk) (docs/paper-errata.md §6, the sine-rule relation made explicit). */
GD_API double gd_kinematics_thigh_from_knee(const gdModel* m, double knee, double leg_line);

/* Inverse kinematics: the state q whose ankle is at ankle[2] (m, hip frame),
 * choosing the solution with knee flexion >= 0. Returns GD_ERR_DOMAIN when
 * the point is out of reach (|ankle| > lt + ls or < |lt − ls|). */
GD_API gdStatus gd_kinematics_ik(double q[2], const gdModel* m, const double ankle[2]);

/* Joint angles -> model angles: hip flexion (thigh relative to the pelvis,
 * flexion +), knee flexion (+) and pelvis tilt (rad, OpenSim sign: rotation
 * about +z, posterior tilt +; 0 when the pelvis is not measured). Rates map
 * the same way (pass the rates). */
GD_API void gd_kinematics_from_joints(double q[2], double hip_flexion, double knee_flexion,
                                      double pelvis_tilt);

/* Model angles -> joint angles; either output may be NULL. */
GD_API void gd_kinematics_to_joints(double* hip_flexion, double* knee_flexion, const double q[2],
                                    double pelvis_tilt);

/* OpenSim coordinates (rad: pelvis_tilt, hip_flexion_x, knee_angle_x with the
 * knee negative in flexion) -> model angles. Rates map the same way. */
GD_API void gd_kinematics_from_opensim(double q[2], double pelvis_tilt, double hip_flexion,
                                       double knee_angle);

/* Model angles -> OpenSim hip_flexion and knee_angle (rad) for a given
 * pelvis_tilt; either output may be NULL. */
GD_API void gd_kinematics_to_opensim(double* hip_flexion, double* knee_angle, const double q[2],
                                     double pelvis_tilt);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_KINEMATICS_H */
