/* SPDX-License-Identifier: MIT */
/* embedded_ctrl: the knee controller as firmware would run it.
 *
 * Everything lives in static memory: the settings are `const` (they can sit
 * in flash), the controller state is a plain struct (sizeof(gdController)
 * bytes of RAM), and the 1 kHz loop calls gd_ctrl_step once per sample, with
 * no heap, no I/O and constant cost. The core needs only libm, so this
 * builds for a microcontroller with a single-precision FPU (GD_USE_SINGLE):
 * embedded/ links it into a bare-metal Cortex-M4F image, run in QEMU
 * (docs/embedded.md); examples/CMakeLists.txt builds it on the host in float
 * (embedded_ctrl_float, against gaitdyn_core_float) and in double against the
 * library. main() below feeds a synthetic swing in place of the sensor
 * interrupt and prints the commands every 20 ms. */
#include <math.h>
#ifdef GD_BARE_METAL /* the bare-metal image: embedded/'s semihosting console */
#include "semihost.h"
#define printf console_printf
#else
#include <stdio.h>
#endif

#include "gaitdyn/core/control.h"

/* the settings, fixed at build time: the paper's swing controller at 1 kHz
 * for a 0.45 m thigh and 0.43 m shank, torque limited to 40 N·m */
static const gdCtrlSettings settings = {
    .type = GD_CTRL_PAPER,
    .sample_rate = 1000.0f,
    .thigh_length = 0.45f,
    .shank_length = 0.43f,
    .body_weight = 735.75f,
    .contact_load = 0.10f,
    .unload_load = 0.05f,
    .rate_filter = 0.0f,
    .alpha0 = 1.4835299f,      /* 85° */
    .c_d = 0.0872665f,         /* 5°/m */
    .c_v = 0.0872665f,         /* 5°·s/m */
    .dalpha_thr = 0.1396263f,  /* 8° */
    .clearance_ratio = 0.9f,
    .k_flex = 13.0f,
    .passive_time = 0.1f,
    .passive_rate_min = 0.5f,
    .alpha_extend = 1.3962634f, /* 80° */
    .k_extend = 30.0f,
    .b_extend = 1.5f,
    .theta_extend = 0.0872665f, /* 5° */
    .rate_delay = 0.1f,
    .k_h1 = 5.5f,
    .k_h2 = 5.5f,
    .k_stop = 250.0f,
    .dalpha_max = 10.0f,
    .k_ext = 200.0f,
    .hip_kp = 110.0f,
    .hip_kd = 8.5f,
    .pd = {100.0f, 2.0f, 40.0f, 20000.0f, 1000.0f},
};

/* the controller state: static RAM, no allocation anywhere */
static gdController controller;

/* one sensor interrupt: sample in, knee torque command out */
static gdReal on_sample(const gdCtrlSample* in, int* state) {
  gdCtrlCommand out;
  if (gd_ctrl_step(&controller, in, &out) != GD_OK) return 0; /* bad sample: hold 0 */
  *state = out.state;
  return out.knee_torque;
}

int main(void) {
  if (gd_ctrl_init(&controller, &settings) != GD_OK) return 1;
  printf("controller state %u bytes (static RAM), settings %u bytes (const), gdReal %u bytes\n",
         (unsigned)sizeof controller, (unsigned)sizeof settings, (unsigned)sizeof(gdReal));
  /* a synthetic swing: toe-off at t = 0, the thigh swings forward while the
   * knee flexes too little on its own, heel strike at 0.45 s */
  gdReal sum = 0;
  for (int k = 0; k <= 500; k++) {
    const float t = 0.001f * (float)k;
    gdCtrlSample in = {0};
    in.thigh_angle = -0.17f + 1.4f * t;
    in.thigh_rate = 1.4f;
    in.knee_angle = 0.6f + 0.3f * sinf(6.0f * t) - 0.8f * t;
    in.knee_rate = 1.8f * cosf(6.0f * t) - 0.8f;
    in.load = t > 0.45f ? 600.0f : 0.0f;
    int state = 0;
    const gdReal tau = on_sample(&in, &state);
    sum += tau;
    if (k % 20 == 0)
      printf("t %.3f s  state %-8s  knee torque %7.2f N·m\n", (double)t, gd_ctrl_state_str(state),
             (double)tau);
  }
  /* one number for every command of the loop, to compare builds by */
  printf("mean knee torque over the 501 samples %.5f N·m\n", (double)(sum / 501));
  return 0;
}
