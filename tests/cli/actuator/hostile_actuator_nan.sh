# SPDX-License-Identifier: GPL-3.0-or-later
# hostile input for gaitdyn actuator: NaN in a data column (tests/cli/lib/hostile.inc):
# a message naming the file (and line/column), exit 1, no output left behind
. "$(dirname "$0")/../lib/hostile.inc"
awk 'BEGIN { print "time_s,hip_flexion_rad,knee_flexion_rad,hip_torque_Nm,knee_torque_Nm"; for (i = 0; i < 600; i++) { t = i / 100; printf "%.2f,%.5f,%.5f,%.3f,%.3f\n", t, 0.35 * sin(5.712 * t), 0.6 + 0.5 * sin(5.712 * t - 1), 40 * sin(5.712 * t + 0.5), 20 * sin(5.712 * t + 1) } }' > valid.csv
h_table nan knee_flexion_rad valid.csv in.csv
"$GAITDYN" actuator in.csv --hs 1.1,2.2,3.3 -o out.json
rc=$?
h_none out.json
exit $rc
