/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: closed-loop swing simulation, toe-off to heel strike.
 *
 * Plant: the two-link leg with a fixed hip (paper §II, dynamics.h) and its
 * knee damper (damper.h), integrated by gd_integrate_rk4. Loop, at the
 * controller's own rate fs (zero-order hold, as on hardware): read θt, θ̇t,
 * θk, θ̇k from the state -> gd_ctrl_step -> knee command; hip torque from a
 * recording, from a hip PD toward a target leg angle, or from the
 * controller itself (GEYER) -> `substeps` RK4 steps of 1/(fs·substeps).
 *
 * Heel strike: the leg, having passed the vertical (α < 90°), reaches its
 * most forward point (α̇ changes sign from − to +: swing-leg retraction, the
 * instant a walking leg is put down), or the recorded hip torque ends, or
 * t_max passes (flagged). Ground: a horizontal line at hip height minus the
 * standing leg length (lt + ls + ankle height), unless given.
 *
 * Foot: rigid with the shank (model.h), ankle at neutral; its sole is the
 * segment from heel to toe, ankle_height below the ankle (perpendicular to
 * the shank). Toe clearance = height of the lowest of toe and heel above
 * the ground; a negative minimum means the foot scrapes the ground (no
 * ground force is modelled).
 *
 * gd_swing_init / gd_swing_step are allocation-free (tests/test_rt_noalloc.c);
 * gd_swing_run fills a caller buffer. */
#ifndef GAITDYN_SWING_H
#define GAITDYN_SWING_H

#include <stddef.h>

#include "gaitdyn/core/control.h"
#include "gaitdyn/core/dynamics.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Foot geometry relative to the ankle. */
typedef struct gdFoot {
  double ankle_height; /* m, ankle to sole, perpendicular to the shank (>= 0) */
  double toe;          /* m, ankle to toe along the sole, forward (>= 0) */
  double heel;         /* m, ankle to heel along the sole, backward (>= 0) */
} gdFoot;

/* Source of the hip torque. */
typedef enum gdHipInput {
  GD_HIP_PD = 0,     /* τ = kp (α − α_hip) + kd α̇, limited to ±hip_max */
  GD_HIP_RECORDED,   /* linear interpolation of (hip_time, hip_torque) */
  GD_HIP_CONTROLLER, /* the controller's hip_torque (GEYER) */
  GD_NHIPINPUT
} gdHipInput;

typedef struct gdSwingSettings {
  /* state at toe-off */
  double thigh0;      /* rad, θt (−10°) */
  double knee0;       /* rad, θk (40°) */
  double thigh_rate0; /* rad/s, θ̇t (2.5) */
  double knee_rate0;  /* rad/s, θ̇k (4.0) */
  /* plant */
  double valve;       /* -, damper valve opening (1 = open) */
  int add_damper;     /* 1: use gd_damper_default when the model has no damper */
  int substeps;       /* RK4 steps per controller sample (>= 1; 1) */
  double stop_k;      /* N·m/rad, knee extension stop: τ = −stop_k·θk − stop_b·θ̇k while θk < 0
                         (every prosthetic knee has one; re-evaluated at each substep; 0 = none; 300) */
  double stop_b;      /* N·m·s/rad, damping of the extension stop (5) */
  double t_max;       /* s, longest swing simulated (0.8) */
  /* hip input */
  int hip;              /* gdHipInput */
  double hip_target;    /* rad, α target of the hip PD (70°) */
  double hip_kp;        /* N·m/rad (40) */
  double hip_kd;        /* N·m·s/rad (5) */
  double hip_max;       /* N·m, |τ| limit of the hip PD (0 = none; 50) */
  double speed;         /* m/s, walking speed given to the controller (its α_tgt; 1.3) */
  const double* hip_time;   /* s from toe-off, increasing (GD_HIP_RECORDED, caller-owned) */
  const double* hip_torque; /* N·m, flexion + (GD_HIP_RECORDED) */
  size_t hip_n;             /* samples of the recording (>= 2) */
  /* geometry of the figures */
  gdFoot foot;        /* 0.08 m, 0.15 m toe, 0.05 m heel */
  double ground;      /* m, ground depth below the hip (0 = lt + ls + ankle_height) */
} gdSwingSettings;

GD_API extern const gdSwingSettings gd_swing_default_settings;

/* Why the swing ended. */
typedef enum gdSwingEnd {
  GD_SWING_RUNNING = 0,
  GD_SWING_HEEL_STRIKE, /* the leg reached its most forward point */
  GD_SWING_INPUT_END,   /* the recorded hip torque ended */
  GD_SWING_TIMEOUT,     /* t_max passed */
  GD_SWING_FAILED       /* the dynamics failed (non-finite, singular) */
} gdSwingEnd;

