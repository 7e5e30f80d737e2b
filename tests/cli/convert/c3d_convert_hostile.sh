# SPDX-License-Identifier: GPL-3.0-or-later
# a truncated C3D file: clear message, exit 1, no output left behind
[ -d "$DATA/c3d-org-samples" ] || exit 77
head -c 60000 "$DATA/c3d-org-samples/sample_01/Eb015sr.c3d" > cut.c3d
$GAITDYN convert cut.c3d -o out.csv
rc=$?
ls out.csv* 2>/dev/null && { echo "output left behind"; exit 9; }
exit $rc
