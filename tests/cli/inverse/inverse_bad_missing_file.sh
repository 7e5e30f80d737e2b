# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: missing input file
: no file
"$GAITDYN" inverse no_such.csv -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
