# SPDX-License-Identifier: GPL-3.0-or-later
# hostile .sto for gaitdyn gyro: two IMUs on one segment (tests/cli/gyro/gyro_sto.inc):
# a message naming the file (and line/column), exit 1, no output left behind
. "$(dirname "$0")/gyro_sto.inc"
s_valid valid.sto
sed "6s/femur_l_imu/thigh_r_imu/" valid.sto > in.sto
s_run in.sto
