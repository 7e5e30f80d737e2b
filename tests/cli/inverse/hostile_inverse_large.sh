# SPDX-License-Identifier: GPL-3.0-or-later
# hostile input for gaitdyn inverse: a large table (GD_HOSTILE_BIG_MB / 8, default
# 4 MB, ~140000 rows at 100 Hz) read whole, with NaN on its last row: the message
# names that line and column, exit 1, no output left behind
mb=${GD_HOSTILE_BIG_MB:-32}
awk -v mb="$mb" 'BEGIN { print "time_s,thigh_angle_deg,shank_angle_deg"
  n = int(mb / 8 * 1048576 / 30)
  for (i = 0; i < n; i++) printf "%.2f,%.6f,%.6f\n", i / 100, 20 * sin(i * 0.05712), 30 + 30 * sin(i * 0.05712 - 1)
  printf "%.2f,1,nan\n", n / 100
  print n + 2 > "lastline" }' > in.csv
"$GAITDYN" inverse in.csv -o out.csv 2>err.txt
rc=$?
cat err.txt >&2
grep -q "^gaitdyn inverse: in.csv:$(cat lastline):3 'shank_angle_deg': expected a finite number, got 'nan'" err.txt || { echo "message does not name the last line"; exit 98; }
. "$(dirname "$0")/../lib/hostile.inc"
h_none out.csv
exit $rc
