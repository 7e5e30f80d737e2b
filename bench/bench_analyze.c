/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn benchmark: a batch of overground force-plate trials through the
 * main job (gd_analyze: markers, two-link and three-segment inverse
 * dynamics, force plates, strides, capacity, actuator demand, results
 * files; no HTML report), in trials per second of one core, beside the
 * baseline of reading the same file's markers and plates alone in the same
 * run. The trial is ../shared/data's gait-pig.c3d (two plates, 142 frames at
 * 50 Hz, 800 Hz analog): the benchmark says so and stops when it is absent.
 * BENCH_TRIALS (default 100) sets the batch size. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_clock.h"
#include <unistd.h>

#include "gaitdyn/app/analyze.h"
#include "gaitdyn/gaitdyn.h"
#include "gaitdyn/io/c3d.h"
#include "gaitdyn/io/c3d_grf.h"

#ifndef GD_SHARED_DATA_DIR
#define GD_SHARED_DATA_DIR "../shared/data"
#endif

static double wall_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(void) {
  const char* dir = getenv("GAITDYN_DATA") ? getenv("GAITDYN_DATA") : GD_SHARED_DATA_DIR;
  char path[4096];
  snprintf(path, sizeof path, "%s/c3d-org-samples/sample_03/gait-pig.c3d", dir);
  FILE* f = fopen(path, "rb");
  if (!f) {
    printf("bench_analyze: %s not found (the shared data): nothing measured\n", path);
    return 0;
  }
  fclose(f);
  int n = getenv("BENCH_TRIALS") ? atoi(getenv("BENCH_TRIALS")) : 100;
  if (n < 1) n = 1;
  gdModel m;
  char err[2048] = "";
  if (gd_model_preset(&m, "winter75", err, sizeof err) != GD_OK) return fprintf(stderr, "%s\n", err), 1;
  char out[4096];
  snprintf(out, sizeof out, "/tmp/gaitdyn-bench-analyze-%ld", (long)getpid());

  /* baseline: open the file, its markers and its force plates */
  double base = bench_thread_cpu_s();
  for (int k = 0; k < n; k++) {
    gdC3d* c = NULL;
    gdTable* t = NULL;
    gdC3dGrf g;
    if (gd_c3d_open(&c, path, err, sizeof err) != GD_OK) return fprintf(stderr, "%s\n", err), 1;
    if (gd_c3d_points_table(c, 1, &t, err, sizeof err) != GD_OK || gd_c3d_grf(c, NULL, &g, err, sizeof err) != GD_OK)
      return fprintf(stderr, "%s\n", err), 1;
    gd_c3d_grf_free(&g);
    gd_table_free(t);
    gd_c3d_close(c);
  }
  base = bench_thread_cpu_s() - base;

  /* the main job, one trial after another into the same directory */
  const char* in[1] = {path};
  gdAnalyzeSummary sum;
  double w0 = wall_s(), cpu = bench_thread_cpu_s();
  for (int k = 0; k < n; k++)
    if (gd_analyze(&m, in, 1, out, NULL, &sum, err, sizeof err) != GD_OK) return fprintf(stderr, "%s\n", err), 1;
  cpu = bench_thread_cpu_s() - cpu;
  double wall = wall_s() - w0;
  printf("bench_analyze: %d x gait-pig.c3d (2 force plates, %d + %d clean strides) through gd_analyze\n", n,
         sum.n_clean_strides[0], sum.n_clean_strides[1]);
  printf("  main job:           %8.2f trials/s per core (%.2f ms CPU per trial; wall %.2f ms, files written)\n",
         n / cpu, 1e3 * cpu / n, 1e3 * wall / n);
  printf("  baseline (read):    %8.2f trials/s per core (%.2f ms CPU: open + markers + plates)\n", n / base,
         1e3 * base / n);
  printf("  ratio main job / read: %.1f\n", cpu / base);
  char cmd[4200];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", out);
  return system(cmd) == 0 ? 0 : 1;
}
