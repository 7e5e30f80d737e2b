/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The one-pass gyroscope CSV reader (src/gyro/gait_csv_fast.c) against the
 * table reader (gd_csv_read) it replaces for long recordings: the same
 * recording bit for bit (every sample, n, rate, t0, notes) and the same
 * analysis (events, strides), on the real gaitmap and Marpino files through
 * examples/maps and on generated files with the forms instruments write
 * (CRLF, blank and comment lines, exponents, signs, blanks, NaN and empty
 * fields, long decimals for strtod, no last newline, other delimiters); that
 * it takes those files itself (GDI_GAIT_READ_FAST) and leaves a quoted header
 * to the table reader; errors identical to the table reader's, naming
 * file:line and column (truncated last line, text field, ragged row, NUL
 * byte, time going back); every number equal to strtod's. And the
 * file-source analysis (gd_gait_read_analyze_csv, src/gyro/gait_stream.c)
 * against reading into memory and gd_gait_analyze on all those files: every
 * field of the result the same bit for bit where it takes the file (the 19
 * Marpino walks, the generated walks with standing, NaN runs across its
 * chunks of rows included), the reader's answer
 * (errors included) where it leaves it. */
#define _POSIX_C_SOURCE 200809L /* opendir */
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_map.h"
#include "gaitdyn/gyro/gait_read.h"
#include "gyro/gait_read_internal.h"
#include "core/internal.h"
#include "test.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#ifndef GD_SOURCE_DIR
#define GD_SOURCE_DIR "."
#endif

/* two recordings equal bit for bit */
static int same_recording(const gdGaitRecording* a, const gdGaitRecording* b, const char* what) {
  int ok = a->in.n == b->in.n && a->rows == b->rows && a->resampled == b->resampled &&
           !memcmp(&a->in.rate_hz, &b->in.rate_hz, sizeof(double)) && !memcmp(&a->in.t0, &b->in.t0, sizeof(double)) &&
           !memcmp(a->in.naxes, b->in.naxes, sizeof a->in.naxes) &&
           !memcmp(a->acc_naxes, b->acc_naxes, sizeof a->acc_naxes) && !strcmp(a->note, b->note) &&
           a->in.axis_given == b->in.axis_given;
  for (int s = 0; s < 2 && ok; s++)
    for (int g = 0; g < GD_NSEG && ok; g++) {
      ok = !a->gyro[s][g] == !b->gyro[s][g] && !a->acc[s][g] == !b->acc[s][g] && a->in.gyro[s][g] == a->gyro[s][g] &&
           b->in.gyro[s][g] == b->gyro[s][g];
      if (ok && a->gyro[s][g]) ok = !memcmp(a->gyro[s][g], b->gyro[s][g], 3 * a->in.n * sizeof(double));
      if (ok && a->acc[s][g]) ok = !memcmp(a->acc[s][g], b->acc[s][g], 3 * a->in.n * sizeof(double));
    }
  GD_CHECK_MSG(ok, "%s: the one-pass and the table reader's recordings differ (n %zu / %zu, note '%s' / '%s')", what,
               a->in.n, b->in.n, a->note, b->note);
  return ok;
}

/* doubles equal bit for bit (NaN included) */
static int same_bits(double a, double b) { return !memcmp(&a, &b, sizeof a); }

/* the field by field equality of events, strides and temporal parameters (not
 * memcmp of the structs: their padding is not part of the result) */
static int same_results(const gdGaitResult* a, const gdGaitResult* b) {
  int ok = a->nev == b->nev && a->nst == b->nst && a->nbout == b->nbout && a->n_turn == b->n_turn &&
           same_bits(a->still_s, b->still_s);
  for (size_t i = 0; ok && i < a->nev; i++) {
    const gdEvent *x = &a->ev[i], *y = &b->ev[i];
    ok = same_bits(x->time, y->time) && x->index == y->index && x->type == y->type && x->side == y->side;
  }
  for (size_t i = 0; ok && i < a->nst; i++) {
    const gdStride *x = &a->st[i], *y = &b->st[i];
    const gdTemporal *p = &a->tp[i], *q = &b->tp[i];
    ok = x->side == y->side && x->hs == y->hs && x->to == y->to && x->ms == y->ms && x->next_hs == y->next_hs &&
         same_bits(x->hs_time, y->hs_time) && same_bits(x->to_time, y->to_time) &&
         same_bits(x->ms_time, y->ms_time) && same_bits(x->next_hs_time, y->next_hs_time) && x->bout == y->bout &&
         x->flags == y->flags && same_bits(a->net_rot[i], b->net_rot[i]);
    ok = ok && p->side == q->side && p->bout == q->bout && p->flags == q->flags && same_bits(p->hs_time, q->hs_time) &&
         same_bits(p->stride_time, q->stride_time) && same_bits(p->stance, q->stance) &&
         same_bits(p->swing, q->swing) && same_bits(p->stance_pct, q->stance_pct) &&
         same_bits(p->swing_pct, q->swing_pct) && same_bits(p->cadence, q->cadence) &&
         same_bits(p->step_time, q->step_time) && same_bits(p->double_support, q->double_support) &&
         same_bits(p->double_support_pct, q->double_support_pct);
  }
  for (int s = 0; ok && s < 2; s++)
    for (int g = 0; ok && g < GD_NSEG; g++)
      ok = !a->w[s][g] == !b->w[s][g] && (!a->w[s][g] || !memcmp(a->w[s][g], b->w[s][g], a->n * sizeof(double)));
  return ok;
}

