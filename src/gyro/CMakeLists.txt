# SPDX-License-Identifier: GPL-3.0-or-later
# gyro: gyroscope gait analysis and its recording readers, on top of core and io
# (GSL for the axis eigenvectors)
gd_layer(gyro SOURCES
  anchor_acc.c
  events.c
  filter_zerolag.c
  gait.c
  gait_acc.c
  gait_csv_blocks.c
  gait_csv_fast.c
  gait_stream.c
  gait_map.c
  gait_params.c
  gait_read.c
  imu.c
  spatial.c
  synth.c
  synth_knee.c
  synth_normative.c
  temporal.c
  virtual_imu.c
  xsens.c
  zupt.c
  DEPS PkgConfig::GSL Threads::Threads)
