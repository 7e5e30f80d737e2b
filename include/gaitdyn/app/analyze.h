/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the main job — everything an input supports, in one call.
 *
 *   kinematics (thigh/shank or hip/knee angles: CSV, OpenSim .mot/.sto IK)
 *     → zero-lag filter, derivatives, inverse dynamics (trial.h)
 *     → gait events (given, or detected on the shank angular velocity)
 *     → percent of strength capacity at hip and knee (capacity.h)
 *     → actuator demand at knee and hip (actuator.h)
 *     → 101-point gait-cycle curves, mean ± SD over strides;
 *   gyroscopes (a CSV whose header names {left,right}_{thigh,shank}_gyr_*
 *     columns, or an OpenSim/OpenSense .sto of IMU angular velocities or of
 *     those columns; read by gd_gait_read, gait.h)
 *     → events, strides, temporal parameters (gd_gait_analyze)
 *     → stride length and velocity with the model's segment lengths when a
 *       thigh gyroscope is present (spatial.h, human-recording settings);
 *     no joint angles, so no torques, capacity or demand;
 *   the built-in synthetic trial (no input): the synthetic walker (synth.h)
 *     at several walking speeds, analysed as above with its exact events, and
 *     its simulated thigh/shank gyroscopes (with realistic noise and bias)
 *     through event detection and stride length (events.h, spatial.h),
 *     compared with the walker's exact truth.
 *   ground reaction forces (C3D force platforms, the FP columns of a marker
 *     table, or settings.grf_path beside a marker file; an IK file with
 *     grf_path gets its strides from the forces)
 *     → three-segment (foot, shank, thigh) inverse dynamics over the whole
 *       cycle (trial/kinetics.h): hip, knee and ankle net internal moments
 *       (N·m/kg) and powers (W/kg), stance and swing from the forces, the
 *       strides whose stance one plate measured under that foot alone
 *       ("clean") averaged, the others listed with the reason; capacity and
 *       actuator demand then cover whole clean strides.
 * Results go to a directory (docs/results.md) that gd_report_html() turns
 * into a page. Without forces the two-link model has no ground reaction: its
 * joint torques are the real ones in swing; stance values are those of a
 * free leg and are marked as such (the actuator demand uses the swing window
 * by default). Analysis layer: allocates, never prints; progress through an
 * optional callback. */
#ifndef GAITDYN_ANALYZE_H
#define GAITDYN_ANALYZE_H

#include <stddef.h>

#include "gaitdyn/trial/actuator.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/mvt.h"
#include "gaitdyn/trial/trial.h"
#include "gaitdyn/core/types.h"
#include "gaitdyn/gyro/gait_read.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GD_ANALYZE_MAX_SPEEDS 8