/* the analysis of both the same: events, strides, sagittal rates bit for bit */
static void same_analysis(const gdGaitRecording* a, const gdGaitRecording* b, const char* what) {
  gdGaitResult ra, rb;
  gdStatus sa = gd_gait_analyze(&ra, &a->in, NULL), sb = gd_gait_analyze(&rb, &b->in, NULL);
  GD_CHECK_MSG(sa == sb, "%s: analysis %s / %s", what, gd_status_str(sa), gd_status_str(sb));
  if (sa == GD_OK && sb == GD_OK)
    GD_CHECK_MSG(same_results(&ra, &rb), "%s: events or strides differ (%zu / %zu events)", what, ra.nev, rb.nev);
  gd_gait_free(&ra);
  gd_gait_free(&rb);
}

/* the sensors' axes, signs, biases and still time equal bit for bit */
static int same_sensors(const gdGaitResult* a, const gdGaitResult* b) {
  int ok = a->n == b->n && same_bits(a->t0, b->t0) && same_bits(a->rate_hz, b->rate_hz) &&
           a->n_terminal == b->n_terminal && !memcmp(a->event_segment, b->event_segment, sizeof a->event_segment);
  for (int s = 0; ok && s < 2; s++)
    for (int g = 0; ok && g < GD_NSEG; g++) {
      const gdGaitSensor *x = &a->sensor[s][g], *y = &b->sensor[s][g];
      ok = x->present == y->present && x->bias_method == y->bias_method && x->n_still == y->n_still &&
           x->axis.method == y->axis.method && x->axis.sign_method == y->axis.sign_method &&
           same_bits(x->axis.explained, y->axis.explained) && same_bits(x->sign_score, y->sign_score);
      for (int k = 0; ok && k < 3; k++) ok = same_bits(x->axis.axis[k], y->axis.axis[k]) && same_bits(x->bias[k], y->bias[k]);
    }
  return ok;
}

/* the file-source analysis (gait_stream.c) against reading into memory and
 * gd_gait_analyze: every field of the result and of the recording's
 * description the same, or the file left to the reader (GD_ERR_UNSUPPORTED);
 * returns 1 when it took the file */
static int streams_taken, streams_left;

static int same_stream(const char* path, const gdSensorMap* map, const gdGaitReadOptions* o) {
  gdGaitResult ra, rb;
  gdGaitRecording a, b;
  char ea[512] = "", eb[512] = "";
  int aa = 0, ab = 0;
  gdStatus sa = gdi_gait_read_analyze_mode(&ra, &a, path, map, o, NULL, GDI_GAIT_ANALYZE_STREAM, &aa, ea, sizeof ea);
  gdStatus sb = gdi_gait_read_analyze_mode(&rb, &b, path, map, o, NULL, GDI_GAIT_ANALYZE_MEMORY, &ab, eb, sizeof eb);
  int taken = sa != GD_ERR_UNSUPPORTED;
  if (taken) {
    GD_CHECK_MSG(sa == sb && aa == ab, "%s: file source %s, in memory %s", path, gd_status_str(sa), gd_status_str(sb));
    GD_CHECK_MSG(!a.in.gyro[0][GD_SHANK] && !a.gyro[1][GD_SHANK] && !a.acc[0][GD_FOOT], "%s: arrays kept", path);
    int ok = a.in.n == b.in.n && a.rows == b.rows && same_bits(a.in.rate_hz, b.in.rate_hz) &&
             same_bits(a.in.t0, b.in.t0) && !memcmp(a.in.naxes, b.in.naxes, sizeof a.in.naxes) &&
             !memcmp(a.acc_naxes, b.acc_naxes, sizeof a.acc_naxes) && !strcmp(a.note, b.note) &&
             a.resampled == b.resampled && a.in.axis_given == b.in.axis_given &&
             !memcmp(a.in.axis, b.in.axis, sizeof a.in.axis);
    GD_CHECK_MSG(ok, "%s: the recordings' descriptions differ (note '%s' / '%s')", path, a.note, b.note);
    if (sa == GD_OK && sb == GD_OK)
      GD_CHECK_MSG(same_results(&ra, &rb) && same_sensors(&ra, &rb), "%s: the file source's analysis differs", path);
  }
  streams_taken += taken, streams_left += !taken;
  gd_gait_free(&ra), gd_gait_free(&rb);
  gd_gait_recording_free(&a), gd_gait_recording_free(&b);
  return taken;
}

