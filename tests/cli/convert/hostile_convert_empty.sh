# SPDX-License-Identifier: GPL-3.0-or-later
# gaitdyn convert on hostile input (empty): a message naming file/line/column,
# exit 1, no output file and no temporary file left behind
: > in.csv
"$GAITDYN" convert in.csv -o out.mot
rc=$?
[ -e out.mot ] && { echo "output file left behind"; exit 98; }
ls -a . $(dirname out.mot) 2>/dev/null | grep -q "\.tmp\." && { echo "temporary file left behind"; exit 99; }
exit $rc
