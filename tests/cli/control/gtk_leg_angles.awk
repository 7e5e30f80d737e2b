# SPDX-License-Identifier: GPL-3.0-or-later
# GTK treadmill markers (rawdata.txt, tab separated, m) -> controller sensor CSV:
# thigh GTRO->LEK, shank LEK->LM (docs/conventions.md §1 angles), ankle = 90° minus the angle
# between the shank (ankle->knee) and the foot (HEE->MT5), dorsiflexion +;
# load = FP2.ForY (N). Rows with a gap (NaN) in a used marker are skipped.
BEGIN { FS = "\t"; pi = 3.14159265358979
        print "time_s,thigh_angle_deg,knee_flexion_deg,ankle_angle_deg,load_N" }
/^%/ { next }
{
  split("1 4 5 6 7 8 9 10 11 12 13 15", used, " ")
  for (k in used) if ($(used[k]) !~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/) next
  tx = $6 - $4; ty = $7 - $5; sx = $8 - $6; sy = $9 - $7
  th = atan2(tx, -ty); ts = atan2(-sx, -sy)
  fx = $12 - $10; fy = $13 - $11
  c = (fx * -sx + fy * -sy) / sqrt((fx * fx + fy * fy) * (sx * sx + sy * sy))
  ank = 90 - atan2(sqrt(1 - c * c), c) * 180 / pi
  load = $15 < 0 ? 0 : $15
  printf "%s,%.6f,%.6f,%.6f,%.3f\n", $1, th * 180 / pi, (th + ts) * 180 / pi, ank, load
}
