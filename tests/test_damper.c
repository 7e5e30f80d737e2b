/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of src/core/damper.c: geometry (law of cosines, moment arm = dℓ/dθk),
 * the force laws by hand, valve clamping, and that the damper never adds
 * energy: τd·θ̇k <= 0 everywhere, and a damped swing loses energy. */
#include "dyn_models.h"
#include "test.h"

/* ℓ by the law of cosines and r = dℓ/dθk by central differences */
static void test_geometry(void) {
  const gdDamper dp = gd_damper_default;
  /* γ = 90°: ℓ = sqrt(s² + b²), r = s b / ℓ */
  const double tk90 = M_PI / 2 - dp.beta;
  const double l90 = sqrt(dp.s * dp.s + dp.b * dp.b);
  GD_CHECK_NEAR(gd_damper_length(&dp, tk90), l90, 1e-15);
  GD_CHECK_NEAR(gd_damper_moment_arm(&dp, tk90), dp.s * dp.b / l90, 1e-15);
  /* γ = 0: ℓ = |b − s| */
  GD_CHECK_NEAR(gd_damper_length(&dp, -dp.beta), dp.b - dp.s, 1e-12);
  for (int i = -10; i <= 140; i++) {
    const double tk = i * M_PI / 180, e = 1e-6;
    const double fd = (gd_damper_length(&dp, tk + e) - gd_damper_length(&dp, tk - e)) / (2 * e);
    GD_CHECK_NEAR(gd_damper_moment_arm(&dp, tk), fd, 1e-9);
    GD_CHECK(gd_damper_length(&dp, tk) > 0);
  }
  /* pins coincide: no length, no moment arm, no NaN */
  gdDamper z = dp;
  z.b = z.s;
  GD_CHECK_NEAR(gd_damper_moment_arm(&z, -z.beta), 0.0, 0);
}

/* the force laws at one speed, by hand */
static void test_force_laws(void) {
  gdDamper dp = gd_damper_default;
  dp.friction = 0.0;
  const double xd = 0.2, u = 0.5;
  /* orifice: F = −ρ Ap³ ẋ² / (2 Cd² (u Ao)²) */
  const double Ao = u * dp.orifice_area;
  const double fo = -dp.density * pow(dp.piston_area, 3) * xd * xd / (2 * dp.discharge * dp.discharge * Ao * Ao);
  GD_CHECK_NEAR(gd_damper_force(&dp, xd, u), fo, 1e-9 * fabs(fo));
  GD_CHECK_NEAR(gd_damper_force(&dp, -xd, u), -fo, 1e-9 * fabs(fo));
  /* the same as Ap·Δp with the flow Q = Ap ẋ through the orifice */
  const double Q = dp.piston_area * xd;
  const double dpress = dp.density * Q * Q / (2 * dp.discharge * dp.discharge * Ao * Ao);
  GD_CHECK_NEAR(-gd_damper_force(&dp, xd, u), dp.piston_area * dpress, 1e-9 * fabs(fo));
  /* halving the opening quadruples the orifice force */
  GD_CHECK_NEAR(gd_damper_force(&dp, xd, 0.25), 4 * fo, 1e-9 * fabs(fo));
  /* viscous: F = −c ẋ / u */
  dp.law = GD_DAMPER_VISCOUS;
  GD_CHECK_NEAR(gd_damper_force(&dp, xd, u), -dp.viscous * xd / u, 1e-9);
  /* the valve clamps to [min_opening, 1]; NaN means closed as far as allowed */
  GD_CHECK_NEAR(gd_damper_force(&dp, xd, 3.0), -dp.viscous * xd, 1e-9);
  GD_CHECK_NEAR(gd_damper_force(&dp, xd, 0.0), -dp.viscous * xd / dp.min_opening, 1e-6);
  GD_CHECK_NEAR(gd_damper_force(&dp, xd, NAN), -dp.viscous * xd / dp.min_opening, 1e-6);
  /* friction is smooth at rest, saturates at Fc */
  dp.friction = 5.0;
  GD_CHECK_NEAR(gd_damper_force(&dp, 0.0, 1.0), 0.0, 0);
  dp.law = GD_DAMPER_ORIFICE;
  GD_CHECK_NEAR(gd_damper_force(&dp, 1e-9, 1.0), -5.0 * tanh(1e-6), 1e-9);
  const double f1 = gd_damper_force(&dp, 0.05, 1.0);
  dp.friction = 0.0;
  GD_CHECK_NEAR(f1 - gd_damper_force(&dp, 0.05, 1.0), -5.0, 1e-9);
  /* no damper */
  dp.law = GD_DAMPER_NONE;
  GD_CHECK_NEAR(gd_damper_torque(&dp, 0.5, 3.0, 1.0), 0.0, 0);
}

