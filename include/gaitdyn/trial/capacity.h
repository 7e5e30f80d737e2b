/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: percent of strength capacity over the gait cycle.
 *
 * For every sample, the joint torque that inverse dynamics asks for divided by
 * the maximum voluntary torque (Anderson et al. 2007, mvt.h) the subject can
 * produce in the direction of that torque, at the current joint angle and
 * angular velocity:
 *
 *   dir      = flexion if τ ≥ 0, extension if τ < 0        (gaitdyn: flexion +)
 *   ω        = +θ̇ for flexion, −θ̇ for extension          (Anderson: + = concentric,
 *                                                          i.e. τ·θ̇ > 0 is concentric)
 *   percent  = 100 · |τ| / max(T_max(dir, θ, ω), min_capacity)
 *
 * Per stride (heel strike to the next heel strike of the same leg): the peak
 * percent, its time, the peak in stance and in swing (when toe-off times are
 * given), and the time spent at or above each threshold (25/50/75 % by
 * default), measured on the piecewise-linear percent curve. Across strides:
 * the curve normalised to n_points of the gait cycle (101: 0..100 % inclusive,
 * docs/methods.md §7), mean and sample SD.
 *
 * Angles are Anderson's (mvt.h): hip flexion +, knee flexion + with 0 = full
 * extension; use gd_mvt_angles_from_segments() to get them from θt, θs.
 * Offline analysis code: allocates through the library's allocator; never
 * prints. */
#ifndef GAITDYN_CAPACITY_H
#define GAITDYN_CAPACITY_H

#include <stddef.h>

#include "gaitdyn/core/mvt.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GD_CAPACITY_MAX_THRESHOLDS 8

/* Options of the analysis. Start from gd_capacity_default_settings. */
typedef struct gdCapacitySettings {
  gdMvtSettings mvt;                              /* strength-model options */
  int n_thresholds;                               /* thresholds used, 0..GD_CAPACITY_MAX_THRESHOLDS */
  double thresholds[GD_CAPACITY_MAX_THRESHOLDS];  /* percent of capacity, e.g. 25, 50, 75 */
  int n_points;                                   /* points of the normalised cycle, ≥ 2 (101) */
  double min_capacity;                            /* N·m, floor of the denominator (1.0): where the
                                                     model gives less (cosine clamp, ω ≥ ω_max,
                                                     passive opposing), the sample is counted as
                                                     exhausted and divided by this floor */
} gdCapacitySettings;

/* mvt defaults, thresholds {25, 50, 75} %, 101 points, min_capacity 1 N·m */
GD_API extern const gdCapacitySettings gd_capacity_default_settings;

/* Phase of a sample. */
typedef enum gdCapacityPhase {
  GD_PHASE_UNKNOWN = 0,
  GD_PHASE_STANCE,  /* heel strike .. toe-off */
  GD_PHASE_SWING,   /* toe-off .. heel strike */
} gdCapacityPhase;

/* One joint of one trial. All arrays hold n samples unless noted. */
typedef struct gdCapacityInput {
  gdMvtJoint joint;
  size_t n;                   /* samples, ≥ 2 */
  const double* time;         /* s, strictly increasing */
  const double* angle;        /* rad, Anderson convention of the joint */
  const double* velocity;     /* rad/s, joint flexion rate (dorsiflexion for the ankle) */
  const double* torque;       /* N·m, net joint torque, flexion + */
  const double* heel_strike;  /* s, heel strikes of this leg, increasing (nullable if n_heel_strike 0) */
  size_t n_heel_strike;
  const double* toe_off;      /* s, toe-offs of this leg, increasing (nullable if n_toe_off 0) */
  size_t n_toe_off;
} gdCapacityInput;

/* Figures of one stride. */
typedef struct gdCapacityStride {
  double t_start;     /* s, heel strike */
  double t_end;       /* s, next heel strike */
  double t_toe_off;   /* s, toe-off inside the stride, NaN when not given */
  double peak;        /* %, peak percent of capacity */
  double t_peak;      /* s, time of the peak */
  double peak_stance; /* %, peak in stance (NaN without toe-off) */
  double peak_swing;  /* %, peak in swing (NaN without toe-off) */
  double time_above[GD_CAPACITY_MAX_THRESHOLDS]; /* s, time at or above thresholds[k] */
  double frac_above[GD_CAPACITY_MAX_THRESHOLDS]; /* -, time_above / stride duration */
} gdCapacityStride;

