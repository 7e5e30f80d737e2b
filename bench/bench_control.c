/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_control: cost of the controller step and of a closed-loop swing.
 *
 * Prints, per controller type: ns per gd_ctrl_step (thread CPU time, mean over
 * 2e6 steps of synthetic gait input, best of 5 runs) and the state size; as a baseline
 * in the same run, one bare RK4 step of the leg (gd_integrate_rk4) and the
 * ratio controller / RK4; then a full closed-loop swing (gd_swing_run,
 * default settings, about 0.4 s at 1 kHz) in µs and its ratio to as many
 * bare RK4 steps. Goals (issue 4): <= 50 ns, <= 500 instructions per step,
 * state <= 256 bytes, swing <= 200 µs per 0.4 s of swing at 1 kHz.
 *
 * Instructions per step are exact with callgrind: `bench_control --steps N
 * TYPE` runs only N steps of one type, and scripts/callgrind_control.sh (or
 * the CMake target bench_control_callgrind) divides the instructions of
 * gd_ctrl_step, inclusive of libm, by the call count. */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_clock.h"
#include "gaitdyn/core/control.h"
#ifndef GD_USE_SINGLE
#include "gaitdyn/core/dynamics.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/preset.h"
#include "gaitdyn/trial/swing.h"
#endif

#define NIN 4096 /* input ring */

static gdCtrlSample inputs[NIN];

/* synthetic walking at 1 s cycles, 1 kHz */
static void make_inputs(void) {
  for (int i = 0; i < NIN; i++) {
    double t = i * 1e-3, ph = fmod(t, 1.0);
    gdCtrlSample* x = &inputs[i];
    memset(x, 0, sizeof *x);
    x->thigh_angle = (gdReal)(0.4 * sin(6.283 * t));
    x->thigh_rate = (gdReal)(2.5 * cos(6.283 * t));
    x->knee_angle = (gdReal)(0.1 + 1.0 * (ph > 0.55) * sin(3.1416 * (ph - 0.55) / 0.45));
    x->knee_rate = (gdReal)(7.0 * (ph > 0.55) * cos(3.1416 * (ph - 0.55) / 0.45));
    x->ankle_angle = (gdReal)(0.2 * sin(6.283 * t + 1));
    x->ankle_rate = (gdReal)(1.2 * cos(6.283 * t + 1));
    x->load = (gdReal)(ph < 0.6 ? 700 : 0);
    x->knee_ref = (gdReal)(0.3 * sin(6.283 * t));
  }
}

/* settings of a named type */
static int settings_of(const char* name, gdCtrlSettings* s) {
  *s = gd_ctrl_default_settings;
  if (!strcmp(name, "paper")) s->type = GD_CTRL_PAPER;
  else if (!strcmp(name, "geyer")) s->type = GD_CTRL_GEYER;
  else if (!strcmp(name, "impedanceA")) s->type = GD_CTRL_IMPEDANCE;
  else if (!strcmp(name, "impedanceB")) s->type = GD_CTRL_IMPEDANCE, s->imp = gd_imp_set_b;
  else if (!strcmp(name, "pd")) s->type = GD_CTRL_PD;
  else if (!strcmp(name, "passive")) s->type = GD_CTRL_PASSIVE;
  else return 0;
  return 1;
}

/* n steps of one controller; returns a checksum so nothing is optimised away */
static double run_steps(const gdCtrlSettings* s, long n) {
  gdController c;
  gdCtrlCommand o;
  gd_ctrl_init(&c, s);
  double acc = 0;
  for (long i = 0; i < n; i++) {
    gd_ctrl_step(&c, &inputs[i & (NIN - 1)], &o);
    acc += o.knee_torque;
  }
  return acc;
}

/* best-of-5 ns per controller step */
static double time_steps(const gdCtrlSettings* s, long n, double* sink) {
  double best = 1e30;
  for (int r = 0; r < 5; r++) {
    double t0 = bench_thread_cpu_s();
    *sink += run_steps(s, n);
    double dt = bench_thread_cpu_s() - t0;
    if (dt < best) best = dt;
  }
  return best / n * 1e9;
}

#ifndef GD_USE_SINGLE
/* best-of-5 ns per bare RK4 step of the leg (the baseline) */
static double time_rk4(const gdModel* m, long n, double* sink) {
  double best = 1e30;
  for (int r = 0; r < 5; r++) {
    gdData d;
    gd_data_init(&d);
    d.q[0] = -0.17;
    d.q[1] = 0.87;
    d.qd[0] = 2.5;
    d.qd[1] = 1.5;
    double t0 = bench_thread_cpu_s();
    for (long i = 0; i < n; i++) {
      d.tau_knee = 0.001 * (double)(i & 15);
      gd_integrate_rk4(m, &d, 1e-3);
      if (i % 800 == 799) d.q[0] = -0.17, d.q[1] = 0.87, d.qd[0] = 2.5, d.qd[1] = 1.5;
    }
    double dt = bench_thread_cpu_s() - t0;
    *sink += d.q[0];
    if (dt < best) best = dt;
  }
  return best / n * 1e9;
}
#endif

