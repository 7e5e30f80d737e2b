/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of src/gyro/events.c (offline detector, strides) and src/core/events_stream.c
 * (streaming detector): a synthetic shank rate whose extrema (MS peak, HS and
 * TO valleys) are known exactly, with white noise and bias; streaming vs
 * offline agreement and the latency bound; no heap use in the streaming
 * step (linked with -Wl,--wrap=malloc,... like test_rt_noalloc); errors. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/core/events_stream.h"
#include "gaitdyn/gyro/events.h"
#include "test.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define DEG (M_PI / 180.0)

/* counting shims (GNU ld --wrap) */
void* __real_malloc(size_t n);
void* __real_calloc(size_t n, size_t m);
void* __real_realloc(void* p, size_t n);
void __real_free(void* p);
void* __wrap_malloc(size_t n);
void* __wrap_calloc(size_t n, size_t m);
void* __wrap_realloc(void* p, size_t n);
void __wrap_free(void* p);
static long n_alloc = 0;
void* __wrap_malloc(size_t n) {
  n_alloc++;
  return __real_malloc(n);
}
void* __wrap_calloc(size_t n, size_t m) {
  n_alloc++;
  return __real_calloc(n, m);
}
void* __wrap_realloc(void* p, size_t n) {
  n_alloc++;
  return __real_realloc(p, n);
}
void __wrap_free(void* p) { __real_free(p); }

/* ------------------------------------------------------------------------ */
/* synthetic shank rate: Gaussian MS peak, HS and TO valleys on a stance
 * plateau; stride T, TO -> MS 0.2 s, TO -> HS 0.45 s */

#define NSTRIDE 20
#define T_STRIDE 1.1
#define T_FIRST_TO 0.8

static double g(double t, double c, double s) { return exp(-0.5 * (t - c) * (t - c) / (s * s)); }

static double rate_at(double t) {
  double w = -0.5;
  for (int k = -1; k <= NSTRIDE + 1; k++) {
    double to = T_FIRST_TO + k * T_STRIDE;
    w += 5.0 * g(t, to + 0.2, 0.08) - 2.0 * g(t, to + 0.45, 0.025) - 2.5 * g(t, to, 0.04);
  }
  return w;
}

/* exact extremum near c (golden-section-free: fine grid, 0.1 ms) */
static double extremum(double c, int maximum) {
  double best = c, bv = rate_at(c);
  for (double t = c - 0.03; t <= c + 0.03; t += 1e-4) {
    double v = rate_at(t);
    if (maximum ? v > bv : v < bv) bv = v, best = t;
  }
  return best;
}

typedef struct truthEv {
  double t;
  gdEventType type;
} truthEv;

static size_t make_truth(truthEv* tr, double t_end) {
  size_t k = 0;
  for (int s = 0; s < NSTRIDE; s++) {
    double to = T_FIRST_TO + s * T_STRIDE;
    if (to + 0.6 > t_end) break;
    tr[k++] = (truthEv){extremum(to, 0), GD_EVENT_TO};
    tr[k++] = (truthEv){extremum(to + 0.2, 1), GD_EVENT_MS};
    tr[k++] = (truthEv){extremum(to + 0.45, 0), GD_EVENT_HS};
  }
  return k;
}

/* deterministic Gaussian noise */
static double noise(unsigned long long* s) {
  double u = 0, v = 0;
  *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
  u = ((double)(*s >> 11) + 0.5) / 9007199254740992.0;
  *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
  v = ((double)(*s >> 11) + 0.5) / 9007199254740992.0;
  return sqrt(-2 * log(u)) * cos(2 * M_PI * v);
}

#define RATE 100.0
#define N 2280 /* RATE · (T_FIRST_TO + NSTRIDE · T_STRIDE) */

static double sig[N];

static void make_signal(double noise_dps, double bias_dps, unsigned long long seed) {
  for (size_t i = 0; i < N; i++) sig[i] = rate_at(i / RATE) + bias_dps * DEG + noise_dps * DEG * noise(&seed);
}

