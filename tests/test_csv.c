/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests for src/io/csv.c: reading (metadata, comments, delimiters, quoted
 * names, multi-row headers), strict numbers and every error message, the
 * write->read round trip, the row-by-row reader on a large file, the shared
 * real files, and allocation failure. */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/io/io.h"
#include "core/internal.h"
#include "io/io_internal.h"
#include "test.h"

static gdTable* rd(const char* text, const gdCsvOptions* o, gdStatus want, const char* msg_part) {
  gdTable* t = NULL;
  char err[512] = "";
  gdStatus s = gd_csv_read_mem(text, strlen(text), "t.csv", o, &t, err, sizeof err);
  GD_CHECK_MSG(s == want, "status %d (%s), expected %d for:\n%s", s, err, want, text);
  if (msg_part) GD_CHECK_MSG(strstr(err, msg_part) != NULL, "message '%s' lacks '%s'", err, msg_part);
  if (s != GD_OK) {
    GD_CHECK(t == NULL);
    gd_table_free(t);
    return NULL;
  }
  return t;
}

static void test_read_basic(void) {
  gdTable* t = rd("# model: paper\n# subject: s01 : walking\n# a free comment\n"
                  "time_s,knee_flexion_deg,hip_torque_Nm\n"
                  "0,1.5,-2e3\n"
                  "\n"
                  "# a comment between rows\n"
                  "0.01, 2.25 ,  3\r\n"
                  "0.02,-0,1e-320\n",
                  NULL, GD_OK, NULL);
  if (!t) return;
  GD_CHECK_EQ_INT(t->ncols, 3);
  GD_CHECK_EQ_INT(t->nrows, 3);
  GD_CHECK(!strcmp(t->col[1].name, "knee_flexion_deg"));
  GD_CHECK_EQ_INT(t->col[1].unit, GD_UNIT_DEG);
  GD_CHECK_EQ_INT(t->col[2].unit, GD_UNIT_NM);
  GD_CHECK_NEAR(t->col[2].v[0], -2000.0, 0);
  GD_CHECK_NEAR(t->col[1].v[1], 2.25, 0);
  GD_CHECK(t->col[2].v[2] == 1e-320);
  GD_CHECK_EQ_INT(t->line[0], 5);
  GD_CHECK_EQ_INT(t->line[1], 8);
  GD_CHECK_EQ_INT(t->line[2], 9);
  GD_CHECK(gd_table_meta(t, "model") && !strcmp(gd_table_meta(t, "model"), "paper"));
  GD_CHECK(gd_table_meta(t, "subject") && !strcmp(gd_table_meta(t, "subject"), "s01 : walking"));
  GD_CHECK_EQ_INT(t->nmeta, 2);
  GD_CHECK(!strcmp(t->source, "t.csv"));
  gd_table_free(t);

  /* tab detected; last line without newline; quoted names (RFC 4180) */
  t = rd("\"a,b\"\t\"say \"\"hi\"\"\"\tc\n1\t2\t3\n4\t5\t6", NULL, GD_OK, NULL);
  if (t) {
    GD_CHECK(!strcmp(t->col[0].name, "a,b"));
    GD_CHECK(!strcmp(t->col[1].name, "say \"hi\""));
    GD_CHECK_EQ_INT(t->nrows, 2);
    GD_CHECK_NEAR(t->col[2].v[1], 6, 0);
  }
  gd_table_free(t);
  /* semicolon detected; header only: zero rows is fine */
  t = rd("x;y\n", NULL, GD_OK, NULL);
  if (t) GD_CHECK(t->ncols == 2 && t->nrows == 0);
  gd_table_free(t);
  /* GTK-style '%' header prefix, single column */
  t = rd("% TimeStamp\n7.00\n7.01\n", NULL, GD_OK, NULL);
  if (t) GD_CHECK(t->ncols == 1 && !strcmp(t->col[0].name, "TimeStamp") && t->nrows == 2);
  gd_table_free(t);
  /* two header rows joined, empty parts skipped, empty names numbered */
  gdCsvOptions o = gd_csv_default_options;
  o.header_rows = 2;
  t = rd(",L_TOE,L_TOE\n,x,y\n0,1,2\n", &o, GD_OK, NULL);
  if (t) {
    GD_CHECK(!strcmp(t->col[0].name, "column_1"));
    GD_CHECK(!strcmp(t->col[1].name, "L_TOE_x"));
    GD_CHECK(!strcmp(t->col[2].name, "L_TOE_y"));
  }
  gd_table_free(t);
  rd("a,b\nx,y,z\n1,2\n", &o, GD_ERR_FORMAT, "t.csv:2: header row 2 has more fields");
  rd("a,b\n", &o, GD_ERR_NODATA, "ends inside the header");
  /* empty fields: error by default, NaN by option */
  rd("a,b\n1,\n", NULL, GD_ERR_FORMAT, "t.csv:2:2 'b': expected a number, got an empty field");
  o = gd_csv_default_options;
  o.empty = GD_CSV_EMPTY_NAN;
  t = rd("a,b\n1,\n,2\n", &o, GD_OK, NULL);
  if (t) GD_CHECK(isnan(t->col[1].v[0]) && isnan(t->col[0].v[1]) && t->col[1].v[1] == 2);
  gd_table_free(t);
  /* nan/inf: error by default, values by option */
  o = gd_csv_default_options;
  o.allow_nonfinite = 1;
  t = rd("a,b\nnan,inf\n-inf,1e999\n", &o, GD_OK, NULL);
  if (t) GD_CHECK(isnan(t->col[0].v[0]) && isinf(t->col[1].v[0]) && t->col[0].v[1] < 0 && isinf(t->col[1].v[1]));
  gd_table_free(t);
  /* explicit delimiter overrides detection */
  o = gd_csv_default_options;
  o.delim = ';';
  t = rd("a,b;c\n1;2\n", &o, GD_OK, NULL);
  if (t) GD_CHECK(t->ncols == 2 && !strcmp(t->col[0].name, "a,b"));
  gd_table_free(t);
}