/* read path both ways (map nullable); fast_expected: the one-pass reader must take it itself */
static void compare(const char* path, const gdSensorMap* map, const gdGaitReadOptions* o, int fast_expected,
                    int analyze) {
  gdGaitRecording a, b, f;
  char ea[512] = "", eb[512] = "", ef[512] = "";
  gdStatus sa = gdi_gait_read_csv_mode(&a, path, map, o, GDI_GAIT_READ_AUTO, ea, sizeof ea);
  gdStatus sb = gdi_gait_read_csv_mode(&b, path, map, o, GDI_GAIT_READ_TABLE, eb, sizeof eb);
  gdStatus sf = gdi_gait_read_csv_mode(&f, path, map, o, GDI_GAIT_READ_FAST, ef, sizeof ef);
  GD_CHECK_MSG(sa == sb && !strcmp(ea, eb), "%s: status %s / %s, '%s' / '%s'", path, gd_status_str(sa),
               gd_status_str(sb), ea, eb);
  if (fast_expected) GD_CHECK_MSG(sf == GD_OK, "%s: the one-pass reader leaves it: %s", path, ef);
  else GD_CHECK_MSG(sf == GD_ERR_UNSUPPORTED, "%s: the one-pass reader takes it (%s)", path, gd_status_str(sf));
  if (sa == GD_OK && sb == GD_OK && same_recording(&a, &b, path) && analyze) same_analysis(&a, &b, path);
  if (sa == GD_OK) same_stream(path, map, o);
  gd_gait_recording_free(&a);
  gd_gait_recording_free(&b);
  gd_gait_recording_free(&f);
}

/* the error of both readers, identical, holding `want` */
static void same_error(const char* path, const gdGaitReadOptions* o, const char* want) {
  gdGaitRecording a, b;
  char ea[512] = "", eb[512] = "";
  gdStatus sa = gdi_gait_read_csv_mode(&a, path, NULL, o, GDI_GAIT_READ_AUTO, ea, sizeof ea);
  gdStatus sb = gdi_gait_read_csv_mode(&b, path, NULL, o, GDI_GAIT_READ_TABLE, eb, sizeof eb);
  GD_CHECK_MSG(sa != GD_OK && sa == sb && !strcmp(ea, eb) && strstr(ea, want),
               "%s: %s / %s, '%s' / '%s' (want '%s')", path, gd_status_str(sa), gd_status_str(sb), ea, eb, want);
  GD_CHECK(a.in.n == 0 && !a.gyro[1][GD_SHANK] && b.in.n == 0);
  /* the file source leaves a file with an error to the reader */
  gdGaitResult r;
  int an = 1;
  GD_CHECK_MSG(gdi_gait_read_analyze_mode(&r, &a, path, NULL, o, NULL, GDI_GAIT_ANALYZE_STREAM, &an, ea, sizeof ea) ==
                       GD_ERR_UNSUPPORTED && !an,
               "%s: the file source takes a file with an error", path);
  /* and the reading through it gives the reader's error */
  GD_CHECK(gdi_gait_read_analyze_mode(&r, &a, path, NULL, o, NULL, GDI_GAIT_ANALYZE_AUTO, &an, ea, sizeof ea) == sb &&
           !an && !strcmp(ea, eb));
}

static const char* tmp_path(const char* name) {
  static char p[4][4096];
  static int k = 0;
  k = (k + 1) % 4;
  snprintf(p[k], sizeof p[k], "%s/%s", GD_TEST_TMPDIR, name);
  return p[k];
}

/* a walking-like file: time_s, both shanks (3 axes) and one thigh, deg/s;
 * line k of the data (0-based) written by row(); eol the line end */
