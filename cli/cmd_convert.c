/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn convert: table files from one format to another (CSV, OpenSim
 * .mot/.sto, .trc), checking the time base and the values on the way. The
 * output is written atomically: on any error no output file is left. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cli.h"
#include "gaitdyn/io/c3d.h"
#include "gaitdyn/io/io.h"

static void help(FILE* f) {
  fputs("usage: gaitdyn convert IN -o OUT [options]\n"
        "\n"
        "Converts a time-series table between CSV, OpenSim .mot/.sto and .trc, and exports\n"
        "the marker trajectories of a C3D file (frame, time_s, M_x_mm, M_y_mm, M_z_mm, ...).\n"
        "The formats come from the file extensions (.csv .tsv .txt | .mot .sto | .trc | .c3d\n"
        "input) or --from/--to.\n"
        "Column names carry their unit as a suffix (time_s, knee_flexion_deg, hip_torque_Nm,\n"
        "RASI_x_mm); values are copied unchanged unless --si is given.\n"
        "\n"
        "  -o, --output OUT      output file ('-' = standard output, needs --to)\n"
        "  --from FMT            input format: csv, mot, sto, trc, c3d\n"
        "  --to FMT, --format FMT  output format: csv, mot, sto, trc\n"
        "  --header-rows N       CSV input: rows of column names, joined with '_' (gaitmap: 2)\n"
        "  --delim C             CSV input separator: comma, tab, semicolon (default: detect)\n"
        "  --out-delim C         CSV output separator: comma (default), tab, semicolon\n"
        "  --empty-nan           CSV input: empty fields are gaps (NaN) instead of errors\n"
        "  --allow-nonfinite     accept nan/inf values in the input (default: error)\n"
        "  --si                  convert known non-SI units to SI (deg->rad, dps->rad_s, mm->m,\n"
        "                        g->m_s2, ms->s), renaming the columns\n"
        "  --precision N         significant digits 1..17 (default: shortest exact round trip)\n"
        "  --in-degrees yes|no   .mot/.sto output: the inDegrees flag (default: from the input's\n"
        "                        metadata, else yes when a column is in _deg)\n"
        "  --name TEXT           .mot/.sto output: the first header line (table name)\n"
        "  --rate HZ             input without a time column: add time_s = row / HZ\n"
        "\n"
        "Checks: the time column (time, time_s, Time, TimeStamp) must exist and increase\n"
        "strictly; values must be finite unless --empty-nan/--allow-nonfinite let gaps through.\n"
        "An OpenSim time column 'time' becomes 'time_s' in CSV and back. Errors name the\n"
        "file, line and column; exit 1 and no output file. CSV to CSV is streamed row by\n"
        "row (any size of file).\n"
        "\n"
        "examples:\n"
        "  gaitdyn convert subject01_walk1_ik.mot -o ik.csv\n"
        "  gaitdyn convert subject01_walk1.trc -o markers.csv --si\n"
        "  gaitdyn convert gait-pig.c3d -o markers.trc\n"
        "  gaitdyn convert walk.csv -o walk.mot --in-degrees yes\n",
        f);
}

/* a separator from its name or the character itself */
static int parse_delim(const char* s, char* out) {
  if (!strcmp(s, "comma") || !strcmp(s, ",")) *out = ',';
  else if (!strcmp(s, "tab") || !strcmp(s, "\\t") || !strcmp(s, "\t")) *out = '\t';
  else if (!strcmp(s, "semicolon") || !strcmp(s, ";")) *out = ';';
  else return 0;
  return 1;
}

/* replace *t by a copy with a first column time_s = row / rate (Hz) */
static gdStatus add_time(gdTable** t, double rate) {
  gdTable* src = *t;
  gdTable* n = NULL;
  double* row = malloc((src->ncols + 1) * sizeof *row);
  gdStatus s = row ? gd_table_create(&n) : GD_ERR_NOMEM;
  if (s == GD_OK && gd_table_find(src, "time_s") >= 0) s = GD_ERR_ARG;
  if (s == GD_OK) s = gd_table_add_column(n, "time_s", NULL);
  for (size_t j = 0; j < src->ncols && s == GD_OK; j++) s = gd_table_add_column(n, src->col[j].name, NULL);
  for (size_t i = 0; i < src->nmeta && s == GD_OK; i++) s = gd_table_set_meta(n, src->meta[i].key, src->meta[i].value);
  for (size_t i = 0; i < src->nrows && s == GD_OK; i++) {
    row[0] = (double)i / rate;
    for (size_t j = 0; j < src->ncols; j++) row[j + 1] = src->col[j].v[i];
    s = gd_table_append_row(n, row, src->line[i]);
  }
  free(row);
  if (s != GD_OK) {
    gd_table_free(n);
    return s;
  }
  gd_table_free(src);
  *t = n;
  return GD_OK;
}

