/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Allocation failure: every offline entry point is run with its 1st, 2nd,
 * 3rd, ... allocation made to fail, until it succeeds. Each failing run must
 * return an error (never crash) and leave no allocation behind; the final
 * successful run must free everything when its result is freed. */
#include <math.h>
#include <stdio.h>
#include <sys/stat.h>

#include "gaitdyn/app/analyze.h"
#include "gaitdyn/io/c3d.h"
#include "gaitdyn/trial/capacity.h"
#include "gaitdyn/gyro/filter_zerolag.h"
#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_read.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/preset.h"
#include "gaitdyn/io/model_json.h"
#include "gaitdyn/app/report.h"
#include "gaitdyn/gyro/synth.h"
#include "gaitdyn/trial/trial.h"
#include "core/internal.h"
#include "test.h"

/* one entry point: run() does the call (and frees its result on success) */
typedef gdStatus (*runFn)(void* ctx);

/* run fn with each allocation failing in turn; report the count */
static void fail_each(const char* name, runFn fn, void* ctx) {
  long k, base = gdi_alloc_outstanding(), leaks = 0, oks = 0, runs = 0;
  /* every one of the first 50 allocation points, then ever sparser (the
   * step grows with k: about 50 points per factor e), so long pipelines stay
   * affordable under the sanitizers while early and late paths are covered */
  for (k = 1; k < 2000000; k += k < 50 ? 1 : k / 50) {
    runs++;
    gdi_alloc_fail_at(k);
    gdStatus s = fn(ctx);
    long reached = gdi_alloc_count();
    gdi_alloc_fail_at(0);
    if (gdi_alloc_outstanding() != base) {
      if (leaks++ < 3) fprintf(stderr, "%s: allocation %ld failing leaves %ld allocations behind (status %s)\n", name, k,
                               gdi_alloc_outstanding() - base, gd_status_str(s));
    }
    if (reached < k) {
      /* the call made fewer than k allocations: it ran to completion */
      GD_CHECK_MSG(s == GD_OK, "%s: fails (%s) with no allocation failure", name, gd_status_str(s));
      break;
    }
    if (s == GD_OK) oks++;
  }
  printf("%s: %ld allocation points up to %ld failed in turn, %ld leaking, %ld absorbed without error\n", name, runs - 1, k,
         leaks, oks);
  GD_CHECK_MSG(leaks == 0, "%s leaks on allocation failure", name);
}

/* ------------------------------------------------------------- the calls */

static char dir[2048];

static gdStatus run_csv(void* ctx) {
  gdTable* t = NULL;
  gdStatus s = gd_csv_read((const char*)ctx, NULL, &t, NULL, 0);
  gd_table_free(t);
  return s;
}

static gdStatus run_opensim(void* ctx) {
  gdTable* t = NULL;
  gdStatus s = gd_opensim_read((const char*)ctx, &t, NULL, 0);
  gd_table_free(t);
  return s;
}

static gdStatus run_trc(void* ctx) {
  gdTable* t = NULL;
  gdStatus s = gd_trc_read((const char*)ctx, &t, NULL, 0);
  gd_table_free(t);
  return s;
}

static gdStatus run_c3d(void* ctx) {
  gdC3d* c = NULL;
  gdStatus s = gd_c3d_open(&c, (const char*)ctx, NULL, 0);
  gdTable* t = NULL;
  if (s == GD_OK) s = gd_c3d_points_table(c, 1, &t, NULL, 0);
  gd_table_free(t);
  gd_c3d_close(c);
  return s;
}

static gdStatus run_model_json(void* ctx) {
  gdModel m;
  return gd_model_load_json(&m, (const char*)ctx, NULL, 0);
}

static gdStatus run_zerolag(void* ctx) {
  (void)ctx;
  double x[200], y[200];
  for (int i = 0; i < 200; i++) x[i] = sin(0.05 * i);
  return gd_filter_zerolag(y, x, 200, GD_LOWPASS, 2, 6.0, 100.0);
}

static gdStatus run_synth(void* ctx) {
  (void)ctx;
  gdSynthSettings s = gd_synth_default_settings;
  s.n_strides = 3;
  gdSynthTrial tr;
  gdStatus st = gd_synth_walk(&tr, &s);
  gd_synth_free(&tr);
  return st;
}

static gdStatus run_trial(void* ctx) {
  const gdModel* m = ctx;
  enum { N = 300 };
  double t[N], qt[N], qs[N];
  for (int i = 0; i < N; i++) {
    t[i] = 0.01 * i;
    qt[i] = 0.4 * sin(6.0 * t[i]);
    qs[i] = 0.3 + 0.4 * sin(6.0 * t[i] + 1.0);
  }
  gdTrial tr;
  gdStatus s = gd_trial_inverse(&tr, m, NULL, N, t, qt, qs, NULL, NULL, 0);
  gd_trial_free(&tr);
  return s;
}

static gdStatus run_analyze(void* ctx) {
  const gdModel* m = ctx;
  gdAnalyzeSettings s = gd_analyze_default_settings;
  s.n_speeds = 1;
  s.speeds[0] = 1.2;
  s.n_strides = 3;
  return gd_analyze(m, NULL, 0, dir, &s, NULL, NULL, 0);
}

/* a gyroscope CSV of the synthetic walker: both legs, thigh and shank sagittal rates */
static char gyro_csv[4096];

