# SPDX-License-Identifier: GPL-3.0-or-later
# usage errors exit 2 with a message naming the option
"$GAITDYN" capacity --joint knee --direction sideways --angle-deg 10 --velocity-rad-s 0 && exit 1
"$GAITDYN" capacity --joint knee --direction flexion --angle-deg ten --velocity-rad-s 0 && exit 1
"$GAITDYN" capacity --joint knee --direction flexion --angle-deg 10 && exit 1
"$GAITDYN" capacity --age-group 30-40 --joint knee --direction flexion --angle-deg 10 --velocity-rad-s 0 && exit 1
"$GAITDYN" capacity --help | head -n 1
"$GAITDYN" capacity --sex x --joint knee --direction flexion --angle-deg 10 --velocity-rad-s 0
