# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: damper
"$GAITDYN" simulate --damper magnetic -o traj.csv ; rc=$?
[ -e traj.csv ] && { echo "output left behind"; exit 99; }
exit $rc
