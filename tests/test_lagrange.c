/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of src/core/lagrange.c and src/core/data.c: D, C·θ̇ and G against the
 * Lagrangian built independently from centre-of-mass positions, D symmetric
 * positive definite over the whole domain, hip-acceleration pseudo-forces,
 * energy. */
#include "gaitdyn/core/preset.h"
#include "dyn_models.h"
#include "test.h"

/* centre-of-mass positions [x1, y1, x2, y2] from the segment values
 * (hip at the origin, x forward, y up; θs backward +) */
static void com_pos(const gdModel* m, const double q[2], double p[4]) {
  const double l1 = m->thigh.length, a1 = m->thigh.com, a2 = m->shank.com;
  p[0] = a1 * sin(q[0]);
  p[1] = -a1 * cos(q[0]);
  p[2] = l1 * sin(q[0]) - a2 * sin(q[1]);
  p[3] = -l1 * cos(q[0]) - a2 * cos(q[1]);
}

/* kinetic energy from centre-of-mass velocities (finite differences of the
 * positions along qd) and segment rotation rates θ̇t and −θ̇s */
static double kinetic_from_positions(const gdModel* m, const double q[2], const double qd[2]) {
  const double e = 1e-6;
  double qp[2] = {q[0] + e * qd[0], q[1] + e * qd[1]}, qm[2] = {q[0] - e * qd[0], q[1] - e * qd[1]};
  double pp[4], pm[4], v[4];
  com_pos(m, qp, pp);
  com_pos(m, qm, pm);
  for (int i = 0; i < 4; i++) v[i] = (pp[i] - pm[i]) / (2 * e);
  return 0.5 * m->thigh.mass * (v[0] * v[0] + v[1] * v[1]) +
         0.5 * m->shank.mass * (v[2] * v[2] + v[3] * v[3]) +
         0.5 * m->thigh.inertia * qd[0] * qd[0] + 0.5 * m->shank.inertia * qd[1] * qd[1];
}

/* potential of gravity plus the hip-acceleration field: Σ mi (ax xi + (g+ay) yi) */
static double potential_from_positions(const gdModel* m, const double q[2], const double acc[2]) {
  double p[4];
  com_pos(m, q, p);
  const double gy = m->gravity + acc[1];
  return m->thigh.mass * (acc[0] * p[0] + gy * p[1]) + m->shank.mass * (acc[0] * p[2] + gy * p[3]);
}

/* D symmetric positive definite on a 1° grid of the whole torus and at random states */
static void test_mass_matrix_spd(void) {
  gdModel m = dyn_leg_model();
  gdData d;
  gd_data_init(&d);
  long bad = 0;
  double min_eig = 1e300;
  for (int i = -180; i <= 180; i++) {
    for (int j = -180; j <= 180; j++) {
      d.q[0] = i * M_PI / 180;
      d.q[1] = j * M_PI / 180;
      gd_lagrange(&m, &d);
      /* eigenvalues of a symmetric 2x2 */
      const double tr = d.M[0] + d.M[3], det = d.M[0] * d.M[3] - d.M[1] * d.M[2];
      const double lo = 0.5 * tr - sqrt(0.25 * tr * tr - det);
      if (d.M[1] != d.M[2] || !(lo > 0)) bad++;
      if (lo < min_eig) min_eig = lo;
    }
  }
  for (int k = 0; k < 100000; k++) {
    dyn_random_state(&d);
    d.q[0] = dyn_uniform(-50, 50); /* far outside ±π too */
    gd_lagrange(&m, &d);
    const double det = d.M[0] * d.M[3] - d.M[1] * d.M[2];
    if (d.M[1] != d.M[2] || !(d.M[0] > 0) || !(det > 0)) bad++;
  }
  GD_CHECK_EQ_INT(bad, 0);
  /* smallest eigenvalue over the domain is at cos θk = ±1: analytic value */
  const double tr = m.d11 + m.d22, det = m.d11 * m.d22 - m.h * m.h;
  GD_CHECK_NEAR(min_eig, 0.5 * tr - sqrt(0.25 * tr * tr - det), 1e-12);
  GD_CHECK(min_eig > 0.01);
}

