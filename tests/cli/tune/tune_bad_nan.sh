# SPDX-License-Identifier: GPL-3.0-or-later
# NaN in the angles: the file, line and column named, no output
printf 'time_s,hip_flexion_deg,knee_flexion_deg\n0,10,20\n0.01,nan,21\n0.02,11,22\n' >nan.csv
"$GAITDYN" tune nan.csv -o tuned.json
rc=$?
[ -e tuned.json ] && echo "output written"
exit $rc
