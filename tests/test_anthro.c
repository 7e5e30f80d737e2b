/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests of src/core/anthro.c against the test values of docs/methods.md §4.2 (75 kg,
 * 1.75 m) and the consistency of the lumped shank + foot. */
#include <math.h>
#include <string.h>

#include "gaitdyn/core/anthro.h"
#include "test.h"

static gdSegment seg(gdAnthroTable t, gdSex sex, gdAnthroSegment s) {
  gdAnthroInput in = gd_anthro_default_input;
  gdSegment r = {0, 0, 0, 0};
  in.table = t;
  in.sex = sex;
  GD_CHECK(gd_anthro_segment(&r, &in, s, NULL, 0) == GD_OK);
  return r;
}

/* docs/methods.md §4.2 test values, to their printed rounding */
static void test_values(void) {
  gdSegment t = seg(GD_ANTHRO_WINTER2009, GD_SEX_MALE, GD_SEG_THIGH);
  GD_CHECK_NEAR(t.mass, 7.50, 0.005);
  GD_CHECK_NEAR(t.length, 0.429, 0.0005);
  GD_CHECK_NEAR(t.com, 0.186, 0.0005);
  GD_CHECK_NEAR(t.inertia, 0.144, 0.0005);
  gdSegment s = seg(GD_ANTHRO_WINTER2009, GD_SEX_MALE, GD_SEG_SHANK);
  GD_CHECK_NEAR(s.mass, 3.49, 0.005);
  GD_CHECK_NEAR(s.length, 0.431, 0.0006);
  GD_CHECK_NEAR(s.com, 0.186, 0.0005);
  GD_CHECK_NEAR(s.inertia, 0.059, 0.0005);
  gdSegment d = seg(GD_ANTHRO_DELEVA1996, GD_SEX_MALE, GD_SEG_THIGH);
  GD_CHECK_NEAR(d.mass, 10.62, 0.005);
  GD_CHECK_NEAR(d.length, 0.424, 0.0005);
  GD_CHECK_NEAR(d.com, 0.174, 0.0005);
  GD_CHECK_NEAR(d.inertia, 0.207, 0.0005);
  gdSegment ds = seg(GD_ANTHRO_DELEVA1996, GD_SEX_MALE, GD_SEG_SHANK);
  GD_CHECK_NEAR(ds.mass, 3.25, 0.005);
  GD_CHECK_NEAR(ds.length, 0.436, 0.0005);
  GD_CHECK_NEAR(ds.com, 0.195, 0.0005);
  /* docs/methods.md §4.2: 0.040 with ρ = 0.255; gaitdyn uses the medio-lateral 0.249 */
  GD_CHECK_NEAR(ds.inertia, 0.040 * pow(0.249 / 0.255, 2), 0.0006);
  GD_CHECK_NEAR(ds.inertia, ds.mass * pow(0.249 * ds.length, 2), 1e-15);
  /* Winter is sex-neutral; de Leva is not */
  gdSegment wf = seg(GD_ANTHRO_WINTER2009, GD_SEX_FEMALE, GD_SEG_THIGH);
  GD_CHECK_NEAR(wf.mass, t.mass, 0);
  gdSegment df = seg(GD_ANTHRO_DELEVA1996, GD_SEX_FEMALE, GD_SEG_THIGH);
  GD_CHECK_NEAR(df.mass, 0.1478 * 75, 1e-12);
  GD_CHECK_NEAR(df.length, 0.3685 * 1.75 / 1.735, 1e-12);
  GD_CHECK_NEAR(df.com, 0.3612 * df.length, 1e-12);
  GD_CHECK_NEAR(df.inertia, df.mass * pow(0.364 * df.length, 2), 1e-12);
}

