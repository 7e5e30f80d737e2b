# SPDX-License-Identifier: GPL-3.0-or-later
# An IMU that was not recording: Marpino trial 20180518_1 with the left thigh's (IMU 4) gyroscope
# and accelerometer columns all 0, as a sensor that never sent writes them. Read through the shipped
# map, the thigh is left out with a note; the left leg keeps its shank and foot (events from the
# shank, toe-offs from the foot), the right leg is as recorded: the same strides per leg, and the
# right leg's events the same. A walk whose every shank and foot is dead is refused.
F="$DATA/marpino-walking-young/20180518_1.csv"
[ -f "$F" ] || exit 77
set -e
M="$SRCDIR/examples/maps/marpino.json"
dead() { # COLUMN-SUFFIX-REGEX OUT
  awk -F, -v OFS=, -v re="^(Acc_read_[xyz]|Gyro_read_[xyz])_($1)\$" \
    'NR == 1 { for (i = 1; i <= NF; i++) { n = $i; gsub(/ /, "", n); if (n ~ re) c[i] = 1 } }
     NR > 1 { for (i in c) $i = 0 } { print }' "$F" > "$2"
}
dead 4 nothigh.csv
"$GAITDYN" gyro --map "$M" "$F" -o as_recorded.csv --events as_recorded_events.csv -q > /dev/null 2>&1
"$GAITDYN" gyro --map "$M" nothigh.csv -o strides.csv --events events.csv -q > summary.txt 2> notes.txt
sed 's/^.*note: //; s/; /\n/g' notes.txt
grep -E "events from|strides:" summary.txt
awk -F, 'NR > 1 { n[$1]++ } END { printf "strides.csv: left %d, right %d\n", n["left"], n["right"] }' strides.csv
awk -F, 'NR > 1 { n[$1]++ } END { printf "as recorded: left %d, right %d\n", n["left"], n["right"] }' as_recorded.csv
grep ',right,' as_recorded_events.csv > r0.csv
grep ',right,' events.csv > r1.csv
cmp -s r0.csv r1.csv && echo "right leg's events: the same"
# no shank or foot with data: refused, nothing written
dead '1|2|5|6' noevents.csv
"$GAITDYN" gyro --map "$M" noevents.csv -o s2.csv -q 2>&1 >/dev/null | sed 's/^.*gaitdyn gyro: //' || true
[ ! -e s2.csv ] && echo "nothing written"
