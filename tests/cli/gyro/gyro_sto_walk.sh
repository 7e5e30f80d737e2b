# SPDX-License-Identifier: GPL-3.0-or-later
# OpenSense IMU angular velocities (.sto, DataType=Vec3, rad/s, a pelvis IMU
# that is ignored with a note) hold the same numbers as the deg/s CSV: gyro and
# analyze give identical strides, events and summaries.
set -e
D=$(dirname "$0")
awk -v dur=20 -v stand=3 -f "$D/../lib/gyro_gen.awk" > walk.csv
awk -v pelvis=1 -f "$D/gyro_sto.awk" walk.csv > walk_angular_velocity.sto
head -6 walk_angular_velocity.sto | cut -f1-3 | sed 's/^/header: /'
"$GAITDYN" gyro walk.csv -o s_csv.csv --events e_csv.csv --json j_csv.json --height 1.75 > out_csv.txt
"$GAITDYN" gyro walk_angular_velocity.sto -o s_sto.csv --events e_sto.csv --json j_sto.json --height 1.75 > out_sto.txt
cmp -s s_csv.csv s_sto.csv && echo "strides identical"
cmp -s e_csv.csv e_sto.csv && echo "events identical"
cmp -s out_csv.txt out_sto.txt && echo "summary table identical"
echo "rows $(($(wc -l < s_sto.csv) - 1))"
grep -o '"input_note":.*pelvis_imu"' j_sto.json
"$GAITDYN" analyze -q walk.csv -o a_csv --no-report > /dev/null
"$GAITDYN" analyze -q walk_angular_velocity.sto -o a_sto --no-report
cmp -s a_csv/strides.csv a_sto/strides.csv && cmp -s a_csv/events.csv a_sto/events.csv && echo "analyze identical"
grep -q '"input_type":[[:space:]]*"gyroscopes"' a_sto/summary.json && echo "analyze input type gyroscopes"
