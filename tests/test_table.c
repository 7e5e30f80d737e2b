/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests for src/io/table.c and src/io/unit.c: columns, units from name
 * suffixes, conversion to SI, lookup, metadata, time and finiteness checks,
 * and allocation failure at every allocation. */
#include <math.h>

#include "gaitdyn/io/io.h"
#include "io/io_internal.h"
#include "test.h"

#define GD_PI 3.14159265358979323846

static void test_units(void) {
  size_t stem;
  GD_CHECK_EQ_INT(gd_unit_from_name("time_s", &stem), GD_UNIT_S);
  GD_CHECK_EQ_INT(stem, 4);
  GD_CHECK_EQ_INT(gd_unit_from_name("knee_flexion_deg", &stem), GD_UNIT_DEG);
  GD_CHECK_EQ_INT(stem, 12);
  GD_CHECK_EQ_INT(gd_unit_from_name("hip_angvel_rad_s", NULL), GD_UNIT_RAD_S);
  GD_CHECK_EQ_INT(gd_unit_from_name("thigh_gyro_dps", NULL), GD_UNIT_DPS);
  GD_CHECK_EQ_INT(gd_unit_from_name("thigh_gyro_deg_s", NULL), GD_UNIT_DPS);
  GD_CHECK_EQ_INT(gd_unit_from_name("hip_torque_Nm", NULL), GD_UNIT_NM);
  GD_CHECK_EQ_INT(gd_unit_from_name("hip_moment_Nm_per_kg", &stem), GD_UNIT_NM_KG);
  GD_CHECK_EQ_INT(stem, 10);
  GD_CHECK_EQ_INT(gd_unit_from_name("hip_Fx_N_per_kg", NULL), GD_UNIT_N_KG);
  GD_CHECK_EQ_INT(gd_unit_from_name("acc_x_m_s2", NULL), GD_UNIT_M_S2);
  GD_CHECK_EQ_INT(gd_unit_from_name("speed_m_s", NULL), GD_UNIT_M_S);
  GD_CHECK_EQ_INT(gd_unit_from_name("RASI_x_mm", NULL), GD_UNIT_MM);
  GD_CHECK_EQ_INT(gd_unit_from_name("mass_kg", NULL), GD_UNIT_KG);
  GD_CHECK_EQ_INT(gd_unit_from_name("power_W", NULL), GD_UNIT_W);
  GD_CHECK_EQ_INT(gd_unit_from_name("energy_J", NULL), GD_UNIT_J);
  GD_CHECK_EQ_INT(gd_unit_from_name("force_N", NULL), GD_UNIT_N);
  /* no recognised suffix, and a bare suffix is not a unit */
  GD_CHECK_EQ_INT(gd_unit_from_name("knee_angle_r", &stem), GD_UNIT_NONE);
  GD_CHECK_EQ_INT(stem, 12);
  GD_CHECK_EQ_INT(gd_unit_from_name("time", NULL), GD_UNIT_NONE);
  GD_CHECK_EQ_INT(gd_unit_from_name("_s", NULL), GD_UNIT_NONE);
  GD_CHECK_EQ_INT(gd_unit_from_name("s", NULL), GD_UNIT_NONE);
  GD_CHECK_EQ_INT(gd_unit_from_name("knee_Deg", NULL), GD_UNIT_NONE);
  GD_CHECK_EQ_INT(gd_unit_from_name(NULL, NULL), GD_UNIT_NONE);
  /* suffix round trip for every unit */
  for (int u = 1; u < GD_NUNIT; u++) {
    char name[64];
    snprintf(name, sizeof name, "x_%s", gd_unit_suffix((gdUnit)u));
    GD_CHECK_MSG(gd_unit_from_name(name, NULL) == (gdUnit)u, "unit %d suffix %s", u, name);
  }
  /* factors */
  double f = 0;
  GD_CHECK_EQ_INT(gd_unit_factor(GD_UNIT_DEG, GD_UNIT_RAD, &f), GD_OK);
  GD_CHECK_NEAR(f, GD_PI / 180.0, 1e-17);
  GD_CHECK_EQ_INT(gd_unit_factor(GD_UNIT_RAD, GD_UNIT_DEG, &f), GD_OK);
  GD_CHECK_NEAR(f, 180.0 / GD_PI, 1e-12);
  GD_CHECK_EQ_INT(gd_unit_factor(GD_UNIT_MM, GD_UNIT_M, &f), GD_OK);
  GD_CHECK_NEAR(f, 1e-3, 1e-18);
  GD_CHECK_EQ_INT(gd_unit_factor(GD_UNIT_G, GD_UNIT_M_S2, &f), GD_OK);
  GD_CHECK_NEAR(f, 9.80665, 1e-12);
  GD_CHECK_EQ_INT(gd_unit_factor(GD_UNIT_DEG, GD_UNIT_M, &f), GD_ERR_UNITS);
  GD_CHECK_EQ_INT(gd_unit_factor(GD_UNIT_NONE, GD_UNIT_RAD, &f), GD_ERR_UNITS);
  GD_CHECK_EQ_INT(gd_unit_si(GD_UNIT_DPS), GD_UNIT_RAD_S);
  GD_CHECK_EQ_INT(gd_unit_si(GD_UNIT_NM), GD_UNIT_NM);
}

