# SPDX-License-Identifier: GPL-3.0-or-later
# gaitmap's two-header-row IMU CSV: names joined, time made from the 204.8 Hz rate
[ -d "$DATA/gaitmap-foot-imu-mocap-5047" ] || exit 77
"$GAITDYN" convert "$DATA/gaitmap-foot-imu-mocap-5047/imu_sample.csv" --header-rows 2 --rate 204.8 -o imu.mot || exit 1
sed -n 7p imu.mot | cut -f1-4
awk '/^endheader/ { b = NR } b && NR == b + 3 { print $1 }' imu.mot
