/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests for src/io/trc.c: the .trc layout (5 header lines, gaps as empty
 * cells, trailing tabs), every error, the writer and write->read round trip,
 * the shared OpenSim marker files, allocation failure. */
#include <math.h>

#include "gaitdyn/io/io.h"
#include "core/internal.h"
#include "test.h"

static const char* small_trc =
    "PathFileType\t4\t(X/Y/Z)\tsmall.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
    "100.00\t100.00\t  3\t2\tmm\t100.00\t1\t  3\n"
    "Frame#\tTime\tR.ASIS\t\t\tL Knee\t\t\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
    "\n"
    "1\t0.000\t617.2\t1055.3\t170.8\t1\t2\t3\t\n"
    "2\t0.010\t\t\t\t4\t5\t6\n"
    "3\t0.020\t619.5\t1053.0\t-168.5\t7\t8\t9\n";

static gdTable* rd(const char* text, gdStatus want, const char* msg_part) {
  gdTable* t = NULL;
  char err[512] = "";
  gdStatus s = gd_trc_read_mem(text, strlen(text), "m.trc", &t, err, sizeof err);
  GD_CHECK_MSG(s == want, "status %d (%s), expected %d for:\n%s", s, err, want, text);
  if (msg_part) GD_CHECK_MSG(strstr(err, msg_part) != NULL, "message '%s' lacks '%s'", err, msg_part);
  if (s != GD_OK) {
    GD_CHECK(t == NULL);
    gd_table_free(t);
    return NULL;
  }
  return t;
}

/* small_trc with the first occurrence of a replaced by b */
static const char* edit(const char* a, const char* b) {
  static char buf[2048];
  const char* p = strstr(small_trc, a);
  if (!p) return small_trc;
  size_t k = (size_t)(p - small_trc);
  snprintf(buf, sizeof buf, "%.*s%s%s", (int)k, small_trc, b, p + strlen(a));
  return buf;
}

static void test_read(void) {
  gdTable* t = rd(small_trc, GD_OK, NULL);
  if (!t) return;
  GD_CHECK_EQ_INT(t->ncols, 8);
  GD_CHECK_EQ_INT(t->nrows, 3);
  GD_CHECK(!strcmp(t->col[0].name, "frame") && !strcmp(t->col[1].name, "time_s"));
  GD_CHECK(!strcmp(t->col[2].name, "R.ASIS_x_mm"));
  GD_CHECK(!strcmp(t->col[7].name, "L Knee_z_mm"));
  GD_CHECK_EQ_INT(t->col[4].unit, GD_UNIT_MM);
  GD_CHECK_NEAR(t->col[4].v[2], -168.5, 0);
  GD_CHECK(isnan(t->col[2].v[1]) && isnan(t->col[4].v[1]));
  GD_CHECK_NEAR(t->col[5].v[1], 4, 0);
  GD_CHECK_EQ_INT(t->line[0], 7);
  const char* m = gd_table_meta(t, "DataRate");
  GD_CHECK(m && !strcmp(m, "100.00"));
  m = gd_table_meta(t, "NumFrames");
  GD_CHECK(m && !strcmp(m, "3"));
  GD_CHECK(t->warning[0] == 0);
  /* to SI: millimetres become metres, names follow */
  GD_CHECK_EQ_INT(gd_table_to_si(t), GD_OK);
  GD_CHECK(!strcmp(t->col[2].name, "R.ASIS_x_m"));
  GD_CHECK_NEAR(t->col[2].v[0], 0.6172, 1e-15);
  gd_table_free(t);
  /* gaps of the last marker leave trailing tabs: cells, not a short row */
  t = rd(edit("\t7\t8\t9\n", "\t\t\t\n"), GD_OK, NULL);
  if (t) GD_CHECK(t->nrows == 3 && isnan(t->col[7].v[2]) && isnan(t->col[5].v[2]) && t->col[4].v[2] == -168.5);
  gd_table_free(t);
  t = rd(edit("\t7\t8\t9\n", "\t\t\t\r\n"), GD_OK, NULL);
  if (t) GD_CHECK(t->nrows == 3 && isnan(t->col[7].v[2]));
  gd_table_free(t);
  /* metres; a count that disagrees is a warning */
  t = rd(edit("\tmm\t", "\tm\t"), GD_OK, NULL);
  if (t) GD_CHECK(!strcmp(t->col[2].name, "R.ASIS_x_m") && t->col[2].unit == GD_UNIT_M);
  gd_table_free(t);
  t = rd(edit("\t2\tmm", "\t3\tmm"), GD_OK, NULL);
  if (t) GD_CHECK_MSG(strstr(t->warning, "NumMarkers=3 but the names line has 2 markers"), "%s", t->warning);
  gd_table_free(t);
}

