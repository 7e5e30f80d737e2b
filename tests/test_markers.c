/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_markers: sagittal thigh/shank angles from markers.
 *  - synthetic legs with known θt, θs (z-up lab walking +x, mirrored walking
 *    -x, y-up lab), exact recovery; gaps filled or left NaN;
 *  - gait-pig.c3d: knee flexion θt + θs against Plug-in Gait's RKneeAngles /
 *    LKneeAngles (from the skin markers RKNE/RANK and from PiG's own joint
 *    centres RFEP/RFEO/RTIO);
 *  - GTK treadmill rawdata.txt: knee angle against refresults.csv. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/io/c3d.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/trial/markers.h"
#include "core/internal.h"
#include "test.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define DEG (180.0 / M_PI)

/* synthetic trial: hip moves forward along `fwd` (unit, horizontal) at
 * 1.2 m/s, up = axis `up`; lt = 0.45 m, ls = 0.42 m; markers in mm */
static gdTable* synth(int up, const double fwd[3], size_t n, double dt, double* th, double* sh) {
  gdTable* t = NULL;
  gd_table_create(&t);
  gd_table_add_column(t, "time_s", NULL);
  const char* names[3] = {"RHJC", "RKNE", "RANK"};
  for (int m = 0; m < 3; m++)
    for (int a = 0; a < 3; a++) {
      char nm[32];
      snprintf(nm, sizeof nm, "%s_%c_mm", names[m], "xyz"[a]);
      gd_table_add_column(t, nm, NULL);
    }
  double u[3] = {0, 0, 0};
  u[up] = 1;
  double lat[3] = {u[1] * fwd[2] - u[2] * fwd[1], u[2] * fwd[0] - u[0] * fwd[2], u[0] * fwd[1] - u[1] * fwd[0]};
  for (size_t i = 0; i < n; i++) {
    double tt = (double)i * dt;
    th[i] = 0.35 * sin(2 * M_PI * tt) + 0.1;
    sh[i] = 0.5 + 0.45 * sin(2 * M_PI * tt - 1.0);
    double row[10];
    row[0] = tt;
    double hip[3], kn[3], an[3];
    for (int q = 0; q < 3; q++) {
      hip[q] = 1.2 * tt * fwd[q] + (0.9 + 0.02 * sin(5 * tt)) * u[q] + 0.1 * lat[q];
      /* thigh: forward sin θt, down cos θt; shank: backward sin θs */
      kn[q] = hip[q] + 0.45 * (sin(th[i]) * fwd[q] - cos(th[i]) * u[q]) + 0.01 * lat[q];
      an[q] = kn[q] + 0.42 * (-sin(sh[i]) * fwd[q] - cos(sh[i]) * u[q]) - 0.01 * lat[q];
    }
    for (int q = 0; q < 3; q++) {
      row[1 + q] = hip[q] * 1000;
      row[4 + q] = kn[q] * 1000;
      row[7 + q] = an[q] * 1000;
    }
    gd_table_append_row(t, row, 0);
  }
  return t;
}

