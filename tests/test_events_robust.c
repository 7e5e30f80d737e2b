/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Metamorphic robustness of the shank event detector (docs/gyro.md §4.3):
 * the 19 real Marpino walks (young adults, ../shared/data/marpino-walking-young)
 * transformed into recordings with the features of older walkers — slower,
 * with a smaller range of motion, longer double support, a hesitant first and
 * last step, more sensor noise and a bias step, little standing — where the
 * mapping of the events is known, and the detector (gd_gait_analyze, shank
 * alone, thigh + shank, and thigh + shank + foot, whose toe-offs are the mean
 * of the knee's and the foot's; axes and signs found blind) scored against the
 * pressure reference computed on the transformed data (marpino_ref.h, the
 * method of test_events_marpino).
 *
 * The transformation of a trial: a monotone time warp t -> τ(t) with local
 * stretch u(t) = dτ/dt ≥ 1 (uniform for "slower"; larger in double support
 * and in the first and last steps where asked), every gyroscope axis and the
 * pressure resampled onto the warped time at the original 100 Hz, the rates
 * divided by u (the segments pass through the same angles, more slowly) and
 * multiplied by an amplitude a(t) (a smaller range of motion at the same
 * timing), then noise and a bias step added. A contact at time t of the
 * original is at τ(t) in the transformed recording: the reference computed on
 * the transformed pressure is checked against the original's reference mapped
 * through τ, so the test measures the detector, not a moved reference. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/gyro/gait.h"
#include "marpino_data.h"
#include "marpino_ref.h"
#include "test.h"

typedef struct xform {
  const char* name;
  int tier;            /* 0 plausible (all events found), 1 harder (bounded), 2 stress */
  double stretch;      /* uniform time stretch (1: none) */
  double rom;          /* amplitude of every rate (range of motion at the same timing) */
  double ds_stretch;   /* extra stretch of the double support (both feet down) inside the walk */
  double hes_stretch;  /* extra stretch of the first and the last step */
  double hes_rom;      /* extra amplitude of the first and the last step */
  double noise_dps;    /* white noise SD per axis, deg/s */
  double step_dps;     /* bias step on every axis from the middle of the walk on, deg/s */
  double stand_before; /* s of standing kept before the walk's first lift-off (0: all) */
  double stand_after;  /* s of standing kept after its final landing (0: all) */
  int half_rate;       /* 1: every IMU the detector sees at half the rate (50 Hz), as the reader gives it */
} xform;

/* tier 0: plausible older walkers, every event must be found (the checks at the end); 1: harder,
 * bounded; 2: beyond the older walkers of the issue (stress), printed and loosely bounded */
static const xform xforms[] = {
    {"as recorded (young)", 0, 1.0, 1.0, 1.0, 1.0, 1.0, 0, 0, 0, 0, 0},
    {"slower x1.2", 0, 1.2, 1.0, 1.0, 1.0, 1.0, 0, 0, 0, 0, 0},
    {"slower x1.4", 0, 1.4, 1.0, 1.0, 1.0, 1.0, 0, 0, 0, 0, 0},
    {"slower x1.6", 0, 1.6, 1.0, 1.0, 1.0, 1.0, 0, 0, 0, 0, 0},
    {"range of motion x0.75", 0, 1.0, 0.75, 1.0, 1.0, 1.0, 0, 0, 0, 0, 0},
    {"range of motion x0.6", 0, 1.0, 0.6, 1.0, 1.0, 1.0, 0, 0, 0, 0, 0},
    {"older: slower x1.4, range x0.75", 0, 1.4, 0.75, 1.0, 1.0, 1.0, 0, 0, 0, 0, 0},
    {"older + standing cut to 1 s before, 0.5 s after", 0, 1.4, 0.75, 1.0, 1.0, 1.0, 0, 0, 1.0, 0.5, 0},
    {"older + double support x1.5", 1, 1.4, 0.75, 1.5, 1.0, 1.0, 0, 0, 0, 0, 0},
    {"older + noise 3 deg/s, bias step 5 deg/s", 1, 1.4, 0.75, 1.0, 1.0, 1.0, 3.0, 5.0, 0, 0, 0},
    {"older + hesitant first/last step (x1.3 slower, x0.8 range)", 1, 1.4, 0.75, 1.0, 1.3, 0.8, 0, 0, 0, 0, 0},
    {"stress: older + double support x2", 2, 1.4, 0.75, 2.0, 1.0, 1.0, 0, 0, 0, 0, 0},
    {"stress: older + shuffling first/last step (x1.5 slower, x0.6 range)", 2, 1.4, 0.75, 1.0, 1.5, 0.6, 0, 0, 0, 0, 0},
    {"stress: x1.6, range x0.6, double support x1.5, hesitant, noise, little standing", 2, 1.6, 0.6, 1.5, 1.3, 0.8,
     3.0, 5.0, 1.0, 0.5, 0},
    {"every IMU at 50 Hz (each second sample interpolated)", 1, 1.0, 1.0, 1.0, 1.0, 1.0, 0, 0, 0, 0, 1},
    {"older + every IMU at 50 Hz", 1, 1.4, 0.75, 1.0, 1.0, 1.0, 0, 0, 0, 0, 1},
};
#define NXF (sizeof xforms / sizeof xforms[0])
#define NVAR 3 /* thigh + shank, shank only, thigh + shank + foot */
static const char* const vname[NVAR] = {"thigh + shank", "shank only", "thigh + shank + foot"};

