# SPDX-License-Identifier: GPL-3.0-or-later
# DEC integer file with Plug-in Gait output: header values, events, plates, groups
[ -d "$DATA/c3d-org-samples" ] || exit 77
$GAITDYN info "$DATA/c3d-org-samples/sample_03/gait-pig.c3d"
