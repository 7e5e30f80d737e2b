/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests for src/io/opensim.c: .mot/.sto version 1, versions 2-3 and SIMM
 * headers, every error, the version 1 writer (exact header) and the
 * write->read round trip, the shared OpenSim files, allocation failure. */
#include <math.h>

#include "gaitdyn/io/io.h"
#include "core/internal.h"
#include "test.h"

static gdTable* rd(const char* text, gdStatus want, const char* msg_part) {
  gdTable* t = NULL;
  char err[512] = "";
  gdStatus s = gd_opensim_read_mem(text, strlen(text), "m.mot", &t, err, sizeof err);
  GD_CHECK_MSG(s == want, "status %d (%s), expected %d for:\n%s", s, err, want, text);
  if (msg_part) GD_CHECK_MSG(strstr(err, msg_part) != NULL, "message '%s' lacks '%s'", err, msg_part);
  if (s != GD_OK) {
    GD_CHECK(t == NULL);
    gd_table_free(t);
    return NULL;
  }
  return t;
}

static int meta_is(const gdTable* t, const char* k, const char* v) {
  const char* m = gd_table_meta(t, k);
  return m && !strcmp(m, v);
}

static void test_versions(void) {
  /* version 1, as the IK tool writes it (with description lines) */
  gdTable* t = rd("Coordinates\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\n\n"
                  "Units are S.I. units (second, meters, Newtons, ...)\nAngles are in degrees.\n\nendheader\n"
                  "time\tknee_angle_r\tpelvis_tx\n"
                  "      0.40000000\t    -54.91982332\t      0.60102028\n"
                  "      0.41666667\t    -50.5\t      0.61\n",
                  GD_OK, NULL);
  if (t) {
    GD_CHECK_EQ_INT(t->nrows, 2);
    GD_CHECK_EQ_INT(t->ncols, 3);
    GD_CHECK(meta_is(t, "name", "Coordinates"));
    GD_CHECK(meta_is(t, "version", "1"));
    GD_CHECK(meta_is(t, "nRows", "2"));
    GD_CHECK(gd_opensim_in_degrees(t) == 1);
    GD_CHECK_EQ_INT(t->col[0].unit, GD_UNIT_S);
    GD_CHECK_EQ_INT(t->col[1].unit, GD_UNIT_NONE);
    GD_CHECK_NEAR(t->col[1].v[0], -54.91982332, 0);
    GD_CHECK_NEAR(t->col[0].v[1], 0.41666667, 0);
    GD_CHECK_EQ_INT(t->line[0], 12);
    GD_CHECK(t->warning[0] == 0);
  }
  gd_table_free(t);
  /* version 3 (TimeSeriesTable), CRLF line ends, trailing tabs */
  t = rd("DataRate=100.000000\r\nDataType=double\r\nversion=3\r\nOpenSimVersion=4.1\r\nendheader\r\n"
         "time\ta\tb\t\r\n0\t1\t2\t\r\n0.01\t3\t4\r\n",
         GD_OK, NULL);
  if (t) {
    GD_CHECK(t->nrows == 2 && t->ncols == 3);
    GD_CHECK(meta_is(t, "DataRate", "100.000000"));
    GD_CHECK(meta_is(t, "OpenSimVersion", "4.1"));
    GD_CHECK(gd_opensim_in_degrees(t) == 0);
    GD_CHECK_NEAR(t->col[2].v[1], 4, 0);
  }
  gd_table_free(t);
  /* vector element types: one column per component */
  t = rd("DataRate=60\nDataType=Vec3\nversion=3\nOpenSimVersion=4.1\nendheader\n"
         "time\tRASI\tLASI\n0\t1,2,3\t~[4,5,6]\n0.5\t-1,nan,1e-3\t7,8,9\n",
         GD_OK, NULL);
  if (t) {
    GD_CHECK_EQ_INT(t->ncols, 7);
    GD_CHECK(!strcmp(t->col[1].name, "RASI_x") && !strcmp(t->col[6].name, "LASI_z"));
    GD_CHECK(t->col[5].v[0] == 5 && isnan(t->col[2].v[1]) && t->col[3].v[1] == 1e-3);
  }
  gd_table_free(t);
  t = rd("DataType=Quaternion\nversion=3\nendheader\ntime\tpelvis_imu\n0\t1,0,0,0\n", GD_OK, NULL);
  if (t) GD_CHECK(t->ncols == 5 && !strcmp(t->col[1].name, "pelvis_imu_w") && t->col[1].v[0] == 1);
  gd_table_free(t);
  rd("DataType=Vec3\nversion=3\nendheader\ntime\tm\n0\t1,2\n", GD_ERR_FORMAT,
     "m.mot:5:2 'm_x': Vec3 cell has 2 components, expected 3");
  rd("DataType=Mat33\nversion=3\nendheader\ntime\tm\n0\t1\n", GD_ERR_UNSUPPORTED, "DataType=Mat33 is not supported");
  /* SIMM header, space separated */
  t = rd("name walk.mot\ndatacolumns 3\ndatarows 2\nrange 0 0.01\nendheader\n"
         "time  knee  hip\n0  1  2\n0.01 3   4\n",
         GD_OK, NULL);
  if (t) {
    GD_CHECK(meta_is(t, "name", "walk.mot"));
    GD_CHECK(meta_is(t, "datacolumns", "3"));
    GD_CHECK(meta_is(t, "range", "0 0.01"));
    GD_CHECK(t->nrows == 2 && t->ncols == 3 && t->col[1].v[1] == 3);
    GD_CHECK(t->warning[0] == 0);
  }
  gd_table_free(t);
  /* mixed: OpenSim counts then a SIMM block */
  t = rd("walk\nnRows=1\nnColumns=2\n# SIMM Motion File Header:\nname walk\ndatacolumns 2\ndatarows 1\n"
         "otherdata 1\nendheader\nTime\tx\n0.5\t-1e-3\n",
         GD_OK, NULL);
  if (t) GD_CHECK(t->nrows == 1 && meta_is(t, "name", "walk") && meta_is(t, "datarows", "1") && t->col[1].v[0] == -1e-3);
  gd_table_free(t);
  /* counts disagreeing with the data: a warning, as in OpenSim */
  t = rd("x\nversion=1\nnRows=5\nnColumns=2\nendheader\ntime\ta\n0\t1\n", GD_OK, NULL);
  if (t) GD_CHECK_MSG(strstr(t->warning, "m.mot: the header says 5 rows but the file has 1"), "%s", t->warning);
  gd_table_free(t);
  /* NaN values are kept and counted */
  t = rd("x\nendheader\ntime\ta\tb\n0\t1\tnan\n1\tNaN\t2\n", GD_OK, NULL);
  if (t) {
    GD_CHECK(isnan(t->col[2].v[0]) && isnan(t->col[1].v[1]));
    GD_CHECK_MSG(strstr(t->warning, "2 NaN values, the first at line 4 column 3 'b'"), "%s", t->warning);
  }
  gd_table_free(t);
}

