/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Stride length on 19 real 5 m walks (Marpino Walking-dataset, Young group,
 * GD_SHARED_DATA_DIR/marpino-walking-young; docs/stride-length.md §9): the
 * thigh/shank chord form of the gyroscope pipeline against the foot IMU's
 * zero-velocity-update integration, and both against the 5 m walkway.
 *
 * No per-stride truth exists: each walk is standing, one straight walk of 3-5
 * contacts per foot, standing. What the physics fixes:
 *  - each foot moves from its standing place to its standing place, so the
 *    sum of all its moves (first move from standing, strides, last move into
 *    standing) is the walked distance D, about the 5 m asked for;
 *  - the foot that lands first (the leader) moves one step from standing,
 *    the other two (it passes the leader); the foot that lands last closes
 *    beside the other with one step, the other's last move is two steps;
 *  - the complete strides of a foot (from its first to its last walking heel
 *    strike) therefore sum to D minus 2, 3 or 4 steps: 2.5-4 m, not 5 m.
 *
 * (a) Thigh/shank: gd_gait_analyze on thigh + shank (axes and signs blind,
 *     events from the shank), gd_spatial_compute with gd_spatial_human_settings
 *     (the chord form, as `gaitdyn analyze` does) and Winter's segment lengths
 *     for the group's mean height 1.695 m (thigh 0.245 H, shank 0.246 H;
 *     PROVENANCE gives heights but no file-to-subject mapping). Its strides
 *     cover only the complete strides; the walked distance it implies adds the
 *     uncovered steps at this foot's mean step (half its mean stride).
 * (b) ZUPT: gd_zupt_strides on the foot IMU (gyroscope bias from the foot-only
 *     pipeline, as gd_zupt_gait removes it) over the same walking contacts,
 *     plus a still window of the standing before and after, so its links
 *     measure the first and last moves as well: standing-to-standing = D.
 * Printed per walk and foot, and in total; asserted: the physics above, the
 * walkway and the agreement of (a) and (b) in the mean (bounds in main). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/core/anthro.h"
#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/spatial.h"
#include "gaitdyn/gyro/zupt.h"
#include "marpino_data.h"
#include "test.h"

#define MAXC 16
#define WALKWAY_M 5.0
#define MEAN_HEIGHT_M 1.695 /* PROVENANCE: 20 young subjects, 160-183 cm, mean 169.5 */
#define FOOT_MAX_M 0.28     /* PROVENANCE: foot 22-28 cm */

/* the recording's input with only the segments in mask (bits 1 << GD_THIGH, GD_SHANK, GD_FOOT) */
static gdGaitInput only(const gdGaitRecording* rec, int mask) {
  gdGaitInput in = rec->in;
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++)
      if (!(mask & (1 << g))) in.gyro[s][g] = NULL, in.naxes[s][g] = 0;
  return in;
}

/* one foot of one walk */
typedef struct footWalk {
  double first_ms, last_ms;  /* s, the foot's first and last mid-swing (thigh/shank pipeline) */
  int nc;                    /* walking contacts: its heel strikes between them */
  double hs[MAXC], to[MAXC]; /* s, their heel strike and the toe-off after it */
  int nst, gaps;             /* strides found between consecutive contacts; pairs without one */
  double chord[MAXC];        /* m, (a) from contact k to k+1 (NaN: no stride) */
  double fk[MAXC], both[MAXC]; /* m, the same strides by FK and BOTH with the 0.22 H rocker */
  double chord_alt[MAXC];    /* m, (a) with the midpoints of PROVENANCE's segment-length ranges */
  double chord_end;          /* m, (a) on the pipeline's stride from the last contact into standing */
  double thigh_stance;       /* rad, mean thigh rotation HS -> TO of the complete strides (backward: < 0) */
  double thigh_swing;        /* rad, mean thigh rotation TO -> the shank's MS of the complete strides (the
                                hip's flexion in initial swing: > 0 when the thigh's sign is right) */
  int sign_method;           /* gdSignMethod of the thigh */
  int flagged[2];            /* GD_STRIDE_TERMINAL strides: [0] complete ones, [1] the one into standing */
  double after[2];           /* rad/s, largest |shank rate| 0.25 s to 0.25 s + T/2 after a stride's end:
                                [0] least over the complete strides, [1] most over the one into standing */
  double zupt[MAXC + 1];     /* m, (b) link k: standing -> c1 (k = 0), c_k -> c_k+1, c_n -> standing */
  int lead, close;           /* 1: this foot lands first in the walk / lands last (closes) */
  int clipped;               /* foot accelerometer samples at the ±8 g limit during the walk */
} footWalk;

