/* SPDX-License-Identifier: GPL-3.0-or-later */
/* single-precision build of the controller (src/core/controller.c and
 * src/core/pdtrack.c compiled with -DGD_USE_SINGLE into this executable, with the
 * public names renamed gdf_* so the double library can be linked too)
 * against the double build, over synthetic gait cycles.
 *
 * Documented tolerance (docs/controller.md): the state sequences agree except
 * within one sample of a transition whose guard is within float rounding of
 * its threshold, and where the states agree the commands differ by at most
 * 1e-3 N·m + 1e-4·|τ| (float has 24 bits: ~6e-8 relative per operation; the
 * leg geometry's atan2/sqrt and the cubic impedance terms amplify it). */
#ifndef GD_USE_SINGLE
#error "test_controller_float must be compiled with GD_USE_SINGLE"
#endif
#include <math.h>
#include <string.h>

#include "controller_float_ref.h"
#include "gaitdyn/core/control.h"
#include "test.h"

#define N 3000 /* 3 s at 1 kHz: three gait cycles */

/* synthetic walking at 1 s cycles: stance 0-0.6 s loaded, swing 0.6-1.0 s */
static void make_inputs(double* in) {
  const double pi = 3.14159265358979;
  for (int i = 0; i < N; i++) {
    double t = i * 1e-3, ph = fmod(t, 1.0), w = 2 * pi;
    double* x = in + CTRL_REF_NIN * i;
    /* thigh: ±25° sinusoid; knee: stance bump 15°, swing peak 60° */
    x[0] = 0.44 * sin(w * t) * 0.9;
    x[1] = 0.44 * 0.9 * w * cos(w * t);
    double k = 0.1 + 0.15 * sin(pi * ph / 0.6) * (ph < 0.6);
    double kd = (ph < 0.6) ? 0.15 * pi / 0.6 * cos(pi * ph / 0.6) : 0.0;
    if (ph >= 0.5) {
      double u = (ph - 0.5) / 0.5;
      k += 0.95 * sin(pi * u);
      kd += 0.95 * pi / 0.5 * cos(pi * u);
    }
    x[2] = k;
    x[3] = kd;
    x[4] = 0.2 * sin(w * t + 1.0);
    x[5] = 0.2 * w * cos(w * t + 1.0);
    x[6] = ph < 0.6 ? 700.0 * sin(pi * ph / 0.6) + 50.0 : 0.0;
    x[7] = 0.5 + 0.4 * sin(w * t);
  }
}

static double in_buf[N * CTRL_REF_NIN];
static double knee_d[N], hip_d[N], ankle_d[N];
static int state_d[N];

/* run one type in float and compare with double */
static void compare(int type, int set_b, const char* name) {
  ctrl_ref_run(type, set_b, N, in_buf, knee_d, hip_d, ankle_d, state_d);
  gdCtrlSettings s = gd_ctrl_default_settings;
  s.type = type;
  if (set_b) s.imp = gd_imp_set_b;
  gdController c;
  gdCtrlCommand o;
  GD_CHECK_EQ_INT(gd_ctrl_init(&c, &s), GD_OK);
  int mismatch = 0, transitions = 0;
  double worst = 0, peak = 0;
  for (int i = 0; i < N; i++) {
    const double* x = in_buf + CTRL_REF_NIN * i;
    gdCtrlSample smp;
    memset(&smp, 0, sizeof smp);
    smp.thigh_angle = (float)x[0];
    smp.thigh_rate = (float)x[1];
    smp.knee_angle = (float)x[2];
    smp.knee_rate = (float)x[3];
    smp.ankle_angle = (float)x[4];
    smp.ankle_rate = (float)x[5];
    smp.load = (float)x[6];
    smp.knee_ref = (float)x[7];
    GD_CHECK_EQ_INT(gd_ctrl_step(&c, &smp, &o), GD_OK);
    transitions += i > 0 && state_d[i] != state_d[i - 1];
    if (o.state != state_d[i]) {
      mismatch++;
      continue;
    }
    double e[3] = {fabs(o.knee_torque - knee_d[i]), fabs(o.hip_torque - hip_d[i]),
                   fabs(o.ankle_torque - ankle_d[i])};
    double r[3] = {fabs(knee_d[i]), fabs(hip_d[i]), fabs(ankle_d[i])};
    for (int j = 0; j < 3; j++) {
      double excess = e[j] - (1e-3 + 1e-4 * r[j]);
      if (e[j] > worst) worst = e[j];
      if (r[j] > peak) peak = r[j];
      GD_CHECK_MSG(excess <= 0, "%s sample %d output %d: float %g vs double %g", name, i, j,
                   j == 0 ? (double)o.knee_torque : j == 1 ? (double)o.hip_torque : (double)o.ankle_torque,
                   j == 0 ? knee_d[i] : j == 1 ? hip_d[i] : ankle_d[i]);
    }
  }
  printf("%-12s transitions %3d, state mismatches %d, worst |Δτ| %.3g N·m (peak |τ| %.1f N·m)\n",
         name, transitions, mismatch, worst, peak);
  /* at most one shifted sample per transition */
  GD_CHECK(mismatch <= transitions);
  GD_CHECK(type == GD_CTRL_PASSIVE || transitions > 0 || type == GD_CTRL_PD);
}

int main(void) {
  GD_CHECK(sizeof(gdReal) == 4);
  make_inputs(in_buf);
  compare(GD_CTRL_PASSIVE, 0, "passive");
  compare(GD_CTRL_PAPER, 0, "paper");
  compare(GD_CTRL_GEYER, 0, "geyer");
  compare(GD_CTRL_IMPEDANCE, 0, "impedance A");
  compare(GD_CTRL_IMPEDANCE, 1, "impedance B");
  compare(GD_CTRL_PD, 0, "pd");
  printf("sizeof(gdController) float = %zu bytes\n", sizeof(gdController));
  return gd_test_result();
}
