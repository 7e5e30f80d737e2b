# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: uneven sampling with the filter on
awk -v mode=thigh -f "$(dirname "$0")/inverse_gen.awk" | sed '51s/^0.490000/0.495/' > e.csv
"$GAITDYN" inverse e.csv -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
