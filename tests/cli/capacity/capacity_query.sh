# SPDX-License-Identifier: GPL-3.0-or-later
# Anderson 2007 table test values through the query form (young male 75 kg,
# 1.75 m): peak isometric knee extension 209.9 N·m at 64.9 deg, knee flexion
# 112.0 N·m at 29.9 deg (active part; the passive part adds 0.59 N·m), a
# concentric speed lowers it, an angle outside the cosine gives 0 active
"$GAITDYN" capacity --joint knee --direction extension --angle-deg 64.9 --velocity-rad-s 0 || exit 1
"$GAITDYN" capacity --sex m --age-group 18-25 --mass 75 --height 1.75 --joint knee --direction flexion \
  --angle-deg 29.9 --velocity-rad-s 0 || exit 1
# f(C4) = 0.75 for knee extension (C4 = 1.517 rad/s)
"$GAITDYN" capacity --joint knee --direction extension --angle-deg=64.9 --velocity-rad-s=1.517 || exit 1
"$GAITDYN" capacity --joint ankle --direction extension --angle-deg 23.4 --velocity-rad-s 0 || exit 1
"$GAITDYN" capacity --joint knee --direction extension --angle-deg 170 --velocity-rad-s 0 --sex f --age-group 65+ || exit 1
"$GAITDYN" capacity --joint hip --direction extension --angle-deg 170 --velocity-rad-s 0 || exit 1
