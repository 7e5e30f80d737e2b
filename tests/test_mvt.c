/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of the Anderson 2007 maximum-voluntary-torque model (src/core/mvt.c):
 * the table's own test values (docs/methods.md §3.2), the algebraic identities of
 * every row (f(C4) = 0.75, f(C5) = 0.5, f(ω_max) = 0, continuity at ω = 0),
 * the documented artefacts and the angle/velocity convention mapping. */
#include <math.h>

#include "gaitdyn/core/mvt.h"
#include "test.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

static const gdMvtSubject young_male = {GD_MVT_MALE, GD_MVT_AGE_18_25, 75.0, 1.75};

/* argmax of the isometric active torque over -90..180 deg by a fine scan */
static void isometric_peak(gdMvtJoint j, gdMvtDirection d, double* peak, double* at) {
  gdMvtSettings st = gd_mvt_default_settings;
  st.include_passive = 0;
  *peak = -1.0;
  *at = 0.0;
  for (double th = -90.0 * DEG; th <= 180.0 * DEG; th += 0.01 * DEG) {
    gdMvtResult r;
    gd_mvt_torque(&young_male, j, d, th, 0.0, &st, &r);
    if (r.total > *peak) {
      *peak = r.total;
      *at = th;
    }
  }
}

/* docs/methods.md §3.2 test-value table, young male 75 kg, 1.75 m */
static void test_table_values(void) {
  static const struct {
    gdMvtJoint j;
    gdMvtDirection d;
    double t0, c3_deg, wmax;
  } rows[] = {
      {GD_MVT_HIP, GD_MVT_EXTENSION, 207.3, 53.4, 6.52},
      {GD_MVT_HIP, GD_MVT_FLEXION, 145.5, -12.3, 8.86},
      {GD_MVT_KNEE, GD_MVT_EXTENSION, 209.9, 64.9, 20.0},
      {GD_MVT_KNEE, GD_MVT_FLEXION, 112.0, 29.9, 26.6},
      {GD_MVT_ANKLE, GD_MVT_EXTENSION, 122.3, 23.4, INFINITY},
      {GD_MVT_ANKLE, GD_MVT_FLEXION, 42.5, -10.7, 17.3},
  };
  for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
    double peak, at;
    isometric_peak(rows[i].j, rows[i].d, &peak, &at);
    GD_CHECK_NEAR(peak, rows[i].t0, 0.05);
    GD_CHECK_NEAR(at / DEG, rows[i].c3_deg, 0.05);
    const gdMvtParams* p = gd_mvt_params(rows[i].j, rows[i].d, GD_MVT_MALE, GD_MVT_AGE_18_25);
    double wm = gd_mvt_omega_max(p);
    if (isinf(rows[i].wmax))
      GD_CHECK(isinf(wm));
    else
      GD_CHECK_NEAR(wm, rows[i].wmax, 0.05);
  }
  /* the headline values, with the passive part included */
  gdMvtResult r;
  GD_CHECK(gd_mvt_torque(&young_male, GD_MVT_KNEE, GD_MVT_EXTENSION, 64.9 * DEG, 0.0, NULL, &r) == GD_OK);
  GD_CHECK_NEAR(r.total, 209.9, 0.1);
  GD_CHECK(fabs(r.passive) < 0.1); /* knee-extension passive is -6.25 e^(-4.521 θ): tiny at 65 deg */
  GD_CHECK(gd_mvt_torque(&young_male, GD_MVT_KNEE, GD_MVT_FLEXION, 29.9 * DEG, 0.0, NULL, &r) == GD_OK);
  GD_CHECK_NEAR(r.active, 112.0, 0.05);
  /* passive flexion help at 30 deg: 6.25 e^(-4.521·0.522) = 0.59 N·m */
  GD_CHECK_NEAR(r.passive, 6.25 * exp(-4.521 * 29.9 * DEG), 1e-9);
  GD_CHECK_NEAR(r.total, 112.6, 0.1);
}