/* deterministic Gaussian noise (xorshift64*, Box-Muller) */
static double gauss(uint64_t* s) {
  double u[2];
  for (int k = 0; k < 2; k++) {
    *s ^= *s >> 12, *s ^= *s << 25, *s ^= *s >> 27;
    u[k] = ((double)((*s * 2685821657736338717ull) >> 11) + 0.5) / 9007199254740992.0;
  }
  return sqrt(-2.0 * log(u[0])) * cos(2.0 * GD_PI * u[1]);
}

/* 1 inside [a, b) */
static double box(double t, double a, double b) { return t >= a && t < b ? 1.0 : 0.0; }

/* a 0/1 indicator x[n] smoothed by a centred moving average over w samples (ramps, not steps:
 * the rates divided by u stay continuous) */
static void smooth(double* x, size_t n, size_t w) {
  double* c = malloc((n + 1) * sizeof *c);
  c[0] = 0;
  for (size_t i = 0; i < n; i++) c[i + 1] = c[i] + x[i];
  for (size_t i = 0; i < n; i++) {
    size_t a = i > w / 2 ? i - w / 2 : 0, b = i + w / 2 + 1 < n ? i + w / 2 + 1 : n;
    x[i] = (c[b] - c[a]) / (double)(b - a);
  }
  free(c);
}

/* one transformed trial */
typedef struct warped {
  size_t n;            /* samples */
  double t0;           /* s, time of sample 0 */
  double* tau;         /* s: warped time of each kept original sample (from 0), n0 */
  size_t i0, n0;       /* the kept original samples [i0, i0 + n0) */
  double* gyro[2][GD_NSEG];
  double* foot[2];     /* the foot IMU transformed as the other segments (gyro[s][GD_FOOT]: resampled only) */
  double* press[2][2]; /* [side][heel, toe] */
} warped;

static void warped_free(warped* W) {
  free(W->tau);
  for (int s = 0; s < 2; s++) {
    for (int g = 0; g < GD_NSEG; g++) free(W->gyro[s][g]);
    free(W->foot[s]), free(W->press[s][0]), free(W->press[s][1]);
  }
  memset(W, 0, sizeof *W);
}

/* original time t (s) -> transformed time */
static double map_time(const warped* W, double t0, double rate, double t) {
  double x = (t - t0) * rate - (double)W->i0;
  if (x <= 0) return W->t0 + W->tau[0] + x / rate;
  size_t k = (size_t)x;
  if (k + 1 >= W->n0) return W->t0 + W->tau[W->n0 - 1] + (x - (double)(W->n0 - 1)) / rate;
  return W->t0 + W->tau[k] + (x - (double)k) * (W->tau[k + 1] - W->tau[k]);
}