static void test_read_errors(void) {
  rd("", NULL, GD_ERR_NODATA, "t.csv: empty file");
  rd("\n\n# only comments\n", NULL, GD_ERR_NODATA, "empty file");
  rd("time_s,knee_deg\n0,1\n0.01,abc\n", NULL, GD_ERR_FORMAT,
     "t.csv:3:2 'knee_deg': expected a number, got 'abc'");
  rd("time_s,knee_deg\n0,1\n0.01,1.5.2\n", NULL, GD_ERR_FORMAT, "got '1.5.2'");
  rd("time_s,knee_deg\n0,0x1p3\n", NULL, GD_ERR_FORMAT, "got '0x1p3'");
  rd("time_s,knee_deg\n0,1 2\n", NULL, GD_ERR_FORMAT, "got '1 2'");
  rd("time_s,knee_deg\n0,1\n0.01\n", NULL, GD_ERR_FORMAT, "t.csv:3: row has 1 field, the header has 2 columns (truncated line?)");
  rd("time_s,knee_deg\n0,1,\n", NULL, GD_ERR_FORMAT, "t.csv:2: row has 3 fields");
  rd("time_s,knee_deg\n0,1\n0.0", NULL, GD_ERR_FORMAT, "t.csv:3: row has 1 field");
  rd("a,b,a\n1,2,3\n", NULL, GD_ERR_FORMAT, "t.csv:1: duplicated column name 'a' (columns 1 and 3)");
  rd("a,b\n1,nan\n", NULL, GD_ERR_NONFINITE, "t.csv:2:2 'b': expected a finite number, got 'nan'");
  rd("a,b\n1,1e400\n", NULL, GD_ERR_NONFINITE, "out of the double range");
  rd("a,b\n1,-inf\n", NULL, GD_ERR_NONFINITE, "got '-inf'");
  rd("a,b\n1,\"2\n", NULL, GD_ERR_FORMAT, "unterminated quoted field");
  rd("a,b\n1,2\"x\n", NULL, GD_ERR_FORMAT, "t.csv:2: malformed quoted field");
  /* binary garbage: NUL bytes */
  {
    const char bin[] = "a,b\n1,2\n\x7f" "ELF\0\0\x01\x02\n";
    gdTable* t = NULL;
    char err[256] = "";
    GD_CHECK_EQ_INT(gd_csv_read_mem(bin, sizeof bin - 1, "bin.csv", NULL, &t, err, sizeof err), GD_ERR_FORMAT);
    GD_CHECK_MSG(strstr(err, "bin.csv:3: NUL byte"), "%s", err);
    GD_CHECK(t == NULL);
  }
  /* missing file */
  {
    gdTable* t = NULL;
    char err[256] = "";
    GD_CHECK_EQ_INT(gd_csv_read(GD_TEST_TMPDIR "/does/not/exist.csv", NULL, &t, err, sizeof err), GD_ERR_IO);
    GD_CHECK_MSG(strstr(err, "exist.csv: cannot open"), "%s", err);
  }
  /* NULL error buffer is fine */
  {
    gdTable* t = NULL;
    GD_CHECK_EQ_INT(gd_csv_read_mem("a\nx\n", 4, NULL, NULL, &t, NULL, 0), GD_ERR_FORMAT);
  }
}

