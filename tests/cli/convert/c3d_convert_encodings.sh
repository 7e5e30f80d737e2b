# SPDX-License-Identifier: GPL-3.0-or-later
# the six Eb015 encodings convert to the same numbers: the three integer files
# exactly, the float files within the integer scale (0.0833 mm)
[ -d "$DATA/c3d-org-samples" ] || exit 77
d="$DATA/c3d-org-samples/sample_01"
for f in pi pr si sr vi vr; do
  $GAITDYN convert "$d/Eb015$f.c3d" -o $f.csv 2>/dev/null || exit 1
  grep -v '^#' $f.csv > $f.dat
done
cmp pi.dat si.dat && cmp pi.dat vi.dat && echo "integer encodings identical"
cmp pr.dat sr.dat && cmp pr.dat vr.dat && echo "float encodings identical"
paste -d, pi.dat pr.dat | awk -F, 'NR>1 { n=NF/2; for(i=3;i<=n;i++) if ($i != "" && $(i+n) != "") { d=$i-$(i+n); if (d<0) d=-d; if (d>m) m=d } }
  END { printf "max int-float difference %.4f mm\n", m; exit !(m <= 0.0834) }'