static void test_errors(void) {
  rd("", GD_ERR_NODATA, "m.trc: empty file");
  rd("Frame#\tTime\n", GD_ERR_FORMAT, "m.trc:1: expected 'PathFileType' (a .trc file), got 'Frame#'");
  rd("PathFileType\t4\n", GD_ERR_FORMAT, "m.trc:2: the file ends before the DataRate");
  rd(edit("\tmm\t", "\tinch\t"), GD_ERR_UNITS, "m.trc:3: Units 'inch' not supported");
  rd(edit("Units", "Unitz"), GD_ERR_FORMAT, "m.trc:3: no 'Units' key");
  rd(edit("Frame#", "Frame"), GD_ERR_FORMAT, "m.trc:4: expected 'Frame#<TAB>Time");
  rd(edit("L Knee", "R.ASIS"), GD_ERR_FORMAT, "m.trc:4:6: duplicated marker name 'R.ASIS'");
  rd(edit("\tZ2\n", "\n"), GD_ERR_FORMAT, "m.trc:5: 5 coordinate labels for 2 markers (expected 6)");
  rd(edit("\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n", "1\t0\t1\t2\t3\t4\t5\t6\n"), GD_ERR_FORMAT, "m.trc:5: expected the X1");
  rd(edit("\t7\t8\t9\n", "\t7\t8\n"), GD_ERR_FORMAT, "m.trc:9: row has 7 cells, expected 8");
  rd(edit("\t7\t8\t9\n", "\t7\t8\t9\t10\n"), GD_ERR_FORMAT, "m.trc:9: row has 9 cells");
  rd(edit("619.5", "61x9.5"), GD_ERR_FORMAT, "m.trc:9:3 'R.ASIS_x_mm': expected a number, got '61x9.5'");
  rd(edit("619.5", "inf"), GD_ERR_NONFINITE, "m.trc:9:3 'R.ASIS_x_mm': expected a finite number");
  rd(edit("3\t0.020", "3\t"), GD_ERR_FORMAT, "m.trc:9:2 'time_s': expected a number");
  rd("PathFileType\t4\t(X/Y/Z)\tx\nDataRate\tUnits\n100\tmm\nFrame#\tTime\tA\t\t\n", GD_ERR_FORMAT,
     "m.trc:5: the file ends before the X1/Y1/Z1 labels line");
}

static void test_write(void) {
  gdTable* t = rd(small_trc, GD_OK, NULL);
  if (!t) return;
  const char* path = GD_TEST_TMPDIR "/w.trc";
  char err[256] = "";
  GD_CHECK_EQ_INT(gd_trc_write(t, path, NULL, err, sizeof err), GD_OK);
  gdTable* u = NULL;
  GD_CHECK_EQ_INT(gd_trc_read(path, &u, err, sizeof err), GD_OK);
  GD_CHECK_MSG(err[0] == 0 || u, "%s", err);
  if (u) {
    GD_CHECK(u->nrows == 3 && u->ncols == 8);
    int same = 1;
    for (size_t j = 0; j < 8; j++) {
      same &= !strcmp(u->col[j].name, t->col[j].name);
      for (size_t i = 0; i < 3; i++)
        same &= u->col[j].v[i] == t->col[j].v[i] || (isnan(u->col[j].v[i]) && isnan(t->col[j].v[i]));
    }
    GD_CHECK_MSG(same, "values or names differ after the .trc round trip");
    const char* m = gd_table_meta(u, "DataRate");
    GD_CHECK(m && strtod(m, NULL) == 100.0);
    m = gd_table_meta(u, "NumMarkers");
    GD_CHECK(m && !strcmp(m, "2"));
    GD_CHECK(u->warning[0] == 0);
  }
  gd_table_free(u);
  /* from a CSV-like table without frames or DataRate: rate from the time step */
  gdTable* c = NULL;
  gd_table_create(&c);
  gd_table_add_column(c, "time_s", NULL);
  gd_table_add_column(c, "HEE_x_m", NULL);
  gd_table_add_column(c, "HEE_y_m", NULL);
  gd_table_add_column(c, "HEE_z_m", NULL);
  for (int i = 0; i < 5; i++) {
    double r[4] = {i / 60.0, 0.1 * i, 0.2, -0.3};
    gd_table_append_row(c, r, 0);
  }
  GD_CHECK_EQ_INT(gd_trc_write(c, path, NULL, err, sizeof err), GD_OK);
  u = NULL;
  GD_CHECK_EQ_INT(gd_trc_read(path, &u, err, sizeof err), GD_OK);
  if (u) {
    GD_CHECK_NEAR(strtod(gd_table_meta(u, "DataRate"), NULL), 60.0, 1e-6);
    GD_CHECK(!strcmp(gd_table_meta(u, "Units"), "m"));
    GD_CHECK_NEAR(u->col[0].v[4], 5, 0);
    GD_CHECK_NEAR(gd_table_column(u, "HEE_x_m")[3], 0.3 + 1e-17, 1e-16);
  }
  gd_table_free(u);
  /* a column that is not a coordinate, a missing partner, mixed units: refused */
  gd_table_add_column(c, "knee_deg", NULL);
  GD_CHECK_EQ_INT(gd_trc_write(c, path, NULL, err, sizeof err), GD_ERR_FORMAT);
  GD_CHECK_MSG(strstr(err, "column 'knee_deg' is not a marker coordinate"), "%s", err);
  gd_table_rename(c, 4, "TOE_x_m");
  GD_CHECK_EQ_INT(gd_trc_write(c, path, NULL, err, sizeof err), GD_ERR_FORMAT);
  GD_CHECK_MSG(strstr(err, "marker column 'TOE_x_m' has no y partner"), "%s", err);
  gd_table_rename(c, 4, "TOE_x_mm");
  GD_CHECK_EQ_INT(gd_trc_write(c, path, NULL, err, sizeof err), GD_ERR_UNITS);
  gd_table_free(c);
  gd_table_free(t);
}

