# SPDX-License-Identifier: GPL-3.0-or-later
# Bad .sto gyroscope recordings in the main job: the reader's message (file,
# line, column), exit 1, no results directory left behind; an OpenSim IK .sto
# is still read as kinematics (its labels name no IMU).
. "$(dirname "$0")/gyro_sto.inc"
awk -v dur=10 -f "$D/../lib/gyro_gen.awk" | awk -v dtype=Quaternion -f "$D/gyro_sto.awk" > quat.sto
"$GAITDYN" analyze -q quat.sto -o r1; c="$c $?"
s_cell triple.sto 300 5 "0.1,0.2"
"$GAITDYN" analyze -q triple.sto -o r2; c="$c $?"
s_valid valid.sto
sed "6s/tibia_r_imu/pelvis_imu/; 6s/tibia_l_imu/torso_imu/" valid.sto > noshank.sto
"$GAITDYN" analyze -q noshank.sto -o r3; c="$c $?"
printf 'ik\nversion=1\ninDegrees=yes\nendheader\ntime\thip_flexion_r\tknee_angle_r\n0\t10\t5\n0.01\t11\t6\n' > ik.sto
"$GAITDYN" analyze -q ik.sto -o r4 --no-report > /dev/null 2> ik.err
echo "exit codes$c"
ls -d r1 r2 r3 2>/dev/null | wc -l
grep -qi "imu\|gyroscope\|shank" ik.err || echo "ik.sto read as kinematics"
