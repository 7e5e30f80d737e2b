/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: sagittal thigh and shank angles from marker trajectories (see
 * include/gaitdyn/trial/markers.h). */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/io/c3d.h"
#include "gaitdyn/trial/markers.h"
#include "core/internal.h"

const gdMarkerSettings gd_markers_default_settings = {
    .side = GD_MARKERS_RIGHT,
    .hip = NULL,
    .knee = NULL,
    .ankle = NULL,
    .up_axis = -1,
    .up_sign = 0,
    .forward_axis = -1,
    .forward_sign = 0,
    .max_gap = 0.2,     /* s */
    .length_to_m = 0.0, /* guess */
};

/* ------------------------------------------------------------------------ */
/* column lookup */

static int ieqn(const char* a, const char* b, size_t n) {
  for (size_t i = 0; i < n; i++) {
    if (toupper((unsigned char)a[i]) != toupper((unsigned char)b[i])) return 0;
    if (!a[i]) return 1;
  }
  return 1;
}

/* a marker's coordinate columns and metres per unit */
typedef struct mk {
  long col[3];  /* -1 when the axis is absent */
  int naxes;    /* 2 or 3 */
  double to_m;  /* m per unit */
} mk;

static double unit_m(gdUnit u) {
  if (u == GD_UNIT_MM) return 0.001;
  if (u == GD_UNIT_CM) return 0.01;
  if (u == GD_UNIT_M) return 1.0;
  return 0.0;
}

/* does column name `col` denote axis a of marker `name`? Accepts
 * [PREFIX:]NAME_x[_unit] and [PREFIX:]NAME.PosX */
static int col_is(const char* col, const char* name, int a) {
  const char* colon = strrchr(col, ':');
  const char* r = colon ? colon + 1 : col;
  size_t n = strlen(name);
  if (strlen(r) < n || !ieqn(r, name, n)) return 0;
  r += n;
  static const char lo[3] = {'x', 'y', 'z'};
  if (r[0] == '_' && tolower((unsigned char)r[1]) == lo[a] && (r[2] == 0 || r[2] == '_')) return 1;
  if (r[0] == '.' && ieqn(r + 1, "pos", 3) && tolower((unsigned char)r[4]) == lo[a] && r[5] == 0) return 1;
  return 0;
}

static int find_marker(const gdTable* t, const char* name, double length_to_m, mk* m) {
  m->naxes = 0;
  m->to_m = 0;
  for (int a = 0; a < 3; a++) {
    m->col[a] = -1;
    for (size_t j = 0; j < t->ncols; j++)
      if (col_is(t->col[j].name, name, a)) {
        m->col[a] = (long)j;
        break;
      }
  }
  if (m->col[0] < 0 || m->col[1] < 0) return 0;
  m->naxes = m->col[2] >= 0 ? 3 : 2;
  m->to_m = unit_m(t->col[m->col[0]].unit);
  if (m->to_m == 0) m->to_m = length_to_m;
  if (m->to_m == 0) {
    /* guess from the magnitude: human-scale lab coordinates above 20 are mm */
    double mx = 0;
    for (int a = 0; a < m->naxes; a++)
      for (size_t i = 0; i < t->nrows; i++) {
        double v = fabs(t->col[m->col[a]].v[i]);
        if (v > mx && isfinite(v)) mx = v;
      }
    m->to_m = mx > 20 ? 0.001 : 1.0;
  }
  return 1;
}

/* ------------------------------------------------------------------------ */
/* gap filling */

/* fill NaN runs of v (n samples at times tm) no longer than max_gap s that
 * have valid samples on both sides; returns the number of filled samples */
static long fill_gaps(double* v, const double* tm, size_t n, double max_gap) {
  long filled = 0;
  size_t i = 0;
  while (i < n) {
    if (!isnan(v[i])) {
      i++;
      continue;
    }
    size_t j = i;
    while (j < n && isnan(v[j])) j++;
    /* run [i, j) */
    if (i > 0 && j < n && tm[j] - tm[i - 1] <= max_gap + 1e-9) {
      for (size_t k = i; k < j; k++) {
        double w = (tm[k] - tm[i - 1]) / (tm[j] - tm[i - 1]);
        v[k] = v[i - 1] + w * (v[j] - v[i - 1]);
        filled++;
      }
    }
    i = j;
  }
  return filled;
}

/* marker positions in metres (n x 3, z = 0 for 2-D tables), gaps filled;
 * *filled counts the samples that were missing and got filled */
