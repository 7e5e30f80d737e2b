/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: tuning a prosthetic knee's damper to the sound leg (paper §VII,
 * docs/tune.md) and identifying the damper from a prosthetic swing.
 *
 * 1. Swing with a prescribed thigh (gd_tune_swing_prepare, gd_tune_simulate):
 *    the thigh motion of a recorded swing (θt, θ̇t, θ̈t as gd_trial_inverse
 *    filtered and differentiated them) is imposed and only the shank with
 *    the prosthesis model, its damper and its extension stop is integrated
 *    (gd_knee_step_rk4, include/gaitdyn/core/knee_step.h) from the recorded
 *    toe-off state (θk, θ̇k) to the recorded heel strike. The simulation
 *    step divides the recording interval so that every recorded sample is
 *    a simulation instant; the thigh between samples is the cubic Hermite
 *    curve through its angles and rates (its acceleration: linear).
 * 2. Tuning (gd_tune): the valve opening(s) that minimise the RMS knee-angle
 *    error against the recorded knee over the swing: one opening, one for
 *    flexion (θ̇k > 0) and one for extension, or N openings at equally
 *    spaced instants of the swing, linearly interpolated. Openings are
 *    bounded to [min_opening, 1]. One opening: GSL's Brent minimiser
 *    (gsl_min) on ln u after a 9-point bracketing scan; several: GSL's
 *    Nelder-Mead simplex (gsl_multimin nmsimplex2) on unbounded y with
 *    ln u = ln(min_opening)·(1 − σ(y)), σ(y) = (1 + sin y)/2, started
 *    from the single-opening optimum and restarted once at convergence.
 * 3. Identification (gd_tune_identify): at a known opening, the damper law's
 *    coefficient (viscous c, or the orifice discharge coefficient Cd) and
 *    optionally the shank's inertia that make the simulated knee follow a
 *    recorded prosthetic knee over one or more swings; standard errors from
 *    the curvature of the summed squared error.
 * 4. Swings of a recording (gd_tune_find_swings) and the target's reader
 *    (gd_tune_read_target): see below. */
#ifndef GAITDYN_TUNE_H
#define GAITDYN_TUNE_H

#include <stddef.h>

#include "gaitdyn/core/model.h"
#include "gaitdyn/core/types.h"
#include "gaitdyn/trial/swing.h"
#include "gaitdyn/trial/trial.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Largest N of an N-point schedule. */
#define GD_TUNE_MAX_POINTS 16

typedef enum gdTuneSchedule {
  GD_TUNE_SINGLE = 0, /* one opening for the whole swing */
  GD_TUNE_FLEX_EXT,   /* one while the knee flexes (θ̇k > 0 at the step's start), one while it extends */
  GD_TUNE_POINTS      /* npoints openings at t_k = k T / (npoints − 1), linear in between */
} gdTuneSchedule;

typedef struct gdTuneSettings {
  int schedule;       /* gdTuneSchedule (single) */
  int npoints;        /* 2..GD_TUNE_MAX_POINTS for GD_TUNE_POINTS (4) */
  double rate_hz;     /* Hz, smallest simulation rate (1000) */
  double stop_k;      /* N·m/rad, knee extension stop (300, as gaitdyn swing) */
  double stop_b;      /* N·m·s/rad (5) */
  double tol;         /* -, relative tolerance on the openings (1e-5) */
  int max_evals;      /* most swing simulations per tuning (20000) */
  gdFoot foot;        /* foot for the toe clearance (gd_swing_default_settings.foot) */
  double ground;      /* m below the hip (0 = lt + ls + ankle_height) */
  int end_at_extension; /* 1: the swing ends where the recorded knee, past its peak, stops
                           extending (θ̇k >= 0), if that comes before heel strike (0) */
} gdTuneSettings;

GD_API extern const gdTuneSettings gd_tune_default_settings;

/* One recorded swing made ready for simulation (arrays owned: free with
 * gd_tune_swing_free). */
