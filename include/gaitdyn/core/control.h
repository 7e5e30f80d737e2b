/* SPDX-License-Identifier: MIT */
/* gaitdyn: knee (and hip/ankle) controllers of the per-sample core.
 *
 * Paper section III (the three-phase swing controller), docs/methods.md §5.1
 * (the Desai-Geyer / Thatte-Geyer swing-leg logic it comes from), §5.2
 * (finite-state impedance control, Sup/Goldfarb style, two parameter sets),
 * and a low-level PD tracker with torque and torque-rate limits.
 *
 * Use (Fusion style: settings + const defaults + caller-owned state + step):
 *
 *     gdCtrlSettings s = gd_ctrl_default_settings;   // then edit fields
 *     gdController c;
 *     if (gd_ctrl_init(&c, &s) != GD_OK) ...;        // validates s once
 *     for (;;) { gdCtrlSample in = ...; gdCtrlCommand out;
 *                gd_ctrl_step(&c, &in, &out); }       // once per sample
 *
 * The controller keeps a pointer to the settings: they must stay alive and
 * unchanged while the controller is used (on a microcontroller they can be
 * `const` in flash; the mutable state, sizeof(gdController), stays small).
 * gd_ctrl_step does no heap allocation, no I/O, no locks and no loops: its
 * cost is constant (for the swing controllers one sin/cos pair, inlined in
 * the double build, one sqrt and two divisions: φ comes from the tangent
 * rule φ = θk/2 + atan(κ tan(θk/2)), κ = (ls − lt)/(ls + lt), by a short
 * series, equal to the atan2 form below; a few multiply-adds for impedance
 * and PD).
 *
 * All quantities are SI and all arithmetic is gdReal (types.h), so defining
 * GD_USE_SINGLE gives a float build. Angle convention (docs/conventions.md §1, §9): θt thigh
 * angle from the downward vertical, forward +; θk = θt + θs knee flexion
 * (0 straight, flexed +); ankle angle dorsiflexion + (plantarflexion −).
 * Every torque is a flexion torque (+ flexes the joint; for the hip + flexes
 * the hip, i.e. swings the thigh forward; for the ankle + dorsiflexes).
 *
 * Leg geometry (docs/paper-errata.md §3-§4, the corrected eq. 2.10-2.11):
 *   L  = sqrt(lt² + ls² + 2 lt ls cos θk)                 leg length, hip-ankle
 *   φ  = atan2(ls sin θk, lt + ls cos θk)                  angle at the hip
 *   α  = π/2 − θt + φ                                      leg angle from the
 *        horizontal, forward side: 90° = leg vertical, < 90° = foot in front
 *   α̇  = −θ̇t + ls (ls + lt cos θk) / L² · θ̇k               analytic rate
 * α̇ < 0 while the leg swings forward. */
#ifndef GAITDYN_CONTROL_H
#define GAITDYN_CONTROL_H

#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------------ */
/* low-level PD tracker with torque and torque-rate limits (pdtrack.c)      */

/* Settings of the PD tracker / output limiter. 0 turns a limit off. */
typedef struct gdPdTrackSettings {
  gdReal kp;          /* N·m/rad, position gain (>= 0) */
  gdReal kd;          /* N·m·s/rad, rate gain (>= 0) */
  gdReal torque_max;  /* N·m, |τ| limit (>= 0; 0 = no limit) */
  gdReal rate_max;    /* N·m/s, |dτ/dt| limit (>= 0; 0 = no limit) */
  gdReal sample_rate; /* Hz, step rate (> 0) */
} gdPdTrackSettings;

/* kp 100 N·m/rad, kd 2 N·m·s/rad, 100 N·m, 20000 N·m/s, 1000 Hz. */
GD_API extern const gdPdTrackSettings gd_pdtrack_default_settings;

/* saturation flags of the limiter (gdPdTrack.saturated, gdCtrlCommand) */
#define GD_SAT_TORQUE 1u /* the torque limit clipped this step */
#define GD_SAT_RATE 2u   /* the rate limit clipped this step */

