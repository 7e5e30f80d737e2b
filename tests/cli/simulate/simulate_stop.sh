# SPDX-License-Identifier: GPL-3.0-or-later
# --stop-at-extension ends a passive swing at the sample where the knee,
# extending, reaches full extension: last knee <= 0, the one before > 0
set -e
"$GAITDYN" simulate --preset paper --thigh-deg 30 --shank-deg -10 --duration 2 --stop-at-extension -o traj.csv
grep '^# stop: knee extended at t = ' traj.csv
grep -v '^#' traj.csv | awk -F, 'NR > 1 { prev = k; k = $4; n++ }
  END { printf "rows %d, last knee %.3g rad, before %.3g rad\n", n, k, prev
        if (!(k <= 0 && prev > 0 && n < 2001)) exit 1 }'
