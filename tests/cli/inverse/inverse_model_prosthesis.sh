# SPDX-License-Identifier: GPL-3.0-or-later
# [model] with a prosthetic shank: pylon 1.2 kg (com 0.15 m from the knee) + foot
# 0.6 kg 0.04 m below a 0.42 m pylon lump to 1.8 kg with com 0.25333 m; a straight
# leg held at 30° then needs knee torque −m2 a2 g sin 30° = −2.2369 N·m
set -e
awk 'BEGIN { print "time_s,thigh_angle_deg,shank_angle_deg"; for (i = 0; i < 20; i++) printf "%.2f,30,-30\n", i / 100 }' > still.csv
"$GAITDYN" inverse still.csv --cutoff 0 --prosthesis-mass 1.2 --prosthesis-length 0.42 \
  --prosthesis-com 0.15 --prosthesis-inertia 0.012 --foot-mass 0.6 --foot-com-below-ankle 0.04 \
  --foot-inertia 0.0015 -o out.csv
grep -q '^# model_source: winter2009+prosthesis' out.csv
grep -v '^#' out.csv | awk -F, '
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { k = $c["knee_torque_Nm"] + 1.8 * ((1.2 * 0.15 + 0.6 * 0.46) / 1.8) * 9.81 * 0.5; if (k < 0) k = -k; if (k > w) w = k; n++ }
  END { printf "prosthesis: %d samples, knee torque error %.3g N·m\n", n, w; if (n != 20 || w > 1e-6) exit 1 }'