static void test_real_files(void) {
  if (!gd_test_data()) {
    printf("SKIP real files: ../shared/data not found\n");
    return;
  }
  char err[512] = "";
  gdTable* t = NULL;
  /* walking trial: 151 frames, 41 markers, a trailing tab on every row */
  GD_CHECK_EQ_INT(gd_trc_read(gd_test_path("opensim-gait2354-subject01/subject01_walk1.trc"), &t, err, sizeof err), GD_OK);
  GD_CHECK_MSG(t != NULL, "%s", err);
  if (t) {
    GD_CHECK_EQ_INT(t->nrows, 151);
    GD_CHECK_EQ_INT(t->ncols, 2 + 3 * 41);
    GD_CHECK(!strcmp(t->col[2].name, "R.ASIS_x_mm"));
    GD_CHECK_NEAR(t->col[2].v[0], 617.247620, 0);
    GD_CHECK_NEAR(t->col[3].v[0], 1055.275020, 0);
    GD_CHECK_NEAR(t->col[2].v[150], 597.613650, 0);
    GD_CHECK_NEAR(t->col[1].v[150], 2.5, 0);
    GD_CHECK_NEAR(t->col[0].v[150], 151, 0);
    GD_CHECK(t->warning[0] == 0);
    GD_CHECK_EQ_INT(gd_table_check_finite(t, NULL, 0, err, sizeof err), GD_OK);
    GD_CHECK_EQ_INT(gd_table_check_time(t, 1, err, sizeof err), GD_OK);
    /* and survives write -> read bit for bit */
    const char* path = GD_TEST_TMPDIR "/walk_rt.trc";
    GD_CHECK_EQ_INT(gd_trc_write(t, path, NULL, err, sizeof err), GD_OK);
    gdTable* u = NULL;
    GD_CHECK_EQ_INT(gd_trc_read(path, &u, err, sizeof err), GD_OK);
    if (u) {
      int same = u->nrows == t->nrows && u->ncols == t->ncols;
      for (size_t j = 0; j < t->ncols && same; j++)
        for (size_t i = 0; i < t->nrows; i++) same &= t->col[j].v[i] == u->col[j].v[i];
      GD_CHECK(same);
      GD_CHECK(!strcmp(gd_table_meta(u, "DataRate"), "60"));
    }
    gd_table_free(u);
  }
  gd_table_free(t);
  /* static trial: 300 frames, 49 markers */
  t = NULL;
  GD_CHECK_EQ_INT(gd_trc_read(gd_test_path("opensim-gait2354-subject01/subject01_static.trc"), &t, err, sizeof err), GD_OK);
  if (t) {
    GD_CHECK_EQ_INT(t->nrows, 300);
    GD_CHECK_EQ_INT(t->ncols, 2 + 3 * 49);
    GD_CHECK_NEAR(t->col[2].v[0], 608.664310, 0);
    GD_CHECK_NEAR(t->col[2].v[299], 602.003660, 0);
    GD_CHECK_NEAR(t->col[1].v[299], 4.983, 0);
  }
  gd_table_free(t);
}

static void test_alloc_failures(void) {
  long n;
  for (n = 1; n < 300; n++) {
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(n);
    gdTable* t = NULL;
    char err[256] = "";
    gdStatus s = gd_trc_read_mem(small_trc, strlen(small_trc), "a.trc", &t, err, sizeof err);
    if (s == GD_OK) {
      gd_table_free(t);
      GD_CHECK(gdi_alloc_outstanding() == 0);
      break;
    }
    GD_CHECK_MSG(s == GD_ERR_NOMEM, "fail at %ld: %d %s", n, s, err);
    GD_CHECK_MSG(gdi_alloc_outstanding() == 0, "leak when allocation %ld fails", n);
  }
  GD_CHECK(n > 5 && n < 300);
  gdi_alloc_reset_counters();
}

int main(void) {
  test_read();
  test_errors();
  test_write();
  test_real_files();
  test_alloc_failures();
  return gd_test_result();
}
