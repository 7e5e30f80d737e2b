# SPDX-License-Identifier: GPL-3.0-or-later
# hostile input for gaitdyn swing: a key with an unknown unit suffix: a message naming the
# file (line:column for syntax errors, the key otherwise), exit 1, no output left behind
. "$(dirname "$0")/../lib/hostile.inc"
printf '{"type": "paper",\n "sample_rate_hz": 1000,\n "k_flex_Nms_per_rad": 13}\n' > valid.json
h_json units k_flex_Nms_per_rad valid.json in.json
"$GAITDYN" swing --controller in.json -o out.csv
rc=$?
h_none out.csv
exit $rc