static void test_errors(void) {
  rd("", GD_ERR_NODATA, "m.mot: empty file");
  rd("Coordinates\nversion=1\nnRows=2\n", GD_ERR_FORMAT, "m.mot:3: no 'endheader' line");
  rd("x\nendheader\n", GD_ERR_NODATA, "m.mot:2: no column labels after 'endheader'");
  rd("x\nendheader\nframe\ta\n0\t1\n", GD_ERR_FORMAT, "m.mot:3:1: the first column label must be 'time', got 'frame'");
  rd("x\nendheader\ntime\ta\ta\n0\t1\t2\n", GD_ERR_FORMAT, "m.mot:3: duplicated column label 'a' (columns 2 and 3)");
  rd("x\nendheader\ntime\ta\n0\t1\n1\n", GD_ERR_FORMAT, "m.mot:5: row has 1 value, the labels line 3 has 2 (truncated line?)");
  rd("x\nendheader\ntime\ta\n0\t1\t2\n", GD_ERR_FORMAT, "m.mot:4: row has 3 values");
  rd("x\nendheader\ntime\ta\n0\tabc\n", GD_ERR_FORMAT, "m.mot:4:2 'a': expected a number, got 'abc'");
  rd("x\nendheader\ntime\ta\n0\tinf\n", GD_ERR_NONFINITE, "m.mot:4:2 'a': expected a finite number, got 'inf'");
  rd("x\nendheader\ntime\ta\n0\t1e999\n", GD_ERR_NONFINITE, "got '1e999'");
  const char bin[] = "x\nendheader\ntime\ta\n0\t1\0\n";
  gdTable* t = NULL;
  char err[256] = "";
  GD_CHECK_EQ_INT(gd_opensim_read_mem(bin, sizeof bin - 1, "b.sto", &t, err, sizeof err), GD_ERR_FORMAT);
  GD_CHECK_MSG(strstr(err, "b.sto:4: NUL byte"), "%s", err);
  GD_CHECK_EQ_INT(gd_opensim_read(GD_TEST_TMPDIR "/no/such.mot", &t, err, sizeof err), GD_ERR_IO);
  GD_CHECK_MSG(strstr(err, "such.mot: cannot open"), "%s", err);
}

