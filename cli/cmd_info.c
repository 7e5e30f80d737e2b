/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn info: summary of a motion-capture or table file.
 *
 * C3D: processor, data type, points, rates, frames, analog channels, events,
 * force plates, parameter groups (optionally every parameter and label).
 * Tables (CSV, OpenSim .mot/.sto, .trc): rows, columns with units, time
 * range and rate, header metadata. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "gaitdyn/io/c3d.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/trial/markers.h"

static void usage(FILE* f) {
  fprintf(f,
          "usage: gaitdyn info [--params] [--labels] [--markers [--side l|r]] FILE\n\n"
          "Print a summary of FILE: a C3D file (any processor type: Intel, DEC, SGI/MIPS;\n"
          "integer or float data) or a table (.csv/.tsv/.txt, OpenSim .mot/.sto, .trc).\n\n"
          "  --params   C3D: list every parameter (GROUP:NAME, type, dimensions, values)\n"
          "  --labels   C3D: list every point and analog channel label with its units\n"
          "  --markers  marker files (.c3d, .trc, CSV): which hip/knee/ankle points the sagittal\n"
          "             thigh/shank angles use, the detected walking direction, and the knee\n"
          "             flexion range (deg); --side l|r picks the leg (default r)\n"
          "  -h, --help this text\n\n"
          "Units are printed as stored in the file: point coordinates in POINT:UNITS (usually\n"
          "mm), rates in Hz, times in s, force-plate loads in N and N*m (lab frame), centre of\n"
          "pressure in m.\n\n"
          "example:\n"
          "  gaitdyn info ../shared/data/c3d-org-samples/sample_03/gait-pig.c3d\n");
}

static const char* proc_name(gdC3dProcessor p) {
  switch (p) {
    case GD_C3D_INTEL: return "Intel";
    case GD_C3D_DEC: return "DEC";
    case GD_C3D_MIPS: return "SGI/MIPS";
  }
  return "?";
}

static const char* type_name(gdC3dType t) {
  switch (t) {
    case GD_C3D_CHAR: return "char";
    case GD_C3D_BYTE: return "byte";
    case GD_C3D_INT16: return "int16";
    case GD_C3D_FLOAT: return "float";
  }
  return "?";
}

/* one parameter as "GROUP:NAME type[dims] = values" (values cut after 12) */
static void print_param(const gdC3dParam* p) {
  printf("  %s:%s %s", p->group[0] ? p->group : "?", p->name, type_name(p->type));
  if (p->ndim) {
    printf("[");
    for (int k = 0; k < p->ndim; k++) printf(k ? ",%d" : "%d", p->dim[k]);
    printf("]");
  }
  if (p->locked) printf(" locked");
  printf(" =");
  if (p->type == GD_C3D_CHAR) {
    size_t n = p->ndim == 0 ? 1 : (p->dim[0] ? p->count / (size_t)p->dim[0] : 0);
    char buf[256];
    for (size_t i = 0; i < n && i < 12; i++) {
      gd_c3d_param_string(p, i, buf, sizeof buf);
      printf(" '%s'", buf);
    }
    if (n > 12) printf(" ... (%zu strings)", n);
  } else {
    for (size_t i = 0; i < p->count && i < 12; i++) printf(" %.7g", p->values[i]);
    if (p->count > 12) printf(" ... (%zu values)", p->count);
  }
  printf("\n");
}