static void test_synthetic(void) {
  enum { N = 200 };
  double th[N], sh[N];
  static const struct {
    int up;
    double fwd[3];
  } cases[] = {{2, {1, 0, 0}}, {2, {-1, 0, 0}}, {1, {0, 0, -1}}, {2, {0.6, 0.8, 0}}};
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    gdTable* t = synth(cases[c].up, cases[c].fwd, N, 0.01, th, sh);
    gdMarkerAngles a;
    char err[256] = "";
    gdStatus s = gd_markers_angles(t, NULL, &a, err, sizeof err);
    GD_CHECK_MSG(s == GD_OK, "case %zu: %s", c, err);
    if (s == GD_OK) {
      GD_CHECK_EQ_INT(a.up_axis, cases[c].up);
      GD_CHECK_EQ_INT(a.up_sign, 1);
      for (int q = 0; q < 3; q++) GD_CHECK_NEAR(a.forward[q], cases[c].fwd[q], 1e-9);
      double e = 0;
      for (int i = 0; i < N; i++) {
        e = fmax(e, fabs(a.thigh[i] - th[i]));
        e = fmax(e, fabs(a.shank[i] - sh[i]));
        e = fmax(e, fabs(a.knee[i] - (th[i] + sh[i])));
      }
      GD_CHECK_MSG(e < 1e-9, "case %zu: max angle error %g rad", c, e);
      GD_CHECK_NEAR(a.thigh_length, sqrt(0.45 * 0.45 + 0.01 * 0.01), 1e-9);
      GD_CHECK(!strcmp(a.hip_name, "RHJC") && !strcmp(a.knee_name, "RKNE") && !strcmp(a.ankle_name, "RANK"));
      GD_CHECK_EQ_INT(a.missing, 0);
      gd_markers_free(&a);
    }
    gd_table_free(t);
  }
  /* gaps: 5 samples (0.05 s) of the knee filled, 40 samples (0.4 s) left NaN */
  gdTable* t = synth(2, cases[0].fwd, N, 0.01, th, sh);
  long kx = gd_table_find(t, "RKNE_x_mm");
  for (int i = 50; i < 55; i++) t->col[kx].v[i] = NAN;
  for (int i = 100; i < 140; i++) t->col[kx + 1].v[i] = NAN;
  /* (0, 0, 0) is the older "unseen" encoding: one more filled sample */
  for (int q = 0; q < 3; q++) t->col[kx + q].v[70] = 0;
  gdMarkerAngles a;
  GD_CHECK(gd_markers_angles(t, NULL, &a, NULL, 0) == GD_OK);
  GD_CHECK_EQ_INT(a.filled, 6);
  GD_CHECK_EQ_INT(a.warning[GD_WARN_GAP].count, 6);
  GD_CHECK_NEAR(a.thigh[70], th[70], 2e-3);
  GD_CHECK_EQ_INT(a.missing, 40);
  GD_CHECK(isnan(a.knee[120]) && !isnan(a.knee[52]));
  GD_CHECK_NEAR(a.thigh[52], th[52], 2e-3); /* linear fill over 0.06 s */
  gd_markers_free(&a);
  /* named markers override; a missing name gives a message naming it */
  gdMarkerSettings ms = gd_markers_default_settings;
  ms.knee = "RKNEE_MISSING";
  char err[256] = "";
  GD_CHECK(gd_markers_angles(t, &ms, &a, err, sizeof err) == GD_ERR_NODATA);
  GD_CHECK(strstr(err, "RKNEE_MISSING") != NULL);
  ms = gd_markers_default_settings;
  ms.side = GD_MARKERS_LEFT;
  GD_CHECK(gd_markers_angles(t, &ms, &a, err, sizeof err) == GD_ERR_NODATA);
  GD_CHECK(strstr(err, "left") && strstr(err, "LHJC"));
  gd_table_free(t);
}

/* Pearson correlation and mean offset (b - a) over finite pairs */
static void compare(const double* a, const double* b, size_t n, double* r, double* off, double* rms) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0, m = 0, sd = 0;
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(a[i]) || !isfinite(b[i])) continue;
    sa += a[i], sb += b[i], saa += a[i] * a[i], sbb += b[i] * b[i], sab += a[i] * b[i], m++;
    sd += (b[i] - a[i]) * (b[i] - a[i]);
  }
  double cov = sab / m - sa / m * sb / m, va = saa / m - sa / m * sa / m, vb = sbb / m - sb / m * sb / m;
  *r = cov / sqrt(va * vb);
  *off = (sb - sa) / m;
  *rms = sqrt(sd / m);
}