static gdStatus marker_xyz(const gdTable* t, const mk* m, const double* tm, double max_gap, double* out,
                           long* filled) {
  size_t n = t->nrows;
  double* v = gdi_malloc(n * sizeof(double));
  unsigned char* miss = gdi_calloc(n ? n : 1, 1);
  if (!v || !miss) {
    gdi_free(v);
    gdi_free(miss);
    return GD_ERR_NOMEM;
  }
  for (int a = 0; a < 3; a++) {
    if (m->col[a] < 0) {
      for (size_t i = 0; i < n; i++) out[3 * i + (size_t)a] = 0;
      continue;
    }
    for (size_t i = 0; i < n; i++) {
      /* a marker exactly at (0, 0, 0) is the older "not seen" encoding */
      int zero = 1;
      for (int q = 0; q < 3; q++)
        if (m->col[q] >= 0 && t->col[m->col[q]].v[i] != 0) zero = 0;
      v[i] = zero ? NAN : t->col[m->col[a]].v[i] * m->to_m;
      if (isnan(v[i])) miss[i] = 1;
    }
    if (max_gap > 0) fill_gaps(v, tm, n, max_gap);
    for (size_t i = 0; i < n; i++) out[3 * i + (size_t)a] = v[i];
  }
  for (size_t i = 0; i < n; i++)
    if (miss[i] && isfinite(out[3 * i] + out[3 * i + 1] + out[3 * i + 2])) (*filled)++;
  gdi_free(v);
  gdi_free(miss);
  return GD_OK;
}

/* ------------------------------------------------------------------------ */
/* joint points from the defaults of common marker sets */

/* candidate name with the side letter: "%s" gets "R"/"L" */
static void side_name(char* buf, size_t sz, const char* pat, char side) {
  char s[2] = {side, 0};
  snprintf(buf, sz, pat, s, s);
}

/* the first candidate present; returns 1 and fills m, or 0 */
static int first_of(const gdTable* t, const char* const* pats, char side, double lm, mk* m, char* used,
                    size_t used_sz) {
  for (int k = 0; pats[k]; k++) {
    char nm[64];
    side_name(nm, sizeof nm, pats[k], side);
    if (find_marker(t, nm, lm, m)) {
      snprintf(used, used_sz, "%s", nm);
      return 1;
    }
  }
  return 0;
}

/* point of a joint as the mean of one or two markers (n x 3, m) */
static gdStatus joint_mean(const gdTable* t, const mk* a, const mk* b, const double* tm, double max_gap,
                           double* out, long* filled) {
  GD_TRY(marker_xyz(t, a, tm, max_gap, out, filled));
  if (!b) return GD_OK;
  size_t n = t->nrows;
  double* o2 = gdi_malloc(3 * n * sizeof(double));
  if (!o2) return GD_ERR_NOMEM;
  gdStatus s = marker_xyz(t, b, tm, max_gap, o2, filled);
  if (s == GD_OK)
    for (size_t i = 0; i < 3 * n; i++) out[i] = 0.5 * (out[i] + o2[i]);
  gdi_free(o2);
  return s;
}

static void sub3(double r[3], const double a[3], const double b[3]) {
  for (int k = 0; k < 3; k++) r[k] = a[k] - b[k];
}
static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static double norm3(const double a[3]) { return sqrt(dot3(a, a)); }
static void cross3(double r[3], const double a[3], const double b[3]) {
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}

/* hip joint centre by Harrington et al. (2007, J Biomech 40:595), pelvis
 * frame: origin mid-ASIS, z to the right ASIS, x anterior (mid-PSIS to
 * mid-ASIS, made orthogonal to z), y = z x x superior; PW = inter-ASIS
 * distance, PD = mid-ASIS to mid-PSIS; HJC = (-0.24 PD - 9.9 mm,
 * -0.30 PW - 10.9 mm, +-(0.33 PW + 7.3 mm)), + for the right hip */
static int harrington(const gdTable* t, char side, const double* tm, double max_gap, double lm, double* out,
                      long* filled, char* used, size_t used_sz) {
  static const char* const sets[][4] = {{"RASI", "LASI", "RPSI", "LPSI"}, {"RASI", "LASI", "SACR", NULL},
                                        {"R.ASIS", "L.ASIS", "V.Sacral", NULL}, {"RASI", "LASI", "VSAC", NULL},
                                        {"RASIS", "LASIS", "SACR", NULL},
                                        {"R_ASIS", "L_ASIS", "R_PSIS", "L_PSIS"}};
  size_t n = t->nrows;
  for (size_t k = 0; k < sizeof sets / sizeof sets[0]; k++) {
    mk m[4];
    int ok = 1;
    for (int j = 0; j < 4 && ok; j++)
      if (sets[k][j] && (!find_marker(t, sets[k][j], lm, &m[j]) || m[j].naxes != 3)) ok = 0;
    if (!ok) continue;
    double* p[4] = {NULL, NULL, NULL, NULL};
    gdStatus s = GD_OK;
    for (int j = 0; j < 4 && s == GD_OK; j++) {
      if (!sets[k][j]) continue;
      p[j] = gdi_malloc(3 * n * sizeof(double));
      if (!p[j]) s = GD_ERR_NOMEM;
      else s = marker_xyz(t, &m[j], tm, max_gap, p[j], filled);
    }
    if (s == GD_OK) {
      for (size_t i = 0; i < n; i++) {
        const double* ra = p[0] + 3 * i;
        const double* la = p[1] + 3 * i;
        double o[3], back[3], z[3], x[3], y[3], d[3];
        for (int q = 0; q < 3; q++) {
          o[q] = 0.5 * (ra[q] + la[q]);
          back[q] = p[3] ? 0.5 * (p[2][3 * i + (size_t)q] + p[3][3 * i + (size_t)q]) : p[2][3 * i + (size_t)q];
        }
        sub3(z, ra, la);
        double pw = norm3(z);
        sub3(d, o, back);
        double pd = norm3(d);
        for (int q = 0; q < 3; q++) z[q] /= pw;
        double dz = dot3(d, z);
        for (int q = 0; q < 3; q++) x[q] = d[q] - dz * z[q];
        double nx = norm3(x);
        for (int q = 0; q < 3; q++) x[q] /= nx;
        cross3(y, z, x);
        double hx = -0.24 * pd - 0.0099, hy = -0.30 * pw - 0.0109, hz = (0.33 * pw + 0.0073) * (side == 'R' ? 1 : -1);
        for (int q = 0; q < 3; q++) out[3 * i + (size_t)q] = o[q] + hx * x[q] + hy * y[q] + hz * z[q];
      }
      snprintf(used, used_sz, "%s/%s/%s%s%s (Harrington)", sets[k][0], sets[k][1], sets[k][2], sets[k][3] ? "/" : "",
               sets[k][3] ? sets[k][3] : "");
    }
    for (int j = 0; j < 4; j++) gdi_free(p[j]);
    if (s != GD_OK) return -1;
    return 1;
  }
  return 0;
}

