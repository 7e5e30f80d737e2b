# SPDX-License-Identifier: GPL-3.0-or-later
# a C3D file whose data section holds fewer whole frames than declared (cut
# at 60000 bytes: 81 of 450): the frames present are converted and the
# repair is written into the output's metadata (docs/c3d.md, repairs)
[ -d "$DATA/c3d-org-samples" ] || exit 77
head -c 60000 "$DATA/c3d-org-samples/sample_01/Eb015sr.c3d" > cut.c3d
$GAITDYN convert cut.c3d -o out.csv || exit 1
grep '^# c3d_warnings' out.csv
echo "rows $(grep -c '^[0-9]' out.csv)"
