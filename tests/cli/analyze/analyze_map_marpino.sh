# SPDX-License-Identifier: GPL-3.0-or-later
# gaitdyn analyze --map examples/maps/marpino.json on two Marpino walks as the
# vendor wrote them (integer counts, ms of the day, a 50 Hz left foot written
# twice per sample): one directory each, the reader's notes in summary.json,
# events from both shanks (not the feet), the same strides as gaitdyn gyro --map, and
# with --events-from foot from the feet as gaitdyn gyro --events-from foot; stride length
# from thigh + shank with the model's segment lengths.
A="$DATA/marpino-walking-young/20180518_1.csv"
B="$DATA/marpino-walking-young/20180621_2.csv"
[ -f "$A" ] && [ -f "$B" ] || exit 77
set -e
M="$SRCDIR/examples/maps/marpino.json"
"$GAITDYN" analyze -q --map "$M" "$A" "$B" -o res --no-report > /dev/null
ls res | tr '\n' ' '; echo
grep -o '"input_note":[[:space:]]*"[^"]*"' res/20180518_1/summary.json | sed 's/^.*:[[:space:]]*"//; s/"$//; s/; /\n/g'
for t in 20180518_1 20180621_2; do
  "$GAITDYN" gyro -q --map "$M" "$DATA/marpino-walking-young/$t.csv" -o $t.csv > /dev/null 2>&1
  cmp -s <(cut -d, -f1-9 res/$t/strides.csv) <(cut -d, -f1-9 $t.csv) && echo "$t: strides as gaitdyn gyro --map"
  awk -F, -v t=$t 'NR > 1 { n[$1]++; if ($10 != "nan" && $10 > 0.5 && $10 < 2.0) ok++ }
    END { printf "%s: left %d, right %d strides, %d with a stride length of 0.5-2 m\n", t, n["left"], n["right"], ok }' \
    res/$t/strides.csv
done
"$GAITDYN" analyze -q --events-from foot --map "$M" "$A" -o feet --no-report > /dev/null
"$GAITDYN" gyro -q --events-from foot --map "$M" "$A" -o feet.csv > /dev/null 2>&1
cmp -s <(cut -d, -f1-9 feet/strides.csv) <(cut -d, -f1-9 feet.csv) && echo "--events-from foot: strides as gaitdyn gyro"
awk -F, 'NR > 1 { n[$1]++ } END { printf "feet: left %d, right %d strides\n", n["left"], n["right"] }' feet.csv
# the report names the sensor each leg's events come from
"$GAITDYN" report res/20180518_1 -o shank.html > /dev/null 2>&1
"$GAITDYN" report feet -o feet.html > /dev/null 2>&1
for h in shank feet; do
  grep -o '[a-z]* leg, the gyroscope its events come from</th><td>[a-z]*' $h.html | sed "s/^/$h.html: /; s/<\/th><td>/: /"
done
