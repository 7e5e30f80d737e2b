/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests for src/io/io.c: formats from names and extensions, gd_io_read /
 * gd_io_write dispatching to every format (write->read through the
 * dispatcher), C3D markers, unknown types. */
#include <math.h>

#include "gaitdyn/io/io.h"
#include "core/internal.h"
#include "test.h"

static void test_formats(void) {
  GD_CHECK_EQ_INT(gd_io_format_from_path("a/b/walk.CSV"), GD_FORMAT_CSV);
  GD_CHECK_EQ_INT(gd_io_format_from_path("x.tsv"), GD_FORMAT_CSV);
  GD_CHECK_EQ_INT(gd_io_format_from_path("rawdata.txt"), GD_FORMAT_CSV);
  GD_CHECK_EQ_INT(gd_io_format_from_path("ik.mot"), GD_FORMAT_MOT);
  GD_CHECK_EQ_INT(gd_io_format_from_path("id.sto"), GD_FORMAT_MOT);
  GD_CHECK_EQ_INT(gd_io_format_from_path("m.trc"), GD_FORMAT_TRC);
  GD_CHECK_EQ_INT(gd_io_format_from_path("gait.c3d"), GD_FORMAT_C3D);
  GD_CHECK_EQ_INT(gd_io_format_from_path("dir.csv/noext"), GD_FORMAT_AUTO);
  GD_CHECK_EQ_INT(gd_io_format_from_path("model.json"), GD_FORMAT_AUTO);
  GD_CHECK_EQ_INT(gd_io_format_from_path(NULL), GD_FORMAT_AUTO);
  GD_CHECK_EQ_INT(gd_io_format_from_name("STO"), GD_FORMAT_MOT);
  GD_CHECK_EQ_INT(gd_io_format_from_name("xls"), GD_FORMAT_AUTO);
  for (int f = GD_FORMAT_CSV; f < GD_NFORMAT; f++)
    GD_CHECK_EQ_INT(gd_io_format_from_name(gd_io_format_name((gdFormat)f)), f);
  GD_CHECK(!strcmp(gd_io_format_name(GD_FORMAT_AUTO), "auto"));
}

