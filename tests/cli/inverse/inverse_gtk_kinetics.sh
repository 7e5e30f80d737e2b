# SPDX-License-Identifier: GPL-3.0-or-later
# The GTK treadmill file as it is (markers with NaN gaps, FP2 force and moment
# about the lab origin): the forces make inverse use the three-segment model;
# only the body mass is needed. Moments against the data set's leg2d
# reference (N·m/kg) and the contact phases against its force events.
D="$DATA/gtk-leg2d-treadmill-subject7"
[ -f "$D/rawdata.txt" ] || exit 77
$GAITDYN inverse --mass 67.2 "$D/rawdata.txt" -o out.csv || exit 1
grep '^# cutoff_Hz:' out.csv
grep '^# force_cutoff_Hz:' out.csv
grep '^# grf:' out.csv
grep -v '^#' out.csv | head -1
# rows, correlation of each joint with refresults, first heel strike and toe-off
grep -v '^#' out.csv | paste -d, - <(grep -v '^#' "$D/refresults.csv") | awk -F, '
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { n++
    split("hip knee ankle", J, " ")
    for (j = 1; j <= 3; j++) {
      a = $(c[J[j] "_" (j == 3 ? "plantarflexion" : "flexion") "_moment_Nm_per_kg"]); b = $(c[J[j] "_moment_Nm_per_kg"])
      sa[j] += a; sb[j] += b; saa[j] += a * a; sbb[j] += b * b; sab[j] += a * b }
    if ($(c["contact"]) == 1 && prev == 0 && !hs) hs = $1
    if ($(c["contact"]) == 0 && prev == 1 && !to) to = $1
    prev = $(c["contact"]) }
  END {
    ok = n == 301 && hs > 7.19 && hs < 7.23 && to > 7.97 && to < 8.01
    for (j = 1; j <= 3; j++) {
      r[j] = (sab[j] - sa[j] * sb[j] / n) / sqrt((saa[j] - sa[j] ^ 2 / n) * (sbb[j] - sb[j] ^ 2 / n)) }
    printf "rows %d hip r %.3f knee r %.3f ankle r %.3f heel strike %.2f s toe-off %.2f s\n", n, r[1], r[2], r[3], hs, to
    exit !(ok && r[1] > 0.93 && r[2] > 0.99 && r[3] > 0.99) }'
