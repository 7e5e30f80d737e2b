/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark of stride length from gyroscopes (gd_spatial_compute): 24 h of
 * 100 Hz sagittal thigh and shank rates of both legs (the synthetic walker's
 * stride, T = 1 s, tiled), all strides of both legs, default method (BOTH).
 * Baseline: one plain trapezoid integration pass over the same four signals
 * (the least any integration-based method must do). Prints CPU seconds,
 * ratio to the baseline, strides per second and how much the call raises the
 * peak RSS (its scratch: the prefix integrals' checkpoints and windows, and
 * per-stride fits; the inputs and results are allocated and touched before). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "bench_clock.h"
#include "gaitdyn/gyro/spatial.h"
#include "gaitdyn/gyro/synth.h"

#define HOURS 24.0

int main(void) {
  /* one walker with a 1 s stride (100 samples) to tile */
  gdSynthSettings s = gd_synth_default_settings;
  s.speed = 1.2;
  s.stride_length = 1.2;
  s.n_strides = 3;
  s.first_hs = 0.0;
  gdSynthTrial tr;
  if (gd_synth_walk(&tr, &s) != GD_OK) {
    fprintf(stderr, "bench_spatial: walker failed\n");
    return 1;
  }
  const size_t per = 100, n = (size_t)(HOURS * 3600.0 * 100.0) + 1;
  double* w[2][2];
  for (int k = 0; k < 2; k++)
    for (int j = 0; j < 2; j++) {
      w[k][j] = malloc(n * sizeof(double));
      if (!w[k][j]) return 1;
      const double* src = j == 0 ? tr.leg[k].thigh.gyro : tr.leg[k].shank.gyro;
      for (size_t i = 0; i < n; i++) w[k][j][i] = src[per + i % per];
    }
  /* strides: the walker's first stride of each leg, repeated every second */
  size_t nper = (size_t)(HOURS * 3600.0) - 2, nst = 2 * nper;
  gdStride* st = malloc(nst * sizeof(gdStride));
  gdSpatial* res = malloc(nst * sizeof(gdSpatial));
  if (!st || !res) return 1;
  for (int k = 0; k < 2; k++) {
    gdStride b = tr.leg[k].strides[0];
    double off = floor(b.hs_time);
    for (size_t q = 0; q < nper; q++) {
      gdStride* x = &st[k * nper + q];
      *x = b;
      double sh = (double)q + 1.0 - off;
      x->hs_time += sh;
      x->to_time += sh;
      x->ms_time += sh;
      x->next_hs_time += sh;
    }
  }
  /* signals start at the walker's second 1 (sample per) */
  for (size_t q = 0; q < nst; q++) {
    st[q].hs_time -= 1.0;
    st[q].to_time -= 1.0;
    st[q].ms_time -= 1.0;
    st[q].next_hs_time -= 1.0;
  }
  gdSpatialInput in;
  memset(&in, 0, sizeof in);
  for (int k = 0; k < 2; k++) {
    in.thigh_rate[k] = w[k][0];
    in.shank_rate[k] = w[k][1];
    in.thigh_length[k] = tr.thigh_length;
    in.shank_length[k] = tr.shank_length;
  }
  in.n = n;
  in.t0 = 0.0;
  in.rate_hz = 100.0;

  /* baseline: trapezoid sums of the four signals */
  double t0 = bench_process_cpu_s(), acc = 0.0;
  for (int k = 0; k < 2; k++)
    for (int j = 0; j < 2; j++)
      for (size_t i = 0; i + 1 < n; i++) acc += 0.005 * (w[k][j][i] + w[k][j][i + 1]);
  double tb = bench_process_cpu_s() - t0;

  memset(res, 0, nst * sizeof *res);
  struct rusage u0, u1;
  getrusage(RUSAGE_SELF, &u0);
  t0 = bench_process_cpu_s();
  gdStatus rc = gd_spatial_compute(res, st, nst, &in, NULL);
  double tc = bench_process_cpu_s() - t0;
  getrusage(RUSAGE_SELF, &u1);
  double e = 0.0;
  size_t ok = 0;
  for (size_t q = 0; q < nst; q++)
    if (isfinite(res[q].stride_length)) {
      e = fmax(e, fabs(res[q].stride_length / tr.stride_length - 1.0));
      ok++;
    }
  printf("bench_spatial: %.0f h at 100 Hz, 2 legs x (thigh, shank), %zu strides\n", HOURS, nst);
  printf("  baseline (trapezoid pass over 4 signals): %.3f s CPU (checksum %.3g)\n", tb, acc);
  printf(
      "  gd_spatial_compute: status %d, %.3f s CPU = %.1f x baseline, %.2f M strides/s,"
      " %zu valid, worst |error| %.3f %%\n",
      (int)rc, tc, tc / tb, 1e-6 * (double)nst / tc, ok, 100.0 * e);
  printf("  peak RSS raised by the call: %.1f MB (inputs %.0f MB)\n", (double)(u1.ru_maxrss - u0.ru_maxrss) / 1024.0,
         4.0 * 8.0 * (double)n / 1e6);
  for (int k = 0; k < 2; k++)
    for (int j = 0; j < 2; j++) free(w[k][j]);
  free(st);
  free(res);
  gd_synth_free(&tr);
  return rc == GD_OK ? 0 : 1;
}