/* the foot's walking contacts from the thigh/shank pipeline's events */
static void foot_events(footWalk* F, const gdGaitResult* r, int side) {
  memset(F, 0, sizeof *F);
  F->first_ms = INFINITY, F->last_ms = -INFINITY;
  for (size_t e = 0; e < r->nev; e++)
    if (r->ev[e].side == side && r->ev[e].type == GD_EVENT_MS)
      F->first_ms = fmin(F->first_ms, r->ev[e].time), F->last_ms = fmax(F->last_ms, r->ev[e].time);
  for (size_t e = 0; e < r->nev && F->nc < MAXC; e++) {
    const gdEvent* ev = &r->ev[e];
    if (ev->side != side || ev->type != GD_EVENT_HS || ev->time < F->first_ms || ev->time > F->last_ms) continue;
    F->hs[F->nc] = ev->time, F->to[F->nc] = ev->time + 0.4; /* stance >= 0.59 s here (PROVENANCE) */
    for (size_t q = e + 1; q < r->nev && r->ev[q].type != GD_EVENT_MS; q++)
      if (r->ev[q].side == side && r->ev[q].type == GD_EVENT_TO) {
        F->to[F->nc] = r->ev[q].time;
        break;
      }
    F->nc++;
  }
}

/* the pipeline's stride between consecutive contacts k, k+1 into F's arrays */
static void foot_strides(footWalk* F, const gdGaitResult* r, const gdSpatial* sp, const gdSpatial* alt, int side) {
  for (int k = 0; k + 1 < F->nc; k++) {
    F->chord[k] = F->fk[k] = F->both[k] = F->chord_alt[k] = NAN;
    for (size_t j = 0; j < r->nst; j++)
      if (r->st[j].side == side && r->st[j].hs_time == F->hs[k] && r->st[j].next_hs_time == F->hs[k + 1]) {
        F->chord[k] = sp[j].length_chord, F->fk[k] = sp[j].length_fk, F->both[k] = sp[j].length_both;
        F->chord_alt[k] = alt[j].length_chord;
      }
    if (isnan(F->chord[k])) F->gaps++;
    else F->nst++;
  }
  F->chord_end = NAN;
  F->after[0] = INFINITY, F->after[1] = 0;
  for (size_t j = 0; j < r->nst; j++) {
    const gdStride* S = &r->st[j];
    long i0 = lround((S->next_hs_time + 0.25 - r->t0) * r->rate_hz),
         i1 = lround((S->next_hs_time + 0.25 + 0.5 * (S->next_hs_time - S->hs_time) - r->t0) * r->rate_hz);
    if (S->side != side || i1 >= (long)r->n) continue;
    double mx = 0;
    for (long i = i0; i <= i1; i++) mx = fmax(mx, fabs(r->w[side][GD_SHANK][i]));
    int end = F->nc && S->hs_time == F->hs[F->nc - 1];
    F->after[end] = end ? fmax(F->after[1], mx) : fmin(F->after[0], mx);
  }
  F->thigh_stance = F->thigh_swing = 0;
  F->sign_method = (int)r->sensor[side][GD_THIGH].axis.sign_method;
  for (int k = 0; k + 1 < F->nc; k++)
    for (size_t j = 0; j < r->nst; j++)
      if (r->st[j].side == side && r->st[j].hs_time == F->hs[k] && r->st[j].next_hs_time == F->hs[k + 1]) {
        F->thigh_stance += sp[j].thigh_rot_stance / F->nst;
        double rot = 0;
        for (long i = r->st[j].to; i < r->st[j].ms; i++) rot += r->w[side][GD_THIGH][i] / r->rate_hz;
        F->thigh_swing += rot / F->nst;
      }
  for (size_t j = 0; j < r->nst && F->nc; j++) {
    if (r->st[j].side != side) continue;
    int end = r->st[j].hs_time == F->hs[F->nc - 1];
    if (end) F->chord_end = sp[j].length_chord;
    if (r->st[j].flags & GD_STRIDE_TERMINAL) F->flagged[end]++;
  }
}

