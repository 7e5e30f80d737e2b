# SPDX-License-Identifier: GPL-3.0-or-later
# gaitdyn convert on hostile input (mot rowlength): a message naming file/line/column,
# exit 1, no output file and no temporary file left behind
printf 'Coordinates\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\ntime\ta\tb\n0\t1\t2\n0.01\t1\n' > in.mot
"$GAITDYN" convert in.mot -o out.csv
rc=$?
[ -e out.csv ] && { echo "output file left behind"; exit 98; }
ls -a . $(dirname out.csv) 2>/dev/null | grep -q "\.tmp\." && { echo "temporary file left behind"; exit 99; }
exit $rc
