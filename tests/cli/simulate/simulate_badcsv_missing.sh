# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: hip torque file missing
"$GAITDYN" simulate --hip-torque-csv nosuch.csv -o traj.csv; rc=$?
[ -e traj.csv ] && exit 99
exit $rc
