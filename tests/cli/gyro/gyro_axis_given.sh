# SPDX-License-Identifier: GPL-3.0-or-later
# explicit axis: z (the shank sagittal axis of the generator is (0.6, 0, 0.8))
set -e
G=$(dirname "$0")/../lib/gyro_gen.awk
awk -v dur=15 -v legs=right -v thigh=0 -f "$G" > in.csv
$GAITDYN gyro in.csv -o strides.csv --axis z
$GAITDYN gyro in.csv -o flipped.csv --axis z --flip && echo "flipped ok" || echo "flipped failed $?"
