# SPDX-License-Identifier: GPL-3.0-or-later
# which markers the sagittal angles use, and the detected walking direction:
# Plug-in Gait joint centres (walking +x and -x), Helen Hayes/Motion Analysis
# names, GTK 2-D treadmill CSV; a file without knee markers names what it tried
[ -d "$DATA/c3d-org-samples" ] || exit 77
c="$DATA/c3d-org-samples"
$GAITDYN info --markers "$c/sample_03/gait-pig.c3d" || exit 1
$GAITDYN info --markers --side l "$c/sample_03/gait-pig-nz.c3d" || exit 1
$GAITDYN info --markers "$c/sample_00/Motion_Analysis_Corporation_Walk1.c3d" || exit 1
$GAITDYN info --markers "$DATA/gtk-leg2d-treadmill-subject7/rawdata.txt" || exit 1
$GAITDYN info --markers "$DATA/opensim-gait2354-subject01/subject01_walk1.trc" && exit 1
exit 0