static void test_gait_pig(void) {
  gdC3d* c = NULL;
  char err[256] = "";
  GD_CHECK(gd_c3d_open(&c, gd_test_path("c3d-org-samples/sample_03/gait-pig.c3d"), err, sizeof err) == GD_OK);
  if (!c) return;
  gdTable* t = NULL;
  GD_CHECK(gd_c3d_points_table(c, 1, &t, err, sizeof err) == GD_OK);
  const gdC3dInfo* in = gd_c3d_info(c);
  size_t n = (size_t)in->frame_count, np = (size_t)in->point_count;
  double* xyz = malloc(sizeof(double) * 3 * n * np);
  gd_c3d_read_points(c, 0, (long)n, xyz, NULL, NULL);
  double* pig = malloc(sizeof(double) * n);
  for (int side = 0; side < 2 && t; side++) {
    const char* S = side ? "L" : "R";
    char lbl[32];
    snprintf(lbl, sizeof lbl, "%sKneeAngles", S);
    int k = gd_c3d_point_find(c, lbl);
    GD_CHECK(k >= 0);
    for (size_t i = 0; i < n; i++) pig[i] = xyz[3 * (i * np + (size_t)k)]; /* x = flexion, deg */
    /* skin markers: Harrington HJC, RKNE, RANK */
    gdMarkerSettings ms = gd_markers_default_settings;
    ms.side = side ? GD_MARKERS_LEFT : GD_MARKERS_RIGHT;
    char kskin[16], askin[16];
    snprintf(kskin, sizeof kskin, "%sKNE", S);
    snprintf(askin, sizeof askin, "%sANK", S);
    ms.hip = "HARRINGTON";
    ms.knee = kskin;
    ms.ankle = askin;
    gdMarkerAngles a;
    GD_CHECK_MSG(gd_markers_angles(t, &ms, &a, err, sizeof err) == GD_OK, "%s", err);
    if (!a.n) continue;
    GD_CHECK(a.forward[0] > 0.99); /* walks +x */
    GD_CHECK(a.up_axis == 2 && a.up_sign == 1);
    double* kd = malloc(sizeof(double) * n);
    for (size_t i = 0; i < n; i++) kd[i] = a.knee[i] * DEG;
    double r, off, rms;
    compare(kd, pig, n, &r, &off, &rms);
    printf("gait-pig %s knee, markers %s -> %s -> %s: r = %.4f, PiG - ours = %.2f deg mean, RMS %.2f deg\n", S,
           a.hip_name, a.knee_name, a.ankle_name, r, off, rms);
    GD_CHECK(strstr(a.hip_name, "Harrington") != NULL);
    GD_CHECK(r > 0.97);
    GD_CHECK(fabs(off) < 8);
    gd_markers_free(&a);
    /* defaults prefer joint centres: PiG's femur/tibia virtual markers */
    ms = gd_markers_default_settings;
    ms.side = side ? GD_MARKERS_LEFT : GD_MARKERS_RIGHT;
    GD_CHECK(gd_markers_angles(t, &ms, &a, err, sizeof err) == GD_OK);
    GD_CHECK(!strcmp(a.hip_name, side ? "LFEP" : "RFEP") && !strcmp(a.knee_name, side ? "LFEO" : "RFEO"));
    gd_markers_free(&a);
    /* Plug-in Gait's own joint centres: femur proximal/origin, tibia origin */
    char h[16], kn[16], an[16];
    snprintf(h, sizeof h, "%sFEP", S);
    snprintf(kn, sizeof kn, "%sFEO", S);
    snprintf(an, sizeof an, "%sTIO", S);
    gdTable* t2 = NULL;
    GD_CHECK(gd_c3d_points_table(c, 0, &t2, err, sizeof err) == GD_OK);
    ms.hip = h;
    ms.knee = kn;
    ms.ankle = an;
    GD_CHECK_MSG(gd_markers_angles(t2, &ms, &a, err, sizeof err) == GD_OK, "%s", err);
    if (a.n) {
      for (size_t i = 0; i < n; i++) kd[i] = a.knee[i] * DEG;
      compare(kd, pig, n, &r, &off, &rms);
      printf("gait-pig %s knee, PiG joint centres %s -> %s -> %s: r = %.4f, PiG - ours = %.2f deg mean, RMS %.2f deg\n",
             S, h, kn, an, r, off, rms);
      GD_CHECK(r > 0.99);
      GD_CHECK(rms < 4);
      gd_markers_free(&a);
    }
    gd_table_free(t2);
    free(kd);
  }
  free(pig);
  free(xyz);
  gd_table_free(t);
  gd_c3d_close(c);
}

