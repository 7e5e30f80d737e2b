# SPDX-License-Identifier: GPL-3.0-or-later
# events from the force plate (--grf FILE:COLUMN) give the same strides as the
# force-plate times typed in; the GTK raw file has NaN marker gaps in other columns
[ -d "$DATA/gtk-leg2d-treadmill-subject7" ] || exit 77
G7=$DATA/gtk-leg2d-treadmill-subject7
"$GAITDYN" capacity --mass 67.2 --height 1.72 "$G7/refresults.csv" --grf "$G7/rawdata.txt:FP2.ForY" -o cap.csv \
  --strides strides.csv || exit 1
grep -v '^#' strides.csv
# per-stride outputs without strides: refused before anything is written
"$GAITDYN" capacity "$G7/refresults.csv" -o none.csv --cycle none_cycle.csv && exit 1
[ -e none.csv ] && { echo "output left behind"; exit 1; }
"$GAITDYN" actuator --mass 67.2 "$G7/refresults.csv" --grf "$G7/rawdata.txt:FP2.ForY" -o demand.json || exit 1
"$GAITDYN" capacity "$G7/refresults.csv" --grf "$G7/rawdata.txt:NoSuchColumn" -o bad.csv && exit 1
[ -e bad.csv ] && { echo "output left behind"; exit 1; }
"$GAITDYN" capacity "$G7/refresults.csv" --grf "$G7/rawdata.txt" -o bad.csv && exit 1
exit 0
