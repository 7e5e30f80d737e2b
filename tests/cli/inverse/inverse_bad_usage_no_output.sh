# SPDX-License-Identifier: GPL-3.0-or-later
# usage error: no output file
awk -v mode=thigh -f "$(dirname "$0")/inverse_gen.awk" > a.csv
"$GAITDYN" inverse a.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
