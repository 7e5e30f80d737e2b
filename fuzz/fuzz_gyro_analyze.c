/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the whole gyroscope analysis of one recording made in
 * memory from the input bytes — gd_gait_analyze (axes, bias, events,
 * strides, bouts, turns, temporal parameters), gd_spatial_compute where a leg
 * has thigh and shank, and the streaming detector over each projected shank
 * rate.
 *
 * Input layout (all multi-byte values little-endian):
 *   byte 0   rate: 20 + 480·b/255 Hz; an odd b puts each leg's event sensor on
 *            the foot instead of the shank (its thigh, if any, then has no shank)
 *   byte 1   bits 0-1 legs (0, 3: both; 1 left; 2 right), bit 2 left thigh,
 *            bit 3 right thigh, bits 4-5 axes per sensor (0: 3), bit 6 axis
 *            given, bit 7 flip the given axis
 *   byte 2   bits 0-1 given axis (3: z), bit 2 no knee-hinge refinement,
 *            bits 3-4 stride-length method (auto, chord, fk, both), bit 5
 *            human settings (rocker), bit 6 t0 = 1000 s (else 0), bit 7 one
 *            non-finite sample (NaN, or +Inf when the repeat byte is odd)
 *   byte 3   bits 0-6: the sample block is repeated 1 + b times (a short input
 *            makes a long, periodic recording), at most GD_FUZZ_MAX_N samples;
 *            bit 7: each leg has both a shank and a foot sensor, its events from
 *            the foot when byte 0 is odd (gdGaitSettings.events_from), else
 *            from the shank
 *   then     samples: per sample, per sensor (left thigh, left shank, left foot,
 *            right thigh, right shank, right foot; present ones only), per axis
 *            present, an int16 scaled to ±1000 deg/s.
 * Properties: a refusal has a status text and leaves the result zeroed
 * (ASan reports anything left allocated); GD_ERR_ARG only for a recording
 * shorter than 2 s, GD_ERR_NONFINITE only for a non-finite sample; a result
 * keeps the invariants of gait.h/events.h/temporal.h/spatial.h and is the
 * same when computed twice.
 *
 * Seeds: with GD_FUZZ_WRITE_SEEDS=DIR the binary writes inputs made from the
 * synthetic walker (synth.h) to DIR and exits (fuzz/run_fuzz.sh). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_common.h"
#include "gaitdyn/core/events_stream.h"
#include "gaitdyn/gyro/events.h"
#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_read.h"
#include "gaitdyn/gyro/spatial.h"
#include "gaitdyn/gyro/zupt.h"
#include "gaitdyn/gyro/synth.h"

#define GD_FUZZ_MAX_N 20000
#define GD_FUZZ_FULL_SCALE (1000.0 * 3.14159265358979323846 / 180.0) /* rad/s of int16 32767 */
#define GD_FUZZ_LT 0.43
#define GD_FUZZ_LS 0.43

/* one decoded recording */
typedef struct {
  gdGaitInput in;
  double* buf[2][GD_NSEG];
  int nonfinite; /* a NaN or Inf was put in */
  int hinge, method, human;
  int events_from; /* gdGaitSettings.events_from */
} FuzzRec;

static void rec_free(FuzzRec* f) {
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) free(f->buf[s][g]);
  memset(f, 0, sizeof *f);
}

