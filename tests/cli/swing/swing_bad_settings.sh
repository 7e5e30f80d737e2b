# SPDX-License-Identifier: GPL-3.0-or-later
# bad controller settings: unknown key, file and key named, exit 1, no output
printf '{\n  "type": "paper",\n  "k_flx_Nms_per_rad": 13\n}\n' > bad.json
"$GAITDYN" swing --controller bad.json -o swing.csv; rc=$?
ls -a | grep -q '^swing\.csv' && { echo "output left behind"; exit 99; }
exit $rc
