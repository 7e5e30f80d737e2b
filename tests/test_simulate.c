/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of src/trial/simulate.c: GSL's adaptive integration against the
 * fixed-step RK4 of the core, energy conservation, inputs as functions of
 * time and state, sample times, early stop and every error path. */
#include "dyn_models.h"
#include "gaitdyn/trial/simulate.h"
#include "core/internal.h"
#include "test.h"

/* constant inputs through the callback */
static gdStatus const_inputs(double t, const double q[2], const double qd[2], gdSimInputs* in,
                             void* user) {
  (void)t, (void)q, (void)qd;
  const double* v = user;
  in->tau_hip = v[0];
  in->tau_knee = v[1];
  in->valve = v[2];
  return GD_OK;
}

/* GSL rk8pd and rkf45 follow the same trajectory as 1e-4 s RK4 steps */
static void test_against_rk4(void) {
  gdModel m = dyn_leg_model();
  m.damper = gd_damper_default; /* orifice: a state-dependent torque */
  double inputs[3] = {5.0, -1.0, 0.5};
  gdSimSettings s = gd_simulate_default_settings;
  s.duration = 2.0;
  s.rate = 1000.0;
  s.abs_tol = s.rel_tol = 1e-12;
  s.input = const_inputs;
  s.user = inputs;
  gdData d0;
  gd_data_init(&d0);
  d0.q[0] = 0.5, d0.q[1] = 0.2, d0.qd[1] = -2.0;
  for (int meth = 0; meth < GD_NSIMMETHOD; meth++) {
    s.method = (gdSimMethod)meth;
    gdData d = d0;
    gdSimSample* out = NULL;
    size_t n = 0;
    GD_CHECK_EQ_INT(gd_simulate_alloc(&m, &d, &s, &out, &n), GD_OK);
    GD_CHECK_EQ_INT(n, 2001);
    /* the same with RK4, 10 steps per sample */
    gdData r = d0;
    r.tau_hip = inputs[0], r.tau_knee = inputs[1], r.valve = inputs[2];
    double worst = 0, worst_t = 0;
    for (size_t k = 0; out && k < n; k++) {
      worst = fmax(worst, fmax(fabs(out[k].q[0] - r.q[0]), fabs(out[k].q[1] - r.q[1])));
      worst = fmax(worst, 0.01 * fmax(fabs(out[k].qd[0] - r.qd[0]), fabs(out[k].qd[1] - r.qd[1])));
      worst_t = fmax(worst_t, fabs(out[k].time - (double)k / 1000.0));
      for (int j = 0; j < 10; j++) gd_integrate_rk4(&m, &r, 1e-4);
    }
    printf("GSL %s vs RK4 (1e-4 s) over 2 s with an orifice damper: worst |Δθ| %.3g rad\n",
           meth ? "rkf45" : "rk8pd", worst);
    GD_CHECK(worst < 1e-8);
    GD_CHECK(worst_t < 1e-12);
    /* the sample carries consistent inputs, damper torque and accelerations */
    if (out) {
      const gdSimSample* o = &out[700];
      gdData e;
      gd_data_init(&e);
      e.q[0] = o->q[0], e.q[1] = o->q[1], e.qd[0] = o->qd[0], e.qd[1] = o->qd[1];
      e.tau_hip = 5.0, e.tau_knee = -1.0, e.valve = 0.5;
      gd_forward(&m, &e);
      GD_CHECK_NEAR(o->qdd[0], e.qdd[0], 1e-12);
      GD_CHECK_NEAR(o->tau_damper, e.tau_damper, 1e-12);
      GD_CHECK_NEAR(o->tau_hip, 5.0, 0);
      GD_CHECK_NEAR(o->valve, 0.5, 0);
      /* d holds the final state */
      GD_CHECK_NEAR(d.time, 2.0, 1e-12);
      GD_CHECK_NEAR(d.q[0], out[n - 1].q[0], 0);
    }
    gd_free(out);
  }
}

/* undamped, no inputs: energy conserved to the tolerance */
static void test_energy(void) {
  gdModel m = dyn_leg_model();
  gdSimSettings s = gd_simulate_default_settings;
  s.duration = 10.0;
  s.rate = 100.0;
  gdData d;
  gd_data_init(&d);
  d.q[0] = 0.7, d.q[1] = -0.2, d.qd[1] = 3.0;
  gdSimSample* out = NULL;
  size_t n = 0;
  GD_CHECK_EQ_INT(gd_simulate_alloc(&m, &d, &s, &out, &n), GD_OK);
  GD_CHECK_EQ_INT(n, 1001);
  double worst = 0;
  const double E0 = out ? out[0].energy[0] + out[0].energy[1] : 0;
  for (size_t k = 0; out && k < n; k++)
    worst = fmax(worst, fabs(out[k].energy[0] + out[k].energy[1] - E0) / E0);
  printf("GSL rk8pd 10 s undamped: energy drift %.3g relative\n", worst);
  GD_CHECK(worst < 1e-8);
  gd_free(out);
}

/* a state-feedback knee torque holds the knee where it is told */
static gdStatus pd_knee(double t, const double q[2], const double qd[2], gdSimInputs* in,
                        void* user) {
  (void)t, (void)user;
  in->tau_knee = -200.0 * (q[0] + q[1] - 0.5) - 10.0 * (qd[0] + qd[1]);
  in->tau_hip = -200.0 * (q[0] - 0.3) - 10.0 * qd[0];
  return GD_OK;
}

