/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests for src/app/analyze.c: the progress the main job reports, and bad
 * toe-off and events-from choices refused before anything is written. The
 * outputs themselves are checked by the CLI tests (tests/cli/analyze/). */
#define _POSIX_C_SOURCE 200809L /* stat */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "gaitdyn/app/analyze.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/preset.h"
#include "gaitdyn/gyro/synth.h"
#include "test.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

typedef struct progressLog {
  int calls, decreasing, out_of_range;
  double last;
  char last_stage[512];
  int in_slice[2]; /* reports inside each input's reading share, naming that input */
  const char* inputs[2];
} progressLog;

static void log_progress(void* user, double f, const char* stage) {
  progressLog* p = user;
  if (p->calls && f < p->last) p->decreasing = 1;
  if (!(f >= 0.0 && f <= 1.0)) p->out_of_range = 1;
  for (int k = 0; k < 2; k++)
    if (p->inputs[k] && !strcmp(stage, p->inputs[k]) && f > 0.5 * k && f <= 0.5 * k + 0.45)
      p->in_slice[k]++;
  p->last = f;
  snprintf(p->last_stage, sizeof p->last_stage, "%s", stage);
  p->calls++;
}

/* the walker's four sagittal gyroscopes as a deg/s CSV */
static const char* walker_csv(const char* name, int strides) {
  static char paths[2][4096];
  static int k = 0;
  char* path = paths[k++ % 2];
  gdSynthSettings ss = gd_synth_default_settings;
  ss.n_strides = strides;
  gdSynthTrial tr;
  GD_CHECK(gd_synth_walk(&tr, &ss) == GD_OK);
  snprintf(path, sizeof paths[0], "%s/%s", GD_TEST_TMPDIR, name);
  FILE* f = fopen(path, "w");
  GD_CHECK(f != NULL);
  if (f) {
    fputs(
        "time_s,left_thigh_gyr_z_dps,left_shank_gyr_z_dps,right_thigh_gyr_z_dps,right_shank_gyr_z_"
        "dps\n",
        f);
    double c = 180.0 / M_PI;
    for (size_t i = 0; i < tr.n; i++)
      fprintf(f, "%.4f,%.6f,%.6f,%.6f,%.6f\n", tr.t[i], c * tr.leg[0].thigh.gyro[i],
              c * tr.leg[0].shank.gyro[i], c * tr.leg[1].thigh.gyro[i],
              c * tr.leg[1].shank.gyro[i]);
    fclose(f);
  }
  gd_synth_free(&tr);
  return path;
}

static void test_progress_gyro_inputs(void) {
  gdModel m;
  char err[1024] = "";
  GD_CHECK_EQ_INT(gd_model_preset(&m, "winter75", err, sizeof err), GD_OK);
  const char* in[2] = {walker_csv("an_walk_a.csv", 40), walker_csv("an_walk_b.csv", 40)};
  progressLog p;
  memset(&p, 0, sizeof p);
  p.inputs[0] = in[0], p.inputs[1] = in[1];
  gdAnalyzeSettings s = gd_analyze_default_settings;
  s.progress = log_progress;
  s.progress_user = &p;
  char out[4096];
  snprintf(out, sizeof out, "%s/an_progress_out", GD_TEST_TMPDIR);
  gdAnalyzeSummary sum;
  GD_CHECK_MSG(gd_analyze(&m, in, 2, out, &s, &sum, err, sizeof err) == GD_OK, "%s", err);
  GD_CHECK_EQ_INT(sum.n_gyro_inputs, 2);
  GD_CHECK(!p.decreasing && !p.out_of_range);
  GD_CHECK(p.last == 1.0 && !strcmp(p.last_stage, "done"));
  /* each input's reading is reported inside its own share of the whole */
  GD_CHECK_MSG(p.in_slice[0] > 10 && p.in_slice[1] > 10, "reading reports %d / %d", p.in_slice[0],
               p.in_slice[1]);
  /* a toe-off or events-from choice out of range: an argument error that names it, before the
   * results directory of the two inputs is made */
  for (int k = 0; k < 2; k++) {
    gdAnalyzeSettings bad = gd_analyze_default_settings;
    if (k) bad.events_from = 5;
    else bad.toe_offs = 9;
    snprintf(out, sizeof out, "%s/an_bad_choice_%d", GD_TEST_TMPDIR, k);
    remove(out); /* an empty one left by an earlier run */
    GD_CHECK_EQ_INT(gd_analyze(&m, in, 2, out, &bad, NULL, err, sizeof err), GD_ERR_ARG);
    GD_CHECK_MSG(strstr(err, k ? "events_from 5" : "toe_offs 9") != NULL, "%s", err);
    struct stat sb;
    GD_CHECK_MSG(stat(out, &sb) != 0, "%s was made", out);
  }
}

static void test_progress_synthetic(void) {
  gdModel m;
  char err[1024] = "";
  GD_CHECK_EQ_INT(gd_model_preset(&m, "winter75", err, sizeof err), GD_OK);
  progressLog p;
  memset(&p, 0, sizeof p);
  gdAnalyzeSettings s = gd_analyze_default_settings;
  s.progress = log_progress;
  s.progress_user = &p;
  s.n_strides = 4;
  char out[4096];
  snprintf(out, sizeof out, "%s/an_progress_synth", GD_TEST_TMPDIR);
  GD_CHECK_MSG(gd_analyze(&m, NULL, 0, out, &s, NULL, err, sizeof err) == GD_OK, "%s", err);
  GD_CHECK(p.calls >= 3 && !p.decreasing && !p.out_of_range);
  GD_CHECK(p.last == 1.0 && !strcmp(p.last_stage, "done"));
}

int main(void) {
  test_progress_gyro_inputs();
  test_progress_synthetic();
  return gd_test_result();
}
