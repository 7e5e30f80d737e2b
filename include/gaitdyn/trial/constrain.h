/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: constrained kinematics, paper §IV "elimination of joint angle
 * variables" made explicit (docs/paper-errata.md §6).
 *
 * The sine rule in the hip-knee-ankle triangle (paper eq. 3.1-3.5) gives only
 * the angle φ(θk) at the hip between the thigh and the hip-ankle line; a
 * thigh angle needs the orientation of that line, the leg line ψ (from the
 * downward vertical, forward +). The paper assumes ψ = 0 ("level walking",
 * leg line vertical); here ψ is an explicit input, 0 by default:
 *
 *   θt = ψ + φ(θk),   φ = atan2(ls sin θk, lt + ls cos θk)      (kinematics.h)
 *   θ̇t = ψ̇ + φ'(θk) θ̇k,            φ'  = ls (ls + lt cos θk) / L²
 *   θ̈t = ψ̈ + φ'(θk) θ̈k + φ''(θk) θ̇k²,  φ'' = −lt ls (lt² − ls²) sin θk / L⁴
 *   θs = θk − θt (and its rates)
 *
 * With these, the knee row of the Lagrange equations (paper eq. 1.6, with
 * the cosine eq. 3.6 drops restored) is a function of θk, θ̇k, θ̈k (and ψ)
 * only: the knee-only torque estimate, what a knee encoder alone can give.
 * How far it is from full inverse dynamics on real walking data, and when
 * it is usable: docs/controller.md §constrained kinematics, tests/test_constrain.c. */
#ifndef GAITDYN_CONSTRAIN_H
#define GAITDYN_CONSTRAIN_H

#include <stddef.h>

#include "gaitdyn/core/model.h"
#include "gaitdyn/trial/trial.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* State q = [θt, θs] (rad), qd (rad/s), qdd (rad/s²) of the leg from the knee
 * flexion θk and its rates, and the leg line ψ and its rates (pass 0 for the
 * paper's vertical leg line). Any of qd, qdd may be NULL. Core: libm only,
 * no heap. GD_ERR_NONFINITE for NaN/Inf input, GD_ERR_DOMAIN at L = 0. */
GD_API gdStatus gd_constrain_state(const gdModel* m, double knee, double knee_rate,
                                   double knee_acc, double leg_line, double leg_line_rate,
                                   double leg_line_acc, double q[2], double qd[2], double qdd[2]);

/* Knee-only torque estimate (N·m, net knee flexion torque: actuator +
 * damper) at one sample: gd_constrain_state, then the knee row of gd_inverse
 * with a fixed hip. *thigh (nullable) receives the constrained θt (rad).
 * Core, no heap. */
GD_API gdStatus gd_constrain_knee_torque(const gdModel* m, double knee, double knee_rate,
                                         double knee_acc, double leg_line, double leg_line_rate,
                                         double leg_line_acc, double* tau, double* thigh);

/* Whole-trial form: the constrained thigh and shank angles at every sample
 * (θt = ψ[i] + φ(θk[i]); leg_line NULL = vertical) go through the same
 * trial pipeline as full inverse dynamics (gd_trial_inverse: zero-lag
 * filter, finite differences, gd_inverse), so a comparison with
 * gd_trial_inverse on the measured angles isolates the constraint. res as
 * gd_trial_inverse (free with gd_trial_free). Errors as gd_trial_inverse. */
GD_API gdStatus gd_constrain_trial(gdTrial* res, const gdModel* m, const gdTrialSettings* s,
                                   size_t n, const double* time, const double* knee,
                                   const double* leg_line, char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_CONSTRAIN_H */
