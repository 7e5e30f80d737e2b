# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: --grf names a CSV whose right foot has a force but no centre of pressure
D="$DATA/gtk-leg2d-treadmill-subject7"
[ -f "$D/rawdata.txt" ] || exit 77
printf 'time_s,right_grf_x_N,right_grf_y_N,right_grf_z_N\n0,1,700,2\n0.01,1,710,2\n0.02,1,720,2\n' > f.csv
"$GAITDYN" inverse --mass 67.2 "$D/rawdata.txt" --grf f.csv -o out.csv; rc=$?
ls -a | grep -q '^out\.csv' && { echo "output left behind"; exit 99; }
exit $rc
