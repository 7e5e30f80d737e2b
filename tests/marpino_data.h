/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reading the Marpino Walking-dataset walks (Young group,
 * GD_SHARED_DATA_DIR/marpino-walking-young, PROVENANCE.md there) for the tests
 * that use them: the 19 trials, the six whose left-foot IMU runs at 50 Hz,
 * the sensor map examples/maps/marpino.json and one trial read through it
 * (gd_gait_read_csv_map), with its raw columns (the foot pressure) when asked.
 * Header-only, for tests; needs test.h (gd_test_data) and GD_SOURCE_DIR. */
#ifndef GAITDYN_TESTS_MARPINO_DATA_H
#define GAITDYN_TESTS_MARPINO_DATA_H

#include <stdio.h>
#include <string.h>

#include "gaitdyn/gyro/gait_map.h"
#include "gaitdyn/io/io.h"
#include "test.h"

#ifndef GD_SOURCE_DIR
#define GD_SOURCE_DIR "."
#endif

static const char* const marpino_trials[] = {
    "20180518_1", "20180518_2", "20180518_3", "20180518_4", "20180518_5", "20180518_6", "20180518_8",
    "20180621_1", "20180621_10", "20180621_2", "20180621_6", "20180621_7", "20180621_8", "20180621_9",
    "20180713_1", "20180713_2", "20180713_3", "20180713_4", "20180713_6"};
#define MARPINO_NTRIAL (sizeof marpino_trials / sizeof marpino_trials[0])

/* 1 when the trial's left-foot IMU runs at 50 Hz with every sample written twice (PROVENANCE) */
static inline int marpino_slow_left_foot(const char* trial) {
  static const char* const slow[] = {"20180518_1", "20180518_2", "20180518_3",
                                     "20180518_5", "20180518_6", "20180518_8"};
  for (size_t k = 0; k < sizeof slow / sizeof *slow; k++)
    if (!strcmp(trial, slow[k])) return 1;
  return 0;
}

/* the sensor map examples/maps/marpino.json */
static inline gdStatus marpino_map(gdSensorMap* map, char* err, size_t err_sz) {
  char path[4096];
  snprintf(path, sizeof path, "%s/examples/maps/marpino.json", GD_SOURCE_DIR);
  return gd_gait_map_read(path, map, err, err_sz);
}

/* the map read for a test's main(), a failed check naming the error when it cannot be: 1 when read */
static inline int marpino_map_checked(gdSensorMap* map) {
  char err[512] = "";
  gdStatus st = marpino_map(map, err, sizeof err);
  GD_CHECK_MSG(st == GD_OK, "%s", err);
  return st == GD_OK;
}

/* trial `name` through the map into *rec; with raw != NULL also the file's
 * own columns as a table (the pressure Ext1_k toe, Ext2_k heel, k = 1 right,
 * 6 left; its last row repeats sensor 1's previous one: use nrows − 1).
 * On error nothing is left to free. */
static inline gdStatus marpino_read(const gdSensorMap* map, const char* name, gdGaitRecording* rec,
                                    gdTable** raw, char* err, size_t err_sz) {
  char path[4096];
  snprintf(path, sizeof path, "%s/marpino-walking-young/%s.csv", gd_test_data(), name);
  gdStatus st = gd_gait_read_csv_map(rec, path, map, NULL, err, err_sz);
  if (st != GD_OK || !raw) return st;
  gdCsvOptions co = gd_csv_default_options;
  st = gd_csv_read(path, &co, raw, err, err_sz);
  if (st != GD_OK) gd_gait_recording_free(rec);
  return st;
}

#endif /* GAITDYN_TESTS_MARPINO_DATA_H */
