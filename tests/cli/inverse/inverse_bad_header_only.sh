# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: header without rows
printf 'time_s,thigh_angle_deg,shank_angle_deg\n' > h.csv
"$GAITDYN" inverse h.csv -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
