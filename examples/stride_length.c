/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Example: stride length from thigh and shank gyroscopes.
 *
 * A synthetic walking trial at 1.2 m/s (the project's kinematic walker,
 * whose stride length is known exactly) with realistic gyroscope errors,
 * its known gait events, and gd_spatial_compute() with both presets:
 * the point-foot model (exact for this walker) and the human-recording
 * preset (the chord form). Prints one line per stride and the errors.
 *
 *   ./stride_length [speed_m_s]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/gyro/spatial.h"
#include "gaitdyn/gyro/synth.h"

int main(int argc, char** argv) {
  /* the walker, with a noisy, biased, drifting gyroscope on each segment */
  gdSynthSettings ws = gd_synth_default_settings;
  ws.speed = argc > 1 ? atof(argv[1]) : 1.2;
  ws.n_strides = 8;
  ws.noise.seed = 1;
  ws.noise.gyro_noise = 0.0175; /* rad/s (1 °/s) white noise */
  ws.noise.gyro_bias = 0.05;    /* rad/s bias SD */
  ws.noise.gyro_drift = 0.001;  /* rad/s² bias ramp SD */
  gdSynthTrial tr;
  gdStatus st = gd_synth_walk(&tr, &ws);
  if (st != GD_OK) {
    fprintf(stderr, "stride_length: walker: %s\n", gd_status_str(st));
    return 1;
  }

  /* strides of both legs (from a detector in real use: events.h) */
  size_t nst = tr.leg[GD_LEFT].n_strides + tr.leg[GD_RIGHT].n_strides, k = 0;
  gdStride* strides = malloc(nst * sizeof *strides);
  gdSpatial* point = malloc(nst * sizeof *point);
  gdSpatial* human = malloc(nst * sizeof *human);
  if (!strides || !point || !human) return 1;
  for (int side = 0; side < 2; side++)
    for (size_t j = 0; j < tr.leg[side].n_strides; j++) strides[k++] = tr.leg[side].strides[j];

  /* sagittal rates (forward rotation positive), segment lengths, time base */
  gdSpatialInput in;
  memset(&in, 0, sizeof in);
  for (int side = 0; side < 2; side++) {
    in.thigh_rate[side] = tr.leg[side].thigh.gyro;
    in.shank_rate[side] = tr.leg[side].shank.gyro;
    in.thigh_length[side] = tr.thigh_length;
    in.shank_length[side] = tr.shank_length;
  }
  in.n = tr.n;
  in.t0 = tr.t[0];
  in.rate_hz = tr.rate_hz;

  st = gd_spatial_compute(point, strides, nst, &in, &gd_spatial_default_settings);
  if (st == GD_OK) st = gd_spatial_compute(human, strides, nst, &in, &gd_spatial_human_settings);
  if (st != GD_OK) {
    fprintf(stderr, "stride_length: %s\n", gd_status_str(st));
    return 1;
  }
  printf("walker: %.2f m/s, stride %.4f m, stride time %.4f s\n", tr.speed, tr.stride_length,
         tr.stride_time);
  printf("side   hs_s    stride_m (method)   velocity_m_s   chord_m\n");
  for (size_t j = 0; j < nst; j++)
    printf("%-5s %6.3f  %.4f (%s)  %12.4f   %.4f\n", strides[j].side == GD_LEFT ? "left" : "right",
           strides[j].hs_time, point[j].stride_length, gd_spatial_method_str(point[j].method),
           point[j].velocity, human[j].stride_length);
  printf("the chord form (the human preset) is %.0f %% long on this point-foot walker; on human\n"
         "feet its errors cancel (docs/stride-length.md)\n",
         100.0 * (human[0].stride_length / tr.stride_length - 1.0));
  free(strides);
  free(point);
  free(human);
  gd_synth_free(&tr);
  return 0;
}
