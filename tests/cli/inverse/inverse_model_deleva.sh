# SPDX-License-Identifier: GPL-3.0-or-later
# [model] from anthropometry: de Leva (female) and measured lengths are recorded in
# the output; a longer measured shank with the same body raises the static knee torque
set -e
awk 'BEGIN { print "time_s,hip_flexion_rad,knee_flexion_rad"; for (i = 0; i < 20; i++) printf "%.2f,0.5,0\n", i / 100 }' > still.csv
"$GAITDYN" inverse --mass 60 --height 1.65 --sex f --anthro deleva still.csv --cutoff 0 -o a.csv
"$GAITDYN" inverse --mass 60 --height 1.65 --sex f --anthro deleva --shank-length 0.45 still.csv --cutoff 0 -o b.csv
grep -q '^# model_source: deleva1996$' a.csv
grep -q '^# model: deleva1996 (deleva1996 60 kg 1.65 m female)' a.csv
grep -q '^# model_source: deleva1996+measured' b.csv
ka=$(grep -v '^#' a.csv | awk -F, 'NR == 2 { print $11 }')
kb=$(grep -v '^#' b.csv | awk -F, 'NR == 2 { print $11 }')
echo "knee torque: table shank $ka N·m, 0.45 m shank $kb N·m"
awk -v a="$ka" -v b="$kb" 'BEGIN { if (!(a < 0 && b < a)) exit 1 }'
