# SPDX-License-Identifier: GPL-3.0-or-later
# hostile .sto for gaitdyn gyro: 0.5 s of NaN in one IMU (longer than the 0.1 s interpolated) (tests/cli/gyro/gyro_sto.inc):
# a message naming the file (and line/column), exit 1, no output left behind
. "$(dirname "$0")/gyro_sto.inc"
s_valid valid.sto
awk -F"\t" -v OFS="\t" "NR >= 300 && NR < 350 { \$3 = \"nan,nan,nan\" } 1" valid.sto > in.sto
s_run in.sto
