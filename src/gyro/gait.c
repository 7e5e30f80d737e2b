/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: gyroscope gait pipeline of one recording (analysis layer):
 * axes, signs, bias, events, strides, bouts, turns, temporal parameters. */
#include "gaitdyn/gyro/gait.h"

#include <math.h>
#include <string.h>

#include "events_internal.h"
#include "gait_internal.h"
#include "imu_internal.h"
#include "core/internal.h"

const gdGaitSettings gd_gait_default_settings = {
    .imu = NULL,
    .events = NULL,
    .temporal = NULL,
    .hinge = 1,
    .hinge_max_samples = 6000,
    .to_knee = 1,
    .to_foot = 1,
    .events_from = GD_SHANK,
};

gdStatus gd_gait_set_toe_offs(gdGaitSettings* s, int choice) {
  if (!s || choice < GD_TOE_OFFS_AUTO || choice > GD_TOE_OFFS_FOOT) return GD_ERR_ARG;
  s->to_knee = choice == GD_TOE_OFFS_AUTO || choice == GD_TOE_OFFS_KNEE;
  s->to_foot = choice == GD_TOE_OFFS_AUTO || choice == GD_TOE_OFFS_FOOT;
  return GD_OK;
}

const char* gd_gait_toe_off_marker_str(int marker) {
  static const char* const names[] = {"none", "the shank's pre-swing valley", "the knee's flexion-rate peak",
                                      "the foot's toe-off", "the mean of the knee's flexion-rate peak and the foot's toe-off",
                                      "the foot rules' pre-swing valley"};
  return marker >= 0 && marker <= GD_TO_MARKER_FOOT_RULES ? names[marker] : "?";
}

int gd_gait_toe_offs_parse(const char* name) {
  static const char* const names[] = {"auto", "shank", "knee", "foot"};
  for (int k = 0; name && k < (int)(sizeof names / sizeof names[0]); k++)
    if (!strcmp(name, names[k])) return k;
  return -1;
}

void gd_gait_free(gdGaitResult* r) {
  if (!r) return;
  for (int a = 0; a < 2; a++)
    for (int b = 0; b < GD_NSEG; b++) gdi_free(r->w[a][b]);
  gdi_free(r->ev);
  gdi_free(r->st);
  gdi_free(r->tp);
  gdi_free(r->net_rot);
  memset(r, 0, sizeof *r);
}

/* block average of xyz[3n] by k into out[3·(n/k)] */
static size_t block_average(double* out, const double* xyz, size_t n, size_t k) {
  size_t m = n / k;
  for (size_t j = 0; j < m; j++)
    for (int a = 0; a < 3; a++) {
      double s = 0;
      for (size_t i = j * k; i < (j + 1) * k; i++) s += xyz[3 * i + a];
      out[3 * j + a] = s / (double)k;
    }
  return m;
}

/* block average to ~20 Hz for the axis estimates; a long recording is
 * represented by at most GD_AXIS_CHUNKS chunks of 5 min spread over it
 * (the axis is a property of the mounting, not of the time) */
#define AXIS_RATE 20.0
#define AXIS_CHUNK_S 300.0
#define AXIS_CHUNKS 12
size_t gdi_gait_axis_chunks(size_t nd, double rate_d, size_t* gap, size_t* clen) {
  size_t cl = (size_t)(AXIS_CHUNK_S * rate_d);
  if (nd <= (size_t)AXIS_CHUNKS * cl) {
    *gap = 0, *clen = nd;
    return 1;
  }
  *gap = nd / AXIS_CHUNKS, *clen = cl;
  return AXIS_CHUNKS;
}

static size_t decimate(double* out, const double* xyz, size_t n, size_t k, double rate_d) {
  size_t gap, clen, nc = gdi_gait_axis_chunks(n / k, rate_d, &gap, &clen), m = 0;
  if (nc == 1) return block_average(out, xyz, n, k);
  for (size_t c = 0; c < nc; c++) m += block_average(out + 3 * m, xyz + 3 * (c * gap * k), clen * k, k);
  return m;
}

/* one run of the pipeline: the input's shape, and where its full-rate rates
 * come from (src NULL: in->gyro) */
typedef struct gaitRun {
  gdGaitResult* r;
  const gdGaitInput* in;
  const gdiGaitSource* src;
  int has[2][GD_NSEG]; /* sensor measured */
  int prefer_foot;     /* gdGaitSettings.events_from == GD_FOOT */
} gaitRun;

