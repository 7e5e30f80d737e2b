/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Actuator demand evidence (src/trial/actuator.c): the knee (and hip) of the
 * "paper" preset and of a Winter 2009 anthropometric model (75 kg, 1.75 m)
 * walking at 0.8, 1.2 and 1.6 m/s (the synthetic walker, swing window, the
 * angles processed like recorded ones: 6 Hz zero-lag, hip acceleration),
 * with and without the default hydraulic damper, checked against a motor;
 * a recorded trial (GTK subject 7 knee moments × 67.2 kg, force-plate
 * strides). The energy of every window is checked against ∫τ dθ summed from
 * the angle increments (an independent path from ∫τ ω dt). The figures
 * printed here are the ones reported in docs/strength.md. */
#include <math.h>

#include "gaitdyn/trial/actuator.h"
#include "gaitdyn/core/anthro.h"
#include "gaitdyn/core/damper.h"
#include "gaitdyn/gyro/events.h"
#include "gaitdyn/core/filter.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/preset.h"
#include "gaitdyn/gyro/synth.h"
#include "gaitdyn/trial/trial.h"
#include "test.h"

static const double speeds[3] = {0.8, 1.2, 1.6};

/* ∫τ dθ over [t0, t1] from the angle increments (trapezoid in θ) */
static double work_by_angle(const double* t, const double* th, const double* tau, size_t n, double t0, double t1) {
  double w = 0;
  for (size_t i = 0; i + 1 < n; i++)
    if (t[i] >= t0 && t[i + 1] <= t1) w += 0.5 * (tau[i] + tau[i + 1]) * (th[i + 1] - th[i]);
  return w;
}

typedef struct leg {
  size_t n;
  double *t, *knee, *kvel, *knet, *kdamp, *hip, *hvel, *htau;
  double hs[64], to[64];
  size_t nhs, nto;
} leg;

static void leg_free(leg* L) {
  free(L->t);
  free(L->knee);
  free(L->kvel);
  free(L->knet);
  free(L->kdamp);
  free(L->hip);
  free(L->hvel);
  free(L->htau);
  memset(L, 0, sizeof *L);
}

/* the right leg of the walker at speed v through the trial pipeline */
static int walk(leg* L, const gdModel* m, double v) {
  memset(L, 0, sizeof *L);
  gdSynthSettings ss = gd_synth_default_settings;
  ss.speed = v;
  ss.thigh_length = m->thigh.length;
  ss.shank_length = m->shank.length;
  ss.n_strides = 8;
  ss.rate_hz = 200.0;
  gdSynthTrial tr;
  memset(&tr, 0, sizeof tr);
  if (gd_synth_walk(&tr, &ss) != GD_OK) return 0;
  size_t n = tr.n;
  double* ax = malloc(n * sizeof(double));
  double* ay = malloc(n * sizeof(double));
  gd_filter_derivative(ax, tr.t, tr.hip_vx, n);
  gd_filter_derivative(ay, tr.t, tr.hip_vy, n);
  const gdSynthLeg* sl = &tr.leg[GD_RIGHT];
  gdTrial T;
  memset(&T, 0, sizeof T);
  gdTrialInputs ti = {ax, ay, NULL};
  char err[256];
  int ok = gd_trial_inverse(&T, m, NULL, n, tr.t, sl->thigh.angle, sl->shank.angle, &ti, err, sizeof err) == GD_OK;
  if (ok) {
    L->n = n;
    double** arr[8] = {&L->t, &L->knee, &L->kvel, &L->knet, &L->kdamp, &L->hip, &L->hvel, &L->htau};
    for (int k = 0; k < 8; k++) *arr[k] = malloc(n * sizeof(double));
    for (size_t i = 0; i < n; i++) {
      L->t[i] = tr.t[i];
      L->knee[i] = T.knee[i];
      L->kvel[i] = T.qdt[i] + T.qds[i];
      L->knet[i] = T.tau_knee[i] + T.tau_damper[i];
      L->kdamp[i] = T.tau_damper[i];
      L->hip[i] = T.qt[i];
      L->hvel[i] = T.qdt[i];
      L->htau[i] = T.tau_hip[i];
    }
    for (size_t k = 0; k < sl->n_events; k++) {
      if (sl->events[k].type == GD_EVENT_HS && L->nhs < 64) L->hs[L->nhs++] = sl->events[k].time;
      if (sl->events[k].type == GD_EVENT_TO && L->nto < 64) L->to[L->nto++] = sl->events[k].time;
    }
  }
  gd_trial_free(&T);
  free(ax);
  free(ay);
  gd_synth_free(&tr);
  return ok;
}

