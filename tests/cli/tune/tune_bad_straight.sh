# SPDX-License-Identifier: GPL-3.0-or-later
# a knee that never flexes: a clear error and no output
awk 'BEGIN { print "time_s,thigh_angle_deg,knee_flexion_deg,controller_state"; for (i = 0; i <= 400; i++) printf "%.3f,%.3f,%.3f,1\n", i / 1000, -10 + 0.05 * i, 2 }' >straight.csv
"$GAITDYN" tune straight.csv -o tuned.json
rc=$?
[ -e tuned.json ] && echo "output written"
exit $rc
