# SPDX-License-Identifier: GPL-3.0-or-later
# The main job with no input runs the built-in synthetic trial and writes
# every results file and the report.
"$GAITDYN" analyze -q -o res || exit 1
for f in summary.json timeseries.csv cycle.csv events.csv strides.csv actuator.csv report.html \
         figures/cycle_knee_torque.png figures/events.png figures/actuator_torque.png; do
  [ -s "res/$f" ] || { echo "missing res/$f"; exit 1; }
done
# 101 points of the cycle plus the header
[ "$(grep -vc '^#' res/cycle.csv)" = 102 ] || { echo "cycle.csv rows"; exit 1; }
# three speeds in the actuator table, peak knee torque rising with speed
awk -F, 'NR>1 {print $5}' res/actuator.csv | sort -c -g || { echo "knee torque not rising with speed"; exit 1; }
grep -c 'data:image/png;base64' res/report.html
