# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: NaN in a value
awk -v mode=thigh -f "$(dirname "$0")/inverse_gen.awk" | sed '21s/,[^,]*$/,nan/' > n.csv
"$GAITDYN" inverse n.csv -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
