# SPDX-License-Identifier: GPL-3.0-or-later
# Motion Analysis file whose EVENT:SUBJECTS has a dimension of 128 (an
# unsigned byte that a signed reading turns negative)
[ -d "$DATA/c3d-org-samples" ] || exit 77
$GAITDYN info --params "$DATA/c3d-org-samples/sample_00/Motion_Analysis_Corporation_Walk1.c3d"
