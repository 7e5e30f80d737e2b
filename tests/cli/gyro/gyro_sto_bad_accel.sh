# SPDX-License-Identifier: GPL-3.0-or-later
# hostile .sto for gaitdyn gyro: OpenSense linear accelerations (same layout, told by the file name) (tests/cli/gyro/gyro_sto.inc):
# a message naming the file (and line/column), exit 1, no output left behind
. "$(dirname "$0")/gyro_sto.inc"
s_valid in_linear_accelerations.sto
s_run in_linear_accelerations.sto
