# SPDX-License-Identifier: GPL-3.0-or-later
# no FILE, an unknown option: usage errors (exit 2)
$GAITDYN info --bogus x.c3d && exit 1
$GAITDYN info