typedef void (*rowFn)(FILE* f, size_t i, double t, const double* w, void* user);

/* s of standing (bias and a little noise) at the start and the end of a written walk */
static double walk_still_s = 0.0;

static const char* write_walk(const char* name, const char* header, size_t n, const char* eol, int last_newline,
                              rowFn row, void* user) {
  const char* path = tmp_path(name);
  FILE* f = fopen(path, "wb");
  if (!f) return path;
  fprintf(f, "%s%s", header, eol);
  for (size_t i = 0; i < n; i++) {
    double t = (double)i / 100.0, p = fmod(t / 1.1, 1.0);
    double w[7];
    for (int k = 0; k < 7; k++) {
      double ph = p + (k >= 3 && k < 6 ? 0.5 : 0.0);
      w[k] = (k % 3 == 2 ? 280.0 : 40.0) * sin(2 * M_PI * ph - 0.3 * k) + 60.0 * sin(4 * M_PI * ph) + 0.7 * k;
      if (t < walk_still_s || t >= (double)n / 100.0 - walk_still_s) w[k] = 0.7 * k + 0.3 * sin(37.0 * (double)i + k);
    }
    row(f, i, t, w, user);
    if (i + 1 < n || last_newline) fputs(eol, f);
  }
  fclose(f);
  return path;
}

#define WALK_HEADER                                                                                                 \
  "time_s,left_shank_gyr_x_dps,left_shank_gyr_y_dps,left_shank_gyr_z_dps,right_shank_gyr_x_dps,right_shank_gyr_y_" \
  "dps,right_shank_gyr_z_dps,left_thigh_gyr_z_dps,temperature_c"

/* plain: the form of instruments and the benchmark */
static void row_plain(FILE* f, size_t i, double t, const double* w, void* user) {
  (void)i, (void)user;
  fprintf(f, "%.5f", t);
  for (int k = 0; k < 7; k++) fprintf(f, ",%.4f", w[k]);
  fprintf(f, ",%.1f", 31.5);
}

/* every number form the readers take, rotating over the fields; blank and
 * comment lines, NaN and empty fields (short gaps) here and there */
static void row_forms(FILE* f, size_t i, double t, const double* w, void* user) {
  const char* eol = user;
  if (i % 97 == 5) fprintf(f, "%s", eol);                 /* blank line */
  if (i % 131 == 7) fprintf(f, "  \t %s", eol);            /* blanks only */
  if (i % 151 == 9) fprintf(f, "# a comment, 1,2,3%s", eol); /* comment line */
  fprintf(f, "%.5f", t);
  for (int k = 0; k < 7; k++) {
    double v = w[k];
    switch ((i + (size_t)k) % 13) {
      case 0: fprintf(f, ",%.6e", v); break;            /* exponent */
      case 1: fprintf(f, ",%.3E", v); break;            /* capital E */
      case 2: fprintf(f, ",%+.4f", v); break;           /* explicit sign */
      case 3: fprintf(f, ", %.4f ", v); break;          /* blanks around */
      case 4: fprintf(f, ",%.17g", v); break;           /* 17 digits: strtod */
      case 5: fprintf(f, ",%.0f.", v); break;           /* "12." */
      case 6: fprintf(f, ",%.2fe+0", v); break;         /* exponent zero */
      case 7: fprintf(f, ",%.25f", v); break;           /* more than 19 digits */
      case 8: fprintf(f, ",%.4f\t", v); break;          /* a trailing tab */
      default: fprintf(f, ",%.4f", v);
    }
  }
  if (i % 211 == 17) fprintf(f, ",nan"); /* an ignored column may hold NaN */
  else fprintf(f, ",%s", i % 89 == 3 ? "" : "31.5");
}

/* gaps: empty fields and NaN spellings in the gyroscope columns (filled) */
static void row_gaps(FILE* f, size_t i, double t, const double* w, void* user) {
  (void)user;
  fprintf(f, "%.5f", t);
  for (int k = 0; k < 7; k++) {
    if (i % 50 == (size_t)(7 * k) % 50 && i > 0) fprintf(f, ",%s", k % 3 == 0 ? "" : k % 3 == 1 ? "NaN" : "nan");
    else fprintf(f, ",%.4f", w[k]);
  }
  fprintf(f, ",31.5");
}