static void test_gtk(void) {
  gdCsvOptions o = gd_csv_default_options;
  o.empty = GD_CSV_EMPTY_NAN;
  o.allow_nonfinite = 1;
  gdTable *raw = NULL, *ref = NULL;
  char err[256] = "";
  GD_CHECK_MSG(gd_csv_read(gd_test_path("gtk-leg2d-treadmill-subject7/rawdata.txt"), &o, &raw, err, sizeof err) ==
                   GD_OK,
               "%s", err);
  GD_CHECK_MSG(gd_csv_read(gd_test_path("gtk-leg2d-treadmill-subject7/refresults.csv"), NULL, &ref, err,
                           sizeof err) == GD_OK,
               "%s", err);
  if (!raw || !ref) {
    gd_table_free(raw);
    gd_table_free(ref);
    return;
  }
  gdMarkerAngles a;
  GD_CHECK_MSG(gd_markers_angles(raw, NULL, &a, err, sizeof err) == GD_OK, "%s", err);
  const double* kref = gd_table_column(ref, "knee_angle_rad");
  GD_CHECK(kref && a.n == ref->nrows);
  if (kref && a.n == ref->nrows) {
    GD_CHECK(!strcmp(a.hip_name, "RGTRO") && !strcmp(a.knee_name, "RLEK") && !strcmp(a.ankle_name, "RLM"));
    GD_CHECK(a.up_axis == 1 && a.forward[0] > 0.99); /* treadmill: forward from heel -> toe */
    double r, off, rms;
    compare(a.knee, kref, a.n, &r, &off, &rms);
    printf("GTK knee (unfiltered markers) vs leg2d reference (6 Hz): r = %.4f, offset %.3f deg, RMS %.2f deg; "
           "%ld samples filled, %ld NaN; thigh %.3f m, shank %.3f m\n",
           r, off * DEG, rms * DEG, a.filled, a.missing, a.thigh_length, a.shank_length);
    GD_CHECK(r > 0.995);
    GD_CHECK(fabs(off) * DEG < 1.0);
    GD_CHECK(rms * DEG < 2.5);
    /* the hip angle of leg2d is the thigh angle from the vertical (flexion +) */
    const double* href = gd_table_column(ref, "hip_angle_rad");
    if (href) {
      compare(a.thigh, href, a.n, &r, &off, &rms);
      printf("GTK thigh angle vs leg2d hip angle: r = %.4f, offset %.3f deg, RMS %.2f deg\n", r, off * DEG, rms * DEG);
    }
    gd_markers_free(&a);
  }
  gd_table_free(raw);
  gd_table_free(ref);
}

/* OpenSim gait2354 subject01: walk1.trc has thigh/shank clusters but no knee
 * or ankle markers; the static trial has both, so the knee (lateral/medial
 * midpoint) is rebuilt from the thigh cluster and the ankle from the shank
 * cluster; knee flexion against OpenSim IK -knee_angle_r (deg) */