/* the walk of a trial from its reference: first lift-off and final landing (either foot) */
static void walk_span(const footRef ref[2], double* a, double* b) {
  *a = INFINITY, *b = -INFINITY;
  for (int s = 0; s < 2; s++)
    if (ref[s].nsw >= 2) *a = fmin(*a, ref[s].lift), *b = fmax(*b, ref[s].land);
}

/* a foot on the ground at time t: before its lift-off, from each heel strike to the next toe-off at
 * 30 % of the toe's release (the threshold closest to where motion capture puts toe-off, docs/gyro.md
 * §4.2; the pressure's swing runs start later), after its final landing; where a contact event is not
 * timed, the swing run of the pressure */
static int on_ground(const footRef* R, double t, double t0, double rate) {
  if (R->nsw < 2 || t < R->lift || t >= R->land) return 1;
  for (int k = 0; k < R->nto; k++) {
    double a = isnan(R->hs[k]) ? t0 + R->sw1[k] / rate : R->hs[k];
    double b = isnan(R->to[3][k]) ? t0 + R->sw0[k + 1] / rate : R->to[3][k];
    if (t >= a && t < b) return 1;
  }
  return 0;
}

/* the first and the last step of the walk: from 0.3 s before the first lift-off (the weight
 * shift) to the first foot's first landing, and from the lift-off of the foot that lands last
 * to 0.3 s after its landing */
static double step_end(const footRef ref[2], int first, double t0, double rate) {
  int s = first ? (ref[0].lift < ref[1].lift ? 0 : 1) : (ref[0].land > ref[1].land ? 0 : 1);
  return first ? ref[s].first_land : t0 + ref[s].sw0[ref[s].nsw - 1] / rate;
}

/* an IMU at half the rate of the rows (x n×3, NULL: none), as the reader
 * gives it: each odd sample was the even one written again, and is
 * interpolated between its neighbours (the last one held) */
static void half_rate(double* x, size_t n) {
  for (size_t j = 1; x && j < n; j += 2)
    for (int a = 0; a < 3; a++)
      x[3 * j + a] = j + 1 < n ? 0.5 * (x[3 * (j - 1) + a] + x[3 * (j + 1) + a]) : x[3 * (j - 1) + a];
}

