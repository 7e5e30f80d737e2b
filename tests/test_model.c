/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests of src/core/model.c: validation of every field class, derived constants,
 * the paper preset against eq. 3.6's constants, lumping and prostheses. */
#include <math.h>
#include <string.h>

#include "gaitdyn/core/anthro.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/preset.h"
#include "test.h"

/* a valid hand-made model */
static void valid(gdModel* m) {
  gd_model_init(m);
  m->thigh = (gdSegment){8.0, 0.42, 0.18, 0.14};
  m->shank = (gdSegment){3.5, 0.43, 0.25, 0.06};
}

/* finalize fails with GD_ERR_MODEL and the message names the field */
static void expect_bad(const gdModel* in, const char* field) {
  gdModel m = *in;
  char err[256] = "";
  gdStatus s = gd_model_finalize(&m, err, sizeof err);
  GD_CHECK_MSG(s == GD_ERR_MODEL, "field %s: status %d", field, (int)s);
  GD_CHECK_MSG(strstr(err, field) != NULL, "message '%s' does not name '%s'", err, field);
}

static void test_validation(void) {
  gdModel m;
  char err[256];
  valid(&m);
  GD_CHECK(gd_model_finalize(&m, err, sizeof err) == GD_OK);
  GD_CHECK(gd_model_finalize(NULL, err, sizeof err) == GD_ERR_ARG);
  GD_CHECK(gd_model_finalize(&m, NULL, 0) == GD_OK);

  /* an empty model fails */
  gdModel e;
  gd_model_init(&e);
  GD_CHECK(gd_model_finalize(&e, NULL, 0) == GD_ERR_MODEL);

  /* each bad value class */
  gdModel b;
  b = m; b.thigh.mass = 0; expect_bad(&b, "thigh.mass");
  b = m; b.thigh.mass = -1; expect_bad(&b, "thigh.mass");
  b = m; b.shank.mass = NAN; expect_bad(&b, "shank.mass");
  b = m; b.thigh.length = 0; expect_bad(&b, "thigh.length");
  b = m; b.shank.length = INFINITY; expect_bad(&b, "shank.length");
  b = m; b.thigh.inertia = 0; expect_bad(&b, "thigh.inertia");
  b = m; b.shank.inertia = -0.01; expect_bad(&b, "shank.inertia");
  b = m; b.thigh.com = -0.01; expect_bad(&b, "thigh.com");
  b = m; b.shank.com = 0.44; expect_bad(&b, "shank.com");
  b = m; b.shank.com = NAN; expect_bad(&b, "shank.com");
  b = m; b.gravity = 0; expect_bad(&b, "gravity");
  b = m; b.gravity = -9.81; expect_bad(&b, "gravity");
  b = m; b.gravity = NAN; expect_bad(&b, "gravity");
  b = m; b.knee_min = 1.0; b.knee_max = 0.5; expect_bad(&b, "knee_min");
  b = m; b.knee_max = 4.0; expect_bad(&b, "knee_max");
  b = m; b.knee_min = NAN; expect_bad(&b, "knee_min");
  /* centre of mass exactly at the ends is allowed */
  b = m; b.shank.com = b.shank.length;
  GD_CHECK(gd_model_finalize(&b, NULL, 0) == GD_OK);

  /* damper checked only when a law is set */
  b = m; b.damper.s = -1;
  GD_CHECK(gd_model_finalize(&b, NULL, 0) == GD_OK);
  gdModel v = m;
  v.damper.law = GD_DAMPER_VISCOUS;
  v.damper.s = 0.05; v.damper.b = 0.2; v.damper.beta = 0.3; v.damper.viscous = 500;
  GD_CHECK(gd_model_finalize(&v, err, sizeof err) == GD_OK);
  b = v; b.damper.s = 0; expect_bad(&b, "damper.s");
  b = v; b.damper.b = NAN; expect_bad(&b, "damper.b");
  b = v; b.damper.beta = 0; expect_bad(&b, "damper.beta");
  b = v; b.damper.beta = 0.1; /* 0.1 + knee_min (-0.17) <= 0: pins cross */
  expect_bad(&b, "damper.beta");
  b = v; b.damper.viscous = 0; expect_bad(&b, "damper.viscous");
  b = v; b.damper.friction = -1; expect_bad(&b, "damper.friction");
  b = v; b.damper.min_opening = 0; expect_bad(&b, "damper.min_opening");
  b = v; b.damper.min_opening = 1.5; expect_bad(&b, "damper.min_opening");
  b = v; b.damper.law = (gdDamperLaw)7; expect_bad(&b, "damper.law");
  gdModel o = v;
  o.damper.law = GD_DAMPER_ORIFICE;
  o.damper.piston_area = 5e-4; o.damper.orifice_area = 2e-6; o.damper.discharge = 0.7;
  o.damper.density = 870;
  GD_CHECK(gd_model_finalize(&o, err, sizeof err) == GD_OK);
  b = o; b.damper.orifice_area = 0; expect_bad(&b, "damper.orifice_area");
  b = o; b.damper.discharge = 1.2; expect_bad(&b, "damper.discharge");
  b = o; b.damper.density = -1; expect_bad(&b, "damper.density");
  b = o; b.damper.piston_area = NAN; expect_bad(&b, "damper.piston_area");
}

