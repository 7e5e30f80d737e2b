# SPDX-License-Identifier: GPL-3.0-or-later
# hostile .sto for gaitdyn gyro: time going back (tests/cli/gyro/gyro_sto.inc):
# a message naming the file (and line/column), exit 1, no output left behind
. "$(dirname "$0")/gyro_sto.inc"
s_cell in.sto 300 1 2.5
s_run in.sto
