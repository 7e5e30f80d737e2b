/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_tune: cost of tuning the prosthetic knee's valve (src/trial/tune.c).
 *
 * Target: a passive closed-loop swing of gaitdyn swing (gd_swing_run,
 * winter75 leg with the default orifice damper at u = 0.3, 1 kHz), as a
 * filtered trial. Prints, best of 5 runs (thread CPU time): µs per
 * prescribed-thigh swing (gd_tune_simulate, the objective) beside a plain
 * closed-loop swing (gd_swing_run) in the same run, then per schedule
 * (single, flexion-extension, 4 and 8 points) the evaluations per tuning
 * and ms per tuning. Goal (issue 15): one tuning of one swing well under a
 * second. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <string.h>

#include "bench_clock.h"
#include "gaitdyn/core/damper.h"
#include "gaitdyn/trial/swing.h"
#include "gaitdyn/trial/trial.h"
#include "gaitdyn/trial/tune.h"
#include "gaitdyn/core/preset.h"

#define NMAX 2000

static gdSwingSample traj[NMAX];
static double t[NMAX], qt[NMAX], qs[NMAX];

int main(void) {
  gdModel m;
  char err[256] = "";
  if (gd_model_preset(&m, "winter75", err, sizeof err) != GD_OK) return 1;
  m.damper = gd_damper_default;
  m.knee_min = -0.5 * m.damper.beta;
  if (gd_model_finalize(&m, err, sizeof err) != GD_OK) return 1;
  gdSwingSettings ss = gd_swing_default_settings;
  ss.valve = 0.3;
  gdCtrlSettings cs = gd_ctrl_default_settings;
  cs.type = GD_CTRL_PASSIVE;
  gdSwingResult res;
  size_t n = 0;
  if (gd_swing_run(&m, &ss, &cs, &res, traj, NMAX, &n, err, sizeof err) != GD_OK) {
    fprintf(stderr, "%s\n", err);
    return 1;
  }
  for (size_t i = 0; i < n; i++)
    t[i] = traj[i].time, qt[i] = traj[i].thigh, qs[i] = traj[i].knee - traj[i].thigh;
  gdTrialSettings ts = gd_trial_default_settings;
  ts.cutoff_hz = 0;
  gdTrial tr;
  gdTuneSwing sw;
  if (gd_trial_inverse(&tr, &m, &ts, n, t, qt, qs, NULL, err, sizeof err) != GD_OK ||
      gd_tune_swing_prepare(&sw, &tr, &m, t[0], t[n - 1], NULL, err, sizeof err) != GD_OK) {
    fprintf(stderr, "%s\n", err);
    return 1;
  }
  printf("target: passive swing, %.3f s at 1 kHz (%zu steps)\n", sw.t_hs - sw.t_to, sw.nsteps);

  /* one evaluation of the objective beside a closed-loop swing */
  const int reps = 200;
  double secs, sink = 0;
  const double u = 0.3;
  gdTuneFigures fig;
  BENCH_BEST_OF(5, secs, for (int i = 0; i < reps; i++) {
    gd_tune_simulate(&m, &sw, NULL, &u, &fig, NULL, NULL, 0);
    sink += fig.rms;
  });
  const double us_pres = secs / reps * 1e6;
  BENCH_BEST_OF(5, secs, for (int i = 0; i < reps; i++) {
    gd_swing_run(&m, &ss, &cs, &res, NULL, 0, NULL, NULL, 0);
    sink += res.knee_max;
  });
  const double us_closed = secs / reps * 1e6;
  printf("prescribed-thigh swing (objective): %.1f us; closed-loop swing (gd_swing_run): %.1f us; "
         "ratio %.2f\n", us_pres, us_closed, us_pres / us_closed);

  /* tunings */
  static const struct { int schedule, npoints; const char* name; } sch[] = {
      {GD_TUNE_SINGLE, 0, "single"}, {GD_TUNE_FLEX_EXT, 0, "flexion-extension"},
      {GD_TUNE_POINTS, 4, "4 points"}, {GD_TUNE_POINTS, 8, "8 points"}};
  for (size_t k = 0; k < sizeof sch / sizeof sch[0]; k++) {
    gdTuneSettings s = gd_tune_default_settings;
    s.schedule = sch[k].schedule;
    if (sch[k].npoints) s.npoints = sch[k].npoints;
    gdTuneResult r;
    BENCH_BEST_OF(5, secs, gd_tune(&m, &sw, 1, &s, &r, NULL, 0));
    printf("tuning %-17s: %5ld evaluations, %7.2f ms (%.1f us per evaluation), RMS %.4f deg, "
           "opening[0] %.4f\n", sch[k].name, r.evals, secs * 1e3, secs / (double)r.evals * 1e6,
           r.fig.rms * 57.29577951308232, r.opening[0]);
  }
  if (sink == 12345.6789) printf("%g\n", sink); /* keep the loops */
  gd_tune_swing_free(&sw);
  gd_trial_free(&tr);
  return 0;
}
