# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: unknown angle unit
awk -v mode=thigh -f "$(dirname "$0")/inverse_gen.awk" | sed '1s/thigh_angle_deg/thigh_angle_grad/' > u.csv
"$GAITDYN" inverse u.csv -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