/* another delimiter: tab or semicolon (user), decimals as written */
static void row_delim(FILE* f, size_t i, double t, const double* w, void* user) {
  (void)i;
  char d = *(const char*)user;
  fprintf(f, "%.5f", t);
  for (int k = 0; k < 7; k++) fprintf(f, "%c%.4f", d, w[k]);
  fprintf(f, "%c31.5", d);
}

/* uneven time stamps (resampled) */
/* a few NaN runs far apart: one across the file source's chunks of 4096 rows, one starting a chunk */
static void row_gaps_few(FILE* f, size_t i, double t, const double* w, void* user) {
  (void)user;
  fprintf(f, "%.5f", t);
  for (int k = 0; k < 7; k++) {
    int gap = (k == 1 && i >= 6000 && i < 6004) || (k == 4 && i >= 12288 && i < 12292) ||
              (k == 6 && i >= 4095 && i < 4097);
    if (gap) fprintf(f, ",%s", k == 6 ? "" : "NaN");
    else fprintf(f, ",%.4f", w[k]);
  }
  fprintf(f, ",31.5");
}
static void row_jitter(FILE* f, size_t i, double t, const double* w, void* user) {
  (void)user;
  fprintf(f, "%.5f", t + (i % 3 == 1 ? 0.0021 : 0.0));
  for (int k = 0; k < 7; k++) fprintf(f, ",%.4f", w[k]);
  fprintf(f, ",31.5");
}

static void test_generated(void) {
  char tab = '\t', semi = ';';
  compare(write_walk("fast_plain.csv", WALK_HEADER, 6000, "\n", 1, row_plain, NULL), NULL, NULL, 1, 1);
  compare(write_walk("fast_crlf.csv", WALK_HEADER, 6000, "\r\n", 1, row_plain, NULL), NULL, NULL, 1, 1);
  compare(write_walk("fast_nolast.csv", WALK_HEADER, 3000, "\n", 0, row_plain, NULL), NULL, NULL, 1, 0);
  compare(write_walk("fast_nolast_crlf.csv", WALK_HEADER, 3000, "\r\n", 0, row_plain, NULL), NULL, NULL, 1, 0);
  compare(write_walk("fast_forms.csv", WALK_HEADER, 6000, "\n", 1, row_forms, "\n"), NULL, NULL, 1, 1);
  compare(write_walk("fast_forms_crlf.csv", WALK_HEADER, 6000, "\r\n", 1, row_forms, "\r\n"), NULL, NULL, 1, 0);
  compare(write_walk("fast_gaps.csv", WALK_HEADER, 6000, "\n", 1, row_gaps, NULL), NULL, NULL, 1, 1);
  compare(write_walk("fast_jitter.csv", WALK_HEADER, 4000, "\n", 1, row_jitter, NULL), NULL, NULL, 1, 0);
  /* metadata and comments before the header, GTK's '%' prefix, blanks around names */
  compare(write_walk("fast_meta.csv", "# source: test\n# rate: 100\n\n%" WALK_HEADER, 3000, "\n", 1, row_plain, NULL),
          NULL, NULL, 1, 0);
  char hdr[1024];
  snprintf(hdr, sizeof hdr, "%s", WALK_HEADER);
  for (char* p = hdr; *p; p++)
    if (*p == ',') *p = '\t';
  compare(write_walk("fast_tab.csv", hdr, 3000, "\n", 1, row_delim, &tab), NULL, NULL, 1, 0);
  for (char* p = hdr; *p; p++)
    if (*p == '\t') *p = ';';
  compare(write_walk("fast_semi.csv", hdr, 3000, "\n", 1, row_delim, &semi), NULL, NULL, 1, 0);
  /* no time column: the given rate */
  gdGaitReadOptions o = gd_gait_read_default_options;
  o.rate_hz = 100.0;
  compare(write_walk("fast_notime.csv", WALK_HEADER, 3000, "\n", 1, row_plain, NULL), NULL, &o, 1, 0);
  /* with standing at both ends (still-window bias): the file-source analysis takes them */
  walk_still_s = 8.0;
  int before = streams_taken;
  compare(write_walk("fast_still.csv", WALK_HEADER, 6000, "\n", 1, row_plain, NULL), NULL, NULL, 1, 1);
  compare(write_walk("fast_still_crlf.csv", WALK_HEADER, 5000, "\r\n", 0, row_plain, NULL), NULL, NULL, 1, 0);
  compare(write_walk("fast_still_forms.csv", WALK_HEADER, 6000, "\n", 1, row_forms, "\n"), NULL, NULL, 1, 0);
  compare(write_walk("fast_still_gaps.csv", WALK_HEADER, 6000, "\n", 1, row_gaps, NULL), NULL, NULL, 1, 1);
  compare(write_walk("fast_still_notime.csv", WALK_HEADER, 5000, "\n", 1, row_plain, NULL), NULL, &o, 1, 0);
  compare(write_walk("fast_still_tab.csv", hdr, 5000, "\n", 1, row_delim, &semi), NULL, NULL, 1, 0);
  compare(write_walk("fast_still_gaps_few.csv", WALK_HEADER, 14000, "\n", 1, row_gaps_few, NULL), NULL, NULL, 1, 0);
  GD_CHECK_MSG(streams_taken - before == 7, "the file source took %d of the 7 walks with standing",
               streams_taken - before);
  compare(write_walk("fast_still_jitter.csv", WALK_HEADER, 5000, "\n", 1, row_jitter, NULL), NULL, NULL, 1, 0);
  GD_CHECK_MSG(streams_taken - before == 7, "the file source took a file to resample");
  walk_still_s = 0.0;
  /* a quoted header name: the table reader's (the same recording) */
  compare(write_walk("fast_quoted.csv",
                     "time_s,\"left_shank_gyr_x_dps\",left_shank_gyr_y_dps,left_shank_gyr_z_dps,right_shank_gyr_x_"
                     "dps,right_shank_gyr_y_dps,right_shank_gyr_z_dps,left_thigh_gyr_z_dps,temperature_c",
                     3000, "\n", 1, row_plain, NULL),
          NULL, NULL, 0, 0);
}

