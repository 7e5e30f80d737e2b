/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of src/gyro/gait.c: the whole gyroscope pipeline on the synthetic walker
 * (synth.h, exact events and stride time) with 3-axis thigh and shank
 * gyroscopes mounted at arbitrary orientations, out-of-plane motion, noise
 * and bias; with and without standing; errors. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/synth.h"
#include "gaitdyn/gyro/virtual_imu.h"
#include "core/internal.h"
#include "test.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define DEG (M_PI / 180.0)

/* sensor-frame sagittal axis by least squares: gyro3 · a ≈ gyro (exact sagittal rate) */
static void true_axis(double a[3], const double* g3, const double* g, size_t n) {
  double A[9] = {0}, b[3] = {0};
  for (size_t i = 0; i < n; i++)
    for (int r = 0; r < 3; r++) {
      b[r] += g3[3 * i + r] * g[i];
      for (int c = 0; c < 3; c++) A[3 * r + c] += g3[3 * i + r] * g3[3 * i + c];
    }
  /* Cramer's rule */
  double d = A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) + A[2] * (A[3] * A[7] - A[4] * A[6]);
  for (int k = 0; k < 3; k++) {
    double M[9];
    memcpy(M, A, sizeof M);
    for (int r = 0; r < 3; r++) M[3 * r + k] = b[r];
    a[k] = (M[0] * (M[4] * M[8] - M[5] * M[7]) - M[1] * (M[3] * M[8] - M[5] * M[6]) + M[2] * (M[3] * M[7] - M[4] * M[6])) / d;
  }
  double nn = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  for (int k = 0; k < 3; k++) a[k] /= nn;
}

static double ang(const double a[3], const double b[3]) {
  double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return acos(fmax(-1, fmin(1, d))) / DEG;
}

