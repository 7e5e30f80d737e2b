/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark of the dynamics core beside MuJoCo on the same two-link leg in
 * the same run (figures only, no assertions): per-sample inverse dynamics,
 * batch inverse dynamics over 4 M samples (structure of arrays), one RK4
 * step, and the ratios. Single thread. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "bench_clock.h"
#include "../tests/dyn_models.h"
#include "gaitdyn/core/dynamics.h"
#ifdef GD_HAVE_MUJOCO
#include "../tests/dyn_mujoco.h"
#endif

#define NSTATE 4096
#define NBATCH (4u << 20)

/* the thread's CPU time: on a shared machine this leaves out the time the
 * thread waited for a core (wall time includes it) */

int main(void) {
  gdModel m = dyn_leg_model();
  static gdData states[NSTATE];
  for (int i = 0; i < NSTATE; i++) {
    gd_data_init(&states[i]);
    dyn_random_state(&states[i]);
  }
  volatile double sink = 0;
  double t;
  printf("bench_dynamics: two-link leg (thigh 7.5 kg, shank 4.575 kg), no damper, one thread,\n"
         "thread CPU time, best of 3-5 runs\n");

  /* per-sample inverse dynamics */
  const int loops = 200;
  BENCH_BEST_OF(5, t, {
    double acc = 0;
    for (int l = 0; l < loops; l++)
      for (int i = 0; i < NSTATE; i++) {
        gd_inverse(&m, &states[i]);
        acc += states[i].tau_knee;
      }
    sink += acc;
  });
  const double ns_inv = 1e9 * t / (loops * (double)NSTATE);
  printf("gd_inverse per sample:        %8.1f ns\n", ns_inv);
  BENCH_BEST_OF(5, t, {
    double acc = 0;
    for (int l = 0; l < loops; l++)
      for (int i = 0; i < NSTATE; i++) {
        gd_forward(&m, &states[i]);
        acc += states[i].qdd[1];
      }
    sink += acc;
  });
  printf("gd_forward per sample:        %8.1f ns\n", 1e9 * t / (loops * (double)NSTATE));

  /* batch inverse dynamics over NBATCH samples */
  double* buf = malloc(sizeof(double) * NBATCH * 8);
  if (!buf) return 1;
  double *qt = buf, *qs = qt + NBATCH, *qdt = qs + NBATCH, *qds = qdt + NBATCH;
  double *qddt = qds + NBATCH, *qdds = qddt + NBATCH, *th = qdds + NBATCH, *tk = th + NBATCH;
  for (size_t i = 0; i < NBATCH; i++) {
    const gdData* s = &states[i % NSTATE];
    qt[i] = s->q[0] + 1e-7 * (double)(i / NSTATE), qs[i] = s->q[1];
    qdt[i] = s->qd[0], qds[i] = s->qd[1], qddt[i] = s->qdd[0], qdds[i] = s->qdd[1];
  }
  BENCH_BEST_OF(5, t, gd_inverse_batch(&m, NBATCH, qt, qs, qdt, qds, qddt, qdds, NULL, th, tk));
  const double msps_batch = NBATCH / t / 1e6;
  printf("gd_inverse_batch (%u M):      %8.1f M samples/s (%.2f ns/sample)\n", NBATCH >> 20,
         msps_batch, 1e9 * t / NBATCH);
  /* with the default orifice damper (scalar damper pass) */
  gdModel mdamp = m;
  mdamp.damper = gd_damper_default;
  BENCH_BEST_OF(3, t, gd_inverse_batch(&mdamp, NBATCH, qt, qs, qdt, qds, qddt, qdds, NULL, th, tk));
  printf("gd_inverse_batch with damper: %8.1f M samples/s\n", NBATCH / t / 1e6);
  /* 1 M samples (64 MB of inputs and outputs) */
  BENCH_BEST_OF(5, t, gd_inverse_batch(&m, NBATCH / 4, qt, qs, qdt, qds, qddt, qdds, NULL, th, tk));
  const double msps_1m = NBATCH / 4 / t / 1e6;
  printf("gd_inverse_batch (1 M):       %8.1f M samples/s (64 B of arrays per sample)\n", msps_1m);
  BENCH_BEST_OF(5, t, gd_inverse_batch(&m, NBATCH, qt, qs, qdt, qds, qddt, qdds, NULL, th, tk));
  /* the same samples through the per-sample path, as a check and baseline */
  BENCH_BEST_OF(3, t, {
    double acc = 0;
    for (size_t i = 0; i < NBATCH; i++) {
      gdData d;
      gd_data_init(&d);
      d.q[0] = qt[i], d.q[1] = qs[i], d.qd[0] = qdt[i], d.qd[1] = qds[i];
      d.qdd[0] = qddt[i], d.qdd[1] = qdds[i];
      gd_inverse(&m, &d);
      acc += fabs(d.tau_knee - tk[i]) + fabs(d.tau_hip - th[i]);
    }
    sink += acc;
    if (r_ == 0) printf("batch vs per-sample: mean |Δτ| %.3g N·m\n", acc / (2.0 * NBATCH));
  });
  printf("per-sample loop over the same: %8.1f M samples/s; batch speed-up %.1fx\n",
         NBATCH / t / 1e6, msps_batch / (NBATCH / t / 1e6));

  /* RK4 step */
  gdData d;
  gd_data_init(&d);
  d.q[0] = 0.6, d.q[1] = 0.4;
  const int nstep = 1000000;
  BENCH_BEST_OF(3, t, {
    for (int k = 0; k < nstep; k++) gd_integrate_rk4(&m, &d, 1e-3);
    sink += d.q[0];
  });
  const double ns_rk4 = 1e9 * t / nstep;
  printf("gd_integrate_rk4 step:        %8.1f ns\n", ns_rk4);

#ifdef GD_HAVE_MUJOCO
  char err[1000] = "";
  mjModel* mm = dyn_mujoco_load(&m, err, sizeof err);
  if (!mm) {
    printf("MuJoCo model failed: %s\n", err);
    return 1;
  }
  mjData* md = mj_makeData(mm);
  BENCH_BEST_OF(5, t, {
    double acc = 0;
    for (int l = 0; l < loops / 4; l++)
      for (int i = 0; i < NSTATE; i++) {
        const gdData* s = &states[i];
        md->qpos[0] = s->q[0], md->qpos[1] = s->q[0] + s->q[1];
        md->qvel[0] = s->qd[0], md->qvel[1] = s->qd[0] + s->qd[1];
        md->qacc[0] = s->qdd[0], md->qacc[1] = s->qdd[0] + s->qdd[1];
        mj_inverse(mm, md);
        acc += md->qfrc_inverse[1];
      }
    sink += acc;
  });
  const double ns_mjinv = 1e9 * t / (loops / 4 * (double)NSTATE);
  mj_resetData(mm, md);
  md->qpos[0] = 0.6, md->qpos[1] = 1.0;
  const int nmj = 200000;
  BENCH_BEST_OF(3, t, {
    for (int k = 0; k < nmj; k++) mj_step(mm, md);
    sink += md->qpos[0];
  });
  const double ns_mjstep = 1e9 * t / nmj;
  printf("MuJoCo %d mj_inverse:         %8.1f ns  (%.2f M samples/s)\n", mj_version(), ns_mjinv,
         1e3 / ns_mjinv);
  printf("MuJoCo mj_step (RK4, 1 ms):    %8.1f ns\n", ns_mjstep);
  printf("ratio gd_inverse vs mj_inverse:        %6.1fx faster\n", ns_mjinv / ns_inv);
  printf("ratio gd_inverse_batch vs mj_inverse:  %6.1fx (1 M), %6.1fx (4 M) faster (goal >= 100x)\n",
         msps_1m / (1e3 / ns_mjinv), msps_batch / (1e3 / ns_mjinv));
  printf("ratio gd_integrate_rk4 vs mj_step RK4: %6.1fx faster (goal >= 10x)\n", ns_mjstep / ns_rk4);
  mj_deleteData(md);
  mj_deleteModel(mm);
#else
  printf("MuJoCo not found at configure time: no baseline ratios\n");
#endif
  printf("batch goal >= 100 M samples/s: 1 M samples %s, 4 M samples %s\n",
         msps_1m >= 100 ? "met" : "NOT met", msps_batch >= 100 ? "met" : "NOT met");
  free(buf);
  return sink == 12345.678 ? 2 : 0;
}
