/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the gyroscope pipeline over a CSV that is read again for each of
 * its passes instead of being held in memory (gd_gait_read_analyze_csv,
 * gait_read.h; docs/gyro.md §5.1).
 *
 * gd_gait_analyze needs the full-rate 3-axis rates for a few steps only: the
 * still-window bias and the 20 Hz blocks of the axis estimates (pass 1), the
 * sagittal projection of the shanks and feet that the events come from
 * (pass 2), and, once the strides are known, the thighs' projection and each
 * stride's net rotation (pass 3). Pass 0 reads the time column alone: the
 * rows, the time checks and the rate, on which the still window, the axes'
 * block and chunks and the longest NaN run depend. Each pass parses the file
 * with the one-pass reader (gait_csv_fast.c; its blocks parsed by one thread
 * per CPU, gait_csv_blocks.c) in chunks of rows (only the columns it needs),
 * rebuilds every row exactly as gd_gait_read_csv builds the
 * recording (a map's time unit and repeated rows, NaN runs filled linearly
 * through a delay line of max_gap_s rows, units, range checks) and hands it to
 * the step, which does the arithmetic of gait.c / imu.c / temporal.c on it in
 * the same order (gait_internal.h): the result is the same bit for bit.
 * Memory: the sagittal rates (n doubles per sensor), one chunk, the blocks of
 * the axes' chunks.
 *
 * Anything this reading does not do as the reader does — time stamps to
 * resample, a check of the recording failing (an error), a sensor without
 * still windows (its periodic bias needs the rates in memory), a leg with a
 * foot accelerometer and no thigh (gd_zupt_gait needs its rates) — gives
 * GD_ERR_UNSUPPORTED with a reason, and gdi_gait_read_analyze_mode reads the
 * file into memory (gd_gait_read_csv + gd_gait_analyze), which gives its
 * answer, errors included. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/gyro/gait_read.h"
#include "gaitdyn/gyro/gait_map.h"
#include "core/internal.h"
#include "gait_csv_fast.h"
#include "gait_internal.h"
#include "gait_read_internal.h"
#include "imu_internal.h"

#define CHUNK 4096               /* rows parsed at a time */
#define STREAM_MIN_BYTES (GD_GAIT_STREAM_MIN_MB * 1e6) /* gd_gait_read_analyze_csv streams from this size on */
#define NCH 64                   /* channels at most (2 x 3 sensors x 6 axes = 36, with room) */

/* a sensor's still-window test and 20 Hz blocks, as pass 1 builds them */
typedef struct sensorAcc {
  int on;                 /* 1: this sensor's statistics are wanted */
  double* win;            /* the current window, 3w */
  unsigned char* mark;    /* per window: still */
  double* means;          /* the still windows' means, 3 each */
  size_t nw, nstill, cap_w;
  double fin;
  double bsum[3];         /* the current block's sums */
  double* blocks;         /* 3 per block */
  size_t nb;
  gdStatus st;            /* the still-window result */
  double bias[3];         /* its bias (st GD_OK) */
} sensorAcc;

/* the net rotation of one leg's strides in pass 3 */
typedef struct turnAcc {
  int g;                  /* segment, -1: none */
  size_t* idx;            /* the leg's strides (indices into r->st), time order */
  size_t ns, next;        /* how many, the next to finish */
  double* buf;            /* rows from row lo on, 3 each */
  size_t lo, len, cap;
} turnAcc;

typedef struct stream {
  const char* path;
  const gdSensorMap* map;
  gdGaitReadOptions o;
  const gdImuSettings* is;
  gdiFastCsv fc;
  gdiGaitCol gc[NCH];
  size_t ng;
  int have[2][GD_NSEG][6];
  long tc;
  int dst[1024];
  size_t off[1024];
  int use[NCH];           /* channel used by this pass */
  size_t ncols;           /* doubles per parsed row: the ng channels */
  gdiFcsvGroup grp;
  /* the rows rebuilt: delay line for the NaN runs */
  size_t maxgap, D;
  double* ring;           /* D rows of ng raw values */
  double last[NCH];       /* the last value of each channel that was not NaN */
  long run[NCH];          /* first row of its pending NaN run, -1: none */
  double prev[NCH];       /* the previous row as read (map repeats) */
  size_t rep[GD_MAP_MAX_SENSORS];
  size_t nin, nout;       /* rows in, rows rebuilt */
  double* cooked[2][2][GD_NSEG]; /* [gyro/acc][side][seg]: CHUNK rows of 3 */
  size_t nc;              /* rows in cooked */
  int pass, failed;
  gdiFcsvGroup fgrp[4 * GD_NSEG]; /* the sensors' arrays of a chunk (no map) */
  int fslot[2][2][GD_NSEG]; /* [gyro/acc][side][seg]: its group in fgrp, -1: none */
  char why[160];           /* why the file is left to the reader */
  /* the recording's time base (pass 0) */
  size_t n;
  double t0, rate, rate_est;
  size_t k, w;            /* block of the axes, still window */
  size_t nchunk, gap, clen; /* the blocks the axes use (gdi_gait_axis_chunks) */
  double gsum[2][GD_NSEG];
  sensorAcc acc[2][GD_NSEG];
  /* passes 2, 3 */
  const gdGaitInput* in;
  gdGaitResult* r;
  const gdTemporalSettings* ts;
  turnAcc turn[2];
  double progress_base;
  double* tv;             /* pass 0: the time stamps */
  size_t ntv, cap_tv;
} stream;