/* f(C4) = 0.75, f(C5) = 0.5, f(0±) = 1, f(ω_max) = 0, monotone concentric */
static void test_every_row(void) {
  int rows = 0, no_wmax = 0;
  for (int j = 0; j < GD_MVT_NJOINT; j++)
    for (int d = 0; d < GD_MVT_NDIRECTION; d++)
      for (int s = 0; s < GD_MVT_NSEX; s++)
        for (int a = 0; a < GD_MVT_NAGE; a++) {
          const gdMvtParams* p = gd_mvt_params(j, d, s, a);
          GD_CHECK(p != NULL);
          if (!p) continue;
          rows++;
          GD_CHECK(p->c1 > 0 && p->c2 > 0 && p->c4 > 0 && p->c5 > p->c4 && p->c6 > 0);
          GD_CHECK_NEAR(gd_mvt_velocity_factor(p, p->c4, GD_MVT_ECC_MIRRORED), 0.75, 1e-12);
          GD_CHECK_NEAR(gd_mvt_velocity_factor(p, p->c5, GD_MVT_ECC_MIRRORED), 0.50, 1e-12);
          GD_CHECK_NEAR(gd_mvt_velocity_factor(p, 0.0, GD_MVT_ECC_MIRRORED), 1.0, 1e-15);
          /* continuity at 0 from both sides, all variants */
          for (int e = 0; e < GD_MVT_NECC; e++) {
            GD_CHECK_NEAR(gd_mvt_velocity_factor(p, 1e-9, e), 1.0, 1e-8);
            GD_CHECK_NEAR(gd_mvt_velocity_factor(p, -1e-9, e), 1.0, 1e-8);
          }
          /* eccentric slope at 0-: mirrored fraction slope + C6 rise (finite, no jump) */
          double w = gd_mvt_omega_max(p);
          double wm_closed = 2 * p->c4 * p->c5 / (3 * p->c4 - p->c5);
          if (3 * p->c4 > p->c5) {
            GD_CHECK_NEAR(w, wm_closed, 1e-12);
            /* the fraction itself is 0 at ω_max, and the clamp gives 0 there and beyond */
            double a2 = 2 * p->c4 * p->c5;
            GD_CHECK_NEAR((a2 + w * (p->c5 - 3 * p->c4)) / (a2 + w * (2 * p->c5 - 4 * p->c4)), 0.0, 1e-12);
            GD_CHECK(gd_mvt_velocity_factor(p, w, GD_MVT_ECC_MIRRORED) == 0.0);
            GD_CHECK(gd_mvt_velocity_factor(p, 3 * w, GD_MVT_ECC_MIRRORED) == 0.0);
            GD_CHECK(gd_mvt_velocity_factor(p, 0.999 * w, GD_MVT_ECC_MIRRORED) > 0.0);
            /* mirrored eccentric also vanishes from |ω| = ω_max (documented artefact) */
            GD_CHECK(gd_mvt_velocity_factor(p, -w, GD_MVT_ECC_MIRRORED) == 0.0);
          } else {
            /* ankle plantarflexion: no zero crossing, tends to (C5-3C4)/(2C5-4C4) */
            no_wmax++;
            GD_CHECK(j == GD_MVT_ANKLE && d == GD_MVT_EXTENSION);
            GD_CHECK(isinf(w));
            double lim = (p->c5 - 3 * p->c4) / (2 * p->c5 - 4 * p->c4);
            GD_CHECK(lim > 0.0);
            GD_CHECK_NEAR(gd_mvt_velocity_factor(p, 1e7, GD_MVT_ECC_MIRRORED), lim, 1e-5);
          }
          /* concentric factor decreases monotonically from 1 */
          double prev = 1.0, top = isinf(w) ? 50.0 : w;
          int mono = 1;
          for (double x = top / 200; x < top; x += top / 200) {
            double f = gd_mvt_velocity_factor(p, x, GD_MVT_ECC_MIRRORED);
            if (!(f < prev && f >= 0.0)) mono = 0;
            prev = f;
          }
          GD_CHECK_MSG(mono, "row %d/%d/%d/%d concentric f not decreasing", j, d, s, a);
          /* both directions of a joint share the passive pair with the sign flipped */
          const gdMvtParams* q = gd_mvt_params(j, 1 - d, s, a);
          GD_CHECK(q->b1 == -p->b1 && q->k1 == p->k1 && q->b2 == -p->b2 && q->k2 == p->k2);
        }
  GD_CHECK_EQ_INT(rows, 36);
  GD_CHECK_EQ_INT(no_wmax, 6); /* all six plantarflexion rows */
  GD_CHECK(gd_mvt_params(GD_MVT_NJOINT, 0, 0, 0) == NULL);
  GD_CHECK(gd_mvt_params(0, 0, 0, GD_MVT_NAGE) == NULL);
}