/* (b): ZUPT from a still window of the standing before (ending 0.25 s before the first
 * mid-swing), over every walking contact's stance, to one of the standing after (from 0.3 s
 * after the last mid-swing) */
static gdStatus foot_zupt(footWalk* F, const gdGaitRecording* rec, const double bias[3], int side) {
  gdStride st[MAXC + 2];
  memset(st, 0, sizeof st);
  int m = 0;
  const gdGaitInput* in = &rec->in;
  double tend = in->t0 + (double)(in->n - 1) / in->rate_hz;
  st[m].hs_time = fmax(in->t0 + 0.2, F->first_ms - 1.5), st[m++].to_time = F->first_ms - 0.25;
  for (int k = 0; k < F->nc; k++) st[m].hs_time = F->hs[k], st[m++].to_time = F->to[k];
  st[m].hs_time = F->last_ms + 0.3, st[m++].to_time = fmin(tend - 0.2, F->last_ms + 1.5);
  for (int k = 0; k + 1 < m; k++) st[k].next_hs_time = st[k + 1].hs_time;
  st[m - 1].next_hs_time = st[m - 1].to_time + 0.01;
  size_t n = in->n;
  double* g = malloc(3 * n * sizeof *g);
  if (!g) return GD_ERR_NOMEM;
  for (size_t i = 0; i < 3 * n; i++) g[i] = in->gyro[side][GD_FOOT][i] - bias[i % 3];
  gdZuptStride z[MAXC + 2];
  const double* a = rec->acc[side][GD_FOOT];
  gdStatus s = gd_zupt_strides(z, st, (size_t)m, g, a, n, in->t0, in->rate_hz, NULL);
  for (int k = 0; k + 1 < m; k++) F->zupt[k] = s == GD_OK ? z[k].length : NAN;
  for (long i = lround((st[0].to_time - in->t0) * in->rate_hz); i < lround((st[m - 1].hs_time - in->t0) * in->rate_hz); i++)
    for (int k = 0; k < 3; k++) F->clipped += fabs(a[3 * i + k]) >= 7.99 * GD_GAIT_STANDARD_GRAVITY;
  free(g);
  return s;
}

/* sum and count of the finite x[0..n) */
static double sumv(const double* x, int n, int* cnt) {
  double s = 0;
  int c = 0;
  for (int k = 0; k < n; k++)
    if (isfinite(x[k])) s += x[k], c++;
  if (cnt) *cnt = c;
  return s;
}

/* running sums of a ratio y/x over strides where both are finite */
typedef struct ratio {
  double s, s2;
  int n;
} ratio;

static void ratio_add(ratio* q, const double* y, const double* x, int n) {
  for (int k = 0; k < n; k++)
    if (isfinite(y[k]) && isfinite(x[k])) q->s += y[k] / x[k], q->s2 += (y[k] / x[k]) * (y[k] / x[k]), q->n++;
}
static double ratio_mean(const ratio* q) { return q->n ? q->s / q->n : NAN; }
static double ratio_sd(const ratio* q) {
  double m = ratio_mean(q);
  return q->n > 1 ? sqrt(fmax(0.0, (q->s2 - q->n * m * m) / (q->n - 1))) : NAN;
}

/* the totals over the walks */
typedef struct totals {
  int walks, contacts, strides, zstrides, gaps, clipped, zlinks, zlinks_ok;
  double chord, zupt;               /* m, sums over the complete strides */
  double d_zupt, d_chord, d_zimpl; /* m, sums over feet of D: measured (b), implied (a), implied (b) */
  int feet;
  double steps_first[2], steps_last[2]; /* ZUPT first/last move in steps: [1] lead/close, [0] other */
  int n_first[2], n_last[2];
  ratio chord_z, alt_z, fk_z, both_z, user_z, user_sf, end_z, fk_ok, both_ok;
  int thigh_fwd;                    /* feet whose thigh turns forward in stance */
  int thigh_wrong;                  /* feet whose thigh turns backward in initial swing (sign wrong) */
  int thigh_stance_sign;            /* feet signed by the stance rule (GD_SIGN_STANCE) */
  double ext_min, swing_min;        /* rad, least thigh extension in stance, least initial-swing flexion */
  int ends, flagged[2];             /* strides into standing; flagged: [0] complete, [1] into standing */
  double after[2];                  /* rad/s, footWalk.after over all feet */
  int user_n, user_sf_n;
  double lr[2];                     /* m, sums of D_left − D_right: [1] walks with the 50 Hz left foot */
  int nlr[2];
} totals;

