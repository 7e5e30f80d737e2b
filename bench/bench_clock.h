/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn benchmarks: CPU-time clocks and a best-of-N timer. CPU time, not
 * wall time, so that a loaded or shared machine changes the figures less
 * (the benchmarks print wall time too where it matters). Needs
 * _POSIX_C_SOURCE >= 199309L before the first system header. */
#ifndef GAITDYN_BENCH_CLOCK_H
#define GAITDYN_BENCH_CLOCK_H

#include <time.h>

/* CPU seconds of the calling thread */
static inline double bench_thread_cpu_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* CPU seconds of the whole process */
static inline double bench_process_cpu_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* secs = the shortest of reps runs of the statements, thread CPU seconds */
#define BENCH_BEST_OF(reps, secs, ...)                \
  do {                                                \
    secs = 1e300;                                     \
    for (int r_ = 0; r_ < (reps); r_++) {             \
      const double t0_ = bench_thread_cpu_s();        \
      __VA_ARGS__;                                    \
      const double t_ = bench_thread_cpu_s() - t0_;   \
      if (t_ < secs) secs = t_;                       \
    }                                                 \
  } while (0)

#endif
