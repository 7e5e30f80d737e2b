/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn io: atomic output. Data go to PATH.tmp.XXXXXX in the directory of
 * PATH (same file system, so rename(2) is atomic); commit renames it onto
 * PATH, abort or any error removes it. No partial output is ever left. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io_internal.h"

struct gdAtomicFile {
  FILE* f;
  char* path;  /* final name */
  char* tmp;   /* temporary name; NULL when writing stdout */
};

gdStatus gd_atomic_open(gdAtomicFile** out, const char* path, char* err, size_t err_sz) {
  if (!out || !path || !*path) return gdi_errf(err, err_sz, GD_ERR_ARG, "no output file name given");
  *out = NULL;
  gdAtomicFile* a = gdi_calloc(1, sizeof *a);
  if (!a) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", path);
  /* "-" is standard output: nothing to rename */
  if (!strcmp(path, "-")) {
    a->f = stdout;
    *out = a;
    return GD_OK;
  }
  size_t n = strlen(path);
  a->path = gdi_strdup(path);
  a->tmp = gdi_malloc(n + sizeof ".tmp.XXXXXX");
  if (!a->path || !a->tmp) {
    gdi_free(a->path);
    gdi_free(a->tmp);
    gdi_free(a);
    return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", path);
  }
  memcpy(a->tmp, path, n);
  memcpy(a->tmp + n, ".tmp.XXXXXX", sizeof ".tmp.XXXXXX");
  /* the temporary file beside the target */
  int fd = mkstemp(a->tmp);
  if (fd < 0) {
    int e = errno;
    gdi_free(a->path);
    gdi_free(a->tmp);
    gdi_free(a);
    return gdi_errf(err, err_sz, GD_ERR_IO, "%s: cannot create the output file: %s", path, strerror(e));
  }
  /* mkstemp makes 0600; give the file the usual permissions under the umask */
  mode_t mask = umask(0);
  umask(mask);
  (void)fchmod(fd, 0666 & ~mask);
  a->f = fdopen(fd, "w");
  if (!a->f) {
    int e = errno;
    close(fd);
    unlink(a->tmp);
    gdi_free(a->path);
    gdi_free(a->tmp);
    gdi_free(a);
    return gdi_errf(err, err_sz, GD_ERR_IO, "%s: cannot open the output file: %s", path, strerror(e));
  }
  *out = a;
  return GD_OK;
}

FILE* gd_atomic_stream(gdAtomicFile* a) { return a ? a->f : NULL; }

/* release the handle's memory */
static void release(gdAtomicFile* a) {
  gdi_free(a->path);
  gdi_free(a->tmp);
  gdi_free(a);
}

gdStatus gd_atomic_commit(gdAtomicFile* a, char* err, size_t err_sz) {
  if (!a) return gdi_errf(err, err_sz, GD_ERR_ARG, "no output file");
  if (!a->tmp) {
    /* stdout: flush and report write errors */
    int bad = fflush(a->f) != 0 || ferror(a->f);
    release(a);
    return bad ? gdi_errf(err, err_sz, GD_ERR_IO, "-: write error on standard output") : GD_OK;
  }
  /* flush and close, checking every step, then rename */
  int bad = fflush(a->f) != 0 || ferror(a->f);
  int e = errno;
  if (fclose(a->f) != 0 && !bad) {
    bad = 1;
    e = errno;
  }
  if (!bad && rename(a->tmp, a->path) != 0) {
    bad = 1;
    e = errno;
  }
  if (bad) {
    unlink(a->tmp);
    gdStatus s = gdi_errf(err, err_sz, GD_ERR_IO, "%s: cannot write the output file: %s", a->path,
                          strerror(e));
    release(a);
    return s;
  }
  release(a);
  return GD_OK;
}

void gd_atomic_abort(gdAtomicFile* a) {
  if (!a) return;
  if (a->tmp) {
    fclose(a->f);
    unlink(a->tmp);
  } else {
    fflush(a->f);
  }
  release(a);
}
