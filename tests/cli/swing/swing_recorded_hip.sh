# SPDX-License-Identifier: GPL-3.0-or-later
# a recorded hip torque (the hip PD's own output, replayed) reproduces the swing
"$GAITDYN" swing --preset winter75 -o pd.csv > pd.txt || exit 1
grep -v '^#' pd.csv | awk -F, 'NR == 1 { print "time_s,hip_torque_Nm"; next } { print $1 "," $11 }' > hip.csv
"$GAITDYN" swing --preset winter75 --hip-torque hip.csv > rec.txt || exit 1
for k in swing_time_s min_toe_clearance_mm knee_angle_at_heel_strike_deg damper_energy_J; do
  a=$(grep "^$k:" pd.txt); b=$(grep "^$k:" rec.txt)
  [ "$a" = "$b" ] || { echo "differs: '$a' vs '$b'"; exit 1; }
done
cat rec.txt
# a recording without the torque column is refused, naming the file
printf 'time_s,torque\n0,1\n0.1,2\n' > bad.csv
"$GAITDYN" swing --hip-torque bad.csv; exit $?