/* derived constants equal the docs/conventions.md §3 expressions, and D is positive definite */
static void test_derived(void) {
  gdModel m;
  valid(&m);
  GD_CHECK(gd_model_finalize(&m, NULL, 0) == GD_OK);
  const double m1 = 8.0, a1 = 0.18, i1 = 0.14, l1 = 0.42, m2 = 3.5, a2 = 0.25, i2 = 0.06;
  GD_CHECK_NEAR(m.d11, m1 * a1 * a1 + i1 + m2 * l1 * l1, 1e-15);
  GD_CHECK_NEAR(m.d22, m2 * a2 * a2 + i2, 1e-15);
  GD_CHECK_NEAR(m.h, m2 * l1 * a2, 1e-15);
  GD_CHECK_NEAR(m.g1, (m1 * a1 + m2 * l1) * 9.81, 1e-13);
  GD_CHECK_NEAR(m.g2, m2 * a2 * 9.81, 1e-13);
  /* det D(θk) = d11 d22 - h² cos² θk > 0 for every knee angle */
  for (int i = 0; i <= 360; i++) {
    double c = cos(i * 3.14159265358979323846 / 180.0);
    GD_CHECK(m.d11 * m.d22 - m.h * m.h * c * c > 0.0);
  }
}

/* the paper preset gives back the constants of eq. 3.6 */
static void test_paper(void) {
  gdModel m;
  char err[256] = "";
  GD_CHECK(gd_model_preset(&m, "paper", err, sizeof err) == GD_OK);
  GD_CHECK(!strcmp(m.source, "paper"));
  GD_CHECK_NEAR(m.shank.mass * m.shank.com * m.shank.com, 0.0804, 1e-12);
  GD_CHECK_NEAR(m.h, 0.2553, 1e-12);
  GD_CHECK_NEAR(m.shank.inertia, 0.032, 1e-15);
  GD_CHECK_NEAR(m.g2, 4.57168, 1e-12);
  GD_CHECK_NEAR(m.d22, 0.0804 + 0.032, 1e-12);
  GD_CHECK_NEAR(m.gravity, 9.81, 0);
  /* rounded values of docs/paper-errata.md §7 */
  GD_CHECK_NEAR(m.shank.mass, 2.701, 5e-4);
  GD_CHECK_NEAR(m.shank.com, 0.1725, 5e-5);
  GD_CHECK_NEAR(m.thigh.length, 0.5478, 5e-5);
  /* thigh from Winter for the implied 44.28 kg body */
  GD_CHECK_NEAR(m.thigh.mass, 0.1 * m.shank.mass / 0.061, 1e-12);
  GD_CHECK_NEAR(m.thigh.com, 0.433 * 0.547828, 1e-4);
  GD_CHECK_NEAR(m.thigh.inertia, m.thigh.mass * pow(0.323 * m.thigh.length, 2), 1e-12);
  GD_CHECK(m.shank.length > m.shank.com);
  /* winter75 and unknown names */
  GD_CHECK(gd_model_preset(&m, "winter75", err, sizeof err) == GD_OK);
  GD_CHECK_NEAR(m.thigh.mass, 7.5, 1e-12);
  GD_CHECK(gd_model_preset(&m, "nope", err, sizeof err) == GD_ERR_ARG);
  GD_CHECK(strstr(err, "nope") && strstr(err, "paper"));
  const char* const* names = gd_model_preset_names();
  GD_CHECK(!strcmp(names[0], "paper") && names[2] == NULL);
}