static void transform(warped* W, const xform* X, const gdGaitRecording* rec, const double* pr[2][2],
                      size_t n, const footRef ref[2], uint64_t seed) {
  memset(W, 0, sizeof *W);
  double rate = rec->in.rate_hz, t0 = rec->in.t0, wa, wb;
  walk_span(ref, &wa, &wb);
  double ia = X->stand_before > 0 ? fmax(0.0, (wa - X->stand_before - t0) * rate) : 0.0;
  double ib = X->stand_after > 0 ? fmin((double)n, (wb + X->stand_after - t0) * rate) : (double)n;
  W->i0 = (size_t)ia, W->n0 = (size_t)ib - W->i0;
  size_t n0 = W->n0, i0 = W->i0;
  double *u = malloc(n0 * sizeof *u), *amp = malloc(n0 * sizeof *amp), *ds = malloc(n0 * sizeof *ds),
         *hes = malloc(n0 * sizeof *hes);
  double first_end = step_end(ref, 1, t0, rate), last_start = step_end(ref, 0, t0, rate);
  for (size_t k = 0; k < n0; k++) {
    size_t i = i0 + k;
    double t = t0 + (double)i / rate;
    ds[k] = on_ground(&ref[0], t, t0, rate) && on_ground(&ref[1], t, t0, rate) ? box(t, wa, wb) : 0.0;
    hes[k] = box(t, wa - 0.3, first_end) + box(t, last_start, wb + 0.3);
  }
  smooth(ds, n0, (size_t)(0.1 * rate)), smooth(hes, n0, (size_t)(0.2 * rate));
  W->tau = malloc(n0 * sizeof *W->tau);
  for (size_t k = 0; k < n0; k++) {
    u[k] = X->stretch * (1.0 + (X->ds_stretch - 1.0) * ds[k]) * (1.0 + (X->hes_stretch - 1.0) * hes[k]);
    amp[k] = X->rom * (1.0 + (X->hes_rom - 1.0) * hes[k]);
    W->tau[k] = k ? W->tau[k - 1] + 0.5 * (u[k - 1] + u[k]) / rate : 0.0;
  }
  W->n = (size_t)floor(W->tau[n0 - 1] * rate) + 1;
  W->t0 = t0 + (double)i0 / rate;
  for (int s = 0; s < 2; s++) {
    for (int g = 0; g < GD_NSEG; g++)
      if (rec->in.gyro[s][g]) W->gyro[s][g] = malloc(3 * W->n * sizeof(double));
    W->foot[s] = malloc(3 * W->n * sizeof(double));
    for (int p = 0; p < 2; p++) W->press[s][p] = malloc(W->n * sizeof(double));
  }
  double t_step = map_time(W, t0, rate, 0.5 * (wa + wb)) - W->t0;
  uint64_t foot_seed = seed ^ 0xD1B54A32D192ED03ull;
  size_t k = 0;
  for (size_t j = 0; j < W->n; j++) {
    double tj = (double)j / rate;
    while (k + 2 < n0 && W->tau[k + 1] <= tj) k++;
    double f = fmin(1.0, fmax(0.0, (tj - W->tau[k]) / (W->tau[k + 1] - W->tau[k])));
    double gain = ((1 - f) * amp[k] + f * amp[k + 1]) / ((1 - f) * u[k] + f * u[k + 1]);
    double add = tj >= t_step ? X->step_dps * GD_DEG : 0.0;
    for (int s = 0; s < 2; s++) {
      for (int g = 0; g < GD_NSEG; g++) {
        const double* x = rec->in.gyro[s][g];
        if (!x) continue;
        for (int a = 0; a < 3; a++) {
          double v = (1 - f) * x[3 * (i0 + k) + a] + f * x[3 * (i0 + k + 1) + a];
          double noise = X->noise_dps > 0 ? X->noise_dps * GD_DEG * gauss(&seed) : 0.0;
          /* the reference's swing test sees the foot IMU resampled, not scaled; the detector
           * sees it transformed as the others (its noise from a stream of its own, so that the
           * other segments' noise is that of the runs without the foot) */
          W->gyro[s][g][3 * j + a] = g == GD_FOOT ? v : gain * v + noise + add;
          if (g == GD_FOOT)
            W->foot[s][3 * j + a] = gain * v + add + (X->noise_dps > 0 ? X->noise_dps * GD_DEG * gauss(&foot_seed) : 0.0);
        }
      }
      for (int p = 0; p < 2; p++)
        W->press[s][p][j] = (1 - f) * pr[s][p][i0 + k] + f * pr[s][p][i0 + k + 1];
    }
  }
  free(u), free(amp), free(ds), free(hes);
  if (X->half_rate)
    for (int s = 0; s < 2; s++) {
      half_rate(W->gyro[s][GD_THIGH], W->n), half_rate(W->gyro[s][GD_SHANK], W->n);
      half_rate(W->foot[s], W->n); /* the detector's foot; the reference's swing test keeps its own */
    }
}

/* per transformation and variant */
typedef struct result {
  stats hs, to, to30;
  double st_abs;
  int st_n;
} result;

/* the transformed reference against the original's mapped through τ: counts equal, times close */
typedef struct refcheck {
  int contacts, contacts_mapped, n;
  double sum_abs, max_abs;
} refcheck;

static void check_ref(refcheck* c, const footRef* R, const footRef* M) {
  c->contacts += R->nhs, c->contacts_mapped += M->nhs;
  if (R->nhs != M->nhs) return;
  for (int k = 0; k < R->nhs; k++) {
    double d[2] = {R->hs[k] - M->hs[k], R->to[0][k] - M->to[0][k]};
    for (int q = 0; q < 2; q++)
      if (isfinite(d[q])) c->sum_abs += fabs(d[q]), c->max_abs = fmax(c->max_abs, fabs(d[q])), c->n++;
  }
}