/* sensor (side, g) decimated by k into out (src: as the source gives it) */
static size_t decimated(const gaitRun* q, int side, int g, double* out, size_t k, double rate_d) {
  if (q->src) return q->src->decimated(q->src->user, side, g, out, k, rate_d);
  return decimate(out, q->in->gyro[side][g], q->in->n, k, rate_d);
}

/* detect events of one leg on its projected shank rate; append to ev.
 * scratch: n doubles the detector may overwrite, scratch_l scratch_l_len more */
static gdStatus leg_events(gdEvent** ev, size_t* nev, size_t* cap, const double* w, size_t n,
                           double t0, double rate, int side, const gdEventSettings* es,
                           double* scratch, double* scratch_l, size_t scratch_l_len) {
  size_t need = gd_events_capacity(n, rate, es);
  if (*nev + need > *cap) {
    size_t nc = *nev + need;
    gdEvent* p = gdi_realloc(*ev, nc * sizeof *p);
    if (!p) return GD_ERR_NOMEM;
    *ev = p;
    *cap = nc;
  }
  size_t k = 0;
  gdStatus st = gdi_events_detect(*ev + *nev, *cap - *nev, &k, w, n, t0, rate, side, es, scratch, scratch_l,
                                  scratch_l_len);
  if (st == GD_OK) *nev += k;
  return st;
}

/* the events of both legs in time order into a new array *out (a, each
 * leg's run as detected, is kept for the thighs' signs): each leg's detection
 * comes in time order, so the two runs are merged (O(n); on equal keys the
 * left leg first, as the stable gd_events_sort puts them); a run out of order
 * falls back to the sort. */
static int run_sorted(const gdEvent* a, size_t n) {
  for (size_t i = 1; i < n; i++)
    if (a[i].time < a[i - 1].time || (a[i].time == a[i - 1].time && a[i].type < a[i - 1].type)) return 0;
  return 1;
}

static gdStatus sort_events(gdEvent** out, const gdEvent* a, size_t nev, size_t nl) {
  gdEvent* m = gdi_malloc((nev + 1) * sizeof *m);
  if (!m) return GD_ERR_NOMEM;
  *out = m;
  if (!run_sorted(a, nl) || !run_sorted(a + nl, nev - nl)) {
    memcpy(m, a, nev * sizeof *m);
    gd_events_sort(m, nev);
    return GD_OK;
  }
  size_t i = 0, j = nl, k = 0;
  while (i < nl && j < nev) {
    /* right first only when strictly earlier (time, then type) */
    int right = a[j].time < a[i].time || (a[j].time == a[i].time && a[j].type < a[i].type);
    m[k++] = right ? a[j++] : a[i++];
  }
  while (i < nl) m[k++] = a[i++];
  while (j < nev) m[k++] = a[j++];
  return GD_OK;
}

/* the sensor a leg's events come from: its shank when it has one, else its
 * foot (gdGaitSettings.events_from = GD_FOOT: the other way round); -1 none.
 * On the only recordings with both (docs/gyro.md §4.2) the shank's events
 * are the ones that agree with the foot pressure. */
static int event_segment(const gaitRun* q, int side) {
  int first = q->prefer_foot ? GD_FOOT : GD_SHANK, second = q->prefer_foot ? GD_SHANK : GD_FOOT;
  if (q->has[side][first]) return first;
  if (q->has[side][second]) return second;
  return -1;
}

/* |a·b| > cos 45° */
static int within_45(const double* a, const double* b) {
  return fabs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) > 0.7071;
}

/* the thigh signed by its stances (gd_imu_axis_sign_stance): each heel
 * strike of the leg's events ev[nev] (time order) with the first toe-off
 * after it, before the leg's next heel strike and at most max_s later.
 * Without a stance the correlation's sign stays. */
static gdStatus sign_thigh_by_stance(gdGaitSensor* T, double* w, size_t n, double rate, const gdEvent* ev,
                                     size_t nev, double max_s) {
  long* hs = gdi_malloc(2 * (nev + 1) * sizeof *hs);
  if (!hs) return GD_ERR_NOMEM;
  long* to = hs + nev + 1;
  size_t m = 0;
  for (size_t j = 0; j < nev; j++) {
    if (ev[j].type != GD_EVENT_HS) continue;
    for (size_t q = j + 1; q < nev && ev[q].type != GD_EVENT_HS; q++)
      if (ev[q].type == GD_EVENT_TO) {
        if ((double)(ev[q].index - ev[j].index) <= max_s * rate) hs[m] = ev[j].index, to[m++] = ev[q].index;
        break;
      }
  }
  double ext = 0;
  gdStatus st = gd_imu_axis_sign_stance(&T->axis, w, n, rate, hs, to, m, &ext);
  gdi_free(hs);
  if (st == GD_OK) T->sign_score = ext;
  return st == GD_ERR_NODATA ? GD_OK : st;
}