static void run(int with_standing) {
  gdSynthSettings s = gd_synth_default_settings;
  s.n_strides = 20;
  s.mount_thigh[0] = 0.9, s.mount_thigh[1] = -1.7, s.mount_thigh[2] = 0.4;
  s.mount_shank[0] = -2.1, s.mount_shank[1] = 0.6, s.mount_shank[2] = 1.2;
  s.out_of_plane = 0.6;
  s.noise.seed = 3;
  s.noise.gyro_noise = 0.7 * DEG;
  s.noise.gyro_bias = 3.0 * DEG;
  gdSynthTrial tr;
  GD_CHECK_EQ_INT(gd_synth_walk(&tr, &s), GD_OK);
  size_t n = tr.n, pad = with_standing ? (size_t)(3 * tr.rate_hz) : 0;
  size_t m = n + 2 * pad;

  /* inputs: optional standing before and after (bias + noise only) */
  double* g[2][2];
  unsigned long long q = 11;
  for (int side = 0; side < 2; side++)
    for (int seg = 0; seg < 2; seg++) {
      const gdSynthSegment* S = seg ? &tr.leg[side].shank : &tr.leg[side].thigh;
      g[side][seg] = gdi_malloc(3 * m * sizeof(double));
      /* the bias of the channel: mean of gyro3 − R·exact over the trial is
       * not known here, so standing samples repeat the first sample's bias
       * estimate from the synthetic noise model: use the mean residual */
      double bias[3] = {0, 0, 0};
      double a[3];
      true_axis(a, S->gyro3, S->gyro, n);
      for (size_t i = 0; i < n; i++)
        for (int k = 0; k < 3; k++) bias[k] += (S->gyro3[3 * i + k] - a[k] * S->gyro[i]) / (double)n;
      for (size_t i = 0; i < m; i++)
        for (int k = 0; k < 3; k++) {
          if (i >= pad && i < pad + n) g[side][seg][3 * i + k] = S->gyro3[3 * (i - pad) + k];
          else {
            q = q * 6364136223846793005ULL + 1442695040888963407ULL;
            g[side][seg][3 * i + k] = bias[k] + 0.7 * DEG * (((double)(q >> 11) / 9007199254740992.0) - 0.5) * 3.46;
          }
        }
    }
  gdGaitInput in;
  memset(&in, 0, sizeof in);
  for (int side = 0; side < 2; side++)
    for (int seg = 0; seg < 2; seg++) in.gyro[side][seg] = g[side][seg], in.naxes[side][seg] = 3;
  in.n = m, in.t0 = -(double)pad / tr.rate_hz, in.rate_hz = tr.rate_hz;
  gdGaitResult r;
  GD_CHECK_EQ_INT(gd_gait_analyze(&r, &in, NULL), GD_OK);

  /* axes */
  double worst = 0;
  for (int side = 0; side < 2; side++)
    for (int seg = 0; seg < 2; seg++) {
      const gdSynthSegment* S = seg ? &tr.leg[side].shank : &tr.leg[side].thigh;
      double a[3];
      true_axis(a, S->gyro3, S->gyro, n);
      double e = ang(r.sensor[side][seg].axis.axis, a);
      worst = fmax(worst, e);
      GD_CHECK_EQ_INT(r.sensor[side][seg].axis.method, GD_AXIS_HINGE);
      GD_CHECK_EQ_INT(r.sensor[side][seg].bias_method, with_standing ? GD_BIAS_STATIONARY : GD_BIAS_PERIODIC);
    }

  /* events against the walker's */
  double sum[3] = {0}, mx[3] = {0}, sg[3] = {0};
  int cnt[3] = {0}, missed = 0, tot = 0;
  for (int side = 0; side < 2; side++) {
    const gdSynthLeg* L = &tr.leg[side];
    for (size_t i = 0; i < L->n_events; i++) {
      const gdEvent* e = &L->events[i];
      if (e->time < 0.3 || e->time > (double)(n - 1) / tr.rate_hz - 0.3) continue;
      tot++;
      long best = -1;
      for (size_t j = 0; j < r.nev; j++)
        if (r.ev[j].side == side && r.ev[j].type == e->type && fabs(r.ev[j].time - e->time) < 0.15 &&
            (best < 0 || fabs(r.ev[j].time - e->time) < fabs(r.ev[best].time - e->time)))
          best = (long)j;
      if (best < 0) {
        missed++;
        continue;
      }
      double d = r.ev[best].time - e->time;
      sum[e->type] += fabs(d), sg[e->type] += d, cnt[e->type]++;
      mx[e->type] = fmax(mx[e->type], fabs(d));
    }
  }
  printf("synth walker%s: axis worst %.2f deg; events %d truth, %d missed, %zu detected; "
         "HS mean|e| %.1f ms (signed %+.1f), TO %.1f ms (%+.1f), MS %.1f ms (%+.1f)\n",
         with_standing ? " + standing" : "", worst, tot, missed, r.nev, 1e3 * sum[0] / cnt[0],
         1e3 * sg[0] / cnt[0], 1e3 * sum[1] / cnt[1], 1e3 * sg[1] / cnt[1], 1e3 * sum[2] / cnt[2],
         1e3 * sg[2] / cnt[2]);
  /* the walker's out-of-plane wobble is not a knee hinge, so the hinge fit
   * is only approximate here (docs/gyro.md) */
  GD_CHECK(worst < 8.0);
  GD_CHECK_EQ_INT(missed, 0);
  /* MS is the peak forward shank rate by definition: within one sample.
   * (HS/TO of this point-foot walker are not comparable with real contacts:
   * no heel rise or push-off, the ankle leaves the ground at rest) */
  GD_CHECK(sum[2] / cnt[2] < 0.010);

  /* temporal parameters against the walker's constants */
  GD_CHECK(r.nst >= 34);
  /* median stride time (the abrupt standing-to-walking edges of the padded
   * trial give a few odd strides), mean stance */
  double sf_mean = 0, tmp[128];
  size_t nt = 0;
  for (size_t j = 0; j < r.nst; j++) {
    sf_mean += r.tp[j].stance_pct / r.nst;
    if (nt < 128) tmp[nt++] = r.tp[j].stride_time;
  }
  for (size_t a = 1; a < nt; a++)
    for (size_t b = a; b > 0 && tmp[b - 1] > tmp[b]; b--) {
      double x = tmp[b];
      tmp[b] = tmp[b - 1], tmp[b - 1] = x;
    }
  double st_mean = nt ? tmp[nt / 2] : NAN;
  printf("  strides %zu: median stride time %.4f s (truth %.4f), stance %.1f %% (truth %.1f %%), bouts %d, turns %zu\n",
         r.nst, st_mean, tr.stride_time, sf_mean, 100 * tr.stance_fraction, r.nbout, r.n_turn);
  GD_CHECK_NEAR(st_mean, tr.stride_time, 0.002);
  GD_CHECK_EQ_INT(r.nbout, 1);
  GD_CHECK_EQ_INT(r.n_turn, 0);
  GD_CHECK(with_standing ? r.still_s > 5.0 : r.still_s < 0.5);

  /* thigh signs by the stance rule, checked against the walker's own sagittal rate */
  for (int side = 0; side < 2; side++) {
    double a[3];
    true_axis(a, tr.leg[side].thigh.gyro3, tr.leg[side].thigh.gyro, n);
    const gdImuAxis* A = &r.sensor[side][GD_THIGH].axis;
    GD_CHECK_EQ_INT(A->sign_method, GD_SIGN_STANCE);
    GD_CHECK(A->axis[0] * a[0] + A->axis[1] * a[1] + A->axis[2] * a[2] > 0.9);
    GD_CHECK(r.sensor[side][GD_THIGH].sign_score > 10 * DEG);
  }
  /* terminal strides: none in a walk without standing; with standing only a stride that
   * ends or starts within a stride of the standing */
  double w_end = (double)(n - 1) / tr.rate_hz;
  size_t n_term = 0, inner = 0;
  for (size_t j = 0; j < r.nst; j++) {
    if (!(r.st[j].flags & GD_STRIDE_TERMINAL)) continue;
    n_term++;
    inner += r.st[j].next_hs_time < w_end - tr.stride_time && r.st[j].hs_time > tr.stride_time;
  }
  printf("  thigh sign by %s, extension per stance %.1f / %.1f deg; terminal strides %zu\n",
         gd_imu_sign_method_str(r.sensor[0][GD_THIGH].axis.sign_method), r.sensor[0][GD_THIGH].sign_score / DEG,
         r.sensor[1][GD_THIGH].sign_score / DEG, n_term);
  GD_CHECK_EQ_INT((int)n_term, (int)r.n_terminal);
  GD_CHECK_EQ_INT((int)inner, 0);
  if (!with_standing) GD_CHECK_EQ_INT((int)n_term, 0);

  gd_gait_free(&r);
  for (int side = 0; side < 2; side++)
    for (int seg = 0; seg < 2; seg++) gdi_free(g[side][seg]);
  gd_synth_free(&tr);
}

