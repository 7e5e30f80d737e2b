# SPDX-License-Identifier: GPL-3.0-or-later
# CSV -> CSV of a large file streams row by row: 200000 rows at 1 kHz with --si,
# every row written, degrees converted; a repeated time deep in the file is
# named by its line and leaves no output
awk 'BEGIN { print "# rate_Hz: 1000"; print "time_s,knee_deg,gyro_dps"; for (i = 0; i < 200000; i++) printf "%.3f,%d,%d\n", i / 1000, i % 90, 180 }' > big.csv
"$GAITDYN" convert big.csv -o out.csv --si || exit 1
head -n 2 out.csv
[ "$(wc -l < out.csv)" = 200002 ] || { echo "expected 200002 lines"; exit 1; }
tail -n 1 out.csv
awk 'NR == 150003 { $0 = "149.999,1,1" } { print }' big.csv > bad.csv
"$GAITDYN" convert bad.csv -o bad_out.csv && exit 1
[ -e bad_out.csv ] && { echo "output left behind"; exit 1; }
ls -a | grep -q '\.tmp\.' && { echo "temporary file left"; exit 1; }
exit 0