typedef struct gdTuneSwing {
  double t_to, t_hs;     /* s, toe-off and heel-strike samples used (recording time) */
  double dt;             /* s, simulation step */
  int sub;               /* simulation steps per recording interval */
  size_t nsteps;         /* steps from toe-off to heel strike */
  double* thigh;         /* 2 nsteps + 1 half-step values of θt (rad) */
  double* thigh_rate;    /* rad/s */
  double* thigh_acc;     /* rad/s² */
  size_t ntarget;        /* recorded samples from toe-off to heel strike */
  double* target;        /* rad, recorded knee flexion at them */
  double* target_rate;   /* rad/s */
  double* need_torque;   /* N·m, knee torque the model needs to follow the recorded knee exactly
                            (flexion +; the knee row of the equations with the recorded θ̈k) */
  double knee0, knee_rate0; /* rad, rad/s, recorded state at toe-off */
  double target_peak;    /* rad, peak recorded knee flexion */
  double t_target_peak;  /* s from toe-off */
  double positive_work;  /* J, ∫ max(0, τneed θ̇k) dt: energy the knee must supply, which a
                            passive damper cannot */
  double negative_work;  /* J, ∫ min(0, τneed θ̇k) dt (<= 0): what it must absorb */
} gdTuneSwing;

/* Prepare the swing [t_to, t_hs] (s, snapped to the nearest samples; with
 * s->end_at_extension ended earlier at the knee's return to extension) of the
 * filtered trial tr for the model m (finalized, with a damper). Errors
 * (GD_ERR_ARG, GD_ERR_DOMAIN, GD_ERR_NONFINITE, GD_ERR_NOMEM) with a
 * message: no sample in the swing, fewer than 5 samples, non-finite
 * kinematics, a knee that never flexes (peak below 15° or a range below 5°).
 * sw is zeroed first, so gd_tune_swing_free is safe after any return. */
GD_API gdStatus gd_tune_swing_prepare(gdTuneSwing* sw, const gdTrial* tr, const gdModel* m,
                                      double t_to, double t_hs, const gdTuneSettings* s,
                                      char* err, size_t err_sz);

GD_API void gd_tune_swing_free(gdTuneSwing* sw);

/* Figures of one simulated swing against its target. */
typedef struct gdTuneFigures {
  double rms;            /* rad, RMS knee-angle error over the recorded samples */
  double peak;           /* rad, peak simulated knee flexion */
  double t_peak;         /* s from toe-off */
  double peak_error;     /* rad, peak − target peak */
  double t_peak_error;   /* s, t_peak − target's */
  double knee_end;       /* rad, knee at heel strike */
  double min_clearance;  /* m, mid-swing minimum toe clearance (as gdSwingResult) */
  double damper_energy;  /* J, dissipated in the damper */
} gdTuneFigures;

/* Simulate sw with the openings u (1 for single, 2 for flexion-extension:
 * {flexion, extension}, npoints for points; each clamped to [min_opening,
 * 1]) and the schedule of s. knee (nullable) receives the simulated knee at
 * the ntarget recorded samples. GD_ERR_NONFINITE when the dynamics fail. */
GD_API gdStatus gd_tune_simulate(const gdModel* m, const gdTuneSwing* sw, const gdTuneSettings* s,
                                 const double* u, gdTuneFigures* fig, double* knee, char* err,
                                 size_t err_sz);

/* The result of a tuning. */
typedef struct gdTuneResult {
  int schedule;                      /* gdTuneSchedule */
  int nopen;                         /* openings: 1, 2 or npoints */
  double opening[GD_TUNE_MAX_POINTS]; /* - */
  int at_bound;                      /* 1 when an opening ended on min_opening or 1 */
  gdTuneFigures fig;                 /* of the tuned swings: rms over all their samples,
                                        min_clearance the smallest, the rest their means */
  long evals;                        /* swing simulations */
  double single_rms;                 /* rad, RMS of the single-opening optimum (the start of
                                        the multi-opening search; = fig.rms for single) */
} gdTuneResult;

/* Tune the openings of the nsw swings sw[] together (one setting for all:
 * the RMS over all their samples is minimised; see the top of this file).
 * GD_ERR_ARG for bad settings or a model without a damper. */
GD_API gdStatus gd_tune(const gdModel* m, const gdTuneSwing* sw, size_t nsw,
                        const gdTuneSettings* s, gdTuneResult* res, char* err, size_t err_sz);

/* Damper identification result. */
typedef struct gdTuneIdentify {
  double coefficient;     /* N·s/m (viscous) or - (orifice Cd) */
  double coefficient_se;  /* its standard error, same unit */
  double inertia;         /* kg·m², shank (+ foot) inertia about its centre of mass */
  double inertia_se;      /* kg·m² (0 when not fitted) */
  double rms;             /* rad, RMS knee error over all swings at the fit */
  long evals;             /* swing simulations */
  size_t samples;         /* recorded samples used */
} gdTuneIdentify;

