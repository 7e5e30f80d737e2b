# SPDX-License-Identifier: GPL-3.0-or-later
# OpenSim IK file (inDegrees=yes), left leg: the swing 0.80-1.24 s has a
# knee torque that brakes the extending knee (negative, flexion +) before
# heel strike with a peak of 15-30 N·m; columns and model source recorded;
# --format sto adds OpenSim-signed moments (knee = −knee_torque_Nm)
[ -d "$DATA/opensim-gait2354-subject01" ] || exit 77
set -e
ik="$DATA/opensim-gait2354-subject01/OutputReference/subject01_walk1_ik.mot"
"$GAITDYN" inverse --mass 72.6 --height 1.80 "$ik" --side l -o l.csv
"$GAITDYN" inverse --mass 72.6 --height 1.80 "$ik" --side l -o l.sto
grep -q '^# model_source: winter2009' l.csv
grep -q '^# side: l' l.csv
head -3 l.sto | grep -q '^version=1'
grep -q 'knee_angle_l_moment' l.sto
grep -v '^#' l.csv | awk -F, '
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["time_s"] >= 0.80 && $c["time_s"] <= 1.24 { k = $c["knee_torque_Nm"]; if (k < lo) lo = k; if (k > hi) hi = k; n++ }
  END { printf "left swing: %d samples, knee torque %.3g..%.3g N·m\n", n, lo, hi
        if (n != 27 || hi < 15 || hi > 30 || lo > -1) exit 1 }'
awk 'f && NR > h + 1 { d = $11 + $12 + $14; if (d < 0) d = -d; if (d > w) w = d; n++ }
     /^endheader/ { f = 1; h = NR }
     END { printf "sto: %d rows, |knee_angle_moment + knee_torque| max %.3g\n", n, w; if (n != 73 || w > 1e-9) exit 1 }' l.sto
