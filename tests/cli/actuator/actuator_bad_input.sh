# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: messages name the file and key (or line:column), exit 1, no output left behind
printf '{"continuous_torque_Nm": 0.3, "peak_torque_Nm": 1.2, "no_load_speed_rpm": 6000, "efficiency": 0.8}\n' > nokey.json
"$GAITDYN" actuator synth:1.2 --motor nokey.json -o out.json && exit 3
[ -e out.json ] && { echo "output left behind"; exit 3; }
printf '{"continuous_torque_Nm": 0.3,\n "peak_torque_Nm": 1.2,,\n}\n' > syntax.json
"$GAITDYN" actuator synth:1.2 --motor syntax.json -o out.json && exit 3
printf 'time_s,hip_flexion_rad\n0,1\n1,2\n2,3\n' > nocol.csv
"$GAITDYN" actuator nocol.csv -o out.json && exit 3
[ -e out.json ] && { echo "output left behind"; exit 3; }
# a stride window without heel strikes in the data
printf 'time_s,hip_flexion_rad,knee_flexion_rad,hip_torque_Nm,knee_torque_Nm\n0,0,0.1,1,1\n0.1,0,0.2,1,2\n0.2,0,0.3,1,3\n' > short.csv
"$GAITDYN" actuator short.csv --hs 5,6 -o out.json && exit 3
[ -e out.json ] && { echo "output left behind"; exit 3; }
"$GAITDYN" actuator synth:1.2 --motor missing.json -o out.json
