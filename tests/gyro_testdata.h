/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Test helpers of the gyroscope tests: load the shared marker recordings
 * (GTK treadmill 100 Hz, OpenSim subject01_walk1 60 Hz), segment angles,
 * force-plate truth events, and event matching statistics. Test code only. */
#ifndef GD_GYRO_TESTDATA_H
#define GD_GYRO_TESTDATA_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/io/c3d.h"
#include "gaitdyn/gyro/events.h"
#include "gaitdyn/gyro/filter_zerolag.h"
#include "gaitdyn/trial/markers.h"
#include "gaitdyn/gyro/virtual_imu.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define GT_MAXN 4096
#define GT_MAXEV 64

/* one leg of a trial: thigh and shank sagittal angles, truth contacts */
typedef struct gtLeg {
  double thigh[GT_MAXN], shank[GT_MAXN]; /* rad, distal end forward */
  gdEvent truth[GT_MAXEV];
  size_t ntruth;
  /* fp[i] = 1: truth[i] is a force-plate contact (20 N); 0: an event the
   * file labels (C3D EVENT group) that no plate confirms, which marks
   * where the recording's swings are but is not contact truth */
  int fp[GT_MAXEV];
} gtLeg;

typedef struct gtTrial {
  const char* name;
  size_t n;
  double rate, t0;
  int nleg;
  gtLeg leg[2];
  int side[2];
  int partial; /* 1: the truth events cover only part of the recording */
} gtTrial;

/* linear interpolation over NaN runs (ends held) */
static inline void gt_fill_nan(double* x, size_t n) {
  long last = -1;
  for (size_t i = 0; i < n; i++) {
    if (isnan(x[i])) continue;
    if (last < 0)
      for (size_t j = 0; j < i; j++) x[j] = x[i];
    else
      for (size_t j = (size_t)last + 1; j < i; j++)
        x[j] = x[last] + (x[i] - x[last]) * (double)(j - (size_t)last) / (double)(i - (size_t)last);
    last = (long)i;
  }
  if (last >= 0)
    for (size_t j = (size_t)last + 1; j < n; j++) x[j] = x[last];
}

/* contact events from a vertical force sampled at (t, fy): up-crossing of
 * thr = HS, down-crossing = TO, linearly interpolated */
static inline size_t gt_force_events(gdEvent* ev, size_t cap, const double* t, const double* fy,
                                     size_t n, double thr, int side) {
  size_t k = 0;
  for (size_t i = 1; i < n && k < cap; i++) {
    int a = fy[i - 1] > thr, b = fy[i] > thr;
    if (a == b) continue;
    double u = (thr - fy[i - 1]) / (fy[i] - fy[i - 1]);
    ev[k].time = t[i - 1] + u * (t[i] - t[i - 1]);
    ev[k].index = (long)i;
    ev[k].type = b ? GD_EVENT_HS : GD_EVENT_TO;
    ev[k].side = side;
    k++;
  }
  return k;
}

/* zero-lag low-pass of a segment angle against marker noise */
static inline void gt_smooth(double* x, size_t n, double fc, double rate) {
  if (fc > 0) gd_filter_zerolag(x, x, n, GD_LOWPASS, 2, fc, rate);
}

/* GTK treadmill subject 7: RGTRO→RLEK thigh, RLEK→RLM shank, FP2.ForY truth */
static inline int gt_load_gtk(gtTrial* tr, const char* path, double smooth_hz) {
  FILE* f = fopen(path, "r");
  if (!f) return -1;
  static double col[16][GT_MAXN];
  char line[4096];
  size_t n = 0;
  while (fgets(line, sizeof line, f) && n < GT_MAXN) {
    if (line[0] == '%') continue;
    char* p = line;
    for (int c = 0; c < 16; c++) {
      char* e;
      while (*p == ' ' || *p == '\t') p++;
      if (!strncmp(p, "NaN", 3)) col[c][n] = NAN, e = p + 3;
      else col[c][n] = strtod(p, &e);
      p = e;
    }
    n++;
  }
  fclose(f);
  memset(tr, 0, sizeof *tr);
  tr->name = "gtk";
  tr->n = n;
  tr->rate = 100.0;
  tr->t0 = col[0][0];
  tr->nleg = 1;
  tr->side[0] = GD_RIGHT;
  for (int c = 1; c < 16; c++) gt_fill_nan(col[c], n);
  gtLeg* L = &tr->leg[0];
  gd_virtual_imu_segment_angle(L->thigh, col[3], col[4], col[5], col[6], n);
  gd_virtual_imu_segment_angle(L->shank, col[5], col[6], col[7], col[8], n);
  gt_smooth(L->thigh, n, smooth_hz, tr->rate);
  gt_smooth(L->shank, n, smooth_hz, tr->rate);
  L->ntruth = gt_force_events(L->truth, GT_MAXEV, col[0], col[14], n, 20.0, GD_RIGHT);
  for (size_t i = 0; i < L->ntruth; i++) L->fp[i] = 1;
  return 0;
}

