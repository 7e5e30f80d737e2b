# SPDX-License-Identifier: GPL-3.0-or-later
# hostile input for gaitdyn capacity: the last row cut inside the row (no newline) (tests/cli/lib/hostile.inc):
# a message naming the file (and line/column), exit 1, no output left behind
. "$(dirname "$0")/../lib/hostile.inc"
awk 'BEGIN { print "time_s,hip_flexion_rad,knee_flexion_rad"; for (i = 0; i < 600; i++) { t = i / 100; printf "%.2f,%.5f,%.5f\n", t, 0.35 * sin(5.712 * t), 0.6 + 0.5 * sin(5.712 * t - 1) } }' > valid.csv
h_table truncated knee_flexion_rad valid.csv in.csv
"$GAITDYN" capacity in.csv -o out.csv
rc=$?
h_none out.csv
exit $rc