/* errors of detected events against the truth: max |e|, mean e, unmatched */
static void compare(const gdEvent* ev, size_t nev, const truthEv* tr, size_t ntr, double* maxabs,
                    double* mean, int* missed, int* extra) {
  int used[512] = {0};
  *maxabs = 0, *mean = 0, *missed = 0, *extra = 0;
  int m = 0;
  for (size_t i = 0; i < ntr; i++) {
    long best = -1;
    for (size_t j = 0; j < nev; j++) {
      if (ev[j].type != tr[i].type || used[j] || fabs(ev[j].time - tr[i].t) > 0.1) continue;
      if (best < 0 || fabs(ev[j].time - tr[i].t) < fabs(ev[best].time - tr[i].t)) best = (long)j;
    }
    if (best < 0) {
      (*missed)++;
      continue;
    }
    used[best] = 1;
    double e = ev[best].time - tr[i].t;
    *maxabs = fmax(*maxabs, fabs(e));
    *mean += e;
    m++;
  }
  for (size_t j = 0; j < nev; j++)
    if (!used[j]) {
      (*extra)++;
      printf("  extra %s at %.3f s\n", gd_events_type_str(ev[j].type), ev[j].time);
    }
  if (m) *mean /= m;
}

/* ------------------------------------------------------------------------ */

static void test_offline_exact(void) {
  static truthEv tr[256];
  size_t ntr = make_truth(tr, N / RATE);
  static gdEvent ev[512];
  size_t nev = 0;
  double maxabs, mean;
  int missed, extra;

  /* clean signal: within half a sample (parabolic interpolation) */
  make_signal(0, 0, 1);
  GD_CHECK_EQ_INT(gd_events_detect(ev, 512, &nev, sig, N, 0.0, RATE, GD_RIGHT, NULL), GD_OK);
  compare(ev, nev, tr, ntr, &maxabs, &mean, &missed, &extra);
  printf("offline clean: %zu events, %zu truth, max|e| %.2f ms, mean e %+.2f ms, missed %d, extra %d\n",
         nev, ntr, 1e3 * maxabs, 1e3 * mean, missed, extra);
  GD_CHECK_EQ_INT(missed, 0);
  GD_CHECK_EQ_INT(extra, 0);
  GD_CHECK(maxabs < 0.005);
  for (size_t j = 0; j < nev; j++) GD_CHECK_EQ_INT(ev[j].side, GD_RIGHT);

  /* noise 1 deg/s and bias 5 deg/s: still within one sample */
  make_signal(1.0, 5.0, 2);
  GD_CHECK_EQ_INT(gd_events_detect(ev, 512, &nev, sig, N, 0.0, RATE, GD_RIGHT, NULL), GD_OK);
  compare(ev, nev, tr, ntr, &maxabs, &mean, &missed, &extra);
  printf("offline noisy: %zu events, max|e| %.2f ms, mean e %+.2f ms, missed %d, extra %d\n", nev,
         1e3 * maxabs, 1e3 * mean, missed, extra);
  GD_CHECK_EQ_INT(missed, 0);
  GD_CHECK_EQ_INT(extra, 0);
  GD_CHECK(maxabs < 0.010);
  GD_CHECK(fabs(mean) < 0.003);

  /* time offset t0 shifts every event */
  size_t n2 = 0;
  static gdEvent ev2[512];
  GD_CHECK_EQ_INT(gd_events_detect(ev2, 512, &n2, sig, N, 100.0, RATE, GD_RIGHT, NULL), GD_OK);
  GD_CHECK_EQ_INT(n2, nev);
  for (size_t j = 0; j < n2 && j < nev; j++) GD_CHECK_NEAR(ev2[j].time - ev[j].time, 100.0, 1e-9);

  /* strides: HS -> TO -> MS -> next HS, one per complete cycle */
  static gdStride st[64];
  size_t nst = 0;
  GD_CHECK_EQ_INT(gd_events_strides(st, 64, &nst, ev, nev, GD_RIGHT, 2.5), GD_OK);
  GD_CHECK_EQ_INT(nst, ntr / 3 - 1);
  for (size_t k = 0; k < nst; k++) {
    GD_CHECK_NEAR(st[k].next_hs_time - st[k].hs_time, T_STRIDE, 0.01);
    GD_CHECK_NEAR(st[k].to_time - st[k].hs_time, T_STRIDE - 0.45, 0.01);
    GD_CHECK(st[k].hs < st[k].to && st[k].to < st[k].ms && st[k].ms < st[k].next_hs);
  }
  /* every event's index is its nearest sample (events.h), with the foot rules'
   * zero crossings too (a crossing late in a sample interval belongs to the
   * next sample; found by fuzz_gyro_analyze) */
  for (int rules = 0; rules < 2; rules++) {
    gdEventSettings fs = rules ? gd_events_foot_settings : gd_events_default_settings;
    fs.to_zero_crossing = rules;
    size_t nf = 0;
    GD_CHECK_EQ_INT(gd_events_detect(ev2, 512, &nf, sig, N, 0.0, RATE, GD_RIGHT, &fs), GD_OK);
    double worst = 0.0;
    for (size_t j = 0; j < nf; j++) worst = fmax(worst, fabs(ev2[j].time * RATE - (double)ev2[j].index));
    GD_CHECK_MSG(worst <= 0.5 + 1e-9, "rules %d: an event %.3f samples from its index", rules, worst);
  }

  /* strides of the other side: none */
  GD_CHECK_EQ_INT(gd_events_strides(st, 64, &nst, ev, nev, GD_LEFT, 2.5), GD_OK);
  GD_CHECK_EQ_INT(nst, 0);
}

