# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: OpenSim file without the side requested
ik="$DATA/opensim-gait2354-subject01/OutputReference/subject01_walk1_ik.mot"; [ -f "$ik" ] || exit 77; cp "$ik" ik.mot; sed -i 's/hip_flexion_l/hip_flex_l/' ik.mot
"$GAITDYN" inverse ik.mot --side l -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
