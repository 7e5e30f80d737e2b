# SPDX-License-Identifier: GPL-3.0-or-later
# physics: a straight leg held still at 30° forward (θt = 30°, θs = −30°) with the
# paper preset: knee torque = −m2 g a2 sin 30° = −2.28584 N·m (eq. 1.6 with the
# eq. 3.6 constant 4.57168 N·m), hip torque T1 = Γ1 − Γ2 = (g1 + g2)/2
set -e
awk 'BEGIN { print "time_s,thigh_angle_deg,shank_angle_deg"; for (i = 0; i < 50; i++) printf "%.2f,30,-30\n", i / 100 }' > still.csv
"$GAITDYN" inverse --preset paper still.csv --cutoff 0 -o out.csv
grep -q '^# model_source: paper' out.csv
grep -v '^#' out.csv | awk -F, '
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { k = $c["knee_torque_Nm"] + 2.28584; if (k < 0) k = -k; if (k > wk) wk = k
    h = $c["hip_torque_Nm"] - 14.69642; if (h < 0) h = -h; if (h > wh) wh = h; n++ }
  END { printf "samples %d, knee error %.3g N·m, hip error %.3g N·m\n", n, wk, wh
        if (n != 50 || wk > 1e-4 || wh > 1e-3) exit 1 }'