/* the original reference R0 mapped through the warp: the exact reference of the transformed trial */
static void map_ref(footRef* M, const footRef* R0, const warped* W, double t0, double rate) {
  *M = *R0;
  for (int k = 0; k < R0->nsw; k++) {
    M->sw0[k] = (map_time(W, t0, rate, t0 + R0->sw0[k] / rate) - W->t0) * rate;
    M->sw1[k] = (map_time(W, t0, rate, t0 + R0->sw1[k] / rate) - W->t0) * rate;
  }
  for (int k = 0; k < R0->nhs; k++) M->hs[k] = map_time(W, t0, rate, R0->hs[k]);
  for (int q = 0; q < NTHR; q++)
    for (int k = 0; k < R0->nto; k++) M->to[q][k] = map_time(W, t0, rate, R0->to[q][k]);
  M->lift = map_time(W, t0, rate, R0->lift), M->land = map_time(W, t0, rate, R0->land);
  M->first_land = map_time(W, t0, rate, R0->first_land), M->last_lift = map_time(W, t0, rate, R0->last_lift);
}

/* percentiles of a pool of values */
typedef struct pool {
  double v[4096];
  size_t n;
} pool;

static void pool_add(pool* p, double x) {
  if (p->n < sizeof p->v / sizeof p->v[0] && isfinite(x)) p->v[p->n++] = x;
}

static double pool_q(const pool* p, double q) { return p->n ? quantile(p->v, p->n, q) : NAN; }

/* score one detection of a transformed trial against its reference; S: the mean stretch, by which
 * the matching windows and the margins at the walk's ends grow (a phase offset lasts S times longer) */
static void score_trial(result* res, pool* peaks, pool* valleys, const gdGaitResult* r, const footRef R[2], double S) {
  for (int s = 0; s < 2; s++) {
    if (R[s].nsw < 2) continue;
    double mhs[MAXREF], mto[MAXREF], mto30[MAXREF];
    double term;
    score_hs(&res->hs, r, s, &R[s], 0.05 * S, 0.15 * S, 0.2 * S, mhs, &term);
    score(&res->to, r, s, GD_EVENT_TO, R[s].to[0], R[s].nto, R[s].first_land, R[s].land, 0.3 * S, mto);
    score(&res->to30, r, s, GD_EVENT_TO, R[s].to[3], R[s].nto, R[s].first_land, R[s].land, 0.3 * S, mto30);
    for (int k = 0; k < R[s].nhs && getenv("GD_ROBUST_VERBOSE"); k++) {
      if (isnan(mhs[k]) && !isnan(R[s].hs[k]))
        printf("  missed %s HS %d of %d at %.3f s\n", s ? "right" : "left", k, R[s].nhs, R[s].hs[k] - r->t0);
      if (isnan(mto[k]) && !isnan(R[s].to[0][k]))
        printf("  missed %s TO %d of %d at %.3f s\n", s ? "right" : "left", k, R[s].nto, R[s].to[0][k] - r->t0);
    }
    for (int k = 0; k + 1 < R[s].nhs; k++) {
      if (isnan(mhs[k]) || isnan(mhs[k + 1])) continue;
      res->st_abs += fabs((mhs[k + 1] - mhs[k]) - (R[s].hs[k + 1] - R[s].hs[k])), res->st_n++;
    }
    const double* w = r->w[s][GD_SHANK];
    for (size_t e = 0; e < r->nev && peaks; e++) {
      const gdEvent* ev = &r->ev[e];
      if (ev->side != s || ev->time <= R[s].lift || ev->time >= R[s].land) continue;
      if (ev->type == GD_EVENT_MS) pool_add(peaks, w[ev->index] / GD_DEG);
      if (ev->type == GD_EVENT_HS) pool_add(valleys, w[ev->index] / GD_DEG);
    }
  }
}