/* 2-D rotation angle (about +z: x forward, y up) of a marker cluster relative
 * to its first frame (least squares, all markers) */
static inline void gt_cluster_angle(double* th, double (*x)[GT_MAXN], double (*y)[GT_MAXN], int m,
                                    size_t n) {
  double rx[8], ry[8], cx = 0, cy = 0;
  for (int k = 0; k < m; k++) cx += x[k][0] / m, cy += y[k][0] / m;
  for (int k = 0; k < m; k++) rx[k] = x[k][0] - cx, ry[k] = y[k][0] - cy;
  double prev = 0;
  for (size_t i = 0; i < n; i++) {
    double px = 0, py = 0, s = 0, c = 0;
    for (int k = 0; k < m; k++) px += x[k][i] / m, py += y[k][i] / m;
    for (int k = 0; k < m; k++) {
      double qx = x[k][i] - px, qy = y[k][i] - py;
      s += rx[k] * qy - ry[k] * qx;
      c += rx[k] * qx + ry[k] * qy;
    }
    double a = atan2(s, c);
    if (i > 0) a += 2 * M_PI * round((prev - a) / (2 * M_PI));
    th[i] = prev = a;
  }
}

/* upsample a 60 Hz series by an integer factor with a natural cubic spline */
static inline void gt_upsample(double* out, const double* x, size_t n, int fac) {
  /* natural cubic spline second derivatives (tridiagonal solve) */
  static double m2[GT_MAXN], c[GT_MAXN], d[GT_MAXN];
  m2[0] = m2[n - 1] = 0;
  c[0] = 0, d[0] = 0;
  for (size_t i = 1; i + 1 < n; i++) {
    double r = 6.0 * (x[i + 1] - 2 * x[i] + x[i - 1]);
    double den = 4.0 - c[i - 1];
    c[i] = 1.0 / den;
    d[i] = (r - d[i - 1]) / den;
  }
  for (size_t i = n - 1; i-- > 1;) m2[i] = d[i] - c[i] * m2[i + 1];
  for (size_t i = 0; i + 1 < n; i++)
    for (int j = 0; j < fac; j++) {
      double u = (double)j / fac;
      out[i * (size_t)fac + (size_t)j] = (1 - u) * x[i] + u * x[i + 1] +
                                         ((1 - u) * (1 - u) * (1 - u) - (1 - u)) * m2[i] / 6.0 +
                                         (u * u * u - u) * m2[i + 1] / 6.0;
    }
  out[(n - 1) * (size_t)fac] = x[n - 1];
}

/* OpenSim subject01_walk1: thigh and shank cluster angles (both legs), GRF
 * truth (right: ground_force_vy, left: 1_ground_force_vy), upsampled ×fac */
