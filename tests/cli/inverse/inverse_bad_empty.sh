# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: empty file
: > empty.csv
"$GAITDYN" inverse empty.csv -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
