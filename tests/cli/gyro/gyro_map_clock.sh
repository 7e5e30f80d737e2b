# SPDX-License-Identifier: GPL-3.0-or-later
# A clock written by every IMU, and the IMU whose column the map takes as the time running at half
# the rate: Marpino trial 20180518_1 with its right shank (IMU 2, whose Time_2 is the map's first
# clock) made a 50 Hz sensor, every second row repeating the one before in Time_2, Acc_read_*_2
# and Gyro_read_*_2, as the young walks' left-foot IMU writes six of them. The shipped map lists
# Time_2 to Time_5: the time comes from Time_3, the shank is found at 50 Hz and interpolated, and
# the walk gives the strides and events of the file as recorded (the right leg's within 5 ms). With Time_2 alone the file is refused.
F="$DATA/marpino-walking-young/20180518_1.csv"
[ -f "$F" ] || exit 77
set -e
M="$SRCDIR/examples/maps/marpino.json"
awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; i++) { n = $i; gsub(/ /, "", n); if (n ~ /^(Time|Acc_read_[xyz]|Gyro_read_[xyz])_2$/) c[i] = 1 } }
  NR > 2 && NR % 2 == 1 { for (i in c) $i = p[i] }
  { for (i in c) p[i] = $i; print }' "$F" > shank50.csv
"$GAITDYN" gyro --map "$M" "$F" -o as_recorded.csv --events as_recorded_events.csv -q > /dev/null 2>&1
"$GAITDYN" gyro --map "$M" shank50.csv -o strides.csv --events events.csv -q > summary.txt 2> notes.txt
sed 's/^.*note: //; s/; /\n/g' notes.txt
grep -E "strides:" summary.txt
awk -F, 'NR > 1 { n[$1]++ } END { printf "strides.csv: left %d, right %d\n", n["left"], n["right"] }' strides.csv
awk -F, 'NR > 1 { n[$1]++ } END { printf "as recorded: left %d, right %d\n", n["left"], n["right"] }' as_recorded.csv
# the same events in the same order; the left leg's the same times, the right leg's (its shank at
# 50 Hz) within 5 ms
paste -d, as_recorded_events.csv events.csv | awk -F, 'NR > 1 { n++; if ($2 != $5 || $3 != $6) o++; d = $1 - $4; d = d < 0 ? -d : d
  if ($2 == "left" && d > 0) l++; if ($2 == "right" && d > w) w = d }
  END { printf "events: %d, %d out of order, left moved %d, right within 5 ms: %s\n", n, o, l, w < 0.005 ? "yes" : "no" }'
# the first clock alone: refused, naming the line and the column, nothing written
sed 's/"column": \[.*\]/"column": "Time_2"/' "$M" > time2.json
grep -q '"column": "Time_2"' time2.json
"$GAITDYN" gyro --map time2.json shank50.csv -o s2.csv -q 2>&1 >/dev/null | sed 's/^.*gaitdyn gyro: //' || true
[ ! -e s2.csv ] && echo "nothing written"
