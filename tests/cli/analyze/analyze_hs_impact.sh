# SPDX-License-Identifier: GPL-3.0-or-later
# gaitdyn analyze --hs-impact on a Marpino walk (20180518_1) through
# examples/maps/marpino.json without its foot IMUs (events from the shanks):
# the heel strikes move by less than the impact window's width, toe-offs and
# mid-swings stay, the stride times change, summary.json names the legs, and
# the strides are those of gaitdyn gyro --hs-impact. With the foot IMUs (the
# full map) the same heel strikes (the toe-offs the mean of the knee's and the
# foot's); with --events-from foot a note says the option had no
# effect.
. "$SRCDIR/tests/cli/lib/marpino_shank.inc" # F, M, L, shank.json (exit 77 without the data)
set -e
"$GAITDYN" analyze -q --map shank.json "$F" -o a --no-report > /dev/null
"$GAITDYN" analyze -q --hs-impact --map shank.json "$F" -o b --no-report | grep "heel strikes:"
awk -F, -f "$L/hs_shift.awk" a/events.csv b/events.csv
cmp -s <(grep -v ',HS$' a/events.csv) <(grep -v ',HS$' b/events.csv) && echo "toe-offs and mid-swings unchanged"
paste -d, a/strides.csv b/strides.csv |
  awk -F, 'NR > 1 { n++; if ($5 != $18) d++ } END { printf "stride times: %d of %d differ\n", d, n }'
tr -d '\n\t ' < b/summary.json | grep -o '"hs_impact":{"legs":\[[^]]*\]'
"$GAITDYN" gyro -q --hs-impact --map shank.json "$F" -o g.csv > /dev/null
cmp -s <(cut -d, -f1-9 b/strides.csv) <(cut -d, -f1-9 g.csv) && echo "strides as gaitdyn gyro --hs-impact"
"$GAITDYN" analyze -q --hs-impact --map "$M" "$F" -o d --no-report > /dev/null
cmp -s <(cut -d, -f1,2,4,5 b/strides.csv) <(cut -d, -f1,2,4,5 d/strides.csv) &&
  echo "with foot IMUs: heel strikes and stride times as without them"
"$GAITDYN" analyze -q --events-from foot --hs-impact --map "$M" "$F" -o c --no-report 2>&1 > /dev/null |
  sed -n 's/^.*note: //p'
