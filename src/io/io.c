/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn io: the table formats by file name, and reading/writing any of
 * them through one call (used by the CLI and by commands that accept
 * several input formats). */
#include <ctype.h>
#include <string.h>

#include "gaitdyn/io/c3d.h"
#include "io_internal.h"

/* case-insensitive equality */
static int ieq(const char* a, const char* b) {
  for (; *a && *b; a++, b++)
    if (tolower((unsigned char)*a) != tolower((unsigned char)*b)) return 0;
  return *a == *b;
}

gdFormat gd_io_format_from_name(const char* n) {
  if (!n) return GD_FORMAT_AUTO;
  if (ieq(n, "csv") || ieq(n, "tsv") || ieq(n, "txt")) return GD_FORMAT_CSV;
  if (ieq(n, "mot") || ieq(n, "sto")) return GD_FORMAT_MOT;
  if (ieq(n, "trc")) return GD_FORMAT_TRC;
  if (ieq(n, "c3d")) return GD_FORMAT_C3D;
  return GD_FORMAT_AUTO;
}

gdFormat gd_io_format_from_path(const char* path) {
  if (!path) return GD_FORMAT_AUTO;
  const char* slash = strrchr(path, '/');
  const char* dot = strrchr(slash ? slash : path, '.');
  return dot ? gd_io_format_from_name(dot + 1) : GD_FORMAT_AUTO;
}

const char* gd_io_format_name(gdFormat f) {
  switch (f) {
    case GD_FORMAT_CSV: return "csv";
    case GD_FORMAT_MOT: return "mot";
    case GD_FORMAT_TRC: return "trc";
    case GD_FORMAT_C3D: return "c3d";
    default: return "auto";
  }
}

gdStatus gd_io_read(const char* path, gdFormat fmt, const gdCsvOptions* csv_opts, gdTable** out, char* err,
                    size_t err_sz) {
  if (!out) return gdi_errf(err, err_sz, GD_ERR_ARG, "no output table");
  *out = NULL;
  if (fmt == GD_FORMAT_AUTO) fmt = gd_io_format_from_path(path);
  switch (fmt) {
    case GD_FORMAT_CSV: return gd_csv_read(path, csv_opts, out, err, err_sz);
    case GD_FORMAT_MOT: return gd_opensim_read(path, out, err, err_sz);
    case GD_FORMAT_TRC: return gd_trc_read(path, out, err, err_sz);
    case GD_FORMAT_C3D: {
      /* marker trajectories of a C3D file (the C3D module) */
      gdC3d* c = NULL;
      GD_TRY(gd_c3d_open(&c, path, err, err_sz));
      gdStatus s = gd_c3d_points_table(c, 1, out, err, err_sz);
      gd_c3d_close(c);
      return s;
    }
    default:
      return gdi_errf(err, err_sz, GD_ERR_UNSUPPORTED,
                      "%s: unknown file type (expected .csv, .tsv, .txt, .mot, .sto, .trc or .c3d)", path ? path : "");
  }
}

gdStatus gd_io_write(const gdTable* t, const char* path, gdFormat fmt, const gdWriteOptions* opts, char* err,
                     size_t err_sz) {
  if (fmt == GD_FORMAT_AUTO) fmt = gd_io_format_from_path(path);
  switch (fmt) {
    case GD_FORMAT_CSV: return gd_csv_write(t, path, opts, err, err_sz);
    case GD_FORMAT_MOT: return gd_opensim_write(t, path, opts, err, err_sz);
    case GD_FORMAT_TRC: return gd_trc_write(t, path, opts, err, err_sz);
    case GD_FORMAT_C3D:
      return gdi_errf(err, err_sz, GD_ERR_UNSUPPORTED, "%s: writing C3D files is not supported", path ? path : "");
    default:
      return gdi_errf(err, err_sz, GD_ERR_UNSUPPORTED,
                      "%s: unknown output file type (expected .csv, .tsv, .txt, .mot, .sto or .trc)", path ? path : "");
  }
}
