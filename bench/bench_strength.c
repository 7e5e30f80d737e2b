/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark of the strength model (figures only, no assertions): one
 * gd_mvt_capacity() evaluation (Anderson 2007 T_max in the direction of a
 * torque: cosine, velocity fraction, two exponentials, flags) beside one
 * gd_inverse() of the two-link leg measured in the same run, and the
 * percent-of-capacity pass of a whole trial (gd_capacity_run). Single
 * thread, thread CPU time, best of 5. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "bench_clock.h"
#include "gaitdyn/trial/capacity.h"
#include "gaitdyn/core/dynamics.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/preset.h"
#include "gaitdyn/core/mvt.h"

#define N 4096

int main(void) {
  static double ang[N], vel[N], tau[N], t[N];
  gdMvtSubject s = {GD_MVT_MALE, GD_MVT_AGE_18_25, 75.0, 1.75};
  srand(7);
  for (int i = 0; i < N; i++) {
    t[i] = 0.01 * i;
    ang[i] = 1.2 * rand() / (double)RAND_MAX;
    vel[i] = 12.0 * rand() / (double)RAND_MAX - 6.0;
    tau[i] = 80.0 * rand() / (double)RAND_MAX - 40.0;
  }
  gdModel m;
  char err[256];
  if (gd_model_preset(&m, "winter75", err, sizeof err) != GD_OK) {
    fprintf(stderr, "bench_strength: %s\n", err);
    return 1;
  }
  static gdData d[N];
  for (int i = 0; i < N; i++) {
    gd_data_init(&d[i]);
    d[i].q[0] = ang[i] - 0.5;
    d[i].q[1] = 0.3;
    d[i].qd[0] = vel[i];
    d[i].qd[1] = -vel[i];
    d[i].qdd[0] = tau[i];
  }
  volatile double sink = 0;
  const int loops = 200;
  double t_mvt, t_inv, t_run;
  BENCH_BEST_OF(5, t_mvt, {
    double acc = 0;
    for (int l = 0; l < loops; l++)
      for (int i = 0; i < N; i++) {
        gdMvtResult r;
        gd_mvt_capacity(&s, GD_MVT_KNEE, tau[i], ang[i], vel[i], NULL, NULL, &r);
        acc += r.total;
      }
    sink += acc;
  });
  BENCH_BEST_OF(5, t_inv, {
    double acc = 0;
    for (int l = 0; l < loops; l++)
      for (int i = 0; i < N; i++) {
        gd_inverse(&m, &d[i]);
        acc += d[i].tau_knee;
      }
    sink += acc;
  });
  double hs[] = {0.0, 10.0, 20.0, 30.0, 40.0};
  gdCapacityInput in = {GD_MVT_KNEE, N, t, ang, vel, tau, hs, 5, NULL, 0};
  BENCH_BEST_OF(5, t_run, {
    gdCapacityResult* r = NULL;
    gd_capacity_run(&s, &in, NULL, &r, NULL, 0);
    if (r) sink += r->peak;
    gd_capacity_free(r);
  });
  double per_mvt = t_mvt / ((double)loops * N), per_inv = t_inv / ((double)loops * N);
  printf("bench_strength: one thread, thread CPU time, best of 5\n");
  printf("  gd_mvt_capacity (knee, random angle/velocity/torque): %8.1f ns per sample\n", 1e9 * per_mvt);
  printf("  gd_inverse (two-link leg, baseline, same run):        %8.1f ns per sample\n", 1e9 * per_inv);
  printf("  ratio capacity / inverse dynamics:                    %8.2f\n", per_mvt / per_inv);
  printf("  gd_capacity_run (%d samples, 4 strides, 101-point curve): %.3f ms (%.1f ns per sample)\n", N,
         1e3 * t_run, 1e9 * t_run / N);
  printf("  at 1 kHz one capacity evaluation uses %.4f %% of the sample period\n", 100.0 * per_mvt / 1e-3);
  return sink == 12345.678 ? 2 : 0;
}