/* decode; 0 when the input is too short to describe a recording */
static int decode(FuzzRec* f, const uint8_t* d, size_t size) {
  memset(f, 0, sizeof *f);
  if (size < 4) return 0;
  gdGaitInput* in = &f->in;
  in->rate_hz = 20.0 + 480.0 * d[0] / 255.0;
  int legs = d[1] & 3;
  if (legs == 0) legs = 3;
  int naxes = (d[1] >> 4) & 3;
  if (naxes == 0) naxes = 3;
  int ev = d[0] & 1 ? GD_FOOT : GD_SHANK; /* the event sensor of each leg */
  int both = d[3] >> 7;                    /* and the other one too */
  f->events_from = both ? ev : GD_SHANK;
  int present[2][GD_NSEG] = {{0}};
  present[0][GD_THIGH] = (legs & 1) && (d[1] & 4), present[0][ev] = legs & 1;
  present[1][GD_THIGH] = (legs & 2) && (d[1] & 8), present[1][ev] = (legs & 2) != 0;
  for (int s = 0; s < 2 && both; s++) present[s][GD_SHANK] = present[s][GD_FOOT] = present[s][ev];
  in->axis_given = (d[1] >> 6) & 1;
  int ax = d[2] & 3;
  if (ax == 3) ax = 2;
  if (in->axis_given) in->axis[ax] = (d[1] & 128) ? -1.0 : 1.0;
  f->hinge = !((d[2] >> 2) & 1);
  f->method = (d[2] >> 3) & 3;
  f->human = (d[2] >> 5) & 1;
  in->t0 = (d[2] & 64) ? 1000.0 : 0.0;
  int nsens = 0;
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) nsens += present[s][g];
  size_t row = (size_t)nsens * (size_t)naxes * 2;
  size_t nblock = (size_t)(size - 4) / row;
  if (nblock == 0) return 0;
  size_t reps = (size_t)(d[3] & 127) + 1, n = nblock * reps;
  if (n > GD_FUZZ_MAX_N) n = GD_FUZZ_MAX_N;
  in->n = n;
  const uint8_t* p = d + 4;
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      if (!present[s][g]) continue;
      f->buf[s][g] = calloc(3 * n, sizeof(double));
      GD_FUZZ_REQUIRE(f->buf[s][g] != NULL);
      in->gyro[s][g] = f->buf[s][g];
      in->naxes[s][g] = naxes;
    }
  /* sensor slot within a row: the present sensors in [s][g] order */
  int slot = 0;
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      if (!present[s][g]) continue;
      for (size_t i = 0; i < n; i++) {
        const uint8_t* q = p + (i % nblock) * row + (size_t)slot * (size_t)naxes * 2;
        for (int k = 0; k < naxes; k++) {
          int16_t v = (int16_t)(uint16_t)(q[2 * k] | (q[2 * k + 1] << 8));
          f->buf[s][g][3 * i + (size_t)k] = v / 32767.0 * GD_FUZZ_FULL_SCALE;
        }
      }
      slot++;
    }
  if (d[2] & 128) { /* one non-finite sample in the first present sensor */
    for (int s = 0; s < 2 && !f->nonfinite; s++)
      for (int g = 0; g < GD_NSEG && !f->nonfinite; g++)
        if (f->buf[s][g]) {
          f->buf[s][g][3 * ((size_t)d[3] * 97 % n)] = (d[3] & 1) ? INFINITY : NAN;
          f->nonfinite = 1;
        }
  }
  return 1;
}

static int same_d(const double* a, const double* b, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (!gd_fuzz_same(a[i], b[i])) return 0;
  return 1;
}

/* a result is the same as another (bitwise, NaN equal to NaN) */
static void check_same(const gdGaitResult* a, const gdGaitResult* b) {
  GD_FUZZ_REQUIRE(a->n == b->n && a->nev == b->nev && a->nst == b->nst && a->nbout == b->nbout);
  GD_FUZZ_REQUIRE(a->n_turn == b->n_turn && a->still_s == b->still_s);
  GD_FUZZ_REQUIRE(a->event_segment[0] == b->event_segment[0] && a->event_segment[1] == b->event_segment[1]);
  GD_FUZZ_REQUIRE(a->toe_off_marker[0] == b->toe_off_marker[0] && a->toe_off_marker[1] == b->toe_off_marker[1]);
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      const gdGaitSensor *x = &a->sensor[s][g], *y = &b->sensor[s][g];
      GD_FUZZ_REQUIRE(x->present == y->present && x->bias_method == y->bias_method && x->n_still == y->n_still);
      GD_FUZZ_REQUIRE(same_d(x->axis.axis, y->axis.axis, 3) && same_d(x->bias, y->bias, 3));
      GD_FUZZ_REQUIRE(x->axis.method == y->axis.method && x->axis.sign_method == y->axis.sign_method);
      GD_FUZZ_REQUIRE(gd_fuzz_same(x->sign_score, y->sign_score) && gd_fuzz_same(x->axis.explained, y->axis.explained));
      GD_FUZZ_REQUIRE(!a->w[s][g] == !b->w[s][g]);
      if (a->w[s][g]) GD_FUZZ_REQUIRE(same_d(a->w[s][g], b->w[s][g], a->n));
    }
  for (size_t i = 0; i < a->nev; i++)
    GD_FUZZ_REQUIRE(a->ev[i].time == b->ev[i].time && a->ev[i].index == b->ev[i].index &&
                    a->ev[i].type == b->ev[i].type && a->ev[i].side == b->ev[i].side);
  for (size_t j = 0; j < a->nst; j++) {
    const gdStride *x = &a->st[j], *y = &b->st[j];
    GD_FUZZ_REQUIRE(x->side == y->side && x->hs == y->hs && x->to == y->to && x->ms == y->ms &&
                    x->next_hs == y->next_hs && x->bout == y->bout && x->flags == y->flags);
    GD_FUZZ_REQUIRE(x->hs_time == y->hs_time && x->to_time == y->to_time && x->ms_time == y->ms_time &&
                    x->next_hs_time == y->next_hs_time);
    GD_FUZZ_REQUIRE(gd_fuzz_same(a->net_rot[j], b->net_rot[j]));
    GD_FUZZ_REQUIRE(memcmp(&a->tp[j], &b->tp[j], sizeof a->tp[j]) == 0 ||
                    (same_d(&a->tp[j].hs_time, &b->tp[j].hs_time, 10) && a->tp[j].side == b->tp[j].side));
  }
}