static const char* const HIP_NAMES[] = {"%sHJC", "%sFEP", "%s_HJC", "%sHIP", NULL};
static const char* const HIP_GT_NAMES[] = {"%sGTRO", "%sGT", "%sGTR", "%sGRT", "%sTRC", "%s.Trochanter", "%s_GT", NULL};
static const char* const KNEE_JC_NAMES[] = {"%sKJC", "%sFEO", "%s_KJC", NULL};
static const char* const KNEE_NAMES[] = {"%sKNE", "%s.Knee.Lat", "%sLEK", "%sLFE", "%sLFC", "%sLKN", "%sKNEE",
                                         "%s_Knee_Lat", NULL};
static const char* const KNEE_MED_NAMES[] = {"%sKNM", "%s.Knee.Med", "%sMEK", "%sMFE", "%sMFC", "%sMKN", "%sKNEM", NULL};
static const char* const ANKLE_JC_NAMES[] = {"%sAJC", "%sTIO", "%s_AJC", NULL};
static const char* const ANKLE_NAMES[] = {"%sANK", "%s.Ankle.Lat", "%sLM", "%sLMAL", "%sLMA", "%s_Ankle_Lat", NULL};
static const char* const ANKLE_MED_NAMES[] = {"%sMED", "%s.Ankle.Med", "%sMM", "%sMMAL", "%sMMA", NULL};
static const char* const HEEL_NAMES[] = {"%sHEE", "%s.Heel", "%sHEEL", "%sCAL", NULL};
static const char* const TOE_NAMES[] = {"%sTOE", "%s.Toe.Tip", "%sMT5", "%sFMH", "%sMT2", "%sTOE2", NULL};

/* knee or ankle: named, joint centre, lateral+medial midpoint, lateral */
static int joint_point(const gdTable* t, const char* given, const char* const* jc, const char* const* lat,
                       const char* const* med, char side, const double* tm, double max_gap, double lm, double* out,
                       long* filled, char* used, size_t used_sz, gdStatus* st) {
  mk a, b;
  *st = GD_OK;
  if (given) {
    if (!find_marker(t, given, lm, &a)) return 0;
    snprintf(used, used_sz, "%s", given);
    *st = joint_mean(t, &a, NULL, tm, max_gap, out, filled);
    return 1;
  }
  if (first_of(t, jc, side, lm, &a, used, used_sz)) {
    *st = joint_mean(t, &a, NULL, tm, max_gap, out, filled);
    return 1;
  }
  /* lateral and medial pairs, same index in both lists */
  for (int k = 0; lat[k]; k++) {
    char nl[64], nm[64];
    side_name(nl, sizeof nl, lat[k], side);
    if (!find_marker(t, nl, lm, &a)) continue;
    for (int q = 0; med[q]; q++) {
      side_name(nm, sizeof nm, med[q], side);
      if (find_marker(t, nm, lm, &b)) {
        snprintf(used, used_sz, "mid %.28s+%.28s", nl, nm);
        *st = joint_mean(t, &a, &b, tm, max_gap, out, filled);
        return 1;
      }
    }
    snprintf(used, used_sz, "%s", nl);
    *st = joint_mean(t, &a, NULL, tm, max_gap, out, filled);
    return 1;
  }
  return 0;
}

static void list_tried(char* buf, size_t sz, const char* const* pats, char side) {
  size_t len = strlen(buf);
  for (int k = 0; pats[k] && len + 16 < sz; k++) {
    char nm[64];
    side_name(nm, sizeof nm, pats[k], side);
    snprintf(buf + len, sz - len, "%s%s", len ? ", " : "", nm);
    len = strlen(buf);
  }
}

