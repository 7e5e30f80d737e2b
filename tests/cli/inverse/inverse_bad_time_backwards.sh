# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: time goes backwards
awk -v mode=thigh -f "$(dirname "$0")/inverse_gen.awk" | sed '31s/^[^,]*,/0.1,/' > b.csv
"$GAITDYN" inverse b.csv -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
