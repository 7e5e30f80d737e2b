# SPDX-License-Identifier: GPL-3.0-or-later
# a C3D file cut inside its parameter section (refused), and one cut inside
# the data (the 51 whole frames present are read; docs/c3d.md, repairs)
[ -d "$DATA/c3d-org-samples" ] || exit 77
head -c 3000 "$DATA/c3d-org-samples/sample_03/gait-pig.c3d" > cut.c3d
$GAITDYN info cut.c3d && exit 3
head -c 100000 "$DATA/c3d-org-samples/sample_03/gait-pig.c3d" > cut2.c3d
$GAITDYN info cut2.c3d