/* GD_ROBUST_DUMP=trial,transformation,variant: the shank rates, events and reference to stdout */
static void dump(const gdGaitResult* r, const footRef R[2], const char* trial, size_t x, int v) {
  const char* d = getenv("GD_ROBUST_DUMP");
  char want[64];
  snprintf(want, sizeof want, "%s,%zu,%d", trial, x, v);
  if (!d || strcmp(d, want)) return;
  for (int s = 0; s < 2; s++) {
    for (int k = 0; k < R[s].nhs; k++) printf("REF %d HS %.3f TO %.3f\n", s, R[s].hs[k] - r->t0, R[s].to[0][k] - r->t0);
    printf("REF %d lift %.3f first_land %.3f land %.3f\n", s, R[s].lift - r->t0, R[s].first_land - r->t0, R[s].land - r->t0);
  }
  for (size_t e = 0; e < r->nev; e++)
    printf("EV %d %s %.3f %.1f\n", r->ev[e].side, gd_events_type_str(r->ev[e].type), r->ev[e].time - r->t0,
           r->w[r->ev[e].side][GD_SHANK][r->ev[e].index] / GD_DEG);
  for (size_t i = 0; i < r->n; i++)
    printf("W %.3f %.2f %.2f\n", (double)i / r->rate_hz, r->w[0][GD_SHANK][i] / GD_DEG, r->w[1][GD_SHANK][i] / GD_DEG);
}

/* the bounds of one transformation (docs/gyro.md §4.3): tier 0 every contact found once, tier 1
 * what holds today, tier 2 no collapse; errors in proportion to the mean stretch S (a detector's
 * offset from the contact is a phase of the movement, which lasts S times longer) */
static void check_xform(const xform* X, const result res[NVAR], const refcheck* c, double S) {
  const char* nm = X->name;
  GD_CHECK_MSG(c->sum_abs / (c->n ? c->n : 1) < 0.005, "%s: the transformed pressure's reference is not the "
               "mapped one", nm);
  if (X->stretch == 1.0 && X->ds_stretch == 1.0 && X->hes_stretch == 1.0)
    GD_CHECK_MSG(c->contacts == c->contacts_mapped && c->max_abs == 0.0, "%s: reference moved", nm);
  for (int v = 0; v < NVAR; v++) {
    const result* R = &res[v];
    double hs = mean_abs(&R->hs), st = R->st_abs / (R->st_n ? R->st_n : 1), tosd = sd(&R->to);
    if (X->tier == 0 || X->half_rate) { /* at 50 Hz: every event found, the errors bounded as tier 1's */
      GD_CHECK_MSG(R->hs.missed == 0 && R->hs.extra == 0, "%s, variant %d: HS missed %d, extra %d",
                   nm, v, R->hs.missed, R->hs.extra);
      GD_CHECK_MSG(R->to.missed == 0 && R->to.extra == 0, "%s, variant %d: TO missed %d, extra %d", nm, v,
                   R->to.missed, R->to.extra);
    } else if (X->tier == 1) {
      GD_CHECK_MSG(R->hs.missed <= 2 && R->hs.extra <= 3 && R->to.missed <= 2 && R->to.extra <= 1,
                   "%s, variant %d: HS missed %d, extra %d; TO missed %d, extra %d", nm, v, R->hs.missed, R->hs.extra,
                   R->to.missed, R->to.extra);
    } else {
      GD_CHECK_MSG(R->hs.missed + R->hs.extra <= 20 && R->to.missed + R->to.extra <= 35,
                   "%s, variant %d: HS missed %d, extra %d; TO missed %d, extra %d", nm, v, R->hs.missed, R->hs.extra,
                   R->to.missed, R->to.extra);
    }
    double k = X->tier == 0 ? 1.0 : X->tier == 1 ? 1.16 : 1.5;
    GD_CHECK_MSG(hs < k * S * (v != 1 ? 0.0225 : 0.0215), "%s, variant %d: HS mean |error| %.1f ms", nm, v, 1e3 * hs);
    GD_CHECK_MSG(st < k * S * 0.0155, "%s, variant %d: stride time mean |error| %.1f ms", nm, v, 1e3 * st);
    GD_CHECK_MSG(tosd < k * S * 0.055, "%s, variant %d: TO SD %.1f ms", nm, v, 1e3 * tosd);
  }
}


