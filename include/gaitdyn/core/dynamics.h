/* SPDX-License-Identifier: MIT */
/* gaitdyn: Lagrangian dynamics of the two-link leg (paper eq. 1.1-1.6).
 *
 *   D(θ) θ̈ + C(θ,θ̇) θ̇ + G(θ) = Γ,   θ = [θt, θs],   Γ = [T1 + τk, τk]
 *
 * where T1 is the hip torque on the thigh (flexion +) and τk any knee
 * flexion torque (actuator + damper) entering both rows with the same sign
 * (docs/conventions.md derives it; docs/paper-errata.md item 2).
 *
 * A gdData holds one state and everything derived from it. Pipeline stages
 * take (const gdModel* m, gdData* d) and write only their own fields:
 *   gd_lagrange()  -> M, c, g
 *   gd_passive()   -> tau_damper
 *   gd_forward()   -> qdd            (runs the two stages above first)
 *   gd_inverse()   -> tau_hip, tau_knee (runs the two stages above first)
 *   gd_integrate_rk4() / gd_integrate_euler() -> q, qd, time (one fixed step)
 * None of these allocates, prints or blocks (tests/test_integrate.c runs them
 * under a malloc-counting shim). Worst-case cost is constant: a few dozen
 * flops and four sin/cos per evaluation, plus two sin/cos, one sqrt and one
 * tanh with a damper (bench/bench_dynamics.c measures it; the figures, with
 * their dates, are in docs/benchmarks.md §1). gd_integrate_rk4 evaluates its
 * four stages fused
 * (the same equations; sin/cos of θt and θs once per step by an inlined
 * kernel within 1 ulp of libm, rotated to the stages, the knee and damper
 * angles by angle addition; a tanh only below 22 friction speeds), cheaper
 * than four gd_forward calls (bench/bench_control.c's baseline;
 * docs/benchmarks.md §1).
 *
 * Damper sign: tau_damper is a knee flexion torque (flexion +) that always
 * opposes θ̇k (include/gaitdyn/core/damper.h). The net knee torque acting on the
 * leg is tau_knee + tau_damper; Γ = [T1 + τk + τd, τk + τd]. */
#ifndef GAITDYN_DYNAMICS_H
#define GAITDYN_DYNAMICS_H

#include "gaitdyn/core/model.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* State, inputs and derived terms of one evaluation of the leg. */
typedef struct gdData {
  /* state */
  double time;       /* s */
  double q[2];       /* rad, [θt, θs] */
  double qd[2];      /* rad/s, [θ̇t, θ̇s] */
  double qdd[2];     /* rad/s², [θ̈t, θ̈s] (output of gd_forward, input of gd_inverse) */

  /* inputs */
  double hip_acc[2]; /* m/s², linear acceleration of the hip [x forward, y up]; 0 = fixed hip (paper) */
  double tau_hip;    /* N·m, hip torque T1 on the thigh, flexion + (input of forward, output of inverse) */
  double tau_knee;   /* N·m, actuated knee torque, flexion + (input of forward, output of inverse) */
  double valve;      /* -, damper valve opening, 1 = fully open; clamped to [min_opening, 1] */

  /* derived by the stages */
  double M[4];       /* kg·m², D(θ), row-major 2x2 */
  double c[2];       /* N·m, C(θ,θ̇)θ̇ */
  double g[2];       /* N·m, G(θ) plus hip-acceleration terms */
  double tau_damper; /* N·m, passive knee torque of the damper, flexion + */
  double fwdinv[2];  /* N·m, residual of gd_check_fwdinv() [hip, knee] */
  long index;        /* sample/step index stamped on warnings; each gd_integrate_* step adds 1 */

  /* numerical health, counted, never printed */
  gdWarningStat warning[GD_NWARNING];
} gdData;

/* Reset d to the hanging, resting leg: every field 0 except valve = 1 and
 * each warning's last_index = -1. d must not be NULL. */
GD_API void gd_data_init(gdData* d);

/* Lagrangian terms at (q, qd, hip_acc) into M, c, g (paper eq. 1.1-1.5,
 * derived in docs/conventions.md §3):
 *   M = [ d11            -h cos(θt+θs) ]    c = [ h sin(θt+θs) θ̇s² ]
 *       [ -h cos(θt+θs)   d22          ]        [ h sin(θt+θs) θ̇t² ]
 *   g = [ (m1 a1 + m2 l1) ((g + ay) sin θt + ax cos θt) ]
 *       [ m2 a2           ((g + ay) sin θs − ax cos θs) ]
 * where (ax, ay) = hip_acc: an accelerating hip adds the pseudo-force −m·a
 * at each centre of mass, i.e. gravity becomes g ŷ + a (0 for a fixed hip:
 * g = G of the paper). Uses the derived constants of a finalized model. */
GD_API void gd_lagrange(const gdModel* m, gdData* d);

/* Kinetic and potential energy of the leg at (q, qd) with a fixed hip:
 * energy[0] = ½ θ̇ᵀ M θ̇ (J), energy[1] = g1 (1 − cos θt) + g2 (1 − cos θs)
 * (J, zero when hanging straight). hip_acc is ignored. */
