# SPDX-License-Identifier: GPL-3.0-or-later
$GAITDYN gyro nosuch.csv -o strides.csv
rc=$?
for f in strides.csv events.csv summary.json; do [ -e "$f" ] && { echo "output $f left behind"; exit 9; }; done
ls | grep -q "\.tmp\." && { echo "temporary file left behind"; exit 9; }
exit $rc
