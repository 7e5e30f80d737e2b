# SPDX-License-Identifier: GPL-3.0-or-later
# hostile .sto for gaitdyn gyro: a cell with two components instead of x,y,z (tests/cli/gyro/gyro_sto.inc):
# a message naming the file (and line/column), exit 1, no output left behind
. "$(dirname "$0")/gyro_sto.inc"
s_cell in.sto 300 5 "0.1,0.2"
s_run in.sto