/* one marker table written and read back through the dispatcher in every format */
static void test_dispatch(void) {
  gdTable* t = NULL;
  gd_table_create(&t);
  gd_table_add_column(t, "time_s", NULL);
  gd_table_add_column(t, "HEE_x_mm", NULL);
  gd_table_add_column(t, "HEE_y_mm", NULL);
  gd_table_add_column(t, "HEE_z_mm", NULL);
  for (int i = 0; i < 4; i++) {
    double r[4] = {i / 100.0, 100.0 + i, -2.5 * i, 1e-3 * i};
    gd_table_append_row(t, r, 0);
  }
  const char* paths[] = {GD_TEST_TMPDIR "/d.csv", GD_TEST_TMPDIR "/d.mot", GD_TEST_TMPDIR "/d.trc"};
  /* time column index in what comes back: CSV keeps the order, .mot too, .trc adds frame */
  const size_t first[] = {1, 1, 2};
  char err[256] = "";
  for (int k = 0; k < 3; k++) {
    GD_CHECK_MSG(gd_io_write(t, paths[k], GD_FORMAT_AUTO, NULL, err, sizeof err) == GD_OK, "%s", err);
    gdTable* u = NULL;
    GD_CHECK_MSG(gd_io_read(paths[k], GD_FORMAT_AUTO, NULL, &u, err, sizeof err) == GD_OK, "%s", err);
    if (!u) continue;
    GD_CHECK_EQ_INT(u->nrows, 4);
    GD_CHECK_EQ_INT(u->ncols, 4 + (k == 2));
    int same = 1;
    for (size_t j = 0; j < 3; j++)
      for (size_t i = 0; i < 4; i++) same &= u->col[first[k] + j].v[i] == t->col[1 + j].v[i];
    GD_CHECK_MSG(same, "values differ through %s", paths[k]);
    gd_table_free(u);
  }
  /* an explicit format wins over the extension */
  GD_CHECK_EQ_INT(gd_io_write(t, GD_TEST_TMPDIR "/d.dat", GD_FORMAT_MOT, NULL, err, sizeof err), GD_OK);
  gdTable* u = NULL;
  GD_CHECK_EQ_INT(gd_io_read(GD_TEST_TMPDIR "/d.dat", GD_FORMAT_MOT, NULL, &u, err, sizeof err), GD_OK);
  if (u) GD_CHECK(u->nrows == 4 && !strcmp(u->col[0].name, "time"));
  gd_table_free(u);
  /* unknown types */
  GD_CHECK_EQ_INT(gd_io_read(GD_TEST_TMPDIR "/d.dat", GD_FORMAT_AUTO, NULL, &u, err, sizeof err), GD_ERR_UNSUPPORTED);
  GD_CHECK_MSG(strstr(err, "d.dat: unknown file type"), "%s", err);
  GD_CHECK_EQ_INT(gd_io_write(t, GD_TEST_TMPDIR "/d.xls", GD_FORMAT_AUTO, NULL, err, sizeof err), GD_ERR_UNSUPPORTED);
  GD_CHECK_EQ_INT(gd_io_write(t, GD_TEST_TMPDIR "/d.c3d", GD_FORMAT_AUTO, NULL, err, sizeof err), GD_ERR_UNSUPPORTED);
  GD_CHECK_MSG(strstr(err, "writing C3D files is not supported"), "%s", err);
  /* CSV options reach the CSV reader */
  FILE* f = fopen(GD_TEST_TMPDIR "/gaps.csv", "w");
  fputs("time_s,a\n0,\n0.1,1\n", f);
  fclose(f);
  GD_CHECK_EQ_INT(gd_io_read(GD_TEST_TMPDIR "/gaps.csv", GD_FORMAT_AUTO, NULL, &u, err, sizeof err), GD_ERR_FORMAT);
  gdCsvOptions o = gd_csv_default_options;
  o.empty = GD_CSV_EMPTY_NAN;
  GD_CHECK_EQ_INT(gd_io_read(GD_TEST_TMPDIR "/gaps.csv", GD_FORMAT_AUTO, &o, &u, err, sizeof err), GD_OK);
  if (u) GD_CHECK(isnan(u->col[1].v[0]));
  gd_table_free(u);
  gd_table_free(t);
}

/* C3D markers through the dispatcher (gait-pig.c3d: 142 frames, 49 markers) */
static void test_c3d(void) {
  if (!gd_test_data()) {
    printf("SKIP C3D: ../shared/data not found\n");
    return;
  }
  gdTable* t = NULL;
  char err[512] = "";
  GD_CHECK_MSG(gd_io_read(gd_test_path("c3d-org-samples/sample_03/gait-pig.c3d"), GD_FORMAT_AUTO, NULL, &t, err,
                          sizeof err) == GD_OK, "%s", err);
  if (t) {
    GD_CHECK_EQ_INT(t->nrows, 142);
    GD_CHECK_EQ_INT(t->ncols, 2 + 3 * 49);
    GD_CHECK(!strcmp(t->col[1].name, "time_s"));
    GD_CHECK_EQ_INT(t->col[2].unit, GD_UNIT_MM);
    GD_CHECK_EQ_INT(gd_table_check_time(t, 1, err, sizeof err), GD_OK);
  }
  gd_table_free(t);
  GD_CHECK_EQ_INT(gd_io_read(GD_TEST_TMPDIR "/none.c3d", GD_FORMAT_AUTO, NULL, &t, err, sizeof err), GD_ERR_IO);
}

int main(void) {
  gdi_alloc_reset_counters();
  test_formats();
  test_dispatch();
  test_c3d();
  GD_CHECK_EQ_INT(gdi_alloc_outstanding(), 0);
  return gd_test_result();
}