static gdStatus unsupported(stream* S, const char* why) {
  if (!S->failed) snprintf(S->why, sizeof S->why, "%s", why);
  S->failed = 1;
  return GD_ERR_UNSUPPORTED;
}

/* the still window, the axes' block and the longest NaN run at rate */
static void rate_steps(stream* S) {
  double rate = S->rate;
  size_t n = S->n;
  S->w = (size_t)lround(S->is->still_window * rate);
  if (S->w < 2) S->w = 2;
  S->k = rate > 40.0 ? (size_t)(rate / 20.0) : 1; /* gait.c: AXIS_RATE 20 Hz */
  if ((double)(n / S->k) < 2.0 * (rate / (double)S->k)) S->k = 1;
  S->nchunk = gdi_gait_axis_chunks(n / S->k, rate / (double)S->k, &S->gap, &S->clen);
  S->maxgap = gdi_gait_gap_samples(S->o.max_gap_s, S->rate_est, n);
}

/* ------------------------------------------------------------------------ */
/* the steps on the rebuilt rows: cooked[..][side][seg] hold rows [row0, row0 + m) */

static gdStatus window_push(stream* S, sensorAcc* A, const double* x) {
  size_t j = S->nout % S->w;
  memcpy(A->win + 3 * j, x, 3 * sizeof *x);
  for (int a = 0; a < 3; a++) A->bsum[a] += x[a];
  if ((S->nout + 1) % S->k == 0) {
    /* block b, kept when it lies in one of the chunks */
    size_t b = S->nout / S->k, c = S->nchunk > 1 ? b / S->gap : 0, q = b - c * S->gap;
    if (c < S->nchunk && q < S->clen) {
      for (int a = 0; a < 3; a++) A->blocks[3 * (c * S->clen + q) + a] = A->bsum[a] / (double)S->k;
      A->nb++;
    }
    for (int a = 0; a < 3; a++) A->bsum[a] = 0;
  }
  if (j + 1 < S->w) return GD_OK;
  if (A->nw == A->cap_w) {
    size_t nc = A->cap_w ? 2 * A->cap_w : 4096;
    unsigned char* m = gdi_realloc(A->mark, nc);
    if (m) A->mark = m;
    double* p = m ? gdi_realloc(A->means, 3 * nc * sizeof *p) : NULL;
    if (!p) return GD_ERR_NOMEM;
    A->means = p, A->cap_w = nc;
  }
  A->mark[A->nw] = (unsigned char)gdi_imu_window_still(A->means + 3 * A->nstill, &A->fin, A->win, S->w, S->is);
  A->nstill += A->mark[A->nw++];
  return GD_OK;
}

static gdStatus pass1_rows(stream* S, double* x[2][2][GD_NSEG], size_t m) {
  for (size_t i = 0; i < m; i++, S->nout++) {
    for (int s = 0; s < 2; s++)
      for (int g = 0; g < GD_NSEG; g++) {
        if (S->acc[s][g].on) GD_TRY(window_push(S, &S->acc[s][g], x[0][s][g] + 3 * i));
        const double* f = x[1][s][g];
        if (f && S->have[s][g][3] && S->have[s][g][4] && S->have[s][g][5])
          S->gsum[s][g] += sqrt(f[3 * i] * f[3 * i] + f[3 * i + 1] * f[3 * i + 1] + f[3 * i + 2] * f[3 * i + 2]);
      }
  }
  return GD_OK;
}

/* the finished strides of a leg's turn buffer up to row `upto` (exclusive) */
static gdStatus turns_upto(stream* S, turnAcc* T, size_t upto, int side) {
  gdGaitResult* r = S->r;
  const gdGaitSensor* G = &r->sensor[side][T->g];
  while (T->next < T->ns) {
    size_t j = T->idx[T->next];
    gdStride* st = &r->st[j];
    long i0 = st->hs, i1 = st->next_hs;
    int valid = i0 >= 0 && i1 > i0 && (size_t)i1 <= r->n;
    if (valid && (size_t)i1 > upto) break;
    r->net_rot[j] = NAN;
    if (valid) {
      if ((size_t)i0 < T->lo) return unsupported(S, "strides out of order"); /* strides out of order: not kept */
      gdStride one = *st;
      one.hs = 0, one.next_hs = i1 - i0;
      GD_TRY(gd_temporal_turns(&one, 1, T->buf + 3 * ((size_t)i0 - T->lo), (size_t)(i1 - i0), G->axis.axis, G->bias,
                               r->rate_hz, S->ts, &r->net_rot[j]));
      st->flags = one.flags;
      if (st->flags & GD_STRIDE_TURN) r->n_turn++;
    }
    T->next++;
    /* rows before the next stride are not needed again */
    size_t lo = T->next < T->ns && r->st[T->idx[T->next]].hs > 0 ? (size_t)r->st[T->idx[T->next]].hs : T->lo;
    if (lo > T->lo) {
      size_t drop = lo - T->lo < T->len ? lo - T->lo : T->len;
      memmove(T->buf, T->buf + 3 * drop, 3 * (T->len - drop) * sizeof *T->buf);
      T->len -= drop, T->lo = lo;
    }
  }
  return GD_OK;
}