/* a foot sensor beside thigh and shank (right leg), and a foot with a thigh
 * but no shank (left leg): the foot gives the events (foot rules), is signed
 * by its shank where there is one, else by its own rule; a thigh without its
 * shank is left out. The "foot" here is the walker's shank motion seen by a
 * second, differently mounted sensor (a stand-in: what is tested is the
 * plumbing and the signs, the foot rules on real feet in test_events_gaitmap) */
/* the events of `side` in a and in b: the same times and types, in the same order */
static int same_side_events(const gdGaitResult* a, const gdGaitResult* b, int side) {
  size_t i = 0, j = 0;
  for (;;) {
    while (i < a->nev && a->ev[i].side != side) i++;
    while (j < b->nev && b->ev[j].side != side) j++;
    if (i == a->nev || j == b->nev) return i == a->nev && j == b->nev;
    if (a->ev[i].time != b->ev[j].time || a->ev[i].type != b->ev[j].type) return 0;
    i++, j++;
  }
}

static void test_foot(void) {
  gdSynthSettings s = gd_synth_default_settings;
  s.n_strides = 12;
  s.mount_shank[0] = -2.1, s.mount_shank[1] = 0.6, s.mount_shank[2] = 1.2;
  s.noise.seed = 5;
  s.noise.gyro_noise = 0.5 * DEG;
  gdSynthTrial tr;
  GD_CHECK_EQ_INT(gd_synth_walk(&tr, &s), GD_OK);
  size_t n = tr.n;
  double* foot[2];
  double R[9];
  static const double v[2][3] = {{2.5, -0.4, 0.9}, {-1.1, 2.2, -0.7}};
  for (int side = 0; side < 2; side++) {
    const double* sh = tr.leg[side].shank.gyro3;
    foot[side] = gdi_malloc(3 * n * sizeof(double));
    gd_virtual_imu_rotation(R, v[side]);
    for (size_t i = 0; i < n; i++)
      for (int k = 0; k < 3; k++)
        foot[side][3 * i + k] = R[3 * k] * sh[3 * i] + R[3 * k + 1] * sh[3 * i + 1] + R[3 * k + 2] * sh[3 * i + 2];
  }
  gdGaitInput in;
  memset(&in, 0, sizeof in);
  in.gyro[GD_RIGHT][GD_THIGH] = tr.leg[GD_RIGHT].thigh.gyro3, in.naxes[GD_RIGHT][GD_THIGH] = 3;
  in.gyro[GD_RIGHT][GD_SHANK] = tr.leg[GD_RIGHT].shank.gyro3, in.naxes[GD_RIGHT][GD_SHANK] = 3;
  in.gyro[GD_RIGHT][GD_FOOT] = foot[GD_RIGHT], in.naxes[GD_RIGHT][GD_FOOT] = 3;
  in.gyro[GD_LEFT][GD_THIGH] = tr.leg[GD_LEFT].thigh.gyro3, in.naxes[GD_LEFT][GD_THIGH] = 3;
  in.gyro[GD_LEFT][GD_FOOT] = foot[GD_LEFT], in.naxes[GD_LEFT][GD_FOOT] = 3;
  in.n = n, in.t0 = 0.0, in.rate_hz = tr.rate_hz;
  gdGaitResult r;
  /* a leg with a shank and a foot: events from the shank by default, from the foot on request; a
   * leg with a foot alone: from the foot either way */
  GD_CHECK_EQ_INT(gd_gait_analyze(&r, &in, NULL), GD_OK);
  GD_CHECK_EQ_INT(r.event_segment[GD_RIGHT], GD_SHANK);
  GD_CHECK_EQ_INT(r.event_segment[GD_LEFT], GD_FOOT);
  GD_CHECK_EQ_INT(r.toe_off_marker[GD_RIGHT], GD_TO_MARKER_KNEE_FOOT);
  GD_CHECK_EQ_INT(r.toe_off_marker[GD_LEFT], GD_TO_MARKER_FOOT_RULES);
  gdGaitResult rs;
  gdGaitInput shank_only = in;
  shank_only.gyro[GD_RIGHT][GD_FOOT] = NULL, shank_only.naxes[GD_RIGHT][GD_FOOT] = 0;
  GD_CHECK_EQ_INT(gd_gait_analyze(&rs, &shank_only, NULL), GD_OK);
  /* the right leg's heel strikes and mid-swings are those of its shank without the foot, its
   * toe-offs the mean of the knee's marker (without the foot) and the foot's toe-off (the foot
   * alone, foot rules); with to_foot 0 every event is the shank's without the foot */
  gdGaitInput foot_only = in;
  foot_only.gyro[GD_RIGHT][GD_THIGH] = foot_only.gyro[GD_RIGHT][GD_SHANK] = NULL;
  foot_only.naxes[GD_RIGHT][GD_THIGH] = foot_only.naxes[GD_RIGHT][GD_SHANK] = 0;
  gdGaitSettings no_foot = gd_gait_default_settings;
  no_foot.to_foot = 0;
  gdGaitResult rf, rn;
  GD_CHECK_EQ_INT(gd_gait_analyze(&rf, &foot_only, NULL), GD_OK);
  GD_CHECK_EQ_INT(gd_gait_analyze(&rn, &in, &no_foot), GD_OK);
  GD_CHECK(rn.toe_off_marker[GD_RIGHT] == GD_TO_MARKER_KNEE && rs.toe_off_marker[GD_RIGHT] == GD_TO_MARKER_KNEE);
  int same = 1, nto_r = 0, mean_to = 0;
  for (size_t i = 0, j = 0; i < r.nev || j < rs.nev;) {
    if (i < r.nev && r.ev[i].side != GD_RIGHT) { i++; continue; }
    if (j < rs.nev && rs.ev[j].side != GD_RIGHT) { j++; continue; }
    int ok = i < r.nev && j < rs.nev && r.ev[i].type == rs.ev[j].type;
    if (ok && r.ev[i].type == GD_EVENT_TO) {
      double best = INFINITY; /* the foot's toe-off nearest to the knee's */
      for (size_t k = 0; k < rf.nev; k++)
        if (rf.ev[k].side == GD_RIGHT && rf.ev[k].type == GD_EVENT_TO &&
            fabs(rf.ev[k].time - rs.ev[j].time) < fabs(best - rs.ev[j].time))
          best = rf.ev[k].time;
      nto_r++;
      mean_to += fabs(best - rs.ev[j].time) <= GD_TO_FOOT_WINDOW_S &&
                 fabs(r.ev[i].time - 0.5 * (rs.ev[j].time + best)) < 1e-9 && r.ev[i].time != rs.ev[j].time;
    } else {
      same &= ok && r.ev[i].time == rs.ev[j].time;
    }
    i++, j++;
  }
  printf("thigh + shank + foot: %d of %d right toe-offs the mean of the knee's and the foot's\n", mean_to, nto_r);
  GD_CHECK(same && nto_r >= 10 && mean_to >= nto_r - 1);
  GD_CHECK(same_side_events(&rn, &rs, GD_RIGHT));
  gd_gait_free(&rf);
  gd_gait_free(&rn);
  gd_gait_free(&rs);
  gd_gait_free(&r);
  /* the right leg with its shank and foot but no thigh: the shank's heel strikes, the foot's
   * toe-offs (to_foot; 0: the shank's valleys); this foot turns as the shank 3 samples later, so
   * its toe-offs are the shank's valleys 3 samples later */
  double* late = gdi_malloc(3 * n * sizeof(double));
  for (size_t i = 0; late && i < 3 * n; i++) late[i] = foot[GD_RIGHT][i >= 9 ? i - 9 : i % 3];
  gdGaitInput sf = shank_only, fo = in;
  sf.gyro[GD_RIGHT][GD_THIGH] = NULL, sf.naxes[GD_RIGHT][GD_THIGH] = 0;
  sf.gyro[GD_RIGHT][GD_FOOT] = late, sf.naxes[GD_RIGHT][GD_FOOT] = 3;
  fo.gyro[GD_RIGHT][GD_FOOT] = late;
  fo.gyro[GD_RIGHT][GD_THIGH] = fo.gyro[GD_RIGHT][GD_SHANK] = NULL;
  fo.naxes[GD_RIGHT][GD_THIGH] = fo.naxes[GD_RIGHT][GD_SHANK] = 0;
  gdGaitInput so = sf; /* the shank alone, for its valleys */
  so.gyro[GD_RIGHT][GD_FOOT] = NULL, so.naxes[GD_RIGHT][GD_FOOT] = 0;
  gdGaitResult rsf, rfo, rso, rv;
  gdGaitSettings nv = gd_gait_default_settings;
  nv.to_foot = 0;
  GD_CHECK_EQ_INT(gd_gait_analyze(&rsf, &sf, NULL), GD_OK);
  GD_CHECK_EQ_INT(gd_gait_analyze(&rfo, &fo, NULL), GD_OK);
  GD_CHECK_EQ_INT(gd_gait_analyze(&rso, &so, NULL), GD_OK);
  GD_CHECK_EQ_INT(gd_gait_analyze(&rv, &sf, &nv), GD_OK);
  GD_CHECK_EQ_INT(rsf.event_segment[GD_RIGHT], GD_SHANK);
  int nto = 0, from_foot = 0, hs_same = 1, valleys = 1;
  for (size_t i = 0, j = 0; i < rsf.nev; i++) {
    const gdEvent* e = &rsf.ev[i];
    if (e->side != GD_RIGHT || e->type == GD_EVENT_MS) continue;
    while (j < rso.nev && (rso.ev[j].side != GD_RIGHT || rso.ev[j].type != e->type)) j++;
    if (e->type == GD_EVENT_HS) hs_same &= j < rso.nev && rso.ev[j].time == e->time;
    if (e->type == GD_EVENT_TO) {
      nto++;
      for (size_t k = 0; k < rfo.nev; k++)
        from_foot += rfo.ev[k].side == GD_RIGHT && rfo.ev[k].type == GD_EVENT_TO && rfo.ev[k].time == e->time;
    }
    j++;
  }
  for (size_t i = 0; i < rv.nev && i < rso.nev; i++) valleys &= rv.ev[i].time == rso.ev[i].time;
  int moved = 0; /* right toe-offs 3 samples after the shank's valleys */
  for (size_t i = 0, j = 0; i < rsf.nev; i++) {
    if (rsf.ev[i].side != GD_RIGHT || rsf.ev[i].type != GD_EVENT_TO) continue;
    while (j < rso.nev && (rso.ev[j].side != GD_RIGHT || rso.ev[j].type != GD_EVENT_TO)) j++;
    moved += j < rso.nev && fabs(rsf.ev[i].time - rso.ev[j].time - 3.0 / tr.rate_hz) < 1e-6;
    j++;
  }
  printf("shank + foot, no thigh: %d of %d right toe-offs the foot's, %d at the shank's valleys + 3 samples\n",
         from_foot, nto, moved);
  GD_CHECK(moved >= nto - 1);
  GD_CHECK_MSG(hs_same && nto >= 10 && from_foot >= nto - 1, "HS same %d, %d of %d toe-offs the foot's", hs_same,
               from_foot, nto);
  GD_CHECK(valleys && rv.nev == rso.nev);
  GD_CHECK(rsf.toe_off_marker[GD_RIGHT] == GD_TO_MARKER_FOOT && rv.toe_off_marker[GD_RIGHT] == GD_TO_MARKER_VALLEY);
  GD_CHECK(rso.toe_off_marker[GD_RIGHT] == GD_TO_MARKER_VALLEY && rfo.toe_off_marker[GD_RIGHT] == GD_TO_MARKER_FOOT_RULES);
  GD_CHECK(!strcmp(gd_gait_toe_off_marker_str(GD_TO_MARKER_KNEE), "the knee's flexion-rate peak"));
  GD_CHECK(!strcmp(gd_gait_toe_off_marker_str(-1), "?") && !strcmp(gd_gait_toe_off_marker_str(6), "?"));
  gd_gait_free(&rsf), gd_gait_free(&rfo), gd_gait_free(&rso), gd_gait_free(&rv);
  gdi_free(late);
  gdEvent e1 = {.time = 1.0, .index = 100, .type = GD_EVENT_TO, .side = GD_RIGHT};
  GD_CHECK_EQ_INT(gd_events_refine_to_foot(&e1, 1, GD_RIGHT, NULL, n, 0.0, tr.rate_hz, NULL, NULL), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_events_refine_to_foot(&e1, 1, GD_RIGHT, foot[GD_RIGHT], n, 0.0, 0.0, NULL, NULL), GD_ERR_ARG);
  const double bad_weight[3] = {0.0, 1.5, NAN};
  for (int k = 0; k < 3; k++)
    GD_CHECK_EQ_INT(gd_events_fuse_to_foot(&e1, 1, GD_RIGHT, foot[GD_RIGHT], n, 0.0, tr.rate_hz, NULL, bad_weight[k],
                                           NULL), GD_ERR_ARG);
  GD_CHECK(e1.time == 1.0 && e1.index == 100);

  gdGaitSettings gs = gd_gait_default_settings;
  gs.events_from = 7; /* not a segment */
  GD_CHECK_EQ_INT(gd_gait_analyze(&r, &in, &gs), GD_ERR_ARG);
  gs.events_from = GD_FOOT;
  GD_CHECK_EQ_INT(gd_gait_analyze(&r, &in, &gs), GD_OK);
  GD_CHECK_EQ_INT(r.event_segment[GD_RIGHT], GD_FOOT);
  GD_CHECK_EQ_INT(r.event_segment[GD_LEFT], GD_FOOT);
  GD_CHECK_EQ_INT(r.sensor[GD_RIGHT][GD_FOOT].axis.sign_method, GD_SIGN_PARTNER);
  GD_CHECK_EQ_INT(r.sensor[GD_LEFT][GD_FOOT].axis.sign_method, GD_SIGN_SKEW_FOOT);
  /* the thigh and shank of the right leg are there for stride length; the left thigh is not */
  GD_CHECK(r.w[GD_RIGHT][GD_THIGH] && r.w[GD_RIGHT][GD_SHANK] && r.w[GD_RIGHT][GD_FOOT]);
  GD_CHECK(!r.w[GD_LEFT][GD_THIGH] && !r.sensor[GD_LEFT][GD_THIGH].present && r.w[GD_LEFT][GD_FOOT]);
  /* the right "foot" is the shank's motion: signed by the shank, they agree */
  double c = 0, a = 0, b = 0;
  for (size_t i = 0; r.w[GD_RIGHT][GD_FOOT] && r.w[GD_RIGHT][GD_SHANK] && i < n; i++) {
    double x = r.w[GD_RIGHT][GD_FOOT][i], y = r.w[GD_RIGHT][GD_SHANK][i];
    c += x * y, a += x * x, b += y * y;
  }
  GD_CHECK_MSG(c / sqrt(a * b) > 0.99, "foot/shank r = %.3f", c / sqrt(a * b));
  size_t nst[2] = {0, 0};
  for (size_t j = 0; j < r.nst; j++) nst[r.st[j].side]++;
  GD_CHECK_MSG(nst[0] >= 10 && nst[1] >= 10, "strides %zu / %zu", nst[0], nst[1]);
  gd_gait_free(&r);
  for (int side = 0; side < 2; side++) gdi_free(foot[side]);
  gd_synth_free(&tr);
}