/* is there an event (side, type) at exactly time t? */
static int has_event(const gdGaitResult* r, int side, gdEventType type, double t) {
  for (size_t i = 0; i < r->nev; i++)
    if (r->ev[i].side == side && r->ev[i].type == type && r->ev[i].time == t) return 1;
  return 0;
}

static void check_result(const gdGaitResult* r, const FuzzRec* f) {
  const gdGaitInput* in = &f->in;
  const double max_stride = gd_temporal_default_settings.max_stride_time;
  double dt = 1.0 / in->rate_hz, tend = in->t0 + (double)(in->n - 1) * dt;
  GD_FUZZ_REQUIRE(r->n == in->n && r->t0 == in->t0 && r->rate_hz == in->rate_hz);
  GD_FUZZ_REQUIRE(r->nev > 0 && r->ev);
  GD_FUZZ_REQUIRE(isfinite(r->still_s) && r->still_s >= 0 && r->still_s <= (double)in->n * dt + 1e-9);
  /* sensors: present as given (a thigh only with its shank); a leg with a
   * shank or a foot has unit axes, finite bias and rates, and its events
   * from the shank if it has one (from the foot first with events_from
   * GD_FOOT) */
  for (int s = 0; s < 2; s++) {
    int sh = in->gyro[s][GD_SHANK] != NULL, ft = in->gyro[s][GD_FOOT] != NULL, leg = sh || ft;
    int first = f->events_from == GD_FOOT ? ft : sh;
    int want = !leg ? 0 : first ? f->events_from : f->events_from == GD_FOOT ? GD_SHANK : GD_FOOT;
    GD_FUZZ_REQUIRE(r->event_segment[s] == want);
    /* what timed the toe-offs (the defaults: the knee with a thigh, the foot with a foot, both averaged) */
    int th = r->w[s][GD_THIGH] != NULL, fw = r->w[s][GD_FOOT] != NULL;
    int tom = !want ? GD_TO_MARKER_NONE
              : want == GD_FOOT ? GD_TO_MARKER_FOOT_RULES
              : th && fw ? GD_TO_MARKER_KNEE_FOOT
              : th ? GD_TO_MARKER_KNEE
              : fw ? GD_TO_MARKER_FOOT
                   : GD_TO_MARKER_VALLEY;
    GD_FUZZ_REQUIRE(r->toe_off_marker[s] == tom);
    for (int g = 0; g < GD_NSEG; g++) {
      const gdGaitSensor* G = &r->sensor[s][g];
      int here = in->gyro[s][g] != NULL && leg && (g != GD_THIGH || in->gyro[s][GD_SHANK]);
      GD_FUZZ_REQUIRE(G->present == here);
      GD_FUZZ_REQUIRE(!r->w[s][g] == !here);
      if (!here) continue;
      const double* a = G->axis.axis;
      double nrm = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
      if (!(fabs(nrm - 1.0) < 1e-9)) fprintf(stderr, "axis [%d][%d] = %g %g %g\n", s, g, a[0], a[1], a[2]);
      GD_FUZZ_REQUIRE(fabs(nrm - 1.0) < 1e-9);
      if (in->axis_given) GD_FUZZ_REQUIRE(memcmp(a, in->axis, sizeof in->axis) == 0);
      for (int k = 0; k < 3; k++) GD_FUZZ_REQUIRE(isfinite(G->bias[k]));
      GD_FUZZ_REQUIRE(G->bias_method == GD_BIAS_STATIONARY || G->bias_method == GD_BIAS_PERIODIC ||
                      G->bias_method == GD_BIAS_MEDIAN);
      GD_FUZZ_REQUIRE(G->n_still <= in->n);
      /* the sagittal rate is the sensor's rate less its bias on its axis, every sample filled */
      const double *x = in->gyro[s][g], *b = G->bias;
      for (size_t i = 0; i < in->n; i++) {
        double p = a[0] * (x[3 * i] - b[0]) + a[1] * (x[3 * i + 1] - b[1]) + a[2] * (x[3 * i + 2] - b[2]);
        GD_FUZZ_REQUIRE(isfinite(r->w[s][g][i]) && fabs(r->w[s][g][i] - p) <= 1e-9 * (1.0 + fabs(p)));
      }
    }
  }
  /* events: valid, inside the signal (sub-sample: half a sample beyond), time order overall */
  for (size_t i = 0; i < r->nev; i++) {
    const gdEvent* e = &r->ev[i];
    GD_FUZZ_REQUIRE(e->side == GD_LEFT || e->side == GD_RIGHT);
    GD_FUZZ_REQUIRE(in->gyro[e->side][GD_SHANK] != NULL || in->gyro[e->side][GD_FOOT] != NULL);
    GD_FUZZ_REQUIRE(e->type == GD_EVENT_HS || e->type == GD_EVENT_TO || e->type == GD_EVENT_MS);
    GD_FUZZ_REQUIRE(isfinite(e->time) && e->time >= in->t0 - dt && e->time <= tend + dt);
    GD_FUZZ_REQUIRE(e->index >= 0 && (size_t)e->index < in->n);
    if (!(fabs(e->time - (in->t0 + (double)e->index * dt)) <= 0.5 * dt + 1e-9 * (1 + fabs(in->t0))))
      fprintf(stderr, "event %zu %s side %d time %.9g index %ld (t %.9g), dt %g\n", i, gd_events_type_str(e->type),
              e->side, e->time, e->index, in->t0 + (double)e->index * dt, dt);
    /* the index is the nearest sample (events.h) */
    GD_FUZZ_REQUIRE(fabs(e->time - (in->t0 + (double)e->index * dt)) <= 0.5 * dt + 1e-9 * (1 + fabs(in->t0)));
    if (i > 0) {
      if (!(e->time >= r->ev[i - 1].time))
        fprintf(stderr, "event %zu at %.9g after %.9g\n", i, e->time, r->ev[i - 1].time);
      GD_FUZZ_REQUIRE(e->time >= r->ev[i - 1].time);
    }
  }
  /* strides: left first, each side in time order, HS < TO < MS < next HS, within the limit */
  size_t turns = 0;
  for (size_t j = 0; j < r->nst; j++) {
    const gdStride* x = &r->st[j];
    GD_FUZZ_REQUIRE(x->side == GD_LEFT || x->side == GD_RIGHT);
    if (j > 0) {
      const gdStride* p = &r->st[j - 1];
      GD_FUZZ_REQUIRE(p->side < x->side || (p->side == x->side && p->hs_time < x->hs_time));
      if (p->side == x->side) GD_FUZZ_REQUIRE(p->next_hs_time <= x->hs_time);
    }
    if (!(x->hs_time < x->to_time && x->to_time < x->ms_time && x->ms_time < x->next_hs_time))
      fprintf(stderr, "stride %zu: %.9g %.9g %.9g %.9g\n", j, x->hs_time, x->to_time, x->ms_time, x->next_hs_time);
    GD_FUZZ_REQUIRE(x->hs_time < x->to_time && x->to_time < x->ms_time && x->ms_time < x->next_hs_time);
    GD_FUZZ_REQUIRE(x->hs <= x->to && x->to <= x->ms && x->ms <= x->next_hs);
    GD_FUZZ_REQUIRE(x->next_hs_time - x->hs_time <= max_stride);
    GD_FUZZ_REQUIRE(has_event(r, x->side, GD_EVENT_HS, x->hs_time) && has_event(r, x->side, GD_EVENT_TO, x->to_time) &&
                    has_event(r, x->side, GD_EVENT_MS, x->ms_time) &&
                    has_event(r, x->side, GD_EVENT_HS, x->next_hs_time));
    GD_FUZZ_REQUIRE(x->bout >= 0 && x->bout < r->nbout);
    turns += (x->flags & GD_STRIDE_TURN) != 0;
    /* net rotation: NaN without a 3-axis shank or foot */
    if (in->naxes[x->side][GD_SHANK] < 3 && in->naxes[x->side][GD_FOOT] < 3)
      GD_FUZZ_REQUIRE(isnan(r->net_rot[j]) && !(x->flags & GD_STRIDE_TURN));
    else GD_FUZZ_REQUIRE(isfinite(r->net_rot[j]) && r->net_rot[j] >= 0);
    /* temporal parameters */
    const gdTemporal* t = &r->tp[j];
    double T = x->next_hs_time - x->hs_time;
    GD_FUZZ_REQUIRE(t->side == x->side && t->hs_time == x->hs_time && t->stride_time == T);
    GD_FUZZ_REQUIRE(t->bout == x->bout && t->flags == x->flags);
    GD_FUZZ_REQUIRE(t->stance > 0 && t->swing > 0 && fabs(t->stance + t->swing - T) <= 1e-9 * (1 + T));
    GD_FUZZ_REQUIRE(t->stance_pct > 0 && t->stance_pct < 100 && t->swing_pct > 0 && t->swing_pct < 100);
    GD_FUZZ_REQUIRE(fabs(t->stance_pct + t->swing_pct - 100) < 1e-9);
    GD_FUZZ_REQUIRE(isfinite(t->cadence) && t->cadence >= 120.0 / max_stride);
    GD_FUZZ_REQUIRE(isnan(t->step_time) || (t->step_time > 0 && t->step_time < T));
    GD_FUZZ_REQUIRE(gd_fuzz_same(t->double_support, t->double_support_pct * T / 100) ||
                    fabs(t->double_support - t->double_support_pct * T / 100) < 1e-9);
    GD_FUZZ_REQUIRE(isnan(t->double_support) || (t->double_support > 0 && t->double_support < t->stance));
  }
  GD_FUZZ_REQUIRE(turns == r->n_turn);
  GD_FUZZ_REQUIRE(r->nbout >= 0 && (r->nst == 0 || r->nbout >= 1));
}

