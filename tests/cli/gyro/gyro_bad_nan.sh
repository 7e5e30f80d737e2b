# SPDX-License-Identifier: GPL-3.0-or-later
G=$(dirname "$0")/../lib/gyro_gen.awk
awk -v dur=10 -f "$G" | awk -F, -v OFS=, 'NR>=300 && NR<350{$6="nan"}1' > in.csv
$GAITDYN gyro in.csv -o strides.csv --json summary.json
rc=$?
for f in strides.csv events.csv summary.json; do [ -e "$f" ] && { echo "output $f left behind"; exit 9; }; done
ls | grep -q "\.tmp\." && { echo "temporary file left behind"; exit 9; }
exit $rc
