# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: valve
"$GAITDYN" simulate --valve 1.5 -o traj.csv ; rc=$?
[ -e traj.csv ] && { echo "output left behind"; exit 99; }
exit $rc
