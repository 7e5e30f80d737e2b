/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: spatial gait parameters from thigh and shank gyroscopes: segment
 * rotation per phase, stride length and stride velocity.
 *
 * Paper section V (after Aminian et al. 2002): the leg is a double pendulum
 * hanging from the hip in swing and an inverted double pendulum standing on
 * the ankle in stance. The printed eq. 4.1-4.23 are not derivable
 * (docs/paper-errata.md §8); docs/stride-length.md derives the geometry used here from first
 * principles and compares the methods on the synthetic walker (synth.h),
 * where the stride length is known exactly.
 *
 * Input rates: the sagittal angular rate of each segment, rad/s, signed so
 * that FORWARD rotation is positive (the distal end moving forward relative
 * to the proximal end; shank mid-swing is a large positive peak, as in
 * events.h). In the paper's angle convention (θt from the downward vertical
 * forward +, θs from the downward vertical backward +) this is
 *     thigh rate = dθt/dt,   shank rate = −dθs/dt.
 * Signals are uniformly sampled: sample i at time t0 + i/rate_hz, the same
 * time base as the event detector (events.h).
 *
 * Per stride (HS -> TO -> next HS of one leg, gdStride of events.h):
 * 1. drift removal: each segment angle is the integral of its rate from HS
 *    (fourth-order, exact sub-sample limits at the event times), minus the
 *    linear trend that makes it return to its HS value at the next HS (the
 *    gait is periodic; a constant gyroscope bias is removed exactly);
 * 2. rotations: thigh and shank rotation in stance (HS->TO) and swing
 *    (TO->next HS), and the peak-to-peak range of each angle (the rotation
 *    about the medio-lateral axis);
 * 3. stride length by one of the methods of gdStrideMethod, then stride
 *    velocity = stride length / stride time.
 *
 * Absolute angles (methods FK and BOTH): the gyroscope fixes rotations only.
 * Two physical anchors fix the absolute angles of each stride:
 *   - the knee: its flexion θk = θt + θs reaches settings.knee_min (normal
 *     gait: ~5°, near-full extension at terminal swing / heel strike);
 *   - the leg line (hip-ankle, angle λ = θt − φ(θk) from the vertical,
 *     φ = atan2(ls sin θk, lt + ls cos θk), docs/paper-errata.md §3): it leans
 *     back at heel strike as far as it leans forward at toe-off,
 *     λ(HS) = −λ(TO) (the stance leg vaults symmetrically over the ankle).
 * The horizontal displacement is insensitive to first order to an error of
 * the leg-line anchor (it enters as the cosine of the error), so a rough
 * anchor costs little; the knee anchor sets the leg length. */
#ifndef GAITDYN_SPATIAL_H
#define GAITDYN_SPATIAL_H

#include "gaitdyn/gyro/events.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Stride-length methods (docs/stride-length.md, with their comparison). */
typedef enum gdStrideMethod {
  GD_STRIDE_AUTO = 0, /* BOTH when the contralateral leg is measured, else FK */
  GD_STRIDE_CHORD,    /* Aminian/Salarian chord form (docs/methods.md §1.4): per segment and phase
                         2L·sin(|Δθ|/2), summed over thigh and shank, swing + stance */
  GD_STRIDE_FK,       /* one leg, forward kinematics with anchored absolute angles: the hip's
                         advance over this leg's stance foot (inverted double pendulum) from
                         heel strike to half a stride later, doubled by left-right symmetry:
                         S = 2·H(hs -> hs + T/2); needs stance >= T/2 */
  GD_STRIDE_BOTH,     /* both legs: H_this(hs -> contralateral hs) + H_other(contralateral hs ->
                         next hs), each leg over its own foot from its heel strike to the
                         opposite one; no symmetry assumption; needs double support */
  GD_NSTRIDEMETHOD
} gdStrideMethod;

/* Static name of a method: "auto", "chord", "fk", "both" ("?" if out of range). */
GD_API const char* gd_spatial_method_str(gdStrideMethod m);

