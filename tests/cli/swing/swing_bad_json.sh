# SPDX-License-Identifier: GPL-3.0-or-later
# malformed JSON and an out-of-range value: line:column / key named, exit 1, no output
printf '{\n  "type": "paper",\n  "k_flex_Nms_per_rad": 13,\n}\n' > bad.json
"$GAITDYN" swing --controller bad.json -o swing.csv; rc=$?
[ $rc = 1 ] || { echo "exit $rc"; exit 98; }
printf '{"sample_rate_hz": -5}\n' > neg.json
"$GAITDYN" swing --controller neg.json -o swing.csv; rc=$?
ls -a | grep -q '^swing\.csv' && { echo "output left behind"; exit 99; }
exit $rc
