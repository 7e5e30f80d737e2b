/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: reading a gyroscope recording (gdGaitRecording, ready for
 * gd_gait_analyze of gait.h) from a CSV or an OpenSim .sto file
 * (src/gyro/gait_read.c: checks, gap filling, resampling with imu.h). */
#ifndef GAITDYN_GAIT_READ_H
#define GAITDYN_GAIT_READ_H

#include <stddef.h>

#include "gaitdyn/core/types.h"
#include "gaitdyn/gyro/gait.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Largest angular rate a gyroscope CSV may hold, rad/s (about 5700 deg/s:
 * well past the ±2000 deg/s full scale of body-worn MEMS gyroscopes); larger
 * values are refused by gd_gait_read_csv as a wrong unit or corrupt data. */
#define GD_GAIT_MAX_RATE 100.0

/* Largest specific force an accelerometer CSV may hold, m/s^2 (100 g: past the
 * ±16 g of body-worn IMUs and the ±200 g of their high-g channels only at
 * impacts); larger values are refused as a wrong unit or corrupt data. */
#define GD_GAIT_MAX_ACC 980.665

/* Standard gravity, m/s^2 (the unit of `_g` accelerometer columns). */
#define GD_GAIT_STANDARD_GRAVITY 9.80665

/* Reading a gyroscope recording (src/gyro/gait_read.c).
 *
 * CSV with units in the column names: `time_s` (uneven timestamps are
 * resampled linearly onto a uniform grid, gd_imu_resample) or no time column
 * and a given rate; gyroscope columns `{left,right}_{thigh,shank,foot}_gyr_
 * {x,y,z}_{dps|rad_s}` (deg_s accepted as dps), one or both legs, 1-3 axes
 * per sensor, a shank or a foot required; other numeric columns are ignored (every field
 * must be a number, NaN or empty: a text column is refused, named by line
 * and column, as the CSV reader does). NaN or empty fields in
 * runs up to max_gap_s are interpolated linearly (held at the ends).
 * Optional accelerometer columns `{left,right}_{thigh,shank,foot}_acc_{x,y,z}_
 * {m_s2|g}` (specific force a − g in the sensor frame; g = 9.80665 m/s^2),
 * 1-3 axes per sensor, in the same sensor frame as that segment's gyroscope
 * (for the accelerometer anchor of absolute angles, anchor.h): checked like
 * the gyroscope columns (unit, NaN runs, finite, at most GD_GAIT_MAX_ACC) and,
 * for a 3-axis accelerometer, a mean magnitude over the recording of
 * 0.5-2 g (gravity is always in it: m/s^2 values in a `_g` column, or mg,
 * are refused). An accelerometer on a segment without a gyroscope is read
 * and noted in rec.note (the anchor needs the gyroscope's axis). Files
 * without accelerometer columns read exactly as before. */

/* Options of gd_gait_read_csv. Start from gd_gait_read_default_options. */
typedef struct gdGaitReadOptions {
  double rate_hz;        /* Hz; > 0: the rate of evenly spaced rows when there is no
                            time_s column, or the rate to resample time_s onto;
                            <= 0 (default 0): from the timestamps (1 / median interval) */
  int axis;              /* -1 (default): detect per sensor; 0, 1, 2: sagittal axis x, y, z
                            of every sensor (each sensor must then have that column) */
  int flip;              /* with axis >= 0: the axis points the other way (default 0) */
  double max_gap_s;      /* s, longest NaN run that is interpolated (0.1) */
  double min_duration_s; /* s, shortest recording accepted (2.0) */
  gdProgressFn progress; /* CSV: the fraction of the file read (stage "reading", as
                            gdCsvOptions.progress); .sto: not reported. NULL (default): none */
  void* progress_user;   /* passed to progress */
  int threads;           /* threads that parse a CSV (docs/gyro.md section 5.1): 0 (default)
                            one per online CPU, at most 4; n > 0: n (1: the calling thread
                            only); the result is the same bit for bit */
} gdGaitReadOptions;

/* {0 Hz (from time_s), axis -1 (detect), no flip, 0.1 s, 2.0 s, no progress, threads 0 (per CPU)} */
GD_API extern const gdGaitReadOptions gd_gait_read_default_options;

/* A recording read from a file: `in` is ready for gd_gait_analyze; its
 * gyroscope arrays are owned here (free with gd_gait_recording_free). */