/* a table time_s, knee_deg, x with three rows at lines 2..4 */
static gdTable* small(void) {
  gdTable* t = NULL;
  if (gd_table_create(&t) != GD_OK) return NULL;
  gd_table_add_column(t, "time_s", NULL);
  gd_table_add_column(t, "knee_deg", NULL);
  gd_table_add_column(t, "acc_x", NULL);
  double r[3][3] = {{0.0, 90.0, 1.0}, {0.01, 45.0, 2.0}, {0.02, -30.0, 3.0}};
  for (int i = 0; i < 3; i++) gd_table_append_row(t, r[i], i + 2);
  return t;
}

static void test_basic(void) {
  gdTable* t = small();
  GD_CHECK(t != NULL);
  if (!t) return;
  GD_CHECK_EQ_INT(t->nrows, 3);
  GD_CHECK_EQ_INT(t->ncols, 3);
  GD_CHECK_EQ_INT(t->col[1].unit, GD_UNIT_DEG);
  GD_CHECK_EQ_INT(t->col[2].unit, GD_UNIT_NONE);
  GD_CHECK_EQ_INT(t->line[2], 4);
  /* duplicates and empty names refused */
  GD_CHECK_EQ_INT(gd_table_add_column(t, "knee_deg", NULL), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_table_add_column(t, "", NULL), GD_ERR_ARG);
  /* a late column is NaN for existing rows */
  size_t k = 99;
  GD_CHECK_EQ_INT(gd_table_add_column(t, "late_N", &k), GD_OK);
  GD_CHECK_EQ_INT(k, 3);
  GD_CHECK(isnan(t->col[3].v[0]) && isnan(t->col[3].v[2]));
  /* lookup */
  GD_CHECK_EQ_INT(gd_table_find(t, "knee_deg"), 1);
  GD_CHECK_EQ_INT(gd_table_find(t, "knee"), -1);
  const char* const n1[] = {"time", "Time", NULL};
  GD_CHECK_EQ_INT(gd_table_find_any(t, n1), 0);
  const char* const n2[] = {"knee_flexion", "KNEE", NULL};
  GD_CHECK_EQ_INT(gd_table_find_any(t, n2), 1);
  const char* const n3[] = {"nothing", NULL};
  GD_CHECK_EQ_INT(gd_table_find_any(t, n3), -1);
  GD_CHECK(gd_table_column(t, "acc_x") == t->col[2].v);
  /* metadata replace and lookup */
  GD_CHECK_EQ_INT(gd_table_set_meta(t, "inDegrees", "yes"), GD_OK);
  GD_CHECK_EQ_INT(gd_table_set_meta(t, "model", "paper"), GD_OK);
  GD_CHECK_EQ_INT(gd_table_set_meta(t, "inDegrees", "no"), GD_OK);
  GD_CHECK_EQ_INT(t->nmeta, 2);
  GD_CHECK(!strcmp(gd_table_meta(t, "inDegrees"), "no"));
  GD_CHECK(gd_table_meta(t, "absent") == NULL);
  /* degrees to radians in one place: values, unit and name */
  GD_CHECK_EQ_INT(gd_table_convert(t, 1, GD_UNIT_RAD), GD_OK);
  GD_CHECK(!strcmp(t->col[1].name, "knee_rad"));
  GD_CHECK_NEAR(t->col[1].v[0], GD_PI / 2, 1e-15);
  GD_CHECK_NEAR(t->col[1].v[2], -GD_PI / 6, 1e-15);
  GD_CHECK_EQ_INT(gd_table_convert(t, 1, GD_UNIT_M), GD_ERR_UNITS);
  GD_CHECK_EQ_INT(gd_table_convert(t, 2, GD_UNIT_M_S2), GD_ERR_UNITS);
  /* a unit set by a command on a name without suffix: suffix appended */
  GD_CHECK_EQ_INT(gd_table_set_unit(t, 2, GD_UNIT_G), GD_OK);
  GD_CHECK_EQ_INT(gd_table_to_si(t), GD_OK);
  GD_CHECK(!strcmp(t->col[2].name, "acc_x_m_s2"));
  GD_CHECK_NEAR(t->col[2].v[1], 2 * 9.80665, 1e-12);
  GD_CHECK_EQ_INT(gd_table_rename(t, 2, "time_s"), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_table_rename(t, 2, "thigh_gyro_dps"), GD_OK);
  GD_CHECK_EQ_INT(t->col[2].unit, GD_UNIT_DPS);
  gd_table_free(t);
  gd_table_free(NULL);
}

