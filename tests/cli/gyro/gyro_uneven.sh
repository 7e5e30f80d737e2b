# SPDX-License-Identifier: GPL-3.0-or-later
# jittered time stamps (±2 ms) are resampled onto a uniform grid
set -e
G=$(dirname "$0")/../lib/gyro_gen.awk
awk -v dur=15 -v jitter=0.004 -f "$G" > in.csv
$GAITDYN gyro in.csv -o strides.csv --json summary.json
grep -o "\"resampled\":[^,]*" summary.json
