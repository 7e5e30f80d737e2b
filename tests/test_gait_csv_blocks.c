/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The block reading of gdi_fcsv_stream (src/gyro/gait_csv_blocks.c) against
 * the one-pass reader's sequential reading of the same file (gdi_fcsv_read):
 * the same rows, every value bit for bit, the same "a NaN was read" flag,
 * for blocks of 1 byte to the automatic size (lines cut anywhere: in a
 * number, at a CR of a CRLF, in a comment; blocks where no row starts; a
 * last line without its newline), 1 to 4 threads, and sink chunks of 1 to
 * 4096 rows (never more rows than asked, in the file's order); the
 * columns passed over (GDI_FCSV_SKIP) in the middle and at the end of a row.
 * A row the reader does not take and a line longer than a block stop it
 * with GD_ERR_UNSUPPORTED, as the sequential reading; a sink's error stops
 * it with that error and no further call; the progress never goes back;
 * every allocation failing in turn gives out of memory and leaves nothing
 * allocated. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "gyro/gait_csv_fast.h"
#include "test.h"

#define NCOL 6

static const char* tmp_path(const char* name) {
  static char p[4][512];
  static int k;
  const char* dir = getenv("TMPDIR");
  k = (k + 1) % 4;
  snprintf(p[k], sizeof p[k], "%s/gd_blocks_%s", dir && *dir ? dir : "/tmp", name);
  return p[k];
}

/* a CSV of n rows in the forms the reader takes: numbers of 1 to 12
 * characters, signs, exponents, NaN and empty fields (nan != 0), CRLF on some
 * rows, blank and comment lines; the last newline when last_nl */
static const char* write_csv(const char* name, size_t n, int nan, int last_nl) {
  const char* p = tmp_path(name);
  FILE* f = fopen(p, "wb");
  fprintf(f, "time_s,a,b,c,d,e\n");
  unsigned s = 12345u;
  for (size_t i = 0; i < n; i++) {
    if (i % 97 == 5) fprintf(f, "# a comment line, %zu\n", i);
    if (i % 131 == 7) fprintf(f, i % 2 ? "\n" : "  \t\r\n");
    fprintf(f, "%.5f", 0.01 * (double)i);
    for (int c = 1; c < NCOL; c++) {
      s = s * 1103515245u + 12345u;
      int form = (int)(s >> 16) % 7;
      double v = ((double)((s >> 8) % 200001) - 100000.0) / 37.0;
      if (nan && i % 53 == 11 && c == 2) fprintf(f, ",");
      else if (nan && i % 71 == 3 && c == 4) fprintf(f, ",NaN");
      else if (form == 0) fprintf(f, ",%d", (int)v);
      else if (form == 1) fprintf(f, ",%.1e", v);
      else if (form == 2) fprintf(f, ",+%.3f", fabs(v));
      else fprintf(f, ",%.*f", form, v);
    }
    if (i + 1 < n || last_nl) fprintf(f, i % 5 == 2 ? "\r\n" : "\n");
  }
  fclose(f);
  return p;
}

/* the layout: time into group 0, columns 1, 2, 4 into group 1 (3 a row);
 * column 3 checked, not kept; column 5 passed over (skip_end: at the end) */
static void layout(int* dst, size_t* off, gdiFcsvGroup* g, int skip_mid, int skip_end) {
  static const int d[NCOL] = {0, 1, 1, -1, 1, -1};
  static const size_t o[NCOL] = {0, 0, 1, 0, 2, 0};
  for (int j = 0; j < NCOL; j++) dst[j] = d[j], off[j] = o[j];
  if (skip_mid) dst[3] = GDI_FCSV_SKIP;
  if (skip_end) dst[5] = GDI_FCSV_SKIP;
  g[0] = (gdiFcsvGroup){1, NULL};
  g[1] = (gdiFcsvGroup){3, NULL};
}

/* what the sink got */
typedef struct got {
  gdiFcsvGroup* g;
  double* v[2];
  size_t n, cap, chunk, calls, fail_at;
  int too_many;
} got;

static gdStatus collect(void* user, size_t m) {
  got* G = user;
  if (++G->calls == G->fail_at) return GD_ERR_IO;
  G->too_many |= m > G->chunk || m == 0;
  if (G->n + m > G->cap) {
    G->cap = 2 * (G->n + m);
    for (int k = 0; k < 2; k++) G->v[k] = realloc(G->v[k], G->cap * G->g[k].stride * sizeof(double));
  }
  for (int k = 0; k < 2; k++) memcpy(G->v[k] + G->n * G->g[k].stride, G->g[k].v, m * G->g[k].stride * sizeof(double));
  G->n += m;
  return GD_OK;
}

static int same_bits(const double* a, const double* b, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (memcmp(&a[i], &b[i], sizeof *a)) return 0;
  return 1;
}

static double last_progress;
static int progress_back;
static void progress(void* user, double f, const char* stage) {
  (void)user, (void)stage;
  progress_back |= f < last_progress || f < 0.25 || f > 0.75;
  last_progress = f;
}

/* the file read sequentially and in blocks: the same rows and values */
static void compare(const char* path, int skip_mid, int skip_end) {
  /* blocks under 13 bytes only on short files (a block a byte: a thread's turn per byte) */
  size_t first = 0;
  int dst[NCOL];
  size_t off[NCOL], nref = 0;
  gdiFcsvGroup ref[2];
  gdiFastCsv fc;
  int nonfinite = 0;
  layout(dst, off, ref, skip_mid, skip_end);
  GD_CHECK(gdi_fcsv_open(&fc, path, 1) == GD_OK);
  fc.sequential = 1;
  GD_CHECK(gdi_fcsv_read(&fc, dst, off, ref, 2, &nref, &nonfinite, NULL, NULL) == GD_OK);
  gdi_fcsv_close(&fc);
  static const size_t bytes[] = {1, 2, 3, 5, 7, 13, 64, 333, 4096, 0};
  static const size_t chunks[] = {1, 3, 4096};
  static const int threads[] = {1, 2, 4};
  int all = 1, runs = 0;
  GD_CHECK(gdi_fcsv_open(&fc, path, 1) == GD_OK);
  if (fc.size > 20000) first = 5;
  gdi_fcsv_close(&fc);
  for (size_t b = first; b < sizeof bytes / sizeof *bytes; b++)
    for (size_t c = 0; c < 3; c++)
      for (size_t t = 0; t < 3; t++) {
        if (bytes[b] && bytes[b] < 13 && chunks[c] == 4096 && threads[t] == 4) continue; /* enough of the tiny ones */
        gdiFcsvGroup g[2];
        layout(dst, off, g, skip_mid, skip_end);
        got G = {g, {NULL, NULL}, 0, 0, chunks[c], 0, 0, 0};
        size_t n = 0;
        GD_CHECK(gdi_fcsv_open(&fc, path, 1) == GD_OK);
        fc.threads = threads[t], fc.block_bytes = bytes[b];
        fc.progress_lo = 0.25, fc.progress_hi = 0.75, last_progress = 0.0, progress_back = 0;
        gdStatus st = gdi_fcsv_stream(&fc, dst, off, g, 2, chunks[c], collect, &G, &n, progress, NULL);
        int ok = st == GD_OK && n == nref && G.n == nref && !G.too_many && fc.nonfinite == nonfinite &&
                 !progress_back && same_bits(G.v[0], ref[0].v, nref) && same_bits(G.v[1], ref[1].v, 3 * nref);
        GD_CHECK_MSG(ok, "%s, blocks of %zu bytes, chunks of %zu rows, %d threads: status %d, %zu rows of %zu",
                     path, bytes[b], chunks[c], threads[t], st, G.n, nref);
        all &= ok, runs++;
        gdi_fcsv_close(&fc);
        free(G.v[0]), free(G.v[1]);
      }
  printf("%s (%zu rows%s%s): block reading equal to the sequential one in %s %d settings\n", path, nref,
         skip_mid ? ", a column skipped" : "", skip_end ? ", the last column skipped" : "", all ? "all" : "NOT all",
         runs);
  gdi_free(ref[0].v), gdi_free(ref[1].v);
}

/* one reading in blocks of bytes with threads: its status and reason */
static gdStatus read_blocks(const char* path, size_t bytes, int threads, size_t fail_at, got* G, char* why) {
  int dst[NCOL];
  size_t off[NCOL], n = 0;
  static gdiFcsvGroup g[2];
  gdiFastCsv fc;
  layout(dst, off, g, 0, 0);
  *G = (got){g, {NULL, NULL}, 0, 0, 64, 0, fail_at, 0};
  gdStatus st = gdi_fcsv_open(&fc, path, 1);
  if (st != GD_OK) {
    gdi_fcsv_close(&fc);
    return st;
  }
  fc.threads = threads, fc.block_bytes = bytes;
  st = gdi_fcsv_stream(&fc, dst, off, g, 2, 64, collect, G, &n, NULL, NULL);
  snprintf(why, 160, "%s", fc.why);
  gdi_fcsv_close(&fc);
  free(G->v[0]), free(G->v[1]);
  return st;
}

static void test_stops(void) {
  /* a text field in row 700 */
  const char* p = tmp_path("bad.csv");
  FILE* f = fopen(p, "wb");
  fprintf(f, "time_s,a,b,c,d,e\n");
  for (int i = 0; i < 1000; i++) fprintf(f, i == 700 ? "%d,1,2,x,4,5\n" : "%d,1,2,3,4,5\n", i);
  fclose(f);
  char why[160];
  got G;
  for (int t = 1; t <= 4; t *= 2)
    for (size_t b = 5; b <= 4096; b *= 9) {
      gdStatus st = read_blocks(p, b, t, 0, &G, why);
      GD_CHECK_MSG(st == GD_ERR_UNSUPPORTED && strstr(why, "a row") && G.n <= 700,
                   "text field, %zu-byte blocks, %d threads: status %d (%s), %zu rows handed on", b, t, st, why, G.n);
    }
  /* the sink's error: the reading stops with it, no call after it */
  p = write_csv("sinkfail.csv", 5000, 0, 1);
  for (int t = 1; t <= 4; t *= 2) {
    gdStatus st = read_blocks(p, 0, t, 3, &G, why);
    GD_CHECK_MSG(st == GD_ERR_IO && G.calls == 3 && G.n > 0 && G.n <= 128, "sink failing at call 3, %d threads: %d, %zu calls",
                 t, st, G.calls);
  }
  /* a line longer than a block's buffer (the block and GDI_FCSV_BLOCK) */
  p = tmp_path("longline.csv");
  f = fopen(p, "wb");
  fprintf(f, "time_s,a,b,c,d,e\n0,1,2,3,4,5\n1,1,2,3,4,");
  for (size_t i = 0; i < GDI_FCSV_BLOCK + 8192; i++) fputc('5', f);
  fprintf(f, "\n2,1,2,3,4,5\n");
  fclose(f);
  gdStatus st = read_blocks(p, 4096, 2, 0, &G, why);
  GD_CHECK_MSG(st == GD_ERR_UNSUPPORTED && strstr(why, "longer"), "a long line: status %d (%s)", st, why);
  printf("stops: a text field, a sink's error and a line longer than a block stop the block reading\n");
}

/* every allocation failing in turn: out of memory, nothing left */
static void test_nomem(void) {
  const char* p = write_csv("nomem.csv", 3000, 1, 1);
  char why[160];
  got G;
  int through = 0;
  for (long k = 1; k < 200 && !through; k++) {
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(k);
    gdStatus st = read_blocks(p, 0, 2, 0, &G, why);
    through = st == GD_OK && gdi_alloc_count() < k;
    gdi_alloc_fail_at(0);
    GD_CHECK_MSG(st == GD_OK || st == GD_ERR_NOMEM,
                 "allocation %ld failing: %d", k, st);
    GD_CHECK_MSG(gdi_alloc_outstanding() == 0, "allocation %ld failing: %ld left", k, gdi_alloc_outstanding());
  }
  GD_CHECK_MSG(through, "the block reading never got through");
}

int main(void) {
  compare(write_csv("plain.csv", 3000, 0, 1), 0, 0);
  compare(write_csv("forms.csv", 3000, 1, 0), 1, 0);
  compare(write_csv("tail.csv", 2000, 1, 1), 0, 1);
  compare(write_csv("tiny.csv", 3, 0, 0), 1, 1);
  compare(write_csv("short.csv", 150, 1, 0), 0, 0);
  compare(write_csv("short_skip.csv", 150, 1, 1), 1, 1);
  compare(write_csv("empty.csv", 0, 0, 1), 0, 0);
  test_stops();
  test_nomem();
  return gd_test_result();
}