/* largest |w| over the samples of [t_a, t_b) s after sample 0 at rate (clipped to the
 * recording); NaN when under GD_TERMINAL_MIN_S of it lies in the recording */
static double peak_rate(const double* w, size_t n, double rate, double t_a, double t_b) {
  double a = fmax(0.0, ceil(t_a * rate)), b = fmin((double)n, ceil(t_b * rate));
  if (b - a < GD_TERMINAL_MIN_S * rate) return NAN;
  double mx = 0;
  for (size_t i = (size_t)a; i < (size_t)b; i++) mx = fmax(mx, fabs(w[i]));
  return mx;
}

/* GD_STRIDE_TERMINAL on the strides st[nst] whose leg stands still after
 * their end or before their start (gait.h); returns how many */
static size_t flag_terminal(gdStride* st, size_t nst, double* const w[2], size_t n, double rate) {
  size_t c = 0;
  for (size_t j = 0; j < nst; j++) {
    gdStride* S = &st[j];
    st[j].flags &= ~GD_STRIDE_TERMINAL;
    const double* x = w[S->side];
    if (!x) continue;
    double T = (double)(S->next_hs - S->hs) / rate, h0 = (double)S->hs / rate, h1 = (double)S->next_hs / rate;
    double after = peak_rate(x, n, rate, h1 + GD_TERMINAL_SETTLE_S, h1 + T);
    double before = peak_rate(x, n, rate, h0 - T, h0);
    if (after < GD_TERMINAL_MAX_RATE || before < GD_TERMINAL_MAX_RATE_BEFORE) S->flags |= GD_STRIDE_TERMINAL, c++;
  }
  return c;
}
/* step 1 of a leg: the sagittal axis and sign of each of its sensors (th, sh,
 * ft: measured and used), given or found on the rates decimated by k to
 * rate_d Hz (dec[2] and tmp are scratch of the decimated length) */
static gdStatus leg_axes(const gaitRun* q, const gdGaitSettings* s, const gdImuSettings* is, int side, int th,
                         int sh, int ft, double* dec[2], double* tmp, size_t k, double rate_d) {
  gdGaitResult* r = q->r;
  const gdGaitInput* in = q->in;
  gdGaitSensor* S = &r->sensor[side][GD_SHANK];
  gdGaitSensor* T = &r->sensor[side][GD_THIGH];
  gdGaitSensor* F = &r->sensor[side][GD_FOOT];
  size_t nd = 0;
  gdStatus st = GD_OK;
  if (in->axis_given) {
    for (int g = 0; g < GD_NSEG; g++) {
      gdGaitSensor* G = &r->sensor[side][g];
      memcpy(G->axis.axis, in->axis, sizeof in->axis);
      G->axis.method = GD_AXIS_GIVEN, G->axis.sign_method = GD_SIGN_GIVEN, G->axis.explained = NAN;
    }
  } else {
    if (sh) {
      nd = decimated(q, side, GD_SHANK, dec[1], k, rate_d);
      GD_TRY(gd_imu_axis_pca(&S->axis, dec[1], nd, rate_d, is));
      GD_TRY(gd_imu_axis_sign_shank(&S->axis, dec[1], nd, rate_d, &S->sign_score));
    }
    if (th) {
      decimated(q, side, GD_THIGH, dec[0], k, rate_d);
      GD_TRY(gd_imu_axis_pca(&T->axis, dec[0], nd, rate_d, is));
      gd_imu_project(tmp, dec[1], nd, S->axis.axis, NULL);
      GD_TRY(gd_imu_axis_sign_partner(&T->axis, dec[0], tmp, nd, &T->sign_score));
      /* knee hinge on a spread subset of the decimated samples */
      if (s->hinge && in->naxes[side][GD_THIGH] == 3 && in->naxes[side][GD_SHANK] == 3) {
        size_t step = nd > s->hinge_max_samples && s->hinge_max_samples > 0 ? nd / s->hinge_max_samples : 1;
        size_t m = 0;
        for (size_t j = 0; j < nd; j += step, m++)
          for (int a = 0; a < 3; a++) dec[0][3 * m + a] = dec[0][3 * j + a], dec[1][3 * m + a] = dec[1][3 * j + a];
        gdImuAxis a0 = T->axis, a1 = S->axis;
        /* keep the hinge axes unless they jump more than 45° from the
         * principal directions (a failed fit, or no hinge-like motion) */
        if (gd_imu_axis_hinge(&a0, &a1, dec[0], dec[1], m, is) == GD_OK && within_45(a0.axis, T->axis.axis) &&
            within_45(a1.axis, S->axis.axis)) {
          a0.sign_method = T->axis.sign_method, a1.sign_method = S->axis.sign_method;
          T->axis = a0, S->axis = a1;
        }
      }
    }
    if (ft) {
      /* the foot: signed by its shank when the leg has one, else by its own rule */
      nd = decimated(q, side, GD_FOOT, dec[0], k, rate_d);
      GD_TRY(gd_imu_axis_pca(&F->axis, dec[0], nd, rate_d, is));
      if (sh) {
        decimated(q, side, GD_SHANK, dec[1], k, rate_d); /* the hinge may have thinned it */
        gd_imu_project(tmp, dec[1], nd, S->axis.axis, NULL);
        st = gd_imu_axis_sign_partner(&F->axis, dec[0], tmp, nd, &F->sign_score);
      } else {
        st = gd_imu_axis_sign_foot(&F->axis, dec[0], nd, rate_d, &F->sign_score);
      }
      GD_TRY(st);
    }
  }
  return st;
}

