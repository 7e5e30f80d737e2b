# SPDX-License-Identifier: GPL-3.0-or-later
# --threads: the CSV parsed by 1, 3 or the default number of threads gives the same
# strides, events and summary, byte for byte
set -e
G=$(dirname "$0")/../lib/gyro_gen.awk
awk -v dur=120 -v stand=3 -f "$G" > walk.csv
for t in 1 3 default; do
  opt="--threads $t"; [ "$t" = default ] && opt=
  $GAITDYN gyro walk.csv -o "s_$t.csv" --events "e_$t.csv" --json "j_$t.json" --height 1.75 $opt > "o_$t.txt"
done
for t in 3 default; do
  cmp s_1.csv "s_$t.csv" && cmp e_1.csv "e_$t.csv" && cmp j_1.json "j_$t.json" && cmp o_1.txt "o_$t.txt"
done
echo "strides $(($(wc -l < s_1.csv) - 1)), identical with 1, 3 and the default threads"
