# SPDX-License-Identifier: GPL-3.0-or-later
# usage error: --moving-hip with a CSV input
awk -v mode=thigh -f "$(dirname "$0")/inverse_gen.awk" > a.csv
"$GAITDYN" inverse a.csv --moving-hip -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
