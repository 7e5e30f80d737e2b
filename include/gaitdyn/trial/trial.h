/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: whole-trial inverse dynamics (analysis layer).
 *
 * From sampled thigh and shank angles (or hip/knee joint angles) of one leg:
 *   1. zero-lag Butterworth low-pass of the angles (gd_filter_zerolag: an
 *      order-N design run forward and backward with the two-pass cut-off
 *      correction); default 6 Hz, 2nd order per pass (Winter 2009 practice
 *      for walking; the OpenSim subject01 ID setup also uses 6 Hz); 0 = off.
 *      Edges: each end is first continued for one cut-off period by an odd
 *      reflection about the least-squares quadratic through the nearest
 *      quarter period (>= 5 samples) of data, x(−k) = p(−k) − (x(k) − p(k)),
 *      which keeps value, slope and curvature at the end (a plain odd
 *      reflection flips the curvature and biases the end accelerations);
 *   2. angular velocity and acceleration by second-order finite differences
 *      of the filtered angles (gd_filter_derivative), central on the
 *      continued grid; unfiltered: one-sided three-point at the two ends;
 *   3. gd_inverse per sample, optionally with the hip's linear acceleration
 *      (given, or from the hip's position by gd_trial_hip_acc: the same
 *      filter and differences) and a damper valve opening, into hip torque T1
 *      and knee torque τk.
 * Accelerations from one-sided differences are the least accurate part: the
 * first and last two samples are counted as GD_WARN_EDGE. */
#ifndef GAITDYN_TRIAL_H
#define GAITDYN_TRIAL_H

#include <stddef.h>

#include "gaitdyn/core/model.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Largest |angle| (rad) accepted as trial input: far beyond any leg angle,
 * far below values whose derivatives overflow. */
#define GD_TRIAL_ANGLE_MAX 1000.0

/* Settings of the trial pipeline. */
typedef struct gdTrialSettings {
  double cutoff_hz; /* Hz, low-pass cut-off of the angles (-3 dB of the two passes); 0 = no filter */
  int order;        /* -, Butterworth order of each pass, 1..8 (2: 4th order zero-lag overall) */
  double uniform_tol; /* -, largest relative deviation of a sampling interval from the mean
                         accepted when filtering (the filter assumes a uniform rate) */
} gdTrialSettings;

/* cutoff 6 Hz, order 2, uniform_tol 0.05 */
GD_API extern const gdTrialSettings gd_trial_default_settings;

/* Result of gd_trial_inverse: n samples of everything, owned by the struct
 * (free with gd_trial_free). */
typedef struct gdTrial {
  size_t n;
  double rate_hz;          /* Hz, mean sampling rate (n − 1)/(t_end − t_0) */
  double* time;            /* s */
  double* qt;              /* rad, θt after filtering */
  double* qs;              /* rad, θs after filtering */
  double* knee;            /* rad, θk = θt + θs */
  double* qdt;             /* rad/s */
  double* qds;             /* rad/s */
  double* qddt;            /* rad/s² */
  double* qdds;            /* rad/s² */
  double* tau_hip;         /* N·m, hip torque T1 on the thigh, flexion + */
  double* tau_knee;        /* N·m, knee torque beyond the damper, flexion + (net knee torque without a damper) */
  double* tau_damper;      /* N·m, passive damper torque, flexion + (0 without a damper) */
  double* hip_acc_x;       /* m/s², hip acceleration used, forward (0 for a fixed hip) */
  double* hip_acc_y;       /* m/s², up */
  gdWarningStat warning[GD_NWARNING]; /* summed over the samples, last_index = sample */
} gdTrial;

/* Optional per-sample inputs (any pointer may be NULL). A hip known by its
 * position gets its acceleration from gd_trial_hip_acc(). */
typedef struct gdTrialInputs {
  const double* hip_acc_x; /* m/s², hip linear acceleration, forward (NULL = fixed hip) */
  const double* hip_acc_y; /* m/s², up */
  const double* valve;     /* -, damper valve opening (NULL = fully open) */
} gdTrialInputs;

/* Inverse dynamics of a trial: n >= 5 samples of time (s, strictly
 * increasing), θt and θs (rad). in and s may be NULL (no extra inputs,
 * default settings). On success res owns its arrays (zeroed before use, so
 * gd_trial_free is safe after any return). Errors, with the sample named in
 * err (nullable): GD_ERR_NODATA (n < 5), GD_ERR_NONFINITE (NaN/Inf at sample
 * i), GD_ERR_DOMAIN (time not increasing at sample i; an angle beyond
 * ±GD_TRIAL_ANGLE_MAX at sample i; non-uniform sampling
 * while filtering; cut-off not below the Nyquist frequency), GD_ERR_ARG
 * (bad settings), GD_ERR_NOMEM. */
GD_API gdStatus gd_trial_inverse(gdTrial* res, const gdModel* m, const gdTrialSettings* s,
                                 size_t n, const double* time, const double* qt,
                                 const double* qs, const gdTrialInputs* in, char* err,
                                 size_t err_sz);

/* The same from joint angles (rad): hip flexion, knee flexion (+) and an
 * optional pelvis tilt (NULL = 0; OpenSim sign), converted with
 * gd_kinematics_from_joints before filtering. */
GD_API gdStatus gd_trial_inverse_joints(gdTrial* res, const gdModel* m,
                                        const gdTrialSettings* s, size_t n, const double* time,
                                        const double* hip_flexion, const double* knee_flexion,
                                        const double* pelvis_tilt, const gdTrialInputs* in,
                                        char* err, size_t err_sz);

/* Acceleration res[n] (m/s²) of a sampled position x[n] (m) at times t[n]:
 * the same zero-lag low-pass (s->cutoff_hz, 0 = off; s NULL = defaults),
 * edge continuation and two finite differences as gd_trial_inverse applies
 * to the angles, so hip and angle accelerations are filtered alike. Call it
 * once per axis. Errors as gd_trial_inverse (GD_ERR_NONFINITE/DOMAIN/NODATA
 * name the sample in err). */
GD_API gdStatus gd_trial_hip_acc(double* res, const gdTrialSettings* s, size_t n,
                                 const double* time, const double* x, char* err, size_t err_sz);

/* Free the arrays of t (t may be NULL) and zero it. */
GD_API void gd_trial_free(gdTrial* t);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_TRIAL_H */
