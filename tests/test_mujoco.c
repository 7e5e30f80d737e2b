/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Cross-check of the dynamics against an independent engine: MuJoCo 2.2
 * (mj_inverse, mj_forward, mj_energyPos/Vel) on the same two-link leg at many
 * random states and models (mapping in tests/dyn_mujoco.h). */
#include "gaitdyn/core/preset.h"
#include "dyn_mujoco.h"
#include "dyn_models.h"
#include "test.h"

/* compare gaitdyn with MuJoCo on one model over n random states */
static double compare(const gdModel* gm, int n, int with_hip_acc, double* worst_acc) {
  char err[1000] = "";
  mjModel* mm = dyn_mujoco_load(gm, err, sizeof err);
  GD_CHECK_MSG(mm != NULL, "mj_loadXML: %s", err);
  if (!mm) return 1e300;
  mjData* md = mj_makeData(mm);
  GD_CHECK_EQ_INT(mm->nv, 2);
  double worst = 0;
  *worst_acc = 0;
  for (int k = 0; k < n; k++) {
    gdData d;
    gd_data_init(&d);
    dyn_random_state(&d);
    if (with_hip_acc) {
      d.hip_acc[0] = dyn_uniform(-15, 15);
      d.hip_acc[1] = dyn_uniform(-15, 15);
    }
    mm->opt.gravity[0] = -d.hip_acc[0];
    mm->opt.gravity[1] = 0.0;
    mm->opt.gravity[2] = -gm->gravity - d.hip_acc[1];

    /* inverse: qfrc_inverse = [T1, τk] */
    md->qpos[0] = d.q[0];
    md->qpos[1] = d.q[0] + d.q[1];
    md->qvel[0] = d.qd[0];
    md->qvel[1] = d.qd[0] + d.qd[1];
    md->qacc[0] = d.qdd[0];
    md->qacc[1] = d.qdd[0] + d.qdd[1];
    mj_inverse(mm, md);
    GD_CHECK_EQ_INT(gd_inverse(gm, &d), GD_OK);
    worst = fmax(worst, fmax(fabs(md->qfrc_inverse[0] - d.tau_hip),
                             fabs(md->qfrc_inverse[1] - d.tau_knee)));

    /* forward: the same torques applied give the same accelerations */
    const double th = dyn_uniform(-100, 100), tk = dyn_uniform(-60, 60);
    md->qfrc_applied[0] = th;
    md->qfrc_applied[1] = tk;
    mj_forward(mm, md);
    md->qfrc_applied[0] = md->qfrc_applied[1] = 0.0;
    d.tau_hip = th;
    d.tau_knee = tk;
    GD_CHECK_EQ_INT(gd_forward(gm, &d), GD_OK);
    const double ea = fmax(fabs(md->qacc[0] - d.qdd[0]),
                           fabs(md->qacc[1] - (d.qdd[0] + d.qdd[1])));
    *worst_acc = fmax(*worst_acc, ea / (1 + fabs(md->qacc[1])));

    /* kinetic energy (fixed hip only: MuJoCo's potential is m g z) */
    if (!with_hip_acc) {
      double E[2];
      gd_energy(gm, &d, E);
      GD_CHECK_NEAR(md->energy[1], E[0], 1e-9 * (1 + E[0]));
    }
  }
  mj_deleteData(md);
  mj_deleteModel(mm);
  return worst;
}

