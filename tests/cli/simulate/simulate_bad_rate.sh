# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: rate
"$GAITDYN" simulate --rate -5 -o traj.csv ; rc=$?
[ -e traj.csv ] && { echo "output left behind"; exit 99; }
exit $rc
