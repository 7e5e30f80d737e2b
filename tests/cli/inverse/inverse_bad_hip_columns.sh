# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: hip_x_m without hip_y_m
awk -v mode=thigh -f "$(dirname "$0")/inverse_gen.awk" | awk -F, 'NR == 1 { print $0 ",hip_x_m"; next } { print $0 ",0.1" }' > h.csv
"$GAITDYN" inverse h.csv -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