static inline int gt_load_opensim(gtTrial* tr, const char* trc, const char* mot, int fac,
                                  double smooth_hz) {
  FILE* f = fopen(trc, "r");
  if (!f) return -1;
  static char line[65536];
  static double mk[41][3][GT_MAXN];
  size_t n = 0;
  int ln = 0;
  while (fgets(line, sizeof line, f)) {
    if (++ln <= 5) continue;
    char* p = line;
    char* e;
    strtod(p, &e); /* frame */
    if (e == p) continue;
    p = e;
    strtod(p, &e); /* time */
    p = e;
    for (int k = 0; k < 41; k++)
      for (int a = 0; a < 3; a++) {
        mk[k][a][n] = strtod(p, &e);
        if (e == p) mk[k][a][n] = NAN;
        p = e;
      }
    n++;
  }
  fclose(f);
  memset(tr, 0, sizeof *tr);
  tr->name = "opensim";
  tr->rate = 60.0 * fac;
  tr->t0 = 0.0;
  tr->nleg = 2;
  tr->side[0] = GD_RIGHT, tr->side[1] = GD_LEFT;
  /* clusters: R thigh 3,4,5; L thigh 6,7,8; R shank 9,10,11; L shank 12,13,14 (0-based) */
  int cl[4] = {3, 9, 6, 12};
  static double ang[GT_MAXN];
  for (int s = 0; s < 2; s++)
    for (int seg = 0; seg < 2; seg++) {
      int b = cl[2 * s + seg];
      double(*x)[GT_MAXN] = malloc(3 * sizeof *x);
      double(*y)[GT_MAXN] = malloc(3 * sizeof *y);
      for (int k = 0; k < 3; k++) {
        memcpy(x[k], mk[b + k][0], n * sizeof(double));
        memcpy(y[k], mk[b + k][1], n * sizeof(double));
        gt_fill_nan(x[k], n), gt_fill_nan(y[k], n);
      }
      gt_cluster_angle(ang, x, y, 3, n);
      free(x), free(y);
      gt_smooth(ang, n, smooth_hz, 60.0);
      gt_upsample(seg ? tr->leg[s].shank : tr->leg[s].thigh, ang, n, fac);
    }
  tr->n = (n - 1) * (size_t)fac + 1;

  /* force plates */
  f = fopen(mot, "r");
  if (!f) return -1;
  static double t[GT_MAXN * 4], fr[GT_MAXN * 4], fl[GT_MAXN * 4];
  size_t m = 0;
  int hdr = 1;
  while (fgets(line, sizeof line, f) && m < GT_MAXN * 4) {
    if (hdr) {
      if (!strncmp(line, "endheader", 9)) hdr = 2;
      else if (hdr == 2) hdr = 0; /* column names */
      continue;
    }
    double v[19];
    char* p = line;
    for (int c = 0; c < 19; c++) {
      char* e;
      v[c] = strtod(p, &e);
      p = e;
    }
    t[m] = v[0], fr[m] = v[2], fl[m] = v[8];
    m++;
  }
  fclose(f);
  tr->leg[0].ntruth = gt_force_events(tr->leg[0].truth, GT_MAXEV, t, fr, m, 20.0, GD_RIGHT);
  tr->leg[1].ntruth = gt_force_events(tr->leg[1].truth, GT_MAXEV, t, fl, m, 20.0, GD_LEFT);
  for (int l = 0; l < 2; l++)
    for (size_t i = 0; i < tr->leg[l].ntruth; i++) tr->leg[l].fp[i] = 1;
  return 0;
}

/* C3D gait trial (Plug-in Gait / CGM marker sets): thigh and shank angles of
 * both legs from the library's marker kinematics (gd_markers_read_angles:
 * hip, knee and ankle joint centres), upsampled ×fac by a cubic spline; the
 * EVENT group's Foot Strike / Foot Off of each side, and for those that a
 * force plate confirms (a 20 N crossing of |Fz| within 20 ms) the plate's
 * time as truth (fp = 1). Returns 0, or -1 with a message on stderr. */