int main(int argc, char** argv) {
  make_inputs();
  /* callgrind mode: only the steps of one type */
  if (argc == 4 && !strcmp(argv[1], "--steps")) {
    gdCtrlSettings s;
    if (!settings_of(argv[3], &s)) {
      fprintf(stderr, "bench_control: unknown type %s\n", argv[3]);
      return 2;
    }
    printf("%g\n", run_steps(&s, atol(argv[2])));
    return 0;
  }
#ifdef GD_USE_SINGLE
  if (argc == 3 && !strcmp(argv[1], "--swing")) {
    fprintf(stderr, "bench_control_float: no swing (the dynamics are double only)\n");
    return 2;
  }
#else
  /* callgrind mode: only N closed-loop swings (default settings and damper) */
  if (argc == 3 && !strcmp(argv[1], "--swing")) {
    gdModel m;
    if (gd_model_preset(&m, "winter75", NULL, 0) != GD_OK) return 1;
    gdSwingSettings ss = gd_swing_default_settings;
    ss.add_damper = 1;
    gdCtrlSettings cs = gd_ctrl_default_settings;
    gdSwingResult r;
    memset(&r, 0, sizeof r);
    const long reps = atol(argv[2]);
    for (long i = 0; i < reps; i++) gd_swing_run(&m, &ss, &cs, &r, NULL, 0, NULL, NULL, 0);
    printf("%ld %.17g %.17g\n", r.steps, r.min_clearance, r.energy_change);
    return 0;
  }
#endif
  double sink = 0;
  const long n = 2000000;
#ifdef GD_USE_SINGLE
  /* float build (bench_control_float): the controller alone; the baseline is
   * the passive type's step (the fixed per-call cost) */
  const double rk4 = 0;
#else
  gdModel m;
  if (gd_model_preset(&m, "winter75", NULL, 0) != GD_OK) return 1;
  const double rk4 = time_rk4(&m, n / 4, &sink);
#endif
  printf("bench_control (gdReal = %s, %zu-byte gdController, %zu-byte gdCtrlSettings const)\n",
         sizeof(gdReal) == 4 ? "float" : "double", sizeof(gdController), sizeof(gdCtrlSettings));
#ifndef GD_USE_SINGLE
  printf("baseline: bare RK4 step of the leg (gd_integrate_rk4): %.1f ns/step\n", rk4);
#endif
  printf("%-12s %10s %14s %10s\n", "controller", "ns/step", rk4 > 0 ? "ratio to RK4" : "ratio to passive",
         "goal 50 ns");
  double base = rk4;
  static const char* const names[] = {"passive", "paper", "geyer", "impedanceA", "impedanceB", "pd"};
  for (int k = 0; k < 6; k++) {
    gdCtrlSettings s;
    settings_of(names[k], &s);
    double ns = time_steps(&s, n, &sink);
    if (base <= 0) base = ns; /* float build: relative to the passive step */
    printf("%-12s %10.1f %14.3f %10s\n", names[k], ns, ns / base, ns <= 50 ? "met" : "MISSED");
  }
#ifndef GD_USE_SINGLE
  /* closed-loop swing: default settings with the default damper */
  gdSwingSettings ss = gd_swing_default_settings;
  ss.add_damper = 1;
  gdCtrlSettings cs = gd_ctrl_default_settings;
  gdSwingResult r;
  double best = 1e30;
  for (int i = 0; i < 200; i++) {
    double t0 = bench_thread_cpu_s();
    gd_swing_run(&m, &ss, &cs, &r, NULL, 0, NULL, NULL, 0);
    double dt = bench_thread_cpu_s() - t0;
    if (dt < best) best = dt;
  }
  sink += r.min_clearance;
  const double us = best * 1e6, rk4_us = rk4 * 1e-3 * (double)r.steps;
  /* the goal is stated for 0.4 s of swing at 1 kHz (400 steps); the default
   * swing runs to its own heel strike, so scale by the steps it took */
  const double us_04 = r.steps > 0 ? us * 400.0 / (double)r.steps : us;
  printf("closed-loop swing (paper, damper, %ld steps = %.3f s at 1 kHz): %.1f µs; per 0.4 s of swing "
         "(400 steps) %.1f µs (goal 200 µs: %s); %.2f x the %ld bare RK4 steps (%.1f µs)\n",
         r.steps, r.swing_time, us, us_04, us_04 <= 200 ? "met" : "MISSED", us / rk4_us, r.steps, rk4_us);
#endif
  printf("instructions per step: scripts/callgrind_control.sh BENCH_BINARY (exact, callgrind)\n");
  return sink == 12345.678 ? 1 : 0;
}
