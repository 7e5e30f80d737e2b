# SPDX-License-Identifier: GPL-3.0-or-later
# real foot IMUs (gaitmap subject 5047, 2 x 20 m with a turn, 204.8 Hz) in the
# sensors' own axes: 3-axis gyroscopes and accelerometers of both feet as
# {left,right}_foot_* columns. The axes and signs are found blind; the events
# come from the feet (foot rules) and are scored against the data set's
# motion-capture contacts (stride_events_sample.csv, IMU sample indices).
D="$DATA/gaitmap-foot-imu-mocap-5047"
[ -f "$D/imu_sample_not_rotated.csv" ] || exit 77
set -e
awk -F, 'NR == 1 { print "time_s,left_foot_acc_x_m_s2,left_foot_acc_y_m_s2,left_foot_acc_z_m_s2," \
                     "left_foot_gyr_x_dps,left_foot_gyr_y_dps,left_foot_gyr_z_dps," \
                     "right_foot_acc_x_m_s2,right_foot_acc_y_m_s2,right_foot_acc_z_m_s2," \
                     "right_foot_gyr_x_dps,right_foot_gyr_y_dps,right_foot_gyr_z_dps" }
         NR > 2 { printf "%.6f", $1 / 204.8; for (c = 2; c <= 13; c++) printf ",%s", $c; printf "\n" }' \
  "$D/imu_sample_not_rotated.csv" > feet.csv
"$GAITDYN" gyro feet.csv -o strides.csv --events events.csv --json summary.json > summary.txt
grep -E "foot|strides:" summary.txt | sed 's/axis (.*) by/axis by/; s/bias (.*) deg/bias deg/'
# stride length from the foot IMUs (zero-velocity updates): the mean of each foot near the
# mocap heel's ~1.39 m
awk '$1 == "stride_length_m" && ($2 == "left" || $2 == "right") {
       printf "%s stride length %s\n", $2, ($3 > 1.30 && $3 < 1.45) ? "plausible" : "OUT OF RANGE " $3 }' summary.txt
grep -c ',HS$' events.csv | sed 's/^/HS events /'
# each mocap contact: the nearest detected event of its kind and side within 0.15 s
awk -F, 'FNR == 1 { next }
         FILENAME ~ /events.csv$/ { t[$2, $3, ++n[$2, $3]] = $1; next }
         { for (k = 0; k < 2; k++) {
             ty = k ? "TO" : "HS"; tt = (k ? $6 : $5) / 204.8; best = 1
             for (i = 1; i <= n[$2, ty]; i++) { d = t[$2, ty, i] - tt; if (d < 0) d = -d; if (d < best) best = d }
             truth[ty]++; if (best < 0.15) { found[ty]++; sum[ty] += best } } }
         END { for (k = 0; k < 2; k++) { ty = k ? "TO" : "HS"
                 printf "%s: %d of %d found, mean |error| %s 10 ms\n", ty, found[ty], truth[ty],
                        sum[ty] / found[ty] < 0.010 ? "within" : "NOT within" } }' \
  events.csv "$D/stride_events_sample.csv"
grep -o '"sensor":[[:space:]]*"foot"' summary.json | head -1
grep -o '"sign_method":[[:space:]]*"skew-foot"' summary.json | head -1
