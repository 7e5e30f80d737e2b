# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: a file with force-plate columns but no body mass
D="$DATA/gtk-leg2d-treadmill-subject7"
[ -f "$D/rawdata.txt" ] || exit 77
"$GAITDYN" inverse "$D/rawdata.txt" -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
