/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn CLI: hip and knee angle, velocity and torque series for the
 * `capacity` and `actuator` commands, from a table (inverse-dynamics output,
 * moments per kg, or angles to run inverse dynamics on) or from the synthetic
 * walker ("synth:SPEED"). Prints its own messages ("gaitdyn <cmd>: ...") and
 * returns CLI exit codes. */
#ifndef GAITDYN_CLI_STRENGTH_INPUT_H
#define GAITDYN_CLI_STRENGTH_INPUT_H

#include <stddef.h>

#include "gaitdyn/core/model.h"

/* Joint series, index 0 = hip, 1 = knee; Anderson/gaitdyn senses: angles
 * hip flexion and knee flexion (rad), velocities flexion + (rad/s), torques
 * flexion + (N·m; the knee's is the NET torque, damper included). */
typedef struct gdCliJoints {
  size_t n;
  double* time;      /* s */
  double* angle[2];  /* rad */
  double* vel[2];    /* rad/s */
  double* tau[2];    /* N·m, net */
  double* damper;    /* N·m, passive damper torque at the knee (NULL: none) */
  int inverse_ran;   /* torques from gaitdyn's two-link inverse dynamics */
  char model_desc[256];
  double speed;      /* m/s (synthetic walker; NaN for files) */
  double* hs;        /* s, heel strikes of the leg (synthetic walker; else NULL) */
  size_t nhs;
  double* to;        /* s, toe-offs */
  size_t nto;
  char source[4096]; /* the file path or "synthetic walker 1.20 m/s" */
} gdCliJoints;

/* Help text describing the accepted columns. */
extern const char gd_cli_joints_help[];

/* Load from file path (CSV, .mot/.sto). mass (kg) scales *_Nm_per_kg
 * columns; m runs inverse dynamics when the file has no torque columns.
 * Returns 0 or the exit code (message printed). J is zeroed first; free it
 * with gd_cli_joints_free() after any return. */
int gd_cli_joints_file(gdCliJoints* J, const char* cmd, const char* path, double mass, const gdModel* m);

/* The right leg of the synthetic walker at speed (m/s) with the model's
 * segment lengths, n_strides strides, 200 Hz; its angles through the trial
 * pipeline (6 Hz zero-lag low-pass, derivatives, inverse dynamics with the
 * hip's linear acceleration); its exact heel strikes and toe-offs. Returns 0
 * or the exit code. */
int gd_cli_joints_synth(gdCliJoints* J, const char* cmd, double speed, int n_strides, const gdModel* m);

void gd_cli_joints_free(gdCliJoints* J);

/* Heel strikes and toe-offs from a vertical ground-reaction force column:
 * spec "FILE:COLUMN" (CSV or .mot/.sto; gaps allowed), crossings of
 * threshold N (gd_capacity_contact_events). Returns 0 or the exit code. */
int gd_cli_grf_events(const char* cmd, const char* spec, double threshold, double* hs, size_t cap, size_t* nhs,
                      double* to, size_t* nto);

/* Help lines of --grf and --grf-threshold. */
extern const char gd_cli_grf_help[];

#endif
