/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Figures: PNG/SVG/PDF files are written, non-trivial, with a white
 * background; bad descriptions are rejected without leaving files. */
#include <math.h>

#include "gaitdyn/app/plot.h"
#include "test.h"

/* size of a file in bytes, -1 when absent */
static long file_size(const char* path) {
  FILE* f = fopen(path, "rb");
  if (!f) return -1;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fclose(f);
  return n;
}

int main(void) {
  enum { N = 101 };
  double x[N], y[N], sd[N], y2[N];
  for (int i = 0; i < N; i++) {
    x[i] = i;
    y[i] = 40 * sin(2 * 3.14159265 * i / 100.0);
    sd[i] = 5 + 2 * cos(i / 10.0);
    y2[i] = i == 50 ? NAN : 20 * cos(2 * 3.14159265 * i / 100.0);
  }
  gdPlotSeries s[2] = {
    {x, y, sd, N, "knee torque, mean ± SD", GD_LINE_SOLID, -1},
    {x, y2, NULL, N, "hip torque", GD_LINE_DASHED, -1},
  };
  double ev[1] = {60.0};
  gdPlot p = {"Joint torques", "gait cycle (%)", "torque (N·m)", s, 2, NAN, NAN, NAN, NAN, ev, 1, "toe-off", 0, 0};
  char path[4096], err[256];
  const char* ext[3] = {"png", "svg", "pdf"};
  for (int k = 0; k < 3; k++) {
    snprintf(path, sizeof path, "%s/test_plot.%s", GD_TEST_TMPDIR, ext[k]);
    remove(path);
    GD_CHECK_MSG(gd_plot_write(&p, path, err, sizeof err) == GD_OK, "%s", err);
    GD_CHECK_MSG(file_size(path) > 2000, "%s: %ld bytes", path, file_size(path));
  }

  /* PNG signature and a white top-left pixel region are hard to read without
   * a decoder; check the SVG instead: white page, our labels present */
  snprintf(path, sizeof path, "%s/test_plot.svg", GD_TEST_TMPDIR);
  FILE* f = fopen(path, "rb");
  static char buf[1 << 20];
  size_t n = f ? fread(buf, 1, sizeof buf - 1, f) : 0;
  if (f) fclose(f);
  buf[n] = 0;
  GD_CHECK(strstr(buf, "<svg") != NULL);
  GD_CHECK(strstr(buf, "rgb(100%,100%,100%)") != NULL || strstr(buf, "#ffffff") != NULL ||
           strstr(buf, "rgb(255,255,255)") != NULL);

  /* points: each drawn as the legend's glyph (text, one <use> of a glyph per point in the SVG) up to
   * 20 000 in a run, as dots beyond (a day's strides: drawing 130 000 glyphs took seconds) */
  enum { NP = 30000 };
  static double px[NP], py[NP];
  for (int i = 0; i < NP; i++) px[i] = i, py[i] = sin(i / 500.0);
  for (int k = 0; k < 2; k++) {
    size_t np = k ? NP : 300;
    gdPlotSeries ps = {px, py, NULL, np, "strides", GD_LINE_POINTS, 0};
    gdPlot pp = {"Points", "stride", "value", &ps, 1, NAN, NAN, NAN, NAN, NULL, 0, NULL, 0, 0};
    snprintf(path, sizeof path, "%s/test_plot_points.svg", GD_TEST_TMPDIR);
    GD_CHECK_MSG(gd_plot_write(&pp, path, err, sizeof err) == GD_OK, "%s", err);
    f = fopen(path, "rb");
    static char big[1 << 24];
    size_t nb = f ? fread(big, 1, sizeof big - 1, f) : 0;
    if (f) fclose(f);
    big[nb] = 0;
    size_t uses = 0;
    for (const char* q = big; (q = strstr(q, "<use")) != NULL; q++) uses++;
    GD_CHECK_MSG(k ? uses < 1000 : uses >= np, "%zu points: %zu glyphs drawn", np, uses);
  }

  /* bad descriptions: unknown extension, no finite data; nothing written */
  snprintf(path, sizeof path, "%s/test_plot.bmp", GD_TEST_TMPDIR);
  GD_CHECK(gd_plot_write(&p, path, err, sizeof err) == GD_ERR_ARG);
  GD_CHECK(file_size(path) < 0);
  double nan[3] = {NAN, NAN, NAN};
  gdPlotSeries bad = {nan, nan, NULL, 3, NULL, GD_LINE_SOLID, 0};
  gdPlot q = {NULL, "x", "y", &bad, 1, NAN, NAN, NAN, NAN, NULL, 0, NULL, 0, 0};
  snprintf(path, sizeof path, "%s/test_plot_bad.png", GD_TEST_TMPDIR);
  GD_CHECK(gd_plot_write(&q, path, err, sizeof err) == GD_ERR_ARG);
  GD_CHECK(file_size(path) < 0);
  snprintf(path, sizeof path, "/nonexistent-dir/x.png");
  GD_CHECK(gd_plot_write(&p, path, err, sizeof err) == GD_ERR_IO);
  return gd_test_result();
}
