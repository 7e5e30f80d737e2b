# SPDX-License-Identifier: GPL-3.0-or-later
# .mot -> CSV -> .mot on the OpenSim IK output: 73 rows x 24 columns, time renamed
# time_s and back, every value identical after the round trip
[ -d "$DATA/opensim-gait2354-subject01" ] || exit 77
IK=$DATA/opensim-gait2354-subject01/OutputReference/subject01_walk1_ik.mot
"$GAITDYN" convert "$IK" -o ik.csv || exit 1
grep -q '^# inDegrees: yes$' ik.csv || { echo "inDegrees metadata missing"; exit 1; }
head -n 20 ik.csv | grep -q '^time_s,pelvis_tilt,.*,knee_angle_r,' || { echo "bad CSV header"; exit 1; }
rows=$(grep -vc '^#' ik.csv)
[ "$rows" = 74 ] || { echo "expected 73 rows + header, got $rows lines"; exit 1; }
awk -F, '!/^#/ && $1 == "0.4" { if ($11 != "-54.91982332") { print "knee_angle_r row 1 = " $11; exit 1 } }' ik.csv || exit 1
"$GAITDYN" convert ik.csv -o back.mot || exit 1
sed -n 1,6p back.mot
# the data rows compare equal number by number with the original
awk 'FNR == 1 { f++ } /^endheader/ { body[f] = FNR + 1 } body[f] && FNR > body[f] { for (i = 1; i <= NF; i++) v[f, FNR - body[f], i] = $i + 0; n[f] = FNR - body[f]; nf[f] = NF }
     END { if (n[1] != 73 || n[2] != 73 || nf[1] != nf[2]) { print "rows " n[1] " vs " n[2]; exit 1 }
           for (r = 1; r <= 73; r++) for (i = 1; i <= nf[1]; i++) if (v[1, r, i] != v[2, r, i]) { print "differs at row " r " col " i; exit 1 } }' "$IK" back.mot