int main(void) {
  if (!gd_test_data()) return GD_TEST_SKIP;
  char err[512] = "";
  gdSensorMap map;
  if (!marpino_map_checked(&map)) return gd_test_result();
  gdStatus st = GD_OK;

  static result res[NXF][NVAR];
  static refcheck rc[NXF];
  static pool peaks[NXF], valleys[NXF], strides[NXF];
  double stretch_sum[NXF] = {0};
  memset(res, 0, sizeof res);
  for (size_t tr = 0; tr < MARPINO_NTRIAL; tr++) {
    gdGaitRecording rec;
    gdTable* t = NULL;
    st = marpino_read(&map, marpino_trials[tr], &rec, &t, err, sizeof err);
    GD_CHECK_MSG(st == GD_OK, "%s", err);
    if (st != GD_OK) continue;
    size_t n = t->nrows - 1 < rec.in.n ? t->nrows - 1 : rec.in.n; /* sensor 1's last row repeats */
    const char* cols[2][2] = {{"Ext2_6", "Ext1_6"}, {"Ext2_1", "Ext1_1"}}; /* [side][heel, toe] */
    const double* pr[2][2];
    for (int s = 0; s < 2; s++)
      for (int p = 0; p < 2; p++) {
        long c = gd_table_find(t, cols[s][p]);
        GD_CHECK(c >= 0);
        pr[s][p] = c >= 0 ? t->col[c].v : NULL;
      }
    if (!pr[0][0] || !pr[0][1] || !pr[1][0] || !pr[1][1]) continue;
    double rate = rec.in.rate_hz, t0 = rec.in.t0;
    footRef ref0[2];
    for (int s = 0; s < 2; s++) foot_reference(&ref0[s], pr[s][0], pr[s][1], rec.gyro[s][GD_FOOT], n, rate, t0);

    for (size_t x = 0; x < NXF; x++) {
      warped W;
      transform(&W, &xforms[x], &rec, pr, n, ref0, 0x9E3779B97F4A7C15ull ^ (uint64_t)(tr * 131 + x));
      double S = (double)W.n / (double)W.n0;
      stretch_sum[x] += S / (double)MARPINO_NTRIAL;
      footRef R[2], P;
      for (int s = 0; s < 2; s++) {
        map_ref(&R[s], &ref0[s], &W, t0, rate);
        foot_reference(&P, W.press[s][0], W.press[s][1], W.gyro[s][GD_FOOT], W.n, rate, W.t0);
        check_ref(&rc[x], &P, &R[s]);
        for (int k = 0; k + 1 < R[s].nhs; k++) pool_add(&strides[x], R[s].hs[k + 1] - R[s].hs[k]);
      }
      for (int v = 0; v < NVAR; v++) {
        gdGaitInput in = {.n = W.n, .t0 = W.t0, .rate_hz = rate};
        for (int s = 0; s < 2; s++) {
          in.gyro[s][GD_SHANK] = W.gyro[s][GD_SHANK], in.naxes[s][GD_SHANK] = 3;
          if (v != 1) in.gyro[s][GD_THIGH] = W.gyro[s][GD_THIGH], in.naxes[s][GD_THIGH] = 3;
          if (v == 2) in.gyro[s][GD_FOOT] = W.foot[s], in.naxes[s][GD_FOOT] = 3;
        }
        gdGaitResult r;
        st = gd_gait_analyze(&r, &in, NULL);
        GD_CHECK_MSG(st == GD_OK, "%s, %s, variant %d: %s", marpino_trials[tr], xforms[x].name, v,
                     gd_status_str(st));
        if (st != GD_OK) continue;
        stats before[3] = {res[x][v].hs, res[x][v].to, res[x][v].to30};
        dump(&r, R, marpino_trials[tr], x, v);
        score_trial(&res[x][v], v == 1 ? &peaks[x] : NULL, &valleys[x], &r, R, S);
        if (getenv("GD_ROBUST_VERBOSE") &&
            (res[x][v].hs.missed + res[x][v].hs.extra + res[x][v].to.missed + res[x][v].to.extra >
             before[0].missed + before[0].extra + before[1].missed + before[1].extra))
          printf("%s: %s, %s: HS missed %d extra %d, TO missed %d extra %d\n", marpino_trials[tr],
                 xforms[x].name, vname[v], res[x][v].hs.missed - before[0].missed,
                 res[x][v].hs.extra - before[0].extra, res[x][v].to.missed - before[1].missed,
                 res[x][v].to.extra - before[1].extra);
        gd_gait_free(&r);
      }
      warped_free(&W);
    }
    gd_table_free(t);
    gd_gait_recording_free(&rec);
  }

  for (size_t x = 0; x < NXF; x++) {
    const refcheck* c = &rc[x];
    printf("%s (mean stretch %.2f):\n", xforms[x].name, stretch_sum[x]);
    printf("  reference on the transformed pressure: %d contacts (%d mapped from the original), "
           "HS/TO %.1f ms mean |difference| from the mapped times (largest %.1f ms); stride time "
           "p10-p90 %.2f-%.2f s; shank swing peak p10-p90 %.0f-%.0f deg/s, at heel strike %.0f-%.0f deg/s\n",
           c->contacts, c->contacts_mapped, 1e3 * c->sum_abs / (c->n ? c->n : 1), 1e3 * c->max_abs,
           pool_q(&strides[x], 0.1), pool_q(&strides[x], 0.9), pool_q(&peaks[x], 0.1), pool_q(&peaks[x], 0.9),
           pool_q(&valleys[x], 0.1), pool_q(&valleys[x], 0.9));
    for (int v = 0; v < NVAR; v++) {
      const result* R = &res[x][v];
      printf("  %s:\n", vname[v]);
      print_stats("    ", "HS", &R->hs);
      print_stats("    ", "TO (10 % release)", &R->to);
      print_stats("    ", "TO (30 % release)", &R->to30);
      printf("    stride time: n %d, mean |error| %.1f ms\n", R->st_n, 1e3 * R->st_abs / (R->st_n ? R->st_n : 1));
    }
    check_xform(&xforms[x], res[x], c, stretch_sum[x]);
    /* with the foot: the thigh + shank heel strikes exactly; the toe-offs, the mean of the knee's and
     * the foot's, found as often and closer to the 30 % release (today 2.9-7.5 ms lower SD) */
    const result *K = &res[x][0], *F = &res[x][2];
    GD_CHECK_MSG(F->hs.n == K->hs.n && F->hs.sum == K->hs.sum && F->hs.missed == K->hs.missed &&
                 F->hs.extra == K->hs.extra, "%s: heel strikes with the foot differ", xforms[x].name);
    GD_CHECK_MSG(F->to30.missed == K->to30.missed && F->to30.extra == K->to30.extra &&
                 F->to.missed == K->to.missed && F->to.extra == K->to.extra &&
                 sd(&F->to30) < sd(&K->to30) - 0.002, "%s: TO (30 %%) with the foot SD %.1f ms, without %.1f ms",
                 xforms[x].name, 1e3 * sd(&F->to30), 1e3 * sd(&K->to30));
  }
  /* amplitude invariance: with the thresholds in proportion to the walker's own swing, a smaller
   * range of motion at the same timing finds the same heel strikes */
  static const size_t same[][2] = {{4, 5}, {2, 6}}; /* x0.75 = x0.6; slower x1.4 = older */
  for (size_t k = 0; k < sizeof same / sizeof same[0]; k++) {
    const stats *a = &res[same[k][0]][1].hs, *b = &res[same[k][1]][1].hs;
    GD_CHECK_MSG(a->missed == b->missed && a->extra == b->extra && fabs(mean_abs(a) - mean_abs(b)) < 0.001,
                 "%s vs %s: HS mean |error| %.1f vs %.1f ms", xforms[same[k][0]].name, xforms[same[k][1]].name,
                 1e3 * mean_abs(a), 1e3 * mean_abs(b));
  }
  return gd_test_result();
}