/* CSV to CSV row by row (memory bounded by one row): the same checks and
 * conversions as the whole-table path. Returns the exit code. */
static int stream_csv(const char* in, const char* out, const gdCsvOptions* copt, const gdWriteOptions* wopt,
                      int si) {
  char err[1024] = "";
  gdCsvReader* r = NULL;
  gdTable* h = NULL;
  gdCsvWriter* w = NULL;
  double* row = NULL;
  double* scale = NULL;
  int rc = GD_EXIT_FAIL;
  if (gd_csv_open(in, copt, &r, err, sizeof err) != GD_OK) {
    fprintf(stderr, "gaitdyn convert: %s\n", err);
    return GD_EXIT_FAIL;
  }
  const gdTable* src = gd_csv_reader_header(r);
  static const char* const time_names[] = {"time_s", "time", "Time", "TimeStamp", NULL};
  long tc = gd_table_find_any(src, time_names);
  if (tc < 0) {
    fprintf(stderr,
            "gaitdyn convert: %s: no time column (expected one of time_s, time, Time, TimeStamp; or give --rate HZ)\n",
            in);
    goto done;
  }
  /* output header: time as time_s, --si names, metadata */
  size_t nc = src->ncols;
  row = malloc(nc * sizeof *row);
  scale = malloc(nc * sizeof *scale);
  if (!row || !scale || gd_table_create(&h) != GD_OK) goto nomem;
  for (size_t j = 0; j < nc; j++) {
    const char* name = src->col[j].name;
    if ((long)j == tc && gd_table_find(src, "time_s") < 0) name = "time_s";
    if (gd_table_add_column(h, name, NULL) != GD_OK) goto nomem;
    scale[j] = 1.0;
    if (si && gd_unit_si(h->col[j].unit) != h->col[j].unit) {
      gd_unit_factor(h->col[j].unit, gd_unit_si(h->col[j].unit), &scale[j]);
      if (gd_table_convert(h, j, gd_unit_si(h->col[j].unit)) != GD_OK) {
        fprintf(stderr, "gaitdyn convert: %s: cannot convert column '%s' to SI units\n", in, name);
        goto done;
      }
    }
  }
  for (size_t i = 0; i < src->nmeta; i++)
    if (gd_table_set_meta(h, src->meta[i].key, src->meta[i].value) != GD_OK) goto nomem;
  if (gd_csv_writer_open(&w, out, h, wopt, err, sizeof err) != GD_OK) {
    fprintf(stderr, "gaitdyn convert: %s\n", err);
    goto done;
  }
  /* rows: strictly increasing finite time, then scaled and written */
  gdStatus s;
  long line = 0, n = 0;
  double prev = 0;
  const char* tname = src->col[tc].name;
  while ((s = gd_csv_next(r, row, &line, err, sizeof err)) == GD_OK) {
    double t = row[tc];
    if (!isfinite(t)) {
      fprintf(stderr, "gaitdyn convert: %s:%ld:%ld '%s': time is not a finite number\n", in, line, tc + 1, tname);
      goto done;
    }
    if (n > 0 && !(t > prev)) {
      fprintf(stderr, "gaitdyn convert: %s:%ld:%ld '%s': time %.10g is not after %.10g (%s); time must increase strictly\n",
              in, line, tc + 1, tname, t, prev, t == prev ? "repeated" : "goes back");
      goto done;
    }
    prev = t;
    for (size_t j = 0; j < nc; j++) row[j] *= scale[j];
    if (gd_csv_writer_row(w, row) != GD_OK) {
      fprintf(stderr, "gaitdyn convert: %s: write error\n", out);
      goto done;
    }
    n++;
  }
  if (s != GD_ERR_NODATA) {
    fprintf(stderr, "gaitdyn convert: %s\n", err);
    goto done;
  }
  if (n == 0) {
    fprintf(stderr, "gaitdyn convert: %s: no data rows\n", in);
    goto done;
  }
  s = gd_csv_writer_close(w, 1, err, sizeof err);
  w = NULL;
  if (s != GD_OK) {
    fprintf(stderr, "gaitdyn convert: %s\n", err);
    goto done;
  }
  if (strcmp(out, "-"))
    fprintf(stderr, "gaitdyn convert: %s -> %s (csv, %ld rows, %zu columns, streamed)\n", in, out, n, nc);
  rc = GD_EXIT_OK;
  goto done;
nomem:
  fprintf(stderr, "gaitdyn convert: %s: out of memory\n", in);
done:
  gd_csv_writer_close(w, 0, NULL, 0);
  gd_table_free(h);
  gd_csv_close(r);
  free(row);
  free(scale);
  return rc;
}