/* PD tracker state (members private). */
typedef struct gdPdTrack {
  gdReal kp, kd;       /* copied gains */
  gdReal torque_max;   /* N·m, +inf when off */
  gdReal dtau_max;     /* N·m per step, +inf when off */
  gdReal tau;          /* N·m, last output */
  unsigned saturated;  /* GD_SAT_* of the last step */
  int started;         /* 0 until the first output (no rate limit on it) */
} gdPdTrack;

/* Initialise p from s. GD_ERR_ARG on NULL, a negative or non-finite value,
 * or sample_rate <= 0. */
GD_API gdStatus gd_pdtrack_init(gdPdTrack* p, const gdPdTrackSettings* s);

/* One PD step: τ = kp (θref − θ) + kd (θ̇ref − θ̇) + τff, then limited
 * (gd_pdtrack_limit). Returns the output torque (N·m). */
GD_API gdReal gd_pdtrack_step(gdPdTrack* p, gdReal theta_ref, gdReal rate_ref, gdReal theta,
                              gdReal rate, gdReal tau_ff);

/* Limit a desired torque: clip to ±torque_max, then move from the last
 * output by at most rate_max / sample_rate. Records GD_SAT_* flags. A
 * non-finite request yields the last output (0 at start). */
GD_API gdReal gd_pdtrack_limit(gdPdTrack* p, gdReal tau_desired);

/* ------------------------------------------------------------------------ */
/* controllers (controller.c)                                               */

typedef enum gdCtrlType {
  GD_CTRL_PASSIVE = 0, /* zero command (the damper alone) */
  GD_CTRL_PAPER,       /* paper §III three-phase swing controller */
  GD_CTRL_GEYER,       /* swing-leg logic of docs/methods.md §5.1 (knee + hip) */
  GD_CTRL_IMPEDANCE,   /* finite-state impedance, docs/methods.md §5.2 */
  GD_CTRL_PD,          /* knee PD tracking of a reference in the sample */
  GD_NCTRLTYPE
} gdCtrlType;

/* Controller states. The swing controllers (PAPER, GEYER) start in STANCE;
 * IMPEDANCE cycles IMP_0 → IMP_1 → IMP_2 → IMP_3 → IMP_0 (set A: stance 1,
 * stance 2, swing 1, swing 2; set B: early stance, late stance, early
 * swing, late swing). */
typedef enum gdCtrlState {
  GD_CS_STANCE = 0,  /* foot loaded; swing controllers output 0 */
  GD_CS_PASSIVE,     /* PAPER phase 1: passive flexion, τ = 0 (sufficiency decided once per
                        swing, at the flexion peak or the end of the passive window) */
  GD_CS_ACTIVE,      /* PAPER phase 2: active flexion τ = −k·min(α̇, 0) while L > Lclr */
  GD_CS_EXTEND,      /* PAPER phase 3 (α < alpha_extend): stop and extend, τ = −ke (θk − θe) − be θ̇k */
  GD_CS_FLEXION,     /* GEYER: flexion, τ = −k_flex·min(α̇, 0) */
  GD_CS_HOLD,        /* GEYER: hold */
  GD_CS_STOP,        /* GEYER: hold + stop */
  GD_CS_STOP_EXTEND, /* GEYER: hold + stop + extend */
  GD_CS_IMP_0,       /* IMPEDANCE state 0 */
  GD_CS_IMP_1,       /* IMPEDANCE state 1 */
  GD_CS_IMP_2,       /* IMPEDANCE state 2 */
  GD_CS_IMP_3,       /* IMPEDANCE state 3 */
  GD_CS_TRACK,       /* PD tracking */
  GD_NCTRLSTATE
} gdCtrlState;

/* Static, non-NULL name of a state ("stance", "passive", ...). */
GD_API const char* gd_ctrl_state_str(int state);
/* Static, non-NULL name of a type ("passive", "paper", "geyer", "impedance", "pd"). */
GD_API const char* gd_ctrl_type_str(int type);

