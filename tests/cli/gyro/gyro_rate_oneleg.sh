# SPDX-License-Identifier: GPL-3.0-or-later
# right shank only, rad/s, no time column (--rate), no segment lengths, no standing
set -e
G=$(dirname "$0")/../lib/gyro_gen.awk
awk -v dur=15 -v legs=right -v thigh=0 -v unit=rad_s -v bias=3 -f "$G" | cut -d, -f2- > in.csv
$GAITDYN gyro in.csv -o strides.csv --rate 100 --json summary.json
grep -o "\"bias_method\":[^,]*" summary.json
head -2 strides.csv | tail -1 | cut -d, -f1,11,14