/* a plain file with one line replaced by `bad` (line numbers 1-based, the header is line 1) */
static const char* write_bad(const char* name, size_t n, size_t bad_line, const char* bad, int last_newline) {
  const char* path = tmp_path(name);
  FILE* f = fopen(path, "wb");
  if (!f) return path;
  fputs(WALK_HEADER "\n", f);
  for (size_t i = 0; i < n; i++) {
    if (i + 2 == bad_line) fputs(bad, f);
    else {
      fprintf(f, "%.2f", (double)i / 100.0);
      for (int k = 0; k < 7; k++) fprintf(f, ",%.3f", 100.0 * sin(0.05 * (double)i + k));
      fputs(",31.5", f);
    }
    if (i + 1 < n || last_newline) fputc('\n', f);
  }
  fclose(f);
  return path;
}

static void test_errors(void) {
  /* a line replaced, and the message both readers give (after the path) */
  static const struct {
    const char *name, *bad, *want;
    size_t line;
    int last_newline;
  } cases[] = {
      /* a truncated last line (a recording cut short), naming the line */
      {"fast_trunc.csv", "29.99,1.5,2.5", ":3001: row has 3 fields, the header has 9 columns (truncated line?)", 3001, 0},
      {"fast_text.csv", "12.32,1,2,3,4,5,abc,7,8", ":1234:7 'right_shank_gyr_z_dps': expected a number, got 'abc'", 1234, 1},
      {"fast_extra.csv", "0.75,1,2,3,4,5,6,7,8,9", ":77: row has 10 fields", 77, 1},
      {"fast_back.csv", "4.00,1,2,3,4,5,6,7,8", ":500:1 'time_s': time 4 is not after 4.97", 500, 1},
      {"fast_range.csv", "8.98,1,2,3e9,4,5,6,7,8", ":900: column 'left_shank_gyr_z_dps': 3e+09 is not an angular rate", 900, 1},
      {"fast_inf.csv", "8.99,1,2,inf,4,5,6,7,8", ":901: column 'left_shank_gyr_z_dps': value is not finite", 901, 1},
      {"fast_cr.csv", "14.99,1,2,3\r4,5,6,7,8", ":1501: row has 4 fields", 1501, 1},
  };
  char want[4200];
  for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
    const char* p = write_bad(cases[k].name, 3000, cases[k].line, cases[k].bad, cases[k].last_newline);
    snprintf(want, sizeof want, "%s%s", p, cases[k].want);
    same_error(p, NULL, want);
  }
  /* a quoted number: the table reader's (and its answer) */
  const char* p = write_bad("fast_quote.csv", 3000, 1500, "14.98,1,\"2\",3,4,5,6,7,8", 1);
  compare(p, NULL, NULL, 0, 0);
  /* a NUL byte */
  p = write_bad("fast_nul.csv", 3000, 1502, "15.00,1,2,3,4,5,6,7,8", 1);
  FILE* f = fopen(p, "r+b");
  if (f) {
    char line[256];
    for (int k = 0; k < 1502 && fgets(line, sizeof line, f); k++) {
    }
    fseek(f, -4, SEEK_CUR);
    fputc('\0', f);
    fclose(f);
  }
  snprintf(want, sizeof want, "%s:1502: NUL byte", p);
  same_error(p, NULL, want);
  /* a NaN run too long to fill */
  p = tmp_path("fast_longgap.csv");
  f = fopen(p, "wb");
  if (f) {
    fputs(WALK_HEADER "\n", f);
    for (int i = 0; i < 3000; i++)
      fprintf(f, "%.2f,1,2,%s,4,5,6,7,8\n", i / 100.0, i >= 1000 && i < 1100 ? "" : "3");
    fclose(f);
  }
  snprintf(want, sizeof want, "%s:1002: column 'left_shank_gyr_z_dps': 100 missing (NaN) samples from here", p);
  same_error(p, NULL, want);
}

