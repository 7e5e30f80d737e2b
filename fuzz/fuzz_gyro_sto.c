/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the OpenSim/OpenSense .sto gyroscope reader
 * (gd_gait_read_sto): DataType=Vec3 IMU angular velocities ("x,y,z" cells)
 * and scalar columns. The first byte picks the read options and the file name
 * (fuzz_gyro_common.h): <base>_angular_velocity.sto, or
 * <base>_linear_accelerations.sto, which a Vec3 file must be refused for.
 * Properties as for the CSV target, the probe being gd_gait_sto_has_gyro. */
#include "gaitdyn/gyro/gait_read.h"
#include "fuzz_gyro_common.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  gdGaitReadOptions o = gd_fuzz_gyro_options(data[0], 1);
  int accel = data[0] >> 7;
  const char* path =
      gd_fuzz_put(accel ? "walk_linear_accelerations.sto" : "walk_angular_velocity.sto", data + 1, size - 1);
  gd_fuzz_gyro_run(path, &o, 1);
  return 0;
}
