# SPDX-License-Identifier: GPL-3.0-or-later
# hostile input for gaitdyn control: an unknown unit suffix (_furlong) (tests/cli/lib/hostile.inc):
# a message naming the file (and line/column), exit 1, no output left behind
. "$(dirname "$0")/../lib/hostile.inc"
awk 'BEGIN { print "time_s,thigh_angle_deg,knee_flexion_deg"; for (i = 0; i < 600; i++) { t = i / 100; printf "%.2f,%.4f,%.4f\n", t, 20 * sin(5.712 * t), 30 + 30 * sin(5.712 * t - 1) } }' > valid.csv
h_table units knee_flexion_deg valid.csv in.csv
printf '{"type": "paper"}\n' > paper.json
"$GAITDYN" control --controller paper.json in.csv -o out.csv
rc=$?
h_none out.csv
exit $rc
