# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: last row truncated (missing a field)
awk -v mode=thigh -f "$(dirname "$0")/inverse_gen.awk" | head -40 > t.csv; printf '0.39,12.5\n' >> t.csv
"$GAITDYN" inverse t.csv -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
