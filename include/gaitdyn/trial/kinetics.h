/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: whole-trial three-segment (foot, shank, thigh) sagittal inverse
 * dynamics from marker trajectories and the ground reaction force of the
 * same foot, over the whole gait cycle (docs/kinetics.md).
 *
 * Pipeline, per trial:
 *   1. markers: hip centre, knee, ankle (found as gd_markers_angles finds
 *      them, markers.h), heel and toe of settings->markers.side; the same
 *      vertical/forward detection and gap filling; every point projected on
 *      the sagittal plane (forward, up) of the markers (gd_markers_points);
 *   2. the GRF (gdGrf, lab frame, force of the ground on the foot) reduced
 *      to the sagittal plane as a force (forward, up) and a moment about
 *      the lab origin, M0 = r_cop × F (+ the sagittal part of the free
 *      moment, 0 for a horizontal plate); unloaded samples (COP NaN) carry
 *      no load;
 *   3. markers and force/moment low-pass filtered with the SAME cut-off by
 *      default (zero-lag Butterworth, Kristianslund et al. 2012: different
 *      cut-offs create artefacts at heel strike), the force at its own rate,
 *      then linearly resampled to the marker frames;
 *   4. segments: thigh hip→knee, shank knee→ankle, foot heel→toe with its
 *      proximal joint at the ankle; mass fractions, centre-of-mass fractions
 *      and radii of gyration from gd_anthro_segment (settings->table) with
 *      the body mass and the median marker lengths; centre of mass at its
 *      fraction along the segment's marker line in every frame;
 *   5. centre-of-mass and angle derivatives by finite differences
 *      (gd_filter_derivative) of the filtered trajectories; the hip moves;
 *   6. gd_ne_chain (newton_euler.h) per frame.
 * Joint angles (rad), with the positive sense in the index name
 * (gdNeJointId): hip flexion = thigh angle from the downward vertical,
 * forward + (the pelvis is not tracked: θt of docs/conventions.md); knee
 * flexion = θt + θs; ankle plantarflexion = angle of the foot line
 * (heel→toe) below the perpendicular to the shank, toe down +. Moments are
 * net internal moments (newton_euler.h), powers = moment × joint angular
 * velocity. */
#ifndef GAITDYN_KINETICS_H
#define GAITDYN_KINETICS_H

#include <stddef.h>

#include "gaitdyn/core/anthro.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/newton_euler.h"
#include "gaitdyn/core/types.h"
#include "gaitdyn/io/grf.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/trial/markers.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct gdKineticsSettings {
  gdMarkerSettings markers;   /* side, hip/knee/ankle names, axes, gap filling (markers.h) */
  const char* heel;           /* heel marker; NULL = defaults (RHEE, R.Heel, RHEEL, RCAL) */
  const char* toe;            /* toe marker; NULL = defaults (RTOE, R.Toe.Tip, RMT5, RFMH, RMT2) */
  double body_mass;           /* kg, > 0 (required: no default) */
  gdAnthroTable table;        /* segment parameters (default Winter 2009) */
  gdSex sex;                  /* de Leva only */
  double cutoff_hz;           /* Hz, markers' low-pass (−3 dB of the two passes); default 6; 0 = none */
  double force_cutoff_hz;     /* Hz, forces' low-pass; < 0 = the same as cutoff_hz (default); 0 = none */
  int order;                  /* Butterworth order of each pass (default 2) */
  double contact_threshold_N; /* N, foot in contact where the vertical GRF exceeds it (default 20) */
  double gravity;             /* m/s² (default 9.81) */
} gdKineticsSettings;

/* right leg, default markers, body_mass 0 (must be set), Winter 2009, male,
 * 6 Hz for both, order 2, 20 N, 9.81 m/s² */
GD_API extern const gdKineticsSettings gd_kinetics_default_settings;

/* Result: n = the marker table's rows; arrays owned by the struct (free with
 * gd_kinetics_free). Joint arrays are indexed by gdNeJointId
 * (GD_ANKLE_PLANTARFLEXION, GD_KNEE_FLEXION, GD_HIP_FLEXION). Samples
 * outside the longest stretch where all five markers are present are NaN
 * (contact 0). Vectors are n x 2, (forward, up) of the sagittal plane. */
typedef struct gdKinetics {
  size_t n;
  double rate_hz;                          /* Hz, marker rate */
  double* time;                            /* s */
  double* angle_rad[GD_NE_NJOINT];         /* rad, positive sense in the index name */
  double* angvel_rad_s[GD_NE_NJOINT];      /* rad/s */
  double* moment_Nm[GD_NE_NJOINT];         /* N·m, net internal */
  double* moment_Nm_per_kg[GD_NE_NJOINT];  /* N·m/kg body mass */
  double* force_N[GD_NE_NJOINT];           /* N, n x 2, proximal joint force on the distal segment */
  double* power_W[GD_NE_NJOINT];           /* W */
  double* power_W_per_kg[GD_NE_NJOINT];    /* W/kg */
  double* grf_N;                           /* N, n x 2, the (filtered, resampled) GRF used; 0 in the air */
  double* cop_m;                           /* m, n x 2, the COP used (on the floor plane); NaN in the air */
  unsigned char* contact;                  /* n, 1 where grf_N up > contact_threshold_N */
  size_t first, last;                      /* the valid stretch [first, last] */
  double cutoff_hz, force_cutoff_hz;       /* Hz, the cut-offs applied (0 = none) */
  double body_mass;                        /* kg */
  gdSegment seg[GD_NE_NSEG];               /* segment parameters used (foot: com from the heel) */
  char hip_name[64], knee_name[64], ankle_name[64], heel_name[64], toe_name[64];
  char grf_source[64];                     /* gdGrf.source */
  int up_axis, up_sign;                    /* lab vertical of the markers */
  double forward[3];                       /* unit forward direction in the lab */
  long filled;                             /* marker samples filled by interpolation */
  gdWarningStat warning[GD_NWARNING];      /* GAP (filled), EDGE (first/last 2 valid samples) */
} gdKinetics;

/* Three-segment inverse dynamics of one leg from the marker table t and the
 * GRF g of the same foot (g NULL or g->n == 0: the foot is never loaded, a
 * swing-only trial). g's clock must be the table's (its t0 on the time
 * column's clock). On success res owns its arrays (zeroed first, so
 * gd_kinetics_free is safe after any return). Errors, named in err:
 * GD_ERR_ARG (NULL, body mass missing or <= 0, bad settings), GD_ERR_NODATA
 * (a marker missing, fewer than 5 valid frames), GD_ERR_FORMAT (no time
 * column), GD_ERR_DOMAIN (cut-off not below the Nyquist frequency of the
 * markers or forces; non-uniform marker sampling), GD_ERR_NOMEM. */
GD_API gdStatus gd_kinetics_compute(gdKinetics* res, const gdTable* t, const gdGrf* g,
                                    const gdKineticsSettings* s, char* err, size_t err_sz);

/* Free the arrays of k (NULL accepted) and zero it. */
GD_API void gd_kinetics_free(gdKinetics* k);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_KINETICS_H */