/* read a whole small file into buf */
static size_t slurp(const char* path, char* buf, size_t n) {
  FILE* f = fopen(path, "rb");
  if (!f) return 0;
  size_t k = fread(buf, 1, n - 1, f);
  buf[k] = 0;
  fclose(f);
  return k;
}

static void test_write(void) {
  gdTable* t = NULL;
  gd_table_create(&t);
  gd_table_add_column(t, "knee_angle_r_deg", NULL);
  gd_table_add_column(t, "time_s", NULL);
  gd_table_add_column(t, "hip_flexion_r_moment", NULL);
  gd_table_set_meta(t, "model", "paper=preset");
  gd_table_set_meta(t, "nRows", "999"); /* stale counts are never copied */
  for (int i = 0; i < 3; i++) {
    double r[3] = {-54.91982332 + i / 3.0, 0.4 + i / 60.0, i == 1 ? NAN : 0.1 * i};
    gd_table_append_row(t, r, 0);
  }
  const char* path = GD_TEST_TMPDIR "/w.mot";
  char err[256] = "", buf[4096];
  GD_CHECK_EQ_INT(gd_opensim_write(t, path, NULL, err, sizeof err), GD_OK);
  slurp(path, buf, sizeof buf);
  const char* want_head = "gaitdyn\nversion=1\nnRows=3\nnColumns=3\ninDegrees=yes\nmodel=paper=preset\nendheader\n"
                          "time\tknee_angle_r_deg\thip_flexion_r_moment\n0.4\t-54.91982332\t0\n";
  GD_CHECK_MSG(!strncmp(buf, want_head, strlen(want_head)), "file starts:\n%s", buf);
  GD_CHECK(strstr(buf, "\tnan\n") != NULL);
  /* and reads back exactly */
  gdTable* u = NULL;
  GD_CHECK_EQ_INT(gd_opensim_read(path, &u, err, sizeof err), GD_OK);
  if (u) {
    GD_CHECK_EQ_INT(u->nrows, 3);
    GD_CHECK(!strcmp(u->col[0].name, "time") && !strcmp(u->col[1].name, "knee_angle_r_deg"));
    int same = 1;
    for (int i = 0; i < 3; i++) {
      same &= u->col[0].v[i] == t->col[1].v[i];
      same &= u->col[1].v[i] == t->col[0].v[i];
      same &= u->col[2].v[i] == t->col[2].v[i] || (isnan(u->col[2].v[i]) && isnan(t->col[2].v[i]));
    }
    GD_CHECK_MSG(same, "values differ after the .mot round trip");
    GD_CHECK(gd_opensim_in_degrees(u));
    GD_CHECK(meta_is(u, "model", "paper=preset"));
    GD_CHECK(meta_is(u, "nRows", "3"));
    GD_CHECK_MSG(strstr(u->warning, "1 NaN value"), "%s", u->warning);
  }
  gd_table_free(u);
  /* options: name, inDegrees forced off, 6 digits */
  gdWriteOptions o = gd_write_default_options;
  o.name = "Inverse Dynamics Generalized Forces";
  o.in_degrees = 0;
  o.precision = 6;
  GD_CHECK_EQ_INT(gd_opensim_write(t, path, &o, err, sizeof err), GD_OK);
  slurp(path, buf, sizeof buf);
  GD_CHECK(!strncmp(buf, "Inverse Dynamics Generalized Forces\nversion=1\n", 46));
  GD_CHECK(strstr(buf, "inDegrees=no\n") != NULL);
  GD_CHECK(strstr(buf, "\n0.4\t-54.9198\t0\n") != NULL);
  /* no time column: refused, nothing written */
  gdTable* nt = NULL;
  gd_table_create(&nt);
  gd_table_add_column(nt, "a", NULL);
  remove(GD_TEST_TMPDIR "/nt.mot");
  GD_CHECK_EQ_INT(gd_opensim_write(nt, GD_TEST_TMPDIR "/nt.mot", NULL, err, sizeof err), GD_ERR_FORMAT);
  GD_CHECK_MSG(strstr(err, "no time column"), "%s", err);
  FILE* f = fopen(GD_TEST_TMPDIR "/nt.mot", "r");
  GD_CHECK(f == NULL);
  if (f) fclose(f);
  gd_table_free(nt);
  gd_table_free(t);
}

