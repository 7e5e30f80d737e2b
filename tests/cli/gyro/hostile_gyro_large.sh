# SPDX-License-Identifier: GPL-3.0-or-later
# hostile input for gaitdyn gyro: a large recording (GD_HOSTILE_BIG_MB / 4 s of
# walking x 100, default 800 s at 100 Hz, ~9 MB) with a 0.5 s NaN gap near its
# end: the message names the line and column, exit 1, no output left behind
. "$(dirname "$0")/../lib/hostile.inc"
dur=$(( ${GD_HOSTILE_BIG_MB:-32} * 25 ))
awk -v dur="$dur" -f "$(dirname "$0")/../lib/gyro_gen.awk" > valid.csv
n=$(wc -l < valid.csv)
awk -F, -v OFS=, -v a=$((n - 100)) -v b=$((n - 50)) 'NR >= a && NR < b { $6 = "nan" } 1' valid.csv > in.csv
"$GAITDYN" gyro in.csv -o out.csv --json out.json 2>err.txt
rc=$?
cat err.txt >&2
grep -q "^gaitdyn gyro: in.csv:$((n - 100)): column 'right_shank_gyr_y_dps'" err.txt || { echo "line $((n - 100)) not named"; exit 98; }
h_none out.csv out.json events.csv
exit $rc