/* deterministic doubles over many magnitudes */
static double rnd(uint64_t* s) {
  *s ^= *s << 13;
  *s ^= *s >> 7;
  *s ^= *s << 17;
  double m = (double)(*s >> 11) / 9007199254740992.0;
  int e = (int)(*s % 40) - 20;
  return (*s & 1 ? -1 : 1) * m * pow(10.0, e);
}

static void test_round_trip(void) {
  gdTable* t = NULL;
  gd_table_create(&t);
  gd_table_add_column(t, "time_s", NULL);
  gd_table_add_column(t, "knee_flexion_deg", NULL);
  gd_table_add_column(t, "hip_torque_Nm", NULL);
  gd_table_add_column(t, "odd, \"name\"", NULL);
  gd_table_set_meta(t, "model", "paper");
  gd_table_set_meta(t, "note", "two\nlines");
  uint64_t s = 88172645463325252ull;
  for (int i = 0; i < 500; i++) {
    double row[4] = {i * 0.01, rnd(&s), rnd(&s), i == 7 ? 0.1 + 0.2 : rnd(&s)};
    gd_table_append_row(t, row, 0);
  }
  const char* path = GD_TEST_TMPDIR "/rt.csv";
  char err[256] = "";
  GD_CHECK_EQ_INT(gd_csv_write(t, path, NULL, err, sizeof err), GD_OK);
  gdTable* u = NULL;
  GD_CHECK_EQ_INT(gd_csv_read(path, NULL, &u, err, sizeof err), GD_OK);
  if (u) {
    GD_CHECK_EQ_INT(u->nrows, 500);
    GD_CHECK_EQ_INT(u->ncols, 4);
    int same = 1;
    for (size_t j = 0; j < 4; j++) {
      GD_CHECK(!strcmp(u->col[j].name, t->col[j].name));
      for (size_t i = 0; i < 500; i++) same &= u->col[j].v[i] == t->col[j].v[i];
    }
    GD_CHECK_MSG(same, "values differ after write->read with round-trip precision");
    GD_CHECK(!strcmp(gd_table_meta(u, "model"), "paper"));
    GD_CHECK(!strcmp(gd_table_meta(u, "note"), "two lines"));
    GD_CHECK_EQ_INT(u->line[0], 4);
  }
  gd_table_free(u);
  /* user precision: 4 significant digits, tab separated */
  gdWriteOptions w = gd_write_default_options;
  w.precision = 4;
  w.delim = '\t';
  w.write_meta = 0;
  GD_CHECK_EQ_INT(gd_csv_write(t, path, &w, err, sizeof err), GD_OK);
  u = NULL;
  GD_CHECK_EQ_INT(gd_csv_read(path, NULL, &u, err, sizeof err), GD_OK);
  if (u) {
    GD_CHECK_EQ_INT(u->nmeta, 0);
    double worst = 0;
    for (size_t i = 0; i < 500; i++) {
      double a = t->col[2].v[i], b = u->col[2].v[i];
      worst = fmax(worst, fabs(a - b) / fabs(a));
    }
    GD_CHECK_MSG(worst <= 5e-4 && worst > 0, "relative error %g with 4 digits", worst);
    GD_CHECK_NEAR(u->col[3].v[7], 0.3, 0);
  }
  gd_table_free(u);
  /* NaN is written as an empty field and reads back with the NaN option */
  t->col[1].v[3] = NAN;
  GD_CHECK_EQ_INT(gd_csv_write(t, path, NULL, err, sizeof err), GD_OK);
  u = NULL;
  GD_CHECK_EQ_INT(gd_csv_read(path, NULL, &u, err, sizeof err), GD_ERR_FORMAT);
  GD_CHECK_MSG(strstr(err, "rt.csv:7:2 'knee_flexion_deg': expected a number, got an empty field"), "%s", err);
  gdCsvOptions o = gd_csv_default_options;
  o.empty = GD_CSV_EMPTY_NAN;
  GD_CHECK_EQ_INT(gd_csv_read(path, &o, &u, err, sizeof err), GD_OK);
  if (u) GD_CHECK(isnan(u->col[1].v[3]) && u->col[1].v[4] == t->col[1].v[4]);
  gd_table_free(u);
  gd_table_free(t);
}

