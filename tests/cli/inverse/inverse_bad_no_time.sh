# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: no time column
awk -v mode=thigh -f "$(dirname "$0")/inverse_gen.awk" | sed '1s/time_s/t/' > nt.csv
"$GAITDYN" inverse nt.csv -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
