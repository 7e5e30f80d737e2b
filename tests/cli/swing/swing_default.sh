# SPDX-License-Identifier: GPL-3.0-or-later
# default swing: the paper controller from toe-off to heel strike, figures and trajectory
"$GAITDYN" swing --preset winter75 -o swing.csv || exit 1
head -3 swing.csv | grep -q '^time_s,thigh_angle_deg,knee_flexion_deg' || { echo "bad header"; exit 1; }
rows=$(grep -vc '^#' swing.csv)
[ "$rows" -gt 300 ] || { echo "only $rows rows"; exit 1; }