/* row-by-row writing: nothing at the path until the commit, then the rows */
static void test_writer(void) {
  const char* path = GD_TEST_TMPDIR "/stream_w.csv";
  remove(path);
  gdTable* h = NULL;
  gd_table_create(&h);
  gd_table_add_column(h, "time_s", NULL);
  gd_table_add_column(h, "knee_torque_Nm", NULL);
  gd_table_set_meta(h, "model", "paper");
  gdCsvWriter* w = NULL;
  char err[256] = "";
  GD_CHECK_EQ_INT(gd_csv_writer_open(&w, path, h, NULL, err, sizeof err), GD_OK);
  for (int i = 0; i < 1000; i++) {
    double r[2] = {i * 0.001, i == 5 ? NAN : sin(i * 0.01)};
    GD_CHECK_EQ_INT(gd_csv_writer_row(w, r), GD_OK);
  }
  FILE* f = fopen(path, "r");
  GD_CHECK(f == NULL);
  if (f) fclose(f);
  GD_CHECK_EQ_INT(gd_csv_writer_close(w, 1, err, sizeof err), GD_OK);
  gdCsvOptions o = gd_csv_default_options;
  o.empty = GD_CSV_EMPTY_NAN;
  gdTable* u = NULL;
  GD_CHECK_EQ_INT(gd_csv_read(path, &o, &u, err, sizeof err), GD_OK);
  if (u) {
    GD_CHECK_EQ_INT(u->nrows, 1000);
    GD_CHECK(!strcmp(gd_table_meta(u, "model"), "paper"));
    GD_CHECK(isnan(u->col[1].v[5]) && u->col[1].v[999] == sin(999 * 0.01));
  }
  gd_table_free(u);
  /* an aborted writer leaves nothing */
  const char* p2 = GD_TEST_TMPDIR "/stream_abort.csv";
  remove(p2);
  GD_CHECK_EQ_INT(gd_csv_writer_open(&w, p2, h, NULL, err, sizeof err), GD_OK);
  double r[2] = {0, 1};
  gd_csv_writer_row(w, r);
  GD_CHECK_EQ_INT(gd_csv_writer_close(w, 0, err, sizeof err), GD_OK);
  f = fopen(p2, "r");
  GD_CHECK(f == NULL);
  if (f) fclose(f);
  GD_CHECK_EQ_INT(gd_csv_writer_close(NULL, 1, err, sizeof err), GD_OK);
  gd_table_free(h);
}

