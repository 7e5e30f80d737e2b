# SPDX-License-Identifier: GPL-3.0-or-later
# hostile input for gaitdyn simulate: an unknown unit suffix (_furlong) (tests/cli/lib/hostile.inc):
# a message naming the file (and line/column), exit 1, no output left behind
. "$(dirname "$0")/../lib/hostile.inc"
awk 'BEGIN { print "time_s,hip_torque_Nm"; for (i = 0; i < 600; i++) { t = i / 1000; printf "%.3f,%.4f\n", t, 10 * sin(6.283 * t) } }' > valid.csv
h_table units hip_torque_Nm valid.csv in.csv
"$GAITDYN" simulate --hip-torque-csv in.csv -o out.csv
rc=$?
h_none out.csv
exit $rc
