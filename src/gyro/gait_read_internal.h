/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn (private): which reader gd_gait_read_csv and gd_gait_read_csv_map
 * use (src/gyro/gait_read.c), for the tests and benchmarks that compare them. */
#ifndef GAITDYN_GAIT_READ_INTERNAL_H
#define GAITDYN_GAIT_READ_INTERNAL_H

#include "gaitdyn/gyro/gait_read.h"
#include "gaitdyn/io/sensor_map.h"
#include "gaitdyn/io/table.h"

enum {
  GDI_GAIT_READ_AUTO = 0, /* the one-pass reader, the table reader for the files it does not take */
  GDI_GAIT_READ_TABLE,    /* the table reader (gd_csv_read) only */
  GDI_GAIT_READ_FAST      /* the one-pass reader only: GD_ERR_UNSUPPORTED ("...: not for the one-pass
                             reader: why") for a file it leaves to the table reader */
};

/* a gyroscope or accelerometer column recognised from its name */
typedef struct gdiGaitCol {
  size_t col;
  int side, seg, axis;
  double factor; /* to rad/s (gyroscope) or m/s^2 (accelerometer) */
  size_t fcol;   /* column of the file (1 = time) for messages; 0: name only (CSV) */
  int vec;       /* 1: one component of a Vec3 cell (.sto IMU column) */
  int acc;       /* 1: accelerometer channel (specific force) */
} gdiGaitCol;

/* The pieces of the CSV reader the file-source analysis (gait_stream.c)
 * reads a file with, so that it reads it exactly as gd_gait_read_csv(_map):
 * the options as the reader takes them (a map's rate for untimed rows,
 * checked); the columns of the header t (gc[t->ncols + 6 · sensors + 1]:
 * gyroscope and accelerometer channels, have[side][seg][axis, 3 + acc axis],
 * *tc the time column or -1); the longest NaN run filled; the note of a
 * map's repeated rows; the recording's axes, notes and time base (no arrays). */
gdStatus gdi_gait_csv_options(gdGaitReadOptions* ro, const char* path, const gdSensorMap* map,
                              const gdGaitReadOptions* opt, char* err, size_t err_sz);
gdStatus gdi_gait_csv_columns(const gdTable* t, const char* path, const gdSensorMap* map, const gdGaitReadOptions* o,
                              gdiGaitCol* gc, size_t* ng, int have[2][GD_NSEG][6], long* tc, char* err,
                              size_t err_sz);
size_t gdi_gait_gap_samples(double max_gap_s, double rate, size_t n);
void gdi_gait_repeats_note(char* note, size_t note_sz, const char* sensor, size_t rep, size_t n, double rate);
void gdi_gait_describe(gdGaitRecording* rec, int have[2][GD_NSEG][6], const gdGaitReadOptions* o, size_t n,
                       double t0, double rate);

/* gd_gait_read_csv (map NULL) or gd_gait_read_csv_map with the reader `mode` */
gdStatus gdi_gait_read_csv_mode(gdGaitRecording* rec, const char* path, const gdSensorMap* map,
                                const gdGaitReadOptions* opt, int mode, char* err, size_t err_sz);

/* gd_gait_read_analyze_csv with the path chosen: AUTO as it chooses (the
 * file source from a size on), STREAM the file source only
 * (GD_ERR_UNSUPPORTED for a file it leaves to the reader), MEMORY the reader
 * and gd_gait_analyze */
enum { GDI_GAIT_ANALYZE_AUTO = 0, GDI_GAIT_ANALYZE_STREAM, GDI_GAIT_ANALYZE_MEMORY };
gdStatus gdi_gait_read_analyze_mode(gdGaitResult* r, gdGaitRecording* rec, const char* path, const gdSensorMap* map,
                                    const gdGaitReadOptions* opt, const gdGaitSettings* s, int mode, int* analysed,
                                    char* err, size_t err_sz);

#endif
