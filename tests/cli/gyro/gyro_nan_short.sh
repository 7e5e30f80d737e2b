# SPDX-License-Identifier: GPL-3.0-or-later
# a short NaN run (5 samples) and an empty field are interpolated
set -e
G=$(dirname "$0")/../lib/gyro_gen.awk
awk -v dur=12 -f "$G" | awk -F, -v OFS=, 'NR>=300 && NR<305{$6="nan"} NR==500{$7=""}1' > in.csv
$GAITDYN gyro in.csv -o strides.csv
echo "rows $(($(wc -l < strides.csv) - 1))"