/* Result of gd_capacity_run(). Owned by the library: gd_capacity_free(). */
typedef struct gdCapacityResult {
  gdMvtJoint joint;
  size_t n;              /* samples */
  double* percent;       /* %, n values */
  double* capacity;      /* N·m, T_max in the direction of the torque, n values */
  int* direction;        /* gdMvtDirection of the torque, n values */
  int* phase;            /* gdCapacityPhase, n values */
  unsigned* flags;       /* GD_MVT_FLAG_* of the capacity evaluation, n values */
  long n_exhausted;      /* samples where capacity < min_capacity */
  double peak;           /* %, over all samples */
  double t_peak;         /* s */
  double peak_stance;    /* %, over all stance samples (NaN if none) */
  double peak_swing;     /* %, over all swing samples (NaN if none) */
  int n_thresholds;      /* copied from the settings */
  double thresholds[GD_CAPACITY_MAX_THRESHOLDS];
  size_t n_strides;      /* complete strides between consecutive heel strikes inside the data */
  gdCapacityStride* stride;
  int n_points;          /* points of the normalised cycle */
  double* cycle_mean;    /* %, n_points values; NULL when n_strides is 0 */
  double* cycle_sd;      /* %, sample SD across strides (0 for one stride); NULL when none */
} gdCapacityResult;

/* Percent of capacity of one sample (no heap): torque (N·m, flexion +),
 * angle (rad, Anderson), velocity (rad/s, flexion +). *percent receives
 * 100·|τ|/max(T_max, min_capacity); cap (nullable) the model evaluation.
 * settings NULL = defaults. Errors as gd_mvt_torque. */
GD_API gdStatus gd_capacity_sample(const gdMvtSubject* s, gdMvtJoint joint, double angle,
                                   double velocity, double torque,
                                   const gdCapacitySettings* settings, double* percent,
                                   gdMvtResult* cap);

/* Whole-trial analysis. settings NULL = defaults. GD_ERR_ARG for NULL or
 * inconsistent input (n < 2, time not strictly increasing, events not
 * increasing, bad settings), GD_ERR_NONFINITE naming the first non-finite
 * sample, GD_ERR_NOMEM. Heel strikes outside the data are ignored; with fewer
 * than two inside, n_strides is 0 and only the per-sample figures exist.
 * On error *out is NULL. err (nullable) receives a message. */
GD_API gdStatus gd_capacity_run(const gdMvtSubject* s, const gdCapacityInput* in,
                                const gdCapacitySettings* settings, gdCapacityResult** out,
                                char* err, size_t err_sz);

/* Free a result; NULL accepted. */
GD_API void gd_capacity_free(gdCapacityResult* r);

/* Resample x(time) on [t0, t1] onto n_points equally spaced instants
 * (t0 and t1 included; linear interpolation, GSL). time strictly increasing,
 * t0 < t1 both inside [time[0], time[n-1]]. res holds n_points values.
 * GD_ERR_ARG / GD_ERR_DOMAIN / GD_ERR_NOMEM. */
GD_API gdStatus gd_capacity_normalize(double* res, int n_points, const double* time,
                                      const double* x, size_t n, double t0, double t1);

/* Time (s) during which the piecewise-linear x(time) is ≥ level inside
 * [t0, t1] (clipped to the data). Pure, no heap. */
GD_API double gd_capacity_time_above(const double* time, const double* x, size_t n, double level,
                                     double t0, double t1);

/* Heel strikes and toe-offs of one foot from its vertical ground-reaction
 * force fy (N) at times t (s, increasing): the instants where fy crosses
 * threshold (N, e.g. 20) upward (heel strike) and downward (toe-off), by
 * linear interpolation between samples. Non-finite samples are skipped
 * (gaps). At most hs_cap / to_cap events are stored; *nhs / *nto receive the
 * counts stored. GD_ERR_ARG for NULL arrays or a non-finite threshold. Pure,
 * no heap. */
GD_API gdStatus gd_capacity_contact_events(const double* t, const double* fy, size_t n, double threshold,
                                           double* hs, size_t hs_cap, size_t* nhs, double* to,
                                           size_t to_cap, size_t* nto);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_CAPACITY_H */
