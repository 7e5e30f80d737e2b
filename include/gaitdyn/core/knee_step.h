/* SPDX-License-Identifier: MIT */
/* gaitdyn: the knee alone with the thigh prescribed (docs/tune.md §1).
 *
 * With the hip fixed and the thigh's motion θt(t), θ̇t(t), θ̈t(t) imposed
 * (from a recording), only the second row of the two-link equations
 * (dynamics.h, docs/conventions.md §3) is left to integrate. With
 * θk = θt + θs,
 *
 *   −h cos θk · θ̈t + d22 θ̈s + h sin θk · θ̇t² + g2 sin θs = τk + τd + τstop
 *   θ̈k = θ̈t + (τk + τd + τstop − h sin θk θ̇t² − g2 sin θs + h cos θk θ̈t) / d22
 *
 * where τd is the damper (damper.h) at the valve opening and τstop the
 * extension stop −stop_k θk − stop_b θ̇k while θk < 0 (as gd_swing_step
 * applies it; here it is evaluated at every RK4 stage). The hip torque that
 * produced the thigh motion does not enter.
 *
 * Pure function of its arguments: no allocation, no I/O, constant cost. */
#ifndef GAITDYN_KNEE_STEP_H
#define GAITDYN_KNEE_STEP_H

#include "gaitdyn/core/model.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The inputs held over one step and the thigh at its three RK4 instants. */
typedef struct gdKneeInput {
  double thigh[3];      /* rad, θt at t, t + dt/2, t + dt */
  double thigh_rate[3]; /* rad/s, θ̇t at the same instants */
  double thigh_acc[3];  /* rad/s², θ̈t at the same instants */
  double tau_knee;      /* N·m, knee actuator torque, flexion + (0 for a passive knee) */
  double valve;         /* -, damper valve opening (clamped as by gd_damper_torque) */
  double stop_k;        /* N·m/rad, extension stop stiffness (0 = none) */
  double stop_b;        /* N·m·s/rad, extension stop damping */
} gdKneeInput;

/* Knee flexion acceleration θ̈k (rad/s²) at knee state (theta_k, theta_k_dot)
 * and thigh state (thigh, thigh_rate, thigh_acc) of a finalized model. */
GD_API double gd_knee_accel(const gdModel* m, const gdKneeInput* in, double thigh,
                            double thigh_rate, double thigh_acc, double theta_k,
                            double theta_k_dot);

/* One classical RK4 step of length dt (s, > 0) of x = [θk, θ̇k] (rad, rad/s).
 * x is left unchanged and GD_ERR_NONFINITE returned when a stage or the
 * result is not finite; GD_ERR_ARG for a bad dt or NULL. */
GD_API gdStatus gd_knee_step_rk4(const gdModel* m, const gdKneeInput* in, double x[2], double dt);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_KNEE_STEP_H */