/* row-by-row reading of a file with many rows */
static void test_stream(void) {
  const char* path = GD_TEST_TMPDIR "/big.csv";
  FILE* f = fopen(path, "w");
  GD_CHECK(f != NULL);
  if (!f) return;
  const long n = 300000;
  fprintf(f, "# rate_Hz: 1000\ntime_s,gyro_dps\n");
  for (long i = 0; i < n; i++) fprintf(f, "%.3f,%ld\n", i * 0.001, i % 97);
  fclose(f);
  gdCsvReader* r = NULL;
  char err[256] = "";
  GD_CHECK_EQ_INT(gd_csv_open(path, NULL, &r, err, sizeof err), GD_OK);
  if (!r) return;
  const gdTable* h = gd_csv_reader_header(r);
  GD_CHECK_EQ_INT(h->ncols, 2);
  GD_CHECK_EQ_INT(h->nrows, 0);
  GD_CHECK_EQ_INT(h->col[1].unit, GD_UNIT_DPS);
  GD_CHECK(!strcmp(gd_table_meta(h, "rate_Hz"), "1000"));
  double row[2], sum = 0, last_t = -1;
  long rows = 0, line = 0;
  gdStatus s;
  gdi_alloc_reset_counters();
  while ((s = gd_csv_next(r, row, &line, err, sizeof err)) == GD_OK) {
    rows++;
    sum += row[1];
    last_t = row[0];
  }
  /* bounded memory: the reader did not allocate per row */
  GD_CHECK_MSG(gdi_alloc_count() < 50, "%ld allocations while streaming", gdi_alloc_count());
  GD_CHECK_EQ_INT(s, GD_ERR_NODATA);
  GD_CHECK_EQ_INT(rows, n);
  GD_CHECK_EQ_INT(line, n + 2);
  double want = 0;
  for (long i = 0; i < n; i++) want += (double)(i % 97);
  GD_CHECK_NEAR(sum, want, 0);
  GD_CHECK_NEAR(last_t, (n - 1) * 0.001, 1e-9);
  gd_csv_close(r);
  gd_csv_close(NULL);
  /* an error after good rows comes after those rows */
  f = fopen(path, "w");
  fprintf(f, "a\n1\n2\nz\n3\n");
  fclose(f);
  GD_CHECK_EQ_INT(gd_csv_open(path, NULL, &r, err, sizeof err), GD_OK);
  GD_CHECK_EQ_INT(gd_csv_next(r, row, &line, err, sizeof err), GD_OK);
  GD_CHECK_EQ_INT(gd_csv_next(r, row, &line, err, sizeof err), GD_OK);
  GD_CHECK_EQ_INT(line, 3);
  GD_CHECK_EQ_INT(gd_csv_next(r, row, &line, err, sizeof err), GD_ERR_FORMAT);
  GD_CHECK_MSG(strstr(err, "big.csv:4:1 'a': expected a number, got 'z'"), "%s", err);
  gd_csv_close(r);
  remove(path);
}

