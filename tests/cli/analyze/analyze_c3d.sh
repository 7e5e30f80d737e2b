# SPDX-License-Identifier: GPL-3.0-or-later
# From a C3D file to torques, strides and a report in one command: Plug-in
# Gait markers of gait-pig.c3d, its EVENT group for the strides.
[ -d "$DATA/c3d-org-samples" ] || { echo "no shared data"; exit 77; }
"$GAITDYN" analyze -q "$DATA/c3d-org-samples/sample_03/gait-pig.c3d" -o res || exit 1
cat res/strides.csv | cut -d, -f1-5
[ -s res/report.html ] && echo "report written"
