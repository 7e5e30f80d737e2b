# SPDX-License-Identifier: GPL-3.0-or-later
# real data: the impedance controller (set B) over the GTK treadmill trial (thigh GTRO->LEK,
# shank LEK->LM markers, force-plate load), 100 Hz recording run at 500 Hz
[ -f "$DATA/gtk-leg2d-treadmill-subject7/rawdata.txt" ] || exit 77
awk -f "$(dirname "$0")/gtk_leg_angles.awk" "$DATA/gtk-leg2d-treadmill-subject7/rawdata.txt" > sensors.csv
printf '{"type": "impedance", "impedance": "B", "sample_rate_hz": 500, "body_weight_N": 659.2}\n' > imp.json
"$GAITDYN" control --mass 67.2 --height 1.75 --controller imp.json sensors.csv -o cmd.csv || exit 1
# the FSM visits all four states
for s in 8 9 10 11; do
  grep -v '^#' cmd.csv | cut -d, -f5 | grep -qx "$s" || { echo "state $s never visited"; exit 1; }
done
printf '{"type": "paper", "sample_rate_hz": 1000, "body_weight_N": 659.2}\n' > paper.json
"$GAITDYN" control --mass 67.2 --height 1.75 --controller paper.json sensors.csv -o paper.csv || exit 1
# the two complete healthy swings (7.99-8.41 s, 9.18-9.60 s) need no active flexion: no
# sample in state 2 (active) there, and phase 3 (extend) is reached before each heel strike
grep -v '^#' paper.csv | awk -F, 'NR > 1 && $1 > 7.9 && $1 < 9.7 { if ($5 == 2) a++; if ($5 == 3) e++ }
  END { printf "GTK swings: %d active samples, %d extend samples\n", a, e; exit !(a == 0 && e > 100) }'
