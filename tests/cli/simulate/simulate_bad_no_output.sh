# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: no_output
"$GAITDYN" simulate --duration 1 ; rc=$?
[ -e traj.csv ] && { echo "output left behind"; exit 99; }
exit $rc
