/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: sagittal thigh and shank angles from motion-capture markers.
 *
 * Input is a gdTable of marker trajectories, as produced by
 * gd_c3d_points_table (C3D), gd_trc_read (.trc) or gd_csv_read (CSV): a time
 * column ("time_s", "time" or "TimeStamp", s) and per marker M the columns
 * "M_x_<u>", "M_y_<u>"[, "M_z_<u>"] (u = mm, cm or m) or "M.PosX", "M.PosY"
 * [, "M.PosZ"] (GTK layout). A label prefix "SUBJECT:" is ignored and names
 * match case-insensitively.
 *
 * Segments: thigh = hip -> knee, shank = knee -> ankle, where each of hip,
 * knee and ankle is the first available of a list of defaults for common
 * marker sets (overridable by name):
 *   hip:   RHJC, RFEP (Plug-in Gait femur proximal = hip joint centre),
 *          the Harrington et al. (2007) regression from the pelvis markers
 *          (RASI/LASI + RPSI/LPSI or SACR; R.ASIS/L.ASIS + V.Sacral),
 *          RGTRO, RGT (greater trochanter)
 *   knee:  RKJC, RFEO (PiG femur origin = knee joint centre), midpoint of
 *          RKNE+RKNM / R.Knee.Lat+R.Knee.Med, RKNE, R.Knee.Lat, RLEK, RLFE
 *   ankle: RAJC, RTIO (PiG tibia origin = ankle joint centre), midpoint of
 *          RANK+RMED / R.Ankle.Lat+R.Ankle.Med, RANK, R.Ankle.Lat, RLM, RLMAL
 * (left side: the same with L). Plug-in Gait's own joint angles use the
 * joint centres (KJC, AJC), not the skin markers, so angles from RKNE/RANK
 * differ from PiG's by an offset of a few degrees.
 *
 * Sagittal plane: the lab vertical axis is detected as the axis along which
 * the hip lies above the ankle (or given); the forward direction is the
 * horizontal progression of the hip over the trial (walking in -x gives a
 * forward vector -x), or on a treadmill (progression < 0.3 m) the mean
 * heel -> toe direction; the segment vectors are projected onto (forward, up).
 *
 * Angles (docs/conventions.md §1, radians): θt = thigh from the downward vertical,
 * positive forward (hip flexion); θs = shank from the downward vertical,
 * positive BACKWARD; knee flexion θk = θt + θs.
 *
 * Gaps (NaN samples of a marker, or samples exactly at (0, 0, 0), the older
 * C3D way of writing an unseen marker) up to max_gap seconds between valid samples
 * are filled by linear interpolation and counted in warning[GD_WARN_GAP];
 * longer gaps and gaps at the ends stay NaN. */
#ifndef GAITDYN_MARKERS_H
#define GAITDYN_MARKERS_H

#include <stddef.h>

#include "gaitdyn/io/table.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum gdMarkerSide { GD_MARKERS_RIGHT = 0, GD_MARKERS_LEFT = 1 } gdMarkerSide;

typedef struct gdMarkerSettings {
  gdMarkerSide side;  /* leg (default right) */
  const char* hip;    /* hip-centre marker name; NULL = defaults above;
                         "HARRINGTON" = the regression from the pelvis markers */
  const char* knee;   /* knee marker name; NULL = defaults */
  const char* ankle;  /* ankle marker name; NULL = defaults */
  int up_axis;        /* lab vertical: 0 x, 1 y, 2 z; -1 = detect (default) */
  int up_sign;        /* +1 / -1 when up_axis is given (0 = +1) */
  int forward_axis;   /* walking direction axis 0/1/2; -1 = detect (default) */
  int forward_sign;   /* +1 / -1 when forward_axis is given (0 = +1) */
  double max_gap;     /* s, longest gap filled by interpolation (default 0.2; 0 = none) */
  double length_to_m; /* m per coordinate unit for columns without a unit suffix;
                         0 = guess (values above 20 read as mm, else m) */
} gdMarkerSettings;

/* {RIGHT, NULL, NULL, NULL, -1, 0, -1, 0, 0.2, 0} */
GD_API extern const gdMarkerSettings gd_markers_default_settings;

/* Segment angles of one leg. Arrays are owned by the struct (free with
 * gd_markers_free). */
