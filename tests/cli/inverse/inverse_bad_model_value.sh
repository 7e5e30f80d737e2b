# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: negative body mass
awk -v mode=thigh -f "$(dirname "$0")/inverse_gen.awk" > a.csv
"$GAITDYN" inverse --mass -70 --height 1.7 a.csv -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
