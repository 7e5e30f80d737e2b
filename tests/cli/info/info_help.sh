# SPDX-License-Identifier: GPL-3.0-or-later
# gaitdyn info --help: usage, units, an example
$GAITDYN info --help
