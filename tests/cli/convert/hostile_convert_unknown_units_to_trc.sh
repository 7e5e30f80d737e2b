# SPDX-License-Identifier: GPL-3.0-or-later
# gaitdyn convert on hostile input (unknown units to trc): a message naming file/line/column,
# exit 1, no output file and no temporary file left behind
printf 'time_s,HEE_x_mm,HEE_y_mm,HEE_z_furlong\n0,1,2,3\n0.01,1,2,3\n' > in.csv
"$GAITDYN" convert in.csv -o out.trc
rc=$?
[ -e out.trc ] && { echo "output file left behind"; exit 98; }
ls -a . $(dirname out.trc) 2>/dev/null | grep -q "\.tmp\." && { echo "temporary file left behind"; exit 99; }
exit $rc