static gdActuatorInput input_of(const leg* L, int knee, int with_damper, double v) {
  gdActuatorInput in;
  memset(&in, 0, sizeof in);
  snprintf(in.label, sizeof in.label, "synthetic %.1f m/s", v);
  in.speed = v;
  in.n = L->n;
  in.time = L->t;
  in.velocity = knee ? L->kvel : L->hvel;
  in.torque = knee ? L->knet : L->htau;
  in.damper_torque = knee && with_damper ? L->kdamp : NULL;
  in.heel_strike = L->hs;
  in.n_heel_strike = L->nhs;
  in.toe_off = L->to;
  in.n_toe_off = L->nto;
  in.window = GD_WINDOW_SWING;
  return in;
}

static void test_speeds(void) {
  /* the two models: the paper preset and Winter 2009 for 75 kg, 1.75 m */
  gdModel models[3];
  char err[512] = "";
  GD_CHECK(gd_model_preset(&models[0], "paper", err, sizeof err) == GD_OK);
  GD_CHECK(gd_anthro_model(&models[1], &gd_anthro_default_input, err, sizeof err) == GD_OK);
  /* the paper preset with the default hydraulic damper, valve open */
  models[2] = models[0];
  models[2].damper = gd_damper_default;
  GD_CHECK(gd_model_finalize(&models[2], err, sizeof err) == GD_OK);
  static const char* const names[3] = {"paper", "winter 75 kg 1.75 m", "paper + default damper"};
  /* illustrative motor: 1.2 N·m peak, 0.3 N·m continuous, 6000 rpm, 1:70, 80 % */
  gdMotor motor = {"illustrative 1:70", 0.30, 1.20, 0.0, 6000.0 * 2 * 3.14159265358979323846 / 60, 70.0, 0.80};
  double peak[3][3], rms[3][3], wneg[3][3];
  for (int mi = 0; mi < 3; mi++) {
    double env_prev = INFINITY, spd_prev = INFINITY;
    for (int k = 0; k < 3; k++) {
      leg L;
      GD_CHECK(walk(&L, &models[mi], speeds[k]));
      if (!L.n) continue;
      for (int knee = 1; knee >= 0; knee--) {
        if (!knee && mi == 2) continue;
        gdActuatorInput in = input_of(&L, knee, mi == 2, speeds[k]);
        gdActuatorResult* r = NULL;
        GD_CHECK(gd_actuator_run(&in, knee ? &motor : NULL, &r, err, sizeof err) == GD_OK);
        if (!r) continue;
        GD_CHECK(r->n_windows >= 6);
        /* energy of each window = integral of power = ∫τa dθ from the angle increments */
        double maxrel = 0;
        for (size_t w = 0; w < r->n_windows; w++) {
          const double* th = knee ? L.knee : L.hip;
          double* ta = malloc(L.n * sizeof(double));
          for (size_t i = 0; i < L.n; i++) ta[i] = in.torque[i] - (in.damper_torque ? in.damper_torque[i] : 0.0);
          double wa = work_by_angle(L.t, th, ta, L.n, r->win[w].t0, r->win[w].t1);
          free(ta);
          /* the samples cut by the window edges differ between the two sums */
          double scale = fmax(r->win[w].work_pos - r->win[w].work_neg, 1e-9);
          maxrel = fmax(maxrel, fabs(wa - r->win[w].work) / scale);
          GD_CHECK_NEAR(r->win[w].work, r->win[w].work_pos + r->win[w].work_neg, 1e-9);
        }
        /* the orifice damper's ω² torque has sharper features: looser bound there */
        GD_CHECK_MSG(maxrel < (mi == 2 ? 0.05 : 0.02), "%s %.1f m/s: energy vs ∫τ dθ differ by %.3f of the gross work",
                     names[mi], speeds[k], maxrel);
        printf("%-24s %.1f m/s %s swing: peak %.2f ± %.2f N·m, RMS %.2f N·m, power +%.1f/%.1f W, "
               "work +%.2f/%.2f J (net %.2f J), peak speed %.2f rad/s",
               names[mi], speeds[k], knee ? "knee" : "hip ", r->peak_torque.mean, r->peak_torque.sd, r->rms_torque.mean,
               r->peak_power_pos.mean, r->peak_power_neg.mean, r->work_pos.mean, r->work_neg.mean, r->work.mean,
               r->peak_speed.mean);
        if (r->has_damper) printf(", damper share %.2f", r->damper_share.mean);
        if (r->has_check)
          printf(", motor %s (torque %+.0f %%, speed %+.0f %%, RMS %+.0f %%, envelope %+.0f %%)",
                 r->check.pass ? "PASS" : "FAIL", 100 * r->check.torque_margin, 100 * r->check.speed_margin,
                 100 * r->check.rms_margin, 100 * r->check.envelope_margin);
        printf("  [energy vs angle path %.2g]\n", maxrel);
        if (knee) {
          peak[mi][k] = r->peak_torque.mean;
          rms[mi][k] = r->rms_torque.mean;
          wneg[mi][k] = r->work_neg.mean;
          if (mi < 2) {
            /* swing knee without a damper: a net absorber (terminal-swing deceleration) */
            GD_CHECK(r->work.mean < 0);
          } else {
            /* a passive damper never adds energy; it takes (at slow speed more than all of)
             * the negative work, so the actuator's own negative work shrinks */
            GD_CHECK(r->damper_share.mean > 0.5);
            for (size_t w = 0; w < r->n_windows; w++) GD_CHECK(r->win[w].damper_work <= 0.0);
          }
          /* the margins fall with speed; the illustrative motor passes at 0.8 m/s, fails at 1.6 */
          if (k == 0) GD_CHECK(r->check.pass);
          if (k == 2) GD_CHECK(!r->check.pass && r->check.speed_margin < 0);
          if (k > 0) GD_CHECK(r->check.envelope_margin < env_prev && r->check.speed_margin < spd_prev);
          env_prev = r->check.envelope_margin;
          spd_prev = r->check.speed_margin;
        }
        gd_actuator_free(r);
      }
      leg_free(&L);
    }
  }
  for (int mi = 0; mi < 2; mi++)
    for (int k = 1; k < 3; k++) {
      /* demand grows with walking speed */
      GD_CHECK(peak[mi][k] > peak[mi][k - 1]);
      GD_CHECK(rms[mi][k] > rms[mi][k - 1]);
      GD_CHECK(wneg[mi][k] < wneg[mi][k - 1]);
    }
  /* the 75 kg leg is heavier than the paper's (44 kg body): more torque */
  for (int k = 0; k < 3; k++) GD_CHECK(peak[1][k] > peak[0][k]);
  /* with a damper the actuator's negative work shrinks */
  for (int k = 0; k < 3; k++) GD_CHECK(wneg[2][k] > wneg[0][k]);
}

