# SPDX-License-Identifier: GPL-3.0-or-later
# C3D markers -> .trc -> CSV equals C3D -> CSV directly (gait-pig.c3d: 142 frames,
# 49 markers, gaps as empty cells); the .trc header carries rate, counts and units
[ -d "$DATA/c3d-org-samples" ] || exit 77
C3D=$DATA/c3d-org-samples/sample_03/gait-pig.c3d
"$GAITDYN" convert "$C3D" -o pig.trc || exit 1
sed -n 3p pig.trc
"$GAITDYN" convert pig.trc -o via_trc.csv || exit 1
"$GAITDYN" convert "$C3D" -o direct.csv || exit 1
cmp <(grep -v '^#' via_trc.csv) <(grep -v '^#' direct.csv) || { echo "values differ between the two paths"; exit 1; }
[ "$(grep -vc '^#' direct.csv)" = 143 ] || { echo "expected 142 rows + header"; exit 1; }
