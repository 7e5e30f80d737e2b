/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: what the files of the main job share (analysis layer, private).
 *
 *   analyze.c         the job: inputs -> leg analyses -> results folder
 *   analyze_input.c   kinematics of recorded inputs (angle tables, IK, markers)
 *   analyze_gyro.c    gyroscope recordings, and the synthetic walker's sensor check
 *   analyze_write.c   the files of the results folder (docs/results.md)
 *   analyze_kinetics.c, analyze_speed.c   whole-cycle kinetics, walking speed */
#ifndef GAITDYN_ANALYZE_INTERNAL_H
#define GAITDYN_ANALYZE_INTERNAL_H

#include <cjson/cJSON.h>

#include "gaitdyn/app/analyze.h"
#include "analyze_kinetics.h"
#include "analyze_speed.h"
#include "normative_internal.h"
#include "gaitdyn/gyro/events.h"
#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/spatial.h"
#include "gaitdyn/gyro/synth.h"
#include "gaitdyn/trial/capacity.h"
#include "gaitdyn/trial/trial.h"

#define NCYCLE 101
extern const char* const gdi_side_name[2]; /* "left", "right" */

/* quantities of the 101-point cycle */
enum { Q_HIP, Q_KNEE, Q_ANKLE, Q_HIP_TAU, Q_KNEE_TAU, Q_KNEE_POW, Q_HIP_CAP, Q_KNEE_CAP, NQ };

/* one leg's analysis */
typedef struct gdiLegRes {
  int present;
  gdTrial tr;               /* filtered angles, rates, torques */
  double* knee_net;         /* N·m, net knee torque (actuator + damper) */
  double* knee_vel;         /* rad/s, knee flexion rate */
  double* hip_angle;        /* rad, Anderson hip flexion (θt; fixed pelvis) */
  double* knee_power;       /* W, net knee torque × knee rate */
  double* ankle;            /* rad, ankle plantarflexion (+) on the trial's clock, when the input has it
                               without forces (the synthetic walker's own); NULL otherwise */
  double* hs;               /* s, heel strikes */
  double* to;               /* s, toe-offs */
  size_t nhs, nto;
  int events_detected;      /* 1 = from the shank angular velocity, 0 = given */
  const char* events_source; /* where hs/to came from, in words */
  gdCapacityResult* cap[2]; /* hip, knee */
  gdActuatorResult* act[2]; /* hip, knee */
  size_t cap_i0;            /* first sample of the trial that cap[]/act[] cover (whole cycle: the clean strides) */
  double cycle_mean[NQ][NCYCLE], cycle_sd[NQ][NCYCLE];
  int n_cycle_strides;
  gdiKinLeg kin;            /* whole-cycle kinetics, when the input has forces */
  int whole_cycle;          /* 1: capacity and demand from the three-segment moments over clean strides */
  double* tau3[2];          /* N·m, hip and knee net internal moments (three-segment) on the trial's clock */
} gdiLegRes;

/* gyroscope pipeline on the synthetic trial, compared with its truth */
typedef struct gdiGyroRes {
  gdEvent* ev;          /* detected events, both legs, time order */
  size_t nev;
  gdStride* st;         /* detected strides, both legs */
  gdSpatial* sp;        /* their spatial parameters */
  size_t nst;
  double err_mean[3], err_abs[3]; /* s, detected − true per event type (HS, TO, MS) */
  long matched[3], missed[3], extra[3];
  double sl_rmse, sl_mean_err, v_rmse; /* m, m, m/s, strides from the detected events */
  double sl_rmse_true_ev;               /* m, the same strides' method alone: the walker's exact events */
  long n_true_ev;                       /* strides of that check */
  double stride_length_true, stride_time_true, speed_true;
} gdiGyroRes;

/* one actuator.csv row per trial and joint set */
typedef struct gdiActRow {
  char label[128];
  double speed;
  const gdActuatorResult* knee;
  const gdActuatorResult* hip;
} gdiActRow;

/* angles of one or both legs read from a table */
typedef struct gdiLegInput {
  size_t n;
  double* t;       /* shared time base (CSV, .mot) */
  double* qt[2];
  double* qs[2];
  size_t ns[2];    /* per-leg time base (markers: each leg keeps its gap-free stretch) */
  double* ts[2];
  double* hs[2];   /* heel strikes given by the file (C3D EVENT group), s */
  double* to[2];   /* toe-offs given by the file, s */
  size_t nhs[2], nto[2];
  char note[2][256]; /* what the reader used (markers) */
  double* pelvis_x; /* m, OpenSim pelvis_tx on t (IK files), NULL when absent */
} gdiLegInput;

