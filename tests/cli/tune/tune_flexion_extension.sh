# SPDX-License-Identifier: GPL-3.0-or-later
# one valve in the swing: the flexion and extension openings both come back within 2 %
"$GAITDYN" swing --type passive --valve 0.4 -o swing.csv >/dev/null 2>&1 || exit 1
"$GAITDYN" tune swing.csv --schedule flexion-extension -o tuned.json || exit 1
for k in flexion extension; do
  u=$(sed -n "s/^  \"valve_opening_$k\": \([0-9.]*\),\$/\1/p" tuned.json)
  awk -v u="$u" -v k=$k 'BEGIN { e = u / 0.4 - 1; printf "%s %s\n", k, (e < 0.02 && e > -0.02) ? "within 2 %" : "OFF"; }'
done