static int info_c3d(const char* path, int params, int labels) {
  gdC3d* c = NULL;
  char err[512];
  gdStatus s = gd_c3d_open(&c, path, err, sizeof err);
  if (s != GD_OK) {
    fprintf(stderr, "gaitdyn info: %s\n", err);
    return GD_EXIT_FAIL;
  }
  const gdC3dInfo* in = gd_c3d_info(c);
  printf("file: %s\n", path);
  printf("format: C3D, processor %s (%d), %s data (POINT:SCALE %g)\n", proc_name(in->processor),
         (int)in->processor, in->is_float ? "float" : "integer", in->point_scale);
  double dur = in->frame_count / in->point_rate;
  printf("points: %d at %g Hz, frames %ld-%ld (%ld frames, %.3f s, start %.4f s), units %s\n", in->point_count,
         in->point_rate, in->first_frame, in->first_frame + in->frame_count - 1, in->frame_count, dur,
         in->start_time, in->point_units[0] ? in->point_units : "(none)");
  if (in->analog_count)
    printf("analog: %d channels at %g Hz (%d samples per frame)\n", in->analog_count, in->analog_rate,
           in->analog_per_frame);
  else
    printf("analog: none\n");
  printf("events: %d\n", in->event_count);
  for (int i = 0; i < in->event_count; i++) {
    gdC3dEvent e;
    if (gd_c3d_event(c, i, &e) != GD_OK) continue;
    printf("  %9.5f s  %s%s%s\n", e.time, e.context, e.context[0] && e.label[0] ? " " : "", e.label);
  }
  printf("force plates: %d\n", in->force_plate_count);
  long ns = in->frame_count * in->analog_per_frame;
  double* F = ns > 0 ? malloc(sizeof(double) * 3 * (size_t)ns) : NULL;
  for (int i = 0; i < in->force_plate_count; i++) {
    gdC3dPlate pl;
    if (gd_c3d_plate(c, i, &pl) != GD_OK) continue;
    printf("  %d: type %d, channels", i + 1, pl.type);
    for (int k = 0; k < (pl.type == 3 ? 8 : 6); k++) printf(" %d", pl.channel[k] + 1);
    double cx = 0, cy = 0, cz = 0;
    for (int k = 0; k < 4; k++) cx += pl.corners[k][0] / 4, cy += pl.corners[k][1] / 4, cz += pl.corners[k][2] / 4;
    printf(", centre (%.1f, %.1f, %.1f) %s", cx, cy, cz, in->point_units);
    if (F && gd_c3d_read_plate(c, i, 0, ns, 20.0, F, NULL, NULL) == GD_OK) {
      double peak = 0;
      long at = 0;
      for (long k = 0; k < ns; k++)
        if (fabs(F[3 * k + 2]) > fabs(peak)) peak = F[3 * k + 2], at = k;
      printf(", peak vertical force %.1f N at %.3f s", peak, in->start_time + (double)at / in->analog_rate);
    }
    printf("\n");
  }
  free(F);
  /* what the reader repaired (docs/c3d.md): in the summary and on stderr */
  printf("warnings: %d\n", in->warning_count);
  for (const char* w = gd_c3d_warnings(c); *w;) {
    int len = (int)strcspn(w, "\n");
    printf("  %.*s\n", len, w);
    fprintf(stderr, "gaitdyn info: warning: %s: %.*s\n", path, len, w);
    w += len + (w[len] == '\n');
  }
  printf("groups: %d, parameters: %d\n", in->group_count, in->param_count);
  for (int g = 0; g < in->group_count; g++) {
    int id = 0, locked = 0, np = 0;
    const char* desc = NULL;
    const char* name = gd_c3d_group(c, g, &desc, &id, &locked);
    for (int i = 0; i < in->param_count; i++)
      if (gd_c3d_param_at(c, i)->group_id == id) np++;
    printf("  %-16s %3d parameters%s%s%s\n", name, np, locked ? " (locked)" : "", desc && desc[0] ? "  " : "",
           desc ? desc : "");
  }
  if (labels) {
    printf("point labels:\n");
    for (int i = 0; i < in->point_count; i++) printf("  %d %s\n", i + 1, gd_c3d_point_label(c, i));
    printf("analog labels:\n");
    for (int i = 0; i < in->analog_count; i++)
      printf("  %d %s [%s]\n", i + 1, gd_c3d_analog_label(c, i), gd_c3d_analog_units(c, i));
  }
  if (params) {
    printf("parameters:\n");
    for (int i = 0; i < in->param_count; i++) print_param(gd_c3d_param_at(c, i));
  }
  gd_c3d_close(c);
  return GD_EXIT_OK;
}

static int info_table(const char* path, gdFormat fmt) {
  gdTable* t = NULL;
  char err[512];
  gdStatus s;
  static const char* const fname[] = {"?", "CSV", "OpenSim .mot/.sto", "OpenSim .trc"};
  /* show gaps instead of refusing them */
  gdCsvOptions co = gd_csv_default_options;
  co.empty = GD_CSV_EMPTY_NAN;
  co.allow_nonfinite = 1;
  s = gd_io_read(path, fmt, &co, &t, err, sizeof err);
  if (s != GD_OK) {
    fprintf(stderr, "gaitdyn info: %s\n", err);
    return GD_EXIT_FAIL;
  }
  printf("file: %s\n", path);
  printf("format: %s table, %zu rows, %zu columns\n", fname[fmt], t->nrows, t->ncols);
  static const char* const tn[] = {"time", "time_s", "Time", "TimeStamp", NULL};
  long tc = gd_table_find_any(t, tn);
  if (tc >= 0 && t->nrows > 1) {
    const double* tv = t->col[tc].v;
    double t0 = tv[0], t1 = tv[t->nrows - 1];
    printf("time: %s from %g to %g (%.4g s span, mean rate %.6g Hz)\n", t->col[tc].name, t0, t1, t1 - t0,
           (double)(t->nrows - 1) / (t1 - t0));
  }
  printf("columns:\n");
  for (size_t j = 0; j < t->ncols; j++) {
    long nan = 0;
    for (size_t i = 0; i < t->nrows; i++)
      if (isnan(t->col[j].v[i])) nan++;
    const char* u = gd_unit_suffix(t->col[j].unit);
    printf("  %zu %s [%s]", j + 1, t->col[j].name, u[0] ? u : "-");
    if (nan) printf(" (%ld missing)", nan);
    printf("\n");
  }
  if (t->nmeta) {
    printf("metadata:\n");
    for (size_t k = 0; k < t->nmeta; k++) printf("  %s: %s\n", t->meta[k].key, t->meta[k].value);
  }
  if (t->warning[0]) printf("warning: %s\n", t->warning);
  gd_table_free(t);
  return GD_EXIT_OK;
}

