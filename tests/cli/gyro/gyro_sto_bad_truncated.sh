# SPDX-License-Identifier: GPL-3.0-or-later
# hostile .sto for gaitdyn gyro: the last row cut after its second cell (no newline) (tests/cli/gyro/gyro_sto.inc):
# a message naming the file (and line/column), exit 1, no output left behind
. "$(dirname "$0")/gyro_sto.inc"
s_valid valid.sto
head -n 200 valid.sto > in.sto
sed -n 201p valid.sto | cut -f1-2 | tr -d "\n" >> in.sto
s_run in.sto