static gdStatus turn_rows(stream* S, turnAcc* T, int side, const double* x, size_t m) {
  for (size_t i = 0; i < m; i++) {
    size_t row = S->nout + i;
    if (row < T->lo || T->next >= T->ns) continue;
    if (T->len == T->cap) {
      size_t nc = T->cap ? 2 * T->cap : 1024;
      double* p = gdi_realloc(T->buf, 3 * nc * sizeof *p);
      if (!p) return GD_ERR_NOMEM;
      T->buf = p, T->cap = nc;
    }
    if (row != T->lo + T->len) return unsupported(S, "strides out of order");
    memcpy(T->buf + 3 * T->len++, x + 3 * i, 3 * sizeof *x);
    GD_TRY(turns_upto(S, T, row + 1, side));
  }
  return GD_OK;
}

/* pass 2 (thighs 0: shanks and feet) or 3 (thighs, and the turns) */
static gdStatus project_rows(stream* S, double* x[2][GD_NSEG], size_t m, int thighs) {
  gdGaitResult* r = S->r;
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      const gdGaitSensor* G = &r->sensor[s][g];
      if (r->w[s][g] && (g == GD_THIGH) == thighs)
        gd_imu_project(r->w[s][g] + S->nout, x[s][g], m, G->axis.axis, G->bias);
    }
  for (int s = 0; s < 2 && thighs; s++)
    if (S->turn[s].g >= 0) GD_TRY(turn_rows(S, &S->turn[s], s, x[s][S->turn[s].g], m));
  S->nout += m;
  return GD_OK;
}

/* rows [nout, nout + m) rebuilt, x[gyro/acc][side][seg] (3 per row), to the pass's step */
static gdStatus consume(stream* S, double* x[2][2][GD_NSEG], size_t m) {
  return S->pass == 1 ? pass1_rows(S, x, m) : project_rows(S, x[0], m, S->pass == 3);
}

static gdStatus flush_cooked(stream* S) {
  gdStatus st = GD_OK;
  if (!S->nc) return st;
  st = consume(S, S->cooked, S->nc);
  S->nc = 0;
  return st;
}

/* ------------------------------------------------------------------------ */
/* rebuilding the rows: delay line, units, checks */

/* row q of the ring (a row not yet released) */
static double* ring_row(stream* S, size_t q) { return S->ring + (q % S->D) * S->ng; }

/* release row q: scaled and checked into the cooked chunk */
static gdStatus release(stream* S, size_t q) {
  const double* v = ring_row(S, q);
  for (size_t c = 0; c < S->ng; c++) {
    const gdiGaitCol* g = &S->gc[c];
    if (!S->use[c]) continue;
    double x = v[c], y = x * g->factor, lim = g->acc ? GD_GAIT_MAX_ACC : GD_GAIT_MAX_RATE;
    if (!isfinite(x) || fabs(y) > lim) return unsupported(S, "a value out of range or not finite");
    S->cooked[g->acc][g->side][g->seg][3 * S->nc + (size_t)g->axis] = y;
  }
  if (++S->nc == CHUNK) return flush_cooked(S);
  return GD_OK;
}

/* channel c's NaN run before row j filled as fill_gaps does (j = n: the end) */
static void fill_run(stream* S, size_t c, size_t j, double xj, int end) {
  size_t i = (size_t)S->run[c], len = j - i;
  for (size_t q = i; q < j; q++) {
    double* x = &ring_row(S, q)[c];
    if (i == 0) *x = xj;
    else if (end) *x = S->last[c];
    else *x = S->last[c] + (xj - S->last[c]) * (double)(q - i + 1) / (double)(len + 1);
  }
  S->run[c] = -1;
}

/* a map's repeated rows: every channel of a sensor equal to the previous row's */
static void mark_repeats(stream* S, double* v) {
  for (size_t k = 0; S->map && k < S->map->nsensors; k++) {
    int s, g, same = 1;
    size_t nch = 0;
    gd_gait_map_segment(S->map->sensor[k].sensor, &s, &g);
    for (size_t c = 0; c < S->ng; c++)
      if (S->gc[c].side == s && S->gc[c].seg == g) nch++, same &= v[c] == S->prev[c];
    if (nch < 2 || !same || S->nin == 0) continue;
    for (size_t c = 0; c < S->ng; c++)
      if (S->gc[c].side == s && S->gc[c].seg == g) v[c] = NAN;
    S->rep[k] += S->pass == 1;
  }
}

