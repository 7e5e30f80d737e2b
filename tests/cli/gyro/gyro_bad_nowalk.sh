# SPDX-License-Identifier: GPL-3.0-or-later
G=$(dirname "$0")/../lib/gyro_gen.awk
awk -v dur=10 -v stand=20 -f "$G" > in.csv
$GAITDYN gyro in.csv -o strides.csv --events events.csv
rc=$?
for f in strides.csv events.csv summary.json; do [ -e "$f" ] && { echo "output $f left behind"; exit 9; }; done
ls | grep -q "\.tmp\." && { echo "temporary file left behind"; exit 9; }
exit $rc
