# SPDX-License-Identifier: GPL-3.0-or-later
# a vendor's own file read as it is through a sensor map (examples/maps/marpino.json):
# Marpino Walking-dataset trial 20180518_1, integer counts (deg/s x 100, g x 10000),
# time of day in ms, header names with leading blanks, a left-foot IMU at 50 Hz whose
# samples are written twice, the right foot's last row repeated. One straight 5 m walk:
# the events from the shanks (a leg with a shank and a foot), 3 strides on the left and
# 4 on the right; with --events-from foot from the feet (foot rules), 4 and 4. Without the
# thighs, the stride length comes from the foot IMUs.
F="$DATA/marpino-walking-young/20180518_1.csv"
[ -f "$F" ] || exit 77
set -e
"$GAITDYN" gyro --map "$SRCDIR/examples/maps/marpino.json" "$F" -o strides.csv -q > summary.txt 2> notes.txt
sed 's/^.*note: //; s/; /\n/g' notes.txt
grep -E "events from|strides:" summary.txt
awk -F, 'NR > 1 { n[$1]++ } END { printf "strides.csv: left %d, right %d\n", n["left"], n["right"] }' strides.csv
# the stride from each foot's last contact into standing is terminal, and only it
awk -F, 'NR > 1 { t += $20; last[$1] = $20 } END { printf "terminal: %d, the last of left %d, of right %d\n", t, last["left"], last["right"] }' strides.csv
"$GAITDYN" gyro --events-from foot --map "$SRCDIR/examples/maps/marpino.json" "$F" -o feet.csv -q 2> /dev/null |
  grep -E "events from|strides:"
awk -F, 'NR > 1 { n[$1]++ } END { printf "feet.csv: left %d, right %d\n", n["left"], n["right"] }' feet.csv
# a map naming a column the file does not have is refused
sed 's/Gyro_read_z_5/Gyro_read_w_5/' "$SRCDIR/examples/maps/marpino.json" > bad.json
"$GAITDYN" gyro --map bad.json "$F" -o s2.csv -q 2>&1 >/dev/null | sed 's/^.*marpino-walking-young\///' || true
[ ! -e s2.csv ] && echo "nothing written"
# the map without its thighs: shank and foot per leg, events from the shanks, stride length from
# the foot IMUs (zero-velocity updates over the shank's strides)
awk '/"(left|right)_thigh": \{/ { skip = 1 } skip { if ($0 ~ /^    \}/) skip = 0; next } { print }' \
  "$SRCDIR/examples/maps/marpino.json" > nothigh.json
"$GAITDYN" gyro --map nothigh.json "$F" -o sf.csv -q 2> /dev/null | grep -E "events from|zero-velocity"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "stride_length_m") c = i }
  NR > 1 && $c > 0.5 && $c < 2.0 { ok++ } END { printf "sf.csv: %d strides of 0.5-2 m\n", ok }' sf.csv
