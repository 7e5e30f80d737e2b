# SPDX-License-Identifier: GPL-3.0-or-later
# Bad inputs: a missing file, a CSV without leg angles, angles without units,
# an unsupported type; each a clear message, exit 1, and no results left.
"$GAITDYN" analyze -q missing.csv -o r1; echo "exit $?"

printf 'time_s,foo_m\n0,1\n0.01,2\n' > noangles.csv
"$GAITDYN" analyze -q noangles.csv -o r2; echo "exit $?"
printf 'time_s,thigh_angle,shank_angle\n0,1,2\n0.01,1,2\n' > nounits.csv
"$GAITDYN" analyze -q nounits.csv -o r3; echo "exit $?"
printf 'x' > walk.xyz
"$GAITDYN" analyze -q walk.xyz -o r4; echo "exit $?"
"$GAITDYN" analyze --cutoff abc; echo "exit $?"
ls -d r1 r2 r3 r4 2>/dev/null | wc -l
