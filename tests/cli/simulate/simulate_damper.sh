# SPDX-License-Identifier: GPL-3.0-or-later
# an orifice damper with the valve at 30 % only removes energy: the total
# energy never rises, ends lower, and damper power (torque x knee rate) <= 0
set -e
"$GAITDYN" simulate --preset paper --thigh-deg 30 --shank-deg -10 --shank-rate-dps 200 \
  --duration 1 --rate 200 --damper orifice --valve 0.3 -o traj.csv
grep -q '^# damper: orifice' traj.csv
grep -v '^#' traj.csv | awk -F, '
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { e = $c["kinetic_energy_J"] + $c["potential_energy_J"]; if (NR == 2) e0 = e
    if (NR > 2 && e > prev + 1e-9) rises++
    w = $c["thigh_velocity_rad_s"] + $c["shank_velocity_rad_s"]
    if ($c["damper_torque_Nm"] * w > 0) pos++
    prev = e }
  END { printf "energy %.4f J -> %.4f J, rises %d, positive damper power %d\n", e0, prev, rises, pos
        if (rises || pos || !(prev < 0.9 * e0)) exit 1 }'