/* stride length where a leg has thigh and shank */
static void check_spatial(const gdGaitResult* r, const FuzzRec* f) {
  int legs = 0;
  for (int s = 0; s < 2; s++) legs += r->w[s][GD_THIGH] != NULL;
  if (!legs || r->nst == 0) return;
  gdSpatialSettings ss = f->human ? gd_spatial_human_settings : gd_spatial_default_settings;
  ss.method = (gdStrideMethod)f->method;
  gdSpatialInput si;
  memset(&si, 0, sizeof si);
  for (int s = 0; s < 2; s++) {
    si.thigh_rate[s] = r->w[s][GD_THIGH];
    si.shank_rate[s] = r->w[s][GD_SHANK];
    si.thigh_length[s] = GD_FUZZ_LT, si.shank_length[s] = GD_FUZZ_LS;
  }
  si.n = r->n, si.t0 = r->t0, si.rate_hz = r->rate_hz;
  gdSpatial* sp = calloc(r->nst, sizeof *sp);
  gdSpatial* sp2 = calloc(r->nst, sizeof *sp2);
  GD_FUZZ_REQUIRE(sp && sp2);
  gdStatus st = gd_spatial_compute(sp, r->st, r->nst, &si, &ss);
  if (st != GD_OK) fprintf(stderr, "gd_spatial_compute: %s\n", gd_status_str(st));
  GD_FUZZ_REQUIRE(st == GD_OK);
  GD_FUZZ_REQUIRE(gd_spatial_compute(sp2, r->st, r->nst, &si, &ss) == GD_OK);
  for (size_t j = 0; j < r->nst; j++) {
    const gdSpatial* x = &sp[j];
    const gdStride* y = &r->st[j];
    GD_FUZZ_REQUIRE(memcmp(x, &sp2[j], sizeof *x) == 0 ||
                    (same_d(&x->stride_time, &sp2[j].stride_time, 3) && x->method == sp2[j].method &&
                     same_d(&x->length_chord, &sp2[j].length_chord, 15)));
    GD_FUZZ_REQUIRE(x->side == y->side);
    double L[5] = {x->stride_length, x->velocity, x->length_chord, x->length_fk, x->length_both};
    for (int k = 0; k < 5; k++) GD_FUZZ_REQUIRE(isnan(L[k]) || isfinite(L[k]));
    if (!r->w[y->side][GD_THIGH]) { /* the leg lacks its thigh: NaN */
      GD_FUZZ_REQUIRE(isnan(x->stride_length) && isnan(x->length_chord));
      continue;
    }
    /* measured leg, stride within max_stride_time: the chord form always exists */
    GD_FUZZ_REQUIRE(fabs(x->stride_time - (y->next_hs_time - y->hs_time)) < 1e-12);
    /* documented NaN: longer than max_stride_time, or leaving the signal */
    double tend = r->t0 + (double)(r->n - 1) / r->rate_hz;
    if (!(x->stride_time <= ss.max_stride_time) || y->hs_time < r->t0 || y->next_hs_time > tend) continue;
    if (!isfinite(x->length_chord)) fprintf(stderr, "stride %zu: chord %g\n", j, x->length_chord);
    GD_FUZZ_REQUIRE(isfinite(x->length_chord) && x->length_chord >= 0);
    GD_FUZZ_REQUIRE(x->length_chord <= 2 * 2 * (GD_FUZZ_LT + GD_FUZZ_LS) + 1e-9); /* chords: <= 2L each, 2 phases */
    GD_FUZZ_REQUIRE(x->method != GD_STRIDE_AUTO);
    if (ss.method != GD_STRIDE_AUTO) GD_FUZZ_REQUIRE(x->method == ss.method);
    double want = x->method == GD_STRIDE_CHORD ? x->length_chord
                  : x->method == GD_STRIDE_FK  ? x->length_fk
                                               : x->length_both;
    GD_FUZZ_REQUIRE(gd_fuzz_same(x->stride_length, want));
    if (isfinite(x->stride_length)) GD_FUZZ_REQUIRE(isfinite(x->velocity));
  }
  free(sp);
  free(sp2);
}