/* Signals an impedance guard can test. */
typedef enum gdCtrlSignal {
  GD_SIG_NONE = 0,    /* unused condition slot (always true) */
  GD_SIG_KNEE_ANGLE,  /* rad, θk */
  GD_SIG_KNEE_RATE,   /* rad/s, θ̇k */
  GD_SIG_ANKLE_ANGLE, /* rad, dorsiflexion + */
  GD_SIG_ANKLE_RATE,  /* rad/s */
  GD_SIG_LOAD,        /* -, load / body_weight */
  GD_SIG_TIME,        /* s, time in the current state */
  GD_NSIGNAL
} gdCtrlSignal;

/* One guard condition: signal > threshold (above = 1) or < threshold. */
typedef struct gdCtrlCond {
  int signal;       /* gdCtrlSignal */
  int above;        /* 1: signal > threshold; 0: signal < threshold */
  gdReal threshold; /* in the signal's SI unit (fraction of BW for LOAD) */
} gdCtrlCond;

/* Impedance of one joint in one state (docs/methods.md §5.2):
 *   τ = −k (θ − θe)·[θ < spring_below] − k3 (θ − θc)³·[cubic_below == 0 or θ < θc] − b θ̇ */
typedef struct gdImpJoint {
  gdReal k;            /* N·m/rad, linear stiffness (>= 0) */
  gdReal b;            /* N·m·s/rad, damping (>= 0) */
  gdReal theta_e;      /* rad, equilibrium angle */
  gdReal k3;           /* N·m/rad³, cubic stiffness (>= 0; 0 = off) */
  gdReal theta_c;      /* rad, centre of the cubic term */
  int cubic_below;     /* 1: cubic term only while θ < θc (one-sided) */
  gdReal spring_below; /* rad, linear spring only while θ < this (GD_IMP_ALWAYS = always) */
} gdImpJoint;

#define GD_IMP_ALWAYS ((gdReal)1e30)

/* One impedance state: both joints and its exit guard to the next state
 * (index + 1 mod 4): all conditions (any = 0) or any condition (any = 1). */
typedef struct gdImpState {
  gdImpJoint knee, ankle;
  gdCtrlCond cond[2];
  int any;
} gdImpState;

typedef struct gdImpSettings {
  gdImpState state[4];
} gdImpSettings;

/* Parameter set A: "Vanderbilt prosthetic control" as implemented by Thatte
 * & Geyer 2016 (docs/methods.md §5.2), converted from N·m/deg to N·m/rad. "Foot
 * unloaded" = load < 0.05 BW and "ground contact with pad compression" =
 * load > 0.10 BW (no pad sensor here; our choice, docs/controller.md). */
GD_API extern const gdImpSettings gd_imp_set_a;
/* Parameter set B: Open-Source Leg example FSM (Neurobionics Lab), gains in
 * N·m/rad as in the source. Its knee-velocity guard "< 3" compares with
 * rad/s in the source code (while its angle thresholds are degrees); set B
 * keeps 3 rad/s (= 171.9°/s) as the source runs it (docs/controller.md). */
GD_API extern const gdImpSettings gd_imp_set_b;

/* Controller settings. Units in each comment; a value of 0 turns the
 * marked features off. */