static gdStatus row_in(stream* S, const double* raw) {
  double* v = ring_row(S, S->nin);
  memcpy(v, raw, S->ng * sizeof *v);
  if (S->map) {
    double keep[NCH];
    memcpy(keep, v, S->ng * sizeof *v);
    mark_repeats(S, v);
    memcpy(S->prev, keep, S->ng * sizeof *v);
  }
  size_t j = S->nin++;
  for (size_t c = 0; c < S->ng; c++) {
    if (!S->use[c]) continue;
    if (isnan(v[c])) {
      if (S->run[c] < 0) S->run[c] = (long)j;
      if (j + 1 - (size_t)S->run[c] > S->maxgap) return unsupported(S, "a NaN run longer than max_gap_s");
      continue;
    }
    if (S->run[c] >= 0) fill_run(S, c, j, v[c], 0);
    S->last[c] = v[c];
  }
  /* row j − maxgap is final (a run is at most maxgap long), unless released already (sensor_sink) */
  return j >= S->maxgap && j - S->maxgap == S->nout + S->nc ? release(S, j - S->maxgap) : GD_OK;
}

/* the end of the file: pending runs held at the last value, the rows released */
static gdStatus rows_end(stream* S) {
  for (size_t c = 0; c < S->ng; c++)
    if (S->use[c] && S->run[c] >= 0) {
      if (S->run[c] == 0) return unsupported(S, "a channel of NaN only"); /* a channel of NaN only */
      fill_run(S, c, S->nin, 0.0, 1);
    }
  for (size_t q = S->nout + S->nc; q < S->nin; q++) GD_TRY(release(S, q));
  return flush_cooked(S);
}

static gdStatus sink(void* user, size_t m) {
  stream* S = user;
  for (size_t i = 0; i < m; i++) GD_TRY(row_in(S, S->grp.v + i * S->ncols));
  return GD_OK;
}

/* a chunk parsed into the sensors' arrays (no map): without a NaN and with no
 * NaN run pending, its rows are final as read, and are scaled (and, in pass
 * 1, checked) in place and handed on; else row by row through the delay line */
static gdStatus sensor_sink(void* user, size_t m) {
  stream* S = user;
  double* x[2][2][GD_NSEG];
  for (int a = 0; a < 2; a++)
    for (int s = 0; s < 2; s++)
      for (int g = 0; g < GD_NSEG; g++) x[a][s][g] = S->fslot[a][s][g] >= 0 ? S->fgrp[S->fslot[a][s][g]].v : NULL;
  int pending = 0, nan = 0;
  for (size_t c = 0; c < S->ng; c++) {
    const gdiGaitCol* g = &S->gc[c];
    if (!S->use[c]) continue;
    pending |= S->run[c] >= 0;
    const double* v = x[g->acc][g->side][g->seg] + g->axis;
    for (size_t i = 0; i < m && !nan; i++) nan = isnan(v[3 * i]);
  }
  if (!pending) { /* the rows in the delay line are final */
    for (size_t q = S->nout + S->nc; q < S->nin; q++) GD_TRY(release(S, q));
    GD_TRY(flush_cooked(S));
  }
  if (pending || nan) {
    double raw[NCH];
    for (size_t i = 0; i < m; i++) {
      for (size_t c = 0; c < S->ng; c++)
        if (S->use[c]) raw[c] = x[S->gc[c].acc][S->gc[c].side][S->gc[c].seg][3 * i + (size_t)S->gc[c].axis];
      GD_TRY(row_in(S, raw));
    }
    return GD_OK;
  }
  for (int a = 0; a < 2; a++)
    for (int s = 0; s < 2; s++)
      for (int g = 0; g < GD_NSEG; g++)
        for (int k = 0; k < 3 && x[a][s][g]; k++)
          if (!S->have[s][g][3 * a + k])
            for (size_t i = 0; i < m; i++) x[a][s][g][3 * i + (size_t)k] = 0.0;
  for (size_t c = 0; c < S->ng; c++) {
    const gdiGaitCol* g = &S->gc[c];
    if (!S->use[c]) continue;
    double* v = x[g->acc][g->side][g->seg] + g->axis;
    const double f = g->factor, lim = g->acc ? GD_GAIT_MAX_ACC : GD_GAIT_MAX_RATE;
    S->last[c] = v[3 * (m - 1)];
    int bad = 0;
    for (size_t i = 0; i < m; i++) {
      double y = v[3 * i] * f;
      bad |= !isfinite(v[3 * i]) || fabs(y) > lim;
      v[3 * i] = y;
    }
    if (bad && S->pass == 1) return unsupported(S, "a value out of range or not finite");
  }
  S->nin += m;
  return consume(S, x, m);
}

/* one reading of the file through the steps of S->pass */
/* is channel c read in pass (2: the shanks' and feet's rates, 3: the
 * thighs' and the turns'; a map's repeats need every channel of a sensor) */
