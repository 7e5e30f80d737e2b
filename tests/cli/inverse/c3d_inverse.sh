# SPDX-License-Identifier: GPL-3.0-or-later
# C3D markers straight into the two-link inverse dynamics (--no-grf: the
# file's force plates left out): Plug-in Gait joint centres of gait-pig.c3d
# -> thigh/shank angles -> hip and knee torque (fixed hip)
[ -d "$DATA/c3d-org-samples" ] || exit 77
$GAITDYN inverse --no-grf --mass 70 --height 1.75 "$DATA/c3d-org-samples/sample_03/gait-pig.c3d" -o tau.csv || exit 1
grep '^# input:' tau.csv
grep -v '^#' tau.csv | head -1 | cut -d, -f1-5
# knee flexion stays in a walking range (deg) and the rows are the 114 frames with all joint centres
grep -v '^#' tau.csv | awk -F, 'NR>1 { n++; if ($5 < lo || n == 1) lo = $5; if ($5 > hi || n == 1) hi = $5 }
  END { printf "rows %d knee %.0f..%.0f deg\n", n, lo, hi; exit !(n == 114 && lo > -15 && hi < 75 && hi > 45) }'
