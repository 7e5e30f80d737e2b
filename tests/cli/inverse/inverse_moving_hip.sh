# SPDX-License-Identifier: GPL-3.0-or-later
# a hip accelerating upward at 2 m/s² (hip_y_m = t²) under a straight leg held at
# 30°: gravity acts as g + 2, so the paper preset's knee torque is
# −m2 a2 (g + 2) sin 30° = −(4.57168 / 9.81)(11.81)(0.5) = −2.75186 N·m, exact
# unfiltered and within 1 % through the 6 Hz filter; hip_acc columns report 2
set -e
awk 'BEGIN { print "time_s,thigh_angle_deg,shank_angle_deg,hip_x_m,hip_y_mm"
             for (i = 0; i < 100; i++) { t = i / 100; printf "%.2f,30,-30,0.25,%.12g\n", t, 1000 * t * t } }' > lift.csv
"$GAITDYN" inverse --preset paper lift.csv --cutoff 0 -o raw.csv
"$GAITDYN" inverse --preset paper lift.csv -o filt.csv
grep -q '^# hip_motion: moving, position from hip_x_m, hip_y_m' raw.csv
for f in raw.csv filt.csv; do
  grep -v '^#' $f | awk -F, -v f=$f '
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { k = $c["knee_torque_Nm"] + 2.751856; if (k < 0) k = -k; if (k > w) w = k
      a = $c["hip_acc_y_m_s2"] - 2; if (a < 0) a = -a; if (a > wa) wa = a; n++ }
    END { printf "%s: %d samples, knee torque error %.3g N·m, hip acceleration error %.3g m/s2\n", f, n, w, wa
          lim = (f == "raw.csv") ? 1e-5 : 0.0275; if (n != 100 || w > lim) exit 1 }'
done
# the same lift given as an acceleration column
awk 'BEGIN { print "time_s,thigh_angle_deg,shank_angle_deg,hip_acc_x_m_s2,hip_acc_y_m_s2"
             for (i = 0; i < 100; i++) printf "%.2f,30,-30,0,2\n", i / 100 }' > acc.csv
"$GAITDYN" inverse --preset paper acc.csv --cutoff 0 -o acc_out.csv
grep -q '^# hip_motion: moving, acceleration from hip_acc_x_m_s2, hip_acc_y_m_s2' acc_out.csv
grep -v '^#' acc_out.csv | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { k = $c["knee_torque_Nm"] + 2.751856; if (k < 0) k = -k; if (k > w) w = k; n++ }
  END { printf "acc.csv: %d samples, knee torque error %.3g N·m\n", n, w; if (n != 100 || w > 1e-5) exit 1 }'