static void test_real_files(void) {
  if (!gd_test_data()) {
    printf("SKIP real files: ../shared/data not found\n");
    return;
  }
  char err[512] = "";
  /* GTK raw data: tab separated, '%' header, 301 samples at 100 Hz, 22 NaN marker gaps */
  gdTable* t = NULL;
  GD_CHECK_EQ_INT(gd_csv_read(gd_test_path("gtk-leg2d-treadmill-subject7/rawdata.txt"), NULL, &t, err, sizeof err), GD_ERR_NONFINITE);
  GD_CHECK_MSG(strstr(err, "rawdata.txt:40:8 'RLM.PosX': expected a finite number, got 'NaN'"), "%s", err);
  gdCsvOptions nf = gd_csv_default_options;
  nf.allow_nonfinite = 1;
  GD_CHECK_EQ_INT(gd_csv_read(gd_test_path("gtk-leg2d-treadmill-subject7/rawdata.txt"), &nf, &t, err, sizeof err), GD_OK);
  if (t) {
    int nans = 0;
    for (size_t j = 0; j < t->ncols; j++)
      for (size_t i = 0; i < t->nrows; i++) nans += isnan(t->col[j].v[i]);
    GD_CHECK_EQ_INT(nans, 22);
    GD_CHECK_EQ_INT(gd_table_check_finite(t, NULL, 0, err, sizeof err), GD_ERR_NONFINITE);
    GD_CHECK_MSG(strstr(err, "rawdata.txt:40:8 'RLM.PosX': value is NaN"), "%s", err);
    GD_CHECK_EQ_INT(t->ncols, 16);
    GD_CHECK_EQ_INT(t->nrows, 301);
    GD_CHECK(!strcmp(t->col[0].name, "TimeStamp"));
    GD_CHECK(!strcmp(t->col[15].name, "FP2.MomZ"));
    GD_CHECK_NEAR(t->col[0].v[0], 7.00, 0);
    GD_CHECK_NEAR(gd_table_column(t, "RSHO.PosX")[0], 0.66164, 0);
    GD_CHECK_NEAR(gd_table_column(t, "FP2.ForY")[1], 1.13969, 0);
    GD_CHECK_NEAR(t->col[0].v[300], 10.00, 1e-12);
    GD_CHECK_EQ_INT(gd_table_check_time(t, 0, err, sizeof err), GD_OK);
  }
  gd_table_free(t);
  /* GTK reference results: units in the names */
  t = NULL;
  GD_CHECK_EQ_INT(gd_csv_read(gd_test_path("gtk-leg2d-treadmill-subject7/refresults.csv"), NULL, &t, err, sizeof err), GD_OK);
  if (t) {
    GD_CHECK_EQ_INT(t->ncols, 16);
    GD_CHECK_EQ_INT(t->nrows, 301);
    GD_CHECK_EQ_INT(t->col[0].unit, GD_UNIT_S);
    GD_CHECK_EQ_INT(gd_table_find(t, "knee_angle_rad"), 2);
    GD_CHECK_EQ_INT(t->col[2].unit, GD_UNIT_RAD);
    GD_CHECK_EQ_INT(t->col[5].unit, GD_UNIT_RAD_S);
    GD_CHECK_EQ_INT(t->col[7].unit, GD_UNIT_NM_KG);
    GD_CHECK_NEAR(t->col[2].v[0], 0.7875730987086098, 0);
    GD_CHECK_NEAR(t->col[8].v[1], -0.09031451364686269, 0);
  }
  gd_table_free(t);
  /* gaitmap: two header rows (sensor, axis) */
  gdCsvOptions o = gd_csv_default_options;
  o.header_rows = 2;
  t = NULL;
  GD_CHECK_EQ_INT(gd_csv_read(gd_test_path("gaitmap-foot-imu-mocap-5047/imu_sample.csv"), &o, &t, err, sizeof err), GD_OK);
  GD_CHECK_MSG(err[0] == 0 || t, "%s", err);
  if (t) {
    GD_CHECK_EQ_INT(t->ncols, 13);
    GD_CHECK_EQ_INT(t->nrows, 7928);
    GD_CHECK(!strcmp(t->col[0].name, "sensor_axis"));
    GD_CHECK_EQ_INT(gd_table_find(t, "left_sensor_acc_x"), 1);
    GD_CHECK_EQ_INT(gd_table_find(t, "right_sensor_gyr_z"), 12);
    GD_CHECK_NEAR(t->col[1].v[0], 0.8808107066241624, 0);
    GD_CHECK_NEAR(t->col[0].v[7927], 7927, 0);
    GD_CHECK_EQ_INT(t->line[0], 3);
  }
  gd_table_free(t);
  /* without the option the second header row is reported, naming line and column */
  t = NULL;
  GD_CHECK_EQ_INT(gd_csv_read(gd_test_path("gaitmap-foot-imu-mocap-5047/imu_sample.csv"), NULL, &t, err, sizeof err), GD_ERR_FORMAT);
  GD_CHECK_MSG(strstr(err, "imu_sample.csv:1: duplicated column name 'left_sensor'"), "%s", err);
}

