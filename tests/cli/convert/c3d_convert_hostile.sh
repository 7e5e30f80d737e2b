# SPDX-License-Identifier: GPL-3.0-or-later
# a C3D file cut inside its parameter section: clear message, exit 1, no
# output left behind (a cut inside the data is read: c3d_convert_repaired)
[ -d "$DATA/c3d-org-samples" ] || exit 77
head -c 3000 "$DATA/c3d-org-samples/sample_01/Eb015sr.c3d" > cut.c3d
$GAITDYN convert cut.c3d -o out.csv
rc=$?
ls out.csv* 2>/dev/null && { echo "output left behind"; exit 9; }
exit $rc
