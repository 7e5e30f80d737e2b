# SPDX-License-Identifier: GPL-3.0-or-later
# undamped passive swing of the paper preset: 601 samples, total energy
# (kinetic + potential columns) constant to 1e-8 relative, knee = thigh + shank
set -e
"$GAITDYN" simulate --preset paper --thigh-deg 30 --shank-deg -10 --duration 0.6 -o traj.csv
grep -q '^# model: paper' traj.csv
grep -q '^time_s,thigh_angle_rad,shank_angle_rad,knee_angle_rad,knee_flexion_deg,' traj.csv
grep -v '^#' traj.csv | awk -F, '
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { e = $c["kinetic_energy_J"] + $c["potential_energy_J"]; if (NR == 2) e0 = e
    d = (e - e0) / e0; if (d < 0) d = -d; if (d > worst) worst = d
    k = $c["thigh_angle_rad"] + $c["shank_angle_rad"] - $c["knee_angle_rad"]; if (k < 0) k = -k
    if (k > kw) kw = k; n++; last = $c["time_s"] }
  END { printf "samples %d, last time %s s, energy drift %.3g, knee identity %.3g\n", n, last, worst, kw
        if (n != 601 || last != 0.6 || worst > 1e-8 || kw > 1e-15) exit 1 }'
