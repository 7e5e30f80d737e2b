/* SPDX-License-Identifier: GPL-3.0-or-later */
#define _POSIX_C_SOURCE 200809L
/* tests for src/io/atomic.c: output appears only on commit, is removed on
 * abort, an existing file survives an aborted rewrite, errors name the path. */
#include <dirent.h>

#include "gaitdyn/io/io.h"
#include "core/internal.h"
#include "test.h"

#define DIR_ GD_TEST_TMPDIR "/atomic"

/* number of entries in DIR_ other than . and .. */
static int entries(void) {
  DIR* d = opendir(DIR_);
  if (!d) return -1;
  int n = 0;
  struct dirent* e;
  while ((e = readdir(d)))
    if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) n++;
  closedir(d);
  return n;
}

static void slurp(const char* path, char* buf, size_t n) {
  buf[0] = 0;
  FILE* f = fopen(path, "r");
  if (!f) return;
  size_t k = fread(buf, 1, n - 1, f);
  buf[k] = 0;
  fclose(f);
}

int main(void) {
  char cmd[512];
  snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s'", DIR_, DIR_);
  GD_CHECK(system(cmd) == 0);
  const char* path = DIR_ "/out.csv";
  char err[256] = "", buf[256];
  gdi_alloc_reset_counters();
  /* commit: the file appears with its content, no temporary left */
  gdAtomicFile* a = NULL;
  GD_CHECK_EQ_INT(gd_atomic_open(&a, path, err, sizeof err), GD_OK);
  GD_CHECK_EQ_INT(entries(), 1);
  FILE* f = fopen(path, "r");
  GD_CHECK(f == NULL); /* not there before the commit */
  if (f) fclose(f);
  fputs("first\n", gd_atomic_stream(a));
  GD_CHECK_EQ_INT(gd_atomic_commit(a, err, sizeof err), GD_OK);
  slurp(path, buf, sizeof buf);
  GD_CHECK(!strcmp(buf, "first\n"));
  GD_CHECK_EQ_INT(entries(), 1);
  /* abort: the old content survives, the temporary is gone */
  GD_CHECK_EQ_INT(gd_atomic_open(&a, path, err, sizeof err), GD_OK);
  fputs("partial", gd_atomic_stream(a));
  GD_CHECK_EQ_INT(entries(), 2);
  gd_atomic_abort(a);
  slurp(path, buf, sizeof buf);
  GD_CHECK(!strcmp(buf, "first\n"));
  GD_CHECK_EQ_INT(entries(), 1);
  gd_atomic_abort(NULL);
  /* a directory that does not exist */
  GD_CHECK_EQ_INT(gd_atomic_open(&a, DIR_ "/no/such/dir/x.csv", err, sizeof err), GD_ERR_IO);
  GD_CHECK_MSG(strstr(err, "x.csv: cannot create the output file"), "%s", err);
  GD_CHECK(a == NULL);
  GD_CHECK_EQ_INT(gd_atomic_open(&a, "", err, sizeof err), GD_ERR_ARG);
  /* rename onto a directory fails at commit: temporary removed, error named */
  snprintf(cmd, sizeof cmd, "mkdir -p '%s/adir/sub'", DIR_);
  GD_CHECK(system(cmd) == 0);
  GD_CHECK_EQ_INT(gd_atomic_open(&a, DIR_ "/adir", err, sizeof err), GD_OK);
  fputs("x", gd_atomic_stream(a));
  GD_CHECK_EQ_INT(gd_atomic_commit(a, err, sizeof err), GD_ERR_IO);
  GD_CHECK_MSG(strstr(err, "adir: cannot write the output file"), "%s", err);
  GD_CHECK_EQ_INT(entries(), 2); /* out.csv and adir */
  /* a writer's failure removes the output: table without columns */
  gdTable* t = NULL;
  gd_table_create(&t);
  GD_CHECK_EQ_INT(gd_csv_write(t, DIR_ "/empty.csv", NULL, err, sizeof err), GD_ERR_NODATA);
  GD_CHECK_EQ_INT(entries(), 2);
  gd_table_free(t);
  /* nothing leaked */
  GD_CHECK_EQ_INT(gdi_alloc_outstanding(), 0);
  /* allocation failures */
  for (long n = 1; n < 5; n++) {
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(n);
    gdStatus s = gd_atomic_open(&a, path, err, sizeof err);
    if (s == GD_OK) gd_atomic_abort(a);
    else GD_CHECK_EQ_INT(s, GD_ERR_NOMEM);
    GD_CHECK_EQ_INT(gdi_alloc_outstanding(), 0);
    GD_CHECK_EQ_INT(entries(), 2);
  }
  gdi_alloc_reset_counters();
  return gd_test_result();
}
