# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: missing_value
"$GAITDYN" simulate -o traj.csv --duration ; rc=$?
[ -e traj.csv ] && { echo "output left behind"; exit 99; }
exit $rc
