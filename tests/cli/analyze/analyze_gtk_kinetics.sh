# SPDX-License-Identifier: GPL-3.0-or-later
# The GaitAnalysisToolKit treadmill trial as it is (markers with gaps, the
# FP2 force plate under the right foot): both strides clean, heel strikes at
# the force onsets 7.21 and 8.41 s, whole-cycle moments and powers per kg.
D="$DATA/gtk-leg2d-treadmill-subject7"
[ -d "$D" ] || { echo "no shared data"; exit 77; }
"$GAITDYN" analyze -q "$D/rawdata.txt" --mass 67.2 --height 1.75 -o res || exit 1
cut -d, -f1-3 res/strides.csv
grep -v '^#' res/cycle.csv | head -1 | tr ',' '\n' | grep -c '_mean_W_per_kg$' | sed 's/^/power curves: /'
