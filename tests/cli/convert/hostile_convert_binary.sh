# SPDX-License-Identifier: GPL-3.0-or-later
# gaitdyn convert on hostile input (binary): a message naming file/line/column,
# exit 1, no output file and no temporary file left behind
printf 'time_s,a\n0,1\n\x00\x01\xff\xfeC3D\x00\n' > in.csv
"$GAITDYN" convert in.csv -o out.csv
rc=$?
[ -e out.csv ] && { echo "output file left behind"; exit 98; }
ls -a . $(dirname out.csv) 2>/dev/null | grep -q "\.tmp\." && { echo "temporary file left behind"; exit 99; }
exit $rc