static inline int gt_load_c3d(gtTrial* tr, const char* path, const char* name, int fac,
                              double smooth_hz) {
  memset(tr, 0, sizeof *tr);
  tr->name = name;
  tr->nleg = 2;
  tr->side[0] = GD_RIGHT, tr->side[1] = GD_LEFT;
  tr->partial = 1;
  char err[512];
  static double a[GT_MAXN], b[GT_MAXN];
  for (int l = 0; l < 2; l++) {
    gdMarkerSettings ms = gd_markers_default_settings;
    ms.side = l ? GD_MARKERS_LEFT : GD_MARKERS_RIGHT;
    gdTable* t = NULL;
    if (gd_markers_read_angles(path, &ms, &t, err, sizeof err) != GD_OK) {
      fprintf(stderr, "%s\n", err);
      return -1;
    }
    long ct = gd_table_find(t, "time_s"), cth = gd_table_find(t, "thigh_angle_rad");
    long csh = gd_table_find(t, "shank_angle_rad");
    size_t n = t->nrows;
    if (ct < 0 || cth < 0 || csh < 0 || n < 10 || (n - 1) * (size_t)fac + 1 > GT_MAXN) {
      gd_table_free(t);
      return -1;
    }
    double rate = (double)(n - 1) / (t->col[ct].v[n - 1] - t->col[ct].v[0]);
    /* the markers module gives θs backward-positive; the gyroscope tests
     * use distal end forward for both segments */
    for (size_t i = 0; i < n; i++) a[i] = t->col[cth].v[i], b[i] = -t->col[csh].v[i];
    double t0 = t->col[ct].v[0];
    gd_table_free(t);
    gt_smooth(a, n, smooth_hz, rate);
    gt_smooth(b, n, smooth_hz, rate);
    size_t m = (n - 1) * (size_t)fac + 1;
    if (l == 0) {
      tr->n = m, tr->rate = rate * fac, tr->t0 = t0;
    } else if (m != tr->n || fabs(t0 - tr->t0) > 1e-9) {
      fprintf(stderr, "%s: left and right angles cover different spans\n", path);
      return -1;
    }
    gt_upsample(tr->leg[l].thigh, a, n, fac);
    gt_upsample(tr->leg[l].shank, b, n, fac);
  }
  gdC3d* c = NULL;
  if (gd_c3d_open(&c, path, err, sizeof err) != GD_OK) {
    fprintf(stderr, "%s\n", err);
    return -1;
  }
  /* plate contact transitions (any plate) */
  double fpt[64];
  int nfp = 0;
  const gdC3dInfo* in = gd_c3d_info(c);
  long ns = in->frame_count * in->analog_per_frame;
  double* f = malloc((size_t)ns * 3 * sizeof *f);
  for (int p = 0; f && p < in->force_plate_count; p++) {
    if (gd_c3d_read_plate(c, p, 0, ns, 20.0, f, NULL, NULL) != GD_OK) continue;
    int on = 0;
    for (long i = 0; i < ns && nfp < 64; i++) {
      int o = fabs(f[3 * i + 2]) > 20.0;
      if (o != on) fpt[nfp++] = in->start_time + (double)i / in->analog_rate;
      on = o;
    }
  }
  free(f);
  for (int i = 0;; i++) {
    gdC3dEvent e;
    if (gd_c3d_event(c, i, &e) != GD_OK) break;
    int l = !strncmp(e.context, "Right", 5) ? 0 : !strncmp(e.context, "Left", 4) ? 1 : -1;
    int ty = strstr(e.label, "Strike") ? GD_EVENT_HS : strstr(e.label, "Off") ? GD_EVENT_TO : -1;
    gtLeg* L = l >= 0 ? &tr->leg[l] : NULL;
    if (!L || ty < 0 || L->ntruth >= GT_MAXEV) continue;
    size_t k = L->ntruth++;
    L->truth[k].time = e.time, L->truth[k].type = (gdEventType)ty, L->truth[k].side = tr->side[l];
    L->truth[k].index = -1, L->fp[k] = 0;
    for (int j = 0; j < nfp; j++)
      if (fabs(fpt[j] - e.time) < 0.02) L->truth[k].time = fpt[j], L->fp[k] = 1;
  }
  gd_c3d_close(c);
  for (int l = 0; l < 2; l++) { /* time order */
    gtLeg* L = &tr->leg[l];
    for (size_t i = 1; i < L->ntruth; i++)
      for (size_t j = i; j > 0 && L->truth[j].time < L->truth[j - 1].time; j--) {
        gdEvent x = L->truth[j];
        int y = L->fp[j];
        L->truth[j] = L->truth[j - 1], L->fp[j] = L->fp[j - 1];
        L->truth[j - 1] = x, L->fp[j - 1] = y;
      }
  }
  return 0;
}