/* documented artefacts of the eccentric branch */
static void test_eccentric(void) {
  const gdMvtParams* ke = gd_mvt_params(GD_MVT_KNEE, GD_MVT_EXTENSION, GD_MVT_MALE, GD_MVT_AGE_18_25);
  /* dip below isometric at slow eccentric speed: f(-1) ≈ 0.90 (docs/strength.md §1.3) */
  double f1 = gd_mvt_velocity_factor(ke, -1.0, GD_MVT_ECC_MIRRORED);
  GD_CHECK_NEAR(f1, 0.902, 0.002);
  GD_CHECK(gd_mvt_velocity_factor(ke, -1.0, GD_MVT_ECC_FLOOR) == 1.0);
  gdMvtResult r;
  gd_mvt_torque(&young_male, GD_MVT_KNEE, GD_MVT_EXTENSION, 1.133, -1.0, NULL, &r);
  GD_CHECK(r.flags & GD_MVT_FLAG_ECC_BELOW_ISO);
  GD_CHECK_NEAR(r.active, 209.9 * f1, 0.1);
  /* the signed (MATLAB) variant has a pole near -6.53 rad/s; mirrored stays bounded */
  double pole = -2 * ke->c4 * ke->c5 / (2 * ke->c5 - 4 * ke->c4);
  GD_CHECK_NEAR(pole, -6.53, 0.01);
  GD_CHECK(fabs(gd_mvt_velocity_factor(ke, pole + 1e-6, GD_MVT_ECC_SIGNED)) > 1e4);
  GD_CHECK(gd_mvt_velocity_factor(ke, pole, GD_MVT_ECC_MIRRORED) < 3.0);
  /* eccentric capacity above isometric for a row with strong C6 (ankle DF) */
  const gdMvtParams* df = gd_mvt_params(GD_MVT_ANKLE, GD_MVT_FLEXION, GD_MVT_MALE, GD_MVT_AGE_18_25);
  GD_CHECK(gd_mvt_velocity_factor(df, -2.0, GD_MVT_ECC_MIRRORED) > 1.0);
  /* limit: at and beyond ω_max the torque is 0 and flagged */
  gd_mvt_torque(&young_male, GD_MVT_KNEE, GD_MVT_EXTENSION, 1.133, 25.0, NULL, &r);
  GD_CHECK(r.active == 0.0 && (r.flags & GD_MVT_FLAG_BEYOND_OMEGA));
  gd_mvt_torque(&young_male, GD_MVT_ANKLE, GD_MVT_EXTENSION, 0.408, 25.0, NULL, &r);
  GD_CHECK(r.active > 0.0 && (r.flags & GD_MVT_FLAG_NO_OMEGA_MAX));
}