/* a recorded trial: GTK subject 7 knee, whole strides from the force plate */
static void test_gtk(void) {
  char err[512] = "";
  gdTable* ref = NULL;
  GD_CHECK(gd_csv_read(gd_test_path("gtk-leg2d-treadmill-subject7/refresults.csv"), NULL, &ref, err, sizeof err) == GD_OK);
  if (!ref) return;
  size_t n = ref->nrows;
  const double* t = gd_table_column(ref, "time_s");
  const double* mk = gd_table_column(ref, "knee_moment_Nm_per_kg");
  const double* w = gd_table_column(ref, "knee_angvel_rad_s");
  const double* th = gd_table_column(ref, "knee_angle_rad");
  double* tau = malloc(n * sizeof(double));
  for (size_t i = 0; i < n; i++) tau[i] = mk[i] * 67.2;
  double hs[] = {7.2003, 8.4036, 9.5917}, to[] = {7.9858, 9.1731};
  gdActuatorInput in;
  memset(&in, 0, sizeof in);
  snprintf(in.label, sizeof in.label, "GTK subject 7");
  in.speed = NAN;
  in.n = n;
  in.time = t;
  in.velocity = w;
  in.torque = tau;
  in.heel_strike = hs;
  in.n_heel_strike = 3;
  in.toe_off = to;
  in.n_toe_off = 2;
  for (int win = 0; win < 2; win++) {
    in.window = win ? GD_WINDOW_SWING : GD_WINDOW_STRIDE;
    gdActuatorResult* r = NULL;
    GD_CHECK(gd_actuator_run(&in, NULL, &r, err, sizeof err) == GD_OK);
    if (!r) continue;
    GD_CHECK_EQ_INT(r->n_windows, 2);
    printf("GTK subject 7 knee %s: peak %.1f N·m, RMS %.1f N·m, power +%.1f/%.1f W, work +%.2f/%.2f J (net %.2f J)\n",
           win ? "swing " : "stride", r->peak_torque.mean, r->rms_torque.mean, r->peak_power_pos.mean,
           r->peak_power_neg.mean, r->work_pos.mean, r->work_neg.mean, r->work.mean);
    /* the measured rate and the angle increments give the same energy */
    for (size_t k = 0; k < r->n_windows; k++) {
      double wa = work_by_angle(t, th, tau, n, r->win[k].t0, r->win[k].t1);
      GD_CHECK_MSG(fabs(wa - r->win[k].work) < 0.05 * (r->win[k].work_pos - r->win[k].work_neg),
                   "window %zu: %g J vs ∫τ dθ %g J", k, r->win[k].work, wa);
    }
    if (!win) {
      /* the knee of level walking is a net absorber over the stride;
       * its peak moment is the loading-response extensor moment (~0.6 N·m/kg) */
      GD_CHECK(r->work.mean < 0);
      GD_CHECK(r->peak_torque.mean > 30 && r->peak_torque.mean < 60);
    }
    gd_actuator_free(r);
  }
  free(tau);
  gd_table_free(ref);
}

int main(void) {
  test_speeds();
  if (gd_test_data()) test_gtk();
  else printf("SKIP GTK part: ../shared/data not found\n");
  return gd_test_result();
}