/* legs with a foot and no thigh: stride length by zero-velocity updates with an
 * accelerometer made from the same samples (the gyroscope's axes turned, plus gravity on z):
 * finite or NaN lengths, never negative; a heading change within ±π */
static void check_zupt(const gdGaitResult* r, const FuzzRec* f) {
  gdGaitRecording rec;
  memset(&rec, 0, sizeof rec);
  rec.in = f->in;
  const gdGaitInput* in = &f->in;
  for (int s = 0; s < 2; s++) {
    if (!in->gyro[s][GD_FOOT] || in->naxes[s][GD_FOOT] != 3) continue;
    double* acc = rec.acc[s][GD_FOOT] = malloc(3 * in->n * sizeof(double));
    GD_FUZZ_REQUIRE(acc != NULL);
    for (size_t i = 0; i < in->n; i++) {
      const double* g = in->gyro[s][GD_FOOT] + 3 * i;
      acc[3 * i] = 3.0 * g[1], acc[3 * i + 1] = 3.0 * g[2], acc[3 * i + 2] = 9.81 + 3.0 * g[0];
    }
    rec.acc_naxes[s][GD_FOOT] = 3;
  }
  gdSpatial* sp = malloc((r->nst + 1) * sizeof *sp);
  GD_FUZZ_REQUIRE(sp != NULL);
  gd_spatial_init(sp, r->st, r->nst);
  size_t cnt = 0;
  GD_FUZZ_REQUIRE(gd_zupt_gait(sp, &cnt, r, &rec, NULL) == GD_OK);
  size_t finite = 0;
  for (size_t j = 0; j < r->nst; j++) {
    /* zupt.h: every leg without a thigh with a 3-axis foot IMU, whichever sensor timed it */
    int side = r->st[j].side, foot_leg = rec.acc[side][GD_FOOT] && r->w[side][GD_FOOT] && !r->w[side][GD_THIGH];
    double L = sp[j].stride_length, v = sp[j].velocity;
    if (!foot_leg) GD_FUZZ_REQUIRE(isnan(L) && isnan(v)); /* untouched */
    else GD_FUZZ_REQUIRE(isnan(L) || (L >= 0 && isfinite(L) && v >= 0));
    GD_FUZZ_REQUIRE(sp[j].side == side && isnan(sp[j].length_chord));
    finite += foot_leg && isfinite(L);
  }
  GD_FUZZ_REQUIRE(finite == cnt);
  free(sp), free(rec.acc[0][GD_FOOT]), free(rec.acc[1][GD_FOOT]);
}

