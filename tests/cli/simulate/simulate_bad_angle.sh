# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: angle
"$GAITDYN" simulate --thigh-deg nan -o traj.csv ; rc=$?
[ -e traj.csv ] && { echo "output left behind"; exit 99; }
exit $rc
