# SPDX-License-Identifier: GPL-3.0-or-later
# Synthetic two-leg thigh+shank gyroscope recording for the gyro CLI tests.
# Variables (awk -v): rate (Hz, 100), dur (s, 30), stand (s of standing at
# the start, 0), T (stride time, s, 1.1), unit ("dps" or "rad_s"),
# legs ("both" | "right"), thigh (1/0), jitter (uneven time stamps, s, 0),
# bias (deg/s on every axis, 0), turn_at (s; 0 = none: from then on the
# shanks also turn about their long axis by 45 deg per stride).
# Shank forward rate per stride phase p (HS at p = 0, TO at p = 0.6): a
# stance plateau with dips after HS and before TO, a half-sine swing peak.
function shank(p,   w) {
  if (p < 0.6) w = -0.9 - 1.2 * exp(-((p - 0.03) / 0.02)^2) - 1.8 * exp(-((p - 0.57) / 0.03)^2)
  else w = 5.0 * sin(3.14159265 * (p - 0.6) / 0.4) - 0.5
  return w - smean
}
# thigh: extends in stance, flexes in swing (positive from ~55 % of the stride)
function thighr(p) { return 1.4 * sin(2 * 3.14159265 * (p - 0.55)) }
function frac(x) { return x - int(x) }
BEGIN {
  if (rate == "") rate = 100; if (dur == "") dur = 30; if (stand == "") stand = 0
  if (T == "") T = 1.1; if (unit == "") unit = "dps"; if (legs == "") legs = "both"
  if (thigh == "") thigh = 1; if (jitter == "") jitter = 0; if (bias == "") bias = 0
  if (turn_at == "") turn_at = 0
  f = (unit == "dps") ? 57.29578 : 1.0
  # the rate of a periodic rotation has zero mean over a stride
  smean = 0; acc = 0; for (q = 0; q < 20000; q++) acc += shank((q + 0.5) / 20000) / 20000; smean = acc
  srand(7)
  hdr = "time_s"
  nl = (legs == "both") ? 2 : 1
  split("right left", side, " ")
  for (l = 1; l <= nl; l++) {
    if (thigh) hdr = hdr "," side[l] "_thigh_gyr_x_" unit "," side[l] "_thigh_gyr_y_" unit "," side[l] "_thigh_gyr_z_" unit
    hdr = hdr "," side[l] "_shank_gyr_x_" unit "," side[l] "_shank_gyr_y_" unit "," side[l] "_shank_gyr_z_" unit
  }
  print hdr
  n = int(dur * rate)
  for (i = 0; i < n; i++) {
    t = i / rate
    ts = t + (jitter > 0 && i > 0 && i < n - 1 ? jitter * (rand() - 0.5) : 0)
    line = sprintf("%.5f", ts)
    for (l = 1; l <= nl; l++) {
      walk = (t >= stand)
      p = frac((t - stand) / T + (l == 2 ? 0.5 : 0) + 10)
      ws = walk ? shank(p) : 0; wt = walk ? thighr(p) : 0
      # out-of-plane: ab/adduction and axial rates at the stride frequency
      oa = walk ? 0.35 * sin(2 * 3.14159265 * p + 0.3) : 0
      ox = walk ? 0.5 * sin(2 * 3.14159265 * p + 1.2) : 0
      yaw = (turn_at > 0 && t >= turn_at) ? 0.785 / T : 0
      n1 = 0.01 * (rand() - 0.5); n2 = 0.01 * (rand() - 0.5); n3 = 0.01 * (rand() - 0.5)
      b = bias / 57.29578
      if (thigh) {
        # thigh sensor: sagittal axis on sensor y (flipped), x and z out of plane
        line = line sprintf(",%.4f,%.4f,%.4f", f * (oa + n1 + b), f * (-wt + n2 + b), f * (0.3 * ox + n3 + b))
      }
      # shank sensor turned: sagittal axis (0.6, 0, 0.8), long axis (0, 1, 0)
      sx = 0.6 * ws - 0.8 * oa; sz = 0.8 * ws + 0.6 * oa; sy = ox + yaw
      line = line sprintf(",%.4f,%.4f,%.4f", f * (sx + n1 + b), f * (sy + n2 + b), f * (sz + n3 + b))
    }
    print line
  }
}