/* cosine clamp, passive sign, scaling, mapping, errors */
static void test_angle_and_mapping(void) {
  const gdMvtParams* ke = gd_mvt_params(GD_MVT_KNEE, GD_MVT_EXTENSION, GD_MVT_MALE, GD_MVT_AGE_18_25);
  double beyond = ke->c3 + PI / (2 * ke->c2) + 0.1;
  gdMvtResult r;
  gd_mvt_torque(&young_male, GD_MVT_KNEE, GD_MVT_EXTENSION, beyond, 0.0, NULL, &r);
  GD_CHECK(r.active == 0.0 && (r.flags & GD_MVT_FLAG_COS_CLAMPED));
  gdMvtSettings raw = gd_mvt_default_settings;
  raw.clamp_cosine = 0;
  gd_mvt_torque(&young_male, GD_MVT_KNEE, GD_MVT_EXTENSION, beyond, 0.0, &raw, &r);
  GD_CHECK(r.active < 0.0);
  /* at the clamp edge the torque is continuous (zero) */
  gd_mvt_torque(&young_male, GD_MVT_KNEE, GD_MVT_EXTENSION, ke->c3 + PI / (2 * ke->c2) - 1e-9, 0.0, NULL, &r);
  GD_CHECK(fabs(r.active) < 1e-6);

  /* passive: near full extension it opposes extension and helps flexion by 6.25 N·m */
  gd_mvt_torque(&young_male, GD_MVT_KNEE, GD_MVT_EXTENSION, 0.0, 0.0, NULL, &r);
  GD_CHECK_NEAR(r.passive, -6.25, 1e-12);
  gd_mvt_torque(&young_male, GD_MVT_KNEE, GD_MVT_FLEXION, 0.0, 0.0, NULL, &r);
  GD_CHECK_NEAR(r.passive, 6.25, 1e-12);
  /* hip at deep flexion: passive helps extension (stretched hamstrings/glutes) */
  gd_mvt_torque(&young_male, GD_MVT_HIP, GD_MVT_EXTENSION, 0.8, 0.0, NULL, &r);
  GD_CHECK_NEAR(r.passive, -1.210 * exp(-6.351 * 0.8) + 0.476 * exp(5.910 * 0.8), 1e-9);
  GD_CHECK(r.passive > 40.0 && !(r.flags & GD_MVT_FLAG_PASSIVE_LARGE));
  /* in the walking range (hip flexion <= 0.5 rad) it stays below 10 N·m */
  gd_mvt_torque(&young_male, GD_MVT_HIP, GD_MVT_EXTENSION, 0.5, 0.0, NULL, &r);
  GD_CHECK(r.passive < 10.0);
  /* far outside the range of motion the exponential explodes: flagged */
  gd_mvt_torque(&young_male, GD_MVT_HIP, GD_MVT_EXTENSION, 170.0 * DEG, 0.0, NULL, &r);
  GD_CHECK(r.passive > 1e5 && (r.flags & GD_MVT_FLAG_PASSIVE_LARGE));

  /* active part scales with m·h */
  gdMvtSubject big = young_male;
  big.mass = 150.0;
  big.height = 1.75 * 1.2;
  gdMvtResult r1, r2;
  gd_mvt_torque(&young_male, GD_MVT_HIP, GD_MVT_FLEXION, 0.3, 1.0, NULL, &r1);
  gd_mvt_torque(&big, GD_MVT_HIP, GD_MVT_FLEXION, 0.3, 1.0, NULL, &r2);
  GD_CHECK_NEAR(r2.active, 2.4 * r1.active, 1e-9);
  GD_CHECK_NEAR(r2.passive, r1.passive, 1e-12);

  /* sex/age groups select different rows: young female knee ext C1 0.159, >65 male 0.137 */
  gdMvtSubject yf = {GD_MVT_FEMALE, GD_MVT_AGE_18_25, 75.0, 1.75};
  gdMvtSubject om = {GD_MVT_MALE, GD_MVT_AGE_65_PLUS, 75.0, 1.75};
  gd_mvt_torque(&yf, GD_MVT_KNEE, GD_MVT_EXTENSION, 1.274, 0.0, NULL, &r);
  GD_CHECK_NEAR(r.t0, 0.159 * 75 * 9.81 * 1.75, 1e-9);
  gd_mvt_torque(&om, GD_MVT_KNEE, GD_MVT_EXTENSION, 1.067, 0.0, NULL, &r);
  GD_CHECK_NEAR(r.t0, 0.137 * 75 * 9.81 * 1.75, 1e-9);

  /* mapping: knee = θt + θs; hip = θt − pelvis */
  double hip, knee;
  gd_mvt_angles_from_segments(&hip, &knee, 0.4, 0.3, 0.1);
  GD_CHECK_NEAR(hip, 0.3, 1e-15);
  GD_CHECK_NEAR(knee, 0.7, 1e-15);
  GD_CHECK(gd_mvt_omega(GD_MVT_FLEXION, 2.0) == 2.0 && gd_mvt_omega(GD_MVT_EXTENSION, 2.0) == -2.0);

  /* capacity: flexor torque while the knee extends (late swing) is eccentric,
   * the same torque while the knee flexes is concentric */
  gdMvtDirection dir;
  gd_mvt_capacity(&young_male, GD_MVT_KNEE, +20.0, 0.5, -5.0, NULL, &dir, &r1);
  GD_CHECK(dir == GD_MVT_FLEXION);
  gd_mvt_capacity(&young_male, GD_MVT_KNEE, +20.0, 0.5, +5.0, NULL, &dir, &r2);
  GD_CHECK(r1.f_vel > 1.0 && r2.f_vel < 1.0 && r1.total > r2.total);
  gd_mvt_torque(&young_male, GD_MVT_KNEE, GD_MVT_FLEXION, 0.5, -5.0, NULL, &r);
  GD_CHECK_NEAR(r.total, r1.total, 1e-12);
  /* extensor torque (negative) while extending = concentric for extension */
  gd_mvt_capacity(&young_male, GD_MVT_KNEE, -30.0, 0.5, -3.0, NULL, &dir, &r1);
  GD_CHECK(dir == GD_MVT_EXTENSION && r1.f_vel < 1.0);

  /* errors */
  gdMvtSubject bad = young_male;
  bad.mass = 0.0;
  GD_CHECK(gd_mvt_torque(&bad, GD_MVT_KNEE, GD_MVT_FLEXION, 0.5, 0.0, NULL, &r) == GD_ERR_ARG);
  bad = young_male;
  bad.height = NAN;
  GD_CHECK(gd_mvt_torque(&bad, GD_MVT_KNEE, GD_MVT_FLEXION, 0.5, 0.0, NULL, &r) == GD_ERR_ARG);
  GD_CHECK(gd_mvt_torque(NULL, GD_MVT_KNEE, GD_MVT_FLEXION, 0.5, 0.0, NULL, &r) == GD_ERR_ARG);
  GD_CHECK(gd_mvt_torque(&young_male, GD_MVT_KNEE, GD_MVT_FLEXION, NAN, 0.0, NULL, &r) == GD_ERR_NONFINITE);
  GD_CHECK(gd_mvt_torque(&young_male, 7, GD_MVT_FLEXION, 0.5, 0.0, NULL, &r) == GD_ERR_ARG);
}