typedef struct gdCtrlSettings {
  int type;                 /* gdCtrlType */
  gdReal sample_rate;       /* Hz, controller rate (> 0) */
  gdReal thigh_length;      /* m, hip to knee lt (> 0) */
  gdReal shank_length;      /* m, knee to ankle ls (> 0) */
  gdReal body_weight;       /* N, load thresholds are fractions of it (> 0) */
  gdReal contact_load;      /* -, foot loaded (heel strike) when load > contact_load·BW */
  gdReal unload_load;       /* -, foot unloaded (toe-off) when load < unload_load·BW */
  gdReal rate_filter;       /* 1/s, bandwidth of a first-order low-pass on α̇ (0 = off) */

  /* target leg angle, SIMBICON style (§5.1): α_tgt = α0 − c_d·d − c_v·v */
  gdReal alpha0;            /* rad, 85° */
  gdReal c_d;               /* rad/m, 5°/m */
  gdReal c_v;               /* rad·s/m, 5°·s/m */
  gdReal dalpha_thr;        /* rad, stop when α < α_tgt + dalpha_thr (8°) */
  gdReal clearance_ratio;   /* -, flexion sufficient once L < clearance_ratio·(lt + ls) (0.9) */

  /* PAPER three-phase controller */
  gdReal k_flex;            /* N·m·s/rad, flexion gain k of τ = −k·min(α̇, 0) (13) */
  gdReal passive_time;      /* s, the passive window: if the knee is still flexing this long after
                               toe-off with L > Lclr, active flexion starts (0.1) */
  gdReal passive_rate_min;  /* rad/s, the passive flexion peak is the first sample with θ̇k below
                               this; flexion is insufficient if L > Lclr there (0.5) */
  gdReal alpha_extend;      /* rad, phase 3 (stop and extend) starts once α < alpha_extend (80°:
                               the foot has passed under the hip; earlier extension lowers the
                               foot at mid-swing) */
  gdReal k_extend;          /* N·m/rad, phase-3 stiffness ke toward θe (30) */
  gdReal b_extend;          /* N·m·s/rad, phase-3 damping be (1.5) */
  gdReal theta_extend;      /* rad, phase-3 knee target θe (5°) */

  /* GEYER swing-leg logic (docs/methods.md §5.1 constants) */
  gdReal rate_delay;        /* s, α̇ reads 0 for this long after toe-off (0.1) */
  gdReal k_h1;              /* N·m·s/rad, hold damping of knee flexion (5.5) */
  gdReal k_h2;              /* N·m·s³/rad³, hold resistance to early extension (5.5) */
  gdReal k_stop;            /* N·m/rad, stop gain (250) */
  gdReal dalpha_max;        /* rad/s, stop fades out at α̇ = dalpha_max (10) */
  gdReal k_ext;             /* N·m/m, extend gain on the leg-length deficit (200) */
  gdReal hip_kp;            /* N·m/rad, swing hip PD toward α_tgt (110) */
  gdReal hip_kd;            /* N·m·s/rad, swing hip damping on α̇ (8.5) */

  /* IMPEDANCE */
  gdImpSettings imp;        /* four states (default: set A) */

  /* PD mode gains and the output limiter of every type (torque_max,
   * rate_max apply to the knee command; sample_rate here is ignored, the
   * controller's own rate is used) */
  gdPdTrackSettings pd;
} gdCtrlSettings;

/* Defaults: type PAPER at 1000 Hz, lt 0.45 m, ls 0.43 m, BW 735.75 N
 * (75 kg), contact 0.10, unload 0.05, constants above, impedance set A,
 * PD 100 N·m/rad / 2 N·m·s/rad limited to 100 N·m and 20000 N·m/s. */
GD_API extern const gdCtrlSettings gd_ctrl_default_settings;

/* Sensor sample fed to gd_ctrl_step (SI; fields a controller does not use
 * are ignored). */
typedef struct gdCtrlSample {
  gdReal thigh_angle;    /* rad, θt */
  gdReal thigh_rate;     /* rad/s */
  gdReal knee_angle;     /* rad, θk flexion + */
  gdReal knee_rate;      /* rad/s */
  gdReal ankle_angle;    /* rad, dorsiflexion + (IMPEDANCE) */
  gdReal ankle_rate;     /* rad/s (IMPEDANCE) */
  gdReal load;           /* N, axial load on the leg (>= 0; contact and unloading) */
  gdReal hip_speed;      /* m/s, forward hip speed v (α_tgt of PAPER/GEYER; 0 if unknown, finite) */
  gdReal stance_offset;  /* m, d = hip x − stance ankle x (α_tgt; 0 if unknown, finite) */
  gdReal knee_ref;       /* rad, PD reference angle */
  gdReal knee_rate_ref;  /* rad/s, PD reference rate */
  gdReal knee_torque_ff; /* N·m, PD feed-forward */
} gdCtrlSample;