/* the marker points and walking direction the angle computation picks */
static int info_markers(const char* path, char side) {
  gdMarkerSettings ms = gd_markers_default_settings;
  ms.side = side == 'l' ? GD_MARKERS_LEFT : GD_MARKERS_RIGHT;
  gdTable* t = NULL;
  char err[512];
  if (gd_markers_read_angles(path, &ms, &t, err, sizeof err) != GD_OK) {
    fprintf(stderr, "gaitdyn info: %s\n", err);
    return GD_EXIT_FAIL;
  }
  const double* k = gd_table_column(t, "knee_flexion_rad");
  const double* tm = gd_table_column(t, "time_s");
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; k && i < t->nrows; i++) lo = fmin(lo, k[i]), hi = fmax(hi, k[i]);
  printf("markers (%s leg): %s\n", side == 'l' ? "left" : "right", gd_table_meta(t, "markers"));
  printf("forward direction: %s\n", gd_table_meta(t, "forward"));
  if (t->nrows && tm)
    printf("angles: %zu samples, %.4f-%.4f s, knee flexion %.1f to %.1f deg\n", t->nrows, tm[0], tm[t->nrows - 1],
           lo * 180.0 / 3.14159265358979323846, hi * 180.0 / 3.14159265358979323846);
  if (t->warning[0]) printf("note: %s\n", t->warning);
  gd_table_free(t);
  return GD_EXIT_OK;
}

int gd_cmd_info(int argc, char** argv) {
  int params = 0, labels = 0, markers = 0;
  char side = 'r';
  const char* path = NULL;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
      usage(stdout);
      return GD_EXIT_OK;
    } else if (!strcmp(argv[i], "--params")) {
      params = 1;
    } else if (!strcmp(argv[i], "--labels")) {
      labels = 1;
    } else if (!strcmp(argv[i], "--markers")) {
      markers = 1;
    } else if (!strcmp(argv[i], "--side")) {
      if (i + 1 >= argc || (strcmp(argv[i + 1], "l") && strcmp(argv[i + 1], "r"))) {
        fprintf(stderr, "gaitdyn info: --side needs l or r\n");
        return GD_EXIT_USAGE;
      }
      side = argv[++i][0];
    } else if (argv[i][0] == '-' && argv[i][1]) {
      fprintf(stderr, "gaitdyn info: unknown option '%s'\n", argv[i]);
      usage(stderr);
      return GD_EXIT_USAGE;
    } else if (path) {
      fprintf(stderr, "gaitdyn info: one FILE only ('%s' and '%s')\n", path, argv[i]);
      return GD_EXIT_USAGE;
    } else {
      path = argv[i];
    }
  }
  if (!path) {
    fprintf(stderr, "gaitdyn info: missing FILE\n");
    usage(stderr);
    return GD_EXIT_USAGE;
  }
  if (markers) return info_markers(path, side);
  gdFormat fmt = gd_io_format_from_path(path);
  if (fmt == GD_FORMAT_C3D) return info_c3d(path, params, labels);
  if (fmt == GD_FORMAT_AUTO) {
    /* unknown extension: a C3D file has 0x50 as its second byte */
    FILE* f = fopen(path, "rb");
    if (!f) {
      fprintf(stderr, "gaitdyn info: %s: cannot open for reading\n", path);
      return GD_EXIT_FAIL;
    }
    unsigned char h[2] = {0, 0};
    size_t n = fread(h, 1, 2, f);
    fclose(f);
    if (n == 2 && h[1] == 0x50) return info_c3d(path, params, labels);
    fprintf(stderr, "gaitdyn info: %s: unknown file type (expected .c3d, .csv, .tsv, .txt, .mot, .sto or .trc)\n",
            path);
    return GD_EXIT_FAIL;
  }
  return info_table(path, fmt);
}
