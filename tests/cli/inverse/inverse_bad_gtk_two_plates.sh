# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: a GTK table with two force plates and no --plate: which foot is
# on which plate is the user's to say (then --plate 2 works)
D="$DATA/gtk-leg2d-treadmill-subject7"
[ -f "$D/rawdata.txt" ] || exit 77
awk -F'\t' 'BEGIN { OFS = "\t" } NR == 1 { print $0, "FP1.ForX", "FP1.ForY", "FP1.MomZ"; next } { print $0, 0, 0, 0 }' \
  "$D/rawdata.txt" > two.txt
"$GAITDYN" inverse --mass 67.2 two.txt --plate 2 -o ok.csv >/dev/null || exit 98
"$GAITDYN" inverse --mass 67.2 two.txt -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
