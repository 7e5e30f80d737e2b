# SPDX-License-Identifier: GPL-3.0-or-later
# hostile .sto for gaitdyn gyro: an empty file (tests/cli/gyro/gyro_sto.inc):
# a message naming the file (and line/column), exit 1, no output left behind
. "$(dirname "$0")/gyro_sto.inc"
: > in.sto
s_run in.sto
