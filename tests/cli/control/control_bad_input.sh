# SPDX-License-Identifier: GPL-3.0-or-later
# bad sensor file: no thigh column for the paper controller; exit 1, file and column named, no output
printf '{"type": "paper"}\n' > paper.json
printf 'time_s,knee_flexion_deg\n0,10\n0.01,11\n' > s.csv
"$GAITDYN" control --controller paper.json s.csv -o cmd.csv; rc=$?
ls -a | grep -q '^cmd\.csv' && { echo "output left behind"; exit 99; }
[ $rc = 1 ] || exit 98
# a non-number in the data
printf 'time_s,thigh_angle_deg,knee_flexion_deg\n0,1,10\n0.01,x,11\n' > n.csv
"$GAITDYN" control --controller paper.json n.csv -o cmd.csv; rc=$?
ls -a | grep -q '^cmd\.csv' && { echo "output left behind"; exit 99; }
[ $rc = 1 ] || exit 97
# no controller: usage error
"$GAITDYN" control s.csv -o cmd.csv; exit $?