static int cmp_dbl(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

/* median of the finite distances |a_i - b_i| */
static double median_dist(const double* a, const double* b, size_t n, double* tmp) {
  size_t m = 0;
  for (size_t i = 0; i < n; i++) {
    double d[3];
    sub3(d, a + 3 * i, b + 3 * i);
    double v = norm3(d);
    if (isfinite(v)) tmp[m++] = v;
  }
  if (!m) return NAN;
  qsort(tmp, m, sizeof(double), cmp_dbl);
  return m % 2 ? tmp[m / 2] : 0.5 * (tmp[m / 2 - 1] + tmp[m / 2]);
}

/* ------------------------------------------------------------------------ */
/* angles */

void gd_markers_free(gdMarkerAngles* a) {
  if (!a) return;
  gdi_free(a->time);
  gdi_free(a->thigh);
  gdi_free(a->shank);
  gdi_free(a->knee);
  a->time = a->thigh = a->shank = a->knee = NULL;
  a->n = 0;
}

static const char* const TIME_NAMES[] = {"time_s", "time", "TimeStamp", "Time", NULL};

/* hip, knee and ankle of one leg (n x 3, m, gaps filled) and the lab's
 * vertical and forward direction; the names used, the axes and the filled
 * count go into info */
static gdStatus leg_points(const gdTable* t, const gdMarkerSettings* s, const double* tm, double* hip, double* kne,
                           double* ank, gdMarkerAngles* out, char* err, size_t err_sz) {
  const char* src = t->source ? t->source : "markers";
  char side = s->side == GD_MARKERS_LEFT ? 'L' : 'R';
  const char* sidename = side == 'L' ? "left" : "right";
  size_t n = t->nrows;
  double max_gap = s->max_gap > 0 ? s->max_gap : 0;
  double lm = s->length_to_m;
  gdStatus st = GD_OK;

  /* hip: named marker, joint-centre names, Harrington, trochanter */
  {
    int got = 0;
    mk m;
    if (s->hip && !strcmp(s->hip, "HARRINGTON")) {
      int h = harrington(t, side, tm, max_gap, lm, hip, &out->filled, out->hip_name, sizeof out->hip_name);
      if (h < 0) {
        st = gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", src);
        goto done;
      }
      if (h > 0) got = 2;
    } else if (s->hip) {
      if (find_marker(t, s->hip, lm, &m)) {
        snprintf(out->hip_name, sizeof out->hip_name, "%s", s->hip);
        got = 1;
      }
    } else if (first_of(t, HIP_NAMES, side, lm, &m, out->hip_name, sizeof out->hip_name)) {
      got = 1;
    } else {
      int h = harrington(t, side, tm, max_gap, lm, hip, &out->filled, out->hip_name, sizeof out->hip_name);
      if (h < 0) {
        st = gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", src);
        goto done;
      }
      if (h > 0) got = 2;
      else if (first_of(t, HIP_GT_NAMES, side, lm, &m, out->hip_name, sizeof out->hip_name)) got = 1;
    }
    if (got == 1) st = joint_mean(t, &m, NULL, tm, max_gap, hip, &out->filled);
    if (!got) {
      char tried[400] = "";
      if (s->hip) snprintf(tried, sizeof tried, "%s", s->hip);
      else {
        list_tried(tried, sizeof tried, HIP_NAMES, side);
        snprintf(tried + strlen(tried), sizeof tried - strlen(tried), ", pelvis markers RASI/LASI+RPSI/LPSI|SACR");
        list_tried(tried, sizeof tried, HIP_GT_NAMES, side);
      }
      st = gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: no hip marker for the %s leg (tried %s)", src, sidename, tried);
      goto done;
    }
    if (st != GD_OK) goto nomem;
  }
  /* knee and ankle */
  if (!joint_point(t, s->knee, KNEE_JC_NAMES, KNEE_NAMES, KNEE_MED_NAMES, side, tm, max_gap, lm, kne, &out->filled,
                   out->knee_name, sizeof out->knee_name, &st)) {
    char tried[400] = "";
    if (s->knee) snprintf(tried, sizeof tried, "%s", s->knee);
    else {
      list_tried(tried, sizeof tried, KNEE_JC_NAMES, side);
      list_tried(tried, sizeof tried, KNEE_NAMES, side);
    }
    st = gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: no knee marker for the %s leg (tried %s)", src, sidename, tried);
    goto done;
  }
  if (st != GD_OK) goto nomem;
  if (!joint_point(t, s->ankle, ANKLE_JC_NAMES, ANKLE_NAMES, ANKLE_MED_NAMES, side, tm, max_gap, lm, ank,
                   &out->filled, out->ankle_name, sizeof out->ankle_name, &st)) {
    char tried[400] = "";
    if (s->ankle) snprintf(tried, sizeof tried, "%s", s->ankle);
    else {
      list_tried(tried, sizeof tried, ANKLE_JC_NAMES, side);
      list_tried(tried, sizeof tried, ANKLE_NAMES, side);
    }
    st = gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: no ankle marker for the %s leg (tried %s)", src, sidename, tried);
    goto done;
  }
  if (st != GD_OK) goto nomem;

  /* vertical: the axis along which the hip lies farthest above the ankle */
  {
    double mean[3] = {0, 0, 0};
    long cnt = 0;
    for (size_t i = 0; i < n; i++) {
      double d[3];
      sub3(d, hip + 3 * i, ank + 3 * i);
      if (!isfinite(d[0] + d[1] + d[2])) continue;
      for (int q = 0; q < 3; q++) mean[q] += d[q];
      cnt++;
    }
    if (!cnt) {
      st = gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: no sample where the %s hip and ankle are both visible", src,
                    sidename);
      goto done;
    }
    if (s->up_axis >= 0 && s->up_axis <= 2) {
      out->up_axis = s->up_axis;
      out->up_sign = s->up_sign < 0 ? -1 : 1;
    } else {
      int best = 0;
      for (int q = 1; q < 3; q++)
        if (fabs(mean[q]) > fabs(mean[best])) best = q;
      out->up_axis = best;
      out->up_sign = mean[best] >= 0 ? 1 : -1;
    }
  }
  /* forward: given axis, or the horizontal hip progression, or on a
   * treadmill the mean heel -> toe direction */
  {
    double f[3] = {0, 0, 0};
    int ua = out->up_axis;
    if (s->forward_axis >= 0 && s->forward_axis <= 2 && s->forward_axis != ua) {
      f[s->forward_axis] = s->forward_sign < 0 ? -1 : 1;
    } else {
      size_t i0 = n, i1 = n;
      for (size_t i = 0; i < n; i++)
        if (isfinite(hip[3 * i] + hip[3 * i + 1] + hip[3 * i + 2])) {
          if (i0 == n) i0 = i;
          i1 = i;
        }
      double d[3] = {0, 0, 0};
      if (i0 < n) sub3(d, hip + 3 * i1, hip + 3 * i0);
      d[ua] = 0;
      if (norm3(d) >= 0.3) {
        for (int q = 0; q < 3; q++) f[q] = d[q] / norm3(d);
      } else {
        mk he, to;
        char u1[64], u2[64];
        if (first_of(t, HEEL_NAMES, side, lm, &he, u1, sizeof u1) && first_of(t, TOE_NAMES, side, lm, &to, u2, sizeof u2)) {
          double* a = gdi_malloc(3 * n * sizeof(double));
          double* b = gdi_malloc(3 * n * sizeof(double));
          long dummy = 0;
          if (a && b && marker_xyz(t, &he, tm, 0, a, &dummy) == GD_OK && marker_xyz(t, &to, tm, 0, b, &dummy) == GD_OK) {
            for (size_t i = 0; i < n; i++) {
              double v[3];
              sub3(v, b + 3 * i, a + 3 * i);
              if (isfinite(v[0] + v[1] + v[2]))
                for (int q = 0; q < 3; q++) f[q] += v[q];
            }
          }
          gdi_free(a);
          gdi_free(b);
          if (!a || !b) goto nomem;
        }
        f[ua] = 0;
        double nf = norm3(f);
        if (nf > 0) {
          for (int q = 0; q < 3; q++) f[q] /= nf;
        } else {
          /* nothing tells the direction: first horizontal axis, positive */
          f[0] = f[1] = f[2] = 0;
          f[ua == 0 ? 1 : 0] = 1;
        }
      }
    }
    memcpy(out->forward, f, sizeof f);
  }
  return GD_OK;
nomem:
  return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", src);
done:
  return st;
}

