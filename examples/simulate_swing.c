/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Smallest complete use of the real-time dynamics core: the paper's leg
 * released with the hip flexed 30° and the knee bent 20°, braked by the
 * default orifice damper at 40 % valve opening, stepped with the fixed-step
 * RK4 of the per-sample core at 1 kHz (no heap), printed every 20 ms as CSV.
 *
 *   ./simulate_swing > swing.csv
 */
#include <stdio.h>

#include "gaitdyn/gaitdyn.h"

int main(void) {
  /* the model: the paper preset with the default damper */
  gdModel m;
  char err[256];
  if (gd_model_preset(&m, "paper", err, sizeof err) != GD_OK) {
    fprintf(stderr, "simulate_swing: %s\n", err);
    return 1;
  }
  m.damper = gd_damper_default;
  if (gd_model_finalize(&m, err, sizeof err) != GD_OK) {
    fprintf(stderr, "simulate_swing: %s\n", err);
    return 1;
  }

  /* the state: thigh 30° forward, shank 10° forward (knee flexion 20°) */
  gdData d;
  gd_data_init(&d);
  d.q[0] = 30.0 * 3.14159265358979 / 180.0;
  d.q[1] = -10.0 * 3.14159265358979 / 180.0;
  d.valve = 0.4;

  /* 1 s at 1 kHz */
  printf("time_s,knee_flexion_deg,thigh_angle_deg,damper_torque_Nm,energy_J\n");
  for (int k = 0; k <= 1000; k++) {
    if (k % 20 == 0) {
      double e[2];
      gd_energy(&m, &d, e);
      gd_passive(&m, &d);
      printf("%.3f,%.3f,%.3f,%.4f,%.5f\n", d.time, (d.q[0] + d.q[1]) * 180 / 3.14159265358979,
             d.q[0] * 180 / 3.14159265358979, d.tau_damper, e[0] + e[1]);
    }
    const gdStatus st = gd_integrate_rk4(&m, &d, 1e-3);
    if (st != GD_OK) {
      fprintf(stderr, "simulate_swing: step %ld: %s\n", d.index, gd_status_str(st));
      return 1;
    }
  }
  return 0;
}