static int pass_uses(const stream* S, int pass, size_t c) {
  const gdiGaitCol* g = &S->gc[c];
  if (pass == 1 || S->map) return 1;
  if (g->acc || !S->r->w[g->side][g->seg]) return 0;
  int turn = S->turn[g->side].ns && S->turn[g->side].g == g->seg;
  return pass == 2 ? g->seg != GD_THIGH : g->seg == GD_THIGH || turn;
}

static gdStatus read_pass(stream* S, int pass, double share) {
  S->pass = pass;
  S->nin = S->nout = S->nc = 0;
  for (size_t c = 0; c < S->ng; c++) S->run[c] = -1, S->use[c] = pass_uses(S, pass, c);
  /* the columns the pass parses: its channels (pass 1 also checks the others; the time is read by pass 0) */
  for (size_t j = 0; j < S->fc.hdr->ncols; j++) S->dst[j] = pass == 1 ? -1 : GDI_FCSV_SKIP;
  if (S->tc >= 0) S->dst[S->tc] = GDI_FCSV_SKIP;
  for (size_t c = 0; c < S->ng; c++) S->dst[S->gc[c].col] = S->use[c] ? 0 : GDI_FCSV_SKIP;
  if (pass > 1) GD_TRY(gdi_fcsv_rewind(&S->fc));
  S->fc.progress_lo = S->progress_base, S->fc.progress_hi = S->progress_base + share;
  S->progress_base += share;
  S->grp = (gdiFcsvGroup){S->ncols, NULL};
  size_t rows = 0, ng = 0;
  /* without a map, the rows are parsed straight into the sensors' arrays (sensor_sink) */
  for (int a = 0; a < 2; a++)
    for (int s = 0; s < 2; s++)
      for (int g = 0; g < GD_NSEG; g++) S->fslot[a][s][g] = -1;
  size_t off[1024];
  memcpy(off, S->off, S->fc.hdr->ncols * sizeof *off);
  for (size_t c = 0; c < S->ng && !S->map; c++) {
    const gdiGaitCol* g = &S->gc[c];
    if (!S->use[c]) continue;
    int* slot = &S->fslot[g->acc][g->side][g->seg];
    if (*slot < 0) *slot = (int)ng, S->fgrp[ng++] = (gdiFcsvGroup){3, NULL};
    S->dst[g->col] = *slot, off[g->col] = (size_t)g->axis;
  }
  gdStatus st = S->map ? gdi_fcsv_stream(&S->fc, S->dst, S->off, &S->grp, 1, CHUNK, sink, S, &rows, S->o.progress,
                                         S->o.progress_user)
                       : gdi_fcsv_stream(&S->fc, S->dst, off, S->fgrp, ng, CHUNK, sensor_sink, S, &rows, S->o.progress,
                                         S->o.progress_user);
  if (st == GD_OK) st = rows_end(S);
  if (st == GD_OK && (rows != S->n || S->nout != S->n)) st = unsupported(S, "the file changed between its readings");
  return st;
}

/* ------------------------------------------------------------------------ */
/* the source of gait.c */

static gdStatus src_stats(void* user, gdGaitResult* r, const gdImuSettings* is) {
  stream* S = user;
  (void)is;
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      sensorAcc* A = &S->acc[s][g];
      if (!A->on) continue;
      gdGaitSensor* G = &r->sensor[s][g];
      if (A->st == GD_OK) {
        memcpy(G->bias, A->bias, sizeof A->bias);
        G->n_still = 0;
        for (size_t k = 0; k < A->nw; k++) G->n_still += A->mark[k];
        G->n_still *= S->w;
        G->bias_method = GD_BIAS_STATIONARY;
      } else if (A->st != GD_ERR_NODATA) {
        return A->st;
      }
    }
  return GD_OK;
}

static size_t src_decimated(void* user, int side, int seg, double* out, size_t k, double rate_d) {
  stream* S = user;
  const sensorAcc* A = &S->acc[side][seg];
  (void)k, (void)rate_d;
  memcpy(out, A->blocks, 3 * A->nb * sizeof *out);
  return A->nb;
}

static gdStatus src_rates(void* user, gdGaitResult* r) {
  stream* S = user;
  S->r = r;
  return read_pass(S, 2, 1.0 / 3.0);
}

static gdStatus src_thighs_and_turns(void* user, gdGaitResult* r, const gdTemporalSettings* ts) {
  stream* S = user;
  S->r = r, S->ts = ts;
  int any = 0;
  for (int s = 0; s < 2; s++) {
    turnAcc* T = &S->turn[s];
    any |= r->w[s][GD_THIGH] != NULL;
    T->g = gdi_gait_turn_segment(S->in, s);
    if (!(T->idx = gdi_malloc((r->nst + 1) * sizeof *T->idx))) return GD_ERR_NOMEM;
    for (size_t j = 0; j < r->nst; j++)
      if (r->st[j].side == s) {
        r->net_rot[j] = NAN;
        if (T->g >= 0) T->idx[T->ns++] = j;
      }
    T->lo = T->ns && r->st[T->idx[0]].hs > 0 ? (size_t)r->st[T->idx[0]].hs : 0;
    any |= T->ns > 0;
  }
  if (!any) return GD_OK;
  GD_TRY(read_pass(S, 3, 1.0 / 3.0));
  for (int s = 0; s < 2; s++) GD_TRY(turns_upto(S, &S->turn[s], SIZE_MAX, s));
  return GD_OK;
}