GD_API void gd_energy(const gdModel* m, const gdData* d, double energy[2]);

/* Passive knee torque of the damper at (q, qd, valve) into tau_damper
 * (damper.c; force laws in include/gaitdyn/core/damper.h). A valve opening
 * outside [min_opening, 1] (or NaN) is clamped for this evaluation and
 * counted as GD_WARN_VALVE; d->valve itself is not changed. */
GD_API void gd_passive(const gdModel* m, gdData* d);

/* Forward dynamics: runs gd_lagrange and gd_passive, then solves
 *   M θ̈ = Γ − c − g,   Γ = [T1 + τk + τd, τk + τd]
 * (T1 = tau_hip, τk = tau_knee, τd = tau_damper) by the 2x2 closed form into
 * qdd. Returns GD_ERR_NONFINITE (warning GD_WARN_NONFINITE, qdd unchanged)
 * when an input or the result is not finite, GD_ERR_SINGULAR (warning
 * GD_WARN_SINGULAR, qdd unchanged) when det M <= 1e-12 · M11 · M22. */
GD_API gdStatus gd_forward(const gdModel* m, gdData* d);

/* Inverse dynamics: runs gd_lagrange and gd_passive, then
 *   Γ = M θ̈ + c + g,   tau_knee = Γ2 − τd,   tau_hip = T1 = Γ1 − Γ2.
 * tau_hip is the hip torque on the thigh (flexion +); tau_knee is the knee
 * actuation beyond the damper (flexion +), so the net knee torque is
 * tau_knee + tau_damper (with GD_DAMPER_NONE, tau_knee is the net knee
 * torque of eq. 1.6). Returns GD_ERR_NONFINITE (warning, torques
 * unchanged) when an input or the result is not finite. A knee angle outside
 * [knee_min, knee_max] counts GD_WARN_KNEE_RANGE, below 0 also
 * GD_WARN_HYPEREXTENSION (the torques are still computed). */
GD_API gdStatus gd_inverse(const gdModel* m, gdData* d);

/* Forward/inverse self-check (MuJoCo mj_compareFwdInv): runs gd_forward on
 * a copy of d, feeds its qdd to gd_inverse and stores the torque residual
 * [tau_hip_inv − tau_hip, tau_knee_inv − tau_knee] (N·m) in d->fwdinv.
 * Writes nothing else into d. Returns the first failing status. */
GD_API gdStatus gd_check_fwdinv(const gdModel* m, gdData* d);

/* One classical 4th-order Runge-Kutta step of length dt (s, > 0) of the
 * state (q, qd) with the inputs (tau_hip, tau_knee, valve, hip_acc) held
 * constant over the step; the damper torque is re-evaluated at each stage.
 * On success q, qd, time advance, index += 1, and M, c, g, tau_damper, qdd
 * describe the state at the start of the step (the first stage), as in
 * MuJoCo's mj_RungeKutta. On a non-finite stage or result the state is left
 * unchanged, GD_WARN_NONFINITE is counted with last_index = index, and
 * GD_ERR_NONFINITE is returned; GD_ERR_SINGULAR likewise. GD_ERR_ARG when
 * dt is not a positive finite number. A new state whose knee leaves
 * [knee_min, knee_max] counts GD_WARN_KNEE_RANGE (below 0 also
 * GD_WARN_HYPEREXTENSION) at the new index. Cost: 4 gd_forward evaluations. */
GD_API gdStatus gd_integrate_rk4(const gdModel* m, gdData* d, double dt);

/* One semi-implicit (symplectic) Euler step: qdd = f(q, qd);
 * qd += dt·qdd; q += dt·qd (new qd). Same contract as gd_integrate_rk4;
 * cost: 1 gd_forward evaluation. First order, but bounded energy error
 * for the undamped leg. */
GD_API gdStatus gd_integrate_euler(const gdModel* m, gdData* d, double dt);

/* Batch inverse dynamics over n samples in structure-of-arrays form
 * (inverse_batch.c): for each i, the same result as gd_inverse on a gdData
 * with q = [qt[i], qs[i]], qd = [qdt[i], qds[i]], qdd = [qddt[i], qdds[i]],
 * valve = valve[i] (valve may be NULL: fully open) and a fixed hip, into
 * tau_hip[i], tau_knee[i] (equal within 1e-9 N·m; tests/test_inverse.c).
 * Inputs and outputs must not overlap. The rigid-body terms and the damper
 * run in vectorised loops over blocks of 256 samples (glibc's vector sin, cos
 * and tanh). Returns GD_ERR_NONFINITE (outputs unspecified) if any
 * input is NaN/Inf, GD_ERR_ARG on NULL arrays with n > 0. No allocation. */
GD_API gdStatus gd_inverse_batch(const gdModel* m, size_t n, const double* qt, const double* qs,
                                 const double* qdt, const double* qds, const double* qddt,
                                 const double* qdds, const double* valve, double* tau_hip,
                                 double* tau_knee);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_DYNAMICS_H */