/* the shipped presets too: D SPD on a 2° grid, det >= d11 d22 − h² > 0 */
static void test_presets_spd(void) {
  const char* const* names = gd_model_preset_names();
  int count = 0;
  for (; names && *names; names++, count++) {
    gdModel m;
    char err[256] = "";
    GD_CHECK_EQ_INT(gd_model_preset(&m, *names, err, sizeof err), GD_OK);
    GD_CHECK_MSG(m.d11 * m.d22 - m.h * m.h > 0, "preset %s", *names);
    gdData d;
    gd_data_init(&d);
    long bad = 0;
    for (int i = -90; i <= 90; i++)
      for (int j = -90; j <= 90; j++) {
        d.q[0] = i * M_PI / 90, d.q[1] = j * M_PI / 90;
        gd_lagrange(&m, &d);
        if (d.M[1] != d.M[2] || !(d.M[0] > 0) || !(d.M[0] * d.M[3] - d.M[1] * d.M[2] > 0)) bad++;
      }
    GD_CHECK_MSG(bad == 0, "preset %s: %ld states not SPD", *names, bad);
  }
  GD_CHECK(count >= 2);
}

/* ½ θ̇ᵀ D θ̇ equals the kinetic energy of the two bodies; G = ∂V/∂θ */
static void test_against_positions(void) {
  gdModel m = dyn_leg_model();
  gdData d;
  gd_data_init(&d);
  for (int k = 0; k < 2000; k++) {
    dyn_random_state(&d);
    gd_lagrange(&m, &d);
    const double T = 0.5 * (d.M[0] * d.qd[0] * d.qd[0] + 2 * d.M[1] * d.qd[0] * d.qd[1] +
                            d.M[3] * d.qd[1] * d.qd[1]);
    const double Tref = kinetic_from_positions(&m, d.q, d.qd);
    GD_CHECK_NEAR(T, Tref, 1e-7 * (1 + Tref));
    /* gravity (and hip acceleration) as the gradient of the potential */
    for (int a = 0; a < 2; a++) {
      d.hip_acc[0] = a ? dyn_uniform(-20, 20) : 0.0;
      d.hip_acc[1] = a ? dyn_uniform(-20, 20) : 0.0;
      gd_lagrange(&m, &d);
      for (int i = 0; i < 2; i++) {
        const double e = 1e-6;
        double qp[2] = {d.q[0], d.q[1]}, qm[2] = {d.q[0], d.q[1]};
        qp[i] += e;
        qm[i] -= e;
        const double dV = (potential_from_positions(&m, qp, d.hip_acc) -
                           potential_from_positions(&m, qm, d.hip_acc)) / (2 * e);
        GD_CHECK_NEAR(d.g[i], dV, 1e-6);
      }
    }
    d.hip_acc[0] = d.hip_acc[1] = 0.0;
  }
}

/* C θ̇ = Ḋ θ̇ − ½ ∂(θ̇ᵀ D θ̇)/∂θ (Euler-Lagrange), D derivatives by differences */
static void test_velocity_terms(void) {
  gdModel m = dyn_leg_model();
  gdData d, e;
  gd_data_init(&d);
  for (int k = 0; k < 2000; k++) {
    dyn_random_state(&d);
    gd_lagrange(&m, &d);
    double dM[2][4]; /* ∂D/∂θi */
    for (int i = 0; i < 2; i++) {
      const double h = 1e-6;
      e = d;
      e.q[i] += h;
      gd_lagrange(&m, &e);
      double Mp[4];
      memcpy(Mp, e.M, sizeof Mp);
      e.q[i] -= 2 * h;
      gd_lagrange(&m, &e);
      for (int j = 0; j < 4; j++) dM[i][j] = (Mp[j] - e.M[j]) / (2 * h);
    }
    const double* w = d.qd;
    for (int r = 0; r < 2; r++) {
      double c = 0;
      /* Ḋ θ̇, row r */
      for (int j = 0; j < 2; j++)
        c += (dM[0][2 * r + j] * w[0] + dM[1][2 * r + j] * w[1]) * w[j];
      /* − ½ θ̇ᵀ ∂D/∂θr θ̇ */
      c -= 0.5 * (dM[r][0] * w[0] * w[0] + 2 * dM[r][1] * w[0] * w[1] + dM[r][3] * w[1] * w[1]);
      GD_CHECK_NEAR(d.c[r], c, 1e-6 * (1 + fabs(c)));
    }
  }
}