/* ------------------------------------------------------------------------ */

static void stream_free(stream* S) {
  gdi_fcsv_close(&S->fc);
  gdi_free(S->ring);
  gdi_free(S->tv);
  for (int a = 0; a < 2; a++)
    for (int s = 0; s < 2; s++)
      for (int g = 0; g < GD_NSEG; g++) gdi_free(S->cooked[a][s][g]);
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      sensorAcc* A = &S->acc[s][g];
      gdi_free(A->win), gdi_free(A->mark), gdi_free(A->means), gdi_free(A->blocks);
    }
  for (int s = 0; s < 2; s++) gdi_free(S->turn[s].idx), gdi_free(S->turn[s].buf);
}

/* the layout of a parsed row: the channels, then the time */
static gdStatus stream_open(stream* S) {
  char why[512];
  int hr = S->map && S->map->header_rows > 0 ? S->map->header_rows : 1;
  GD_TRY(gdi_fcsv_open(&S->fc, S->path, hr));
  S->fc.threads = S->o.threads;
  const gdTable* h = S->fc.hdr;
  if (h->ncols > 1024) return unsupported(S, "too many columns");
  gdiGaitCol* gc = gdi_calloc(h->ncols + (S->map ? 6 * S->map->nsensors : 0) + 1, sizeof *gc);
  if (!gc) return GD_ERR_NOMEM;
  gdStatus st = gdi_gait_csv_columns(h, S->path, S->map, &S->o, gc, &S->ng, S->have, &S->tc, why, sizeof why);
  if (st == GD_OK && S->ng + 1 > NCH) st = GD_ERR_UNSUPPORTED;
  if (st == GD_OK) memcpy(S->gc, gc, S->ng * sizeof *gc);
  gdi_free(gc);
  if (st != GD_OK) return st == GD_ERR_NOMEM ? st : unsupported(S, "the columns");
  if (S->tc < 0 && !(S->o.rate_hz > 0)) return unsupported(S, "no time column and no rate");
  for (size_t j = 0; j < h->ncols; j++) S->dst[j] = -1, S->off[j] = 0;
  for (size_t c = 0; c < S->ng; c++) {
    if (S->dst[S->gc[c].col] >= 0) return unsupported(S, "a column read twice"); /* a column read twice */
    S->dst[S->gc[c].col] = 0, S->off[S->gc[c].col] = c;
  }
  S->ncols = S->ng;
  /* the rebuilt rows; the statistics of every gyroscope on a leg with a shank or foot */
  for (int a = 0; a < 2; a++)
    for (int s = 0; s < 2; s++)
      for (int g = 0; g < GD_NSEG; g++) {
        int any = S->have[s][g][3 * a] || S->have[s][g][3 * a + 1] || S->have[s][g][3 * a + 2];
        if (any && !(S->cooked[a][s][g] = gdi_calloc(3 * CHUNK, sizeof(double)))) return GD_ERR_NOMEM;
      }
  /* a leg with a 3-axis foot gyroscope and accelerometer and no thigh and
   * shank pair: its stride length (gd_zupt_gait) needs the recording's arrays */
  for (int s = 0; s < 2; s++) {
    const int* f = S->have[s][GD_FOOT];
    int pair = S->cooked[0][s][GD_SHANK] && S->cooked[0][s][GD_THIGH];
    if (!pair && f[0] && f[1] && f[2] && f[3] && f[4] && f[5])
      return unsupported(S, "a foot leg with an accelerometer and no thigh (gd_zupt_gait needs the rates)");
  }
  for (int s = 0; s < 2; s++) {
    int ev = S->cooked[0][s][GD_SHANK] || S->cooked[0][s][GD_FOOT];
    for (int g = 0; g < GD_NSEG; g++) S->acc[s][g].on = ev && S->cooked[0][s][g];
  }
  return GD_OK;
}

/* pass 0's rows: their time stamps appended to S->tv */
static gdStatus time_sink(void* user, size_t m) {
  stream* S = user;
  if (S->tc < 0) return S->ntv += m, GD_OK;
  if (S->ntv + m > S->cap_tv) {
    size_t nc = S->cap_tv ? S->cap_tv + S->cap_tv / 2 + m : S->fc.rows_est + m;
    double* p = gdi_realloc(S->tv, nc * sizeof *p);
    if (!p) return GD_ERR_NOMEM;
    S->tv = p, S->cap_tv = nc;
  }
  memcpy(S->tv + S->ntv, S->grp.v, m * sizeof *S->tv);
  S->ntv += m;
  return GD_OK;
}

/* pass 0: the rows counted, the time stamps read (the other fields are not
 * looked at) and judged as the reader's build() judges them (increasing, no
 * jump resampling could not bridge, even enough not to be resampled); the
 * time base, and the steps that depend on it */
