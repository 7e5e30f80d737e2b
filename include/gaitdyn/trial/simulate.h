/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: offline forward simulation of the two-link leg with GSL's
 * adaptive Runge-Kutta integrators (analysis layer; allocates).
 *
 * The state (θt, θs, θ̇t, θ̇s) follows θ̈ = gd_forward(...) with the inputs
 * (hip torque, knee torque, valve opening) given by a caller callback as
 * functions of time and state, evaluated at every right-hand-side call (so
 * a state-dependent damper valve or a feedback torque is integrated
 * exactly, unlike the fixed-step gd_integrate_rk4, which holds its inputs
 * over a step). GSL's gsl_odeiv2 driver with rk8pd (default) or rkf45
 * controls the local error with |err_i| <= abs_tol + rel_tol·|y_i| and
 * lands exactly on each output time t_k = t0 + k / rate.
 *
 * Not re-entrant with respect to GSL's global error handler: it is switched
 * off for the duration of a call (GSL never aborts the process) and then
 * restored. GSL's stepper workspace is allocated by GSL itself; the output
 * of gd_simulate_alloc() goes through gdi_malloc. */
#ifndef GAITDYN_SIMULATE_H
#define GAITDYN_SIMULATE_H

#include "gaitdyn/core/dynamics.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Inputs at one instant. */
typedef struct gdSimInputs {
  double tau_hip;  /* N·m, hip torque T1 on the thigh, flexion + */
  double tau_knee; /* N·m, actuated knee torque beyond the damper, flexion + */
  double valve;    /* -, damper valve opening (clamped to [min_opening, 1]) */
} gdSimInputs;

/* Input callback: fill in (pre-set to the previous values, initially
 * tau 0 and valve 1) for time t (s) and state q (rad), qd (rad/s). Return
 * GD_OK, or any other status to abort the simulation with it. */
typedef gdStatus (*gdSimInputFn)(double t, const double q[2], const double qd[2],
                                 gdSimInputs* in, void* user);

/* Optional stop test, called after each output sample: nonzero stops the
 * simulation after that sample (e.g. knee back at full extension). */
typedef int (*gdSimStopFn)(double t, const double q[2], const double qd[2], void* user);

typedef enum gdSimMethod {
  GD_SIM_RK8PD = 0, /* Runge-Kutta Prince-Dormand (8, 9): GSL gsl_odeiv2_step_rk8pd */
  GD_SIM_RKF45,     /* Runge-Kutta-Fehlberg (4, 5): gsl_odeiv2_step_rkf45 */
  GD_NSIMMETHOD
} gdSimMethod;

/* Settings of one simulation. */
typedef struct gdSimSettings {
  double duration;    /* s, > 0: simulated time after the initial state */
  double rate;        /* Hz, > 0: output sample rate (samples at t0 + k/rate) */
  gdSimMethod method; /* integrator */
  double abs_tol;     /* rad and rad/s, > 0: absolute local error bound */
  double rel_tol;     /* -, >= 0: relative local error bound */
  double h_init;      /* s, > 0: first trial step */
  long max_steps;     /* > 0: most integrator steps per output interval */
  gdSimInputFn input; /* nullable: NULL = no torques, valve fully open */
  gdSimStopFn stop;   /* nullable: NULL = run the whole duration */
  void* user;         /* passed to input and stop */
} gdSimSettings;

/* 1 s at 1000 Hz, rk8pd, abs 1e-10, rel 1e-10, h_init 1e-4 s, 100000 steps
 * per interval, no inputs, no stop. */
GD_API extern const gdSimSettings gd_simulate_default_settings;

/* One output sample. */
typedef struct gdSimSample {
  double time;       /* s */
  double q[2];       /* rad, [θt, θs] */
  double qd[2];      /* rad/s */
  double qdd[2];     /* rad/s² */
  double tau_hip;    /* N·m, input T1 */
  double tau_knee;   /* N·m, input τk (actuation) */
  double tau_damper; /* N·m, damper torque τd (net knee torque = tau_knee + tau_damper) */
  double valve;      /* -, valve opening requested by the input */
  double energy[2];  /* J, kinetic and potential (gd_energy) */
} gdSimSample;

/* Number of samples a simulation of s writes when not stopped early:
 * floor(duration·rate + 1e-9) + 1 (the initial state included). 0 when
 * duration or rate is not positive and finite. */
GD_API size_t gd_simulate_samples(const gdSimSettings* s);

/* Simulate from the state in d (time, q, qd; hip_acc is held; the rest is
 * ignored) into out[0..cap): out[0] is the initial state. *n receives the
 * number of samples written (also on error: the samples before the
 * failure). On return d holds the last state reached and its warnings
 * (indices = output sample numbers). Returns GD_ERR_ARG for bad settings or
 * cap < gd_simulate_samples(s) (nothing written), GD_ERR_NONFINITE /
 * GD_ERR_SINGULAR when the dynamics fail, GD_ERR_DOMAIN when max_steps is
 * exceeded or the step size underflows (stiff or discontinuous input), or
 * the status returned by the input callback. */
GD_API gdStatus gd_simulate_run(const gdModel* m, gdData* d, const gdSimSettings* s,
                                gdSimSample* out, size_t cap, size_t* n);

/* As gd_simulate_run into a buffer allocated here (gdi_malloc); *out is
 * set to it (NULL on GD_ERR_NOMEM or GD_ERR_ARG) and must be released with
 * gd_free, also on other errors. */
GD_API gdStatus gd_simulate_alloc(const gdModel* m, gdData* d, const gdSimSettings* s,
                                  gdSimSample** out, size_t* n);

/* Same as gd_free (kept for existing callers). */
GD_API void gd_simulate_free(gdSimSample* samples);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_SIMULATE_H */
