# SPDX-License-Identifier: GPL-3.0-or-later
# usage error in the [model] options: prosthesis_com
awk -v mode=thigh -f "$(dirname "$0")/inverse_gen.awk" > a.csv
"$GAITDYN" inverse --prosthesis-mass 1.2 --prosthesis-length 0.4 --prosthesis-com 0.5 --prosthesis-inertia 0.01 a.csv -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