/* does a sensor of the leg lack still windows (its bias then comes from
 * leg_periodic_bias)? */
static int needs_periodic(const gdGaitResult* r, int side) {
  int need = 0;
  for (int g = 0; g < GD_NSEG; g++)
    need |= r->sensor[side][g].present && r->sensor[side][g].bias_method != GD_BIAS_STATIONARY;
  return need;
}

/* step 3 of a leg: the sensors without still windows get the mean rate over
 * the whole strides of a first detection on the event sensor eseg (else the
 * median); the events found are dropped again. ws, scratch and cap as for
 * leg_events */
static gdStatus leg_periodic_bias(gdGaitResult* r, const gdGaitInput* in, int side, int eseg,
                                  const gdEventSettings* es, double* ws, double* scratch,
                                  size_t scratch_n, size_t* cap, double max_stride_time) {
  size_t n = in->n;
  double rate = in->rate_hz;
  const double* ex = in->gyro[side][eseg];
  gdGaitSensor* E = &r->sensor[side][eseg];
  if (!needs_periodic(r, side)) return GD_OK;
  gd_imu_project(r->w[side][eseg], ex, n, E->axis.axis, E->bias);
  size_t n0 = r->nev;
  gdStatus e = leg_events(&r->ev, &r->nev, cap, r->w[side][eseg], n, in->t0, rate, side, es, ws, scratch,
                          scratch_n);
  if (e != GD_OK && e != GD_ERR_NODATA) return e;
  /* MS to next MS ranges of plausible strides */
  size_t nr = 0;
  long* i0 = gdi_malloc((r->nev - n0 + 1) * sizeof(long));
  long* i1 = gdi_malloc((r->nev - n0 + 1) * sizeof(long));
  if (!i0 || !i1) {
    gdi_free(i0), gdi_free(i1);
    return GD_ERR_NOMEM;
  }
  long last = -1;
  for (size_t j = n0; j < r->nev; j++) {
    if (r->ev[j].type != GD_EVENT_MS) continue;
    if (last >= 0 && (double)(r->ev[j].index - last) / rate <= max_stride_time)
      i0[nr] = last, i1[nr] = r->ev[j].index, nr++;
    last = r->ev[j].index;
  }
  for (int g = 0; g < GD_NSEG; g++) {
    const double* x = in->gyro[side][g];
    gdGaitSensor* G = &r->sensor[side][g];
    if (!G->present || G->bias_method == GD_BIAS_STATIONARY) continue;
    if (gd_imu_bias_periodic(G->bias, x, i0, i1, nr) == GD_OK) G->bias_method = GD_BIAS_PERIODIC;
    else if (gd_imu_bias_median(G->bias, x, n) == GD_OK) G->bias_method = GD_BIAS_MEDIAN;
  }
  gdi_free(i0), gdi_free(i1);
  r->nev = n0; /* detect again with the bias removed */
  return GD_OK;
}