static void test_names(void) {
  gdMvtJoint j;
  gdMvtDirection d;
  gdMvtSex s;
  gdMvtAgeGroup a;
  GD_CHECK(gd_mvt_joint_parse("Knee", &j) == GD_OK && j == GD_MVT_KNEE);
  GD_CHECK(gd_mvt_direction_parse("plantarflexion", &d) == GD_OK && d == GD_MVT_EXTENSION);
  GD_CHECK(gd_mvt_sex_parse("f", &s) == GD_OK && s == GD_MVT_FEMALE);
  GD_CHECK(gd_mvt_age_parse("65+", &a) == GD_OK && a == GD_MVT_AGE_65_PLUS);
  GD_CHECK(gd_mvt_age_parse("30-40", &a) == GD_ERR_ARG);
  GD_CHECK(gd_mvt_joint_parse(NULL, &j) == GD_ERR_ARG);
  for (int i = 0; i < GD_MVT_NAGE; i++) {
    GD_CHECK(gd_mvt_age_parse(gd_mvt_age_str(i), &a) == GD_OK && (int)a == i);
  }
  GD_CHECK(!strcmp(gd_mvt_joint_str(GD_MVT_NJOINT), "?"));
}

int main(void) {
  test_table_values();
  test_every_row();
  test_eccentric();
  test_angle_and_mapping();
  test_names();
  return gd_test_result();
}