/* Fit the damper coefficient of m's law (viscous or orifice), and with
 * fit_inertia the shank's inertia, to nsw recorded prosthetic swings at the
 * known constant opening u. The coefficient is searched within 1/20..20
 * times m's value, the inertia within 1/4..4 times. */
GD_API gdStatus gd_tune_identify(const gdModel* m, const gdTuneSwing* sw, size_t nsw, double u,
                                 int fit_inertia, const gdTuneSettings* s, gdTuneIdentify* res,
                                 char* err, size_t err_sz);

/* Swings of a filtered trial from its kinematics alone: the ankle's
 * forward position relative to the hip, x = lt sin θt − ls sin θs (model
 * lengths), is most backward near toe-off and most forward at heel strike
 * (the kinematic rule of Zeni et al. 2008, with the ankle for the foot
 * markers). A swing is a local minimum of x followed by the next local
 * maximum, each an extreme by at least 0.15 (lt + ls) against its
 * neighbours, neither at the first or last sample, 0.2 to 1.2 s apart.
 * Writes up to cap swings into to[], hs[] and their count into *n. */
GD_API gdStatus gd_tune_find_swings(const gdTrial* tr, const gdModel* m, double* to, double* hs,
                                    size_t cap, size_t* n);

/* Swings from the feet (Zeni et al. 2008): toe-offs where the toe marker is
 * most backward relative to the hip, heel strikes where the heel marker is
 * most forward, toe_x and heel_x (m, forward of the hip, NaN where missing)
 * at time[n]; extremes by at least thr (m) against their neighbours, not at
 * the ends, paired as gd_tune_pair_events and kept when 0.2 to 1.2 s apart. */
GD_API gdStatus gd_tune_find_swings_feet(const double* time, const double* toe_x,
                                         const double* heel_x, size_t n, double thr, double* to,
                                         double* hs, size_t cap, size_t* nsw);

/* Pair toe-offs with heel strikes (both sorted): each toe-off with the
 * first heel strike after it and before the next toe-off. Writes up to cap
 * pairs. */
GD_API size_t gd_tune_pair_events(const double* to, size_t nto, const double* hs, size_t nhs,
                                  double* pto, double* phs, size_t cap);

/* The sound leg's kinematics read from a file. */
typedef struct gdTuneTarget {
  size_t n;
  double* time;          /* s */
  double* thigh;         /* rad, θt */
  double* shank;         /* rad, θs */
  size_t nto, nhs;
  double* to;            /* s, toe-offs ("Foot Off") of the C3D file's events for the side */
  double* hs;            /* s, heel strikes ("Foot Strike") */
  int whole;             /* 1: the file is one swing (a trajectory of gaitdyn swing) */
  size_t nfoot;          /* samples of the foot markers (0: the file has no heel and toe) */
  double* foot_time;     /* s */
  double* toe_x;         /* m, toe marker forward of the hip (NaN where missing) */
  double* heel_x;        /* m, heel marker forward of the hip */
  char source[160];      /* what was read: "markers RHJC/RKJC/RAJC", "hip_flexion_r ..." */
} gdTuneTarget;

/* Read one leg (side 0 right, 1 left) of a kinematics file:
 *   .c3d / .trc                markers (gd_markers_read_angles), C3D events, and the
 *                              heel and toe markers when there are (gd_markers_points)
 *   .mot / .sto                hip_flexion_<r|l>, knee_angle_<r|l>, pelvis_tilt (OpenSim)
 *   .csv / .txt                [right_|left_]thigh_angle + shank_angle, hip_flexion +
 *                              knee_flexion, thigh_angle + knee_flexion (a trajectory of
 *                              gaitdyn swing: whole = 1), units in the names (_deg, _rad);
 *                              otherwise markers (gd_markers_read_angles).
 * Errors name the file and what is missing. t is zeroed first. */
GD_API gdStatus gd_tune_read_target(gdTuneTarget* t, const char* path, int side, char* err,
                                    size_t err_sz);

GD_API void gd_tune_target_free(gdTuneTarget* t);

/* "single", "flexion-extension", "points" */
GD_API const char* gd_tune_schedule_str(int schedule);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_TUNE_H */