/* the streaming detector over each projected shank (or foot) rate */
static void check_stream(const gdGaitResult* r, int nonfinite_at) {
  for (int s = 0; s < 2; s++) {
    int foot = r->event_segment[s] == GD_FOOT;
    const double* w = foot ? r->w[s][GD_FOOT] : r->w[s][GD_SHANK];
    if (!w) continue;
    gdEventStreamSettings es = foot ? gd_events_stream_foot_settings : gd_events_stream_default_settings;
    es.rate_hz = r->rate_hz;
    if (!(es.lowpass_hz < 0.45 * es.rate_hz)) {
      gdEventStream d0;
      GD_FUZZ_REQUIRE(gd_events_stream_init(&d0, &es) == GD_ERR_ARG);
      es.lowpass_hz = 0.4 * es.rate_hz;
    }
    gdEventStream d;
    GD_FUZZ_REQUIRE(gd_events_stream_init(&d, &es) == GD_OK);
    double maxd[3];
    for (int k = 0; k < 3; k++) maxd[k] = gd_events_stream_max_delay(&d, (gdEventType)k);
    for (size_t i = 0; i < r->n; i++) {
      gdEvent out[3];
      double x = (long)i == nonfinite_at ? NAN : w[i];
      int m = gd_events_stream_step(&d, x, out);
      GD_FUZZ_REQUIRE(m >= 0 && m <= 3);
      double now = (double)i / r->rate_hz;
      for (int k = 0; k < m; k++) {
        const gdEvent* e = &out[k];
        GD_FUZZ_REQUIRE(e->type == GD_EVENT_HS || e->type == GD_EVENT_TO || e->type == GD_EVENT_MS);
        if (!(isfinite(e->time) && e->time <= now + 1e-9 && now - e->time <= maxd[e->type] + 1e-9))
          fprintf(stderr, "stream %s at %.9g reported at %.9g (max delay %g)\n", gd_events_type_str(e->type), e->time,
                  now, maxd[e->type]);
        GD_FUZZ_REQUIRE(isfinite(e->time));
        GD_FUZZ_REQUIRE(e->time <= now + 1e-9);
        GD_FUZZ_REQUIRE(now - e->time <= maxd[e->type] + 1e-9);
      }
    }
  }
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzRec f;
  if (!decode(&f, data, size)) {
    rec_free(&f);
    return 0;
  }
  gdGaitSettings gs = gd_gait_default_settings;
  gs.hinge = f.hinge;
  gs.events_from = f.events_from;
  gdGaitResult r, r2;
  memset(&r, 0xA5, sizeof r); /* overwritten whatever it held */
  gdStatus st = gd_gait_analyze(&r, &f.in, &gs);
#ifdef GD_FUZZ_VERBOSE
  fprintf(stderr, "n %zu at %g Hz: %s, %zu events, %zu strides\n", f.in.n, f.in.rate_hz, gd_status_str(st),
          st == GD_OK ? r.nev : 0, st == GD_OK ? r.nst : 0);
#endif
  if (st != GD_OK) {
    static const gdGaitResult zero;
    const char* msg = gd_status_str(st);
    GD_FUZZ_REQUIRE(msg && msg[0]);
    GD_FUZZ_REQUIRE(memcmp(&r, &zero, sizeof zero) == 0);
    if (st == GD_ERR_ARG) GD_FUZZ_REQUIRE((double)f.in.n < 2.0 * f.in.rate_hz);
    if (st == GD_ERR_NONFINITE) GD_FUZZ_REQUIRE(f.nonfinite);
    if (st != GD_ERR_ARG && st != GD_ERR_NONFINITE && st != GD_ERR_NODATA)
      fprintf(stderr, "gd_gait_analyze: unexpected %s\n", msg);
    GD_FUZZ_REQUIRE(st == GD_ERR_ARG || st == GD_ERR_NONFINITE || st == GD_ERR_NODATA);
    rec_free(&f);
    return 0;
  }
  GD_FUZZ_REQUIRE(!f.nonfinite);
  check_result(&r, &f);
  memset(&r2, 0x5A, sizeof r2);
  GD_FUZZ_REQUIRE(gd_gait_analyze(&r2, &f.in, &gs) == GD_OK);
  check_same(&r, &r2);
  gd_gait_free(&r2);
  check_spatial(&r, &f);
  check_zupt(&r, &f);
  /* the streaming detector holds a non-finite sample: one NaN when the repeat byte is a multiple of 7 */
  check_stream(&r, data[3] % 7 == 0 ? (long)((size_t)data[3] * 31 % r.n) : -1);
  gd_gait_free(&r);
  rec_free(&f);
  return 0;
}

