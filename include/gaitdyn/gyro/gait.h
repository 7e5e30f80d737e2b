/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the whole gyroscope gait pipeline of one recording — sagittal
 * axes and signs (imu.h), bias, events (events.h), strides, bouts, turns and
 * temporal parameters (temporal.h). Stride length is left to spatial.h,
 * which takes the sagittal rates and strides this produces.
 *
 * Order (docs/gyro.md):
 *  1. axis per sensor: given, or principal direction of the 0.3-3 Hz rate
 *     (computed on a 20 Hz block-averaged copy for speed); with thigh and
 *     shank of one leg both 3-axis, refined by the knee-hinge constraint
 *     (kept unless it moves an axis more than 45° from the PCA one);
 *  2. sign: shank by skewness (mid-swing positive), thigh by correlation with
 *     its shank (replaced in step 5 when the leg has events);
 *  3. bias: stationary windows when present; else the mean over whole
 *     strides (MS to next MS) after a first detection; else the median;
 *  4. events per leg (offline detector), strides, bouts, turn flags (3-axis
 *     shank), temporal parameters with both legs' events;
 *  5. thigh sign from the leg's stances (gd_imu_axis_sign_stance: the thigh
 *     turns backward from heel strike to toe-off); the correlation of step 2
 *     only when the leg has no stance. On the 19 real walks of
 *     docs/stride-length.md §9 the correlation was +0.03..+0.09 on the three
 *     feet it signed wrong; the stance rule signs all 38 right;
 *  6. terminal strides (GD_STRIDE_TERMINAL): a stride into standing (the
 *     last move of a walk) or out of it. Its leg is still: |rate| of its
 *     shank (else its event sensor) stays below GD_TERMINAL_MAX_RATE over
 *     [next HS + GD_TERMINAL_SETTLE_S, next HS + T] after it, or below
 *     GD_TERMINAL_MAX_RATE_BEFORE over [HS − T, HS) before it (T: the
 *     stride's time). A continuing walk has the leg's next stance end and
 *     swing in the window after, and a walking swing turns the shank at
 *     150 °/s and more; a leg standing after a landing sways and settles
 *     at under 50 °/s. Before a stride, the first step from standing
 *     swings the shank from vertical, far less than a walking swing, so
 *     the start side asks only for a swing of 50 °/s (the detector's
 *     ms_min_rate; its MS threshold may go down to 25 °/s for a slow
 *     walker, events.h). docs/stride-length.md §9.1. Such a stride is
 *     no gait cycle: its length is computed, it is listed, and it is left
 *     out of the walking means (gaitdyn gyro / analyze).
 *
 * Foot sensors: a leg may carry a foot gyroscope (on the shoe or the
 * instep) with or without thigh and shank. A leg with a foot and no shank
 * takes its events from the foot with the foot rules
 * (gd_events_foot_settings: HS at the downward zero crossing before the
 * foot-slap valley, TO at the pre-swing valley; docs/gyro.md §3.2: within
 * 10 ms of motion capture on real foot IMUs). A leg with both takes them
 * from the shank (gdGaitSettings.events_from): on the 19 real walks of
 * docs/gyro.md §4.2, the only recordings with both, the shank's heel
 * strikes are 19.5 ms from the heel pressure with no missed or extra one,
 * the foot rules' 71.5 ms with 6 missed and 5 extra; without a thigh its
 * toe-offs are then the foot's (gdGaitSettings.to_foot: +6.3 / 25.4 ms
 * from the toe release there, the shank's valley −18.9 / 35.0 ms), with a
 * thigh the mean of the foot's and the knee's (+6.5 / 20.0 ms, the knee's
 * alone +5.4 / 22.5 ms). The
 * foot's axis is the principal direction of its rate, signed by the shank
 * of its leg when there is one (correlation), else by the skewness of its
 * 0.3-2 Hz rate (gd_imu_axis_sign_foot). A thigh on a leg without a shank
 * gives nothing (its sign needs the shank).
 *
 * Reading a recording from a file (CSV, OpenSim .sto): gait_read.h. */
#ifndef GAITDYN_GAIT_H
#define GAITDYN_GAIT_H

#include "gaitdyn/gyro/events.h"
#include "gaitdyn/gyro/imu.h"
#include "gaitdyn/gyro/temporal.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Stride flag set by gd_gait_analyze (beside events.h's GD_STRIDE_*): the
 * stride leads into standing or out of it (step 6 above). */
#define GD_STRIDE_TERMINAL 8u
#define GD_TERMINAL_MAX_RATE 1.75        /* rad/s (100 °/s) after a stride: standing below, a walking swing above */
#define GD_TERMINAL_MAX_RATE_BEFORE 0.873 /* rad/s (50 °/s) before it: the detector's least mid-swing peak */
#define GD_TERMINAL_SETTLE_S 0.25       /* s after the stride's end: the landing's own transient */
#define GD_TERMINAL_MIN_S 0.25          /* s of the window that must lie in the recording to judge */

/* Segments. */
enum { GD_THIGH = 0, GD_SHANK = 1, GD_FOOT = 2, GD_NSEG = 3 };

/* Input: 3-axis rates, rad/s, interleaved xyz[3·i + k], uniform samples. */
typedef struct gdGaitInput {
  const double* gyro[2][GD_NSEG]; /* [side][GD_THIGH / GD_SHANK / GD_FOOT], n×3, nullable (not
                                     measured) */
  int naxes[2][GD_NSEG];          /* axes present per sensor (1..3); a missing axis holds zeros */
  size_t n;                 /* samples */
  double t0;                /* s, time of sample 0 */
  double rate_hz;           /* Hz */
  int axis_given;           /* 1: use `axis` for every sensor (no detection) */
  double axis[3];           /* given sagittal axis (sign applied), sensor frame */
} gdGaitInput;

/* Settings: sub-module settings (NULL members = their defaults). */
typedef struct gdGaitSettings {
  const gdImuSettings* imu;
  const gdEventSettings* events;      /* shank sensors (NULL: gd_events_default_settings) */
  const gdEventSettings* foot_events; /* foot sensors (NULL: gd_events_foot_settings) */
  const gdTemporalSettings* temporal;
  int hinge;                /* 1: knee-hinge refinement when possible (default 1) */
  size_t hinge_max_samples; /* samples used by the hinge fit, spread over the recording (6000: 5 min at the 20 Hz of the fit) */
  int to_knee;              /* 1: a leg with a thigh whose events come from its shank gets its toe-offs at the knee's
                               flexion-rate peak (gd_events_refine_to_knee; default 1); 0: the shank's pre-swing
                               valley, as without a thigh */
  int to_foot;              /* 1: a leg whose events come from its shank and that has a foot sensor takes the foot's
                               toe-offs (gd_events_fuse_to_foot; default 1): without a thigh (or with to_knee 0) in
                               place of the shank's pre-swing valley, with a thigh averaged with the knee's marker
                               (to_knee). 0: the valley, or the knee's marker alone */
  int events_from;          /* a leg with both a shank and a foot sensor: GD_SHANK (default; 0 is the same) takes
                               its events from the shank, GD_FOOT from the foot (foot rules); a leg with one of
                               them uses that one. Other values: GD_ERR_ARG */
} gdGaitSettings;

GD_API extern const gdGaitSettings gd_gait_default_settings;

/* Which markers time the toe-offs of a leg whose events come from its shank (the choice behind
 * `--toe-offs` and Python's toe_offs=): GD_TOE_OFFS_AUTO (0, the defaults) the knee's
 * flexion-rate peak with a thigh, the foot's toe-off with a foot, their mean with both;
 * GD_TOE_OFFS_SHANK the shank's pre-swing valley; GD_TOE_OFFS_KNEE the knee's marker where there is
 * a thigh, else the valley; GD_TOE_OFFS_FOOT the foot's toe-off where there is a foot, else the
 * valley. Legs whose events come from a foot keep the foot rules' toe-offs. */
typedef enum gdToeOffs { GD_TOE_OFFS_AUTO = 0, GD_TOE_OFFS_SHANK, GD_TOE_OFFS_KNEE, GD_TOE_OFFS_FOOT } gdToeOffs;

/* Sets s->to_knee and s->to_foot for `choice` (a gdToeOffs); GD_ERR_ARG (s NULL, another value:
 * s unchanged). */
GD_API gdStatus gd_gait_set_toe_offs(gdGaitSettings* s, int choice);

/* The gdToeOffs named "auto", "shank", "knee" or "foot"; -1 for another name or NULL. */
GD_API int gd_gait_toe_offs_parse(const char* name);

/* The marker that times a leg's toe-offs (gdGaitResult.toe_off_marker): the rule applied; a
 * toe-off whose marker is not found (no knee peak before mid-swing, no foot toe-off within
 * GD_TO_FOOT_WINDOW_S) keeps the one before it in this list. */
typedef enum gdToeOffMarker {
  GD_TO_MARKER_NONE = 0,  /* no events on the leg */
  GD_TO_MARKER_VALLEY,    /* the shank's pre-swing valley (the shank detector's toe-off) */
  GD_TO_MARKER_KNEE,      /* the knee's flexion-rate peak (gd_events_refine_to_knee) */
  GD_TO_MARKER_FOOT,      /* the foot's toe-off (gd_events_refine_to_foot) */
  GD_TO_MARKER_KNEE_FOOT, /* the mean of the knee's and the foot's (gd_events_fuse_to_foot, weight 0.5) */
  GD_TO_MARKER_FOOT_RULES /* events from the foot: the foot rules' pre-swing valley */
} gdToeOffMarker;

/* Static description of a gdToeOffMarker ("?" if out of range). */
GD_API const char* gd_gait_toe_off_marker_str(int marker);

/* Per-sensor result. */
typedef struct gdGaitSensor {
  int present;             /* sensor measured */
  gdImuAxis axis;          /* sagittal axis, sign, method */
  double bias[3];          /* rad/s, sensor frame */
  gdBiasMethod bias_method;
  size_t n_still;          /* samples in still windows */
  double sign_score;       /* behind the sign: skewness (shank, foot alone), |correlation| (foot,
                              thigh without stances; GD_SIGN_PARTNER) or the mean extension per
                              stance, rad (thigh, GD_SIGN_STANCE) */
} gdGaitSensor;

/* Result (arrays owned, free with gd_gait_free). */
typedef struct gdGaitResult {
  gdGaitSensor sensor[2][GD_NSEG]; /* [side][segment] */
  double* w[2][GD_NSEG];      /* sagittal bias-free rate, rad/s [n], NULL when absent */
  int event_segment[2];       /* [side]: GD_FOOT or GD_SHANK, the sensor the leg's events come
                                 from; 0 (GD_THIGH, never an event sensor): no events on it */
  int toe_off_marker[2];      /* [side]: a gdToeOffMarker, what timed the leg's toe-offs */
  size_t n;
  double t0, rate_hz;
  gdEvent* ev;                /* all events, both legs, time order */
  size_t nev;
  gdStride* st;               /* strides of both legs (left first, each in time order) */
  size_t nst;
  gdTemporal* tp;             /* [nst] temporal parameters */
  double* net_rot;            /* [nst] net non-sagittal rotation per stride, rad (NaN: no
                                 3-axis shank) */
  int nbout;                  /* walking bouts */
  size_t n_turn;              /* strides flagged as turns */
  size_t n_terminal;          /* strides flagged GD_STRIDE_TERMINAL */
  double still_s;             /* s, still (standing/lying) time of the legs' event sensors (shank or
                                 foot), the larger */
} gdGaitResult;

/* Run the pipeline. s may be NULL. *r is overwritten (free a previous one).
 * Errors: GD_ERR_ARG (no shank or foot sensor, n too short, rate <= 0),
 * GD_ERR_NONFINITE (NaN in an input), GD_ERR_NODATA (no walking: no
 * mid-swing on any leg), GD_ERR_NOMEM. On error *r is left empty. */
GD_API gdStatus gd_gait_analyze(gdGaitResult* r, const gdGaitInput* in, const gdGaitSettings* s);

/* Optional accelerometers of a recording, for gd_gait_analyze_acc. */
typedef struct gdGaitAcc {
  const double* acc[2][GD_NSEG]; /* [side][segment] n×3 specific force, m/s^2, sensor frame, on the
                                    samples of the gdGaitInput (gdGaitRecording.acc is so); NULL: none */
} gdGaitAcc;

/* gd_gait_analyze with accelerometers: a leg whose events come from its
 * shank and whose shank has an accelerometer gets its heel strikes refined
 * by the impact (gd_events_refine_hs_impact, window
 * GD_HS_IMPACT_{BEFORE,AFTER}_S; docs/gyro.md §4.2) before the strides are
 * assembled. Not the default: on the 19 real walks of §4.2 it improves the
 * stride time (13.6 -> 10.1 ms mean |error|) but it is untested on walkers
 * with soft heel contacts. Extra error: GD_ERR_NONFINITE (NaN in an
 * accelerometer near a heel strike). acc NULL: gd_gait_analyze exactly. */
GD_API gdStatus gd_gait_analyze_acc(gdGaitResult* r, const gdGaitInput* in, const gdGaitAcc* acc,
                                    const gdGaitSettings* s);

/* Free the arrays of a result and zero it (NULL accepted). */
GD_API void gd_gait_free(gdGaitResult* r);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_GAIT_H */
