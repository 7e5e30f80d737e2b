# SPDX-License-Identifier: GPL-3.0-or-later
# every c3d.org sample file reads
[ -d "$DATA/c3d-org-samples" ] || exit 77
n=0
for f in "$DATA"/c3d-org-samples/*/*.c3d "$DATA"/c3d-org-samples/*/*.C3D; do
  $GAITDYN info "$f" > out.txt || { echo "FAILED: $f"; exit 1; }
  n=$((n+1))
done
echo "read $n files"
