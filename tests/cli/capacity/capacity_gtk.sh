# SPDX-License-Identifier: GPL-3.0-or-later
# percent of capacity on GTK subject 7 (moments N·m/kg x 67.2 kg, height 1.72 m
# estimated from the markers), heel strikes and toe-offs from the force plate
[ -d "$DATA/gtk-leg2d-treadmill-subject7" ] || exit 77
REF=$DATA/gtk-leg2d-treadmill-subject7/refresults.csv
"$GAITDYN" capacity --mass 67.2 --height 1.72 "$REF" --hs 7.2003,8.4036,9.5917 --to 7.9858,9.1731 \
  -o cap.csv --cycle cycle.csv || exit 1
sed -n 3p cap.csv
[ "$(grep -vc '^#' cap.csv)" = 302 ] || { echo "expected 301 rows + header"; exit 1; }
[ "$(grep -vc '^#' cycle.csv)" = 102 ] || { echo "expected 101 cycle points + header"; exit 1; }
# every percentage finite and below 100 for healthy walking
awk -F, '!/^#/ && NR > 3 { if ($8 + 0 >= 100 || $14 + 0 >= 100) bad++ } END { exit bad > 0 }' cap.csv || { echo "percent >= 100"; exit 1; }