static void test_offline_errors(void) {
  static gdEvent ev[512];
  size_t nev = 0;
  make_signal(0, 0, 1);

  /* too small a buffer: WORKSPACE and the number needed */
  GD_CHECK_EQ_INT(gd_events_detect(ev, 5, &nev, sig, N, 0, RATE, 0, NULL), GD_ERR_WORKSPACE);
  GD_CHECK(nev > 5);
  GD_CHECK(gd_events_capacity(N, RATE, NULL) >= nev);

  /* NaN */
  double keep = sig[100];
  sig[100] = NAN;
  GD_CHECK_EQ_INT(gd_events_detect(ev, 512, &nev, sig, N, 0, RATE, 0, NULL), GD_ERR_NONFINITE);
  sig[100] = keep;

  /* standing (noise only): no walking */
  unsigned long long s = 5;
  for (size_t i = 0; i < N; i++) sig[i] = 1.0 * DEG * noise(&s);
  GD_CHECK_EQ_INT(gd_events_detect(ev, 512, &nev, sig, N, 0, RATE, 0, NULL), GD_ERR_NODATA);
  GD_CHECK_EQ_INT(nev, 0);

  /* arguments */
  GD_CHECK_EQ_INT(gd_events_detect(ev, 512, NULL, sig, N, 0, RATE, 0, NULL), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_events_detect(ev, 512, &nev, sig, N, 0, 0, 0, NULL), GD_ERR_ARG);
  GD_CHECK(strcmp(gd_events_type_str(GD_EVENT_HS), "HS") == 0);
  GD_CHECK(strcmp(gd_events_type_str(GD_EVENT_TO), "TO") == 0);
  GD_CHECK(strcmp(gd_events_type_str(GD_EVENT_MS), "MS") == 0);
}

static void test_strides_rules(void) {
  /* HS TO MS HS | HS MS HS (no TO: dropped) | HS TO MS HS after a 4 s pause (dropped) */
  gdEvent ev[] = {
      {0.0, 0, GD_EVENT_HS, 1}, {0.6, 60, GD_EVENT_TO, 1}, {0.8, 80, GD_EVENT_MS, 1},
      {1.1, 110, GD_EVENT_HS, 1}, {1.7, 170, GD_EVENT_MS, 1}, {2.2, 220, GD_EVENT_HS, 1},
      {6.2, 620, GD_EVENT_TO, 1}, {6.3, 630, GD_EVENT_MS, 1}, {6.6, 660, GD_EVENT_HS, 1},
      {6.7, 670, GD_EVENT_HS, 0},
  };
  gdStride st[8];
  size_t nst = 0;
  GD_CHECK_EQ_INT(gd_events_strides(st, 8, &nst, ev, 10, 1, 2.5), GD_OK);
  GD_CHECK_EQ_INT(nst, 1);
  GD_CHECK_EQ_INT(st[0].hs, 0);
  GD_CHECK_EQ_INT(st[0].next_hs, 110);
  GD_CHECK_NEAR(st[0].to_time, 0.6, 1e-12);
  /* without the pause limit the long stride counts */
  GD_CHECK_EQ_INT(gd_events_strides(st, 8, &nst, ev, 10, 1, 0), GD_OK);
  GD_CHECK_EQ_INT(nst, 2);
  /* too small a buffer */
  GD_CHECK_EQ_INT(gd_events_strides(st, 1, &nst, ev, 10, 1, 0), GD_ERR_WORKSPACE);
  /* sorting */
  gdEvent u[3] = {{2, 0, GD_EVENT_MS, 0}, {1, 0, GD_EVENT_HS, 1}, {1.5, 0, GD_EVENT_TO, 0}};
  gd_events_sort(u, 3);
  GD_CHECK(u[0].time == 1 && u[1].time == 1.5 && u[2].time == 2);
}

