# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: method
"$GAITDYN" simulate --method euler -o traj.csv ; rc=$?
[ -e traj.csv ] && { echo "output left behind"; exit 99; }
exit $rc