/* Output of one step. */
typedef struct gdCtrlCommand {
  gdReal knee_torque;  /* N·m, flexion +, after the limiter */
  gdReal hip_torque;   /* N·m, flexion + (GEYER swing only, else 0; not limited) */
  gdReal ankle_torque; /* N·m, dorsiflexion + (IMPEDANCE only; not limited) */
  gdReal leg_angle;    /* rad, α (swing types; 0 otherwise) */
  gdReal leg_rate;     /* rad/s, α̇ as used by the controller (filtered/delayed) */
  gdReal leg_length;   /* m, L (swing types; 0 otherwise) */
  gdReal alpha_target; /* rad, α_tgt (swing types) */
  int state;           /* gdCtrlState after this step */
  int changed;         /* 1 if the state changed in this step */
  unsigned saturated;  /* GD_SAT_* flags of the knee limiter */
} gdCtrlCommand;

/* Controller state (members private; caller-owned, no heap). */
typedef struct gdController {
  const gdCtrlSettings* s; /* settings, caller-owned, must outlive the controller */
  gdReal dt;               /* s, 1 / sample_rate */
  gdReal inv_bw;           /* 1/N, 1 / body_weight */
  gdReal leg_clr;          /* m, clearance_ratio·(lt + ls) */
  gdReal leg_full;         /* m, lt + ls */
  gdReal rate_a;           /* -, low-pass coefficient of α̇ (1 = unfiltered) */
  gdReal dalpha;           /* rad/s, filtered α̇ */
  gdReal t_state;          /* s, time in the current state */
  gdReal t_swing;          /* s, time since toe-off */
  int state;               /* gdCtrlState */
  int filter_started;      /* 0 until the α̇ filter has a sample */
  int peak_seen;           /* PAPER: the knee has stopped flexing once since toe-off */
  long steps;              /* steps since init */
  gdPdTrack pd;            /* PD gains and the knee output limiter */
} gdController;

/* Check every field of s; on failure write "field: what is expected" into
 * err (nullable) and return GD_ERR_ARG. */
GD_API gdStatus gd_ctrl_check(const gdCtrlSettings* s, char* err, size_t err_sz);

/* Validate s (gd_ctrl_check) and set c to its initial state (STANCE for the
 * swing types, IMP_0, TRACK). c keeps the pointer s. */
GD_API gdStatus gd_ctrl_init(gdController* c, const gdCtrlSettings* s);

/* Put an initialised controller at toe-off: the first swing state of its
 * type (PASSIVE, FLEXION, IMP_2) with the swing clock at 0. Used by the
 * swing simulation, which starts at toe-off. */
GD_API void gd_ctrl_start_swing(gdController* c);

/* One controller step at the controller's rate (guards are evaluated on the
 * sample first; the command is that of the state after the transition).
 * GD_ERR_ARG on NULL; GD_ERR_NONFINITE if an input the type reads is NaN/Inf
 * (knee angle and rate, load; PAPER/GEYER also thigh angle and rate, hip
 * speed, stance offset): then out holds the last limited torque and the state
 * does not change. Ankle inputs that are not finite give 0 ankle torque.
 * O(1), no heap. */
GD_API gdStatus gd_ctrl_step(gdController* c, const gdCtrlSample* in, gdCtrlCommand* out);

/* Leg geometry in gdReal (the formulas at the top of this header): leg
 * length L (m), leg angle α (rad) and its rate α̇ (rad/s) from θt, θ̇t, θk,
 * θ̇k. Any output pointer may be NULL. */
GD_API void gd_ctrl_leg(gdReal lt, gdReal ls, gdReal theta_t, gdReal rate_t, gdReal theta_k,
                        gdReal rate_k, gdReal* length, gdReal* alpha, gdReal* alpha_rate);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_CONTROL_H */