/* the strides of each leg from the sorted events, and the bouts */
static gdStatus strides_and_bouts(gdGaitResult* r, const gdTemporalSettings* ts) {
  r->st = gdi_malloc((r->nev + 1) * sizeof *r->st);
  if (!r->st) return GD_ERR_NOMEM;
  for (int side = 0; side < 2; side++) {
    size_t m = 0;
    GD_TRY(gd_events_strides(r->st + r->nst, r->nev + 1 - r->nst, &m, r->ev, r->nev, side,
                           ts->max_stride_time));
    r->nst += m;
  }
  GD_TRY(gd_temporal_bouts(r->st, r->nst, ts, &r->nbout));
  r->net_rot = gdi_malloc((r->nst + 1) * sizeof(double));
  r->tp = gdi_malloc((r->nst + 1) * sizeof *r->tp);
  return r->net_rot && r->tp ? GD_OK : GD_ERR_NOMEM;
}

int gdi_gait_turn_segment(const gdGaitInput* in, int side) {
  return in->naxes[side][GD_SHANK] == 3 ? GD_SHANK : in->naxes[side][GD_FOOT] == 3 ? GD_FOOT : -1;
}

/* turns (from in->gyro unless the source gave them), terminal strides and
 * temporal parameters (r's strides, events and sagittal rates are set) */
static gdStatus turns_and_temporal(gdGaitResult* r, const gaitRun* q, const gdTemporalSettings* ts) {
  const gdGaitInput* in = q->in;
  size_t n = in->n;
  double rate = in->rate_hz;
  for (size_t j = 0; j < r->nst && !q->src; j++) {
    int side = r->st[j].side;
    r->net_rot[j] = NAN;
    /* the heading change about the shank's (else the foot's) non-sagittal axes */
    int g = gdi_gait_turn_segment(in, side);
    if (g < 0) continue;
    GD_TRY(gd_temporal_turns(&r->st[j], 1, in->gyro[side][g], n, r->sensor[side][g].axis.axis,
                           r->sensor[side][g].bias, rate, ts, &r->net_rot[j]));
    if (r->st[j].flags & GD_STRIDE_TURN) r->n_turn++;
  }
  /* strides into or out of standing: the leg's shank (else its event sensor) still beside them */
  double* still_w[2];
  for (int side = 0; side < 2; side++)
    still_w[side] = r->w[side][GD_SHANK] ? r->w[side][GD_SHANK] : r->w[side][r->event_segment[side]];
  r->n_terminal = flag_terminal(r->st, r->nst, still_w, n, rate);
  return gd_temporal_compute(r->tp, r->st, r->nst, r->ev, r->nev);
}

/* on every leg whose events come from its shank, the toe-offs at the knee's
 * flexion-rate peak with a thigh (gd_events_refine_to_knee, s->to_knee); with
 * a foot too (s->to_foot) the mean of that and the foot's toe-off, without a
 * thigh the foot's toe-off (gd_events_fuse_to_foot; docs/gyro.md §4.2): each
 * leg's run ev_legs[leg0, leg1) (its thigh signed),
 * then r's sorted events again and each stride's toe-off (the leg's first
 * toe-off after the stride's heel strike, as gd_events_strides took it: both
 * moves keep the leg's events in order) */