/* (b) through the user path: gd_zupt_gait on the foot-only pipeline's own strides and events,
 * matched to the walking contacts by heel strike (within 0.15 s) */
/* gd_zupt_gait on a pipeline result rf (the path of `gaitdyn gyro`), matched to the ZUPT over the
 * thigh + shank stances (F->zupt): into *z, its strides counted in *n */
static void user_path(ratio* z, int* n, const footWalk* F, const gdGaitResult* rf, const gdGaitRecording* rec,
                      int side) {
  gdSpatial* zs = calloc(rf->nst + 1, sizeof *zs);
  if (!zs) return;
  gd_spatial_init(zs, rf->st, rf->nst);
  size_t nz = 0;
  GD_CHECK(gd_zupt_gait(zs, &nz, rf, rec, NULL) == GD_OK);
  for (size_t j = 0; j < rf->nst; j++) {
    if (rf->st[j].side != side || !isfinite(zs[j].stride_length)) continue;
    (*n)++;
    for (int k = 0; k + 1 < F->nc; k++)
      if (fabs(rf->st[j].hs_time - F->hs[k]) < 0.15 && fabs(rf->st[j].next_hs_time - F->hs[k + 1]) < 0.15)
        ratio_add(z, &zs[j].stride_length, &F->zupt[k + 1], 1);
  }
  free(zs);
}

