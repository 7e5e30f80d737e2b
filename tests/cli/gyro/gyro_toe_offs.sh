# SPDX-License-Identifier: GPL-3.0-or-later
# gaitdyn gyro --toe-offs on a Marpino walk (20180518_1) through examples/maps/marpino.json (thigh,
# shank and foot IMUs on each leg; events from the shanks): every choice keeps the heel strikes
# and mid-swings; auto (the default) is the mean of the knee's and the foot's toe-offs, so each
# lies halfway between the knee-only and foot-only ones; knee gives the toe-offs of the map
# without its feet, shank those of that map with --toe-offs shank (the pre-swing valleys);
# summary.json names the marker per leg; gaitdyn analyze --toe-offs gives gaitdyn gyro's events.
. "$SRCDIR/tests/cli/lib/marpino_shank.inc" # F, M, L, shank.json (exit 77 without the data)
set -e
for c in auto knee foot shank; do
  "$GAITDYN" gyro -q --toe-offs $c --map "$M" "$F" -o $c.csv --events $c.ev > $c.txt 2> /dev/null
done
"$GAITDYN" gyro -q --map "$M" "$F" -o default.csv --events default.ev > /dev/null 2>&1
cmp -s default.ev auto.ev && echo "auto is the default"
"$GAITDYN" gyro -q --toe-offs knee --map "$M" "$F" -o k.csv --json k.json > /dev/null 2>&1
tr -d '\t\n' < k.json | grep -o '"toe_offs":"[^"]*"' | uniq -c | sed 's/^ *//' # summary.json, per leg
grep "toe-offs" auto.txt knee.txt foot.txt shank.txt | sed 's/^\([a-z]*\)\.txt:/\1:/'
for c in knee foot shank; do
  cmp -s <(grep -v ',TO$' auto.ev) <(grep -v ',TO$' $c.ev) && echo "$c: heel strikes and mid-swings as auto"
done
paste -d, <(grep ',TO$' auto.ev) <(grep ',TO$' knee.ev) <(grep ',TO$' foot.ev) |
  awk -F, '{ n++; d = $1 - ($4 + $7) / 2; if (d < 0) d = -d; if (d < 1e-4) k++; if ($4 != $7) m++ }
    END { printf "auto: %d of %d toe-offs halfway between knee and foot (%d where they differ)\n", k, n, m }'
"$GAITDYN" gyro -q --map shank.json "$F" -o nf.csv --events nf.ev > /dev/null 2>&1
"$GAITDYN" gyro -q --toe-offs shank --map shank.json "$F" -o nfs.csv --events nfs.ev > /dev/null 2>&1
cmp -s knee.ev nf.ev && echo "knee: the events of the map without feet"
cmp -s shank.ev nfs.ev && echo "shank: the events of the map without feet, --toe-offs shank"
cmp -s knee.ev shank.ev || echo "knee and shank differ"
"$GAITDYN" analyze -q --no-report --toe-offs foot --map "$M" "$F" -o a > /dev/null 2>&1
cmp -s <(cut -d, -f1-4 a/strides.csv) <(cut -d, -f1-4 foot.csv) && echo "analyze --toe-offs foot: gyro's strides"
