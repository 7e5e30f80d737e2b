# SPDX-License-Identifier: GPL-3.0-or-later
# hostile input for gaitdyn control: an empty JSON file: a message naming the
# file (line:column for syntax errors, the key otherwise), exit 1, no output left behind
. "$(dirname "$0")/../lib/hostile.inc"
printf '{"type": "paper",\n "sample_rate_hz": 1000,\n "k_flex_Nms_per_rad": 13}\n' > valid.json
h_json empty k_flex_Nms_per_rad valid.json in.json
awk 'BEGIN { print "time_s,thigh_angle_deg,knee_flexion_deg"; for (i = 0; i < 300; i++) printf "%.2f,%.3f,%.3f\n", i / 100, 20 * sin(i * 0.05712), 30 + 30 * sin(i * 0.05712 - 1) }' > s.csv
"$GAITDYN" control --controller in.json s.csv -o out.csv
rc=$?
h_none out.csv
exit $rc