/* The tuning figures of one swing. */
typedef struct gdSwingResult {
  int end;                  /* gdSwingEnd */
  double swing_time;        /* s, toe-off to the end */
  double min_clearance;     /* m, minimum toe clearance: lowest foot point above the ground from
                               the first fall of the clearance after toe-off (the mid-swing
                               minimum of gait analysis; < 0: the foot scrapes) */
  double toe_off_clearance; /* m, the same at toe-off (the fixed hip stands at standing height) */
  double t_min_clearance;   /* s, when */
  double leg_angle_hs;      /* rad, α at the end (from the forward horizontal; 90° vertical) */
  double knee_angle_hs;     /* rad, θk at the end */
  double knee_max;          /* rad, peak knee flexion */
  double peak_knee_torque;  /* N·m, max |controller knee torque| */
  double peak_knee_power;   /* W, max |controller knee torque · θ̇k| */
  double knee_work;         /* J, ∫ τ_cmd θ̇k dt (net work of the knee actuator) */
  double hip_work;          /* J, ∫ T1 θ̇t dt */
  double stop_work;         /* J, ∫ τ_stop θ̇k dt of the extension stop (<= 0 when it absorbs) */
  double damper_energy;     /* J, ∫ −τd θ̇k dt >= 0, dissipated in the damper */
  double energy_change;     /* J, (kinetic + potential) at the end minus at toe-off; the balance
                               energy_change = hip_work + knee_work + stop_work − damper_energy
                               holds to the integration error (tests/test_swing.c) */
  double peak_hip_torque;   /* N·m, max |T1| */
  long steps;               /* controller samples */
  int scraped;              /* 1 when min_clearance < 0 */
} gdSwingResult;

/* One trajectory sample (at the controller rate). */
typedef struct gdSwingSample {
  double time;         /* s from toe-off */
  double thigh;        /* rad, θt */
  double knee;         /* rad, θk */
  double thigh_rate;   /* rad/s */
  double knee_rate;    /* rad/s */
  double leg_angle;    /* rad, α */
  double leg_rate;     /* rad/s, α̇ */
  double leg_length;   /* m, L */
  double clearance;    /* m, lowest foot point above the ground */
  double knee_torque;  /* N·m, controller command (held over the next interval) */
  double damper_torque;/* N·m, damper at this state */
  double hip_torque;   /* N·m, held over the next interval */
  int state;           /* gdCtrlState */
} gdSwingSample;

/* Simulation state (members private). Do not move it after gd_swing_init:
 * the controller points at cs inside. */
typedef struct gdSwingSim {
  gdModel model;          /* copy of the model (with the default damper if added) */
  gdSwingSettings s;      /* copy of the settings */
  gdCtrlSettings cs;      /* controller settings, lengths from the model */
  gdController ctrl;
  gdData d;
  double sc[4];           /* sin θt, cos θt, sin θs, cos θs of d.q (shared by the figures and RK4) */
  double beta_sc[2];      /* sin β, cos β of the model's damper (once per swing) */
  double dt;              /* s, controller period */
  double ground_y;        /* m, ground height (negative, hip frame) */
  double e0;              /* J, energy at toe-off */
  double tau_knee, tau_hip; /* N·m, commands held over the current interval */
  double p_damper;        /* W, damper power at the current state */
  double alpha_prev;      /* rad */
  int passed_vertical;    /* α < 90° seen */
  int mtc_window;         /* the clearance has started to fall */
  double clear_prev;      /* m, clearance of the previous sample */
  size_t hip_i;           /* cursor in the recording */
  int done;               /* 1 after the end */
  gdSwingSample last;     /* sample of the current state */
  gdSwingSample applied;  /* state at the start of the last interval with its commands */
  gdSwingResult r;        /* running figures */
} gdSwingSim;

/* Check s against m: message naming the field in err (nullable). */
GD_API gdStatus gd_swing_check(const gdSwingSettings* s, char* err, size_t err_sz);

/* Prepare a swing: copy m (finalized), s and cs (its thigh and shank
 * lengths are replaced by the model's), initialise the controller at toe-off
 * (gd_ctrl_start_swing) and the leg at the toe-off state. GD_ERR_ARG /
 * GD_ERR_MODEL with a message in err. No allocation. */
GD_API gdStatus gd_swing_init(gdSwingSim* sim, const gdModel* m, const gdSwingSettings* s,
                              const gdCtrlSettings* cs, char* err, size_t err_sz);

/* One controller sample: commands from the current state, then the RK4
 * substeps, then the figures and the heel-strike test. sim->last holds the
 * sample of the state before the step; sim->done is set at the end. No
 * allocation, constant cost. GD_ERR_NONFINITE / GD_ERR_SINGULAR when the
 * dynamics fail (done, end = GD_SWING_FAILED). */
GD_API gdStatus gd_swing_step(gdSwingSim* sim);

/* Run a whole swing. traj (nullable) receives up to cap samples (one per
 * controller sample plus the final state); *n (nullable) the count written.
 * res receives the figures. Needs no allocation; the trajectory is cut at
 * cap (the figures are still complete). */
GD_API gdStatus gd_swing_run(const gdModel* m, const gdSwingSettings* s, const gdCtrlSettings* cs,
                             gdSwingResult* res, gdSwingSample* traj, size_t cap, size_t* n,
                             char* err, size_t err_sz);

/* Height of the lowest foot point (toe or heel) above the ground (m) for
 * the state q = [θt, θs] of a leg with lengths lt, ls, foot f, ground depth
 * ground (m below the hip, > 0). */
GD_API double gd_swing_clearance(double lt, double ls, const gdFoot* f, double ground,
                                 const double q[2]);

/* Static text for a gdSwingEnd. */
GD_API const char* gd_swing_end_str(int end);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_SWING_H */
