# SPDX-License-Identifier: GPL-3.0-or-later
# hostile .sto for gaitdyn gyro: a DataType that is no angular velocity (Vec6) (tests/cli/gyro/gyro_sto.inc):
# a message naming the file (and line/column), exit 1, no output left behind
. "$(dirname "$0")/gyro_sto.inc"
awk -v dur=10 -f "$D/../lib/gyro_gen.awk" | awk -v dtype=Vec6 -f "$D/gyro_sto.awk" > in.sto
s_run in.sto
