/* SPDX-License-Identifier: MIT */
/* gaitdyn: hydraulic knee damper (paper Table 1: s, b; docs/paper-errata.md §9,
 * docs/damper.md).
 *
 * Geometry (docs/damper.md): the damper is pinned at distance s from the
 * knee axis on the thigh and b on the shank. The included angle at the knee
 * axis between the two pins is γ = β + θk (θk knee flexion), so by the law
 * of cosines
 *   length      ℓ(θk) = sqrt(s² + b² − 2 s b cos γ)           (m)
 *   moment arm  r(θk) = dℓ/dθk = s b sin γ / ℓ                  (m)
 *   piston speed   ẋ  = r θ̇k                                     (m/s)
 * and by virtual work the knee flexion torque of an axial damper force F
 * (positive pushing the pins apart) is τd = F · r.
 *
 * Force laws (valve opening u in [min_opening, 1], 1 = fully open):
 *   GD_DAMPER_VISCOUS  F = −(c / u) ẋ                 (linear piston damping)
 *   GD_DAMPER_ORIFICE  F = −sgn(ẋ) ρ Ap³ ẋ² / (2 Cd² (u Ao)²)
 *                      (sharp-edged orifice: the flow Q = Ap ẋ through the
 *                      area u·Ao needs Δp = ρ Q² / (2 Cd² (u Ao)²), F = Ap Δp)
 * plus, with friction Fc > 0, seal friction −Fc tanh(ẋ / v_f) smoothed over
 * v_f = GD_DAMPER_FRICTION_SPEED so the torque is continuous at rest.
 * Every term opposes ẋ, hence τd·θ̇k = F·ẋ <= 0: the damper never adds
 * energy to the leg (tests/test_damper.c).
 *
 * Pure functions of the model and the state: no allocation, no I/O. */
#ifndef GAITDYN_DAMPER_H
#define GAITDYN_DAMPER_H

#include "gaitdyn/core/model.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Piston speed (m/s) over which the Coulomb friction rises from 0 to 76 %
 * (tanh 1) of its full value. */
#define GD_DAMPER_FRICTION_SPEED 1e-3

/* Default damper of a single-axis hydraulic swing-phase knee, orifice law;
 * every value and its source (or its being an estimate) in docs/damper.md:
 * s = 0.035 m, b = 0.160 m, β = 40°, c = 1500 N·s/m, Ap = 3.14e-4 m²
 * (20 mm piston), Ao = 3.14e-6 m² (2 mm orifice), Cd = 0.61,
 * ρ = 870 kg/m³, Fc = 5 N, min_opening = 0.02. */
GD_API extern const gdDamper gd_damper_default;

/* Length ℓ (m) of the damper at knee flexion theta_k (rad). */
GD_API double gd_damper_length(const gdDamper* dp, double theta_k);

/* Moment arm r = dℓ/dθk (m) at knee flexion theta_k (rad); 0 when ℓ = 0. */
GD_API double gd_damper_moment_arm(const gdDamper* dp, double theta_k);

/* Axial force F (N, positive extending the damper) at piston speed xdot
 * (m/s) and valve opening (clamped to [min_opening, 1]; NaN -> min_opening).
 * 0 for GD_DAMPER_NONE. */
GD_API double gd_damper_force(const gdDamper* dp, double xdot, double opening);

/* Knee flexion torque τd = F(r θ̇k, opening) · r (N·m) at knee flexion
 * theta_k (rad) and rate theta_k_dot (rad/s). 0 for GD_DAMPER_NONE. */
GD_API double gd_damper_torque(const gdDamper* dp, double theta_k, double theta_k_dot,
                               double opening);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_DAMPER_H */