/* Settings. */
typedef struct gdSpatialSettings {
  gdStrideMethod method;  /* GD_STRIDE_AUTO */
  double knee_min;        /* rad, knee flexion at its minimum over the stride, the knee anchor
                             (0.0873 rad = 5°: normative terminal-swing/heel-strike flexion,
                             docs/methods.md §8, Schwartz 2008: 5.5° at HS) */
  int detrend;            /* 1 = remove the linear angle drift per stride (default); 0 = raw
                             integral (for tests and bias-free input) */
  double max_stride_time; /* s, longer strides are skipped (NaN results) (2.5 s) */
  double rocker_radius;   /* m, radius ρ of the foot's effective rocker (ankle-foot roll-over
                             shape, a shank-fixed circular arc) in the stance phases of FK and
                             BOTH; 0 = point foot: the stance leg pivots about a pinned ankle,
                             the paper's inverted pendulum (default); NAN = auto,
                             GD_SPATIAL_ROCKER_STATURE × stature with stature (lt + ls)/0.491
                             (gd_spatial_human_settings) */
  double ankle_height;    /* m, ankle joint above the floor with the shank vertical; the rocker
                             centre lies rocker_radius − ankle_height above the ankle (0.08) */
} gdSpatialSettings;

/* Defaults: the paper's model, point feet (rocker_radius 0): the stance leg
 * is an inverted pendulum about a pinned ankle; exact on the synthetic
 * walker's default point foot. */
GD_API extern const gdSpatialSettings gd_spatial_default_settings;

/* For human recordings: the chord form (GD_STRIDE_CHORD), the most accurate
 * method on the real strides of docs/stride-length.md (6 strides, 3
 * subjects: RMS 1.8 %, against 5.6 % for FK/BOTH with the foot's roll-over
 * rocker and 13.7 % for the point foot). Its geometry is wrong (8-31 % off on
 * every exact walker); on human feet the errors happen to cancel. The rocker
 * (rocker_radius = NAN, auto) is set for callers who choose FK or BOTH. */
GD_API extern const gdSpatialSettings gd_spatial_human_settings;

/* Ankle-foot roll-over shape radius as a fraction of stature: "approximately
 * 22 % … of body stature, values similar to those seen in adults" (Hansen &
 * Meier 2010, Clin Biomech 25:248, abstract). */
#define GD_SPATIAL_ROCKER_STATURE 0.22

/* Spatial parameters of one stride (NaN where not available). */
typedef struct gdSpatial {
  int side;                /* GD_LEFT / GD_RIGHT (copied from the stride) */
  double stride_time;      /* s, next_hs − hs */
  double stride_length;    /* m, by `method` */
  double velocity;         /* m/s, stride_length / stride_time */
  gdStrideMethod method;   /* method used for stride_length (never AUTO) */
  double length_chord;     /* m, GD_STRIDE_CHORD */
  double length_fk;        /* m, GD_STRIDE_FK (NaN when stance < 50 % of the stride) */
  double length_both;      /* m, GD_STRIDE_BOTH (NaN without a contralateral stride whose heel
                              strike lies in this stance and whose stance reaches next_hs) */
  double hip_stance;       /* m, hip advance over this leg's foot from HS to TO (information) */
  double thigh_rot_stance; /* rad, thigh rotation HS->TO, forward + (normally < 0) */
  double thigh_rot_swing;  /* rad, thigh rotation TO->next HS (normally > 0) */
  double shank_rot_stance; /* rad, shank rotation HS->TO, forward + */
  double shank_rot_swing;  /* rad, shank rotation TO->next HS */
  double thigh_range;      /* rad, peak-to-peak of the drift-free thigh angle over the stride */
  double shank_range;      /* rad, same for the shank */
  double thigh_drift;      /* rad/s, mean rate removed from the thigh (bias estimate) */
  double shank_drift;      /* rad/s, mean rate removed from the shank */
  double thigh_hs;         /* rad, anchored absolute θt at HS (FK/BOTH), paper convention */
  double shank_hs;         /* rad, anchored absolute θs at HS (backward +) */
} gdSpatial;

/* Gyroscope input of both legs on one time base; index [GD_LEFT] / [GD_RIGHT].
 * A NULL rate means that segment of that leg is not measured. */