int gd_cmd_convert(int argc, char** argv) {
  const char* in = NULL;
  const char* out = NULL;
  gdFormat from = GD_FORMAT_AUTO, to = GD_FORMAT_AUTO;
  gdCsvOptions copt = gd_csv_default_options;
  gdWriteOptions wopt = gd_write_default_options;
  int si = 0, allow_gaps = 0;
  double rate = 0; /* Hz, --rate: make time_s for inputs without a time column */
  char err[1024] = "";

  /* options */
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      help(stdout);
      return GD_EXIT_OK;
    }
    int takes = !strcmp(a, "-o") || !strcmp(a, "--output") || !strcmp(a, "--from") || !strcmp(a, "--to") ||
                !strcmp(a, "--format") || !strcmp(a, "--header-rows") || !strcmp(a, "--delim") ||
                !strcmp(a, "--out-delim") || !strcmp(a, "--precision") || !strcmp(a, "--in-degrees") ||
                !strcmp(a, "--name") || !strcmp(a, "--rate");
    if (takes && i + 1 >= argc) {
      fprintf(stderr, "gaitdyn convert: %s needs a value (try gaitdyn convert --help)\n", a);
      return GD_EXIT_USAGE;
    }
    const char* v = takes ? argv[++i] : NULL;
    if (!strcmp(a, "-o") || !strcmp(a, "--output")) out = v;
    else if (!strcmp(a, "--from") || !strcmp(a, "--to") || !strcmp(a, "--format")) {
      gdFormat f = gd_io_format_from_name(v);
      if (f == GD_FORMAT_AUTO || (f == GD_FORMAT_C3D && strcmp(a, "--from"))) {
        fprintf(stderr, "gaitdyn convert: %s '%s': expected csv, mot, sto, trc%s\n", a, v,
                strcmp(a, "--from") ? "" : " or c3d");
        return GD_EXIT_USAGE;
      }
      if (!strcmp(a, "--from")) from = f;
      else to = f;
    } else if (!strcmp(a, "--header-rows")) {
      long n;
      if (!gd_args_whole(v, 1, 16, &n))
        return gd_args_usage("gaitdyn convert: --header-rows '%s': expected a whole number 1..16\n", v);
      copt.header_rows = (int)n;
    } else if (!strcmp(a, "--delim") || !strcmp(a, "--out-delim")) {
      char d;
      if (!parse_delim(v, &d)) {
        fprintf(stderr, "gaitdyn convert: %s '%s': expected comma, tab or semicolon\n", a, v);
        return GD_EXIT_USAGE;
      }
      if (!strcmp(a, "--delim")) copt.delim = d;
      else wopt.delim = d;
    } else if (!strcmp(a, "--precision")) {
      long n;
      if (!gd_args_whole(v, 1, 17, &n))
        return gd_args_usage("gaitdyn convert: --precision '%s': expected a whole number 1..17\n", v);
      wopt.precision = (int)n;
    } else if (!strcmp(a, "--in-degrees")) {
      if (!strcmp(v, "yes")) wopt.in_degrees = 1;
      else if (!strcmp(v, "no")) wopt.in_degrees = 0;
      else {
        fprintf(stderr, "gaitdyn convert: --in-degrees '%s': expected yes or no\n", v);
        return GD_EXIT_USAGE;
      }
    } else if (!strcmp(a, "--name")) wopt.name = v;
    else if (!strcmp(a, "--rate")) {
      if (!gd_args_real(v, 0, 1e9, GD_ARGS_OPEN_LO, &rate))
        return gd_args_usage("gaitdyn convert: --rate '%s': expected a sampling rate in Hz > 0\n", v);
    }
    else if (!strcmp(a, "--empty-nan")) {
      copt.empty = GD_CSV_EMPTY_NAN;
      allow_gaps = 1;
    } else if (!strcmp(a, "--allow-nonfinite")) {
      copt.allow_nonfinite = 1;
      allow_gaps = 1;
    } else if (!strcmp(a, "--si")) si = 1;
    else if (a[0] == '-' && a[1]) {
      fprintf(stderr, "gaitdyn convert: unknown option '%s' (try gaitdyn convert --help)\n", a);
      return GD_EXIT_USAGE;
    } else if (!in) in = a;
    else {
      fprintf(stderr, "gaitdyn convert: more than one input file ('%s', '%s')\n", in, a);
      return GD_EXIT_USAGE;
    }
  }
  if (!in || !out) {
    fprintf(stderr, "gaitdyn convert: %s (usage: gaitdyn convert IN -o OUT; try --help)\n",
            !in ? "no input file given" : "no output file given (-o OUT)");
    return GD_EXIT_USAGE;
  }
  if (from == GD_FORMAT_AUTO) from = gd_io_format_from_path(in);
  if (to == GD_FORMAT_AUTO) to = gd_io_format_from_path(out);
  if (from == GD_FORMAT_AUTO) {
    fprintf(stderr, "gaitdyn convert: %s: unknown input type (use .csv/.tsv/.txt, .mot/.sto, .trc, .c3d or --from)\n",
            in);
    return GD_EXIT_USAGE;
  }
  if (to == GD_FORMAT_AUTO || to == GD_FORMAT_C3D) {
    fprintf(stderr, "gaitdyn convert: %s: unknown output type (use .csv/.tsv/.txt, .mot/.sto, .trc or --to)\n", out);
    return GD_EXIT_USAGE;
  }
  if (!strcmp(in, out) && strcmp(in, "-")) {
    fprintf(stderr, "gaitdyn convert: the output file is the input file (%s)\n", in);
    return GD_EXIT_USAGE;
  }

  /* CSV to CSV streams row by row, so enormous files never sit in memory */
  if (from == GD_FORMAT_CSV && to == GD_FORMAT_CSV && !(rate > 0)) return stream_csv(in, out, &copt, &wopt, si);

  /* read */
  gdTable* t = NULL;
  gdStatus s;
  if (from == GD_FORMAT_C3D) {
    /* C3D: the marker trajectories (gaps stay NaN, as in .trc) */
    gdC3d* c3d = NULL;
    s = gd_c3d_open(&c3d, in, err, sizeof err);
    /* what the reader repaired (also in the output's c3d_warnings metadata) */
    for (const char* w = s == GD_OK ? gd_c3d_warnings(c3d) : ""; *w;) {
      int len = (int)strcspn(w, "\n");
      fprintf(stderr, "gaitdyn convert: warning: %s: %.*s\n", in, len, w);
      w += len + (w[len] == '\n');
    }
    if (s == GD_OK) s = gd_c3d_points_table(c3d, 1, &t, err, sizeof err);
    gd_c3d_close(c3d);
  } else
    s = gd_io_read(in, from, &copt, &t, err, sizeof err);
  if (s != GD_OK) {
    fprintf(stderr, "gaitdyn convert: %s\n", err);
    return GD_EXIT_FAIL;
  }
  if (t->warning[0]) fprintf(stderr, "gaitdyn convert: warning: %s\n", t->warning);

  /* check: a strictly increasing time base, finite values */
  static const char* const time_names[] = {"time_s", "time", "Time", "TimeStamp", NULL};
  long tc = gd_table_find_any(t, time_names);
  int rc = GD_EXIT_FAIL;
  if (tc < 0 && rate > 0) {
    if (add_time(&t, rate) != GD_OK) {
      fprintf(stderr, "gaitdyn convert: %s: out of memory\n", in);
      goto done;
    }
    tc = 0;
  }
  if (tc < 0) {
    fprintf(stderr,
            "gaitdyn convert: %s: no time column (expected one of time_s, time, Time, TimeStamp; or give --rate HZ)\n",
            in);
    goto done;
  }
  if (gd_table_check_time(t, (size_t)tc, err, sizeof err) != GD_OK) {
    fprintf(stderr, "gaitdyn convert: %s\n", err);
    goto done;
  }
  if (!allow_gaps && from != GD_FORMAT_TRC && from != GD_FORMAT_C3D && gd_table_check_finite(t, NULL, 0, err, sizeof err) != GD_OK) {
    fprintf(stderr, "gaitdyn convert: %s (use --allow-nonfinite to keep gaps)\n", err);
    goto done;
  }
  /* the time column's name in the output format */
  if (t->col[tc].unit == GD_UNIT_NONE) gd_table_set_unit(t, (size_t)tc, GD_UNIT_S);
  if (to != GD_FORMAT_MOT && strcmp(t->col[tc].name, "time_s") && gd_table_find(t, "time_s") < 0)
    gd_table_rename(t, (size_t)tc, "time_s");
  if (si && (s = gd_table_to_si(t)) != GD_OK) {
    fprintf(stderr, "gaitdyn convert: %s: cannot convert to SI units: %s\n", in, gd_status_str(s));
    goto done;
  }

  /* write atomically */
  s = gd_io_write(t, out, to, &wopt, err, sizeof err);
  if (s != GD_OK) {
    fprintf(stderr, "gaitdyn convert: %s\n", err);
    goto done;
  }
  if (strcmp(out, "-"))
    fprintf(stderr, "gaitdyn convert: %s -> %s (%s, %zu rows, %zu columns)\n", in, out, gd_io_format_name(to),
            t->nrows, t->ncols);
  rc = GD_EXIT_OK;
done:
  gd_table_free(t);
  return rc;
}
