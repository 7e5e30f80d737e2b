/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gd_events_refine_to_knee (events.h): toe-offs moved from the shank's
 * pre-swing valley to the peak of the knee's flexion rate (thigh rate − shank
 * rate). Exact truth from the normative mean curves of each speed class
 * (synth_norms.h: thigh from the vertical and knee flexion as Fourier series,
 * so the knee's flexion rate is known analytically): every toe-off lands on
 * the analytic peak; a bias common to both rates does not move it; the other
 * leg, the heel strikes and mid-swings are left; a toe-off with no zero
 * crossing before its mid-swing is left; bad arguments are refused. The real
 * data (19 walks, force plates) are in test_events_marpino and
 * test_virtual_imu (docs/gyro.md §4.2). */
#include <math.h>
#include <string.h>

#include "gaitdyn/gyro/events.h"
#include "gyro/synth_norms.h"
#include "test.h"

#define RATE 100.0
#define T 1.1 /* s, the stride */
#define NC 6  /* strides */
#define N 660 /* samples: NC · T · RATE */

/* the Fourier series of synth_norms.h (deg) or its time derivative (deg/s) at time t */
static double series(const double* c, double t, int deriv) {
  double x = t / T, y = deriv ? 0.0 : c[0];
  for (int k = 1; k <= SYNTH_NORM_HARMONICS; k++) {
    double a = 2 * GD_PI * k * x, w = 2 * GD_PI * k / T;
    y += deriv ? w * (-c[2 * k - 1] * sin(a) + c[2 * k] * cos(a)) : c[2 * k - 1] * cos(a) + c[2 * k] * sin(a);
  }
  return y;
}

static void one_class(int cls) {
  static double ws[N], wt[N], ws_b[N], wt_b[N];
  const double* thigh = synth_norm_coef[cls][0];
  const double* knee = synth_norm_coef[cls][1];
  for (size_t i = 0; i < N; i++) { /* the shank turns as the thigh minus the knee's flexion */
    double t = (double)i / RATE;
    wt[i] = series(thigh, t, 1) * GD_DEG;
    ws[i] = wt[i] - series(knee, t, 1) * GD_DEG;
    ws_b[i] = ws[i] + 0.05, wt_b[i] = wt[i] + 0.05; /* 2.9 deg/s on both */
  }
  gdEvent ev[64], before[64], biased[64];
  size_t nev = 0, moved = 0, moved_b = 0;
  GD_CHECK_EQ_INT(gd_events_detect(ev, 64, &nev, ws, N, 0.0, RATE, GD_RIGHT, NULL), GD_OK);
  memcpy(before, ev, sizeof ev);
  memcpy(biased, ev, sizeof ev);
  GD_CHECK_EQ_INT(gd_events_refine_to_knee(ev, nev, GD_RIGHT, ws, wt, N, 0.0, RATE, NULL, &moved), GD_OK);
  GD_CHECK_EQ_INT(gd_events_refine_to_knee(biased, nev, GD_RIGHT, ws_b, wt_b, N, 0.0, RATE, NULL, &moved_b), GD_OK);
  size_t nto = 0;
  double worst = 0;
  for (size_t e = 0; e < nev; e++) {
    GD_CHECK_EQ_INT(ev[e].type, before[e].type); /* the order stays: each toe-off stays before its MS */
    if (ev[e].type != GD_EVENT_TO) {
      GD_CHECK(ev[e].time == before[e].time && ev[e].index == before[e].index);
      continue;
    }
    nto++;
    /* the analytic peak of the knee's flexion rate from 0.1 s before the valley to the shank's
     * zero crossing, on a 0.1 ms grid */
    double best = NAN, top = -INFINITY;
    for (double t = before[e].time - GD_TO_KNEE_BEFORE_S; t < before[e].time + 0.3; t += 1e-4) {
      double k = series(knee, t, 1), s = series(thigh, t, 1) - k;
      if (t > before[e].time && s >= 0) break;
      if (k > top) top = k, best = t;
    }
    worst = fmax(worst, fabs(ev[e].time - best));
    GD_CHECK(fabs(biased[e].time - ev[e].time) < 1e-9);
    GD_CHECK(ev[e].index == lround(ev[e].time * RATE));
  }
  printf("%s: %zu toe-offs, largest distance from the analytic knee flexion-rate peak %.2f ms\n",
         cls == 0 ? "VerySlow" : cls == 2 ? "Free" : "VeryFast", nto, 1e3 * worst);
  GD_CHECK(nto >= NC - 2 && moved == nto && moved_b == nto);
  GD_CHECK(worst < 0.0005);
  /* the other leg's toe-offs are not touched */
  memcpy(ev, before, sizeof ev);
  GD_CHECK_EQ_INT(gd_events_refine_to_knee(ev, nev, GD_LEFT, ws, wt, N, 0.0, RATE, NULL, &moved), GD_OK);
  GD_CHECK(moved == 0 && !memcmp(ev, before, nev * sizeof *ev));
  /* the leg's events keep their order: with another event of the leg between a toe-off's valley
   * and its knee peak (a stance shorter than the search reaches back), that toe-off stays */
  gdEvent refined[64];
  memcpy(refined, ev, sizeof ev);
  GD_CHECK_EQ_INT(gd_events_refine_to_knee(refined, nev, GD_RIGHT, ws, wt, N, 0.0, RATE, NULL, &moved), GD_OK);
  for (size_t e = 0; e < nev; e++) {
    if (before[e].type != GD_EVENT_TO || fabs(refined[e].time - before[e].time) < 0.002) continue;
    gdEvent with[65];
    memcpy(with, before, nev * sizeof *with);
    double mid = 0.5 * (refined[e].time + before[e].time);
    with[nev] = (gdEvent){.time = mid, .index = lround(mid * RATE), .type = GD_EVENT_HS, .side = GD_RIGHT};
    gd_events_sort(with, nev + 1);
    size_t moved_w = 0;
    GD_CHECK_EQ_INT(gd_events_refine_to_knee(with, nev + 1, GD_RIGHT, ws, wt, N, 0.0, RATE, NULL, &moved_w), GD_OK);
    int stayed = 0;
    for (size_t j = 0; j <= nev; j++) {
      stayed |= with[j].type == GD_EVENT_TO && with[j].time == before[e].time;
      if (j > 0) GD_CHECK(with[j].time >= with[j - 1].time);
    }
    GD_CHECK(stayed && moved_w == moved - 1);
    break;
  }
}

int main(void) {
  one_class(0); /* very slow: foot-off at 68 % */
  one_class(2);
  one_class(4); /* very fast: 56 % */

  /* a toe-off whose mid-swing comes before the shank's zero crossing is left */
  static double ws[N], wt[N];
  for (size_t i = 0; i < N; i++) ws[i] = -1.0 + 0.001 * (double)i, wt[i] = 0.2;
  gdEvent ev[2] = {{.time = 0.3, .index = 30, .type = GD_EVENT_TO, .side = GD_RIGHT},
                   {.time = 0.5, .index = 50, .type = GD_EVENT_MS, .side = GD_RIGHT}};
  size_t moved = 9;
  GD_CHECK_EQ_INT(gd_events_refine_to_knee(ev, 2, GD_RIGHT, ws, wt, N, 0.0, RATE, NULL, &moved), GD_OK);
  GD_CHECK(moved == 0 && ev[0].time == 0.3 && ev[0].index == 30);

  /* arguments */
  GD_CHECK_EQ_INT(gd_events_refine_to_knee(ev, 2, GD_RIGHT, ws, NULL, N, 0.0, RATE, NULL, NULL), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_events_refine_to_knee(NULL, 2, GD_RIGHT, ws, wt, N, 0.0, RATE, NULL, NULL), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_events_refine_to_knee(ev, 2, GD_RIGHT, ws, wt, 7, 0.0, RATE, NULL, NULL), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_events_refine_to_knee(ev, 2, GD_RIGHT, ws, wt, N, 0.0, 0.0, NULL, NULL), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_events_refine_to_knee(NULL, 0, GD_RIGHT, ws, wt, N, 0.0, RATE, NULL, &moved), GD_OK);
  wt[N / 2] = NAN;
  GD_CHECK_EQ_INT(gd_events_refine_to_knee(ev, 2, GD_RIGHT, ws, wt, N, 0.0, RATE, NULL, NULL), GD_ERR_NONFINITE);
  return gd_test_result();
}
