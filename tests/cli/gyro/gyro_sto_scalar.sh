# SPDX-License-Identifier: GPL-3.0-or-later
# A version 1 Storage .sto with the CSV's own scalar column names (time,
# {side}_{seg}_gyr_{axis}_dps) reads as the CSV: identical strides.
set -e
D=$(dirname "$0")
awk -v dur=12 -f "$D/../lib/gyro_gen.awk" > walk.csv
awk -v scalar=1 -f "$D/gyro_sto.awk" walk.csv > walk.sto
"$GAITDYN" gyro walk.csv -o s_csv.csv --height 1.75 > /dev/null
"$GAITDYN" gyro walk.sto -o s_sto.csv --height 1.75
cmp -s s_csv.csv s_sto.csv && echo "strides identical"
