/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of src/gyro/temporal.c: temporal parameters of two legs from hand-made
 * events with known answers, bouts separated by a pause, turn flags from a
 * heading rotation, statistics and asymmetry. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/gyro/events.h"
#include "gaitdyn/gyro/temporal.h"
#include "test.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* right HS at k·T, TO at k·T + 0.62 T; left HS at k·T + 0.5 T (+ skew),
 * TO at k·T + 0.5 T + 0.62 T; MS in each swing */
static size_t make_events(gdEvent* ev, int nstride, double T, double skew, double t0) {
  size_t k = 0;
  for (int s = 0; s < nstride; s++)
    for (int side = 0; side < 2; side++) {
      double hs = t0 + s * T + (side == GD_LEFT ? 0.5 * T + skew : 0);
      ev[k++] = (gdEvent){hs, (long)lround(hs * 100), GD_EVENT_HS, side};
      ev[k++] = (gdEvent){hs + 0.62 * T, (long)lround((hs + 0.62 * T) * 100), GD_EVENT_TO, side};
      ev[k++] = (gdEvent){hs + 0.81 * T, (long)lround((hs + 0.81 * T) * 100), GD_EVENT_MS, side};
    }
  gd_events_sort(ev, k);
  return k;
}

static void test_parameters(void) {
  gdEvent ev[256];
  double T = 1.0;
  size_t nev = make_events(ev, 10, T, 0.0, 1.0);
  gdStride st[64];
  size_t nr = 0, nl = 0;
  GD_CHECK_EQ_INT(gd_events_strides(st, 64, &nr, ev, nev, GD_RIGHT, 2.5), GD_OK);
  GD_CHECK_EQ_INT(gd_events_strides(st + nr, 64 - nr, &nl, ev, nev, GD_LEFT, 2.5), GD_OK);
  GD_CHECK_EQ_INT(nr, 9);
  GD_CHECK_EQ_INT(nl, 9);
  size_t n = nr + nl;
  gdTemporal tp[64];
  GD_CHECK_EQ_INT(gd_temporal_compute(tp, st, n, ev, nev), GD_OK);
  for (size_t j = 0; j < n; j++) {
    GD_CHECK_NEAR(tp[j].stride_time, 1.0, 1e-12);
    GD_CHECK_NEAR(tp[j].stance, 0.62, 1e-12);
    GD_CHECK_NEAR(tp[j].swing, 0.38, 1e-12);
    GD_CHECK_NEAR(tp[j].stance_pct, 62.0, 1e-9);
    GD_CHECK_NEAR(tp[j].cadence, 120.0, 1e-9);
    /* double support 2 × (0.62 − 0.5) = 0.24 of the stride (NaN for the
     * first right stride: no left toe-off inside it) */
    if (j == 0) {
      GD_CHECK(isnan(tp[j].double_support));
      continue;
    }
    GD_CHECK_NEAR(tp[j].double_support, 0.24, 1e-12);
    GD_CHECK_NEAR(tp[j].double_support_pct, 24.0, 1e-9);
  }
  /* the first right stride has no left HS before it; all others have 0.5 s */
  int nan_steps = 0;
  for (size_t j = 0; j < n; j++) {
    if (isnan(tp[j].step_time)) nan_steps++;
    else GD_CHECK_NEAR(tp[j].step_time, 0.5, 1e-12);
  }
  GD_CHECK_EQ_INT(nan_steps, 1);

  /* a limp: the left HS 0.1 s late -> steps 0.6 / 0.4 s */
  nev = make_events(ev, 10, T, 0.1, 1.0);
  gd_events_strides(st, 64, &nr, ev, nev, GD_RIGHT, 2.5);
  gd_events_strides(st + nr, 64 - nr, &nl, ev, nev, GD_LEFT, 2.5);
  n = nr + nl;
  gd_temporal_compute(tp, st, n, ev, nev);
  double sl[32], sr[32];
  size_t a = 0, b = 0;
  for (size_t j = 0; j < n; j++) {
    if (isnan(tp[j].step_time)) continue;
    if (st[j].side == GD_LEFT) sl[a++] = tp[j].step_time;
    else sr[b++] = tp[j].step_time;
  }
  gdStat L = gd_temporal_stat(sl, a, sizeof(double)), R = gd_temporal_stat(sr, b, sizeof(double));
  GD_CHECK_NEAR(L.mean, 0.6, 1e-12);
  GD_CHECK_NEAR(R.mean, 0.4, 1e-12);
  GD_CHECK_NEAR(L.sd, 0, 1e-12);
  GD_CHECK_NEAR(gd_temporal_asymmetry(L.mean, R.mean), 40.0, 1e-9);

  /* one leg only: step time and double support are NaN */
  gd_events_strides(st, 64, &nr, ev, nev, GD_RIGHT, 2.5);
  gdEvent only[128];
  size_t no = 0;
  for (size_t j = 0; j < nev; j++)
    if (ev[j].side == GD_RIGHT) only[no++] = ev[j];
  gd_temporal_compute(tp, st, nr, only, no);
  GD_CHECK(isnan(tp[3].step_time) && isnan(tp[3].double_support));
  GD_CHECK_NEAR(tp[3].stride_time, 1.0, 1e-12);
}

