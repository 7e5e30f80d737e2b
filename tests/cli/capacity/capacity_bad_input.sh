# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: a clear message naming the file (and line), exit 1, no output left behind
printf 'time_s,hip_flexion_rad,knee_flexion_rad\n0,0.1,0.2\n0.01,0.1,zero\n' > bad.csv
"$GAITDYN" capacity bad.csv -o out.csv && exit 3
[ -e out.csv ] && { echo "output left behind"; exit 3; }
printf 'time_s,hip_flexion_rad,foo\n0,0.1,0.2\n0.01,0.1,0.2\n0.02,0.1,0.2\n' > nocol.csv
"$GAITDYN" capacity nocol.csv -o out.csv && exit 3
[ -e out.csv ] && { echo "output left behind"; exit 3; }
printf 'time_s,hip_flexion_rad,knee_flexion_rad,hip_torque_Nm\n0,0.1,0.2,1\n0.01,0.1,0.2,1\n0.02,0.1,0.2,1\n' > onetorque.csv
"$GAITDYN" capacity onetorque.csv -o out.csv && exit 3
[ -e out.csv ] && { echo "output left behind"; exit 3; }
"$GAITDYN" capacity missing.csv -o out.csv
