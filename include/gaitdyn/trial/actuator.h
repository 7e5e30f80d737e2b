/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: actuator demand of a powered knee (or hip) and a motor check.
 *
 * Paper section VII asks for the motor torque a prosthetic knee needs at
 * different walking speeds. From a joint-torque time series (inverse dynamics
 * of a recorded trial, or of the simulator's synthetic walking) this module
 * computes, per stride and over a chosen window (whole stride HS→HS, or
 * swing TO→HS where the two-link model without ground reaction holds):
 *
 *   actuator torque  τa = τ − τd           (net joint torque minus the passive
 *                                           damper torque, when a damper exists)
 *   power            P  = τa · ω           (W, ω joint flexion rate; + = the
 *                                           actuator does positive work)
 *   peak |τa|, RMS τa = sqrt(∫τa² dt / T), peak +P, peak −P,
 *   W+ = ∫max(P, 0) dt, W− = ∫min(P, 0) dt, W = W+ + W− = ∫P dt
 *                                          (P piecewise linear between samples,
 *                                           split exactly at its zero crossings)
 *   damper work Wd = ∫τd ω dt and its share of the net negative work,
 *   the torque-speed operating points and the 101-point cycle of τa and ω.
 *
 * The motor + gearbox check (gdMotor, loaded from JSON by gd_motor_json_load):
 *   joint speed limit   ω_nl / N           (N = gear ratio)
 *   motor torque        τm = τa / (N η)    when P ≥ 0 (motor drives the joint)
 *                       τm = τa η / N      when P < 0 (joint back-drives the gears)
 *   motor speed         ωm = ω N
 *   envelope            T_env(ωm) = min(T_peak, T_stall (1 − |ωm|/ω_nl)), T_stall
 *                       defaulting to T_peak (conservative straight line)
 *   margins (≥ 0 passes) torque 1 − max|τm|/T_peak; speed 1 − max|ωm|/ω_nl;
 *                        RMS 1 − RMS(τm)/T_cont; envelope min (T_env − |τm|)/T_peak.
 *
 * Offline analysis code: allocates through the library's allocator; never
 * prints. */
#ifndef GAITDYN_ACTUATOR_H
#define GAITDYN_ACTUATOR_H

#include <stddef.h>

#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GD_ACTUATOR_LABEL_MAX 128

/* A DC motor with a gearbox. Motor-side values. */
typedef struct gdMotor {
  char name[GD_ACTUATOR_LABEL_MAX];
  double continuous_torque; /* N·m at the motor shaft, thermal (nominal) limit, > 0 */
  double peak_torque;       /* N·m at the motor shaft, short-term limit, ≥ continuous */
  double stall_torque;      /* N·m at the motor shaft for the speed line; 0 = peak_torque */
  double no_load_speed;     /* rad/s at the motor shaft, > 0 */
  double ratio;             /* -, gearbox reduction N (joint speed = motor speed / N), > 0 */
  double efficiency;        /* -, gearbox efficiency η in (0, 1] */
} gdMotor;

/* Validate a motor; GD_ERR_ARG with the field named in err. */
GD_API gdStatus gd_actuator_motor_check(const gdMotor* m, char* err, size_t err_sz);

/* Read a motor from a JSON object (src/trial/motor_json.c, cJSON). Keys:
 *   "name" (string, optional),
 *   "continuous_torque_Nm", "peak_torque_Nm" (numbers, motor shaft),
 *   "stall_torque_Nm" (optional),
 *   "no_load_speed_rpm" or "no_load_speed_rad_s" (one of them),
 *   "gear_ratio", "efficiency" (0..1].
 * Unknown keys are errors (typos must not pass silently). Errors name the
 * file and the key ("motor.json: key \"gear_ratio\": expected a positive
 * number") or the line and column of a syntax error. */
GD_API gdStatus gd_motor_json_load(gdMotor* m, const char* path, char* err, size_t err_sz);
GD_API gdStatus gd_motor_json_parse(gdMotor* m, const char* text, size_t len, const char* what,
                                    char* err, size_t err_sz);

/* Window of each stride over which the demand is measured. */
typedef enum gdActuatorWindow {
  GD_WINDOW_STRIDE = 0, /* heel strike to the next heel strike */
  GD_WINDOW_SWING,      /* toe-off to the next heel strike (needs toe-offs) */
  GD_WINDOW_STANCE,     /* heel strike to toe-off (needs toe-offs) */
  GD_WINDOW_ALL,        /* the whole record as one window (no events needed) */
  GD_NWINDOW
} gdActuatorWindow;

/* One trial of one joint. Arrays of n samples unless noted. */
typedef struct gdActuatorInput {
  char label[GD_ACTUATOR_LABEL_MAX]; /* e.g. file name or "synthetic 1.2 m/s" */
  double speed;               /* m/s, walking speed (NaN if unknown), for reports */
  size_t n;                   /* ≥ 2 */
  const double* time;         /* s, strictly increasing */
  const double* velocity;     /* rad/s, joint flexion rate */
  const double* torque;       /* N·m, net joint torque, flexion + */
  const double* damper_torque;/* N·m, passive damper torque, flexion + (nullable: none) */
  const double* heel_strike;  /* s, increasing (nullable if count 0) */
  size_t n_heel_strike;
  const double* toe_off;      /* s, increasing (nullable if count 0) */
  size_t n_toe_off;
  gdActuatorWindow window;
} gdActuatorInput;

/* Demand over one window. */
typedef struct gdActuatorStride {
  double t0, t1;          /* s, window */
  double peak_torque;     /* N·m, max |τa| */
  double rms_torque;      /* N·m */
  double peak_power_pos;  /* W, max P (≥ 0) */
  double peak_power_neg;  /* W, min P (≤ 0) */
  double work_pos;        /* J, ∫max(P,0) */
  double work_neg;        /* J, ∫min(P,0) */
  double work;            /* J, ∫P */
  double peak_speed;      /* rad/s, max |ω| */
  double damper_work;     /* J, ∫τd ω (≤ 0 for a dissipative damper; 0 without) */
  double net_work_neg;    /* J, ∫min(τ ω, 0) of the net torque */
  double damper_share;    /* -, damper_work / net_work_neg (NaN without damper or net_work_neg 0) */
  double damper_peak;     /* N·m, max |τd| */
} gdActuatorStride;

/* Summary across windows: mean, SD (sample; 0 for one) and max. */
typedef struct gdActuatorStat {
  double mean, sd, max;
} gdActuatorStat;

/* Result of the motor check for one trial. */
typedef struct gdActuatorCheck {
  double joint_peak_torque;   /* N·m, T_peak N η */
  double joint_cont_torque;   /* N·m, T_cont N η */
  double joint_max_speed;     /* rad/s, ω_nl / N */
  double motor_peak_torque;   /* N·m, max |τm| over the windows */
  double motor_rms_torque;    /* N·m, RMS τm over all windows together */
  double motor_peak_speed;    /* rad/s, max |ωm| */
  double torque_margin;       /* -, 1 − max|τm|/T_peak */
  double speed_margin;        /* -, 1 − max|ωm|/ω_nl */
  double rms_margin;          /* -, 1 − RMS τm / T_cont */
  double envelope_margin;     /* -, min (T_env(ωm) − |τm|) / T_peak */
  double t_worst;             /* s, sample of the envelope minimum */
  int pass;                   /* 1 when every margin ≥ 0 */
} gdActuatorCheck;

/* Result of gd_actuator_run(). Free with gd_actuator_free(). */
typedef struct gdActuatorResult {
  char label[GD_ACTUATOR_LABEL_MAX];
  double speed;               /* m/s, copied */
  gdActuatorWindow window;
  int has_damper;
  size_t n_windows;
  gdActuatorStride* win;      /* n_windows */
  gdActuatorStat peak_torque, rms_torque, peak_power_pos, peak_power_neg, work_pos, work_neg,
      work, peak_speed, damper_share;
  /* operating points: every sample inside a window */
  size_t n_points;
  double* op_speed;           /* rad/s, ω */
  double* op_torque;          /* N·m, τa */
  double* op_power;           /* W */
  /* 101-point cycle over the windows (mean across windows) */
  int n_cycle;
  double* cycle_torque;       /* N·m, mean τa, n_cycle (NULL when no window) */
  double* cycle_torque_sd;    /* N·m */
  double* cycle_speed;        /* rad/s, mean ω */
  int has_check;
  gdActuatorCheck check;      /* valid when has_check */
} gdActuatorResult;

/* Demand of one trial, checked against motor (nullable: no check).
 * GD_ERR_ARG (NULL, n < 2, time not increasing, window needs toe-offs that
 * are not given, bad motor), GD_ERR_NONFINITE naming the sample, GD_ERR_NODATA
 * when no complete window lies inside the data, GD_ERR_NOMEM. *out NULL on
 * error. err (nullable) gets a message. */
GD_API gdStatus gd_actuator_run(const gdActuatorInput* in, const gdMotor* motor,
                                gdActuatorResult** out, char* err, size_t err_sz);

/* Free a result; NULL accepted. */
GD_API void gd_actuator_free(gdActuatorResult* r);

/* Work of the piecewise-linear power P(time) on [t0, t1] (clipped to the
 * data), split into its positive and negative parts at the exact zero
 * crossings; pos/neg nullable; returns ∫P dt (J). Pure, no heap. */
GD_API double gd_actuator_work(const double* time, const double* power, size_t n, double t0,
                               double t1, double* pos, double* neg);

/* Static names "stride", "swing", "stance", "all"; parse them back
 * (GD_ERR_ARG when unknown). */
GD_API const char* gd_actuator_window_str(gdActuatorWindow w);
GD_API gdStatus gd_actuator_window_parse(const char* text, gdActuatorWindow* out);

/* The results of several trials (one per walking speed) as a JSON document
 * (src/trial/actuator_json.c, cJSON), units in the key names:
 *   {"joint": joint, "motor": {...} | null,
 *    "trials": [{"label", "speed_m_s", "window", "n_windows", "has_damper",
 *                "windows": [{t0_s, t1_s, peak_torque_Nm, rms_torque_Nm,
 *                             peak_power_pos_W, peak_power_neg_W, work_pos_J,
 *                             work_neg_J, work_J, peak_speed_rad_s, damper_work_J,
 *                             damper_share, damper_peak_Nm}],
 *                "summary": {<same names>: {mean, sd, max}},
 *                "check": {...margins..., "pass": bool} | null,
 *                "operating_points": {speed_rad_s, torque_Nm, power_W},
 *                "cycle": {gait_cycle_pct, torque_mean_Nm, torque_sd_Nm,
 *                          speed_mean_rad_s}}]}
 * Non-finite numbers are written as null. *text receives a NUL-terminated
 * string to free with gd_free(). GD_ERR_ARG, GD_ERR_NOMEM. */
GD_API gdStatus gd_actuator_json(char** text, const char* joint, const gdActuatorResult* const* res,
                                 size_t n, const gdMotor* motor, char* err, size_t err_sz);
/* Same as gd_free (kept for existing callers). */
GD_API void gd_actuator_json_free(char* text);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_ACTUATOR_H */