static gdStatus refined_toe_offs(gdGaitResult* r, gdEvent* ev_legs, const size_t leg0[2], const size_t leg1[2],
                                 const gdGaitSettings* s, const gdEventSettings* es, const gdEventSettings* es_foot) {
  int moved = 0;
  for (int side = 0; side < 2; side++) {
    if (r->event_segment[side] != GD_SHANK || !r->w[side][GD_SHANK]) continue;
    gdEvent* ev = ev_legs + leg0[side];
    size_t ne = leg1[side] - leg0[side];
    int knee = r->w[side][GD_THIGH] && s->to_knee, foot = r->w[side][GD_FOOT] && s->to_foot;
    r->toe_off_marker[side] = knee && foot ? GD_TO_MARKER_KNEE_FOOT
                              : knee       ? GD_TO_MARKER_KNEE
                              : foot       ? GD_TO_MARKER_FOOT
                                           : GD_TO_MARKER_VALLEY;
    if (knee)
      GD_TRY(gd_events_refine_to_knee(ev, ne, side, r->w[side][GD_SHANK], r->w[side][GD_THIGH], r->n, r->t0,
                                      r->rate_hz, es, NULL));
    /* the knee's marker and the foot's toe-off, from sensors on two segments, are averaged */
    if (foot)
      GD_TRY(gd_events_fuse_to_foot(ev, ne, side, r->w[side][GD_FOOT], r->n, r->t0, r->rate_hz, es_foot,
                                    knee ? 0.5 : 1.0, NULL));
    moved |= knee || foot;
  }
  if (!moved) return GD_OK;
  gdEvent* ev = NULL;
  GD_TRY(sort_events(&ev, ev_legs, r->nev, leg1[GD_LEFT]));
  gdi_free(r->ev);
  r->ev = ev;
  for (int side = 0; side < 2; side++) {
    const gdEvent* e = ev_legs + leg0[side];
    size_t ne = leg1[side] - leg0[side], k = 0;
    for (size_t j = 0; j < r->nst; j++) {
      gdStride* S = &r->st[j];
      if (S->side != side) continue;
      while (k < ne && !(e[k].type == GD_EVENT_TO && e[k].time > S->hs_time)) k++;
      if (k < ne && e[k].time < S->next_hs_time) S->to_time = e[k].time, S->to = e[k].index;
    }
  }
  return GD_OK;
}

/* the still-window bias of the sensors of legs with a shank or a foot, and
 * the check that every input is finite, in one pass over each recording
 * (NaN and Inf survive a sum of x·0: Inf − Inf is NaN) */
static gdStatus bias_and_finite(const gaitRun* q, const gdImuSettings* is) {
  if (q->src) return q->src->stats(q->src->user, q->r, is);
  const gdGaitInput* in = q->in;
  gdStatus bias_err = GD_OK;
  int finite_all = 1;
  for (int side = 0; side < 2; side++)
    for (int g = 0; g < GD_NSEG; g++) {
      const double* x = in->gyro[side][g];
      if (!x) continue;
      int fin = 0, checked = 0;
      if (event_segment(q, side) >= 0) {
        gdGaitSensor* G = &q->r->sensor[side][g];
        gdStatus b = gdi_imu_bias_stationary(G->bias, &G->n_still, &fin, x, in->n, in->rate_hz, is);
        if (b == GD_OK) G->bias_method = GD_BIAS_STATIONARY;
        if (b == GD_OK || b == GD_ERR_NODATA) checked = 1;
        else if (bias_err == GD_OK) bias_err = b; /* the pass did not run */
      }
      if (!checked) {
        double acc = 0;
        for (size_t i = 0; i < 3 * in->n; i++) acc += x[i] * 0.0;
        fin = isfinite(acc);
      }
      if (!fin) finite_all = 0;
    }
  return finite_all ? bias_err : GD_ERR_NONFINITE;
}

gdStatus gd_gait_analyze(gdGaitResult* r, const gdGaitInput* in, const gdGaitSettings* s) {
  return gd_gait_analyze_acc(r, in, NULL, s);
}

gdStatus gd_gait_analyze_acc(gdGaitResult* r, const gdGaitInput* in, const gdGaitAcc* ga,
                             const gdGaitSettings* s) {
  return gdi_gait_analyze_src(r, in, NULL, ga, s);
}

