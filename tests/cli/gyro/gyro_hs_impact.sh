# SPDX-License-Identifier: GPL-3.0-or-later
# gaitdyn gyro --hs-impact on a Marpino walk (20180518_1) through
# examples/maps/marpino.json without its foot IMUs (events from the shanks):
# the shank accelerometers' impacts time the heel strikes. Only the heel
# strikes move (toe-offs and mid-swings stay), by less than the impact
# window's width; the stride times change. With the foot IMUs (the full map)
# the events still come from the shanks: the same strides. With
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
# the full map: the events from the shanks all the same
"$GAITDYN" gyro -q --hs-impact --map "$M" "$F" -o e.csv 2> /dev/null > /dev/null
cmp -s b.csv e.csv && echo "with foot IMUs: strides as without them"
# events from the foot IMUs: the option has no effect
"$GAITDYN" gyro -q --events-from foot --map "$M" "$F" -o c.csv 2> /dev/null > /dev/null
"$GAITDYN" gyro -q --events-from foot --hs-impact --map "$M" "$F" -o d.csv 2> d.err > /dev/null
sed -n 's/^.*note: --hs-impact/--hs-impact/p' d.err
cmp -s c.csv d.csv && echo "events from the feet: strides as without --hs-impact"
