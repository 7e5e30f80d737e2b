# SPDX-License-Identifier: GPL-3.0-or-later
printf 'time_s,right_shank_gyr_x_dps\n0,1\n' > in.csv
$GAITDYN gyro in.csv --events events.csv
rc=$?
for f in strides.csv events.csv summary.json; do [ -e "$f" ] && { echo "output $f left behind"; exit 9; }; done
ls | grep -q "\.tmp\." && { echo "temporary file left behind"; exit 9; }
exit $rc