gdStatus gdi_gait_analyze_src(gdGaitResult* r, const gdGaitInput* in, const gdiGaitSource* src, const gdGaitAcc* ga,
                              const gdGaitSettings* s) {
  if (!r || !in) return GD_ERR_ARG;
  memset(r, 0, sizeof *r);
  if (!s) s = &gd_gait_default_settings;
  const gdImuSettings* is = s->imu ? s->imu : &gd_imu_default_settings;
  const gdEventSettings* es_shank = s->events ? s->events : &gd_events_default_settings;
  const gdEventSettings* es_foot = s->foot_events ? s->foot_events : &gd_events_foot_settings;
  const gdTemporalSettings* ts = s->temporal ? s->temporal : &gd_temporal_default_settings;
  if (s->events_from != 0 && s->events_from != GD_SHANK && s->events_from != GD_FOOT) return GD_ERR_ARG;
  gaitRun q = {r, in, src, {{0}}, s->events_from == GD_FOOT};
  for (int side = 0; side < 2; side++)
    for (int g = 0; g < GD_NSEG; g++) q.has[side][g] = src ? src->has[side][g] : in->gyro[side][g] != NULL;
  size_t n = in->n;
  double rate = in->rate_hz;
  if (!(rate > 0) || (double)n < 2.0 * rate) return GD_ERR_ARG;
  if (event_segment(&q, GD_LEFT) < 0 && event_segment(&q, GD_RIGHT) < 0) return GD_ERR_ARG;
  if (src && ga) return GD_ERR_UNSUPPORTED; /* a source gives no accelerometers */
  r->n = n, r->t0 = in->t0, r->rate_hz = rate;
  gdStatus st = bias_and_finite(&q, is);
  if (st != GD_OK) {
    memset(r, 0, sizeof *r);
    return st;
  }

  size_t k = rate > 2 * AXIS_RATE ? (size_t)(rate / AXIS_RATE) : 1; /* block size to ~20 Hz */
  /* the blocks drop up to k − 1 samples at the end: a recording just over
   * the 2 s minimum would give the axis estimate (gd_imu_axis_pca, 2 s too)
   * less than 2 s; it is then estimated at the full rate */
  if ((double)(n / k) < 2.0 * (rate / (double)k)) k = 1;
  double rate_d = rate / (double)k;
  size_t nd = n / k, nd_all = nd, gap, clen;
  /* the decimated rates of a source: the chunks the axes use, not the
   * detector's scratch (it then takes its own) */
  if (src) nd = gdi_gait_axis_chunks(nd, rate_d, &gap, &clen) * clen;
  double* dec[2] = {gdi_malloc(3 * (nd + 1) * sizeof(double)), gdi_malloc(3 * (nd + 1) * sizeof(double))};
  double* tmp = gdi_malloc((nd + 1) * sizeof(double));
  double* scratch = NULL; /* n doubles for the detector when a leg has no thigh buffer to lend */
  gdEvent* ev_legs = NULL; /* the events of each leg as detected, for the thigh's sign */
  size_t cap = 0, leg0[2] = {0, 0}, leg1[2] = {0, 0};
  size_t dec_n = src ? 3 * (nd + 1) : 3 * (nd_all + 1);
  if (!dec[0] || !dec[1] || !tmp) {
    st = GD_ERR_NOMEM;
    goto fail;
  }
  /* room for the events of every leg with an event sensor at once (no
   * growth and copy between the legs) */
  for (int side = 0; side < 2; side++) {
    int e = event_segment(&q, side);
    if (e >= 0) cap += gd_events_capacity(n, rate, e == GD_FOOT ? es_foot : es_shank);
  }
  r->ev = gdi_malloc(cap * sizeof *r->ev);
  if (!r->ev) {
    st = GD_ERR_NOMEM;
    goto fail;
  }

  /* 1. axes and the rate buffers (the still-window bias is known) */
  for (int side = 0; side < 2; side++) {
    int th = q.has[side][GD_THIGH], sh = q.has[side][GD_SHANK], ft = q.has[side][GD_FOOT];
    int eseg = event_segment(&q, side);
    r->event_segment[side] = eseg < 0 ? 0 : eseg;
    r->toe_off_marker[side] = eseg < 0 ? GD_TO_MARKER_NONE : eseg == GD_FOOT ? GD_TO_MARKER_FOOT_RULES : GD_TO_MARKER_VALLEY;
    if (!sh) th = 0; /* a thigh without its shank gives nothing (its sign needs the shank) */
    r->sensor[side][GD_SHANK].present = sh, r->sensor[side][GD_THIGH].present = th;
    r->sensor[side][GD_FOOT].present = ft;
    if (eseg < 0) continue; /* no events on this leg */
    st = leg_axes(&q, s, is, side, th, sh, ft, dec, tmp, k, rate_d);
    if (st != GD_OK) goto fail;
    for (int g = 0; g < GD_NSEG; g++) {
      if (!r->sensor[side][g].present) continue;
      r->w[side][g] = gdi_malloc(n * sizeof(double));
      if (!r->w[side][g]) {
        st = GD_ERR_NOMEM;
        goto fail;
      }
    }
    double still = (double)r->sensor[side][eseg].n_still / rate;
    if (still > r->still_s) r->still_s = still;
    /* a source's rates need their bias before its pass: no periodic bias */
    if (src && needs_periodic(r, side)) {
      st = GD_ERR_UNSUPPORTED;
      goto fail;
    }
  }
  /* a source's shanks and feet in one pass */
  if (src && (st = src->rates(src->user, r)) != GD_OK) goto fail;

  /* 2. per leg: bias without still windows, sagittal rates, events */
  for (int side = 0; side < 2; side++) {
    int eseg = event_segment(&q, side);
    if (eseg < 0) continue;
    gdGaitSensor* E = &r->sensor[side][eseg];
    const gdEventSettings* es = eseg == GD_FOOT ? es_foot : es_shank;
    /* the detector's scratch: the thigh's rate buffer before the thigh is
     * projected into it, else one buffer shared by the legs */
    double* ws = r->w[side][GD_THIGH];
    if (!ws) {
      if (!scratch) scratch = gdi_malloc(n * sizeof(double));
      if (!scratch) {
        st = GD_ERR_NOMEM;
        goto fail;
      }
      ws = scratch;
    }
    if (!src) {
      /* without still windows: first detection, then the mean over whole strides */
      st = leg_periodic_bias(r, in, side, eseg, es, ws, dec[0], dec_n, &cap, ts->max_stride_time);
      if (st != GD_OK) goto fail;
      gd_imu_project(r->w[side][eseg], in->gyro[side][eseg], n, E->axis.axis, E->bias);
    }
    leg0[side] = r->nev;
    gdStatus e = leg_events(&r->ev, &r->nev, &cap, r->w[side][eseg], n, in->t0, rate, side, es, ws, dec[0], dec_n);
    if (e != GD_OK && e != GD_ERR_NODATA) {
      st = e;
      goto fail;
    }
    leg1[side] = r->nev;
    /* heel strikes of a shank refined by its accelerometer's impact (optional) */
    if (ga && ga->acc[side][GD_SHANK] && eseg == GD_SHANK) {
      st = gd_events_refine_hs_impact(r->ev + leg0[side], r->nev - leg0[side], side, ga->acc[side][GD_SHANK], n,
                                      in->t0, rate, GD_HS_IMPACT_BEFORE_S, GD_HS_IMPACT_AFTER_S, NULL);
      if (st != GD_OK) goto fail;
    }
    /* the leg's other shank or foot sensor (not its event sensor) */
    int other = eseg == GD_SHANK ? GD_FOOT : GD_SHANK;
    const gdGaitSensor* S = &r->sensor[side][other];
    if (!src && S->present) gd_imu_project(r->w[side][other], in->gyro[side][other], n, S->axis.axis, S->bias);
  }
  if (r->nev == 0) {
    st = GD_ERR_NODATA;
    goto fail;
  }

  /* 3. both legs' events in time order, strides, bouts */
  ev_legs = r->ev;
  r->ev = NULL;
  st = sort_events(&r->ev, ev_legs, r->nev, leg1[GD_LEFT]);
  if (st == GD_OK) st = strides_and_bouts(r, ts);
  if (st != GD_OK) goto fail;

  /* 4. the thighs' rates (a source's in one pass with the turns), then their
   * sign from the leg's stances */
  if (src) st = src->thighs_and_turns(src->user, r, ts);
  for (int side = 0; side < 2 && !src; side++) {
    const gdGaitSensor* T = &r->sensor[side][GD_THIGH];
    if (T->present && r->w[side][GD_THIGH])
      gd_imu_project(r->w[side][GD_THIGH], in->gyro[side][GD_THIGH], n, T->axis.axis, T->bias);
  }
  for (int side = 0; side < 2 && st == GD_OK; side++)
    if (r->sensor[side][GD_THIGH].present && r->w[side][GD_THIGH] && !in->axis_given)
      st = sign_thigh_by_stance(&r->sensor[side][GD_THIGH], r->w[side][GD_THIGH], n, rate, ev_legs + leg0[side],
                                leg1[side] - leg0[side], ts->max_stride_time);
  /* 5. the toe-offs at the knee's flexion-rate peak (with a thigh) or at the foot's (with a foot) */
  if (st == GD_OK) st = refined_toe_offs(r, ev_legs, leg0, leg1, s, es_shank, es_foot);
  if (st == GD_OK) st = turns_and_temporal(r, &q, ts);
  if (st != GD_OK) goto fail;

  gdi_free(dec[0]), gdi_free(dec[1]), gdi_free(tmp), gdi_free(scratch), gdi_free(ev_legs);
  return GD_OK;

fail:
  gdi_free(dec[0]), gdi_free(dec[1]), gdi_free(tmp), gdi_free(scratch), gdi_free(ev_legs);
  gd_gait_free(r);
  return st;
}