/* ------------------------------------------------------------------------ */
/* seeds from the synthetic walker */

static void put16(FILE* o, double w) {
  double v = w / GD_FUZZ_FULL_SCALE * 32767.0;
  v = v > 32767 ? 32767 : v < -32767 ? -32767 : v;
  int16_t q = (int16_t)lround(v);
  uint16_t u = (uint16_t)q;
  fputc(u & 255, o);
  fputc(u >> 8, o);
}

/* one seed: rate byte (odd: the shank rates go in as foot sensors), layout,
 * options, repeat 0; all four sensors, naxes axes. foot 2: each leg's shank
 * rates go in as its shank and, again, as its foot (byte 3 bit 7), the events
 * from the shank */
static void write_seed(const char* dir, const char* name, const gdSynthSettings* ss, int naxes, uint8_t b2,
                       int foot) {
  gdSynthTrial tr;
  if (gd_synth_walk(&tr, ss) != GD_OK) return;
  char path[4096];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE* o = fopen(path, "wb");
  if (o) {
    double b0 = (ss->rate_hz - 20.0) * 255.0 / 480.0;
    fputc(((int)lround(b0) & ~1) | (foot == 1 ? 1 : 0), o);
    fputc(3 | 4 | 8 | ((naxes & 3) << 4), o);
    fputc(b2, o);
    fputc(foot == 2 ? 128 : 0, o);
    size_t n = tr.n < 2400 ? tr.n : 2400; /* ~58 KB at 4 × 3 axes: under run_fuzz.sh's max_len */
    if (foot == 2 && n > 1600) n = 1600; /* 6 × 3 axes */
    for (size_t i = 0; i < n; i++)
      for (int s = 0; s < 2; s++)
        for (int g = 0; g < (foot == 2 ? 3 : 2); g++) {
          const gdSynthSegment* seg = g == GD_THIGH ? &tr.leg[s].thigh : &tr.leg[s].shank;
          for (int k = 0; k < naxes; k++) put16(o, naxes == 1 ? seg->gyro[i] : seg->gyro3[3 * i + (size_t)k]);
        }
    fclose(o);
  }
  gd_synth_free(&tr);
}

