# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: no shank angle column
awk -v mode=thigh -f "$(dirname "$0")/inverse_gen.awk" | cut -d, -f1,2 > m.csv
"$GAITDYN" inverse m.csv -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
