# SPDX-License-Identifier: GPL-3.0-or-later
# hostile input for gaitdyn convert: an enormous CSV (GD_HOSTILE_BIG_MB, default
# 32 MB, generated here; 200 MB measured at 29 s of CPU) streamed row by row, with a bad value on its very last
# row: the message names that line and column, exit 1, and the partly written
# output is removed
mb=${GD_HOSTILE_BIG_MB:-32}
awk -v mb="$mb" 'BEGIN { print "time_s,thigh_angle_deg,shank_angle_deg"
  n = int(mb * 1048576 / 30)
  for (i = 0; i < n; i++) printf "%.2f,%.6f,%.6f\n", i / 100, 20 * sin(i * 0.05712), 30 + 30 * sin(i * 0.05712 - 1)
  printf "%.2f,1,zz\n", n / 100
  print n + 2 > "lastline" }' > big.csv
"$GAITDYN" convert big.csv -o out.csv 2>err.txt
rc=$?
cat err.txt >&2
grep -q "^gaitdyn convert: big.csv:$(cat lastline):3 'shank_angle_deg': expected a number, got 'zz'" err.txt || { echo "message does not name the last line"; exit 98; }
. "$(dirname "$0")/../lib/hostile.inc"
h_none out.csv
exit $rc
