# SPDX-License-Identifier: GPL-3.0-or-later
# hostile input for gaitdyn gyro: 4 kB of binary garbage (tests/cli/lib/hostile.inc):
# a message naming the file (and line/column), exit 1, no output left behind
. "$(dirname "$0")/../lib/hostile.inc"
awk -v dur=12 -f "$(dirname "$0")/../lib/gyro_gen.awk" > valid.csv
h_table binary right_shank_gyr_y_dps valid.csv in.csv
"$GAITDYN" gyro in.csv -o out.csv --json out.json
rc=$?
h_none out.csv out.json events.csv
exit $rc