typedef struct gdGaitRecording {
  gdGaitInput in;           /* rates in rad/s, n×3 interleaved per sensor, uniform samples */
  double* gyro[2][GD_NSEG]; /* the owned arrays behind in.gyro, NULL when absent */
  double* acc[2][GD_NSEG];  /* [side][segment] accelerometer, m/s^2 (specific force, sensor
                               frame), n×3 interleaved on the gyroscopes' time base, NULL when
                               absent */
  int acc_naxes[2][GD_NSEG]; /* accelerometer axes present per sensor (0..3); a missing axis
                                holds 0 */
  size_t rows;        /* data rows of the file */
  int resampled;      /* 1 when time_s was uneven (or re-rated) and resampled */
  char note[1024];    /* what the reader left out or overrode, for the caller to show ("" when
                         nothing): .sto IMU columns on no thigh or shank, a header DataRate the
                         time stamps disagree with */
} gdGaitRecording;

/* Read the gyroscope CSV `path` into *rec (overwritten; on error left
 * empty). opt NULL: defaults. Errors, each with a message in err (nullable)
 * that names the file and, where there is one, the line and column:
 * - GD_ERR_IO, GD_ERR_FORMAT, GD_ERR_NONFINITE (from the CSV reader, e.g.
 *   "walk.csv:12: ...");
 * - GD_ERR_UNITS: "walk.csv:1: column 'x': unknown unit 'rpm' (expected dps or rad_s)"
 *   (accelerometer: "... (expected m_s2 or g)");
 * - GD_ERR_DOMAIN: a rate over GD_GAIT_MAX_RATE or a specific force over
 *   GD_GAIT_MAX_ACC ("walk.csv:12: column '...': ... wrong unit?"), a 3-axis
 *   accelerometer whose mean magnitude is outside 0.5-2 g;
 * - GD_ERR_FORMAT: an axis given twice; time not strictly increasing ("walk.csv:401: ...");
 * - GD_ERR_NODATA: no data rows, no shank or foot gyroscope column, the given axis
 *   missing for a sensor, less than min_duration_s of data; two time stamps
 *   further apart than resampling may bridge (more missing samples at the
 *   grid's rate than a NaN run of max_gap_s, plus half a sample: "walk.csv:
 *   402: time jumps by 3.5 s (from 12 s): 349 samples at 100 Hz missing, ...");
 * - GD_ERR_NONFINITE: a NaN run longer than max_gap_s ("walk.csv:300:
 *   column '...': 50 missing (NaN) samples from here, ...") or an infinite value;
 * - GD_ERR_ARG: no time_s column and no rate_hz (or NULL arguments);
 * - GD_ERR_NOMEM. */
GD_API gdStatus gd_gait_read_csv(gdGaitRecording* rec, const char* path, const gdGaitReadOptions* opt,
                                 char* err, size_t err_sz);

/* Read the gyroscope CSV `path` (through the sensor map `map` as
 * gd_gait_read_csv_map reads it, or NULL) and run gd_gait_analyze on it
 * (settings s, NULL: defaults), with the result gd_gait_read_csv +
 * gd_gait_analyze give, bit for bit, in far less memory for a long recording:
 * from GD_GAIT_STREAM_MIN_MB of file on, the file is read four times (its
 * time column, then three times its rates) and only the sagittal rates are
 * kept (src/gyro/gait_stream.c; docs/gyro.md §5.1; 24 h of 4 sensors: 336
 * instead of 1131 MB); then *rec describes the
 * recording (in.n, t0, rate_hz, naxes, acc_naxes, rows, note) but holds no
 * arrays (rec->in.gyro, rec->gyro and rec->acc NULL; a caller that needs the
 * rates or accelerometers, e.g. gd_zupt_gait or gd_gait_analyze_acc, reads
 * with gd_gait_read_csv). A file that this reading does not take exactly as
 * the reader does (time stamps to resample, NaN runs too long, an error, a
 * sensor without still windows, a foot-only leg with a 3-axis accelerometer,
 * ...) is read into memory as before, rec then holding the arrays. *analysed (nullable): 1 when the file was read, so that
 * a status other than GD_OK is gd_gait_analyze's (no message in err); 0: a
 * reading error of gd_gait_read_csv(_map), message in err. Free r with
 * gd_gait_free and rec with gd_gait_recording_free. The progress bar of opt
 * covers the readings. The file must not be written to meanwhile (a change in
 * its number of rows sends it to the in-memory path). */
#define GD_GAIT_STREAM_MIN_MB 64
struct gdSensorMap;
GD_API gdStatus gd_gait_read_analyze_csv(gdGaitResult* r, gdGaitRecording* rec, const char* path,
                                         const struct gdSensorMap* map, const gdGaitReadOptions* opt,
                                         const gdGaitSettings* s, int* analysed, char* err, size_t err_sz);

/* Free the arrays of a recording and zero it (NULL accepted). */
GD_API void gd_gait_recording_free(gdGaitRecording* rec);

