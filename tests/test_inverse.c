/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of src/core/inverse.c and src/core/inverse_batch.c: static equilibria, the
 * paper's eq. 1.6 with the eq. 3.6 constants on an analytic trajectory, the
 * damper split of the knee torque, and the batch path against the per-sample
 * path. */
#include "gaitdyn/core/preset.h"
#include "dyn_models.h"
#include "test.h"

/* static poses with torques known from statics */
static void test_statics(void) {
  gdModel m = dyn_leg_model();
  gdData d;
  gd_data_init(&d);
  const double mom1 = m.thigh.mass * m.thigh.com + m.shank.mass * m.thigh.length;
  const double mom2 = m.shank.mass * m.shank.com;
  /* thigh horizontal forward, shank hanging: only the hip holds the leg */
  d.q[0] = M_PI / 2;
  GD_CHECK_EQ_INT(gd_inverse(&m, &d), GD_OK);
  GD_CHECK_NEAR(d.tau_hip, mom1 * 9.81, 1e-12);
  GD_CHECK_NEAR(d.tau_knee, 0.0, 1e-12);
  /* whole leg straight and horizontal: the knee extends (τk < 0) against the
   * shank's weight, the hip carries the whole leg */
  d.q[1] = -M_PI / 2;
  GD_CHECK_EQ_INT(gd_inverse(&m, &d), GD_OK);
  GD_CHECK_NEAR(d.tau_knee, -mom2 * 9.81, 1e-12);
  GD_CHECK_NEAR(d.tau_hip, (mom1 + mom2) * 9.81, 1e-12);
}

/* the `paper` preset's row 2 is eq. 1.6 with the eq. 3.6 constants
 * m2 a2² = 0.0804, m2 l1 a2 = 0.2553, I2 = 0.032, m2 g a2 = 4.57168
 * (docs/paper-errata.md §7), written out by hand below */
static void test_paper_eq_1_6(void) {
  gdModel m;
  char err[256] = "";
  GD_CHECK_EQ_INT(gd_model_preset(&m, "paper", err, sizeof err), GD_OK);
  GD_CHECK_MSG(!strcmp(m.source, "paper"), "source %s", m.source);
  gdData d;
  gd_data_init(&d);
  double worst = 0, peak = 0;
  for (int k = 0; k <= 1000; k++) {
    /* analytic swing-like trajectory over 1 s */
    const double t = k * 1e-3, w = 2 * M_PI;
    const double th = 0.35 * sin(w * t) + 0.05, ts = 0.6 * sin(w * t - 1.2) + 0.4;
    const double thd = 0.35 * w * cos(w * t), tsd = 0.6 * w * cos(w * t - 1.2);
    const double thdd = -0.35 * w * w * sin(w * t), tsdd = -0.6 * w * w * sin(w * t - 1.2);
    d.q[0] = th, d.q[1] = ts, d.qd[0] = thd, d.qd[1] = tsd, d.qdd[0] = thdd, d.qdd[1] = tsdd;
    GD_CHECK_EQ_INT(gd_inverse(&m, &d), GD_OK);
    /* eq. 1.6 by hand */
    const double eq16 = 0.0804 * tsdd - 0.2553 * thdd * cos(th + ts) +
                        0.2553 * thd * thd * sin(th + ts) + 0.032 * tsdd + 4.57168 * sin(ts);
    const double e = fabs(d.tau_knee - eq16);
    if (e > worst) worst = e;
    if (fabs(eq16) > peak) peak = fabs(eq16);
  }
  printf("eq. 1.6: worst |Δτk| = %.3g N·m (peak %.3g N·m)\n", worst, peak);
  /* the preset reproduces the printed constants to their last digit */
  GD_CHECK(worst < 1e-9);
  GD_CHECK(peak > 1.0);
}

