# SPDX-License-Identifier: GPL-3.0-or-later
# convert --help: usage, units, an example
"$GAITDYN" convert --help