gdStatus gd_markers_angles(const gdTable* t, const gdMarkerSettings* s, gdMarkerAngles* out, char* err,
                           size_t err_sz) {
  if (!t || !out) return gdi_errf(err, err_sz, GD_ERR_ARG, "gd_markers_angles: NULL argument");
  memset(out, 0, sizeof *out);
  gdi_warnings_clear(out->warning);
  if (!s) s = &gd_markers_default_settings;
  const char* src = t->source ? t->source : "markers";
  char side = s->side == GD_MARKERS_LEFT ? 'L' : 'R';
  const char* sidename = side == 'L' ? "left" : "right";
  size_t n = t->nrows;
  GD_RETURN_IF(n < 2, GD_ERR_NODATA, err, err_sz, "%s: %zu samples (need at least 2)", src, n);
  long tc = gd_table_find_any(t, TIME_NAMES);
  GD_RETURN_IF(tc < 0, GD_ERR_FORMAT, err, err_sz, "%s: no time column (expected time_s, time or TimeStamp)", src);
  const double* tm = t->col[tc].v;

  gdStatus st = GD_OK;
  double* hip = gdi_malloc(3 * n * sizeof(double));
  double* kne = gdi_malloc(3 * n * sizeof(double));
  double* ank = gdi_malloc(3 * n * sizeof(double));
  double* tmp = gdi_malloc(3 * n * sizeof(double));
  if (!hip || !kne || !ank || !tmp) {
    st = gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", src);
    goto done;
  }

  st = leg_points(t, s, tm, hip, kne, ank, out, err, err_sz);
  if (st != GD_OK) goto done;

  /* angles in the (forward, up) plane: θt = atan2(d.f, -d.u) for d = knee -
   * hip; θs = atan2(-e.f, -e.u) for e = ankle - knee (backward positive) */
  out->time = gdi_malloc(n * sizeof(double));
  out->thigh = gdi_malloc(n * sizeof(double));
  out->shank = gdi_malloc(n * sizeof(double));
  out->knee = gdi_malloc(n * sizeof(double));
  if (!out->time || !out->thigh || !out->shank || !out->knee) goto nomem;
  out->n = n;
  {
    double u[3] = {0, 0, 0};
    u[out->up_axis] = out->up_sign;
    for (size_t i = 0; i < n; i++) {
      double d[3], e[3];
      sub3(d, kne + 3 * i, hip + 3 * i);
      sub3(e, ank + 3 * i, kne + 3 * i);
      out->time[i] = tm[i];
      out->thigh[i] = atan2(dot3(d, out->forward), -dot3(d, u));
      out->shank[i] = atan2(-dot3(e, out->forward), -dot3(e, u));
      out->knee[i] = out->thigh[i] + out->shank[i];
      if (isnan(out->knee[i])) out->missing++;
    }
  }
  out->thigh_length = median_dist(hip, kne, n, tmp);
  out->shank_length = median_dist(kne, ank, n, tmp);
  if (out->missing == (long)n) {
    st = gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: the %s hip, knee and ankle markers are never visible together",
                  src, sidename);
    goto done;
  }
  gdi_warning_add(out->warning, GD_WARN_GAP, out->filled, (long)n - 1);
  st = GD_OK;
  goto done;
