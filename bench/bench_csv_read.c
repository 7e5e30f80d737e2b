/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark of reading a gyroscope CSV: 1 h at 100 Hz, 4 sensors × 3 axes
 * (time_s with 5 decimals, rates in deg/s with 4, as instruments and
 * tests/cli/lib/gyro_gen.awk write them; ~40 MB), written to a temporary file.
 * Baselines in the same run: the bytes read and split at newlines (the I/O
 * floor), and strtod over every field (the libc number floor). Then the
 * number parser of the text readers (gdi_parse_number: Clinger's fast path,
 * strtod for the rest) over the same fields, gd_csv_read (the table) and
 * gd_gait_read_csv (columns, units, gaps, range checks). Times are CPU
 * seconds of this process, best of 3. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_clock.h"
#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_read.h"
#include "gaitdyn/io/io.h"
#include "io/io_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define RATE 100.0
#define SECONDS 3600.0

/* the whole file in memory (for the parse-only passes) */
static char* slurp(const char* path, size_t* len) {
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char* b = malloc((size_t)n + 1);
  if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
    free(b);
    b = NULL;
  }
  fclose(f);
  if (b) b[n] = '\0', *len = (size_t)n;
  return b;
}

/* every field of the data rows through parse (0: strtod, 1: gdi_parse_number);
 * the sum keeps the work */
static double parse_all(char* text, int which, size_t* nfields) {
  double sum = 0.0;
  size_t nf = 0;
  char* p = strchr(text, '\n') + 1; /* past the header */
  char field[64];
  while (*p) {
    char* q = p;
    while (*q && *q != ',' && *q != '\n') q++;
    size_t k = (size_t)(q - p) < sizeof field - 1 ? (size_t)(q - p) : sizeof field - 1;
    memcpy(field, p, k);
    field[k] = '\0';
    double v = 0.0;
    if (which == 0)
      v = strtod(field, NULL);
    else
      gdi_parse_number(field, &v);
    sum += v;
    nf++;
    p = *q ? q + 1 : q;
  }
  *nfields = nf;
  return sum;
}

int main(void) {
  const char* dir = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
  char path[4096];
  snprintf(path, sizeof path, "%s/gaitdyn_bench_gyro_%ld.csv", dir, (long)time(NULL));
  FILE* f = fopen(path, "w");
  if (!f) {
    fprintf(stderr, "bench_csv_read: cannot write %s\n", path);
    return 1;
  }
  fputs("time_s", f);
  static const char* const sensor[4] = {"left_thigh", "left_shank", "right_thigh", "right_shank"};
  for (int s = 0; s < 4; s++)
    for (int a = 0; a < 3; a++) fprintf(f, ",%s_gyr_%c_dps", sensor[s], 'x' + a);
  fputc('\n', f);
  size_t n = (size_t)(SECONDS * RATE);
  for (size_t i = 0; i < n; i++) {
    double t = (double)i / RATE;
    fprintf(f, "%.5f", t);
    for (int s = 0; s < 4; s++) {
      double w = 200.0 * sin(2 * M_PI * t / 1.1 + s) + 10.0 * sin(7.0 * t + s);
      fprintf(f, ",%.4f,%.4f,%.4f", 0.3 * w, w, 0.1 * w + 2.0);
    }
    fputc('\n', f);
  }
  fclose(f);

  double best[5] = {INFINITY, INFINITY, INFINITY, INFINITY, INFINITY};
  size_t len = 0, nf = 0;
  double check[2] = {0, 0};
  for (int rep = 0; rep < 3; rep++) {
    /* 0: bytes and lines */
    double t0 = bench_process_cpu_s();
    size_t lines = 0;
    FILE* g = fopen(path, "rb");
    static char buf[1 << 16];
    size_t k;
    while (g && (k = fread(buf, 1, sizeof buf, g)) > 0)
      for (size_t i = 0; i < k; i++) lines += buf[i] == '\n';
    if (g) fclose(g);
    best[0] = fmin(best[0], bench_process_cpu_s() - t0);
    if (lines != n + 1) fprintf(stderr, "bench_csv_read: %zu lines, expected %zu\n", lines, n + 1);
    /* 1, 2: strtod and gdi_parse_number over every field */
    char* text = slurp(path, &len);
    if (!text) return 1;
    for (int w = 0; w < 2; w++) {
      t0 = bench_process_cpu_s();
      check[w] = parse_all(text, w, &nf);
      best[1 + w] = fmin(best[1 + w], bench_process_cpu_s() - t0);
    }
    free(text);
    /* 3: the table */
    t0 = bench_process_cpu_s();
    gdTable* tab = NULL;
    char err[512] = "";
    if (gd_csv_read(path, NULL, &tab, err, sizeof err) != GD_OK) {
      fprintf(stderr, "bench_csv_read: %s\n", err);
      return 1;
    }
    best[3] = fmin(best[3], bench_process_cpu_s() - t0);
    gd_table_free(tab);
    /* 4: the gyroscope reader */
    t0 = bench_process_cpu_s();
    gdGaitRecording rec;
    if (gd_gait_read_csv(&rec, path, NULL, err, sizeof err) != GD_OK) {
      fprintf(stderr, "bench_csv_read: %s\n", err);
      return 1;
    }
    best[4] = fmin(best[4], bench_process_cpu_s() - t0);
    gd_gait_recording_free(&rec);
  }
  remove(path);
  double mb = (double)len / 1e6;
  printf(
      "bench_csv_read: 1 h at 100 Hz, 4 sensors x 3 axes: %.1f MB, %zu fields (CPU s, best of 3)\n",
      mb, nf);
  printf("  %-44s %7.3f s  %7.0f MB/s\n", "bytes read, lines counted (I/O floor)", best[0],
         mb / best[0]);
  printf("  %-44s %7.3f s  %7.1f ns/field\n", "strtod over every field (libc floor)", best[1],
         1e9 * best[1] / (double)nf);
  printf("  %-44s %7.3f s  %7.1f ns/field  %.2fx strtod%s\n",
         "gdi_parse_number (fast path + strtod)", best[2], 1e9 * best[2] / (double)nf,
         best[1] / best[2], check[0] == check[1] ? "" : "  (SUMS DIFFER)");
  printf("  %-44s %7.3f s  %7.1f MB/s   %.2fx the strtod pass\n", "gd_csv_read (table)", best[3],
         mb / best[3], best[3] / best[1]);
  printf("  %-44s %7.3f s  %7.1f MB/s   24 h: ~%.0f s\n", "gd_gait_read_csv (checked recording)",
         best[4], mb / best[4], 24.0 * best[4]);
  return check[0] == check[1] ? 0 : 1;
}
