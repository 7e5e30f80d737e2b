/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: stride length from a foot-mounted IMU (gyroscope + accelerometer)
 * by strapdown integration between zero-velocity instants (ZUPT), the
 * standard method for foot sensors (e.g. Rampp et al. 2015 and gaitmap's
 * forward-backward integration):
 *   1. zero velocity: in each stance (HS -> TO of gdStride) the centre of the
 *      window of zupt_window s with the least gyroscope energy Σ|ω|²;
 *   2. from one stance's instant to the next of the same foot: the attitude
 *      starts level from the accelerometer's mean specific force over that
 *      window (its direction is "up"; yaw is free and does not matter), is
 *      propagated by the gyroscope (exact rotation per sample, Rodrigues);
 *      world acceleration a = R·f − g·up; velocity integrated from 0;
 *   2b. the foot is at rest at the next stance too, so the accelerometer
 *      fixes the attitude there as well: the tilt between the propagated and
 *      the measured "up" (the gyroscope's drift) is removed linearly in time;
 *   3. drift: the velocity must be 0 again at the next stance, so its linear
 *      trend from 0 to the end value is removed before the position is
 *      integrated; the stride length is the horizontal length of the
 *      displacement, the velocity that over the stride time.
 * Analysis layer: allocates nothing beyond the result; never prints. */
#ifndef GAITDYN_ZUPT_H
#define GAITDYN_ZUPT_H

#include "gaitdyn/gyro/events.h"
#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_read.h"
#include "gaitdyn/gyro/spatial.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Settings. */
typedef struct gdZuptSettings {
  double window;          /* s, zero-velocity window searched in each stance (0.1 s) */
  double gravity;         /* m/s^2 (9.80665) */
  double max_stride_time; /* s, longer strides get NaN (2.5 s) */
} gdZuptSettings;

GD_API extern const gdZuptSettings gd_zupt_default_settings;

/* One stride's result (NaN where not available). */
typedef struct gdZuptStride {
  double zv_start, zv_end; /* s, the zero-velocity instants the integration runs between */
  double length;           /* m, horizontal displacement of the foot */
  double velocity;         /* m/s, length / (zv_end − zv_start) */
  double height;           /* m, vertical displacement (≈ 0 on level ground: a check) */
  double end_velocity;     /* m/s, |v| at zv_end before the drift removal (the drift's size) */
  double tilt;             /* rad, attitude error the accelerometer found at zv_end (removed
                              linearly in time, the gyroscope's drift) */
  double heading_change;   /* rad, turn of the foot about the vertical between the two stances
                              (~0 in straight walking; a turn stride shows here) */
} gdZuptStride;

/* Stride lengths of the strides st[nst] of ONE foot (side ignored), with
 * gyr[n×3] (rad/s) and acc[n×3] (specific force, m/s^2) in the same sensor
 * frame, uniformly sampled (t0, rate_hz). A stride runs from the zero-velocity
 * instant of its stance to that of the next stride's stance (the stride of
 * st[] whose hs is this one's next_hs); the last stride of a run has no next
 * stance and gets NaN. res[nst] parallel to st. GD_ERR_ARG (NULL, n < 2,
 * rate <= 0, bad settings), GD_ERR_NONFINITE (NaN inside a stride). */
GD_API gdStatus gd_zupt_strides(gdZuptStride* res, const gdStride* st, size_t nst,
                                const double* gyr, const double* acc, size_t n, double t0,
                                double rate_hz, const gdZuptSettings* s);

/* The stride lengths of the legs of a recording's pipeline result r
 * (gd_gait_analyze on rec->in) that have a 3-axis foot gyroscope with a
 * 3-axis foot accelerometer (rec->acc, the gyroscope's frame) and no thigh
 * and shank pair (whose stride length spatial.h gives): a foot alone, or a
 * foot with a shank (the strides then timed by the shank; the zero-velocity
 * windows lie inside their stances either way: docs/stride-length.md §9).
 * For each stride r->st[j] of such a leg,
 * res[j].stride_length (m) and res[j].velocity (length / stride time, m/s)
 * are written (NaN where the integration has no next stance); everything
 * else in res[r->nst] is left as it is (start it with gd_spatial_init, or
 * pass gd_spatial_compute's results for the other legs). The gyroscope's
 * bias found by the pipeline (r->sensor) is removed first. *count (nullable)
 * gets the number of strides measured. GD_ERR_ARG, GD_ERR_NONFINITE,
 * GD_ERR_NOMEM. */
GD_API gdStatus gd_zupt_gait(gdSpatial* res, size_t* count, const gdGaitResult* r,
                             const gdGaitRecording* rec, const gdZuptSettings* s);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_ZUPT_H */
