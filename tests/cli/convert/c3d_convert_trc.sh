# SPDX-License-Identifier: GPL-3.0-or-later
# C3D (DEC, integer) -> .trc: marker trajectories only (Plug-in Gait outputs left out)
[ -d "$DATA/c3d-org-samples" ] || exit 77
$GAITDYN convert "$DATA/c3d-org-samples/sample_03/gait-pig.c3d" -o pig.trc || exit 1
sed -n 3p pig.trc
sed -n 4p pig.trc | cut -f1-4
# frame 1 of A22:RKNE (mm) and the marker count
awk -F'\t' 'NR==7 {printf "frame %s t %s RKNE %.3f %.3f %.3f\n", $1, $2, $3, $4, $5}' pig.trc
grep -c 'KneeAngles' pig.trc || true
