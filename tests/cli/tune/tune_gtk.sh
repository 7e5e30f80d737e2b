# SPDX-License-Identifier: GPL-3.0-or-later
# GTK subject 7 (markers, treadmill) with a documented prosthesis (docs/tune.md §5.1), swings at
# its force plate's events: the valve opens fully and the passive knee still flexes too little
[ -f "$DATA/gtk-leg2d-treadmill-subject7/rawdata.txt" ] || exit 77
"$GAITDYN" tune --prosthesis-mass 1.5 --prosthesis-length 0.43 --prosthesis-com 0.12 \
  --prosthesis-inertia 0.01 --foot-mass 0.6 --foot-com-below-ankle 0.03 --foot-inertia 0.002 \
  "$DATA/gtk-leg2d-treadmill-subject7/rawdata.txt" --to 7.97,9.16 --hs 8.42,9.61 \
  -o tuned.json --plot . || exit 1
[ -s tune_swing1.png ] && [ -s tune_swing2.png ] && echo "figures written"