int LLVMFuzzerInitialize(int* argc, char*** argv);
int LLVMFuzzerInitialize(int* argc, char*** argv) {
  (void)argc, (void)argv;
  const char* dir = getenv("GD_FUZZ_WRITE_SEEDS");
  if (!dir || !dir[0]) return 0;
  static const double speeds[] = {0.8, 1.2, 1.6};
  static const double rates[] = {100.0, 60.0, 200.0};
  for (int k = 0; k < 3; k++) {
    gdSynthSettings ss = gd_synth_default_settings;
    ss.speed = speeds[k];
    ss.rate_hz = rates[k];
    ss.n_strides = 8;
    ss.out_of_plane = 0.3;
    ss.noise.seed = (unsigned long)k + 1;
    ss.noise.gyro_noise = 0.02, ss.noise.gyro_bias = 0.02;
    char name[64];
    snprintf(name, sizeof name, "synth-%.1f-3axis", speeds[k]);
    write_seed(dir, name, &ss, 3, (uint8_t)(k << 3), 0);
    snprintf(name, sizeof name, "synth-%.1f-3axis-foot", speeds[k]);
    write_seed(dir, name, &ss, 3, (uint8_t)(k << 3), 1);
    snprintf(name, sizeof name, "synth-%.1f-3axis-shank-and-foot", speeds[k]);
    write_seed(dir, name, &ss, 3, (uint8_t)(k << 3), 2);
    gdSynthSettings sh = gd_synth_human_settings;
    sh.speed = speeds[k];
    sh.rate_hz = rates[(k + 1) % 3];
    sh.n_strides = 8;
    snprintf(name, sizeof name, "synth-%.1f-human-1axis", speeds[k]);
    write_seed(dir, name, &sh, 1, (uint8_t)(32 | (k << 3)), 0);
  }
  exit(0);
}