nomem:
  st = gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", src);
done:
  gdi_free(hip);
  gdi_free(kne);
  gdi_free(ank);
  gdi_free(tmp);
  if (st != GD_OK) gd_markers_free(out);
  return st;
}

/* ------------------------------------------------------------------------ */
/* sagittal points */

void gd_markers_points_free(gdMarkerPoints* p) {
  if (!p) return;
  gdi_free(p->time);
  for (int k = 0; k < GD_NPOINT; k++) gdi_free(p->p[k]);
  memset(p, 0, sizeof *p);
}

/* heel or toe: the given name or the first default present */
static int foot_point(const gdTable* t, const char* given, const char* const* pats, char side, double lm, mk* m,
                      char* used, size_t used_sz) {
  if (!given) return first_of(t, pats, side, lm, m, used, used_sz);
  snprintf(used, used_sz, "%s", given);
  return find_marker(t, given, lm, m);
}

gdStatus gd_markers_points(const gdTable* t, const gdMarkerSettings* s, const char* heel, const char* toe,
                           gdMarkerPoints* out, char* err, size_t err_sz) {
  if (!t || !out) return gdi_errf(err, err_sz, GD_ERR_ARG, "gd_markers_points: NULL argument");
  memset(out, 0, sizeof *out);
  if (!s) s = &gd_markers_default_settings;
  const char* src = t->source ? t->source : "markers";
  char side = s->side == GD_MARKERS_LEFT ? 'L' : 'R';
  size_t n = t->nrows;
  GD_RETURN_IF(n < 2, GD_ERR_NODATA, err, err_sz, "%s: %zu samples (need at least 2)", src, n);
  long tc = gd_table_find_any(t, TIME_NAMES);
  GD_RETURN_IF(tc < 0, GD_ERR_FORMAT, err, err_sz, "%s: no time column (expected time_s, time or TimeStamp)", src);
  gdMarkerAngles info;
  memset(&info, 0, sizeof info);
  double* xyz = gdi_malloc(3 * n * GD_NPOINT * sizeof(double));
  out->time = gdi_malloc(n * sizeof(double));
  gdStatus st = GD_OK;
  for (int k = 0; k < GD_NPOINT; k++) {
    out->p[k] = gdi_malloc(2 * n * sizeof(double));
    if (!out->p[k]) st = GD_ERR_NOMEM;
  }
  if (!xyz || !out->time || st != GD_OK) {
    st = gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", src);
    goto done;
  }
  out->n = n;
  memcpy(out->time, t->col[tc].v, n * sizeof(double));
  st = leg_points(t, s, out->time, xyz, xyz + 3 * n, xyz + 6 * n, &info, err, err_sz);
  if (st != GD_OK) goto done;
  {
    const char* given[2] = {heel, toe};
    const char* const* pats[2] = {HEEL_NAMES, TOE_NAMES};
    for (int k = 0; k < 2; k++) {
      mk m;
      char* used = out->name[GD_POINT_HEEL + k];
      const int found = foot_point(t, given[k], pats[k], side, s->length_to_m, &m, used, sizeof out->name[0]);
      if (!found && k == 0 && !given[k]) {
        /* no heel marker: the foot line starts at the ankle (Winter's own foot, ankle -> toe) */
        memcpy(xyz + 3 * n * (size_t)GD_POINT_HEEL, xyz + 3 * n * (size_t)GD_POINT_ANKLE, 3 * n * sizeof(double));
        snprintf(used, sizeof out->name[0], "%.40s (no heel marker)", info.ankle_name);
        continue;
      }
      if (!found) {
        char tried[400] = "";
        if (given[k]) snprintf(tried, sizeof tried, "%s", given[k]);
        else list_tried(tried, sizeof tried, pats[k], side);
        st = gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: no %s marker for the %s leg (tried %s)", src,
                      k ? "toe" : "heel", side == 'L' ? "left" : "right", tried);
        goto done;
      }
      st = joint_mean(t, &m, NULL, out->time, s->max_gap > 0 ? s->max_gap : 0, xyz + 3 * n * (size_t)(3 + k),
                      &info.filled);
      if (st != GD_OK) {
        st = gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", src);
        goto done;
      }
    }
  }
  snprintf(out->name[GD_POINT_HIP], sizeof out->name[0], "%s", info.hip_name);
  snprintf(out->name[GD_POINT_KNEE], sizeof out->name[0], "%s", info.knee_name);
  snprintf(out->name[GD_POINT_ANKLE], sizeof out->name[0], "%s", info.ankle_name);
  out->up_axis = info.up_axis;
  out->up_sign = info.up_sign;
  memcpy(out->forward, info.forward, sizeof out->forward);
  out->filled = info.filled;
  {
    double u[3] = {0, 0, 0};
    u[info.up_axis] = info.up_sign;
    for (int k = 0; k < GD_NPOINT; k++)
      for (size_t i = 0; i < n; i++) {
        const double* x = xyz + 3 * n * (size_t)k + 3 * i;
        out->p[k][2 * i] = dot3(x, info.forward);
        out->p[k][2 * i + 1] = dot3(x, u);
      }
  }