typedef struct gdMarkerAngles {
  size_t n;               /* samples */
  double* time;           /* s (n) */
  double* thigh;          /* θt, rad (n), NaN where a marker is missing */
  double* shank;          /* θs, rad (n) */
  double* knee;           /* θk = θt + θs, rad (n) */
  double thigh_length;    /* m, median hip-knee distance (3-D) */
  double shank_length;    /* m, median knee-ankle distance (3-D) */
  char hip_name[64];      /* what was used, e.g. "RASI/LASI/RPSI/LPSI (Harrington)" */
  char knee_name[64];
  char ankle_name[64];
  int up_axis, up_sign;   /* lab vertical used */
  double forward[3];      /* unit forward (walking) direction in the lab frame */
  long filled;            /* marker samples filled by interpolation */
  long missing;           /* angle samples left NaN */
  gdWarningStat warning[GD_NWARNING]; /* GD_WARN_GAP when samples were filled */
} gdMarkerAngles;

/* Thigh and shank angles of one leg from the marker table t (s NULL:
 * defaults). On success out owns its arrays. err: what marker is missing
 * ("t.trc: no knee marker for the right leg (tried RKJC, RFEO, ...)").
 * GD_ERR_NODATA (marker missing or no valid sample), GD_ERR_FORMAT (no time
 * column), GD_ERR_ARG, GD_ERR_NOMEM. */
GD_API gdStatus gd_markers_angles(const gdTable* t, const gdMarkerSettings* s, gdMarkerAngles* out,
                                  char* err, size_t err_sz);

/* Free the arrays of a (the struct itself is the caller's). NULL accepted. */
GD_API void gd_markers_free(gdMarkerAngles* a);

/* Points of one leg in the sagittal plane, for segment kinetics. */
typedef enum gdMarkerPoint {
  GD_POINT_HIP = 0, GD_POINT_KNEE, GD_POINT_ANKLE, GD_POINT_HEEL, GD_POINT_TOE, GD_NPOINT
} gdMarkerPoint;

typedef struct gdMarkerPoints {
  size_t n;                  /* samples */
  double* time;              /* s (n) */
  double* p[GD_NPOINT];      /* m, n x 2: (forward, up) coordinates in the lab, NaN where missing */
  char name[GD_NPOINT][64];  /* markers used */
  int up_axis, up_sign;      /* lab vertical used */
  double forward[3];         /* unit forward direction in the lab frame */
  long filled;               /* marker samples filled by interpolation */
} gdMarkerPoints;

/* Hip, knee, ankle (found, gap-filled and oriented exactly as by
 * gd_markers_angles), heel and toe (heel, toe: marker names, NULL = the
 * defaults RHEE, R.Heel, RHEEL, RCAL / RTOE, R.Toe.Tip, RMT5, RFMH, RMT2,
 * RTOE2 with the side's letter) projected on (forward, up). The origin stays
 * the lab's. Without a heel marker (and none named) the ankle stands in for
 * the heel: the foot line runs ankle -> toe, Winter's own foot definition
 * (name "<ankle> (no heel marker)"). Errors as gd_markers_angles
 * (GD_ERR_NODATA names a missing toe, or a named heel that is missing). On
 * success out owns its arrays (gd_markers_points_free). */
GD_API gdStatus gd_markers_points(const gdTable* t, const gdMarkerSettings* s, const char* heel, const char* toe,
                                  gdMarkerPoints* out, char* err, size_t err_sz);

/* Free the arrays of p (NULL accepted) and zero it. */
GD_API void gd_markers_points_free(gdMarkerPoints* p);

/* Virtual marker from a rigid cluster (CAST technique): in the static table,
 * the mean of the points targets[0..ntargets-1] (e.g. the lateral and medial
 * knee markers) is expressed in the frame of three cluster markers
 * cluster[0..2]; in table t (the walking trial, which has the cluster but
 * not the targets) the point is rebuilt from the cluster in every sample and
 * appended as columns "name_x_<u>", "name_y_<u>", "name_z_<u>" in t's units.
 * Needs 3-D marker columns. GD_ERR_NODATA when a marker is missing. */
GD_API gdStatus gd_markers_add_virtual(gdTable* t, const gdTable* statik, const char* name,
                                       const char* const* targets, int ntargets,
                                       const char* const cluster[3], char* err, size_t err_sz);

/* One call from a marker file to segment angles: reads path (.c3d through
 * the C3D reader, .trc, or CSV/.txt with gaps allowed), computes the angles
 * of settings->side (s NULL: defaults) and returns a new table with columns
 * time_s, thigh_angle_rad, shank_angle_rad, knee_flexion_rad and metadata
 * (markers used, forward direction, source). Samples where a marker is
 * still missing after gap filling cannot feed a whole-trial pipeline, so the
 * table keeps the longest stretch without them; (*out)->warning tells what
 * was filled or cut. Errors as gd_markers_angles and the readers. */
GD_API gdStatus gd_markers_read_angles(const char* path, const gdMarkerSettings* s, gdTable** out, char* err,
                                       size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_MARKERS_H */
