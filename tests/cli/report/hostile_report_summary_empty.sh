# SPDX-License-Identifier: GPL-3.0-or-later
# hostile input for gaitdyn report: an empty summary.json in a results directory
# written by gaitdyn analyze: a message naming the file, exit 1, no page left behind
. "$(dirname "$0")/../lib/hostile.inc"
awk 'BEGIN { print "time_s,thigh_angle_deg,shank_angle_deg"; for (i = 0; i < 600; i++) { t = i / 100; printf "%.2f,%.4f,%.4f\n", t, 20 * sin(5.712 * t), 30 + 30 * sin(5.712 * t - 1) } }' > walk.csv
"$GAITDYN" analyze -q --no-report walk.csv -o res >/dev/null || exit 2
cp "res/summary.json" valid.txt
h_table empty x valid.txt "res/summary.json"
"$GAITDYN" report res -o page.html
rc=$?
h_none page.html res/report.html
exit $rc