static void test_real_files(void) {
  if (!gd_test_data()) {
    printf("SKIP real files: ../shared/data not found\n");
    return;
  }
  char err[512] = "";
  gdTable* t = NULL;
  /* IK output: 73 rows x 24 columns, degrees */
  GD_CHECK_EQ_INT(gd_opensim_read(gd_test_path("opensim-gait2354-subject01/OutputReference/subject01_walk1_ik.mot"), &t, err, sizeof err), GD_OK);
  if (t) {
    GD_CHECK_EQ_INT(t->nrows, 73);
    GD_CHECK_EQ_INT(t->ncols, 24);
    GD_CHECK(meta_is(t, "name", "Coordinates"));
    GD_CHECK(gd_opensim_in_degrees(t));
    GD_CHECK_EQ_INT(gd_table_find(t, "knee_angle_r"), 10);
    GD_CHECK_NEAR(gd_table_column(t, "knee_angle_r")[0], -54.91982332, 0);
    GD_CHECK_NEAR(gd_table_column(t, "knee_angle_r")[72], -62.85809655, 0);
    GD_CHECK_NEAR(t->col[0].v[0], 0.4, 0);
    GD_CHECK_NEAR(t->col[0].v[72], 1.6, 0);
    GD_CHECK_EQ_INT(gd_table_check_time(t, 0, err, sizeof err), GD_OK);
    GD_CHECK(t->warning[0] == 0);
  }
  gd_table_free(t);
  /* ID output: 6-line header */
  t = NULL;
  GD_CHECK_EQ_INT(gd_opensim_read(gd_test_path("opensim-gait2354-subject01/OutputReference/ResultsInverseDynamics/inverse_dynamics.sto"), &t, err, sizeof err), GD_OK);
  if (t) {
    GD_CHECK_EQ_INT(t->nrows, 73);
    GD_CHECK_EQ_INT(t->ncols, 24);
    GD_CHECK(!gd_opensim_in_degrees(t));
    GD_CHECK_NEAR(gd_table_column(t, "hip_flexion_r_moment")[0], 25.83422421, 0);
    GD_CHECK_NEAR(gd_table_column(t, "hip_flexion_r_moment")[72], 14.00547737, 0);
    GD_CHECK_NEAR(gd_table_column(t, "knee_angle_r_moment")[72], -8.86754443, 0);
    GD_CHECK_EQ_INT(t->line[0], 8);
  }
  gd_table_free(t);
  /* GRF: header lines padded with tabs, 1501 rows x 19 */
  t = NULL;
  GD_CHECK_EQ_INT(gd_opensim_read(gd_test_path("opensim-gait2354-subject01/subject01_walk1_grf.mot"), &t, err, sizeof err), GD_OK);
  if (t) {
    GD_CHECK_EQ_INT(t->nrows, 1501);
    GD_CHECK_EQ_INT(t->ncols, 19);
    GD_CHECK(meta_is(t, "nRows", "1501"));
    GD_CHECK(meta_is(t, "name", "subject01_walk1_grf.mot"));
    GD_CHECK_NEAR(gd_table_column(t, "ground_force_vy")[0], 745.4661142, 0);
    GD_CHECK_NEAR(gd_table_column(t, "ground_force_vy")[1500], 726.293838, 0);
    GD_CHECK_NEAR(t->col[0].v[1500], 2.5, 0);
    GD_CHECK(t->warning[0] == 0);
  }
  /* the shared file survives write -> read bit for bit */
  const char* path = GD_TEST_TMPDIR "/grf_rt.mot";
  GD_CHECK_EQ_INT(gd_opensim_write(t, path, NULL, err, sizeof err), GD_OK);
  gdTable* u = NULL;
  GD_CHECK_EQ_INT(gd_opensim_read(path, &u, err, sizeof err), GD_OK);
  if (t && u) {
    GD_CHECK(u->nrows == t->nrows && u->ncols == t->ncols);
    int same = 1;
    for (size_t j = 0; j < t->ncols && same; j++)
      for (size_t i = 0; i < t->nrows; i++) same &= t->col[j].v[i] == u->col[j].v[i];
    GD_CHECK(same);
    GD_CHECK(meta_is(u, "name", "subject01_walk1_grf.mot"));
  }
  gd_table_free(u);
  gd_table_free(t);
}

static void test_alloc_failures(void) {
  const char* text = "Coordinates\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\n"
                     "time\ta\tb\n0\t1\t2\n1\t3\t4\n";
  long n;
  for (n = 1; n < 300; n++) {
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(n);
    gdTable* t = NULL;
    char err[256] = "";
    gdStatus s = gd_opensim_read_mem(text, strlen(text), "a.mot", &t, err, sizeof err);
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
  test_versions();
  test_errors();
  test_write();
  test_real_files();
  test_alloc_failures();
  return gd_test_result();
}
