# SPDX-License-Identifier: GPL-3.0-or-later
# stiff toe-off (knee flexing at 1 rad/s): the passive knee scrapes, the paper controller clears
"$GAITDYN" swing --preset winter75 --type passive --knee-rate0 1 > passive.txt || exit 1
"$GAITDYN" swing --preset winter75 --type paper --k-flex 13 --knee-rate0 1 > paper.txt || exit 1
grep -q 'FOOT SCRAPES' passive.txt || { echo "passive swing should scrape"; cat passive.txt; exit 1; }
grep -q 'FOOT SCRAPES' paper.txt && { echo "paper controller should clear"; cat paper.txt; exit 1; }
# clearance grows with the flexion gain
prev=-1000
for k in 0 5 10 20; do
  c=$("$GAITDYN" swing --preset winter75 --k-flex $k --knee-rate0 1 | sed -n 's/^min_toe_clearance_mm: \([-0-9.]*\).*/\1/p')
  awk -v a="$c" -v b="$prev" 'BEGIN { exit !(a >= b - 0.1) }' || { echo "k=$k: $c mm < $prev mm"; exit 1; }
  echo "k_flex $k: $c mm"
  prev=$c
done