/* matching statistics of detected vs truth contact events */
typedef struct gtScore {
  int n_truth[2], n_match[2], n_missed[2], n_extra[2]; /* [HS, TO] */
  double sum_abs[2], sum_signed[2], max_abs[2];
} gtScore;

/* score one leg: a truth event is evaluable when it lies at least `margin`
 * s inside the recording and (HS) has a truth TO before it / (TO) a truth
 * HS after it in the recording (a full swing is seen); matched to the
 * nearest detection of the same type within tol s; detections of HS/TO
 * matching no truth event are extra. fp (nullable): only truth events with
 * fp[i] == want are scored; all of them count for evaluability and
 * matching. partial = 1: truth covers only part of the recording (a C3D
 * EVENT group), so detections more than 0.3 s outside the first and last
 * truth event are not counted as extra. */
static inline void gt_score_sel(gtScore* sc, const gdEvent* det, size_t ndet, const gdEvent* truth,
                                size_t ntruth, const int* fp, int want, int partial,
                                double t_begin, double t_end, double tol) {
  int used[256] = {0};
  for (size_t i = 0; i < ntruth; i++) {
    const gdEvent* e = &truth[i];
    int ty = e->type == GD_EVENT_HS ? 0 : 1;
    int evaluable = 0;
    for (size_t j = 0; j < ntruth; j++) {
      if (ty == 0 && truth[j].type == GD_EVENT_TO && truth[j].time < e->time) evaluable = 1;
      if (ty == 1 && truth[j].type == GD_EVENT_HS && truth[j].time > e->time) evaluable = 1;
    }
    if (e->time < t_begin + 0.1 || e->time > t_end - 0.15) evaluable = 0;
    long best = -1;
    for (size_t j = 0; j < ndet && j < 256; j++) {
      if (det[j].type != e->type || used[j]) continue;
      if (fabs(det[j].time - e->time) > tol) continue;
      if (best < 0 || fabs(det[j].time - e->time) < fabs(det[best].time - e->time)) best = (long)j;
    }
    if (best >= 0) used[best] = 1;
    if (!evaluable || (fp && fp[i] != want)) continue;
    sc->n_truth[ty]++;
    if (best < 0) {
      sc->n_missed[ty]++;
      continue;
    }
    double d = det[best].time - e->time;
    sc->n_match[ty]++;
    sc->sum_abs[ty] += fabs(d);
    sc->sum_signed[ty] += d;
    if (fabs(d) > sc->max_abs[ty]) sc->max_abs[ty] = fabs(d);
  }
  double lo = -INFINITY, hi = INFINITY;
  if (partial && ntruth > 0) lo = truth[0].time - 0.3, hi = truth[ntruth - 1].time + 0.3;
  for (size_t j = 0; j < ndet && j < 256; j++)
    if (!used[j] && det[j].type != GD_EVENT_MS && det[j].time > lo && det[j].time < hi)
      sc->n_extra[det[j].type == GD_EVENT_HS ? 0 : 1]++;
}

static inline void gt_score(gtScore* sc, const gdEvent* det, size_t ndet, const gdEvent* truth,
                            size_t ntruth, double t_begin, double t_end, double tol) {
  gt_score_sel(sc, det, ndet, truth, ntruth, NULL, 1, 0, t_begin, t_end, tol);
}

static inline void gt_print(const char* label, const gtScore* sc) {
  for (int ty = 0; ty < 2; ty++) {
    int m = sc->n_match[ty];
    printf("%-34s %s: truth %2d matched %2d missed %d extra %d  mean|e| %6.1f ms  mean e %+6.1f ms  max|e| %5.1f ms\n",
           label, ty ? "TO" : "HS", sc->n_truth[ty], m, sc->n_missed[ty], sc->n_extra[ty],
           m ? 1e3 * sc->sum_abs[ty] / m : NAN, m ? 1e3 * sc->sum_signed[ty] / m : NAN,
           1e3 * sc->max_abs[ty]);
  }
}

#endif
