# SPDX-License-Identifier: GPL-3.0-or-later
# two legs, thigh + shank, 3 s standing then walking: events, strides, JSON
set -e
G=$(dirname "$0")/../lib/gyro_gen.awk
awk -v dur=20 -v stand=3 -f "$G" > walk.csv
$GAITDYN gyro walk.csv -o strides.csv --events events.csv --json summary.json --height 1.75
head -1 strides.csv
echo "rows $(($(wc -l < strides.csv) - 1))"
grep -c ",HS$" events.csv | sed "s/^/HS events /"
grep -q "\"bias_method\":.*\"stationary\"" summary.json && echo "bias stationary"
grep -q "\"asymmetry_pct\"" summary.json && echo "asymmetry present"
