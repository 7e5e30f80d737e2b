# SPDX-License-Identifier: GPL-3.0-or-later
# inverse_gen.awk: a synthetic swing-like trial for the inverse CLI tests.
# awk -v mode=thigh|joints -v n=N -v hz=HZ -f inverse_gen.awk
# thigh: time_s, thigh_angle_deg, shank_angle_deg; joints: time_s,
# hip_flexion_deg, knee_flexion_deg, pelvis_tilt_deg (same motion, tilt 3°).
BEGIN {
  pi = atan2(0, -1); if (n == 0) n = 201; if (hz == 0) hz = 100
  if (mode == "joints") print "time_s,hip_flexion_deg,knee_flexion_deg,pelvis_tilt_deg"
  else print "time_s,thigh_angle_deg,shank_angle_deg"
  for (i = 0; i < n; i++) {
    t = i / hz
    th = 10 + 20 * sin(2 * pi * 0.9 * t); sh = 30 + 25 * sin(2 * pi * 1.3 * t + 0.4)
    if (mode == "joints") printf "%.6f,%.12g,%.12g,%.12g\n", t, th - 3, th + sh, 3
    else printf "%.6f,%.12g,%.12g\n", t, th, sh
  }
}