static void test_checks(void) {
  gdTable* t = small();
  char err[256] = "";
  GD_CHECK_EQ_INT(gd_table_check_time(t, 0, err, sizeof err), GD_OK);
  /* repeated time: the line of the offending row is named */
  t->source = gdi_strdup("walk.csv");
  t->col[0].v[2] = 0.01;
  GD_CHECK_EQ_INT(gd_table_check_time(t, 0, err, sizeof err), GD_ERR_FORMAT);
  GD_CHECK_MSG(strstr(err, "walk.csv:4:1 'time_s'") && strstr(err, "repeated"), "%s", err);
  t->col[0].v[2] = 0.005;
  GD_CHECK_EQ_INT(gd_table_check_time(t, 0, err, sizeof err), GD_ERR_FORMAT);
  GD_CHECK_MSG(strstr(err, "walk.csv:4:") && strstr(err, "goes back"), "%s", err);
  t->col[0].v[1] = NAN;
  GD_CHECK_EQ_INT(gd_table_check_time(t, 0, err, sizeof err), GD_ERR_FORMAT);
  GD_CHECK_MSG(strstr(err, "walk.csv:3:1"), "%s", err);
  GD_CHECK_EQ_INT(gd_table_check_time(t, 7, err, sizeof err), GD_ERR_ARG);
  /* finiteness: first offending line and column named */
  t->col[0].v[1] = 0.01;
  t->col[0].v[2] = 0.02;
  GD_CHECK_EQ_INT(gd_table_check_finite(t, NULL, 0, err, sizeof err), GD_OK);
  t->col[2].v[1] = INFINITY;
  t->col[1].v[2] = NAN;
  GD_CHECK_EQ_INT(gd_table_check_finite(t, NULL, 0, err, sizeof err), GD_ERR_NONFINITE);
  GD_CHECK_MSG(strstr(err, "walk.csv:3:3 'acc_x': value is +Inf"), "%s", err);
  size_t only[] = {0, 1};
  GD_CHECK_EQ_INT(gd_table_check_finite(t, only, 2, err, sizeof err), GD_ERR_NONFINITE);
  GD_CHECK_MSG(strstr(err, "walk.csv:4:2 'knee_deg': value is NaN"), "%s", err);
  gd_table_free(t);
  /* an empty table has no time base */
  gdTable* e = NULL;
  gd_table_create(&e);
  gd_table_add_column(e, "time_s", NULL);
  GD_CHECK_EQ_INT(gd_table_check_time(e, 0, err, sizeof err), GD_ERR_NODATA);
  gd_table_free(e);
}

/* make every allocation fail in turn: an error each time, nothing leaked */
static void test_alloc_failures(void) {
  for (long n = 1; n < 400; n++) {
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(n);
    gdTable* t = NULL;
    gdStatus s = gd_table_create(&t);
    int failed = s != GD_OK;
    char name[32];
    for (int j = 0; j < 12 && !failed; j++) {
      snprintf(name, sizeof name, "c%d_deg", j);
      failed = gd_table_add_column(t, name, NULL) != GD_OK;
    }
    double row[12] = {0};
    for (int i = 0; i < 100 && !failed; i++) failed = gd_table_append_row(t, row, i + 1) != GD_OK;
    if (!failed) failed = gd_table_set_meta(t, "k", "v") != GD_OK;
    if (!failed) failed = gd_table_convert(t, 3, GD_UNIT_RAD) != GD_OK;
    if (!failed) failed = gd_table_rename(t, 4, "renamed") != GD_OK;
    gd_table_free(t);
    GD_CHECK_MSG(gdi_alloc_outstanding() == 0, "leak after failing allocation %ld", n);
    if (!failed) break;
  }
  gdi_alloc_reset_counters();
}

int main(void) {
  test_units();
  test_basic();
  test_checks();
  test_alloc_failures();
  return gd_test_result();
}
