/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn io: bounded whole-file reads (io_internal.h): the JSON readers,
 * C3D and the report read their input whole through these. */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "io_internal.h"

/* "name: larger than max bytes" (+ "; not a WHAT file") */
static gdStatus too_large(const char* name, size_t max, const char* what, char* err, size_t err_sz) {
  if (what)
    return gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: larger than %zu bytes; not a %s file", name, max, what);
  return gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: larger than %zu bytes", name, max);
}

gdStatus gdi_read_stream(FILE* f, const char* name, size_t max, const char* what, char** data, size_t* size,
                         char* err, size_t err_sz) {
  *data = NULL;
  *size = 0;
  if (max > SIZE_MAX - 2) max = SIZE_MAX - 2; /* room for the probe byte and the NUL */
  /* the buffer holds cap bytes and a NUL; cap grows by doubling to max + 1,
   * the one byte too many that tells a file longer than max */
  size_t cap = max < 65535 ? max + 1 : 65536, n = 0;
  char* buf = gdi_malloc(cap + 1);
  if (!buf) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", name);
  for (;;) {
    n += fread(buf + n, 1, cap - n, f);
    if (n < cap) break; /* end of file (or an error, below) */
    if (n > max) {
      gdi_free(buf);
      return too_large(name, max, what, err, err_sz);
    }
    const size_t nc = cap > max / 2 ? max + 1 : 2 * cap;
    char* nb = gdi_realloc(buf, nc + 1);
    if (!nb) {
      gdi_free(buf);
      return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", name);
    }
    buf = nb;
    cap = nc;
  }
  if (ferror(f)) {
    gdi_free(buf);
    return gdi_errf(err, err_sz, GD_ERR_IO, "%s: read error", name);
  }
  buf[n] = '\0';
  *data = buf;
  *size = n;
  return GD_OK;
}

gdStatus gdi_read_file(const char* path, size_t max, const char* what, char** data, size_t* size, char* err,
                       size_t err_sz) {
  *data = NULL;
  *size = 0;
  FILE* f = fopen(path, "rb");
  if (!f) return gdi_errf(err, err_sz, GD_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
  const gdStatus s = gdi_read_stream(f, path, max, what, data, size, err, err_sz);
  fclose(f);
  return s;
}