static void make_gyro_csv(void) {
  gdSynthSettings s = gd_synth_default_settings;
  s.n_strides = 6;
  gdSynthTrial tr;
  snprintf(gyro_csv, sizeof gyro_csv, "%s/af_gyro.csv", GD_TEST_TMPDIR);
  FILE* f = fopen(gyro_csv, "w");
  if (gd_synth_walk(&tr, &s) == GD_OK && f) {
    fputs("time_s,left_thigh_gyr_z_rad_s,left_shank_gyr_z_rad_s,right_thigh_gyr_z_rad_s,right_shank_gyr_z_rad_s\n", f);
    for (size_t i = 0; i < tr.n; i++)
      fprintf(f, "%.4f,%.6f,%.6f,%.6f,%.6f\n", tr.t[i], tr.leg[0].thigh.gyro[i], tr.leg[0].shank.gyro[i],
              tr.leg[1].thigh.gyro[i], tr.leg[1].shank.gyro[i]);
  }
  if (f) fclose(f);
  gd_synth_free(&tr);
}

static gdStatus run_gait_read(void* ctx) {
  (void)ctx;
  gdGaitRecording r;
  gdStatus s = gd_gait_read_csv(&r, gyro_csv, NULL, NULL, 0);
  gd_gait_recording_free(&r);
  return s;
}

static gdStatus run_analyze_gyro(void* ctx) {
  const gdModel* m = ctx;
  const char* in[1] = {gyro_csv};
  char out[4096];
  snprintf(out, sizeof out, "%s/alloc_failure_gyro", GD_TEST_TMPDIR);
  return gd_analyze(m, in, 1, out, NULL, NULL, NULL, 0);
}

static char rdir[2048];

static gdStatus run_report(void* ctx) {
  (void)ctx;
  char html[4096];
  snprintf(html, sizeof html, "%s/report.html", rdir);
  return gd_report_html(rdir, html, NULL, NULL, NULL, 0);
}

/* write text to a file in the test directory, return its path */
static const char* put(const char* name, const char* text) {
  static char p[8][4096];
  static int k = 0;
  char* path = p[k++ % 8];
  snprintf(path, 4096, "%s/%s", GD_TEST_TMPDIR, name);
  FILE* f = fopen(path, "w");
  if (f) {
    fputs(text, f);
    fclose(f);
  }
  return path;
}

int main(void) {
  gdModel m;
  GD_CHECK(gd_model_preset(&m, "winter75", NULL, 0) == GD_OK);
  snprintf(dir, sizeof dir, "%s/alloc_failure_results", GD_TEST_TMPDIR);

  fail_each("gd_csv_read", run_csv,
            (void*)put("af.csv", "# model: x\ntime_s,knee_flexion_deg,hip_flexion_deg\n0,1,2\n0.01,1.5,2.5\n0.02,2,3\n"));
  fail_each("gd_opensim_read", run_opensim,
            (void*)put("af.mot", "Coordinates\nversion=1\nnRows=3\nnColumns=3\ninDegrees=yes\nendheader\n"
                                 "time\thip_flexion_r\tknee_angle_r\n0\t1\t-2\n0.01\t2\t-3\n0.02\t3\t-4\n"));
  fail_each("gd_model_load_json", run_model_json,
            (void*)put("af.json", "{\"name\": \"t\", \"gravity_m_s2\": 9.81,"
                                  " \"thigh\": {\"mass_kg\": 8, \"length_m\": 0.42, \"com_from_proximal_m\": 0.18, \"inertia_about_com_kgm2\": 0.14},"
                                  " \"shank\": {\"mass_kg\": 4, \"length_m\": 0.43, \"com_from_proximal_m\": 0.2, \"inertia_about_com_kgm2\": 0.06}}"));
  fail_each("gd_filter_zerolag", run_zerolag, NULL);
  fail_each("gd_synth_walk", run_synth, NULL);
  fail_each("gd_trial_inverse", run_trial, &m);
  fail_each("gd_analyze (synthetic, 1 speed, 3 strides)", run_analyze, &m);
  make_gyro_csv();
  fail_each("gd_gait_read_csv", run_gait_read, NULL);
  fail_each("gd_analyze (gyroscope CSV)", run_analyze_gyro, &m);
  /* a small results directory keeps the report's thousand figure
   * allocations in reach */
  snprintf(rdir, sizeof rdir, "%s/alloc_failure_report", GD_TEST_TMPDIR);
  mkdir(rdir, 0777);
  put("alloc_failure_report/cycle.csv", "gait_cycle_pct,left_knee_flexion_mean_deg,left_knee_flexion_sd_deg\n0,5,1\n50,30,2\n100,5,1\n");
  put("alloc_failure_report/events.csv", "time_s,side,event\n0.1,left,HS\n0.7,left,TO\n1.1,left,HS\n");
  put("alloc_failure_report/strides.csv", "side,hs_s,to_s,next_hs_s\nleft,0.1,0.7,1.1\n");
  put("alloc_failure_report/summary.json", "{\"input\": \"test\", \"legs\": {\"left\": {\"knee\": {\"peak_torque_Nm\": 30}}}}");
  fail_each("gd_report_html", run_report, NULL);
  if (gd_test_data()) {
    fail_each("gd_trc_read", run_trc, (void*)gd_test_path("opensim-gait2354-subject01/subject01_walk1.trc"));
    fail_each("gd_c3d_open + points table", run_c3d, (void*)gd_test_path("c3d-org-samples/sample_01/Eb015pi.c3d"));
  } else {
    printf("shared data absent: TRC and C3D parts skipped\n");
  }
  return gd_test_result();
}