/* one walk: both feet, printed, checked, added to T */
static void walk(totals* T, const char* name, footWalk F[2]) {
  int slow = marpino_slow_left_foot(name);
  double d[2];
  for (int s = 0; s < 2; s++) {
    F[s].lead = F[s].hs[0] < F[!s].hs[0];
    F[s].close = F[s].last_ms > F[!s].last_ms;
  }
  for (int s = 0; s < 2; s++) {
    const footWalk* f = &F[s];
    int nz, nl;
    double cs = sumv(f->chord, f->nc - 1, NULL), zs = sumv(f->zupt + 1, f->nc - 1, &nz);
    d[s] = sumv(f->zupt, f->nc + 1, &nl);
    double cmean = cs / f->nst, zmean = zs / nz;
    /* steps no complete stride covers: first and last moves, and 2 per missing stride */
    int unc = (f->lead ? 1 : 2) + (f->close ? 1 : 2) + 2 * f->gaps;
    double dc = cs + unc * cmean / 2, dz = zs + unc * zmean / 2;
    printf("%-11s %s %d %d  %6.3f %6.3f  %5.3f %5.3f  %6.3f  %6.3f %6.3f  %5.3f %5.3f %5.2f %s%s%s\n", name,
           s ? "R" : "L", f->nc, f->nst, cs, zs, f->zupt[0], f->zupt[f->nc], d[s], dc, dz, cmean, zmean, cmean / zmean,
           f->lead ? "lead" : "", f->lead && f->close ? "," : "", f->close ? "close" : "");
    T->contacts += f->nc, T->strides += f->nst, T->zstrides += nz, T->gaps += f->gaps, T->clipped += f->clipped;
    T->chord += cs, T->zupt += zs, T->zlinks += f->nc + 1, T->zlinks_ok += nl;
    T->d_zupt += d[s], T->d_chord += dc, T->d_zimpl += dz, T->feet++;
    T->steps_first[f->lead] += f->zupt[0] / (zmean / 2), T->n_first[f->lead]++;
    T->steps_last[f->close] += f->zupt[f->nc] / (zmean / 2), T->n_last[f->close]++;
    ratio_add(&T->chord_z, f->chord, f->zupt + 1, f->nc - 1);
    ratio_add(&T->alt_z, f->chord_alt, f->zupt + 1, f->nc - 1);
    ratio_add(&T->fk_z, f->fk, f->zupt + 1, f->nc - 1);
    ratio_add(&T->both_z, f->both, f->zupt + 1, f->nc - 1);
    ratio_add(&T->end_z, &f->chord_end, &f->zupt[f->nc], 1);
    T->after[0] = fmin(T->after[0], f->after[0]), T->after[1] = fmax(T->after[1], f->after[1]);
    printf("  thigh: sign %s, stance %+.1f deg, initial swing (TO -> shank MS) %+.1f deg; terminal strides %d "
           "complete, %d into standing (of %d)\n", gd_imu_sign_method_str((gdSignMethod)f->sign_method),
           f->thigh_stance * 180 / GD_PI, f->thigh_swing * 180 / GD_PI, f->flagged[0], f->flagged[1],
           isfinite(f->chord_end));
    T->thigh_stance_sign += f->sign_method == GD_SIGN_STANCE;
    T->ext_min = fmin(T->ext_min, -f->thigh_stance), T->swing_min = fmin(T->swing_min, f->thigh_swing);
    T->ends += isfinite(f->chord_end), T->flagged[0] += f->flagged[0], T->flagged[1] += f->flagged[1];
    /* the criterion of a right sign, apart from the stance rule that sets it: in initial swing,
     * from toe-off to the shank's mid-swing, the hip flexes and the thigh turns forward */
    T->thigh_wrong += f->thigh_swing <= 0;
    if (f->thigh_stance > 0) {
      printf("  %s %s: the thigh turns forward in stance (%+.1f deg)\n", name, s ? "R" : "L",
             f->thigh_stance * 180 / GD_PI);
      T->thigh_fwd++;
    } else {
      ratio_add(&T->fk_ok, f->fk, f->zupt + 1, f->nc - 1);
      ratio_add(&T->both_ok, f->both, f->zupt + 1, f->nc - 1);
    }
    /* PROVENANCE: 3-5 contacts per foot in the walk, every one between two strides found */
    GD_CHECK_MSG(f->nc >= 3 && f->nc <= 5 && f->gaps == 0, "%s %s: %d contacts, %d without a stride", name,
                 s ? "R" : "L", f->nc, f->gaps);
    GD_CHECK_MSG(nl == f->nc + 1, "%s %s: %d of %d ZUPT links", name, s ? "R" : "L", nl, f->nc + 1);
    /* the walk starts and ends within a step of the walkway's ends: |D - 5 m| <= one stride */
    GD_CHECK_MSG(fabs(d[s] - WALKWAY_M) <= zmean, "%s %s: standing to standing %.3f m", name, s ? "R" : "L", d[s]);
  }
  /* the two feet stand side by side before and after: D differs by the stagger of the stance,
   * at most a foot length at each end */
  GD_CHECK_MSG(fabs(d[0] - d[1]) <= 2 * FOOT_MAX_M, "%s: feet %.3f / %.3f m", name, d[0], d[1]);
  T->lr[slow] += d[0] - d[1], T->nlr[slow]++;
  /* the trailing foot passes the leader (two steps against one), the closing foot's last move
   * is one step against the other's two */
  int lead = F[1].lead, close = F[1].close;
  GD_CHECK_MSG(F[lead].zupt[0] < F[!lead].zupt[0], "%s: first moves", name);
  GD_CHECK_MSG(F[close].zupt[F[close].nc] < F[!close].zupt[F[!close].nc], "%s: last moves", name);
  T->walks++;
}

