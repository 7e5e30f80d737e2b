# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: model file with a missing key
printf '{"thigh": {"mass_kg": 8}}' > bad.json; awk -v mode=thigh -f "$(dirname "$0")/inverse_gen.awk" > a.csv
"$GAITDYN" inverse --model bad.json a.csv -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