typedef struct gdSpatialInput {
  const double* thigh_rate[2]; /* rad/s [n], forward +, nullable */
  const double* shank_rate[2]; /* rad/s [n], forward +, nullable */
  double thigh_length[2];      /* m, hip to knee (> 0 where the leg is measured) */
  double shank_length[2];      /* m, knee to ankle */
  size_t n;                    /* samples */
  double t0;                   /* s, time of sample 0 */
  double rate_hz;              /* Hz, sample rate (> 0) */
} gdSpatialInput;

/* Spatial parameters of strides st[nst] (either side, any order; each needs
 * hs_time < to_time < next_hs_time inside the signal). res[nst] parallel to
 * st. A stride whose leg lacks the thigh or shank rate, that is longer than
 * max_stride_time or that leaves the signal gets NaN values (status still
 * GD_OK); s may be NULL (defaults). Allocates scratch (gdi_malloc).
 * Returns GD_ERR_ARG (NULL res/st/in, n < 2, rate <= 0, bad lengths),
 * GD_ERR_NONFINITE (NaN in a rate inside a stride), GD_ERR_NOMEM. */
GD_API gdStatus gd_spatial_compute(gdSpatial* res, const gdStride* st, size_t nst,
                                   const gdSpatialInput* in, const gdSpatialSettings* s);

/* res[j] for each stride st[j]: its side and stride time, every other value
 * NaN ("not computed"), method GD_STRIDE_AUTO. What gd_spatial_compute starts
 * each stride from; for callers filling results from elsewhere (zupt.h). */
GD_API void gd_spatial_init(gdSpatial* res, const gdStride* st, size_t nst);

/* One-leg convenience wrapper of gd_spatial_compute: rates of the leg of the
 * strides (their side field is ignored), method AUTO falls back to FK. */
GD_API gdStatus gd_spatial_strides(gdSpatial* res, const gdStride* st, size_t nst,
                                   const double* thigh_rate, const double* shank_rate, size_t n,
                                   double t0, double rate_hz, double thigh_length,
                                   double shank_length, const gdSpatialSettings* s);

/* ------------------------------------------------------------------------ */
/* building blocks (pure functions, exposed for tests and other callers) */

/* Drift-free angle of a rate w[n] (uniform, t0, rate_hz) over [ta, tb]:
 * angle[i] for every sample i with ta <= t_i <= tb is ∫_ta^t_i w dt minus
 * (t_i − ta)/(tb − ta) · ∫_ta^tb w dt when detrend != 0 (so the angle is 0 at
 * both ends); other entries of angle[] are not touched. The integral is
 * that of the cubic Hermite interpolant of the samples (central-difference
 * slopes): the trapezoid rule with its Euler-Maclaurin end correction,
 * fourth-order accurate, exact for linear rates, exact sub-sample limits. *mean_rate (nullable)
 * gets ∫_ta^tb w dt /(tb − ta). Returns GD_ERR_ARG (ta >= tb, outside the signal). */
GD_API gdStatus gd_spatial_angle(double* angle, double* mean_rate, const double* w, size_t n,
                                 double t0, double rate_hz, double ta, double tb, int detrend);

/* Integral ∫_ta^tb w dt of a uniform signal (cubic Hermite interpolant, as
 * gd_spatial_angle); NaN on bad arguments. */
GD_API double gd_spatial_integral(const double* w, size_t n, double t0, double rate_hz, double ta,
                                  double tb);

/* Chord of a segment of length L turned by dtheta: 2·L·|sin(dtheta/2)|, m. */
GD_API double gd_spatial_chord(double length, double dtheta);

/* Ankle position relative to the hip, m: x forward, y up, for thigh angle
 * theta_t and shank angle theta_s (paper convention):
 * x = lt sin θt − ls sin θs, y = −lt cos θt − ls cos θs. res[2] = {x, y}. */
GD_API void gd_spatial_ankle(double res[2], double thigh_length, double shank_length,
                             double theta_t, double theta_s);

/* Hip advance over a pinned ankle (inverted double pendulum) as the leg goes
 * from (θt0, θs0) to (θt1, θs1): −(x_ankle1 − x_ankle0), m. The same
 * number with the sign flipped is the ankle advance relative to the hip of a
 * swinging leg (double pendulum from the hip). */
GD_API double gd_spatial_hip_advance(double thigh_length, double shank_length, double theta_t0,
                                     double theta_s0, double theta_t1, double theta_s1);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_SPATIAL_H */
