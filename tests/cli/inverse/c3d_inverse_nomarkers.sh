# SPDX-License-Identifier: GPL-3.0-or-later
# a .trc without knee markers (OpenSim gait2354 walk1 has only thigh/shank clusters):
# a message naming the file and the names tried, exit 1, no output file
[ -d "$DATA/opensim-gait2354-subject01" ] || exit 77
$GAITDYN inverse --mass 70 --height 1.75 "$DATA/opensim-gait2354-subject01/subject01_walk1.trc" -o tau.csv
rc=$?
ls tau.csv* 2>/dev/null && exit 9
exit $rc
