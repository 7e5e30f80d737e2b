/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_c3d_grf: both feet's ground reaction forces from C3D force plates.
 *
 * Synthetic files (built in memory) whose load, centre of pressure and free
 * moment are known, on a plate turned 0.2 rad in the lab, for each plate
 * type 1-4 (type 4 through a full calibration matrix): the foot's GRF equals
 * the truth after zeroing the channel offsets; a foot across two plates gets
 * the summed force at the moment-weighted COP; a plate the other foot stands
 * on is used for neither; hostile parameters give clear errors.
 * The c3d.org samples: vertical force against body weight (metadata mass),
 * COP inside the plate during contact, the foot of each contact against the
 * file's foot-strike events, TYPE-2 against TYPE-4 of the same trial. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/io/c3d_grf.h"
#include "c3d_build.h"
#include "test.h"

#define S "c3d-org-samples/"

/* ------------------------------------------------------------------------ */
/* the synthetic walker's right foot on one or two plates */

enum { BAD_NONE, BAD_CHANNEL, BAD_CAL, BAD_CORNERS, BAD_TYPE, BAD_CHANNELS_SHORT };

typedef struct synth {
  int np;        /* plates: 1, or 2 (the foot across both) */
  int type;      /* FORCE_PLATFORM:TYPE of every plate */
  int both_feet; /* the left foot stands on plate 1 from 0.6 s */
  int bad;       /* hostile variant */
} synth;

#define NFR 100   /* frames at 100 Hz */
#define APER 10   /* analog samples per frame (1000 Hz) */
#define ALPHA 0.2 /* walking direction in the lab, rad */
#define PI 3.14159265358979323846

static void dirs(double d[3], double l[3]) {
  d[0] = cos(ALPHA), d[1] = sin(ALPHA), d[2] = 0;
  l[0] = -sin(ALPHA), l[1] = cos(ALPHA), l[2] = 0;
}

static void centre(int i, double c[3]) {
  double d[3], l[3];
  dirs(d, l);
  for (int j = 0; j < 3; j++) c[j] = (j == 0 ? 1.0 : j == 1 ? 0.5 : 0.0) + 0.45 * i * d[j];
}

/* the true load of plate i at time t (lab frame: force on the foot, COP,
 * free moment about +Z); 0 when unloaded */
static int truth(const synth* sy, int i, double t, double F[3], double P[3], double* T) {
  double d[3], l[3], c0[3];
  dirs(d, l);
  centre(0, c0);
  F[0] = F[1] = F[2] = 0, *T = 0;
  if (t < 0.3 || t >= 0.8) return 0;
  double ph = (t - 0.3) / 0.5, fz = 100 + 700 * sin(PI * ph);
  if (sy->np == 1) {
    for (int j = 0; j < 3; j++) {
      F[j] = 80 * cos(PI * ph) * d[j] + 20 * l[j];
      P[j] = c0[j] + (-0.1 + 0.25 * ph) * d[j] + 0.03 * l[j];
    }
    F[2] = fz;
    *T = 2 * sin(PI * ph);
    return 1;
  }
  double share = i == 0 ? 0.75 - 0.5 * ph : 0.25 + 0.5 * ph;
  for (int j = 0; j < 3; j++) P[j] = c0[j] + (i == 0 ? 0.1 : 0.35) * d[j] + 0.03 * l[j];
  F[2] = share * fz;
  return 1;
}

