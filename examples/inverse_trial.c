/* SPDX-License-Identifier: GPL-3.0-or-later */
/* inverse_trial: the smallest complete whole-trial inverse dynamics program.
 *
 * Builds a model from body mass and height (Winter 2009) or from a JSON model
 * file given as the first argument, makes one swing-like trial of thigh and
 * shank angles at 100 Hz, runs the trial pipeline (6 Hz zero-lag low-pass,
 * finite differences, per-sample inverse dynamics) and prints the hip and
 * knee torque every 50 ms.
 *
 *   inverse_trial [MODEL.json] */
#include <math.h>
#include <stdio.h>

#include "gaitdyn/gaitdyn.h"

#define N 101
#define PI 3.14159265358979323846

int main(int argc, char** argv) {
  /* the model: a JSON file, or Winter 2009 for 70 kg, 1.72 m */
  gdModel m;
  char err[512] = "";
  gdStatus s;
  if (argc > 1) {
    s = gd_model_load_json(&m, argv[1], err, sizeof err);
  } else {
    gdAnthroInput in = gd_anthro_default_input;
    in.body_mass = 70.0;
    in.height = 1.72;
    s = gd_anthro_model(&m, &in, err, sizeof err);
  }
  if (s != GD_OK) {
    fprintf(stderr, "inverse_trial: %s\n", err);
    return 1;
  }

  /* one second of swing-like motion: thigh forward, knee flexing then extending */
  double t[N], qt[N], qs[N];
  for (int i = 0; i < N; i++) {
    t[i] = i / 100.0;
    const double thigh = 0.2 + 0.35 * sin(2 * PI * 0.9 * t[i]);
    const double knee = 0.6 + 0.5 * sin(2 * PI * 1.3 * t[i] + 0.4);
    double q[2];
    gd_kinematics_from_joints(q, thigh, knee, 0.0);
    qt[i] = q[0];
    qs[i] = q[1];
  }

  /* the trial pipeline with the default settings (6 Hz) and a fixed hip */
  gdTrial tr;
  s = gd_trial_inverse(&tr, &m, NULL, N, t, qt, qs, NULL, err, sizeof err);
  if (s != GD_OK) {
    fprintf(stderr, "inverse_trial: %s\n", err);
    gd_trial_free(&tr);
    return 1;
  }
  printf("model %s (%s)\n  time_s  knee_flexion_deg  hip_torque_Nm  knee_torque_Nm\n", m.source,
         m.name);
  for (size_t i = 0; i < tr.n; i += 5)
    printf("  %6.2f  %16.2f  %13.3f  %14.3f\n", tr.time[i], tr.knee[i] * 180 / PI, tr.tau_hip[i],
           tr.tau_knee[i]);
  gd_trial_free(&tr);
  return 0;
}