static void test_feedback_input(void) {
  gdModel m = dyn_leg_model();
  gdSimSettings s = gd_simulate_default_settings;
  s.duration = 30.0;
  s.rate = 10.0;
  s.input = pd_knee;
  gdData d;
  gd_data_init(&d);
  static gdSimSample out[301];
  size_t n = 0;
  GD_CHECK_EQ_INT(gd_simulate_run(&m, &d, &s, out, 301, &n), GD_OK);
  GD_CHECK_EQ_INT(n, 301);
  /* at rest the PD torques balance gravity: G = Γ */
  gdData e = d;
  e.qdd[0] = e.qdd[1] = 0.0;
  gd_inverse(&m, &e);
  GD_CHECK_NEAR(d.qd[0], 0.0, 1e-6);
  GD_CHECK_NEAR(e.tau_knee, d.tau_knee, 1e-4);
  GD_CHECK_NEAR(e.tau_hip, d.tau_hip, 1e-4);
  GD_CHECK(fabs(d.q[0] - 0.3) < 0.1 && fabs(d.q[0] + d.q[1] - 0.5) < 0.1);
}

/* stop at the first sample where the thigh has swung behind the vertical */
static int thigh_behind(double t, const double q[2], const double qd[2], void* user) {
  (void)t, (void)qd, (void)user;
  return q[0] < 0;
}

static gdStatus failing_input(double t, const double q[2], const double qd[2], gdSimInputs* in,
                              void* user) {
  (void)q, (void)qd;
  const int mode = *(const int*)user;
  if (t > 0.25) {
    if (mode == 0) return GD_ERR_DOMAIN;
    in->tau_hip = NAN;
  }
  return GD_OK;
}

static void test_stop_and_errors(void) {
  gdModel m = dyn_leg_model();
  gdSimSettings s = gd_simulate_default_settings;
  s.stop = thigh_behind;
  gdData d;
  gd_data_init(&d);
  d.q[0] = 0.3;
  static gdSimSample out[1001];
  size_t n = 0;
  GD_CHECK_EQ_INT(gd_simulate_run(&m, &d, &s, out, 1001, &n), GD_OK);
  GD_CHECK(n > 10 && n < 1001);
  GD_CHECK(out[n - 1].q[0] < 0 && out[n - 2].q[0] >= 0);
  GD_CHECK_NEAR(d.time, out[n - 1].time, 0);

  /* bad settings and buffers: nothing written */
  gdSimSettings b = gd_simulate_default_settings;
  gd_data_init(&d);
  GD_CHECK_EQ_INT(gd_simulate_samples(&b), 1001);
  GD_CHECK_EQ_INT(gd_simulate_run(&m, &d, &b, out, 1000, &n), GD_ERR_ARG);
  GD_CHECK_EQ_INT(n, 0);
  b.rate = 0;
  GD_CHECK_EQ_INT(gd_simulate_run(&m, &d, &b, out, 1001, &n), GD_ERR_ARG);
  b = gd_simulate_default_settings;
  b.duration = NAN;
  GD_CHECK_EQ_INT(gd_simulate_samples(&b), 0);
  GD_CHECK_EQ_INT(gd_simulate_run(&m, &d, &b, out, 1001, &n), GD_ERR_ARG);
  b = gd_simulate_default_settings;
  b.abs_tol = 0;
  GD_CHECK_EQ_INT(gd_simulate_run(&m, &d, &b, out, 1001, &n), GD_ERR_ARG);
  b = gd_simulate_default_settings;
  b.method = GD_NSIMMETHOD;
  GD_CHECK_EQ_INT(gd_simulate_run(&m, &d, &b, out, 1001, &n), GD_ERR_ARG);

  /* the input's own failure, and a non-finite input, stop the run */
  b = gd_simulate_default_settings;
  int mode = 0;
  b.input = failing_input;
  b.user = &mode;
  gd_data_init(&d);
  GD_CHECK_EQ_INT(gd_simulate_run(&m, &d, &b, out, 1001, &n), GD_ERR_DOMAIN);
  GD_CHECK(n >= 250 && n <= 252);
  mode = 1;
  gd_data_init(&d);
  GD_CHECK_EQ_INT(gd_simulate_run(&m, &d, &b, out, 1001, &n), GD_ERR_NONFINITE);
  GD_CHECK(n >= 250 && n <= 252);
  GD_CHECK(d.warning[GD_WARN_NONFINITE].count >= 1);
  GD_CHECK(d.warning[GD_WARN_NONFINITE].last_index >= 250);
  GD_CHECK(isfinite(d.q[0]));

  /* too few steps allowed per interval */
  b = gd_simulate_default_settings;
  b.rate = 1.0;
  b.max_steps = 3;
  gd_data_init(&d);
  d.q[0] = 1.0;
  GD_CHECK_EQ_INT(gd_simulate_run(&m, &d, &b, out, 1001, &n), GD_ERR_DOMAIN);
  GD_CHECK_EQ_INT(n, 1);

  /* allocation failure and no leaks */
  gdi_alloc_reset_counters();
  gdi_alloc_fail_at(1);
  gdSimSample* p = (gdSimSample*)1;
  GD_CHECK_EQ_INT(gd_simulate_alloc(&m, &d, &gd_simulate_default_settings, &p, &n), GD_ERR_NOMEM);
  GD_CHECK(p == NULL);
  gdi_alloc_fail_at(0);
  GD_CHECK_EQ_INT(gd_simulate_alloc(&m, &d, &gd_simulate_default_settings, &p, &n), GD_OK);
  gd_free(p);
  gd_free(NULL);
  GD_CHECK_EQ_INT(gdi_alloc_outstanding(), 0);
}

int main(void) {
  test_against_rk4();
  test_energy();
  test_feedback_input();
  test_stop_and_errors();
  return gd_test_result();
}