/* read one walk, both pipelines, fill F[2] */
static int analyse(const gdSensorMap* map, const char* name, const double L[2][2], footWalk F[2], totals* T) {
  char err[512] = "";
  gdGaitRecording rec;
  gdStatus st = marpino_read(map, name, &rec, NULL, err, sizeof err);
  GD_CHECK_MSG(st == GD_OK, "%s", err);
  if (st != GD_OK) return 0;
  gdGaitInput ints = only(&rec, 1 << GD_THIGH | 1 << GD_SHANK), infoot = only(&rec, 1 << GD_FOOT);
  gdGaitInput insf = only(&rec, 1 << GD_SHANK | 1 << GD_FOOT); /* no thigh: events from the shank */
  gdGaitResult r, rf, rsf;
  int ok = gd_gait_analyze(&r, &ints, NULL) == GD_OK;
  if (ok && gd_gait_analyze(&rf, &infoot, NULL) != GD_OK) gd_gait_free(&r), ok = 0;
  if (ok && gd_gait_analyze(&rsf, &insf, NULL) != GD_OK) gd_gait_free(&r), gd_gait_free(&rf), ok = 0;
  GD_CHECK_MSG(ok, "%s: gd_gait_analyze", name);
  if (!ok) {
    gd_gait_recording_free(&rec);
    return 0;
  }
  gdSpatial* sp[2] = {calloc(r.nst + 1, sizeof(gdSpatial)), calloc(r.nst + 1, sizeof(gdSpatial))};
  for (int v = 0; v < 2 && sp[0] && sp[1]; v++) {
    gdSpatialInput si;
    memset(&si, 0, sizeof si);
    for (int s = 0; s < 2; s++) {
      si.thigh_rate[s] = r.w[s][GD_THIGH], si.shank_rate[s] = r.w[s][GD_SHANK];
      si.thigh_length[s] = L[v][0], si.shank_length[s] = L[v][1];
    }
    si.n = r.n, si.t0 = r.t0, si.rate_hz = r.rate_hz;
    GD_CHECK(gd_spatial_compute(sp[v], r.st, r.nst, &si, &gd_spatial_human_settings) == GD_OK);
  }
  for (int s = 0; s < 2 && sp[0] && sp[1]; s++) {
    foot_events(&F[s], &r, s);
    foot_strides(&F[s], &r, sp[0], sp[1], s);
    GD_CHECK(foot_zupt(&F[s], &rec, rf.sensor[s][GD_FOOT].bias, s) == GD_OK);
    user_path(&T->user_z, &T->user_n, &F[s], &rf, &rec, s);
    GD_CHECK(rsf.event_segment[s] == GD_SHANK);
    user_path(&T->user_sf, &T->user_sf_n, &F[s], &rsf, &rec, s);
  }
  ok = sp[0] && sp[1];
  free(sp[0]), free(sp[1]);
  gd_gait_free(&r), gd_gait_free(&rf), gd_gait_free(&rsf);
  gd_gait_recording_free(&rec);
  return ok;
}