/* A toe-off and a heel strike further apart than max_swing (1.5 s): of the
 * two, the one further from the swing's MS goes. Six strides of rate_at's
 * shape from 2.8 s; the first has no toe-off valley but a dip 1.35 s before
 * its MS (in the standing before: that toe-off goes), the last no contact
 * valley but a dip 1.4 s after its MS (in the standing after: that heel
 * strike goes, the toe-off stays). */
static void test_swing_pairing(void) {
  static double w[1200];
  const double first_to = 2.8;
  const size_t nw = sizeof w / sizeof *w;
  for (size_t i = 0; i < nw; i++) {
    double t = (double)i / RATE, v = -0.5;
    for (int k = 0; k < 6; k++) {
      double to = first_to + k * T_STRIDE;
      v += 5.0 * g(t, to + 0.2, 0.08) - (k == 5 ? 0.0 : 2.0) * g(t, to + 0.45, 0.025) -
           (k == 0 ? 0.0 : 2.5) * g(t, to, 0.04);
    }
    v -= 2.0 * g(t, first_to + 0.2 - 1.35, 0.03) + 2.0 * g(t, first_to + 5 * T_STRIDE + 0.2 + 1.4, 0.03);
    w[i] = v;
  }
  static gdEvent ev[128];
  size_t nev = 0;
  GD_CHECK_EQ_INT(gd_events_detect(ev, 128, &nev, w, nw, 0.0, RATE, GD_RIGHT, NULL), GD_OK);
  int to_first = 0, hs_last = 0, to_last = 0, ms = 0;
  double last_ms = first_to + 5 * T_STRIDE + 0.2;
  for (size_t j = 0; j < nev; j++) {
    ms += ev[j].type == GD_EVENT_MS;
    if (ev[j].type == GD_EVENT_TO && ev[j].time < first_to + 0.2) to_first++;
    if (ev[j].type == GD_EVENT_TO && fabs(ev[j].time - (last_ms - 0.2)) < 0.01) to_last++;
    if (ev[j].type == GD_EVENT_HS && ev[j].time > last_ms) hs_last++;
  }
  GD_CHECK_EQ_INT(ms, 6);
  GD_CHECK_MSG(to_first == 0, "a toe-off 1.35 s before the first MS kept");
  GD_CHECK_MSG(to_last == 1 && hs_last == 0, "last swing: %d toe-offs at it, %d heel strikes after it", to_last,
               hs_last);
}

