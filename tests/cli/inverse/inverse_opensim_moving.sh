# SPDX-License-Identifier: GPL-3.0-or-later
# OpenSim IK file with --moving-hip: the hip centre from pelvis_tx/ty/tilt and
# subject01's hip_l offset in the pelvis (from its .osim); the left-swing knee
# torque keeps its shape (peak 15-30 N·m) and the hip acceleration is recorded
[ -d "$DATA/opensim-gait2354-subject01" ] || exit 77
set -e
ik="$DATA/opensim-gait2354-subject01/OutputReference/subject01_walk1_ik.mot"
"$GAITDYN" inverse --mass 72.6 --height 1.80 "$ik" --side l --moving-hip --hip-offset -0.0724376 -0.0677245 -o l.csv
grep -q '^# hip_motion: moving, from pelvis_tx, pelvis_ty, pelvis_tilt with hip offset (-0.0724376, -0.0677245) m' l.csv
grep -v '^#' l.csv | awk -F, '
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["time_s"] >= 0.80 && $c["time_s"] <= 1.24 { k = $c["knee_torque_Nm"]; if (k > hi) hi = k
    a = $c["hip_acc_y_m_s2"]; if (a < 0) a = -a; if (a > am) am = a; n++ }
  END { printf "left swing, moving hip: %d samples, peak knee torque %.3g N·m, peak |hip acc y| %.3g m/s2\n", n, hi, am
        if (n != 27 || hi < 15 || hi > 30 || am < 0.5 || am > 6) exit 1 }'