done:
  gdi_free(xyz);
  if (st != GD_OK) gd_markers_points_free(out);
  return st;
}

/* ------------------------------------------------------------------------ */
/* virtual markers from a cluster */

/* orthonormal frame of three points: origin a, x towards b, z normal to abc */
static int frame3(const double* a, const double* b, const double* c, double R[3][3]) {
  double x[3], v[3], z[3], y[3];
  sub3(x, b, a);
  sub3(v, c, a);
  cross3(z, x, v);
  double nx = norm3(x), nz = norm3(z);
  if (!(nx > 0) || !(nz > 0)) return 0;
  for (int q = 0; q < 3; q++) x[q] /= nx, z[q] /= nz;
  cross3(y, z, x);
  for (int q = 0; q < 3; q++) R[q][0] = x[q], R[q][1] = y[q], R[q][2] = z[q];
  return 1;
}

gdStatus gd_markers_add_virtual(gdTable* t, const gdTable* statik, const char* name, const char* const* targets,
                                int ntargets, const char* const cluster[3], char* err, size_t err_sz) {
  if (!t || !statik || !name || !targets || ntargets < 1 || !cluster)
    return gdi_errf(err, err_sz, GD_ERR_ARG, "gd_markers_add_virtual: bad argument");
  const char* ss = statik->source ? statik->source : "static";
  const char* ts = t->source ? t->source : "trial";
  mk m;
  size_t ns = statik->nrows, n = t->nrows;
  /* local coordinates of the target mean, averaged over the static trial */
  double loc[3] = {0, 0, 0};
  long cnt = 0;
  mk cs[3], tg[8];
  GD_RETURN_IF(ntargets > 8, GD_ERR_ARG, err, err_sz, "gd_markers_add_virtual: at most 8 targets");
  for (int k = 0; k < 3; k++)
    GD_RETURN_IF(!find_marker(statik, cluster[k], 0, &cs[k]) || cs[k].naxes != 3, GD_ERR_NODATA, err, err_sz,
                 "%s: no 3-D cluster marker %s", ss, cluster[k]);
  for (int k = 0; k < ntargets; k++)
    GD_RETURN_IF(!find_marker(statik, targets[k], 0, &tg[k]) || tg[k].naxes != 3, GD_ERR_NODATA, err, err_sz,
                 "%s: no 3-D marker %s", ss, targets[k]);
  for (size_t i = 0; i < ns; i++) {
    double p[3][3], g[3] = {0, 0, 0}, R[3][3];
    for (int k = 0; k < 3; k++)
      for (int q = 0; q < 3; q++) p[k][q] = statik->col[cs[k].col[q]].v[i] * cs[k].to_m;
    for (int k = 0; k < ntargets; k++)
      for (int q = 0; q < 3; q++) g[q] += statik->col[tg[k].col[q]].v[i] * tg[k].to_m / ntargets;
    if (!isfinite(g[0] + g[1] + g[2]) || !frame3(p[0], p[1], p[2], R)) continue;
    double d[3];
    sub3(d, g, p[0]);
    for (int q = 0; q < 3; q++) loc[q] += R[0][q] * d[0] + R[1][q] * d[1] + R[2][q] * d[2];
    cnt++;
  }
  GD_RETURN_IF(!cnt, GD_ERR_NODATA, err, err_sz, "%s: cluster and targets of %s never visible together", ss, name);
  for (int q = 0; q < 3; q++) loc[q] /= (double)cnt;
  /* rebuild in the trial */
  mk ct[3];
  for (int k = 0; k < 3; k++)
    GD_RETURN_IF(!find_marker(t, cluster[k], 0, &ct[k]) || ct[k].naxes != 3, GD_ERR_NODATA, err, err_sz,
                 "%s: no 3-D cluster marker %s", ts, cluster[k]);
  m = ct[0];
  const char* u = m.to_m == 0.001 ? "mm" : m.to_m == 0.01 ? "cm" : "m";
  size_t base = t->ncols;
  for (int q = 0; q < 3; q++) {
    char nm[160];
    snprintf(nm, sizeof nm, "%.140s_%c_%s", name, "xyz"[q], u);
    gdStatus s = gd_table_add_column(t, nm, NULL);
    if (s != GD_OK) return gdi_errf(err, err_sz, s, "%s: cannot add column %s", ts, nm);
  }
  for (size_t i = 0; i < n; i++) {
    double p[3][3], R[3][3];
    for (int k = 0; k < 3; k++)
      for (int q = 0; q < 3; q++) p[k][q] = t->col[ct[k].col[q]].v[i] * ct[k].to_m;
    int ok = isfinite(p[0][0] + p[0][1] + p[0][2] + p[1][0] + p[1][1] + p[1][2] + p[2][0] + p[2][1] + p[2][2]) &&
             frame3(p[0], p[1], p[2], R);
    for (int q = 0; q < 3; q++)
      t->col[base + (size_t)q].v[i] =
          ok ? (p[0][q] + R[q][0] * loc[0] + R[q][1] * loc[1] + R[q][2] * loc[2]) / m.to_m : NAN;
  }
  return GD_OK;
}