static gdStatus time_base(stream* S) {
  size_t n = 0;
  S->fc.progress_lo = S->fc.progress_hi = 0.0;
  for (size_t j = 0; j < S->fc.hdr->ncols; j++) S->dst[j] = GDI_FCSV_SKIP, S->off[j] = 0;
  if (S->tc >= 0) S->dst[S->tc] = 0;
  S->grp = (gdiFcsvGroup){1, NULL};
  gdStatus st = gdi_fcsv_stream(&S->fc, S->dst, S->off, &S->grp, 1, CHUNK, time_sink, S, &n, NULL, NULL);
  double* tv = S->tv;
  S->tv = NULL;
  S->n = n;
  double rate = S->o.rate_hz > 0 ? S->o.rate_hz : NAN;
  if (st == GD_OK && n < 2) st = unsupported(S, "less than 2 rows");
  if (st == GD_OK && S->tc < 0 && !isfinite(rate)) st = unsupported(S, "no time column and no rate");
  if (st == GD_OK && S->tc >= 0) {
    for (size_t i = 0; i < n; i++) {
      if (S->map) tv[i] *= S->map->time_to_s;
      if (!isfinite(tv[i]) || (i > 0 && !(tv[i] > tv[i - 1]))) st = unsupported(S, "time not increasing");
    }
    /* the intervals in place (the checks below take their largest values: any order) */
    S->t0 = tv[0];
    for (size_t i = 0; i + 1 < n; i++) tv[i] = tv[i + 1] - tv[i];
    S->rate_est = st == GD_OK ? gdi_imu_rate_from_steps(tv, n - 1) : NAN;
    if (st == GD_OK && !(S->rate_est > 0)) st = unsupported(S, "no rate from the time stamps");
    double maxgap = (double)gdi_gait_gap_samples(S->o.max_gap_s, S->rate_est, n), rg = isfinite(rate) ? rate : S->rate_est;
    for (size_t i = 0; i + 1 < n && st == GD_OK; i++)
      if (tv[i] * rg - 1.0 > maxgap + 0.5) st = unsupported(S, "a time jump");
    if (!isfinite(rate)) rate = S->rate_est;
    double dt = 1.0 / rate, worst = 0;
    for (size_t i = 0; i + 1 < n && st == GD_OK; i++) worst = fmax(worst, fabs(tv[i] - dt));
    if (st == GD_OK && worst > 0.01 * dt) st = unsupported(S, "uneven time stamps (resampled)");
  } else {
    S->rate_est = rate;
  }
  gdi_free(tv);
  if (st == GD_OK && (double)n < S->o.min_duration_s * rate) st = unsupported(S, "shorter than min_duration_s");
  if (st != GD_OK) return st;
  for (size_t j = 0; j < S->fc.hdr->ncols; j++) S->dst[j] = -1, S->off[j] = 0;
  for (size_t c = 0; c < S->ng; c++) S->dst[S->gc[c].col] = 0, S->off[S->gc[c].col] = c;
  S->rate = rate;
  rate_steps(S);
  S->D = S->maxgap + 1;
  S->ring = gdi_malloc(S->D * S->ng * sizeof *S->ring);
  if (!S->ring) return GD_ERR_NOMEM;
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      sensorAcc* A = &S->acc[s][g];
      if (!A->on) continue;
      A->win = gdi_malloc(3 * S->w * sizeof *A->win);
      A->blocks = gdi_malloc((3 * S->nchunk * S->clen + 1) * sizeof *A->blocks);
      if (!A->win || !A->blocks) return GD_ERR_NOMEM;
    }
  return gdi_fcsv_rewind(&S->fc);
}

/* after pass 1: the accelerometers' gravity checked as the reader's, the
 * recording described, the still windows finished */
static gdStatus stream_recording(stream* S, gdGaitRecording* rec) {
  size_t n = S->n;
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      int three = S->have[s][g][3] && S->have[s][g][4] && S->have[s][g][5];
      double m = S->gsum[s][g] / (double)n;
      if (three && !(m >= 0.5 * GD_GAIT_STANDARD_GRAVITY && m <= 2.0 * GD_GAIT_STANDARD_GRAVITY))
        return unsupported(S, "an accelerometer's mean magnitude out of range");
    }
  rec->rows = n;
  for (size_t q = 0; S->map && q < S->map->nsensors; q++)
    gdi_gait_repeats_note(rec->note, sizeof rec->note, S->map->sensor[q].sensor, S->rep[q], n,
                          S->o.rate_hz > 0 ? S->o.rate_hz : S->tc >= 0 ? S->rate_est : NAN);
  gdi_gait_describe(rec, S->have, &S->o, n, S->tc >= 0 ? S->t0 : 0.0, S->rate);
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      sensorAcc* A = &S->acc[s][g];
      if (!A->on) continue;
      A->st = A->nw ? gdi_imu_still_finish(A->mark, A->nw, A->means, A->nstill, A->bias, S->is) : GD_ERR_NODATA;
      if (A->nb != S->nchunk * S->clen) return unsupported(S, "the blocks");
    }
  return GD_OK;
}

