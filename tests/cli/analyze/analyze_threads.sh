# SPDX-License-Identifier: GPL-3.0-or-later
# --threads: a gyroscope CSV parsed by 1 or the default number of threads gives the same
# events, strides and summary; a bad value is a usage error
set -e
G=$(dirname "$0")/../lib/gyro_gen.awk
awk -v dur=60 -v stand=3 -f "$G" > walk.csv
"$GAITDYN" analyze -q walk.csv -o one --no-report --threads 1
"$GAITDYN" analyze -q walk.csv -o def --no-report
cmp one/events.csv def/events.csv && cmp one/strides.csv def/strides.csv
cmp one/summary.json def/summary.json
echo "strides $(($(wc -l < one/strides.csv) - 1)), identical with 1 and the default threads"
set +e
"$GAITDYN" analyze -q walk.csv -o bad --threads 0; echo "exit $?"
[ -e bad ] && echo "output left behind"
exit 0
