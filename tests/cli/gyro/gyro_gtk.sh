# SPDX-License-Identifier: GPL-3.0-or-later
# real marker data (GTK treadmill subject 7): thigh and shank sagittal rates from the
# RGTRO/RLEK/RLM markers (central differences, NaN where a marker is missing: short gaps
# are interpolated); force-plate truth: HS 8.404 and 9.592 s, TO 7.986 and 9.173 s (the toe-offs
# at the knee's flexion-rate peak, 48 ms early; the shank valley alone was 81-87 ms early)
[ -f "$DATA/gtk-leg2d-treadmill-subject7/rawdata.txt" ] || exit 77
set -e
awk 'BEGIN{FS="\t"} /^%/{next} {n++; t[n]=$1; for(c=2;c<=16;c++) v[c,n]=$c} END{
 print "time_s,right_thigh_gyr_z_dps,right_shank_gyr_z_dps"
 for(i=2;i<n;i++){
   ok=1; for(c=4;c<=9;c++) if (v[c,i-1]=="NaN" || v[c,i+1]=="NaN") ok=0
   if(!ok){ printf "%s,nan,nan\n", t[i]; continue }
   a1=atan2(v[6,i+1]-v[4,i+1], v[5,i+1]-v[7,i+1]); a0=atan2(v[6,i-1]-v[4,i-1], v[5,i-1]-v[7,i-1])
   b1=atan2(v[8,i+1]-v[6,i+1], v[7,i+1]-v[9,i+1]); b0=atan2(v[8,i-1]-v[6,i-1], v[7,i-1]-v[9,i-1])
   dt=t[i+1]-t[i-1]
   printf "%s,%.3f,%.3f\n", t[i], (a1-a0)/dt*57.29578, (b1-b0)/dt*57.29578 }
}' "$DATA/gtk-leg2d-treadmill-subject7/rawdata.txt" > gtk.csv
$GAITDYN gyro gtk.csv -o strides.csv --events events.csv --thigh-length 0.40 --shank-length 0.42
cat events.csv