/* the file-source analysis: GD_ERR_UNSUPPORTED for a file it leaves to the reader */
static gdStatus stream_analyze(gdGaitResult* r, gdGaitRecording* rec, const char* path, const gdSensorMap* map,
                               const gdGaitReadOptions* ro, const gdGaitSettings* s, char* why, size_t why_sz) {
  stream* S = gdi_calloc(1, sizeof *S);
  if (!S) return GD_ERR_NOMEM;
  S->path = path, S->map = map, S->o = *ro, S->in = &rec->in;
  S->is = s && s->imu ? s->imu : &gd_imu_default_settings;
  gdStatus st = stream_open(S);
  if (st == GD_OK) st = time_base(S);
  if (st == GD_OK) st = read_pass(S, 1, 1.0 / 3.0);
  if (st == GD_OK) st = stream_recording(S, rec);
  if (st == GD_OK) {
    gdiGaitSource src = {S, {{0}}, src_stats, src_decimated, src_rates, src_thighs_and_turns};
    for (int a = 0; a < 2; a++)
      for (int g = 0; g < GD_NSEG; g++) src.has[a][g] = S->cooked[0][a][g] != NULL;
    st = gdi_gait_analyze_src(r, &rec->in, &src, NULL, s);
  }
  if (S->failed && st != GD_ERR_NOMEM) st = GD_ERR_UNSUPPORTED;
  if (st == GD_ERR_UNSUPPORTED)
    snprintf(why, why_sz, "%s", S->failed ? S->why : S->fc.why[0] ? S->fc.why : "a sensor without still windows");
  stream_free(S);
  gdi_free(S);
  if (st == GD_OK && ro->progress) ro->progress(ro->progress_user, 1.0, "reading");
  return st;
}

/* the progress of the readings as one non-decreasing bar: a reading's
 * fraction f is reported as lo + (hi − lo)·f */
typedef struct barSlice {
  gdProgressFn fn;
  void* user;
  double lo, hi, last;
} barSlice;

static void bar_slice(void* user, double f, const char* stage) {
  barSlice* b = user;
  b->last = fmax(b->last, b->lo + (b->hi - b->lo) * f);
  b->fn(b->user, b->last, stage);
}

gdStatus gdi_gait_read_analyze_mode(gdGaitResult* r, gdGaitRecording* rec, const char* path, const gdSensorMap* map,
                                    const gdGaitReadOptions* opt, const gdGaitSettings* s, int mode, int* analysed,
                                    char* err, size_t err_sz) {
  if (analysed) *analysed = 0;
  GD_RETURN_IF(!r || !rec || !path, GD_ERR_ARG, err, err_sz, "gait: no result, recording or path");
  memset(r, 0, sizeof *r);
  memset(rec, 0, sizeof *rec);
  gdGaitReadOptions ro;
  GD_TRY(gdi_gait_csv_options(&ro, path, map, opt, err, err_sz));
  barSlice bar = {ro.progress, ro.progress_user, 0.0, 1.0, 0.0};
  if (ro.progress) ro.progress = bar_slice, ro.progress_user = &bar;
  int take = mode == GDI_GAIT_ANALYZE_STREAM;
  if (mode == GDI_GAIT_ANALYZE_AUTO) {
    FILE* f = fopen(path, "rb");
    if (f && fseek(f, 0, SEEK_END) == 0) take = (double)ftell(f) >= STREAM_MIN_BYTES;
    if (f) fclose(f);
  }
  if (take) {
    char why[200] = "";
    gdStatus st = stream_analyze(r, rec, path, map, &ro, s, why, sizeof why);
    if (st != GD_ERR_UNSUPPORTED) {
      if (analysed) *analysed = st != GD_ERR_NOMEM;
      return st == GD_ERR_NOMEM ? gdi_errf(err, err_sz, st, "%s: out of memory", path) : st;
    }
    memset(r, 0, sizeof *r);
    memset(rec, 0, sizeof *rec);
    if (mode == GDI_GAIT_ANALYZE_STREAM) return gdi_errf(err, err_sz, st, "%s: not for the file-source analysis: %s", path, why);
  }
  /* into memory: the bar goes on from where the file source left it */
  bar.lo = bar.last;
  GD_TRY(gdi_gait_read_csv_mode(rec, path, map, &ro, GDI_GAIT_READ_AUTO, err, err_sz));
  if (analysed) *analysed = 1;
  return gd_gait_analyze(r, &rec->in, s);
}

gdStatus gd_gait_read_analyze_csv(gdGaitResult* r, gdGaitRecording* rec, const char* path, const gdSensorMap* map,
                                  const gdGaitReadOptions* opt, const gdGaitSettings* s, int* analysed, char* err,
                                  size_t err_sz) {
  return gdi_gait_read_analyze_mode(r, rec, path, map, opt, s, GDI_GAIT_ANALYZE_AUTO, analysed, err, err_sz);
}
