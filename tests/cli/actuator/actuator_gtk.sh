# SPDX-License-Identifier: GPL-3.0-or-later
# knee demand of a recorded trial (GTK subject 7 moments, N·m/kg x 67.2 kg), whole strides
[ -d "$DATA/gtk-leg2d-treadmill-subject7" ] || exit 77
"$GAITDYN" actuator --mass 67.2 "$DATA/gtk-leg2d-treadmill-subject7/refresults.csv" \
  --hs 7.2003,8.4036,9.5917 --to 7.9858,9.1731 --speeds 1.2 -o gtk.json || exit 1
grep -q '"n_windows":	2' gtk.json || { echo "expected 2 strides"; exit 1; }
"$GAITDYN" actuator --joint hip --window swing --mass 67.2 "$DATA/gtk-leg2d-treadmill-subject7/refresults.csv" \
  --hs 7.2003,8.4036,9.5917 --to 7.9858,9.1731 -o hip.json || exit 1
