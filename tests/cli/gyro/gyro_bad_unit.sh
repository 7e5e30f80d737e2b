# SPDX-License-Identifier: GPL-3.0-or-later
printf 'time_s,right_shank_gyr_x_rpm,right_shank_gyr_y_dps\n0,1,1\n0.01,2,2\n0.02,3,3\n' > in.csv
$GAITDYN gyro in.csv -o strides.csv
rc=$?
for f in strides.csv events.csv summary.json; do [ -e "$f" ] && { echo "output $f left behind"; exit 9; }; done
ls | grep -q "\.tmp\." && { echo "temporary file left behind"; exit 9; }
exit $rc