static void test_errors(void) {
  gdGaitInput in;
  memset(&in, 0, sizeof in);
  gdGaitResult r;
  static double z[3 * 1000];
  in.n = 1000, in.rate_hz = 100;
  GD_CHECK_EQ_INT(gd_gait_analyze(&r, &in, NULL), GD_ERR_ARG); /* no shank */
  in.gyro[GD_RIGHT][GD_SHANK] = z, in.naxes[GD_RIGHT][GD_SHANK] = 3;
  GD_CHECK_EQ_INT(gd_gait_analyze(&r, &in, NULL), GD_ERR_NODATA); /* still: no walking */
  z[10] = NAN;
  GD_CHECK_EQ_INT(gd_gait_analyze(&r, &in, NULL), GD_ERR_NONFINITE);
  z[10] = 0;
  in.n = 50;
  GD_CHECK_EQ_INT(gd_gait_analyze(&r, &in, NULL), GD_ERR_ARG); /* < 2 s */
  gd_gait_free(NULL);
}

/* the toe-off choices: their names, and the to_knee / to_foot each sets */
static void test_toe_offs(void) {
  static const char* const names[4] = {"auto", "shank", "knee", "foot"};
  static const int knee[4] = {1, 0, 1, 0}, foot[4] = {1, 0, 0, 1};
  for (int c = 0; c < 4; c++) {
    gdGaitSettings s = gd_gait_default_settings;
    s.to_knee = s.to_foot = 7;
    GD_CHECK_EQ_INT(gd_gait_toe_offs_parse(names[c]), c);
    GD_CHECK_EQ_INT(gd_gait_set_toe_offs(&s, c), GD_OK);
    GD_CHECK(s.to_knee == knee[c] && s.to_foot == foot[c]);
  }
  GD_CHECK_EQ_INT(GD_TOE_OFFS_AUTO, 0); /* a zeroed gdAnalyzeSettings.toe_offs is the default */
  gdGaitSettings d = gd_gait_default_settings, s = d;
  GD_CHECK_EQ_INT(gd_gait_set_toe_offs(&s, GD_TOE_OFFS_AUTO), GD_OK);
  GD_CHECK(s.to_knee == d.to_knee && s.to_foot == d.to_foot);
  static const char* const bad[] = {"Auto", "valley", "", "knee ", NULL};
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) GD_CHECK_EQ_INT(gd_gait_toe_offs_parse(bad[k]), -1);
  GD_CHECK_EQ_INT(gd_gait_set_toe_offs(&s, -1), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_gait_set_toe_offs(&s, 4), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_gait_set_toe_offs(NULL, 0), GD_ERR_ARG);
  GD_CHECK(s.to_knee == d.to_knee && s.to_foot == d.to_foot);
}