static void test_gait2354(void) {
  gdTable *walk = NULL, *stat = NULL, *ik = NULL;
  char err[256] = "";
  GD_CHECK_MSG(gd_trc_read(gd_test_path("opensim-gait2354-subject01/subject01_walk1.trc"), &walk, err, sizeof err) ==
                   GD_OK,
               "%s", err);
  GD_CHECK_MSG(gd_trc_read(gd_test_path("opensim-gait2354-subject01/subject01_static.trc"), &stat, err, sizeof err) ==
                   GD_OK,
               "%s", err);
  GD_CHECK_MSG(gd_opensim_read(gd_test_path("opensim-gait2354-subject01/OutputReference/subject01_walk1_ik.mot"), &ik,
                               err, sizeof err) == GD_OK,
               "%s", err);
  if (!walk || !stat || !ik) goto out;
  /* without knee markers the defaults report what they tried */
  gdMarkerAngles a;
  GD_CHECK(gd_markers_angles(walk, NULL, &a, err, sizeof err) == GD_ERR_NODATA);
  GD_CHECK(strstr(err, "no knee marker") && strstr(err, "R.Knee.Lat"));
  for (int side = 0; side < 2; side++) {
    const char* S = side ? "L" : "R";
    char kl[32], km[32], al[32], am[32], tu[32], tf[32], tr[32], su[32], sf[32], sr[32], kn[32], an[32];
    snprintf(kl, 32, "%s.Knee.Lat", S), snprintf(km, 32, "%s.Knee.Med", S);
    snprintf(al, 32, "%s.Ankle.Lat", S), snprintf(am, 32, "%s.Ankle.Med", S);
    snprintf(tu, 32, "%s.Thigh.Upper", S), snprintf(tf, 32, "%s.Thigh.Front", S), snprintf(tr, 32, "%s.Thigh.Rear", S);
    snprintf(su, 32, "%s.Shank.Upper", S), snprintf(sf, 32, "%s.Shank.Front", S), snprintf(sr, 32, "%s.Shank.Rear", S);
    snprintf(kn, 32, "%s.KJC", S), snprintf(an, 32, "%s.AJC", S);
    const char* kt[2] = {kl, km};
    const char* at[2] = {al, am};
    const char* tc[3] = {tu, tf, tr};
    const char* sc[3] = {su, sf, sr};
    GD_CHECK_MSG(gd_markers_add_virtual(walk, stat, kn, kt, 2, tc, err, sizeof err) == GD_OK, "%s", err);
    GD_CHECK_MSG(gd_markers_add_virtual(walk, stat, an, at, 2, sc, err, sizeof err) == GD_OK, "%s", err);
    gdMarkerSettings ms = gd_markers_default_settings;
    ms.side = side ? GD_MARKERS_LEFT : GD_MARKERS_RIGHT;
    ms.knee = kn;
    ms.ankle = an;
    GD_CHECK_MSG(gd_markers_angles(walk, &ms, &a, err, sizeof err) == GD_OK, "%s", err);
    if (!a.n) continue;
    char col[32];
    snprintf(col, sizeof col, "knee_angle_%c", side ? 'l' : 'r');
    const double* kref = gd_table_column(ik, col);
    const double* tref = gd_table_column(ik, "time");
    GD_CHECK(kref && tref);
    if (!kref || !tref) {
      gd_markers_free(&a);
      continue;
    }
    /* match IK rows (0.40-1.60 s) to marker frames by time */
    double* ours = malloc(sizeof(double) * ik->nrows);
    double* theirs = malloc(sizeof(double) * ik->nrows);
    for (size_t i = 0; i < ik->nrows; i++) {
      ours[i] = NAN;
      theirs[i] = -kref[i];
      for (size_t j = 0; j < a.n; j++)
        if (fabs(a.time[j] - tref[i]) < 1e-3) ours[i] = a.knee[j] * DEG;
    }
    double r, off, rms;
    compare(ours, theirs, ik->nrows, &r, &off, &rms);
    printf("gait2354 %s knee (Harrington hip %s, cluster KJC/AJC) vs OpenSim IK: r = %.4f, IK - ours = %.2f deg "
           "mean, RMS %.2f deg; forward (%.2f, %.2f, %.2f), up axis %d\n",
           S, a.hip_name, r, off, rms, a.forward[0], a.forward[1], a.forward[2], a.up_axis);
    GD_CHECK(a.up_axis == 1); /* OpenSim lab: y up */
    GD_CHECK(r > 0.98);
    GD_CHECK(rms < 8);
    free(ours);
    free(theirs);
    gd_markers_free(&a);
  }
out:
  gd_table_free(walk);
  gd_table_free(stat);
  gd_table_free(ik);
}

/* gait-pig-nz.c3d walks in -x (and starts at frame 300): the forward
 * direction is detected as -x and knee flexion still matches Plug-in Gait */
static void test_minus_x(void) {
  gdC3d* c = NULL;
  char err[256] = "";
  GD_CHECK(gd_c3d_open(&c, gd_test_path("c3d-org-samples/sample_03/gait-pig-nz.c3d"), err, sizeof err) == GD_OK);
  if (!c) return;
  gdTable* t = NULL;
  GD_CHECK(gd_c3d_points_table(c, 1, &t, err, sizeof err) == GD_OK);
  const gdC3dInfo* in = gd_c3d_info(c);
  size_t n = (size_t)in->frame_count, np = (size_t)in->point_count;
  double* xyz = malloc(sizeof(double) * 3 * n * np);
  double* pig = malloc(sizeof(double) * n);
  double* kd = malloc(sizeof(double) * n);
  gd_c3d_read_points(c, 0, (long)n, xyz, NULL, NULL);
  int k = gd_c3d_point_find(c, "RKneeAngles");
  GD_CHECK(k >= 0 && t);
  gdMarkerAngles a;
  if (k >= 0 && t && gd_markers_angles(t, NULL, &a, err, sizeof err) == GD_OK) {
    GD_CHECK(a.forward[0] < -0.99);
    GD_CHECK_NEAR(a.time[0], 299.0 / 120.0, 1e-9);
    for (size_t i = 0; i < n; i++) {
      pig[i] = xyz[3 * (i * np + (size_t)k)];
      kd[i] = a.knee[i] * DEG;
    }
    double r, off, rms;
    compare(kd, pig, n, &r, &off, &rms);
    printf("gait-pig-nz (walking -x) R knee, %s -> %s -> %s vs PiG: r = %.4f, offset %.2f deg, RMS %.2f deg\n",
           a.hip_name, a.knee_name, a.ankle_name, r, off, rms);
    GD_CHECK(r > 0.99);
    GD_CHECK(rms < 3);
    gd_markers_free(&a);
  }
  free(xyz);
  free(pig);
  free(kd);
  gd_table_free(t);
  gd_c3d_close(c);
}

