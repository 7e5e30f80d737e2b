# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: hip torque file (empty)
printf '' > hip.csv
"$GAITDYN" simulate --hip-torque-csv hip.csv -o traj.csv; rc=$?
[ -e traj.csv ] && { echo "output left behind"; exit 99; }
exit $rc