/* every number of the one-pass reader equal to strtod's (rad/s: read as written) */
static void test_numbers(void) {
  const char* p = tmp_path("fast_numbers.csv");
  FILE* f = fopen(p, "wb");
  enum { N = 40000 };
  static char text[N][48];
  unsigned long long s = 88172645463325252ULL;
  for (int i = 0; i < N; i++) {
    s ^= s << 13, s ^= s >> 7, s ^= s << 17;
    /* 1-19 digits, 1-3 before the point (or "0.000ddd"), an exponent keeping it below 100 rad/s */
    int nd = 1 + (int)(s % 19), nint = 1 + (int)((s >> 8) % 3), form = (int)((s >> 12) % 5);
    if (nint > nd) nint = nd;
    char* q = text[i];
    if ((s >> 16) & 1) *q++ = (s >> 17) & 1 ? '-' : '+';
    if (form == 4) q += sprintf(q, "0.%0*d", (int)((s >> 20) % 6), 0), nint = 0;
    unsigned long long r = s;
    for (int d = 0; d < nd; d++) {
      if (d == nint && nint) *q++ = '.';
      r = r * 6364136223846793005ULL + 1442695040888963407ULL;
      *q++ = (char)('0' + (d == 0 && nint ? 1 + (r >> 33) % 9 : (r >> 33) % 10));
    }
    if (form == 1 || (form == 0 && nint == 3)) q += sprintf(q, "e-%d", (int)((s >> 24) % 20) + 1);
    else if (form == 2) q += sprintf(q, "E%+d", 1 - nint);
    else if (form == 3) q += sprintf(q, nint < 3 ? "e0" : "e-1");
    *q = '\0';
  }
  if (f) {
    fputs("time_s,left_shank_gyr_x_rad_s\n", f);
    for (int i = 0; i < N; i++) fprintf(f, "%d.01,%s\n", i, text[i]);
    fclose(f);
  }
  gdGaitRecording r;
  char err[512] = "";
  gdGaitReadOptions o = gd_gait_read_default_options;
  gdStatus st = gdi_gait_read_csv_mode(&r, p, NULL, &o, GDI_GAIT_READ_FAST, err, sizeof err);
  GD_CHECK_MSG(st == GD_OK, "%s", err);
  size_t bad = 0, big = 0;
  for (int i = 0; st == GD_OK && i < N; i++) {
    double want = strtod(text[i], NULL), got = r.gyro[0][GD_SHANK][3 * i];
    if (fabs(want) > 100.0) {
      big++;
      continue;
    }
    if (memcmp(&want, &got, sizeof want) && bad++ < 3) fprintf(stderr, "'%s': strtod %.17g, read %.17g\n", text[i], want, got);
  }
  GD_CHECK_MSG(bad == 0, "%zu of %d numbers differ from strtod", bad, N);
  GD_CHECK(big == 0);
  gd_gait_recording_free(&r);
}

