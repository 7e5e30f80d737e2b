# SPDX-License-Identifier: GPL-3.0-or-later
# The main job on a real OpenSim IK file (subject01, both legs, 60 Hz).
[ -d "$DATA/opensim-gait2354-subject01" ] || { echo "no shared data"; exit 77; }
"$GAITDYN" analyze -q "$DATA/opensim-gait2354-subject01/OutputReference/subject01_walk1_ik.mot" \
  --mass 72.6 --height 1.80 -o res || exit 1
grep -c left_knee_torque_Nm res/timeseries.csv
grep '"input"' res/summary.json
