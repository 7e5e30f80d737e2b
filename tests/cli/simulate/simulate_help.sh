# SPDX-License-Identifier: GPL-3.0-or-later
# gaitdyn simulate --help: usage, units, an example
"$GAITDYN" simulate --help
