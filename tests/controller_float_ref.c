/* SPDX-License-Identifier: GPL-3.0-or-later */
/* double-precision reference half of tests/test_controller_float.c: runs
 * the library's (double) controller over plain input arrays. Compiled
 * without GD_USE_SINGLE, linked with gaitdyn_static. */
#include <string.h>

#include "controller_float_ref.h"
#include "gaitdyn/core/control.h"

void ctrl_ref_run(int type, int set_b, int n, const double* in, double* knee, double* hip,
                  double* ankle, int* state) {
  gdCtrlSettings s = gd_ctrl_default_settings;
  s.type = type;
  if (set_b) s.imp = gd_imp_set_b;
  gdController c;
  gdCtrlCommand o;
  gd_ctrl_init(&c, &s);
  for (int i = 0; i < n; i++) {
    const double* x = in + CTRL_REF_NIN * i;
    gdCtrlSample smp;
    memset(&smp, 0, sizeof smp);
    smp.thigh_angle = x[0];
    smp.thigh_rate = x[1];
    smp.knee_angle = x[2];
    smp.knee_rate = x[3];
    smp.ankle_angle = x[4];
    smp.ankle_rate = x[5];
    smp.load = x[6];
    smp.knee_ref = x[7];
    gd_ctrl_step(&c, &smp, &o);
    knee[i] = o.knee_torque;
    hip[i] = o.hip_torque;
    ankle[i] = o.ankle_torque;
    state[i] = o.state;
  }
}