/* the progress of one input of several: its share [base, base + span] of
 * the whole, the stage named by the input */
typedef struct gdiInputSlice {
  const gdAnalyzeSettings* s;
  double base, span;
  const char* name;
} gdiInputSlice;

/* ---- analyze.c */

/* copy of n doubles (gdi_malloc), NULL when out of memory */
double* gdi_dup_array(const double* v, size_t n);

/* ---- analyze_write.c: the results folder (each file written atomically) */

/* create a directory (and accept an existing one) */
gdStatus gdi_results_dir(const char* path, char* err, size_t err_sz);
/* every file of one analysed trial: kinetics.csv (kin nullable), timeseries.csv,
 * cycle.csv, events.csv and strides.csv (from g's gyroscopes when g is given,
 * else from the legs' events), and the legs, forces and gyroscope check into
 * root; summary.json is written by the caller */
gdStatus gdi_results_trial(const char* dir, const gdiLegRes* L, const gdiGyroRes* g, const gdiKinInput* kin,
                           const gdModel* m, const gdNormative* norm, const gdiSpeed* speed, cJSON* root,
                           gdAnalyzeSummary* sum, char* err, size_t err_sz);
/* events.csv from ev[nev], or else from the legs L (nullable) */
gdStatus gdi_results_events(const char* dir, const gdiLegRes* L, const gdEvent* ev, size_t nev, char* err,
                            size_t err_sz);
/* strides.csv from st[nst] with sp[nst] (nullable), or else from the legs L
 * (nullable); count[side] = rows written */
gdStatus gdi_results_strides(const char* dir, const gdiLegRes* L, const gdStride* st, const gdSpatial* sp,
                             size_t nst, int* count, char* err, size_t err_sz);
gdStatus gdi_results_actuator(const char* dir, const gdiActRow* rows, size_t n, char* err, size_t err_sz);
gdStatus gdi_results_summary(const char* dir, cJSON* root, char* err, size_t err_sz);
/* root as JSON text to path, atomically */
gdStatus gdi_json_write(const char* path, const cJSON* root, char* err, size_t err_sz);
/* JSON number, null when not finite */
void gdi_json_num(cJSON* o, const char* key, double v);
void gdi_json_model(cJSON* root, const gdModel* m, const gdAnalyzeSettings* s);
/* root.trial: speed, strides, stride time, cadence, stride length, stance % */
void gdi_json_trial(cJSON* root, const gdiLegRes* L, const gdiSpeed* speed);

/* ---- analyze_input.c: kinematics of a recorded file */

/* the angles (and given events) of path in format fmt: a CSV angle table
 * (else a marker table), an OpenSim IK .mot/.sto, or markers (.c3d, .trc).
 * On error *in is empty and err names the file. */
gdStatus gdi_kinematics_read(gdiLegInput* in, const char* path, gdFormat fmt, char* err, size_t err_sz);
void gdi_kinematics_free(gdiLegInput* in);

/* ---- gait_summary.c: a gyroscope analysis as JSON (gait_summary.h) */

/* rate_hz .. parameters of the summary into root */
gdStatus gdi_json_gait(cJSON* root, const gdGaitResult* r, const gdSpatial* sp, const char* sl_note, int resampled);

/* ---- analyze_gyro.c: gyroscopes */

/* the synthetic walker's sensors through the detector and the stride
 * length, against its exact truth */
gdStatus gdi_gyro_synthetic(gdiGyroRes* g, const gdSynthTrial* tr);
void gdi_gyro_free(gdiGyroRes* g);
/* root.gyroscope_check */
void gdi_json_gyro(cJSON* root, const gdiGyroRes* g);
/* a gyroscope recording (CSV, .sto, or through the settings' map) into dir:
 * events.csv, strides.csv, summary.json; nothing written when it fails */
gdStatus gdi_gyro_run_file(const gdModel* m, const char* path, const char* dir, const gdiInputSlice* q,
                           const gdNormative* norm, gdAnalyzeSummary* sum, char* err, size_t err_sz);

#endif
