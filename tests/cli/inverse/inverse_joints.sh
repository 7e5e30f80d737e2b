# SPDX-License-Identifier: GPL-3.0-or-later
# the same motion given as thigh/shank angles and as hip/knee flexion with a
# 3° pelvis tilt gives the same torques; a JSON model file is accepted and
# recorded; filtered (6 Hz, default) torques stay within 3 % of the peak of
# the unfiltered ones away from the ends
set -e
gen="$(dirname "$0")/inverse_gen.awk"
cat > leg.json <<'J'
{"name": "test leg", "thigh": {"mass_kg": 8.0, "length_m": 0.42, "com_from_proximal_m": 0.18,
 "inertia_about_com_kgm2": 0.14}, "shank": {"mass_kg": 3.5, "length_m": 0.43,
 "com_from_proximal_m": 0.25, "inertia_about_com_kgm2": 0.06}}
J
awk -v mode=thigh -f "$gen" > a.csv
awk -v mode=joints -f "$gen" > b.csv
"$GAITDYN" inverse --model leg.json a.csv --cutoff 0 -o a_out.csv
"$GAITDYN" inverse --model leg.json b.csv --cutoff 0 -o b_out.csv
"$GAITDYN" inverse --model leg.json a.csv -o f_out.csv
grep -q '^# model: json (test leg)' a_out.csv
paste -d, <(grep -v '^#' a_out.csv) <(grep -v '^#' b_out.csv) <(grep -v '^#' f_out.csv) | awk -F, '
  NR == 1 { nc = NF / 3; for (i = 1; i <= nc; i++) c[$i] = i; next }
  { for (j = 0; j < 2; j++) { col = j ? c["knee_torque_Nm"] : c["hip_torque_Nm"]
      d = $col - $(col + nc); if (d < 0) d = -d; if (d > wj) wj = d
      p = $col; if (p < 0) p = -p; if (p > peak) peak = p
      if (NR > 12 && NR < 192) { f = $col - $(col + 2 * nc); if (f < 0) f = -f; if (f > wf) wf = f } } n++ }
  END { printf "samples %d, joints vs segments %.3g N·m, filtered vs raw %.3g of peak %.3g N·m\n", n, wj, wf, peak
        if (n != 201 || wj > 1e-6 || wf > 0.03 * peak) exit 1 }'
