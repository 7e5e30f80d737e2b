# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: hip torque file (ragged)
printf 'time_s,hip_torque_Nm\n0,1\n0.1\n' > hip.csv
"$GAITDYN" simulate --hip-torque-csv hip.csv -o traj.csv; rc=$?
[ -e traj.csv ] && { echo "output left behind"; exit 99; }
exit $rc
