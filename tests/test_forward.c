/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of src/core/forward.c: forward∘inverse round trip, the self-check, known
 * accelerations, singular and non-finite handling with warnings. */
#include "dyn_models.h"
#include "test.h"

/* torques -> forward -> inverse recovers the torques (1e-9 N·m), all laws */
static void test_round_trip(void) {
  gdModel m = dyn_leg_model();
  const gdDamperLaw laws[3] = {GD_DAMPER_NONE, GD_DAMPER_VISCOUS, GD_DAMPER_ORIFICE};
  double worst = 0;
  for (int l = 0; l < 3; l++) {
    m.damper.law = laws[l];
    for (int k = 0; k < 20000; k++) {
      gdData d;
      gd_data_init(&d);
      dyn_random_state(&d);
      d.tau_hip = dyn_uniform(-150, 150);
      d.tau_knee = dyn_uniform(-80, 80);
      d.valve = dyn_uniform(0.05, 1.0);
      if (k % 2) d.hip_acc[0] = dyn_uniform(-10, 10), d.hip_acc[1] = dyn_uniform(-10, 10);
      const double th = d.tau_hip, tk = d.tau_knee;
      GD_CHECK_EQ_INT(gd_forward(&m, &d), GD_OK);
      gdData i = d;
      i.tau_hip = i.tau_knee = 0.0;
      GD_CHECK_EQ_INT(gd_inverse(&m, &i), GD_OK);
      const double e = fmax(fabs(i.tau_hip - th), fabs(i.tau_knee - tk));
      if (e > worst) worst = e;
      /* the stored self-check agrees */
      GD_CHECK_EQ_INT(gd_check_fwdinv(&m, &d), GD_OK);
      GD_CHECK(fabs(d.fwdinv[0]) < 1e-9 && fabs(d.fwdinv[1]) < 1e-9);
    }
  }
  printf("forward∘inverse worst torque error: %.3g N·m\n", worst);
  GD_CHECK(worst < 1e-9);
}

/* resting hanging leg: no acceleration; hip torque alone at rest: D θ̈ = [T1, 0] */
static void test_known_accelerations(void) {
  gdModel m = dyn_leg_model();
  gdData d;
  gd_data_init(&d);
  GD_CHECK_EQ_INT(gd_forward(&m, &d), GD_OK);
  GD_CHECK_NEAR(d.qdd[0], 0.0, 0);
  GD_CHECK_NEAR(d.qdd[1], 0.0, 0);
  d.tau_hip = 10.0;
  GD_CHECK_EQ_INT(gd_forward(&m, &d), GD_OK);
  /* straight leg: D = [d11, −h; −h, d22] */
  const double det = m.d11 * m.d22 - m.h * m.h;
  GD_CHECK_NEAR(d.qdd[0], m.d22 * 10.0 / det, 1e-12);
  GD_CHECK_NEAR(d.qdd[1], m.h * 10.0 / det, 1e-12);
  /* a hip torque flexes the thigh and swings the shank backward (θ̈s > 0) */
  GD_CHECK(d.qdd[0] > 0 && d.qdd[1] > 0);
  /* a pure knee torque at rest accelerates θk = θt + θs */
  d.tau_hip = 0.0;
  d.tau_knee = 5.0;
  GD_CHECK_EQ_INT(gd_forward(&m, &d), GD_OK);
  GD_CHECK(d.qdd[0] + d.qdd[1] > 0);
  /* the thigh alone at 90° with the shank hanging: θ̈t from gravity only */
  gd_data_init(&d);
  d.q[0] = M_PI / 2;
  GD_CHECK_EQ_INT(gd_forward(&m, &d), GD_OK);
  GD_CHECK_NEAR(d.qdd[0], -m.g1 / m.d11, 1e-12);
  GD_CHECK_NEAR(d.qdd[1], 0.0, 1e-12);
}

/* a degenerate model (det D = 0 at θk = 0) and non-finite inputs */
static void test_failures(void) {
  gdModel m = dyn_leg_model();
  m.h = sqrt(m.d11 * m.d22);
  gdData d;
  gd_data_init(&d);
  d.index = 42;
  d.qdd[0] = 7.0;
  GD_CHECK_EQ_INT(gd_forward(&m, &d), GD_ERR_SINGULAR);
  GD_CHECK_EQ_INT(d.warning[GD_WARN_SINGULAR].count, 1);
  GD_CHECK_EQ_INT(d.warning[GD_WARN_SINGULAR].last_index, 42);
  GD_CHECK_NEAR(d.qdd[0], 7.0, 0);
  /* away from θk = 0 the same model is solvable */
  d.q[0] = 0.5;
  GD_CHECK_EQ_INT(gd_forward(&m, &d), GD_OK);

  m = dyn_leg_model();
  gd_data_init(&d);
  d.index = 3;
  d.tau_knee = NAN;
  GD_CHECK_EQ_INT(gd_forward(&m, &d), GD_ERR_NONFINITE);
  GD_CHECK_EQ_INT(d.warning[GD_WARN_NONFINITE].count, 1);
  GD_CHECK_EQ_INT(d.warning[GD_WARN_NONFINITE].last_index, 3);
  d.tau_knee = 0.0;
  d.qd[1] = INFINITY;
  GD_CHECK_EQ_INT(gd_forward(&m, &d), GD_ERR_NONFINITE);
  GD_CHECK_EQ_INT(d.warning[GD_WARN_NONFINITE].count, 2);
  d.qd[1] = 0.0;
  d.tau_hip = 1e308;
  d.tau_knee = -1e308;
  d.q[0] = 1.0;
  GD_CHECK_EQ_INT(gd_forward(&m, &d), GD_ERR_NONFINITE);
  GD_CHECK_EQ_INT(gd_check_fwdinv(&m, &d), GD_ERR_NONFINITE);
}

int main(void) {
  test_known_accelerations();
  test_round_trip();
  test_failures();
  return gd_test_result();
}