/* with a damper, tau_knee is the actuation beyond it: τk + τd = Γ2 */
static void test_damper_split(void) {
  gdModel m = dyn_leg_model();
  gdModel md = m;
  md.damper = gd_damper_default;
  for (int k = 0; k < 1000; k++) {
    gdData a, b;
    gd_data_init(&a);
    dyn_random_state(&a);
    a.valve = dyn_uniform(0.05, 1);
    b = a;
    GD_CHECK_EQ_INT(gd_inverse(&m, &a), GD_OK);
    GD_CHECK_EQ_INT(gd_inverse(&md, &b), GD_OK);
    GD_CHECK_NEAR(a.tau_damper, 0.0, 0);
    GD_CHECK_NEAR(b.tau_knee + b.tau_damper, a.tau_knee, 1e-9);
    GD_CHECK_NEAR(b.tau_hip, a.tau_hip, 1e-9);
    GD_CHECK(b.tau_damper * (b.qd[0] + b.qd[1]) <= 0);
  }
  /* non-finite input */
  gdData d;
  gd_data_init(&d);
  d.qdd[1] = NAN;
  d.tau_knee = 1.5;
  GD_CHECK_EQ_INT(gd_inverse(&m, &d), GD_ERR_NONFINITE);
  GD_CHECK_NEAR(d.tau_knee, 1.5, 0);
  GD_CHECK_EQ_INT(d.warning[GD_WARN_NONFINITE].count, 1);
}

/* batch inverse equals the per-sample path within 1e-9 N·m */
static void test_batch(void) {
  enum { N = 100003 };
  static double qt[N], qs[N], qdt[N], qds[N], qddt[N], qdds[N], u[N], th[N], tk[N];
  gdModel m = dyn_leg_model();
  for (int i = 0; i < N; i++) {
    gdData d;
    dyn_random_state(&d);
    qt[i] = d.q[0], qs[i] = d.q[1], qdt[i] = d.qd[0], qds[i] = d.qd[1];
    qddt[i] = d.qdd[0], qdds[i] = d.qdd[1];
    u[i] = dyn_uniform(0.0, 1.2);
  }
  for (int law = 0; law < 3; law++) {
    m.damper = gd_damper_default;
    m.damper.law = (gdDamperLaw)law;
    if (law == GD_DAMPER_VISCOUS) m.damper.friction = 0.0; /* both friction branches */
    for (int withu = 0; withu < 2; withu++) {
      GD_CHECK_EQ_INT(gd_inverse_batch(&m, N, qt, qs, qdt, qds, qddt, qdds, withu ? u : NULL, th, tk),
                      GD_OK);
      double worst = 0, big = 0;
      for (int i = 0; i < N; i++) {
        gdData d;
        gd_data_init(&d);
        d.q[0] = qt[i], d.q[1] = qs[i], d.qd[0] = qdt[i], d.qd[1] = qds[i];
        d.qdd[0] = qddt[i], d.qdd[1] = qdds[i];
        d.valve = withu ? u[i] : 1.0;
        gd_inverse(&m, &d);
        /* 1e-9 N·m absolute up to 1000 N·m (every physical torque); beyond, the
         * random valve near its minimum makes orifice torques of 1e5 N·m and the
         * bound becomes 1e-12 relative */
        const double scale = fmax(1.0, fabs(d.tau_knee) / 1000.0);
        worst = fmax(worst, fmax(fabs(d.tau_hip - th[i]), fabs(d.tau_knee - tk[i])) / scale);
        big = fmax(big, fabs(d.tau_knee));
      }
      printf("batch vs per-sample, law %d, valve %s: worst %.3g N·m (scaled; largest |τk| %.3g N·m)\n",
             law, withu ? "array" : "open", worst, big);
      GD_CHECK(worst < 1e-9);
    }
  }
  /* non-finite input anywhere, bad arguments, empty batch */
  qs[N - 2] = NAN;
  GD_CHECK_EQ_INT(gd_inverse_batch(&m, N, qt, qs, qdt, qds, qddt, qdds, NULL, th, tk),
                  GD_ERR_NONFINITE);
  qs[N - 2] = 0.0;
  qddt[7] = -INFINITY;
  GD_CHECK_EQ_INT(gd_inverse_batch(&m, N, qt, qs, qdt, qds, qddt, qdds, NULL, th, tk),
                  GD_ERR_NONFINITE);
  qddt[7] = 0.0;
  u[5] = NAN;
  GD_CHECK_EQ_INT(gd_inverse_batch(&m, N, qt, qs, qdt, qds, qddt, qdds, u, th, tk),
                  GD_ERR_NONFINITE);
  GD_CHECK_EQ_INT(gd_inverse_batch(&m, N, qt, NULL, qdt, qds, qddt, qdds, NULL, th, tk),
                  GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_inverse_batch(&m, 0, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL),
                  GD_OK);
}

int main(void) {
  test_statics();
  test_paper_eq_1_6();
  test_damper_split();
  test_batch();
  return gd_test_result();
}