static void test_stream(void) {
  static truthEv tr[256];
  size_t ntr = make_truth(tr, N / RATE);
  make_signal(1.0, 5.0, 3);

  /* offline reference */
  static gdEvent off[512];
  size_t noff = 0;
  GD_CHECK_EQ_INT(gd_events_detect(off, 512, &noff, sig, N, 0, RATE, 0, NULL), GD_OK);

  /* streaming, counting allocations and the latency of each event */
  gdEventStreamSettings s = gd_events_stream_default_settings;
  s.rate_hz = RATE;
  gdEventStream d;
  GD_CHECK_EQ_INT(gd_events_stream_init(&d, &s), GD_OK);
  static gdEvent str[512];
  size_t ns = 0;
  double worst_lat[3] = {0, 0, 0};
  long before = n_alloc;
  for (size_t i = 0; i < N; i++) {
    gdEvent o[3];
    int k = gd_events_stream_step(&d, sig[i], o);
    for (int j = 0; j < k && ns < 512; j++) {
      double lat = (double)i / RATE - o[j].time;
      if (lat > worst_lat[o[j].type]) worst_lat[o[j].type] = lat;
      str[ns++] = o[j];
    }
  }
  long allocs = n_alloc - before;
  GD_CHECK_EQ_INT(allocs, 0);

  double maxabs, mean;
  int missed, extra;
  compare(str, ns, tr, ntr, &maxabs, &mean, &missed, &extra);
  printf("stream vs truth: %zu events, max|e| %.2f ms, mean e %+.2f ms, missed %d, extra %d\n", ns,
         1e3 * maxabs, 1e3 * mean, missed, extra);
  printf("stream latency: MS %.0f ms, HS %.0f ms, TO %.0f ms (bounds %.0f / %.0f ms); state %zu bytes\n",
         1e3 * worst_lat[GD_EVENT_MS], 1e3 * worst_lat[GD_EVENT_HS], 1e3 * worst_lat[GD_EVENT_TO],
         1e3 * gd_events_stream_max_delay(&d, GD_EVENT_MS),
         1e3 * gd_events_stream_max_delay(&d, GD_EVENT_TO), sizeof d);
  GD_CHECK_EQ_INT(missed, 0);
  GD_CHECK_EQ_INT(extra, 0);
  /* group-delay correction keeps the causal detector within 2 samples */
  GD_CHECK(maxabs < 0.020);
  GD_CHECK(fabs(mean) < 0.010);
  /* the documented latency bound holds */
  GD_CHECK(worst_lat[GD_EVENT_MS] <= gd_events_stream_max_delay(&d, GD_EVENT_MS) + 1e-9);
  GD_CHECK(worst_lat[GD_EVENT_HS] <= gd_events_stream_max_delay(&d, GD_EVENT_HS) + 1e-9);
  GD_CHECK(worst_lat[GD_EVENT_TO] <= gd_events_stream_max_delay(&d, GD_EVENT_TO) + 1e-9);
  GD_CHECK(worst_lat[GD_EVENT_MS] > 0);

  /* streaming and offline agree event by event */
  truthEv ref[512];
  for (size_t j = 0; j < noff; j++) ref[j] = (truthEv){off[j].time, off[j].type};
  compare(str, ns, ref, noff, &maxabs, &mean, &missed, &extra);
  printf("stream vs offline: max|diff| %.2f ms, mean %+.2f ms\n", 1e3 * maxabs, 1e3 * mean);
  GD_CHECK_EQ_INT(missed, 0);
  GD_CHECK_EQ_INT(extra, 0);
  GD_CHECK(maxabs < 0.020);

  /* the foot rule (HS at the downward zero crossing after MS): streaming and
   * offline agree, every HS comes before the valley's, and the latency of a
   * crossing is the filter's delay plus a sample, far below the bound */
  gdEventSettings fo = gd_events_foot_settings;
  static gdEvent offf[512], strf[512];
  size_t nofff = 0, nsf = 0;
  GD_CHECK_EQ_INT(gd_events_detect(offf, 512, &nofff, sig, N, 0, RATE, 0, &fo), GD_OK);
  gdEventStreamSettings sf = gd_events_stream_foot_settings;
  sf.rate_hz = RATE;
  GD_CHECK_EQ_INT(gd_events_stream_init(&d, &sf), GD_OK);
  double hs_lat = 0;
  before = n_alloc;
  for (size_t i = 0; i < N; i++) {
    gdEvent o[3];
    int k = gd_events_stream_step(&d, sig[i], o);
    for (int j = 0; j < k && nsf < 512; j++) {
      if (o[j].type == GD_EVENT_HS) hs_lat = fmax(hs_lat, (double)i / RATE - o[j].time);
      strf[nsf++] = o[j];
    }
  }
  GD_CHECK_EQ_INT(n_alloc - before, 0);
  for (size_t j = 0; j < nofff; j++) ref[j] = (truthEv){offf[j].time, offf[j].type};
  compare(strf, nsf, ref, nofff, &maxabs, &mean, &missed, &extra);
  printf("stream vs offline, foot rule: max|diff| %.2f ms, mean %+.2f ms; HS latency %.0f ms\n", 1e3 * maxabs,
         1e3 * mean, 1e3 * hs_lat);
  GD_CHECK_EQ_INT(missed, 0);
  GD_CHECK_EQ_INT(extra, 0);
  GD_CHECK(maxabs < 0.020);
  GD_CHECK(hs_lat > 0 && hs_lat <= (d.delay + 2.0) / RATE + 1e-9);
  size_t nhs_before_valley = 0, nhs = 0;
  for (size_t j = 0; j < nsf; j++) {
    if (strf[j].type != GD_EVENT_HS) continue;
    nhs++;
    for (size_t q = 0; q < ns; q++)
      if (str[q].type == GD_EVENT_HS && str[q].time > strf[j].time && str[q].time - strf[j].time < 0.3) {
        nhs_before_valley++;
        break;
      }
  }
  GD_CHECK(nhs > 5 && nhs_before_valley == nhs);

  /* standing noise: no events; NaN samples are held, no events from them */
  GD_CHECK_EQ_INT(gd_events_stream_init(&d, &s), GD_OK);
  unsigned long long q = 9;
  int count = 0;
  for (int i = 0; i < 3000; i++) {
    gdEvent o[3];
    double x = (i % 97 == 0) ? NAN : 1.0 * DEG * noise(&q);
    count += gd_events_stream_step(&d, x, o);
  }
  GD_CHECK_EQ_INT(count, 0);

  /* bad settings */
  s.rate_hz = 0;
  GD_CHECK_EQ_INT(gd_events_stream_init(&d, &s), GD_ERR_ARG);
  s.rate_hz = 100, s.lowpass_hz = 60;
  GD_CHECK_EQ_INT(gd_events_stream_init(&d, &s), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_events_stream_init(NULL, NULL), GD_ERR_ARG);

  /* positive control of the allocation counter */
  before = n_alloc;
  static gdEvent tmp[512];
  size_t nt;
  gd_events_detect(tmp, 512, &nt, sig, N, 0, RATE, 0, NULL);
  GD_CHECK(n_alloc > before);
}

