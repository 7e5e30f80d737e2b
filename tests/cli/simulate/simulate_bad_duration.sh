# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: duration
"$GAITDYN" simulate --duration abc -o traj.csv ; rc=$?
[ -e traj.csv ] && { echo "output left behind"; exit 99; }
exit $rc
