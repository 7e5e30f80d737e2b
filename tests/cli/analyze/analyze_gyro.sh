# SPDX-License-Identifier: GPL-3.0-or-later
# The main job on a gyroscope recording (two legs, thigh + shank, 3 s standing,
# then walking with 1.1 s strides): events, strides with stride length from the
# model's segment lengths, a summary; no torque files; the report reads it.
set -e
G=$(dirname "$0")/../lib/gyro_gen.awk
awk -v dur=20 -v stand=3 -f "$G" > walk.csv
"$GAITDYN" analyze -q walk.csv -o res --no-report
for f in summary.json events.csv strides.csv; do [ -s "res/$f" ] || { echo "missing res/$f"; exit 1; }; done
for f in timeseries.csv cycle.csv actuator.csv; do [ -e "res/$f" ] && { echo "unexpected res/$f"; exit 1; }; done
head -1 res/strides.csv
head -1 res/events.csv
echo "rows $(($(wc -l < res/strides.csv) - 1))"
grep -c ",HS$" res/events.csv | sed "s/^/HS events /"
grep -c ",MS$" res/events.csv | sed "s/^/MS events /"
# stride time 1.1 s in every row; stride length from the chord method, finite
awk -F, 'NR>1 && ($5 < 1.09 || $5 > 1.11 || $10 == "nan" || $12 == "none") {bad++} END {print "bad rows " bad + 0}' res/strides.csv
grep -q '"input_type":[[:space:]]*"gyroscopes"' res/summary.json && echo "input type gyroscopes"
grep -q '"bias_method":[[:space:]]*"stationary"' res/summary.json && echo "bias stationary"
grep -q '"axis_method":[[:space:]]*"hinge"' res/summary.json && echo "axis hinge"
grep -q '"cadence_steps_min"' res/summary.json && echo "cadence present"
grep -q 'no torques' res/summary.json && echo "no torques noted"
"$GAITDYN" report res -o report.html
[ -s report.html ] && grep -q "<h2>Strides" report.html && echo "report has strides"
# two gyroscope recordings: one directory each, no combined demand table
awk -v dur=12 -v legs=right -f "$G" > right.csv
"$GAITDYN" analyze -q walk.csv right.csv -o multi --no-report > /dev/null
ls multi | tr '\n' ' ' | sed 's/^/multi: /'; echo
[ -s multi/right/strides.csv ] && grep -q '"right"' multi/right/summary.json && ! grep -q '^left' multi/right/strides.csv && echo "right only"