static void test_alloc_failures(void) {
  const char* text = "# model: paper\n# k2: v2\ntime_s,a,b,c,d,e,f,g,h,i,j,k,l,m,n,o,p,q\n"
                     "0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17\n0.1,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17\n";
  long n;
  for (n = 1; n < 500; n++) {
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(n);
    gdTable* t = NULL;
    char err[256] = "";
    gdStatus s = gd_csv_read_mem(text, strlen(text), "a.csv", NULL, &t, err, sizeof err);
    if (s == GD_OK) {
      GD_CHECK(t && t->nrows == 2 && t->ncols == 18);
      gd_table_free(t);
      GD_CHECK(gdi_alloc_outstanding() == 0);
      break;
    }
    GD_CHECK_MSG(s == GD_ERR_NOMEM && strstr(err, "out of memory"), "fail at %ld: %d %s", n, s, err);
    GD_CHECK(t == NULL);
    GD_CHECK_MSG(gdi_alloc_outstanding() == 0, "leak when allocation %ld fails", n);
  }
  GD_CHECK(n > 5 && n < 500);
  gdi_alloc_reset_counters();
}

/* progress of gd_csv_read / gd_csv_read_mem: fractions of the bytes read,
 * non-decreasing, at most ~200 reports plus the final 1; none of 1 when the
 * read fails */
typedef struct progressLog {
  int calls, ones, bad_stage;
  double last, min_step;
  int decreasing;
} progressLog;

static void log_progress(void* user, double f, const char* stage) {
  progressLog* p = user;
  if (p->calls && f < p->last) p->decreasing = 1;
  if (p->calls && f - p->last < p->min_step) p->min_step = f - p->last;
  if (!stage || strcmp(stage, "reading")) p->bad_stage = 1;
  p->last = f;
  p->calls++;
  p->ones += f == 1.0;
  GD_CHECK(f >= 0.0 && f <= 1.0);
}

static void test_progress(void) {
  enum { ROWS = 20000 };
  size_t cap = 64 + ROWS * 32;
  char* text = malloc(cap);
  size_t len = (size_t)snprintf(text, cap, "time_s,a_deg\n");
  for (int i = 0; i < ROWS; i++)
    len += (size_t)snprintf(text + len, cap - len, "%d.%02d,%d\n", i / 100, i % 100, i % 7);
  gdCsvOptions o = gd_csv_default_options;
  o.progress = log_progress;
  for (int file = 0; file < 2; file++) {
    progressLog p = {0, 0, 0, 0.0, 1.0, 0};
    o.progress_user = &p;
    gdTable* t = NULL;
    char err[256] = "";
    gdStatus s = file ? gd_csv_read(gd_test_put("progress.csv", text), &o, &t, err, sizeof err)
                      : gd_csv_read_mem(text, len, "progress.csv", &o, &t, err, sizeof err);
    GD_CHECK_EQ_INT(s, GD_OK);
    GD_CHECK(t && t->nrows == ROWS);
    GD_CHECK_MSG(p.calls > 100 && p.calls <= 202, "%d progress reports", p.calls);
    GD_CHECK_EQ_INT(p.ones, 1);
    GD_CHECK(p.last == 1.0 && !p.decreasing && !p.bad_stage);
    GD_CHECK(p.min_step >= 0.0);
    gd_table_free(t);
  }
  /* a row that fails at the end: reports up to there, never 1 */
  len += (size_t)snprintf(text + len, cap - len, "9999,x\n");
  progressLog p = {0, 0, 0, 0.0, 1.0, 0};
  o.progress_user = &p;
  gdTable* t = NULL;
  char err[256] = "";
  GD_CHECK_EQ_INT(gd_csv_read_mem(text, len, "bad.csv", &o, &t, err, sizeof err), GD_ERR_FORMAT);
  GD_CHECK(t == NULL && p.calls > 100 && p.ones == 0 && p.last > 0.99);
  free(text);
}

/* the number parser's fast path (src/io/lines.c) against strtod: the same
 * status for every string and, for numbers, the same bits. The reference is
 * the strtod rule gdi_parse_number documents. */
static int ref_parse(const char* s, double* out) {
  s = gdi_lskip(s);
  if (*s == '\0' || *s == '\r' || *s == '\n') return GDI_NUM_EMPTY;
  if (strpbrk(s, "xX")) return GDI_NUM_BAD;
  char* end = NULL;
  errno = 0;
  double v = strtod(s, &end);
  if (end == s) return GDI_NUM_BAD;
  int range = errno == ERANGE;
  end = (char*)gdi_lskip(end);
  while (*end == '\r' || *end == '\n') end++;
  if (*end != '\0') return GDI_NUM_BAD;
  *out = v;
  if (range && isinf(v)) return GDI_NUM_RANGE;
  if (!isfinite(v)) return GDI_NUM_NONFINITE;
  return GDI_NUM_OK;
}

