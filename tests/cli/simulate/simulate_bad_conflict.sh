# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: conflict
"$GAITDYN" simulate --hip-torque 3 --hip-torque-csv x.csv -o traj.csv ; rc=$?
[ -e traj.csv ] && { echo "output left behind"; exit 99; }
exit $rc
