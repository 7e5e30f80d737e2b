# SPDX-License-Identifier: GPL-3.0-or-later
# `gaitdyn` with no arguments at all is the main job on the built-in trial.
"$GAITDYN" >out.txt 2>err.txt || { cat err.txt; exit 1; }
cat out.txt
[ -s gaitdyn-results/report.html ] || exit 1
