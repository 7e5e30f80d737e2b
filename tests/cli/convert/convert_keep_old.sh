# SPDX-License-Identifier: GPL-3.0-or-later
# a failed conversion leaves an existing output file untouched
printf 'old content\n' > out.csv
printf 'time_s,a\n0,1\n0,2\n' > in.csv
"$GAITDYN" convert in.csv -o out.csv && exit 1
[ "$(cat out.csv)" = "old content" ] || { echo "output file was changed"; exit 1; }
ls -a | grep -q '\.tmp\.' && { echo "temporary file left"; exit 1; }
exit 0
