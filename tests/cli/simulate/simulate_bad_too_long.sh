# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: too_long
"$GAITDYN" simulate --duration 3600 --rate 100000 -o traj.csv ; rc=$?
[ -e traj.csv ] && { echo "output left behind"; exit 99; }
exit $rc