/* heel strikes refined by an accelerometer's impact: known contacts c_k, each with a Gaussian
 * impact peak at c_k + 20 ms on gravity; the "gyroscope" heel strikes are c_k − 10 ms with ±12 ms
 * jitter. The refined heel strikes must be spaced as the contacts (the impact's timing) and sit at
 * the median offset of the gyroscope's ones (its absolute timing); the other leg and the other
 * event types are untouched. */
#define NIMP 7
static void test_refine_impact(void) {
  enum { NS = 1200 };
  static double acc[3 * NS];
  const double rate = 100.0, t0 = 2.0, lag = 0.020, sig_s = 0.012;
  const double jit[NIMP] = {0.004, -0.012, 0.010, 0.0, -0.007, 0.012, -0.003};
  double c[NIMP];
  for (int k = 0; k < NIMP; k++) c[k] = t0 + 1.0 + 1.0437 * k + 0.0013 * k * k;
  for (size_t i = 0; i < NS; i++) {
    double t = t0 + (double)i / rate, a = 0;
    for (int k = 0; k < NIMP; k++) a += 15.0 * g(t, c[k] + lag, sig_s);
    acc[3 * i] = 0.3 * a, acc[3 * i + 1] = 9.81 + 0.9 * a, acc[3 * i + 2] = -0.3 * a;
  }
  gdEvent ev[4 * NIMP];
  size_t ne = 0;
  for (int k = 0; k < NIMP; k++) {
    double h = c[k] - 0.010 + jit[k];
    ev[ne++] = (gdEvent){.time = h, .index = lround((h - t0) * rate), .type = GD_EVENT_HS, .side = GD_RIGHT};
    ev[ne++] = (gdEvent){.time = h + 0.3, .index = 0, .type = GD_EVENT_HS, .side = GD_LEFT};
    ev[ne++] = (gdEvent){.time = h + 0.6, .index = 0, .type = GD_EVENT_TO, .side = GD_RIGHT};
    ev[ne++] = (gdEvent){.time = h + 0.8, .index = 0, .type = GD_EVENT_MS, .side = GD_RIGHT};
  }
  gdEvent orig[4 * NIMP];
  memcpy(orig, ev, sizeof ev);
  size_t nr = 0;
  GD_CHECK_EQ_INT(gd_events_refine_hs_impact(ev, ne, GD_RIGHT, acc, NS, t0, rate, 0.03, 0.06, &nr), GD_OK);
  GD_CHECK_EQ_INT(nr, NIMP);
  double sorted_jit[NIMP];
  memcpy(sorted_jit, jit, sizeof jit);
  for (int a = 0; a < NIMP; a++) /* the median of the jitter: the refined heel strikes' offset */
    for (int b = a + 1; b < NIMP; b++)
      if (sorted_jit[b] < sorted_jit[a]) {
        double x = sorted_jit[a];
        sorted_jit[a] = sorted_jit[b], sorted_jit[b] = x;
      }
  double offset = -0.010 + sorted_jit[NIMP / 2];
  int k = 0, others = 0;
  for (size_t e = 0; e < ne; e++) {
    if (e > 0) GD_CHECK(ev[e].time >= ev[e - 1].time);
    if (ev[e].side == GD_RIGHT && ev[e].type == GD_EVENT_HS) {
      GD_CHECK_NEAR(ev[e].time - c[k], offset, 0.001);
      GD_CHECK(labs(ev[e].index - lround((ev[e].time - t0) * rate)) == 0);
      k++;
    } else {
      int found = 0; /* every other event is still there, unchanged */
      for (size_t j = 0; j < ne; j++)
        found |= orig[j].time == ev[e].time && orig[j].type == ev[e].type && orig[j].side == ev[e].side;
      others += found;
    }
  }
  GD_CHECK_EQ_INT(k, NIMP);
  GD_CHECK_EQ_INT(others, 3 * NIMP);
  /* the gyroscope alone: spacing off by the jitter (what the refinement removes) */
  GD_CHECK(fabs((orig[4].time - orig[0].time) - (c[1] - c[0])) > 0.015);

  /* the leg's events keep their order: a right toe-off 5 ms after the second heel strike (which
   * the impact moves 12 ms later) keeps that heel strike where it was */
  {
    gdEvent e2[4 * NIMP + 1];
    memcpy(e2, orig, ne * sizeof *e2);
    double h1 = orig[4].time;
    e2[ne] = (gdEvent){.time = h1 + 0.005, .index = 0, .type = GD_EVENT_TO, .side = GD_RIGHT};
    gd_events_sort(e2, ne + 1);
    size_t nr2 = 0;
    GD_CHECK_EQ_INT(gd_events_refine_hs_impact(e2, ne + 1, GD_RIGHT, acc, NS, t0, rate, 0.03, 0.06, &nr2), GD_OK);
    int stayed = 0;
    for (size_t e = 0; e <= ne; e++) stayed |= e2[e].type == GD_EVENT_HS && e2[e].side == GD_RIGHT && e2[e].time == h1;
    GD_CHECK(stayed && nr2 == NIMP - 1);
  }

  /* errors: no accelerometer, empty window, NaN inside an impact window; no heel strike is fine */
  GD_CHECK_EQ_INT(gd_events_refine_hs_impact(ev, ne, GD_RIGHT, NULL, NS, t0, rate, 0.03, 0.06, &nr), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_events_refine_hs_impact(ev, ne, GD_RIGHT, acc, NS, t0, rate, 0.03, 0.0, &nr), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_events_refine_hs_impact(ev, ne, GD_RIGHT, acc, NS, t0, 0.0, 0.03, 0.06, &nr), GD_ERR_ARG);
  size_t inside = (size_t)lround((ev[0].time - t0) * rate) + 1;
  acc[3 * inside + 1] = NAN;
  memcpy(orig, ev, sizeof ev);
  GD_CHECK_EQ_INT(gd_events_refine_hs_impact(ev, ne, GD_RIGHT, acc, NS, t0, rate, 0.03, 0.06, &nr), GD_ERR_NONFINITE);
  GD_CHECK(memcmp(orig, ev, sizeof ev) == 0); /* no partial change */
  GD_CHECK_EQ_INT(nr, 0);
  acc[3 * inside + 1] = 9.81;
  GD_CHECK_EQ_INT(gd_events_refine_hs_impact(ev, ne, 5, acc, NS, t0, rate, 0.03, 0.06, &nr), GD_OK);
  GD_CHECK_EQ_INT(nr, 0);
}

int main(void) {
  test_offline_exact();
  test_refine_impact();
  test_offline_errors();
  test_strides_rules();
  test_swing_pairing();
  test_stream();
  return gd_test_result();
}
