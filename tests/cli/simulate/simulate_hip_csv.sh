# SPDX-License-Identifier: GPL-3.0-or-later
# a hip torque file with a constant 5 N·m (in ms and N·m) gives the same
# trajectory as --hip-torque 5
set -e
printf 'time_ms,hip_torque_Nm\n0,5\n250,5\n500,5\n' > hip.csv
"$GAITDYN" simulate --preset paper --duration 0.5 --rate 100 --hip-torque-csv hip.csv -o a.csv
"$GAITDYN" simulate --preset paper --duration 0.5 --rate 100 --hip-torque 5 -o b.csv
grep -q '^# hip_torque: hip.csv' a.csv
diff <(grep -v '^#' a.csv) <(grep -v '^#' b.csv)
grep -v '^#' a.csv | awk -F, 'NR > 1 && $10 != 5 { exit 1 } END { print "rows", NR - 1 }'