/* the one-call helper: files -> angle tables */
static void test_read_angles(void) {
  gdTable* t = NULL;
  char err[256] = "";
  GD_CHECK_MSG(gd_markers_read_angles(gd_test_path("c3d-org-samples/sample_03/gait-pig.c3d"), NULL, &t, err,
                                      sizeof err) == GD_OK,
               "%s", err);
  if (t) {
    /* PiG's joint centres exist only where its model was computed */
    printf("gait-pig via gd_markers_read_angles: %zu rows; %s\n", t->nrows, t->warning);
    GD_CHECK(t->nrows >= 100 && t->nrows <= 142);
    const double* k = gd_table_column(t, "knee_flexion_rad");
    const double* th = gd_table_column(t, "thigh_angle_rad");
    const double* sh = gd_table_column(t, "shank_angle_rad");
    GD_CHECK(k && th && sh && gd_table_column(t, "time_s"));
    if (k && th && sh) GD_CHECK_NEAR(k[70], th[70] + sh[70], 1e-12);
    GD_CHECK(gd_table_meta(t, "markers") && strstr(gd_table_meta(t, "markers"), "RFEP"));
    gd_table_free(t);
  }
  /* GTK CSV with gaps */
  GD_CHECK(gd_markers_read_angles(gd_test_path("gtk-leg2d-treadmill-subject7/rawdata.txt"), NULL, &t, err, sizeof err) ==
           GD_OK);
  if (t) {
    GD_CHECK_EQ_INT(t->nrows, 301);
    GD_CHECK(strstr(t->warning, "gap-filled") != NULL);
    gd_table_free(t);
  }
  /* gait2354 walk1 has no knee marker: the message says what was tried */
  GD_CHECK(gd_markers_read_angles(gd_test_path("opensim-gait2354-subject01/subject01_walk1.trc"), NULL, &t, err,
                                  sizeof err) == GD_ERR_NODATA);
  GD_CHECK(t == NULL && strstr(err, "subject01_walk1.trc: no knee marker"));
  /* a long gap in the middle: the longest clean stretch is kept */
  enum { N = 200 };
  double th2[N], sh2[N];
  double fwd[3] = {1, 0, 0};
  gdTable* syn = synth(2, fwd, N, 0.01, th2, sh2);
  long kx = gd_table_find(syn, "RANK_z_mm");
  for (int i = 60; i < 100; i++) syn->col[kx].v[i] = NAN;
  char path[512];
  snprintf(path, sizeof path, "%s/markers_gap.csv", GD_TEST_TMPDIR);
  GD_CHECK(gd_csv_write(syn, path, NULL, err, sizeof err) == GD_OK);
  gd_table_free(syn);
  GD_CHECK_MSG(gd_markers_read_angles(path, NULL, &t, err, sizeof err) == GD_OK, "%s", err);
  if (t) {
    GD_CHECK_EQ_INT(t->nrows, 100);
    GD_CHECK(strstr(t->warning, "kept samples 101-200 of 200") != NULL);
    GD_CHECK_NEAR(gd_table_column(t, "time_s")[0], 1.0, 1e-9);
    gd_table_free(t);
  }
  remove(path);
}

int main(void) {
  test_synthetic();
  GD_REQUIRE_DATA();
  test_gait_pig();
  test_gtk();
  test_gait2354();
  test_read_angles();
  test_minus_x();
  return gd_test_result();
}