/* docs/conventions.md §3 term by term at one hand-computed state */
static void test_closed_form(void) {
  gdModel m = dyn_leg_model();
  gdData d;
  gd_data_init(&d);
  d.q[0] = 0.4;
  d.q[1] = 0.9;
  d.qd[0] = 2.0;
  d.qd[1] = -3.0;
  gd_lagrange(&m, &d);
  const double m1 = 7.5, l1 = 0.429, a1 = 0.186, I1 = 0.1285, m2 = 4.575, a2 = 0.2545, I2 = 0.0633;
  GD_CHECK_NEAR(d.M[0], m1 * a1 * a1 + I1 + m2 * l1 * l1, 1e-14);
  GD_CHECK_NEAR(d.M[1], -m2 * l1 * a2 * cos(1.3), 1e-14);
  GD_CHECK_NEAR(d.M[3], m2 * a2 * a2 + I2, 1e-14);
  GD_CHECK_NEAR(d.c[0], m2 * l1 * a2 * sin(1.3) * 9.0, 1e-13);
  GD_CHECK_NEAR(d.c[1], m2 * l1 * a2 * sin(1.3) * 4.0, 1e-13);
  GD_CHECK_NEAR(d.g[0], (m1 * a1 + m2 * l1) * 9.81 * sin(0.4), 1e-13);
  GD_CHECK_NEAR(d.g[1], m2 * 9.81 * a2 * sin(0.9), 1e-13);
  /* a hip falling freely (a = −g ŷ) cancels gravity */
  d.hip_acc[1] = -9.81;
  gd_lagrange(&m, &d);
  GD_CHECK_NEAR(d.g[0], 0.0, 1e-13);
  GD_CHECK_NEAR(d.g[1], 0.0, 1e-13);
  /* a hip accelerating forward swings the leg back: G1 = mom1 ax cos θt > 0 */
  d.hip_acc[0] = 5.0;
  d.hip_acc[1] = 0.0;
  d.q[0] = d.q[1] = 0.0;
  gd_lagrange(&m, &d);
  GD_CHECK_NEAR(d.g[0], (m1 * a1 + m2 * l1) * 5.0, 1e-13);
  GD_CHECK_NEAR(d.g[1], -m2 * a2 * 5.0, 1e-13);
}

/* energies against positions; zero potential for the hanging leg */
static void test_energy(void) {
  gdModel m = dyn_leg_model();
  gdData d;
  gd_data_init(&d);
  double E[2];
  gd_energy(&m, &d, E);
  GD_CHECK_NEAR(E[0], 0.0, 0);
  GD_CHECK_NEAR(E[1], 0.0, 1e-15);
  const double zero[2] = {0, 0};
  const double V0 = potential_from_positions(&m, d.q, zero);
  for (int k = 0; k < 1000; k++) {
    dyn_random_state(&d);
    gd_energy(&m, &d, E);
    const double T = kinetic_from_positions(&m, d.q, d.qd);
    GD_CHECK_NEAR(E[0], T, 1e-7 * (1 + T));
    GD_CHECK_NEAR(E[1], potential_from_positions(&m, d.q, zero) - V0, 1e-12);
  }
}

/* data init: valve open, no warnings */
static void test_data_init(void) {
  gdData d;
  memset(&d, 0xff, sizeof d);
  gd_data_init(&d);
  GD_CHECK_NEAR(d.valve, 1.0, 0);
  GD_CHECK_NEAR(d.q[0], 0.0, 0);
  GD_CHECK_EQ_INT(d.index, 0);
  for (int i = 0; i < GD_NWARNING; i++) {
    GD_CHECK_EQ_INT(d.warning[i].count, 0);
    GD_CHECK_EQ_INT(d.warning[i].last_index, -1);
  }
}

/* the model's gd_model_finalize fills the same constants as docs/conventions.md §3 */
static void test_finalize_constants(void) {
  gdModel m = dyn_leg_model(), f = m;
  char err[256] = "";
  GD_CHECK_EQ_INT(gd_model_finalize(&f, err, sizeof err), GD_OK);
  GD_CHECK_NEAR(f.d11, m.d11, 1e-14);
  GD_CHECK_NEAR(f.d22, m.d22, 1e-14);
  GD_CHECK_NEAR(f.h, m.h, 1e-14);
  GD_CHECK_NEAR(f.g1, m.g1, 1e-13);
  GD_CHECK_NEAR(f.g2, m.g2, 1e-13);
}

int main(void) {
  test_data_init();
  test_finalize_constants();
  test_mass_matrix_spd();
  test_presets_spd();
  test_closed_form();
  test_against_positions();
  test_velocity_terms();
  test_energy();
  return gd_test_result();
}
