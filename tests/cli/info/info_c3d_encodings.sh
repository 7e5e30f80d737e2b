# SPDX-License-Identifier: GPL-3.0-or-later
# the six Eb015 files (Intel/DEC/SGI x integer/float) give the same summary
[ -d "$DATA/c3d-org-samples" ] || exit 77
d="$DATA/c3d-org-samples/sample_01"
for f in pi pr si sr vi vr; do
  $GAITDYN info --labels "$d/Eb015$f.c3d" > $f.txt || exit 1
  grep '^format:' $f.txt
  # everything but the file and format lines must agree with the Intel integer file
  grep -v -e '^file:' -e '^format:' $f.txt > $f.body
  cmp -s pi.body $f.body || { echo "Eb015$f differs from Eb015pi"; diff pi.body $f.body | head; exit 1; }
done
cat pi.body