/* the test leg, the paper-like shank and random legs; hip fixed and moving */
static void test_against_mujoco(void) {
  gdModel m = dyn_leg_model();
  double wa = 0;
  double w = compare(&m, 20000, 0, &wa);
  printf("MuJoCo mj_inverse vs gd_inverse, test leg, fixed hip: worst |Δτ| %.3g N·m, "
         "mj_forward rel. |Δθ̈| %.3g\n", w, wa);
  GD_CHECK(w < 1e-9);
  GD_CHECK(wa < 1e-9);
  w = compare(&m, 20000, 1, &wa);
  printf("MuJoCo, test leg, accelerating hip: worst |Δτ| %.3g N·m, rel. |Δθ̈| %.3g\n", w, wa);
  GD_CHECK(w < 1e-9);
  GD_CHECK(wa < 1e-9);
  /* the shipped presets */
  const char* presets[2] = {"paper", "winter75"};
  for (int p = 0; p < 2; p++) {
    gdModel pm;
    char err[256] = "";
    GD_CHECK_EQ_INT(gd_model_preset(&pm, presets[p], err, sizeof err), GD_OK);
    w = compare(&pm, 5000, p, &wa);
    printf("MuJoCo, preset %s: worst |Δτ| %.3g N·m, rel. |Δθ̈| %.3g\n", presets[p], w, wa);
    GD_CHECK(w < 1e-9);
    GD_CHECK(wa < 1e-9);
  }
  for (int r = 0; r < 20; r++) {
    gdModel g = m;
    g.thigh.mass = dyn_uniform(3, 15);
    g.thigh.length = dyn_uniform(0.3, 0.55);
    g.thigh.com = dyn_uniform(0.1, 0.9) * g.thigh.length;
    g.thigh.inertia = dyn_uniform(0.02, 0.3);
    g.shank.mass = dyn_uniform(1, 7);
    g.shank.length = dyn_uniform(0.3, 0.55);
    g.shank.com = dyn_uniform(0.1, 0.9) * g.shank.length;
    g.shank.inertia = dyn_uniform(0.01, 0.15);
    g.gravity = dyn_uniform(9.7, 9.9);
    dyn_fill_derived(&g);
    w = compare(&g, 2000, r % 2, &wa);
    GD_CHECK_MSG(w < 1e-9, "random model %d: |Δτ| %.3g", r, w);
    GD_CHECK_MSG(wa < 1e-9, "random model %d: rel |Δθ̈| %.3g", r, wa);
  }
}

/* 2 s of passive swing with MuJoCo's RK4 (mj_step, 1 ms) and gd_integrate_rk4
 * (1 ms): the same classical scheme on the same equations */
static void test_rk4_trajectory(void) {
  gdModel m = dyn_leg_model();
  char err[1000] = "";
  mjModel* mm = dyn_mujoco_load(&m, err, sizeof err);
  GD_CHECK_MSG(mm != NULL, "mj_loadXML: %s", err);
  if (!mm) return;
  mjData* md = mj_makeData(mm);
  gdData d;
  gd_data_init(&d);
  d.q[0] = 0.7, d.q[1] = -0.2, d.qd[1] = 3.0;
  d.tau_hip = 2.0, d.tau_knee = -1.0;
  md->qpos[0] = d.q[0], md->qpos[1] = d.q[0] + d.q[1];
  md->qvel[0] = d.qd[0], md->qvel[1] = d.qd[0] + d.qd[1];
  md->qfrc_applied[0] = d.tau_hip, md->qfrc_applied[1] = d.tau_knee;
  double worst = 0;
  for (int k = 0; k < 2000; k++) {
    mj_step(mm, md);
    GD_CHECK_EQ_INT(gd_integrate_rk4(&m, &d, 1e-3), GD_OK);
    worst = fmax(worst, fmax(fabs(md->qpos[0] - d.q[0]), fabs(md->qpos[1] - (d.q[0] + d.q[1]))));
  }
  printf("MuJoCo mj_step RK4 vs gd_integrate_rk4, 2 s at 1 ms: worst |Δθ| %.3g rad\n", worst);
  GD_CHECK(worst < 1e-9);
  GD_CHECK_NEAR(md->time, d.time, 1e-12);
  mj_deleteData(md);
  mj_deleteModel(mm);
}

int main(void) {
  test_against_mujoco();
  test_rk4_trajectory();
  return gd_test_result();
}