int main(void) {
  GD_REQUIRE_DATA();
  gdSensorMap map;
  if (!marpino_map_checked(&map)) return gd_test_result();
  /* segment lengths: [0] Winter for the mean height (what the chord uses), [1] the midpoints of
   * PROVENANCE's ranges (thigh 40-55 cm, shank 40-50 cm; definitions not stated) */
  gdAnthroInput ai = gd_anthro_default_input;
  ai.height = MEAN_HEIGHT_M;
  gdSegment th, sh;
  GD_CHECK(gd_anthro_segment(&th, &ai, GD_SEG_THIGH, NULL, 0) == GD_OK);
  GD_CHECK(gd_anthro_segment(&sh, &ai, GD_SEG_SHANK, NULL, 0) == GD_OK);
  const double L[2][2] = {{th.length, sh.length}, {0.475, 0.45}};
  printf("Marpino young: thigh %.3f m, shank %.3f m (Winter, height %.3f m)\n", L[0][0], L[0][1], MEAN_HEIGHT_M);
  printf("walk       foot contacts strides | sum of complete strides: chord ZUPT | ZUPT first last move | "
         "ZUPT standing-to-standing | implied D: chord ZUPT | mean stride: chord ZUPT ratio\n");
  totals T;
  memset(&T, 0, sizeof T);
  T.after[0] = INFINITY;
  T.ext_min = T.swing_min = INFINITY;
  for (size_t tr = 0; tr < MARPINO_NTRIAL; tr++) {
    footWalk F[2];
    if (analyse(&map, marpino_trials[tr], L, F, &T)) walk(&T, marpino_trials[tr], F);
  }
  double dz = T.d_zupt / T.feet, dc = T.d_chord / T.feet, di = T.d_zimpl / T.feet;
  printf("total: %d walks, %d feet, %d walking contacts, %d complete strides (%d by ZUPT), %d without a stride\n",
         T.walks, T.feet, T.contacts, T.strides, T.zstrides, T.gaps);
  printf("  sum of complete strides: chord %.2f m, ZUPT %.2f m; mean stride chord %.3f m, ZUPT %.3f m\n", T.chord,
         T.zupt, T.chord / T.strides, T.zupt / T.zstrides);
  printf("  walked distance D per foot, mean: ZUPT standing to standing %.3f m (%d of %d links), implied by the "
         "complete strides + uncovered steps: chord %.3f m, ZUPT %.3f m\n", dz, T.zlinks_ok, T.zlinks, dc, di);
  printf("  ZUPT first move: lead foot %.2f steps, other %.2f; last move: closing foot %.2f steps, other %.2f\n",
         T.steps_first[1] / T.n_first[1], T.steps_first[0] / T.n_first[0], T.steps_last[1] / T.n_last[1],
         T.steps_last[0] / T.n_last[0]);
  printf("  per stride / ZUPT (mean, SD, n): chord %.3f %.3f %d; chord with PROVENANCE mid-range lengths %.3f %.3f; "
         "FK rocker %.3f %.3f %d; BOTH rocker %.3f %.3f %d\n", ratio_mean(&T.chord_z), ratio_sd(&T.chord_z), T.chord_z.n,
         ratio_mean(&T.alt_z), ratio_sd(&T.alt_z), ratio_mean(&T.fk_z), ratio_sd(&T.fk_z), T.fk_z.n,
         ratio_mean(&T.both_z), ratio_sd(&T.both_z), T.both_z.n);
  printf("  thigh signed by its stances on %d of %d feet; turning forward in stance on %d, backward in initial "
         "swing (sign wrong) on %d; least extension in stance %.1f deg, least flexion in initial swing %.1f deg; "
         "FK / ZUPT %.3f SD %.3f, BOTH / ZUPT %.3f SD %.3f on the feet turning back in stance\n",
         T.thigh_stance_sign, T.feet, T.thigh_fwd, T.thigh_wrong, T.ext_min * 180 / GD_PI, T.swing_min * 180 / GD_PI,
         ratio_mean(&T.fk_ok), ratio_sd(&T.fk_ok), ratio_mean(&T.both_ok), ratio_sd(&T.both_ok));
  printf("  GD_STRIDE_TERMINAL: %d of the %d strides into standing, %d of the %d complete strides\n", T.flagged[1],
         T.ends, T.flagged[0], T.strides);
  printf("  ZUPT by gd_zupt_gait on the foot-only pipeline: %d strides; on %d matched: %.4f +- %.4f of the above\n",
         T.user_n, T.user_z.n, ratio_mean(&T.user_z), ratio_sd(&T.user_z));
  printf("  ZUPT by gd_zupt_gait on the shank + foot pipeline (no thigh, events from the shank): %d strides; on %d "
         "matched: %.4f +- %.4f of the above\n", T.user_sf_n, T.user_sf.n, ratio_mean(&T.user_sf), ratio_sd(&T.user_sf));
  printf("  ZUPT D left − right: %+.3f m on the %d walks with the 50 Hz left foot, %+.3f m on the other %d\n",
         T.lr[1] / T.nlr[1], T.nlr[1], T.lr[0] / T.nlr[0], T.nlr[0]);
  printf("  the pipeline's stride from the last contact into standing: %d of %d feet; chord / ZUPT last move %.3f "
         "SD %.3f\n", T.end_z.n, T.feet, ratio_mean(&T.end_z), ratio_sd(&T.end_z));
  printf("  |shank rate| from 0.25 s to 0.25 s + T/2 after the stride's end: at most %.0f deg/s after those "
         "strides, at least %.0f deg/s after the complete ones\n", T.after[1] * 180 / GD_PI, T.after[0] * 180 / GD_PI);
  printf("  foot accelerometer samples at the 8 g limit during the walks: %d\n", T.clipped);
  GD_CHECK_EQ_INT(T.walks, MARPINO_NTRIAL);
  /* the thigh's sign (gait.h step 5): right on every foot by the initial-swing criterion, and
   * the stance rule's margin (the least extension in stance) above a residual bias's reach */
  GD_CHECK_MSG(T.thigh_stance_sign == T.feet && T.thigh_wrong == 0 && T.thigh_fwd == 0,
               "thigh: %d of %d feet by the stance rule, %d wrong by the initial swing, %d forward in stance",
               T.thigh_stance_sign, T.feet, T.thigh_wrong, T.thigh_fwd);
  GD_CHECK_MSG(T.ext_min * 180 / GD_PI >= 3 && T.swing_min * 180 / GD_PI >= 5, "margins %.1f / %.1f deg",
               T.ext_min * 180 / GD_PI, T.swing_min * 180 / GD_PI);
  /* every stride into standing is terminal, no complete stride is */
  GD_CHECK_MSG(T.flagged[1] == T.ends && T.flagged[0] == 0, "terminal: %d of %d into standing, %d complete",
               T.flagged[1], T.ends, T.flagged[0]);
  /* the walkway: the group walks 5 m; the mean of the walks' distances within 10 % of it (each
   * walk is allowed a step off at either end, above; their mean half a step) */
  GD_CHECK_MSG(fabs(dz - WALKWAY_M) <= 0.1 * WALKWAY_M, "ZUPT standing to standing %.3f m", dz);
  /* the step accounting: the leader's first and the closer's last move are one step, the
   * other foot's two (nearest whole number of steps; initiation and termination steps are
   * shorter than steady ones, so fractions below 1 and 2) */
  for (int k = 0; k < 2; k++) {
    double f = T.steps_first[k] / T.n_first[k], l = T.steps_last[k] / T.n_last[k];
    GD_CHECK_MSG(fabs(f - (2 - k)) < 0.5 && fabs(l - (2 - k)) < 0.5, "first %.2f, last %.2f steps", f, l);
  }
  /* (a) against the walkway: the implied distance counts the uncovered steps as steady ones
   * (an overestimate by the shorter first and last steps); within 20 %: the walkway's 10 %
   * plus the chord form's end-to-end error on real kinematics with detected events (up to
   * 12 % per stride, docs/stride-length.md §6) */
  GD_CHECK_MSG(fabs(dc - WALKWAY_M) <= 0.2 * WALKWAY_M, "chord implied %.3f m", dc);
  /* agreement of (a) and (b) on the same 106 strides of 19 subjects: the mean ratio within
   * 10 % (the segment lengths of the group's mean height are right on average; the methods'
   * own biases are a few % each: ZUPT −1.2 % on gaitmap, chord −3.5..+1.5 % with reference
   * events, +0.7 % for the shank's −4.4 ms heel-strike bias here); the per-stride SD within
   * 15 % (the subjects' heights 160-183 cm: ±7 %, the feet's heel-strike offsets −71..+38 ms
   * at −0.15 %/ms, ZUPT 3.4 % and the chord 1.8 % RMS per stride: 10 % summed in squares, and
   * the thigh's own stance rotation, which the chord form takes and ZUPT does not see) */
  GD_CHECK_MSG(T.chord_z.n == T.strides && fabs(ratio_mean(&T.chord_z) - 1) <= 0.10 && ratio_sd(&T.chord_z) <= 0.15,
               "chord/ZUPT %.3f SD %.3f over %d", ratio_mean(&T.chord_z), ratio_sd(&T.chord_z), T.chord_z.n);
  GD_CHECK_MSG(fabs(T.chord / T.zupt - 1) <= 0.10, "sums %.2f / %.2f m", T.chord, T.zupt);
  /* ZUPT depends on the stances, not on which detector found them: its own foot events give
   * the same strides (gd_zupt_gait, the path of `gaitdyn gyro` for foot-only legs) */
  GD_CHECK_MSG(T.user_z.n >= 90 && fabs(ratio_mean(&T.user_z) - 1) <= 0.01, "user path %.4f over %d",
               ratio_mean(&T.user_z), T.user_z.n);
  /* and a leg with a shank and a foot but no thigh gets it from the foot over the shank's strides */
  GD_CHECK_MSG(T.user_sf.n >= 90 && fabs(ratio_mean(&T.user_sf) - 1) <= 0.01, "shank + foot path %.4f over %d",
               ratio_mean(&T.user_sf), T.user_sf.n);
  return gd_test_result();
}