/* parallel-axis lumping: two point masses, and a known rod + disc */
static void test_lump(void) {
  gdSegment a = {2.0, 1.0, 0.25, 0.0}, r;
  GD_CHECK(gd_model_lump(&r, &a, 2.0, 0.75, 0.0) == GD_OK);
  GD_CHECK_NEAR(r.mass, 4.0, 1e-15);
  GD_CHECK_NEAR(r.com, 0.5, 1e-15);
  GD_CHECK_NEAR(r.inertia, 4.0 * 0.25 * 0.25, 1e-15);
  GD_CHECK_NEAR(r.length, 1.0, 0);
  /* inertia about the proximal joint is additive: I_c + m c² = Σ (I_i + m_i p_i²) */
  gdSegment s = {3.0, 0.4, 0.17, 0.05};
  GD_CHECK(gd_model_lump(&r, &s, 1.1, 0.45, 0.004) == GD_OK);
  GD_CHECK_NEAR(r.inertia + r.mass * r.com * r.com,
                0.05 + 3.0 * 0.17 * 0.17 + 0.004 + 1.1 * 0.45 * 0.45, 1e-14);
  GD_CHECK(gd_model_lump(&r, &s, 0.0, 0.0, 0.0) == GD_OK);
  GD_CHECK_NEAR(r.inertia, s.inertia, 1e-15);
  GD_CHECK(gd_model_lump(&r, &s, -1.0, 0.0, 0.0) == GD_ERR_ARG);
  GD_CHECK(gd_model_lump(&r, &s, 1.0, NAN, 0.0) == GD_ERR_ARG);
}

/* a prosthesis replaces the shank, keeps the thigh, and validates its fields */
static void test_prosthesis(void) {
  gdModel m;
  char err[256] = "";
  GD_CHECK(gd_anthro_model(&m, &gd_anthro_default_input, err, sizeof err) == GD_OK);
  gdSegment thigh = m.thigh;
  gdProsthesis p = {{1.2, 0.42, 0.15, 0.012}, 0.6, 0.04, 0.0015};
  GD_CHECK(gd_model_prosthesis(&m, &p, err, sizeof err) == GD_OK);
  GD_CHECK(!strcmp(m.source, "winter2009+prosthesis"));
  GD_CHECK_NEAR(m.thigh.mass, thigh.mass, 0);
  GD_CHECK_NEAR(m.shank.mass, 1.8, 1e-15);
  GD_CHECK_NEAR(m.shank.length, 0.42, 0);
  GD_CHECK_NEAR(m.shank.com, (1.2 * 0.15 + 0.6 * 0.46) / 1.8, 1e-15);
  GD_CHECK_NEAR(m.d22, m.shank.mass * m.shank.com * m.shank.com + m.shank.inertia, 1e-15);
  /* a lighter shank lowers the coupling term */
  GD_CHECK(m.h < 0.7 * (3.49 + 1.09) * 0.429 * 0.261);
  /* bad fields */
  gdProsthesis b = p;
  b.foot_mass = -0.1;
  GD_CHECK(gd_model_prosthesis(&m, &b, err, sizeof err) == GD_ERR_MODEL);
  GD_CHECK(strstr(err, "prosthesis.foot_mass") != NULL);
  b = p;
  b.shank.inertia = 0;
  GD_CHECK(gd_model_prosthesis(&m, &b, err, sizeof err) == GD_ERR_MODEL);
  GD_CHECK(strstr(err, "prosthesis.shank.inertia") != NULL);
  b = p;
  b.foot_mass = 20.0; /* com beyond the ankle */
  GD_CHECK(gd_model_prosthesis(&m, &b, err, sizeof err) == GD_ERR_MODEL);
  GD_CHECK(strstr(err, "beyond the ankle") != NULL);
}

int main(void) {
  test_validation();
  test_derived();
  test_paper();
  test_lump();
  test_prosthesis();
  return gd_test_result();
}
