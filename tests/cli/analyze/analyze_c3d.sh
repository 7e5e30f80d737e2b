# SPDX-License-Identifier: GPL-3.0-or-later
# From a C3D file to torques, strides and a report in one command: Plug-in
# Gait markers of gait-pig.c3d, its two force plates for the stance they
# measured (left foot on plate 1, right foot on plate 2: the contact onsets
# replace the EVENT group's 0.5700 s and 1.0362 s, the ends its foot offs) and
# the EVENT group for the strides off the plates; one clean stride per foot
# gets the whole-cycle three-segment moments (kinetics.csv).
[ -d "$DATA/c3d-org-samples" ] || { echo "no shared data"; exit 77; }
"$GAITDYN" analyze -q "$DATA/c3d-org-samples/sample_03/gait-pig.c3d" -o res || exit 1
cat res/strides.csv | cut -d, -f1-5
[ -s res/report.html ] && echo "report written"
grep -v '^#' res/kinetics.csv | head -1 | tr ',' '\n' | grep -c '_moment_Nm_per_kg$' | sed 's/^/moment columns: /'
grep -c '"clean":	true' res/summary.json | sed 's/^/clean strides: /'
grep -o 'Force plates and clean strides' res/report.html | head -1
