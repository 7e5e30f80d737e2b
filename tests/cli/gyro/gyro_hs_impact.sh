# SPDX-License-Identifier: GPL-3.0-or-later
# gaitdyn gyro --hs-impact on a Marpino walk (20180518_1) through
# examples/maps/marpino.json without its foot IMUs (events from the shanks):
# the shank accelerometers' impacts time the heel strikes. Only the heel
# strikes move (toe-offs and mid-swings stay), by less than the impact
# window's width; the stride times change. With the foot IMUs (the full map)
# the events still come from the shanks: the same heel strikes, the toe-offs
# moved halfway to the foot's (gdGaitSettings.to_foot). With
# --events-from foot they come from the feet: a note says the option had no
# effect, and the strides are those without it.
. "$SRCDIR/tests/cli/lib/marpino_shank.inc" # F, M, L, shank.json (exit 77 without the data)
set -e
"$GAITDYN" gyro -q --map shank.json "$F" -o a.csv --events a_ev.csv > a.txt 2> /dev/null
"$GAITDYN" gyro -q --hs-impact --map shank.json "$F" -o b.csv --events b_ev.csv > b.txt 2> /dev/null
grep "heel strikes:" b.txt
echo "without: $(grep -c 'heel strikes:' a.txt || true) heel-strike lines"
awk -F, -f "$L/hs_shift.awk" a_ev.csv b_ev.csv
cmp -s <(grep -v ',HS$' a_ev.csv) <(grep -v ',HS$' b_ev.csv) && echo "toe-offs and mid-swings unchanged"
paste -d, a.csv b.csv | awk -F, 'NR > 1 { n++; if ($5 != $25) d++ } END { printf "stride times: %d of %d differ\n", d, n }'
# the full map: the events from the shanks all the same, the toe-offs the
# mean of the knee's and the foot's (within the 0.15 s the foot's is sought in)
"$GAITDYN" gyro -q --hs-impact --map "$M" "$F" -o e.csv 2> /dev/null > /dev/null
cmp -s <(cut -d, -f1,2,4,5,10,11 b.csv) <(cut -d, -f1,2,4,5,10,11 e.csv) &&
  echo "with foot IMUs: heel strikes and stride times as without them"
paste -d, b.csv e.csv | awk -F, 'NR > 1 { d = $23 - $3; if (d < 0) d = -d; if (d > m) m = d; if (d > 0) k++ }
  END { printf "toe-offs: %d of %d moved, by at most %s\n", k, NR - 1, m <= 0.075 ? "75 ms" : m " s" }'
# events from the foot IMUs: the option has no effect
"$GAITDYN" gyro -q --events-from foot --map "$M" "$F" -o c.csv 2> /dev/null > /dev/null
"$GAITDYN" gyro -q --events-from foot --hs-impact --map "$M" "$F" -o d.csv 2> d.err > /dev/null
sed -n 's/^.*note: --hs-impact/--hs-impact/p' d.err
cmp -s c.csv d.csv && echo "events from the feet: strides as without --hs-impact"