/* a recording just over the 2 s minimum at a rate whose ~20 Hz blocks drop
 * samples at the end (101 Hz: blocks of 5, 203 samples -> 40 blocks, 1.98 s)
 * is analysed, not refused as too short by the axis estimate (found by
 * fuzz_gyro_analyze) */
static void test_two_seconds(void) {
  gdSynthSettings s = gd_synth_default_settings;
  s.rate_hz = 101.0;
  s.n_strides = 3;
  s.first_hs = 0.1;
  gdSynthTrial tr;
  GD_CHECK_EQ_INT(gd_synth_walk(&tr, &s), GD_OK);
  gdGaitInput in;
  memset(&in, 0, sizeof in);
  in.n = 203, in.rate_hz = s.rate_hz;
  GD_CHECK(tr.n >= in.n && (double)in.n >= 2.0 * in.rate_hz && (double)(in.n / 5) < 2.0 * in.rate_hz / 5);
  for (int side = 0; side < 2; side++) {
    in.gyro[side][GD_SHANK] = tr.leg[side].shank.gyro3;
    in.naxes[side][GD_SHANK] = 3;
  }
  gdGaitResult r;
  GD_CHECK_EQ_INT(gd_gait_analyze(&r, &in, NULL), GD_OK);
  GD_CHECK(r.nev > 0);
  for (int side = 0; side < 2; side++) {
    const double* a = r.sensor[side][GD_SHANK].axis.axis;
    GD_CHECK_NEAR(sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]), 1.0, 1e-12);
  }
  gd_gait_free(&r);
  gd_synth_free(&tr);
}

int main(void) {
  test_foot();
  run(0);
  run(1);
  test_errors();
  test_toe_offs();
  test_two_seconds();
  GD_CHECK_EQ_INT(gdi_alloc_outstanding(), 0);
  return gd_test_result();
}
