/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: reading a gyroscope recording through a sensor map (the user's
 * own column names, scales and units; the map format is
 * gaitdyn/io/sensor_map.h, docs/gyro.md §4). src/gyro/gait_map.c checks a
 * map's sensors; src/gyro/gait_read.c names the segments (as for OpenSense
 * IMU labels) and reads a file through a map. */
#ifndef GAITDYN_GAIT_MAP_H
#define GAITDYN_GAIT_MAP_H

#include <stddef.h>

#include "gaitdyn/core/types.h"
#include "gaitdyn/gyro/gait_read.h"
#include "gaitdyn/io/sensor_map.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The side (GD_LEFT, GD_RIGHT) and segment (GD_THIGH, GD_SHANK, GD_FOOT) a
 * map sensor name stands for: {left,right}_{thigh,shank,foot} (also
 * SEG_SIDE, r/l, femur/tibia/calcn, any case: the OpenSense names). 1 when
 * the name is one of them, else 0. */
GD_API int gd_gait_map_segment(const char* sensor, int* side, int* seg);

/* Read the map at path (gd_sensor_map_read) and check that every sensor
 * names a leg segment, once (Xsens maps: and a file or device_id of its
 * own). Errors as gd_sensor_map_read, and GD_ERR_FORMAT "map.json:
 * sensors.pelvis: not a leg segment (expected {left,right}_{thigh,shank,foot})",
 * "... given twice", "... device_id '00B421AF' is also sensors.left_shank's". */
GD_API gdStatus gd_gait_map_read(const char* path, gdSensorMap* m, char* err, size_t err_sz);

/* Read the CSV `path` into *rec as gd_gait_read_csv does, but with its
 * columns found through `map` (checked by gd_gait_map_read): the named
 * gyroscope and accelerometer columns, scaled to rad/s and m/s^2, the time
 * column scaled to s (none: opt->rate_hz; several: the first whose stamps
 * increase strictly, named in rec->note when it is not the first),
 * map->header_rows header rows.
 * Other columns are ignored. A sensor whose consecutive samples repeat
 * exactly (every channel equal to the previous row's: a sensor sampled
 * slower than the file's rows and each sample written again) has the repeats
 * replaced by linear interpolation between its own samples; rec->note says
 * which sensor and how many ("left_foot: 700 of 1400 samples repeat the
 * previous one (true rate ~50 Hz): interpolated to 100 Hz"); one whose every
 * row is the same (not recording) is left out, and noted.
 * Errors: those of gd_gait_read_csv (a time error: the first clock's), and
 * GD_ERR_FORMAT "walk.csv:1: map sensors.left_shank: no column 'Gyro_x' in
 * the file", "walk.csv:1: map time column 'T' is also a sensor's gyr
 * column"; GD_ERR_NODATA "walk.csv:700: map sensors.left_foot: every channel
 * repeats the row before on 31 rows from here (a sensor that stopped
 * sending?), longer than the 0.1 s that are interpolated; ...", "walk.csv:
 * no shank or foot gyroscope of the map has data (left_shank: each of the
 * 600 rows the same)". */
GD_API gdStatus gd_gait_read_csv_map(gdGaitRecording* rec, const char* path, const gdSensorMap* map,
                                     const gdGaitReadOptions* opt, char* err, size_t err_sz);

/* Read a recording through `map` (checked by gd_gait_map_read), whatever its
 * format: a CSV map reads paths[0] (npaths must be 1) with
 * gd_gait_read_csv_map; an Xsens map ("format": "xsens") reads one export per
 * sensor from the directory paths[0] or from the files paths[0..npaths) with
 * gd_xsens_read (xsens.h). Errors are theirs, and GD_ERR_ARG for several
 * files through a CSV map. */
GD_API gdStatus gd_gait_read_map(gdGaitRecording* rec, const char* const* paths, size_t npaths,
                                 const gdSensorMap* map, const gdGaitReadOptions* opt, char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_GAIT_MAP_H */