/* ------------------------------------------------------------------------ */
/* marker file -> angle table */

gdStatus gd_markers_read_angles(const char* path, const gdMarkerSettings* s, gdTable** out, char* err,
                                size_t err_sz) {
  if (!path || !out) return gdi_errf(err, err_sz, GD_ERR_ARG, "gd_markers_read_angles: NULL argument");
  *out = NULL;
  gdTable* t = NULL;
  gdStatus st;
  gdFormat f = gd_io_format_from_path(path);
  if (f == GD_FORMAT_C3D) {
    gdC3d* c = NULL;
    st = gd_c3d_open(&c, path, err, err_sz);
    if (st == GD_OK) st = gd_c3d_points_table(c, 0, &t, err, err_sz);
    gd_c3d_close(c);
  } else if (f == GD_FORMAT_TRC) {
    st = gd_trc_read(path, &t, err, err_sz);
  } else {
    gdCsvOptions o = gd_csv_default_options;
    o.empty = GD_CSV_EMPTY_NAN;
    o.allow_nonfinite = 1;
    st = gd_csv_read(path, &o, &t, err, err_sz);
  }
  if (st != GD_OK) return st;
  gdMarkerAngles a;
  st = gd_markers_angles(t, s, &a, err, err_sz);
  gd_table_free(t);
  if (st != GD_OK) return st;
  /* the longest stretch where both segment angles exist */
  size_t best0 = 0, bestn = 0, i = 0;
  while (i < a.n) {
    if (isnan(a.knee[i])) {
      i++;
      continue;
    }
    size_t j = i;
    while (j < a.n && !isnan(a.knee[j])) j++;
    if (j - i > bestn) best0 = i, bestn = j - i;
    i = j;
  }
  gdTable* r = NULL;
  st = gd_table_create(&r);
  static const char* const names[] = {"time_s", "thigh_angle_rad", "shank_angle_rad", "knee_flexion_rad"};
  for (int k = 0; st == GD_OK && k < 4; k++) st = gd_table_add_column(r, names[k], NULL);
  for (size_t k = best0; st == GD_OK && k < best0 + bestn; k++) {
    double row[4] = {a.time[k], a.thigh[k], a.shank[k], a.knee[k]};
    st = gd_table_append_row(r, row, (long)k + 1);
  }
  char v[256];
  if (st == GD_OK) st = gd_table_set_meta(r, "markers_source", path);
  snprintf(v, sizeof v, "%s -> %s -> %s", a.hip_name, a.knee_name, a.ankle_name);
  if (st == GD_OK) st = gd_table_set_meta(r, "markers", v);
  snprintf(v, sizeof v, "(%.3f, %.3f, %.3f), up axis %d%s", a.forward[0], a.forward[1], a.forward[2], a.up_axis,
           a.up_sign < 0 ? " (negative)" : "");
  if (st == GD_OK) st = gd_table_set_meta(r, "forward", v);
  if (st != GD_OK) {
    gd_table_free(r);
    gd_markers_free(&a);
    return gdi_errf(err, err_sz, st, "%s: out of memory", path);
  }
  if (a.filled || bestn < a.n)
    snprintf(r->warning, sizeof r->warning,
             "%s: %ld marker samples gap-filled (gaps <= %.3g s); %s", path, a.filled,
             (s ? s : &gd_markers_default_settings)->max_gap, bestn < a.n ? "" : "no sample lost");
  if (bestn < a.n) {
    size_t len = strlen(r->warning);
    snprintf(r->warning + len, sizeof r->warning - len, "kept samples %zu-%zu of %zu (longest stretch without a missing marker)",
             best0 + 1, best0 + bestn, a.n);
  }
  gd_markers_free(&a);
  *out = r;
  return GD_OK;
}