static void test_stats(void) {
  /* stat over a struct field with a stride; NaN skipped */
  gdTemporal tp[4];
  memset(tp, 0, sizeof tp);
  double v[4] = {1.0, 2.0, NAN, 3.0};
  for (int i = 0; i < 4; i++) tp[i].stance = v[i];
  gdStat s = gd_temporal_stat(&tp[0].stance, 4, sizeof tp[0]);
  GD_CHECK_EQ_INT(s.n, 3);
  GD_CHECK_NEAR(s.mean, 2.0, 1e-12);
  GD_CHECK_NEAR(s.sd, 1.0, 1e-12);
  GD_CHECK_NEAR(s.cv, 50.0, 1e-9);
  s = gd_temporal_stat(v, 1, sizeof(double));
  GD_CHECK(s.n == 1 && s.mean == 1.0 && isnan(s.sd));
  GD_CHECK(isnan(gd_temporal_asymmetry(0, 0)));
}

static void test_bouts(void) {
  /* two bouts of walking separated by a 5 s pause */
  gdEvent ev[256];
  size_t n1 = make_events(ev, 6, 1.0, 0.0, 1.0);
  size_t n2 = make_events(ev + n1, 6, 1.0, 0.0, 12.0);
  size_t nev = n1 + n2;
  gd_events_sort(ev, nev);
  gdStride st[64];
  size_t nr, nl;
  gd_events_strides(st, 64, &nr, ev, nev, GD_RIGHT, 2.5);
  gd_events_strides(st + nr, 64 - nr, &nl, ev, nev, GD_LEFT, 2.5);
  int nb = 0;
  GD_CHECK_EQ_INT(gd_temporal_bouts(st, nr + nl, NULL, &nb), GD_OK);
  GD_CHECK_EQ_INT(nb, 2);
  int starts = 0, ends = 0;
  for (size_t j = 0; j < nr + nl; j++) {
    GD_CHECK_EQ_INT(st[j].bout, st[j].hs_time < 10 ? 0 : 1);
    starts += (st[j].flags & GD_STRIDE_BOUT_START) != 0;
    ends += (st[j].flags & GD_STRIDE_BOUT_END) != 0;
  }
  GD_CHECK_EQ_INT(starts, 4); /* first stride of each side in each bout */
  GD_CHECK_EQ_INT(ends, 4);
}

static void test_turns(void) {
  /* shank rate: sagittal about z plus, in strides 5-7, a heading rotation
   * of 60 deg per stride about the sensor y axis (the shank's long axis) */
  enum { N = 1200 };
  static double xyz[3 * N];
  for (int i = 0; i < N; i++) {
    double t = i / 100.0;
    int s = (int)t;
    xyz[3 * i + 0] = 0.3 * sin(2 * M_PI * t); /* periodic out-of-plane: integrates to 0 */
    xyz[3 * i + 1] = (s >= 5 && s < 8) ? (60.0 * M_PI / 180.0) : 0.2 * cos(2 * M_PI * t);
    xyz[3 * i + 2] = 3 * sin(2 * M_PI * t) + 0.05;
  }
  gdStride st[11];
  for (int k = 0; k < 11; k++) {
    memset(&st[k], 0, sizeof st[k]);
    st[k].hs = 100 * k, st[k].next_hs = 100 * (k + 1), st[k].hs_time = k, st[k].next_hs_time = k + 1;
  }
  double axis[3] = {0, 0, 1}, bias[3] = {0, 0, 0.05}, rot[11];
  GD_CHECK_EQ_INT(gd_temporal_turns(st, 11, xyz, N, axis, bias, 100, NULL, rot), GD_OK);
  for (int k = 0; k < 11; k++) {
    int turn = k >= 5 && k < 8;
    GD_CHECK_EQ_INT((st[k].flags & GD_STRIDE_TURN) != 0, turn);
    if (turn) GD_CHECK_NEAR(rot[k], 60.0 * M_PI / 180.0, 1e-9);
    else GD_CHECK(rot[k] < 0.01);
  }
}

int main(void) {
  test_parameters();
  test_stats();
  test_bouts();
  test_turns();
  return gd_test_result();
}
