# SPDX-License-Identifier: GPL-3.0-or-later
# An OpenSim IK file has no strides of its own (its 1.2 s hold no complete
# detected gait cycle); with --grf its ExternalLoads forces give stance and
# swing: right heel strikes 0.618 and 1.853 s, left 1.246 and 2.460 s
# (vertical force over 20 N). No markers: the moments stay the two-link ones
# and summary.json says why.
D="$DATA/opensim-gait2354-subject01"
[ -d "$D" ] || { echo "no shared data"; exit 77; }
"$GAITDYN" analyze -q "$D/OutputReference/subject01_walk1_ik.mot" --grf "$D/subject01_walk1_grf.xml" \
  --mass 72.6 --height 1.80 -o res || exit 1
cut -d, -f1-4 res/strides.csv
grep -c 'the strides come from the forces' res/summary.json | sed 's/^/note: /'