/* the real files through their maps */
static void test_real(void) {
  if (!gd_test_data()) {
    printf("shared data absent: the real files are not compared\n");
    return;
  }
  char mp[4096], p[8400], err[512];
  gdSensorMap m;
  snprintf(mp, sizeof mp, "%s/examples/maps/gaitmap.json", GD_SOURCE_DIR);
  GD_CHECK_MSG(gd_gait_map_read(mp, &m, err, sizeof err) == GD_OK, "%s", err);
  static const char* const gm[2] = {"imu_sample.csv", "imu_sample_not_rotated.csv"};
  for (int k = 0; k < 2; k++) {
    snprintf(p, sizeof p, "%s/gaitmap-foot-imu-mocap-5047/%s", GD_SHARED_DATA_DIR, gm[k]);
    compare(p, &m, NULL, 1, 1);
  }
  snprintf(mp, sizeof mp, "%s/examples/maps/marpino.json", GD_SOURCE_DIR);
  GD_CHECK_MSG(gd_gait_map_read(mp, &m, err, sizeof err) == GD_OK, "%s", err);
  char dir[4096];
  snprintf(dir, sizeof dir, "%s/marpino-walking-young", GD_SHARED_DATA_DIR);
  DIR* d = opendir(dir);
  int nfiles = 0, taken0 = streams_taken;
  for (struct dirent* e; d && (e = readdir(d)) != NULL;) {
    size_t len = strlen(e->d_name);
    if (len < 5 || strcmp(e->d_name + len - 4, ".csv")) continue;
    snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
    compare(p, &m, NULL, 1, 1);
    nfiles++;
  }
  if (d) closedir(d);
  GD_CHECK_MSG(nfiles >= 19, "%d Marpino files", nfiles);
  /* without the thighs (shank and foot with accelerometers): the foot's stride length
   * (gd_zupt_gait) needs the rates, so the file is left to the reader and the recording keeps them */
  gdSensorMap nt = m;
  nt.nsensors = 0;
  for (size_t k = 0; k < m.nsensors; k++)
    if (!strstr(m.sensor[k].sensor, "thigh")) nt.sensor[nt.nsensors++] = m.sensor[k];
  snprintf(p, sizeof p, "%s/20180518_4.csv", dir);
  gdGaitResult rn;
  gdGaitRecording an;
  int done = 1;
  GD_CHECK_EQ_INT(gdi_gait_read_analyze_mode(&rn, &an, p, &nt, NULL, NULL, GDI_GAIT_ANALYZE_STREAM, &done, err,
                                             sizeof err), GD_ERR_UNSUPPORTED);
  GD_CHECK_MSG(!done && strstr(err, "no thigh"), "%s", err);
  GD_CHECK_EQ_INT(gd_gait_read_analyze_csv(&rn, &an, p, &nt, NULL, NULL, &done, err, sizeof err), GD_OK);
  GD_CHECK(done && nt.nsensors == 4 && an.acc[0][GD_FOOT] && an.acc[1][GD_FOOT] && an.in.gyro[1][GD_FOOT]);
  gd_gait_free(&rn);
  gd_gait_recording_free(&an);
  /* thighs, shanks and feet with accelerometers, a foot 50 Hz in 100 Hz rows (repeats filled): all streamed */
  GD_CHECK_MSG(streams_taken - taken0 == nfiles, "the file source took %d of %d Marpino files", streams_taken - taken0,
               nfiles);
  printf("real files: 2 gaitmap, %d Marpino, recordings and analyses identical\n", nfiles);
}

/* every allocation of the file-source analysis made to fail in turn: out of
 * memory or the reader's answer, nothing left allocated */
static void test_stream_nomem(void) {
  walk_still_s = 8.0;
  const char* p = write_walk("fast_still_nomem.csv", WALK_HEADER, 3000, "\n", 1, row_gaps, NULL);
  walk_still_s = 0.0;
  gdGaitResult r;
  gdGaitRecording rec;
  char err[512];
  int an = 0, ok_seen = 0;
  for (long k = 1; k < 2000 && !ok_seen; k++) {
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(k);
    gdStatus st = gdi_gait_read_analyze_mode(&r, &rec, p, NULL, NULL, NULL, GDI_GAIT_ANALYZE_STREAM, &an, err, sizeof err);
    ok_seen = st == GD_OK && gdi_alloc_count() < k;
    if (getenv("GD_DEBUG_NOMEM")) printf("k %ld st %d count %ld\n", k, st, gdi_alloc_count());
    gdi_alloc_fail_at(0);
    GD_CHECK_MSG(st == GD_OK || st == GD_ERR_NOMEM, "allocation %ld failing: %s", k, gd_status_str(st));
    gd_gait_free(&r);
    gd_gait_recording_free(&rec);
    GD_CHECK_MSG(gdi_alloc_outstanding() == 0, "allocation %ld failing: %ld left allocated", k,
                 gdi_alloc_outstanding());
  }
  GD_CHECK_MSG(ok_seen, "the file source never got through");
}

int main(void) {
  test_generated();
  test_errors();
  test_numbers();
  test_real();
  test_stream_nomem();
  printf("file-source analysis: %d files taken (results identical), %d left to the reader\n", streams_taken,
         streams_left);
  return gd_test_result();
}
