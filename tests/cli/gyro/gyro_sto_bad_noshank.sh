# SPDX-License-Identifier: GPL-3.0-or-later
# hostile .sto for gaitdyn gyro: no shank or foot IMU among the labels (tests/cli/gyro/gyro_sto.inc):
# a message naming the file (and line/column), exit 1, no output left behind
. "$(dirname "$0")/gyro_sto.inc"
s_valid valid.sto
sed "6s/tibia_r_imu/toes_r_imu/; 6s/tibia_l_imu/torso_imu/" valid.sto > in.sto
s_run in.sto
