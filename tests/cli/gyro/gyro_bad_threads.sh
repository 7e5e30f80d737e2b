# SPDX-License-Identifier: GPL-3.0-or-later
# --threads takes a whole number from 1 to 64: a usage error, nothing written
G=$(dirname "$0")/../lib/gyro_gen.awk
awk -v dur=15 -f "$G" > walk.csv
for v in 0 2.5 x 65; do $GAITDYN gyro walk.csv -o strides.csv --threads $v; echo "exit $?"; done
[ -e strides.csv ] && { echo "output left behind"; exit 9; }
exit 0