/* power τd θ̇k <= 0 for random states, openings and laws; flexion is resisted */
static void test_never_adds_energy(void) {
  long bad = 0;
  double most = -1e300;
  for (int law = GD_DAMPER_VISCOUS; law <= GD_DAMPER_ORIFICE; law++) {
    gdDamper dp = gd_damper_default;
    dp.law = (gdDamperLaw)law;
    for (int k = 0; k < 200000; k++) {
      dp.friction = k % 2 ? 5.0 : 0.0;
      const double tk = dyn_uniform(-0.3, 2.6), w = dyn_uniform(-20, 20), u = dyn_uniform(-0.5, 1.5);
      const double P = gd_damper_torque(&dp, tk, w, u) * w;
      if (!(P <= 0)) bad++;
      if (P > most) most = P;
    }
    GD_CHECK(gd_damper_torque(&dp, 0.5, 3.0, 1.0) < 0);
    GD_CHECK(gd_damper_torque(&dp, 0.5, -3.0, 1.0) > 0);
  }
  printf("damper power: max %.3g W over 400000 random states (must be <= 0)\n", most);
  GD_CHECK_EQ_INT(bad, 0);
}

/* the pipeline stage: valve warnings, knee angle and rate from θt + θs */
static void test_passive_stage(void) {
  gdModel m = dyn_leg_model();
  m.damper = gd_damper_default;
  gdData d;
  gd_data_init(&d);
  d.q[0] = 0.3, d.q[1] = 0.4, d.qd[0] = 1.0, d.qd[1] = 2.0;
  d.index = 9;
  gd_passive(&m, &d);
  GD_CHECK_NEAR(d.tau_damper, gd_damper_torque(&m.damper, 0.7, 3.0, 1.0), 0);
  GD_CHECK_EQ_INT(d.warning[GD_WARN_VALVE].count, 0);
  d.valve = 0.0;
  gd_passive(&m, &d);
  GD_CHECK_EQ_INT(d.warning[GD_WARN_VALVE].count, 1);
  GD_CHECK_EQ_INT(d.warning[GD_WARN_VALVE].last_index, 9);
  GD_CHECK_NEAR(d.valve, 0.0, 0);
  GD_CHECK_NEAR(d.tau_damper, gd_damper_torque(&m.damper, 0.7, 3.0, m.damper.min_opening), 0);
}

/* a damped passive swing: total energy never rises, and it falls */
static void test_damped_swing(void) {
  const gdDamperLaw laws[2] = {GD_DAMPER_VISCOUS, GD_DAMPER_ORIFICE};
  for (int l = 0; l < 2; l++) {
    gdModel m = dyn_leg_model();
    m.damper = gd_damper_default;
    m.damper.law = laws[l];
    gdData d;
    gd_data_init(&d);
    d.q[0] = 0.6;
    d.q[1] = 0.5;
    d.valve = 0.3;
    double E[2], prev, first;
    gd_energy(&m, &d, E);
    prev = first = E[0] + E[1];
    long rises = 0;
    for (int k = 0; k < 3000; k++) {
      GD_CHECK_EQ_INT(gd_integrate_rk4(&m, &d, 1e-3), GD_OK);
      gd_energy(&m, &d, E);
      if (E[0] + E[1] > prev + 1e-9 * first) rises++;
      prev = E[0] + E[1];
    }
    printf("damped swing (law %d): energy %.4g J -> %.4g J in 3 s\n", laws[l], first, prev);
    GD_CHECK_EQ_INT(rises, 0);
    GD_CHECK(prev < 0.5 * first);
  }
}

int main(void) {
  test_geometry();
  test_force_laws();
  test_never_adds_energy();
  test_passive_stage();
  test_damped_swing();
  return gd_test_result();
}