/* Settings of the main job. Start from gd_analyze_default_settings. */
typedef struct gdAnalyzeSettings {
  gdTrialSettings trial;      /* filtering of the angles (6 Hz zero-lag) */
  gdMvtSubject subject;       /* strength scaling: sex, age group, body mass (kg), height (m) */
  int n_speeds;               /* synthetic trial: number of walking speeds (3) */
  double speeds[GD_ANALYZE_MAX_SPEEDS]; /* m/s (0.8, 1.2, 1.6); the middle one is the main trial */
  int n_strides;              /* synthetic trial: strides per speed (12) */
  const gdMotor* motor;       /* motor + gearbox to check the knee demand against (NULL: none) */
  gdActuatorWindow window;    /* actuator window (GD_WINDOW_SWING: where the model holds) */
  gdProgressFn progress;      /* nullable */
  void* progress_user;
  const char* grf_path;       /* ground reaction forces for every input (.mot/.sto + ExternalLoads .xml,
                                 CSV; grf_read.h), NULL: the input's own (C3D plates, FP columns) */
  double body_mass_kg;        /* kg for the whole-cycle kinetics; 0: the file's (C3D metadata), else
                                 subject.mass */
  const char* normative_path; /* normative curves (CSV, docs/report.md §1) to compare with; NULL: $GAITDYN_NORMATIVE,
                                 else the installed Schwartz 2008 file (gd_normative_default_path). Read before
                                 anything is written: a malformed file is GD_ERR_FORMAT naming file:line:column */
  const char* map_path;       /* sensor map (gyro/gait_map.h, docs/gyro.md §4.1): every input is a
                                 gyroscope recording read through it (a CSV map: the file; an Xsens
                                 map: a directory of exports); NULL (default): recognised by its columns */
  int hs_impact;              /* 1: a gyroscope recording's shank accelerometers, where it has them,
                                 refine the heel strikes of the legs whose events come from the shank
                                 (gd_gait_analyze_acc, gait.h; docs/gyro.md §4.2: stride time 13.6 ->
                                 10.1 ms mean |error| on 19 real walks); 0 (default): the gyroscopes
                                 alone. Other inputs are unchanged (gdAnalyzeSummary says where it
                                 applied) */
  int threads;                /* threads that parse a gyroscope CSV (gdGaitReadOptions.threads):
                                 0 (default) one per online CPU, at most 4; 1: the calling thread
                                 only (e.g. one process per CPU); the results are the same */
  int events_from;            /* a gyroscope recording's legs with both a shank and a foot sensor: events
                                 from the shank (0, default, or GD_SHANK) or the foot (GD_FOOT)
                                 (gdGaitSettings.events_from, gait.h) */
  int toe_offs;               /* a gyroscope recording's toe-off markers: a gdToeOffs (gait.h; 0 =
                                 GD_TOE_OFFS_AUTO, default); another value: GD_ERR_ARG */
} gdAnalyzeSettings;

/* trial defaults; young male 75 kg 1.75 m; speeds 0.8/1.2/1.6 m/s; 12 strides;
 * no motor; swing window; no progress; the input's own forces; mass from the
 * file or the subject; the default normative data; no sensor map; heel
 * strikes from the gyroscopes alone; CSV parsing threads per CPU */
GD_API extern const gdAnalyzeSettings gd_analyze_default_settings;

/* What one gd_analyze call did (for the caller's message). */
typedef struct gdAnalyzeSummary {
  int synthetic;         /* 1 when the built-in synthetic trial was used */
  int n_inputs;          /* inputs analysed */
  int n_gyro_inputs;     /* of them gyroscope recordings (events and strides, no torques) */
  int n_strides[2];      /* strides found per side (main trial) [left, right] */
  double knee_peak_torque; /* N·m, largest mean peak knee actuator torque over the trials */
  int n_kinetics;        /* inputs with whole-cycle kinetics (kinetics.csv written) */
  int n_clean_strides[2]; /* clean force-plate strides [left, right] (main trial) */
  char first_file[256];  /* a results file written, for messages */
  int n_hs_impact_inputs; /* with settings.hs_impact: inputs whose heel strikes the shank
                             accelerometer refined (on at least one leg) */
  char hs_impact_note[320]; /* with settings.hs_impact: why it did not apply to an input (the last
                               such: "walk.csv: left: no shank accelerometer; ..."), "" otherwise */
} gdAnalyzeSummary;

/* Analyse inputs[ninputs] (ninputs 0: the built-in synthetic trial) with the
 * finalized model m and write the results directory outdir (created if
 * needed; with several inputs each gets outdir/<file stem>/ and outdir gets
 * a combined actuator.csv and summary.json). Errors name the file, line or
 * column (err nullable): GD_ERR_IO, GD_ERR_FORMAT, GD_ERR_UNITS (angle
 * columns without a unit), GD_ERR_NODATA (no usable columns), GD_ERR_DOMAIN,
 * GD_ERR_NONFINITE, GD_ERR_UNSUPPORTED (a file type the main job cannot use),
 * GD_ERR_NOMEM; a gyroscope CSV gives the reader's errors (gait.h, with
 * file:line and column) and GD_ERR_NODATA when no walking is found. Files
 * already written stay complete (each is atomic). */
GD_API gdStatus gd_analyze(const gdModel* m, const char* const* inputs, size_t ninputs,
                           const char* outdir, const gdAnalyzeSettings* s,
                           gdAnalyzeSummary* summary, char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_ANALYZE_H */