/* ------------------------------------------------------------------------
 * OpenSim / OpenSense .sto (src/gyro/gait_read.c, read with gd_opensim_read).
 *
 * 1. IMU angular velocities: a TimeSeriesTableVec3 file as OpenSim's
 *    STOFileAdapter_<SimTK::Vec3> writes it (DelimFileAdapter::extendWrite:
 *    key=value metadata such as DataRate=, then DataType=Vec3, version=3,
 *    OpenSimVersion=, endheader; a tab-separated label line "time" + one label
 *    per IMU; rows of tab-separated cells, each cell "x,y,z"), e.g. the
 *    IMUDataReporter's <base>_angular_velocity.sto (OpenSim 4.1-4.2 spell it
 *    <base>_angular_veolcity.sto) or an OpenSense IMU reader's angular-velocity
 *    table written with STOFileAdapterVec3. Rates are rad/s (OpenSim is SI;
 *    Simbody angular velocities); a header inDegrees=yes makes them deg/s.
 *    IMU labels are the body name + "_imu" (OpenSenseUtilities::addModelIMUs);
 *    matched without case, with or without the "_imu" suffix, as
 *    SEG_SIDE or SIDE_SEG with SIDE r, l, right or left and
 *      thigh: SEG femur or thigh (femur_r_imu, thigh_l, right_thigh_imu, ...)
 *      shank: SEG tibia or shank (tibia_l_imu, shank_r, left_shank, ...)
 *      foot:  SEG calcn or foot (calcn_r_imu, foot_l, right_foot_imu, ...)
 *    Other IMUs (pelvis_imu, torso_imu, toes_r_imu, ...) are ignored and named
 *    in rec->note. The axis is found per sensor, so the frame the rates are
 *    expressed in is not needed: the IMU's own (a real sensor; IMUDataReporter
 *    since opensim-core issue #3367) or ground (IMUDataReporter before that,
 *    issue #3366), where the sagittal axis is fixed only while the walker
 *    keeps its heading (turns then blur it).
 * 2. Scalar columns (DataType=double or none, e.g. a version 1 Storage file):
 *    the CSV column names above ({left,right}_{thigh,shank,foot}_gyr_{x,y,z}_
 *    {dps|rad_s}), time from the file's "time" column.
 * Refused with the line of the header: DataType=Quaternion (the IMU
 * orientations file <base>_orientations.sto), any other DataType; a Vec3 file
 * whose name says linear accelerations (<base>_linear_accelerations.sto has the
 * same layout). Gaps, time checks, resampling and options as for CSV. */

/* Read the OpenSim .sto (or .mot) `path` into *rec, as gd_gait_read_csv does
 * for a CSV. Errors name the file and the line (and column where there is
 * one): those of gd_opensim_read (e.g. "walk.sto:40:3 'tibia_r_imu_x': Vec3
 * cell has 2 components, expected 3", a truncated row, a non-finite value);
 * GD_ERR_UNSUPPORTED for a DataType that is not Vec3 or double
 * ("walk.sto:2: DataType=Quaternion: ..."); GD_ERR_FORMAT for an accelerations
 * file, two IMUs on one segment, time not strictly increasing; GD_ERR_NODATA
 * when no shank or foot IMU (or column) is found ("walk.sto:7: no shank or foot IMU ...; the
 * file has pelvis_imu, femur_r_imu"), no data rows, too short; the NaN-gap,
 * range and option errors of gd_gait_read_csv; GD_ERR_NOMEM. */
GD_API gdStatus gd_gait_read_sto(gdGaitRecording* rec, const char* path, const gdGaitReadOptions* opt,
                                 char* err, size_t err_sz);

/* Read a gyroscope recording by its extension: .sto / .mot with
 * gd_gait_read_sto, anything else with gd_gait_read_csv. */
GD_API gdStatus gd_gait_read(gdGaitRecording* rec, const char* path, const gdGaitReadOptions* opt, char* err,
                             size_t err_sz);

/* Does the .sto/.mot `path` hold gyroscope data: a label after "time" that
 * is an IMU (ends in "_imu", or a thigh/shank name above) or a CSV-style
 * gyroscope column? *found = 1 / 0 (0 also when there is no endheader line:
 * not an OpenSim file). Reads only the header and the label line. GD_ERR_IO
 * (cannot open), GD_ERR_ARG. */
GD_API gdStatus gd_gait_sto_has_gyro(const char* path, int* found, char* err, size_t err_sz);

/* Does the header line of the CSV `path` name a gyroscope column
 * ({left,right}_{thigh,shank,foot}_gyr_...)? *found = 1 / 0. Reads only up to the
 * header, as gd_gait_read_csv reads it (comment and blank lines, any line
 * ending, quoted names); a header that does not read gives 0. GD_ERR_IO
 * (cannot open), GD_ERR_ARG. */
GD_API gdStatus gd_gait_csv_has_gyro(const char* path, int* found, char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_GAIT_READ_H */
