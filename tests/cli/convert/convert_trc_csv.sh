# SPDX-License-Identifier: GPL-3.0-or-later
# .trc -> CSV in SI units -> .trc -> CSV: 151 frames of 41 markers, mm -> m, same values
[ -d "$DATA/opensim-gait2354-subject01" ] || exit 77
"$GAITDYN" convert "$DATA/opensim-gait2354-subject01/subject01_walk1.trc" -o m.csv --si || exit 1
head -n 20 m.csv | grep -q '^frame,time_s,R.ASIS_x_m,R.ASIS_y_m,R.ASIS_z_m,L.ASIS_x_m' || { echo "bad header"; exit 1; }
awk -F, '!/^#/ && $1 == "1" { if ($3 != "0.61724762" || NF != 125) { print "R.ASIS_x_m = " $3 ", " NF " fields"; exit 1 } }' m.csv || exit 1
"$GAITDYN" convert m.csv -o m.trc || exit 1
sed -n 3p m.trc
"$GAITDYN" convert m.trc -o m2.csv || exit 1
cmp <(grep -v '^#' m.csv) <(grep -v '^#' m2.csv) || { echo "values changed in the .trc round trip"; exit 1; }
