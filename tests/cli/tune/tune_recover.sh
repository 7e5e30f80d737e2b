# SPDX-License-Identifier: GPL-3.0-or-later
# a passive swing of gaitdyn swing at a known opening is tuned back to it (within 1 %), and the
# controller section is accepted by gaitdyn swing --controller and gaitdyn control as it is
"$GAITDYN" swing --type passive --valve 0.3 -o swing.csv >/dev/null 2>&1 || exit 1
"$GAITDYN" tune swing.csv -o tuned.json --controller-out ctrl.json || exit 1
u=$(sed -n 's/^  "valve_opening": \([0-9.]*\),$/\1/p' tuned.json)
awk -v u="$u" 'BEGIN { e = u / 0.3 - 1; printf "recovered %s (%+.3f %%)\n", u, 100 * e; exit !(e < 0.01 && e > -0.01) }' || exit 1
# the controller section of tuned.json, cut out as it stands, is the file --controller-out wrote
awk '/^  "controller": \{/ { on = 1; print "{"; next } on && /^  \}/ { print "}"; exit } on { sub(/^  /, ""); print }' \
  tuned.json >section.json
cmp -s section.json ctrl.json || { echo "controller section differs from --controller-out"; diff section.json ctrl.json; exit 1; }
"$GAITDYN" swing --controller section.json --valve "$u" >/dev/null || exit 1
"$GAITDYN" swing --controller ctrl.json --valve "$u" | grep '^controller:' || exit 1
"$GAITDYN" control --controller ctrl.json swing.csv -o cmd.csv || exit 1
echo "control rows $(grep -vc '^#' cmd.csv)"
