/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the gyroscope CSV reader (gd_gait_read_csv). The first
 * byte picks the read options (fuzz_gyro_common.h). A failure names the
 * file and leaves the recording empty; a recording keeps its invariants,
 * reads the same again through gd_gait_read and is found by the header probe
 * gd_gait_csv_has_gyro. */
#include "gaitdyn/gyro/gait_read.h"
#include "fuzz_gyro_common.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  gdGaitReadOptions o = gd_fuzz_gyro_options(data[0], 0);
  const char* path = gd_fuzz_put("walk.csv", data + 1, size - 1);
  gd_fuzz_gyro_run(path, &o, 0);
  return 0;
}
