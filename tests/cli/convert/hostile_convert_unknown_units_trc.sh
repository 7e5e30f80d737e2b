# SPDX-License-Identifier: GPL-3.0-or-later
# gaitdyn convert on hostile input (unknown units trc): a message naming file/line/column,
# exit 1, no output file and no temporary file left behind
printf 'PathFileType\t4\t(X/Y/Z)\tin.trc\nDataRate\tUnits\n60\tinch\nFrame#\tTime\tA\t\t\n\t\tX1\tY1\tZ1\n\n1\t0\t1\t2\t3\n' > in.trc
"$GAITDYN" convert in.trc -o out.csv
rc=$?
[ -e out.csv ] && { echo "output file left behind"; exit 98; }
ls -a . $(dirname out.csv) 2>/dev/null | grep -q "\.tmp\." && { echo "temporary file left behind"; exit 99; }
exit $rc
