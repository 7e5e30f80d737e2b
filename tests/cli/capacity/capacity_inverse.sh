# SPDX-License-Identifier: GPL-3.0-or-later
# the pipeline the issue describes: `gaitdyn inverse` output straight into
# `capacity` and `actuator` (OpenSim subject01 left leg, Winter segments for
# 72.6 kg, 1.80 m; the left swing 0.788-1.247 s from the force plates)
[ -d "$DATA/opensim-gait2354-subject01" ] || exit 77
IK=$DATA/opensim-gait2354-subject01/OutputReference/subject01_walk1_ik.mot
"$GAITDYN" inverse --mass 72.6 --height 1.80 "$IK" --side l -o torques.csv >/dev/null || exit 1
"$GAITDYN" capacity --mass 72.6 --height 1.80 torques.csv --hs 1.247 --to 0.788 -o cap.csv || exit 1
"$GAITDYN" actuator --mass 72.6 --height 1.80 torques.csv --hs 1.247 --to 0.788 --window swing -o demand.json || exit 1
grep -q '"window":	"swing"' demand.json || { echo "swing window missing"; exit 1; }