static void cross(double r[3], const double a[3], const double b[3]) {
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* solve A x = b (6x6, partial pivoting) */
static void solve6(double A[6][6], double b[6], double x[6]) {
  double m[6][7];
  for (int r = 0; r < 6; r++) {
    for (int k = 0; k < 6; k++) m[r][k] = A[r][k];
    m[r][6] = b[r];
  }
  for (int c = 0; c < 6; c++) {
    int p = c;
    for (int r = c + 1; r < 6; r++)
      if (fabs(m[r][c]) > fabs(m[p][c])) p = r;
    for (int k = 0; k < 7; k++) {
      double t = m[c][k];
      m[c][k] = m[p][k];
      m[p][k] = t;
    }
    for (int r = 0; r < 6; r++) {
      if (r == c) continue;
      double f = m[r][c] / m[c][c];
      for (int k = 0; k < 7; k++) m[r][k] -= f * m[c][k];
    }
  }
  for (int r = 0; r < 6; r++) x[r] = m[r][6] / m[r][r];
}

static void calib(double cal[6][6]) {
  for (int r = 0; r < 6; r++)
    for (int k = 0; k < 6; k++) cal[r][k] = r == k ? 1.0 + 0.1 * r : 0.02 * (r - k) + 0.01 * ((r * k) % 3);
}

/* the channels of plate i (type ty) that record the lab wrench (F at P, T),
 * plus constant offsets (type 1: force and free-moment channels only) */
static int channels(int ty, int i, const double F[3], const double P[3], double T, double* ch) {
  double d[3], l[3], c[3], x[3], y[3], z[3] = {0, 0, -1};
  dirs(d, l);
  centre(i, c);
  for (int j = 0; j < 3; j++) x[j] = d[j], y[j] = -l[j];
  double r[3], Fp[3] = {dot(F, x), dot(F, y), dot(F, z)}, rp[3];
  for (int j = 0; j < 3; j++) r[j] = P[j] - c[j];
  rp[0] = dot(r, x), rp[1] = dot(r, y), rp[2] = 0;
  double Mc[3];
  cross(Mc, rp, Fp);
  Mc[2] += -T; /* about +Z = about -z of the plate */
  if (ty == 1) {
    static const double off[6] = {3, -2, 15, 0, 0, 0.05};
    double v[6] = {Fp[0], Fp[1], Fp[2], 1000 * rp[0], 1000 * rp[1], -T};
    for (int k = 0; k < 6; k++) ch[k] = v[k] + off[k];
    return 6;
  }
  if (ty == 3) {
    static const double off[8] = {2, -1, 1, 0.5, 5, 6, 7, 8};
    double a = 0.12, b = 0.2, oz[3] = {0, 0, -0.05}, t[3], Mo[3];
    cross(t, Fp, oz);
    for (int j = 0; j < 3; j++) Mo[j] = Mc[j] - t[j];
    double A = Mo[0] / b, B = Mo[1] / a, S0 = Fp[2];
    double v[8] = {(Fp[0] - Mo[2] / b) / 2, (Fp[0] + Mo[2] / b) / 2, Fp[1] / 2, Fp[1] / 2,
                   (S0 + A - B) / 4,        (S0 + A + B) / 4,        (S0 - A + B) / 4, (S0 - A - B) / 4};
    for (int k = 0; k < 8; k++) ch[k] = v[k] + off[k];
    return 8;
  }
  static const double off[6] = {3, -2, 15, 400, -300, 50};
  double org[3] = {0.002, -0.003, -0.040}, t[3], dv[6];
  cross(t, Fp, org);
  for (int j = 0; j < 3; j++) dv[j] = Fp[j], dv[3 + j] = 1000 * (Mc[j] - t[j]);
  if (ty == 4) {
    double cal[6][6], raw[6];
    calib(cal);
    solve6(cal, dv, raw);
    memcpy(dv, raw, sizeof dv);
  }
  for (int k = 0; k < 6; k++) ch[k] = dv[k] + off[k];
  return 6;
}

/* marker positions (m) at time t: RHEE RTOE RANK LHEE LTOE LANK */
static void markers(const synth* sy, double t, double m[6][3]) {
  double d[3], l[3], c0[3];
  dirs(d, l);
  centre(0, c0);
  double rh = sy->np == 2 ? 0.05 : -0.13, rt = sy->np == 2 ? 0.35 : 0.17;
  int on = t >= 0.25 && t < 0.85, lon = sy->both_feet && t >= 0.6;
  for (int j = 0; j < 3; j++) {
    double base = c0[j] - (on ? 0 : 1.5) * d[j];
    m[0][j] = base + rh * d[j] + 0.03 * l[j];
    m[1][j] = base + rt * d[j] + 0.03 * l[j];
    m[2][j] = base + (rh + 0.05) * d[j] + 0.06 * l[j];
    double lb = c0[j] + (lon ? -0.15 : 0.7) * l[j];
    m[3][j] = lb - (lon ? 0.15 : 0.13) * d[j];
    m[4][j] = lb + (lon ? 0.10 : 0.17) * d[j];
    m[5][j] = lb - 0.08 * d[j] + 0.03 * l[j];
  }
  m[0][2] = 0.05, m[1][2] = 0.03, m[2][2] = 0.08;
  m[3][2] = 0.04, m[4][2] = 0.03, m[5][2] = 0.08;
  if (!on) m[0][2] = m[1][2] = m[2][2] = 0.1;
}

static unsigned char* build(const synth* sy, size_t* size) {
  const int npts = 6, per = sy->type == 3 ? 8 : 6, nch = per * sy->np, nblocks = 10, ds = 2 + nblocks;
  wbuf w = {NULL, 0, 0};
  unsigned char hdr[512];
  c3d_header(hdr, npts, nch * APER, 1, NFR, -1.0f, ds, APER, 100.0f);
  wput(&w, hdr, 512);
  c3d_param_start(&w, nblocks);
  wgroup(&w, 1, "POINT", 0, "");
  wgroup(&w, 2, "ANALOG", 0, "");
  wgroup(&w, 3, "FORCE_PLATFORM", 0, "");
  short v = npts;
  float f1 = -1.0f, rate = 100.0f, arate = 100.0f * APER, one = 1.0f;
  wp16(&w, 1, "USED", 0, NULL, &v);
  wpf(&w, 1, "SCALE", 0, NULL, &f1);
  wpf(&w, 1, "RATE", 0, NULL, &rate);
  static const char* const labels[] = {"RHEE", "RTOE", "RANK", "LHEE", "LTOE", "LANK"};
  wpstr(&w, 1, "LABELS", 4, npts, labels);
  static const char* const mm[] = {"mm"};
  wpstr(&w, 1, "UNITS", 2, 1, mm);
  v = (short)ds;
  wp16(&w, 1, "DATA_START", 0, NULL, &v);
  v = NFR;
  wp16(&w, 1, "FRAMES", 0, NULL, &v);
  v = (short)nch;
  wp16(&w, 2, "USED", 0, NULL, &v);
  wpf(&w, 2, "RATE", 0, NULL, &arate);
  wpf(&w, 2, "GEN_SCALE", 0, NULL, &one);
  float sc[16];
  short off[16] = {0};
  const char* un[16];
  const char* lb[16];
  static const char* const u2[6] = {"N", "N", "N", "Nmm", "Nmm", "Nmm"};
  static const char* const u1[6] = {"N", "N", "N", "mm", "mm", "Nm"};
  for (int k = 0; k < nch; k++) {
    sc[k] = 1.0f;
    un[k] = sy->type == 3 ? "N" : sy->type == 1 ? u1[k % 6] : u2[k % 6];
    lb[k] = "CH";
  }
  int dn[1] = {nch};
  wpf(&w, 2, "SCALE", 1, dn, sc);
  wp16(&w, 2, "OFFSET", 1, dn, off);
  wpstr(&w, 2, "LABELS", 4, nch, lb);
  wpstr(&w, 2, "UNITS", 4, nch, un);
  v = (short)sy->np;
  wp16(&w, 3, "USED", 0, NULL, &v);
  short ty[2] = {(short)(sy->bad == BAD_TYPE ? 7 : sy->type), (short)sy->type};
  int dp[1] = {sy->np};
  wp16(&w, 3, "TYPE", 1, dp, ty);
  float corners[24], org[6];
  double d[3], l[3];
  dirs(d, l);
  for (int i = 0; i < sy->np; i++) {
    double c[3];
    centre(i, c);
    static const double sx[4] = {1, -1, -1, 1}, syy[4] = {1, 1, -1, -1};
    for (int k = 0; k < 4; k++)
      for (int j = 0; j < 3; j++)
        corners[12 * i + 3 * k + j] = (float)(1000 * (c[j] + sx[k] * 0.2 * d[j] - syy[k] * 0.3 * l[j]));
    float o3[3] = {120, 200, -50}, o2[3] = {2, -3, -40};
    for (int j = 0; j < 3; j++) org[3 * i + j] = sy->type == 3 ? o3[j] : o2[j];
  }
  int dc[3] = {3, 4, sy->np}, dorg[2] = {3, sy->np};
  if (sy->bad != BAD_CORNERS) wpf(&w, 3, "CORNERS", 3, dc, corners);
  wpf(&w, 3, "ORIGIN", 2, dorg, org);
  short chn[16];
  int pw = sy->bad == BAD_CHANNELS_SHORT ? 4 : per;
  for (int k = 0; k < pw * sy->np; k++) chn[k] = (short)(1 + (k / pw) * per + k % pw);
  if (sy->bad == BAD_CHANNEL) chn[2] = 9999;
  int dch[2] = {pw, sy->np};
  wp16(&w, 3, "CHANNEL", 2, dch, chn);
  if (sy->type == 4) {
    double cal[6][6];
    calib(cal);
    float cv[72];
    for (int i = 0; i < sy->np; i++)
      for (int r = 0; r < 6; r++)
        for (int k = 0; k < 6; k++) cv[36 * i + 6 * k + r] = (float)cal[r][k];
    int dcal[3] = {6, sy->bad == BAD_CAL ? 5 : 6, sy->np};
    wpf(&w, 3, "CAL_MATRIX", 3, dcal, cv);
  }
  if (w.n > 512 + (size_t)nblocks * 512) abort();
  while (w.n < 512 + (size_t)nblocks * 512) w8(&w, 0);
  for (int fr = 0; fr < NFR; fr++) {
    double m[6][3];
    markers(sy, fr / 100.0, m);
    for (int p = 0; p < npts; p++) {
      for (int j = 0; j < 3; j++) wf(&w, (float)(1000 * m[p][j]));
      wf(&w, 0.0f);
    }
    for (int s = 0; s < APER; s++) {
      double t = (fr * APER + s) / 1000.0;
      for (int i = 0; i < sy->np; i++) {
        double F[3], P[3] = {0, 0, 0}, T, ch[8];
        truth(sy, i, t, F, P, &T);
        if (F[2] == 0) centre(i, P); /* unloaded: any point (type 1 stores it) */
        int n = channels(sy->type, i, F, P, T, ch);
        if (sy->type == 1 && F[2] == 0) ch[3] = ch[4] = 0;
        for (int k = 0; k < n; k++) wf(&w, (float)ch[k]);
      }
    }
  }
  while (w.n % 512) w8(&w, 0);
  *size = w.n;
  return w.b;
}

static gdC3d* open_synth(const synth* sy, unsigned char** buf) {
  size_t n;
  *buf = build(sy, &n);
  gdC3d* c = NULL;
  char err[512] = "";
  gdStatus s = gd_c3d_open_memory(&c, *buf, n, "synthetic.c3d", err, sizeof err);
  GD_CHECK_MSG(s == GD_OK, "open: %s", err);
  return c;
}

/* the right foot's GRF against the truth, every plate type */
static void test_types(void) {
  for (int ty = 1; ty <= 4; ty++) {
    synth sy = {1, ty, 0, BAD_NONE};
    unsigned char* buf;
    gdC3d* c = open_synth(&sy, &buf);
    if (!c) {
      free(buf);
      continue;
    }
    /* the plate reader: corners -> plate axes, surface centre */
    gdC3dGrf g;
    char err[512] = "";
    gdStatus s = gd_c3d_grf(c, NULL, &g, err, sizeof err);
    GD_CHECK_MSG(s == GD_OK, "type %d: %s", ty, err);
    if (s != GD_OK) {
      gd_c3d_close(c);
      free(buf);
      continue;
    }
    GD_CHECK_EQ_INT(g.up_axis, 2);
    GD_CHECK_EQ_INT(g.nplates, 1);
    GD_CHECK_MSG(g.plate[0].zeroed && !g.plate[0].negated, "type %d: zeroed %d negated %d (%s)", ty,
                 g.plate[0].zeroed, g.plate[0].negated, g.plate[0].note);
    /* the unloaded period is before 0.25 s and after 0.85 s (the foot over the plate) */
    GD_CHECK(g.plate[0].t_start < 0.05 && g.plate[0].t_end > 0.9 && g.plate[0].zero_s > 0.2);
    GD_CHECK_EQ_INT(g.ncontacts, 1);
    if (g.ncontacts == 1) {
      const gdC3dContact* ct = &g.contacts[0];
      GD_CHECK_MSG(ct->status == GD_CONTACT_CLEAN && ct->side == 0, "type %d: %s side %d: %s", ty,
                   gd_c3d_contact_status_str(ct->status), ct->side, ct->reason);
      GD_CHECK_NEAR(ct->t_start, 0.3, 1e-9);
      GD_CHECK_NEAR(ct->t_end, 0.799, 1e-9);
      GD_CHECK_NEAR(ct->peak_N, 800, 0.01);
      GD_CHECK(ct->dist_m[0] < 0.005 && ct->dist_m[1] > 0.5);
    }
    const gdGrf* r = &g.foot[0];
    GD_CHECK(r->n == NFR * APER && r->rate_hz == 1000 && r->t0 == 0 && r->side == 0 && r->up_axis == 2);
    GD_CHECK(g.foot[1].n == r->n && g.foot[1].side == 1);
    double eF = 0, eP = 0, eT = 0, left = 0;
    long loaded = 0;
    for (size_t k = 0; k < r->n; k++) {
      double F[3], P[3], T;
      int on = truth(&sy, 0, (double)k / 1000.0, F, P, &T);
      left = fmax(left, fabs(g.foot[1].force[3 * k + 2]));
      if (!on) {
        GD_CHECK(r->force[3 * k + 2] == 0 && isnan(r->cop[3 * k]));
        continue;
      }
      loaded++;
      for (int j = 0; j < 3; j++) {
        eF = fmax(eF, fabs(r->force[3 * k + j] - F[j]));
        eP = fmax(eP, fabs(r->cop[3 * k + j] - P[j]));
      }
      eT = fmax(eT, fabs(r->free_moment[k] - T));
    }
    printf("type %d: %ld loaded samples, max error force %.2g N, COP %.2g m, free moment %.2g N*m\n", ty, loaded,
           eF, eP, eT);
    GD_CHECK_EQ_INT(loaded, 500);
    GD_CHECK(eF < 2e-3);
    GD_CHECK(eP < 2e-5);
    GD_CHECK(eT < 2e-4);
    GD_CHECK(left == 0);
    gd_c3d_grf_free(&g);
    /* without zeroing the offsets stay in the force */
    gdC3dGrfOptions o = gd_c3d_grf_default_options;
    o.zero = 0;
    GD_CHECK(gd_c3d_grf(c, &o, &g, err, sizeof err) == GD_OK);
    GD_CHECK(!g.plate[0].zeroed && fabs(g.foot[0].force[3 * 500 + 2] - 800) > 1);
    gd_c3d_grf_free(&g);
    gd_c3d_close(c);
    free(buf);
  }
}

/* a foot across two plates: the sum of both, at the moment-weighted COP;
 * then the other foot on the plate: used for neither */
static void test_two_plates_and_both_feet(void) {
  synth sy = {2, 2, 0, BAD_NONE};
  unsigned char* buf;
  gdC3d* c = open_synth(&sy, &buf);
  gdC3dGrf g;
  char err[512] = "";
  if (c && gd_c3d_grf(c, NULL, &g, err, sizeof err) == GD_OK) {
    GD_CHECK_EQ_INT(g.ncontacts, 2);
    for (size_t k = 0; k < g.ncontacts; k++)
      GD_CHECK_MSG(g.contacts[k].status == GD_CONTACT_CLEAN && g.contacts[k].side == 0, "contact %zu: %s", k,
                   g.contacts[k].reason);
    GD_CHECK(!strcmp(g.foot[0].source, "C3D plate 1+2"));
    double eF = 0, eP = 0, eT = 0;
    for (size_t k = 300; k < 800; k++) {
      double FA[3], PA[3], FB[3], PB[3], T;
      truth(&sy, 0, (double)k / 1000.0, FA, PA, &T);
      truth(&sy, 1, (double)k / 1000.0, FB, PB, &T);
      double fz = FA[2] + FB[2];
      eF = fmax(eF, fabs(g.foot[0].force[3 * k + 2] - fz));
      for (int j = 0; j < 3; j++) eP = fmax(eP, fabs(g.foot[0].cop[3 * k + j] - (FA[2] * PA[j] + FB[2] * PB[j]) / fz));
      eT = fmax(eT, fabs(g.foot[0].free_moment[k]));
    }
    printf("two plates: max error force %.2g N, COP %.2g m, free moment %.2g N*m\n", eF, eP, eT);
    GD_CHECK(eF < 2e-3 && eP < 2e-5 && eT < 2e-4);
    gd_c3d_grf_free(&g);
  } else {
    GD_CHECK_MSG(0, "two plates: %s", err);
  }
  gd_c3d_close(c);
  free(buf);

  synth sb = {1, 2, 1, BAD_NONE};
  c = open_synth(&sb, &buf);
  if (c && gd_c3d_grf(c, NULL, &g, err, sizeof err) == GD_OK) {
    GD_CHECK_EQ_INT(g.ncontacts, 1);
    if (g.ncontacts == 1) {
      GD_CHECK_EQ_INT(g.contacts[0].status, GD_CONTACT_BOTH_FEET);
      GD_CHECK(strstr(g.contacts[0].reason, "left foot also stands on the plate") != NULL);
      printf("both feet: %s\n", g.contacts[0].reason);
    }
    double m = 0;
    for (size_t k = 0; k < g.foot[0].n; k++) m = fmax(m, fabs(g.foot[0].force[3 * k + 2]) + fabs(g.foot[1].force[3 * k + 2]));
    GD_CHECK(m == 0);
    GD_CHECK(!strcmp(g.foot[0].source, "C3D plates (no clean contact)"));
    gd_c3d_grf_free(&g);
  } else {
    GD_CHECK_MSG(0, "both feet: %s", err);
  }
  gd_c3d_close(c);
  free(buf);
}

/* hostile plate parameters: a clear error naming the plate and the parameter */
static void test_hostile(void) {
  static const struct {
    int type, bad;
    gdStatus want;
    const char* msg;
  } t[] = {
      {2, BAD_CHANNEL, GD_ERR_FORMAT, "force plate 1: FORCE_PLATFORM:CHANNEL(3,1) = 9999 is not an analog channel (1..6)"},
      {4, BAD_CAL, GD_ERR_FORMAT, "force plate 1: TYPE 4 needs a numeric FORCE_PLATFORM:CAL_MATRIX [6,6,1] (found [6,5,1])"},
      {2, BAD_CORNERS, GD_ERR_NODATA, "FORCE_PLATFORM:USED is 1 but FORCE_PLATFORM:CORNERS is missing"},
      {2, BAD_TYPE, GD_ERR_UNSUPPORTED, "force plate 1: FORCE_PLATFORM:TYPE 7 (expected 1, 2, 3 or 4)"},
      {3, BAD_CHANNELS_SHORT, GD_ERR_FORMAT, "FORCE_PLATFORM:CHANNEL has 4 channels per plate, type 3 needs 8"},
  };
  for (size_t k = 0; k < sizeof t / sizeof t[0]; k++) {
    synth sy = {1, t[k].type, 0, t[k].bad};
    unsigned char* buf;
    gdC3d* c = open_synth(&sy, &buf);
    gdC3dGrf g;
    char err[512] = "";
    gdStatus s = c ? gd_c3d_grf(c, NULL, &g, err, sizeof err) : GD_ERR_IO;
    GD_CHECK_MSG(s == t[k].want && strstr(err, t[k].msg) && strstr(err, "synthetic.c3d"), "variant %zu: %s: %s", k,
                 gd_status_str(s), err);
    GD_CHECK(g.foot[0].n == 0 && g.contacts == NULL && g.plate == NULL);
    gd_c3d_close(c);
    free(buf);
  }
  /* options */
  synth sy = {1, 2, 0, BAD_NONE};
  unsigned char* buf;
  gdC3d* c = open_synth(&sy, &buf);
  gdC3dGrfOptions o = gd_c3d_grf_default_options;
  gdC3dGrf g;
  char err[256];
  o.threshold_N = -1;
  GD_CHECK(gd_c3d_grf(c, &o, &g, err, sizeof err) == GD_ERR_ARG && strstr(err, "threshold_N"));
  o = gd_c3d_grf_default_options;
  o.zero_window_s = NAN;
  GD_CHECK(gd_c3d_grf(c, &o, &g, err, sizeof err) == GD_ERR_ARG && strstr(err, "zero_window_s"));
  GD_CHECK(gd_c3d_grf(NULL, NULL, &g, err, sizeof err) == GD_ERR_ARG);
  GD_CHECK(gd_c3d_grf(c, NULL, NULL, err, sizeof err) == GD_ERR_ARG);
  /* a long window: no unloaded period, said so */
  o = gd_c3d_grf_default_options;
  o.zero_window_s = 0.5;
  GD_CHECK(gd_c3d_grf(c, &o, &g, err, sizeof err) == GD_OK);
  GD_CHECK(!g.plate[0].zeroed && strstr(g.plate[0].note, "no unloaded period"));
  gd_c3d_grf_free(&g);
  gd_c3d_grf_free(NULL);
  gd_c3d_close(c);
  free(buf);
}

/* ------------------------------------------------------------------------ */
/* real files */

/* side of a foot-strike event (0 right, 1 left), -1 for other events:
 * "Foot Strike" with context Left/Right (Vicon), or LHS/RHS (Motion Analysis) */
static int strike_side(const gdC3dEvent* e) {
  if (!strcmp(e->label, "Foot Strike")) return !strcmp(e->context, "Right") ? 0 : !strcmp(e->context, "Left") ? 1 : -1;
  const char* n = e->label[0] ? e->label : e->context;
  if (!strcmp(n, "RHS")) return 0;
  if (!strcmp(n, "LHS")) return 1;
  return -1;
}

typedef struct fileCheck {
  const char* file;
  int clean;      /* clean contacts expected (-1: do not check) */
  int matched;    /* contacts whose start has a foot strike within 30 ms, of the right side */
} fileCheck;

static void check_file(const fileCheck* fc) {
  gdC3d* c = NULL;
  char err[512] = "";
  if (gd_c3d_open(&c, gd_test_path(fc->file), err, sizeof err) != GD_OK) {
    GD_CHECK_MSG(0, "%s: %s", fc->file, err);
    return;
  }
  gdC3dGrf g;
  gdStatus s = gd_c3d_grf(c, NULL, &g, err, sizeof err);
  GD_CHECK_MSG(s == GD_OK, "%s: %s", fc->file, err);
  if (s != GD_OK) {
    gd_c3d_close(c);
    return;
  }
  const gdC3dInfo* in = gd_c3d_info(c);
  double bw = g.body_mass_kg * 9.81;
  int clean = 0, matched = 0, mismatched = 0, strikes = 0;
  printf("%s: %d plates, %zu contacts, body mass %.1f kg\n", fc->file, g.nplates, g.ncontacts, g.body_mass_kg);
  for (int i = 0; i < g.nplates; i++)
    printf("  plate %d: %s %.3f-%.3f s (%.2f s), offset (%.1f, %.1f, %.1f) N%s %s\n", i + 1,
           g.plate[i].zeroed ? "zeroed from" : "not zeroed", g.plate[i].t_start, g.plate[i].t_end, g.plate[i].zero_s,
           g.plate[i].force_N[0], g.plate[i].force_N[1], g.plate[i].force_N[2], g.plate[i].negated ? " negated" : "",
           g.plate[i].note);
  for (size_t k = 0; k < g.ncontacts; k++) {
    const gdC3dContact* ct = &g.contacts[k];
    int fs = -1;
    for (int e = 0; e < in->event_count; e++) {
      gdC3dEvent ev;
      gd_c3d_event(c, e, &ev);
      if (strike_side(&ev) >= 0 && fabs(ev.time - ct->t_start) < 0.03) fs = strike_side(&ev);
    }
    /* vertical force: peak and mid-stance (40-60 % of the contact) against body weight */
    const gdGrf* fg = ct->side >= 0 ? &g.foot[ct->side] : NULL;
    double mid = 0;
    long nm = 0, out = 0, n50 = 0;
    gdC3dPlate pl;
    gd_c3d_plate(c, ct->plate, &pl);
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (int q = 0; q < 4; q++)
      for (int j = 0; j < 2; j++) {
        lo[j] = fmin(lo[j], pl.corners[q][j] * in->point_to_m);
        hi[j] = fmax(hi[j], pl.corners[q][j] * in->point_to_m);
      }
    if (ct->status == GD_CONTACT_CLEAN) {
      clean++;
      long a = ct->first + (ct->end - ct->first) * 2 / 5, e = ct->first + (ct->end - ct->first) * 3 / 5;
      for (long q = a; q < e; q++) mid += fg->force[3 * q + 2], nm++;
      mid /= (double)(nm ? nm : 1);
      for (long q = ct->first; q < ct->end; q++) {
        if (!(fg->force[3 * q + 2] > 50)) continue;
        n50++;
        const double* P = fg->cop + 3 * q;
        if (!(P[0] >= lo[0] - 0.01 && P[0] <= hi[0] + 0.01 && P[1] >= lo[1] - 0.01 && P[1] <= hi[1] + 0.01)) out++;
      }
      GD_CHECK_MSG(out == 0, "%s: contact %zu: %ld of %ld COP samples outside the plate", fc->file, k, out, n50);
      if (isfinite(bw))
        GD_CHECK_MSG(mid > 0.5 * bw && mid < 1.05 * bw, "%s: mid-stance %.0f N, body weight %.0f N", fc->file, mid,
                     bw);
    }
    if (isfinite(bw) && ct->status != GD_CONTACT_SHORT)
      GD_CHECK_MSG(ct->peak_N > 0.95 * bw && ct->peak_N < 1.5 * bw, "%s: peak %.0f N, body weight %.0f N", fc->file,
                   ct->peak_N, bw);
    if (fs >= 0 && ct->side >= 0 && ct->status != GD_CONTACT_SHORT) {
      strikes++;
      if (ct->side == fs) matched++;
      else mismatched++;
    }
    printf("  contact %zu: plate %d %.3f-%.3f s, peak %.0f N%s, mid-stance %.0f N%s, %s foot (COP %.3f m from the "
           "right, %.3f m from the left), %s%s%s; foot strike at the start: %s\n",
           k + 1, ct->plate + 1, ct->t_start, ct->t_end, ct->peak_N,
           isfinite(bw) ? "" : "", mid, isfinite(bw) ? "" : "", ct->side == 0 ? "right" : ct->side == 1 ? "left" : "no",
           ct->dist_m[0], ct->dist_m[1], gd_c3d_contact_status_str(ct->status), ct->reason[0] ? ": " : "", ct->reason,
           fs < 0 ? "none" : fs == 0 ? "right" : "left");
    if (isfinite(bw))
      printf("    peak %.2f BW, mid-stance %.2f BW\n", ct->peak_N / bw, ct->status == GD_CONTACT_CLEAN ? mid / bw : NAN);
  }
  printf("  %d clean contacts; foot strikes at a contact's start: %d, same foot %d, other foot %d\n", clean, strikes,
         matched, mismatched);
  if (fc->clean >= 0) GD_CHECK_MSG(clean == fc->clean, "%s: %d clean contacts, expected %d", fc->file, clean, fc->clean);
  GD_CHECK_MSG(matched == fc->matched && mismatched == 0, "%s: %d of %d foot strikes matched", fc->file, matched,
               strikes);
  gd_c3d_grf_free(&g);
  gd_c3d_close(c);
}

static void test_real(void) {
  static const fileCheck files[] = {
      {S "sample_03/gait-pig.c3d", 2, 2},
      {S "sample_03/gait-raw.c3d", 2, 0},
      {S "sample_03/gait-pig-nz.c3d", 1, 1},
      {S "sample_00/Vicon_Motion_Systems_pyCGM2_lower_limb_CGM24_Walking01.c3d", 1, 1},
      {S "sample_00/Motion_Analysis_Corporation_Walk1.c3d", 2, 2},
      {S "sample_00/Innovative_Sports_Training_Gait_with_EMG.c3d", 2, 0},
      {S "sample_10/TYPE-3.c3d", -1, 0},
      {S "sample_01/Eb015pi.c3d", 0, 0}, /* no heel/toe/ankle markers (RFT1-3, LFT1-3) */
  };
  for (size_t k = 0; k < sizeof files / sizeof files[0]; k++) check_file(&files[k]);
}

/* the foot of each contact where the file has no events: gait-raw is
 * gait-pig before processing (same trial), TYPE-3's four plates are struck
 * right, left, right, left */
static void test_sides(void) {
  static const char* const f[2] = {S "sample_03/gait-pig.c3d", S "sample_03/gait-raw.c3d"};
  int side[2][2] = {{-2, -2}, {-2, -2}};
  for (int k = 0; k < 2; k++) {
    gdC3d* c = NULL;
    gdC3dGrf g;
    if (gd_c3d_open(&c, gd_test_path(f[k]), NULL, 0) != GD_OK) continue;
    if (gd_c3d_grf(c, NULL, &g, NULL, 0) == GD_OK) {
      for (size_t i = 0; i < g.ncontacts && i < 2; i++) side[k][i] = g.contacts[i].side;
      gd_c3d_grf_free(&g);
    }
    gd_c3d_close(c);
  }
  GD_CHECK(side[0][0] == 1 && side[0][1] == 0 && side[1][0] == 1 && side[1][1] == 0);
  gdC3d* c = NULL;
  gdC3dGrf g;
  if (gd_c3d_open(&c, gd_test_path(S "sample_10/TYPE-3.c3d"), NULL, 0) == GD_OK &&
      gd_c3d_grf(c, NULL, &g, NULL, 0) == GD_OK) {
    GD_CHECK_EQ_INT(g.ncontacts, 4);
    /* in time order: right (plate 2), left (1), right (4), left (3) */
    static const int order[4][2] = {{1, 0}, {0, 1}, {3, 0}, {2, 1}};
    for (int q = 0; q < 4; q++)
      for (size_t i = 0; i < g.ncontacts; i++)
        if (g.contacts[i].plate == order[q][0]) GD_CHECK_EQ_INT(g.contacts[i].side, order[q][1]);
    gd_c3d_grf_free(&g);
  }
  gd_c3d_close(c);
}

/* TYPE-2 and TYPE-4 hold the same trial: the same contact within a sample,
 * peaks within 3 % (TYPE-4 adds the cross-talk terms) */
static void test_type2_type4(void) {
  gdC3d *c2 = NULL, *c4 = NULL;
  gdC3dGrf g2, g4;
  if (gd_c3d_open(&c2, gd_test_path(S "sample_10/TYPE-2.C3D"), NULL, 0) != GD_OK ||
      gd_c3d_open(&c4, gd_test_path(S "sample_10/TYPE-4.C3D"), NULL, 0) != GD_OK) {
    GD_CHECK(0);
    gd_c3d_close(c2);
    return;
  }
  GD_CHECK(gd_c3d_grf(c2, NULL, &g2, NULL, 0) == GD_OK && gd_c3d_grf(c4, NULL, &g4, NULL, 0) == GD_OK);
  GD_CHECK(g2.ncontacts == 1 && g4.ncontacts == 1);
  if (g2.ncontacts == 1 && g4.ncontacts == 1) {
    printf("TYPE-2 contact %.4f-%.4f s peak %.1f N; TYPE-4 %.4f-%.4f s peak %.1f N; no foot markers: %s\n",
           g2.contacts[0].t_start, g2.contacts[0].t_end, g2.contacts[0].peak_N, g4.contacts[0].t_start,
           g4.contacts[0].t_end, g4.contacts[0].peak_N, g2.contacts[0].reason);
    GD_CHECK(fabs(g2.contacts[0].t_start - g4.contacts[0].t_start) <= 1.0 / 1200 + 1e-9);
    GD_CHECK(fabs(g2.contacts[0].t_end - g4.contacts[0].t_end) <= 1.0 / 1200 + 1e-9);
    GD_CHECK(fabs(g2.contacts[0].peak_N - g4.contacts[0].peak_N) < 0.03 * g2.contacts[0].peak_N);
    GD_CHECK_EQ_INT(g2.contacts[0].status, GD_CONTACT_NO_MARKERS);
  }
  gd_c3d_grf_free(&g2);
  gd_c3d_grf_free(&g4);
  gd_c3d_close(c2);
  gd_c3d_close(c4);
}

/* GD_FUZZ_WRITE_SEEDS=DIR: the synthetic files, cut to 40 frames (the data
 * section then holds fewer frames than declared), as fuzz_c3d_grf inputs */
static void write_seeds(const char* dir) {
  static const struct {
    synth sy;
    const char* name;
  } v[] = {{{1, 1, 0, BAD_NONE}, "type1"},          {{1, 2, 0, BAD_NONE}, "type2"},
           {{1, 3, 0, BAD_NONE}, "type3"},          {{1, 4, 0, BAD_NONE}, "type4"},
           {{2, 2, 0, BAD_NONE}, "two-plates"},     {{1, 2, 1, BAD_NONE}, "both-feet"},
           {{1, 2, 0, BAD_CHANNEL}, "channel-9999"}, {{1, 4, 0, BAD_CAL}, "cal-matrix-6x5"},
           {{1, 2, 0, BAD_CORNERS}, "no-corners"},   {{1, 3, 0, BAD_CHANNELS_SHORT}, "type3-4-channels"}};
  for (size_t k = 0; k < sizeof v / sizeof v[0]; k++) {
    size_t n;
    unsigned char* b = build(&v[k].sy, &n);
    int per = v[k].sy.type == 3 ? 8 : 6;
    size_t cut = 11 * 512 + 40 * (size_t)(6 * 16 + per * v[k].sy.np * APER * 4);
    char path[512];
    snprintf(path, sizeof path, "%s/synthetic-%s.c3d", dir, v[k].name);
    FILE* f = fopen(path, "wb");
    if (f) {
      fwrite(b, 1, cut < n ? cut : n, f);
      fclose(f);
    }
    free(b);
  }
}

int main(void) {
  if (getenv("GD_FUZZ_WRITE_SEEDS")) {
    write_seeds(getenv("GD_FUZZ_WRITE_SEEDS"));
    return 0;
  }
  test_types();
  test_two_plates_and_both_feet();
  test_hostile();
  if (!gd_test_data()) {
    printf("shared data absent: real-file checks skipped\n");
    return gd_test_result();
  }
  test_real();
  test_sides();
  test_type2_type4();
  return gd_test_result();
}
