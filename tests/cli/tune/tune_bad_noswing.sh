# SPDX-License-Identifier: GPL-3.0-or-later
# a recording without a swing (standing still): a clear error, no output
awk 'BEGIN { print "time_s,hip_flexion_deg,knee_flexion_deg"; for (i = 0; i <= 300; i++) printf "%.2f,%.3f,%.3f\n", i / 100, 2 * sin(i / 50), 5 }' >stand.csv
"$GAITDYN" tune stand.csv -o tuned.json
rc=$?
[ -e tuned.json ] && echo "output written"
exit $rc
