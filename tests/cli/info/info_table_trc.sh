# SPDX-License-Identifier: GPL-3.0-or-later
# tables through io's readers: .trc markers and an OpenSim .mot
[ -d "$DATA/opensim-gait2354-subject01" ] || exit 77
$GAITDYN info "$DATA/opensim-gait2354-subject01/subject01_walk1.trc" || exit 1
$GAITDYN info "$DATA/opensim-gait2354-subject01/OutputReference/subject01_walk1_ik.mot"
