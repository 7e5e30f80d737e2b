/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: a sensor map, read from JSON (src/io/json/sensor_map_json.c):
 * which columns of a user's own file hold which sensor's gyroscope and
 * accelerometer axes, their scale and unit, and the time column and its unit,
 * so a file is read as it is, without renaming. The gyroscope reader that
 * uses it is gaitdyn/gyro/gait_map.h; docs/gyro.md §4 describes the format:
 *
 *   {
 *     "header_rows": 1,
 *     "time": {"column": "Time_2", "unit": "ms"},
 *     "sensors": {
 *       "right_shank": {
 *         "gyr": ["Gyro_read_x_2", "Gyro_read_y_2", "Gyro_read_z_2"],
 *         "gyr_unit": "dps", "gyr_scale": 0.01,
 *         "acc": ["Acc_read_x_2", "Acc_read_y_2", "Acc_read_z_2"],
 *         "acc_unit": "g", "acc_scale": 0.0001
 *       }
 *     }
 *   }
 *
 * value in the file × scale = value in unit. "gyr"/"acc": 1-3 column names
 * for the axes x, y, z (null or "" for an absent axis). Units: gyroscope dps
 * (deg_s) or rad_s; accelerometer g or m_s2; time s, ms or us. "time" may be
 * null or absent: evenly spaced rows at "rate_hz" (or the reader's rate).
 * "time.column" may also be an array of up to GD_MAP_MAX_CLOCKS names, the
 * same clock written by several sensors (["Time_2", "Time_3"]): the first
 * whose time stamps increase strictly is the time, so that a file whose
 * first clock repeats its stamps (a sensor that ran at half the rate of the
 * rows writes each of its samples twice, time stamp included) is still read;
 * the recording's note names the clock used when it is not the first.
 * "comment" is free text. Unknown keys are errors.
 *
 * "format": "xsens" (default "csv") maps Xsens MT Manager text exports, one
 * file per sensor (gaitdyn/gyro/xsens.h): each sensor names its file,
 * "file": "MT_012005D6_031-000_00B421AF.txt" (in the recording's directory),
 * or its device, "device_id": "00B421AF" (the export's DeviceId header line,
 * or the file name's last "_" part); "gyr" defaults to Gyr_X, Gyr_Y, Gyr_Z in
 * rad_s and "acc" to the file's Acc_X, Acc_Y, Acc_Z in m_s2 when it has them.
 * The clock is the export's own (SampleTimeFine, PacketCounter): "time" and
 * "header_rows" are refused; "rate_hz" is the rate of exports that state none. */
#ifndef GAITDYN_SENSOR_MAP_H
#define GAITDYN_SENSOR_MAP_H

#include <stddef.h>

#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GD_MAP_MAX_SENSORS 16 /* sensors in one map */
#define GD_MAP_NAME 96        /* longest column or sensor name + 1 */
#define GD_MAP_MAX_CLOCKS 8   /* names in "time.column" */

/* what the map's files are ("format") */
typedef enum gdSensorMapFormat {
  GD_MAP_FORMAT_CSV = 0,  /* one CSV with the sensors' columns (default) */
  GD_MAP_FORMAT_XSENS = 1 /* Xsens MT Manager exports, one file per sensor */
} gdSensorMapFormat;

/* one sensor of a map */
typedef struct gdSensorMapEntry {
  char sensor[GD_MAP_NAME];    /* the map's key, e.g. "left_shank" */
  char gyr[3][GD_MAP_NAME];    /* columns of the gyroscope axes x, y, z ("" = absent) */
  char acc[3][GD_MAP_NAME];    /* columns of the accelerometer axes ("" = absent) */
  double gyr_to_rad_s;         /* file value × this = rad/s (scale × unit) */
  double acc_to_m_s2;          /* file value × this = m/s^2 */
  char file[GD_MAP_NAME];      /* xsens: the sensor's file ("" = found by device_id) */
  char device_id[GD_MAP_NAME]; /* xsens: its DeviceId, hex digits ("" = found by file) */
} gdSensorMapEntry;

/* a whole map */
typedef struct gdSensorMap {
  int header_rows;             /* rows of column names (1 default; 2 for a sensor row + axis row,
                                  the names then joined with '_' as gd_csv_read does) */
  char time[GD_MAP_NAME];      /* time column ("" = none) */
  double time_to_s;            /* time value × this = s (every clock's) */
  char time_alt[GD_MAP_MAX_CLOCKS - 1][GD_MAP_NAME]; /* the other clocks, in the order to try them */
  size_t ntime_alt;

  double rate_hz;              /* "rate_hz": Hz of evenly spaced rows when there is no time column
                                  (0: not given) */
  size_t nsensors;
  gdSensorMapEntry sensor[GD_MAP_MAX_SENSORS];
  int format;                  /* gdSensorMapFormat ("format", default GD_MAP_FORMAT_CSV) */
} gdSensorMap;

/* Parse the map in text[0..len) (name for messages) into *m. Errors
 * (GD_ERR_FORMAT, message "name: ..." naming the key): not JSON (with the
 * line), a key or value of the wrong type, an unknown key, an unknown unit,
 * a scale that is not a finite number > 0, no sensor, more than
 * GD_MAP_MAX_SENSORS, a name longer than GD_MAP_NAME - 1, a time column
 * array that is empty, longer than GD_MAP_MAX_CLOCKS or names one twice, a sensor with no
 * gyroscope column; an unknown "format"; with "xsens", a sensor with neither or
 * both of "file" and "device_id", a device_id that is not 1-16 hex digits,
 * "time" or "header_rows"; without it, "file" or "device_id". */
GD_API gdStatus gd_sensor_map_parse(const char* text, size_t len, const char* name, gdSensorMap* m, char* err,
                                    size_t err_sz);

/* Read the map file at path (at most 1 MB) with gd_sensor_map_parse;
 * GD_ERR_IO when it cannot be read. */
GD_API gdStatus gd_sensor_map_read(const char* path, gdSensorMap* m, char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_SENSOR_MAP_H */
