# SPDX-License-Identifier: GPL-3.0-or-later
# GTK rawdata.txt (tab separated, '%' header, NaN marker gaps) to CSV: the gaps
# are refused by default and kept with --allow-nonfinite; TimeStamp becomes time_s
[ -d "$DATA/gtk-leg2d-treadmill-subject7" ] || exit 77
RAW=$DATA/gtk-leg2d-treadmill-subject7/rawdata.txt
"$GAITDYN" convert "$RAW" -o raw.csv && { echo "NaN gaps accepted silently"; exit 1; }
[ -e raw.csv ] && { echo "output left behind"; exit 1; }
"$GAITDYN" convert "$RAW" -o raw.csv --allow-nonfinite || exit 1
head -n 1 raw.csv
[ "$(wc -l < raw.csv)" = 302 ] || { echo "expected 302 lines"; exit 1; }
# 22 gaps written as empty fields
gaps=$(awk -F, 'NR > 1 { for (i = 1; i <= NF; i++) if ($i == "") n++ } END { print n + 0 }' raw.csv)
[ "$gaps" = 22 ] || { echo "expected 22 gaps, got $gaps"; exit 1; }