static uint64_t rng_state = 0x9E3779B97F4A7C15ull;
static unsigned urnd(unsigned n) {
  rng_state ^= rng_state << 13, rng_state ^= rng_state >> 7, rng_state ^= rng_state << 17;
  return (unsigned)(rng_state % n);
}

static int same_parse(const char* s) {
  double a = 0.0, b = 0.0;
  int ra = gdi_parse_number(s, &a), rb = ref_parse(s, &b);
  if (ra != rb) return 0;
  return ra != GDI_NUM_OK || memcmp(&a, &b, sizeof a) == 0;
}

static void test_number_fast_path(void) {
  static const char* const edge[] = {
      "0", "-0", "+0", "-0.0e5", "1", "1.", ".5", "-.5e-3", "+.5E+3", ".", "-", "+", "e5", "1e", "1e+",
      "1e-", "1e22", "1e23", "1e-22", "1e-23", "9007199254740992", "9007199254740993",
      "9007199254740993e-5", "0.1", "0.2", "0.3", "1.7976931348623157e308", "4.9e-324", "1e400",
      "-1e400", "1e-400", "nan", "inf", "-inf", "0x10", "1e5x", "12.25e-3 ", "3\r\n", "3\n\t",
      "3 \t\r", "3\r \n", " 42", "1,5", "1..5", "1e5.5", "--1", "+-1", "00000000000000000001.5",
      "1.0000000000000000000", "123456789012345678", "0.000000000000000000000000001",
      "-0.1635", "0.2108", "0.0531", "99999999999999999999e-10"};
  for (size_t i = 0; i < sizeof edge / sizeof *edge; i++)
    GD_CHECK_MSG(same_parse(edge[i]), "fast path and strtod differ on '%s'", edge[i]);
  /* random decimals: sign, integer and fraction digits (leading zeros too),
   * exponent, trailing blanks, now and then a stray character */
  static const char tail[] = " \t\r\n";
  char buf[96];
  int bad = 0, fast_ok = 0;
  for (int it = 0; it < 2000000 && bad < 5; it++) {
    size_t k = 0;
    unsigned r = urnd(4);
    if (r == 1) buf[k++] = '-';
    if (r == 2) buf[k++] = '+';
    unsigned ni = urnd(19), nf = urnd(3) ? urnd(19) : 0;
    for (unsigned j = 0; j < ni; j++) buf[k++] = (char)('0' + (urnd(4) ? urnd(10) : 0));
    if (nf || urnd(4) == 0) buf[k++] = '.';
    for (unsigned j = 0; j < nf; j++) buf[k++] = (char)('0' + urnd(10));
    if (urnd(3) == 0) {
      buf[k++] = urnd(2) ? 'e' : 'E';
      unsigned es = urnd(3);
      if (es) buf[k++] = es == 1 ? '-' : '+';
      unsigned ne = urnd(4);
      for (unsigned j = 0; j < ne; j++) buf[k++] = (char)('0' + urnd(10));
    }
    unsigned nt = urnd(4) == 0 ? urnd(3) : 0;
    for (unsigned j = 0; j < nt; j++) buf[k++] = tail[urnd(4)];
    if (urnd(50) == 0) buf[urnd((unsigned)k + 1)] = "x.e-+ 5"[urnd(7)];
    buf[k] = '\0';
    double v;
    fast_ok += gdi_parse_number(buf, &v) == GDI_NUM_OK;
    if (!same_parse(buf)) {
      bad++;
      GD_CHECK_MSG(0, "fast path and strtod differ on '%s'", buf);
    }
  }
  GD_CHECK(fast_ok > 500000); /* the generator reaches numbers, not only errors */
}

int main(void) {
  test_number_fast_path();
  test_read_basic();
  test_progress();
  test_read_errors();
  test_round_trip();
  test_stream();
  test_writer();
  test_real_files();
  test_alloc_failures();
  return gd_test_result();
}