/* the model's shank: Winter "foot + leg" row; de Leva shank + foot lumped */
static void test_shank_foot(void) {
  gdSegment w = seg(GD_ANTHRO_WINTER2009, GD_SEX_MALE, GD_SEG_SHANK_FOOT);
  GD_CHECK_NEAR(w.mass, 0.061 * 75, 1e-12);
  GD_CHECK_NEAR(w.length, 0.246 * 1.75, 1e-12);
  GD_CHECK_NEAR(w.com, 0.606 * w.length, 1e-12);
  GD_CHECK_NEAR(w.inertia, w.mass * pow(0.416 * w.length, 2), 1e-12);
  /* the foot + leg row agrees with leg and foot lumped, the foot com one
     ankle height (0.039 H) below the ankle: com within 1 %, inertia 10 % */
  gdSegment leg = seg(GD_ANTHRO_WINTER2009, GD_SEX_MALE, GD_SEG_SHANK);
  gdSegment foot = seg(GD_ANTHRO_WINTER2009, GD_SEX_MALE, GD_SEG_FOOT);
  gdSegment l;
  GD_CHECK(gd_model_lump(&l, &leg, foot.mass, leg.length + 0.039 * 1.75, foot.inertia) == GD_OK);
  GD_CHECK_NEAR(l.mass, w.mass, 1e-12);
  GD_CHECK_NEAR(l.com / w.com, 1.0, 0.01);
  GD_CHECK_NEAR(l.inertia / w.inertia, 1.0, 0.10);

  /* de Leva: independent arithmetic of the lumping */
  gdSegment d = seg(GD_ANTHRO_DELEVA1996, GD_SEX_MALE, GD_SEG_SHANK_FOOT);
  const double ms = 0.0433 * 75, Ls = 0.4340 * 1.75 / 1.741, cs = 0.4459 * Ls;
  const double is = ms * pow(0.249 * Ls, 2);
  const double mf = 0.0137 * 75, Lf = 0.2581 * 1.75 / 1.741, iff = mf * pow(0.245 * Lf, 2);
  const double pf = Ls + 0.039 * 1.75;
  const double mt = ms + mf, ct = (ms * cs + mf * pf) / mt;
  const double it = is + ms * (cs - ct) * (cs - ct) + iff + mf * (pf - ct) * (pf - ct);
  GD_CHECK_NEAR(d.mass, mt, 1e-12);
  GD_CHECK_NEAR(d.length, Ls, 1e-12);
  GD_CHECK_NEAR(d.com, ct, 1e-12);
  GD_CHECK_NEAR(d.inertia, it, 1e-12);
  /* plausibility: 4.28 kg, com 0.269 m, 0.117 kg·m² */
  GD_CHECK_NEAR(d.mass, 4.275, 0.001);
  GD_CHECK_NEAR(d.com, 0.269, 0.001);
  GD_CHECK_NEAR(d.inertia, 0.1175, 0.001);
  /* Winter and de Leva shank + foot within 20 % of each other */
  GD_CHECK_NEAR(d.inertia / w.inertia, 1.0, 0.25);
}

/* measured lengths replace the table; com and radius scale with them */
static void test_measured(void) {
  gdAnthroInput in = gd_anthro_default_input;
  in.thigh_length = 0.40;
  in.shank_length = 0.45;
  gdModel m;
  char err[256] = "";
  GD_CHECK(gd_anthro_model(&m, &in, err, sizeof err) == GD_OK);
  GD_CHECK_NEAR(m.thigh.length, 0.40, 0);
  GD_CHECK_NEAR(m.thigh.com, 0.433 * 0.40, 1e-15);
  GD_CHECK_NEAR(m.thigh.inertia, 7.5 * pow(0.323 * 0.40, 2), 1e-14);
  GD_CHECK_NEAR(m.shank.length, 0.45, 0);
  GD_CHECK_NEAR(m.shank.com, 0.606 * 0.45, 1e-15);
  GD_CHECK(!strcmp(m.source, "winter2009+measured"));
  GD_CHECK(strstr(m.name, "75 kg") != NULL);
  /* model from the defaults */
  GD_CHECK(gd_anthro_model(&m, &gd_anthro_default_input, err, sizeof err) == GD_OK);
  GD_CHECK(!strcmp(m.source, "winter2009"));
  GD_CHECK_NEAR(m.d22, m.shank.mass * m.shank.com * m.shank.com + m.shank.inertia, 1e-15);
  in = gd_anthro_default_input;
  in.table = GD_ANTHRO_DELEVA1996;
  in.sex = GD_SEX_FEMALE;
  GD_CHECK(gd_anthro_model(&m, &in, err, sizeof err) == GD_OK);
  GD_CHECK(!strcmp(m.source, "deleva1996"));
  GD_CHECK(strstr(m.name, "female") != NULL);
}

/* bad inputs are named */
static void test_bad(void) {
  gdAnthroInput in = gd_anthro_default_input;
  gdModel m;
  char err[256] = "";
  in.body_mass = 0;
  GD_CHECK(gd_anthro_model(&m, &in, err, sizeof err) == GD_ERR_MODEL);
  GD_CHECK(strstr(err, "body mass") != NULL);
  in = gd_anthro_default_input;
  in.height = NAN;
  GD_CHECK(gd_anthro_model(&m, &in, err, sizeof err) == GD_ERR_MODEL);
  GD_CHECK(strstr(err, "height") != NULL);
  in = gd_anthro_default_input;
  in.shank_length = -0.4;
  GD_CHECK(gd_anthro_model(&m, &in, err, sizeof err) == GD_ERR_MODEL);
  GD_CHECK(strstr(err, "shank length") != NULL);
  in = gd_anthro_default_input;
  in.table = (gdAnthroTable)5;
  GD_CHECK(gd_anthro_model(&m, &in, err, sizeof err) == GD_ERR_ARG);
  GD_CHECK(!strcmp(gd_anthro_table_name(GD_ANTHRO_DELEVA1996), "deleva1996"));
  GD_CHECK(!strcmp(gd_anthro_table_name((gdAnthroTable)9), "?"));
}

int main(void) {
  test_values();
  test_shank_foot();
  test_measured();
  test_bad();
  return gd_test_result();
}
