/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: whole-trial three-segment sagittal inverse dynamics from markers
 * and the ground reaction force (include/gaitdyn/trial/kinetics.h,
 * docs/kinetics.md). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/core/filter.h"
#include "gaitdyn/gyro/filter_zerolag.h"
#include "gaitdyn/gyro/filter_zerolag.h"
#include "gaitdyn/trial/kinetics.h"
#include "gaitdyn/trial/trial.h"
#include "core/internal.h"


const gdKineticsSettings gd_kinetics_default_settings = {
    {GD_MARKERS_RIGHT, NULL, NULL, NULL, -1, 0, -1, 0, 0.2, 0.0},
    NULL, NULL, 0.0, GD_ANTHRO_WINTER2009, GD_SEX_MALE, 6.0, -1.0, 2, 20.0, 9.81};

/* the result's arrays, for allocation and freeing */
enum { NSLOT = 1 + 7 * GD_NE_NJOINT + 2 };
static void slots(gdKinetics* k, double** p[NSLOT]) {
  int q = 0;
  p[q++] = &k->time;
  for (int j = 0; j < GD_NE_NJOINT; j++) {
    p[q++] = &k->angle_rad[j];
    p[q++] = &k->angvel_rad_s[j];
    p[q++] = &k->moment_Nm[j];
    p[q++] = &k->moment_Nm_per_kg[j];
    p[q++] = &k->force_N[j];
    p[q++] = &k->power_W[j];
    p[q++] = &k->power_W_per_kg[j];
  }
  p[q++] = &k->grf_N;
  p[q++] = &k->cop_m;
}

void gd_kinetics_free(gdKinetics* k) {
  if (!k) return;
  double** p[NSLOT];
  slots(k, p);
  for (int q = 0; q < NSLOT; q++) gdi_free(*p[q]);
  gdi_free(k->contact);
  memset(k, 0, sizeof *k);
}

/* every array NaN-filled (vectors n x 2) */
static gdStatus alloc_result(gdKinetics* k, size_t n) {
  double** p[NSLOT];
  slots(k, p);
  for (int q = 0; q < NSLOT; q++) {
    int vec = p[q] == &k->grf_N || p[q] == &k->cop_m;
    for (int j = 0; j < GD_NE_NJOINT; j++) vec |= p[q] == &k->force_N[j];
    size_t len = (vec ? 2 : 1) * n;
    *p[q] = gdi_malloc(len * sizeof(double));
    if (!*p[q]) return GD_ERR_NOMEM;
    for (size_t i = 0; i < len; i++) (*p[q])[i] = NAN;
  }
  k->contact = gdi_calloc(n, 1);
  return k->contact ? GD_OK : GD_ERR_NOMEM;
}

/* zero-lag low-pass in place (fc 0: none) */
static gdStatus lowpass(double* x, size_t n, double fc, int order, double rate) {
  if (!(fc > 0.0)) return GD_OK;
  return gd_filter_zerolag(x, x, n, GD_LOWPASS, order, fc, rate);
}

/* the longest stretch of frames where every point is finite */
static size_t longest_valid(const gdMarkerPoints* pt, size_t* first) {
  size_t best = 0, run = 0;
  *first = 0;
  for (size_t i = 0; i < pt->n; i++) {
    int ok = 1;
    for (int k = 0; k < GD_NPOINT; k++) ok &= isfinite(pt->p[k][2 * i]) && isfinite(pt->p[k][2 * i + 1]);
    run = ok ? run + 1 : 0;
    if (run > best) {
      best = run;
      *first = i + 1 - run;
    }
  }
  return best;
}

static int cmp_dbl(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

/* median of x[0..m-1] (reordered); m > 0 */
static double median_inplace(double* x, size_t m) {
  qsort(x, m, sizeof(double), cmp_dbl);
  return m % 2 ? x[m / 2] : 0.5 * (x[m / 2 - 1] + x[m / 2]);
}

/* segment parameters: the table's fractions on the marker lengths (the foot
 * rescaled from its table length to the heel-toe distance) */
static gdStatus segments(gdSegment seg[GD_NE_NSEG], const gdKineticsSettings* s, const double len[GD_NE_NSEG],
                         char* err, size_t err_sz) {
  gdAnthroInput in = gd_anthro_default_input;
  in.body_mass = s->body_mass;
  in.height = len[GD_NE_THIGH] / 0.245; /* Winter's thigh fraction; every length below is measured */
  in.sex = s->sex;
  in.table = s->table;
  in.thigh_length = len[GD_NE_THIGH];
  in.shank_length = len[GD_NE_SHANK];
  GD_TRY(gd_anthro_segment(&seg[GD_NE_THIGH], &in, GD_SEG_THIGH, err, err_sz));
  GD_TRY(gd_anthro_segment(&seg[GD_NE_SHANK], &in, GD_SEG_SHANK, err, err_sz));
  gdSegment f;
  GD_TRY(gd_anthro_segment(&f, &in, GD_SEG_FOOT, err, err_sz));
  const double r = len[GD_NE_FOOT] / f.length;
  seg[GD_NE_FOOT] = (gdSegment){f.mass, len[GD_NE_FOOT], f.com * r, f.inertia * r * r};
  return GD_OK;
}

/* The GRF in the sagittal plane (forward f, up u): force and moment about
 * the lab origin M0 = (r.f)(F.u) - (r.u)(F.f), 0 where unloaded; filtered at
 * the force rate and interpolated at the marker times tm (0 outside the
 * force record). out: 3 x n (Ff, Fu, M0); *h: median COP height. */
static gdStatus grf_sagittal(const gdGrf* g, const double f[3], const double u[3], const double* tm, size_t n,
                             double fc, int order, double* out, double* h, char* err, size_t err_sz) {
  const size_t ng = g->n;
  double* w = gdi_malloc(4 * (ng ? ng : 1) * sizeof(double));
  GD_RETURN_IF(!w, GD_ERR_NOMEM, err, err_sz, "kinetics: out of memory");
  size_t nh = 0;
  for (size_t i = 0; i < ng; i++) {
    const double* F = g->force + 3 * i;
    const double* r = g->cop + 3 * i;
    const double Ff = F[0] * f[0] + F[1] * f[1] + F[2] * f[2];
    const double Fu = F[0] * u[0] + F[1] * u[1] + F[2] * u[2];
    const double rf = r[0] * f[0] + r[1] * f[1] + r[2] * f[2];
    const double ru = r[0] * u[0] + r[1] * u[1] + r[2] * u[2];
    const int on = isfinite(rf + ru + Ff + Fu);
    w[i] = on ? Ff : 0.0;
    w[ng + i] = on ? Fu : 0.0;
    w[2 * ng + i] = on ? rf * Fu - ru * Ff : 0.0;
    if (on) w[3 * ng + nh++] = ru;
  }
  gdStatus st = GD_OK;
  if (ng >= 2 && fc > 0.0 && !(fc < 0.5 * g->rate_hz))
    st = gdi_errf(err, err_sz, GD_ERR_DOMAIN, "kinetics: force cut-off %g Hz is not below the forces' Nyquist "
                  "frequency %g Hz", fc, 0.5 * g->rate_hz);
  for (int c = 0; c < 3 && st == GD_OK && ng >= 2; c++) {
    st = lowpass(w + (size_t)c * ng, ng, fc, order, g->rate_hz);
    if (st != GD_OK) st = gdi_errf(err, err_sz, st, "kinetics: force filter: %s", gd_status_str(st));
  }
  for (size_t i = 0; i < n && st == GD_OK; i++) {
    const double x = (tm[i] - g->t0) * g->rate_hz;
    const double k0 = floor(x);
    for (int c = 0; c < 3; c++) {
      double v = 0.0;
      if (ng >= 1 && x >= -1e-9 && x <= (double)(ng - 1) + 1e-9) {
        size_t a = k0 < 0 ? 0 : (size_t)k0;
        if (a > ng - 1) a = ng - 1;
        size_t b = a + 1 < ng ? a + 1 : a;
        double wb = x - (double)a;
        wb = wb < 0 ? 0 : wb > 1 ? 1 : wb;
        v = (1 - wb) * w[(size_t)c * ng + a] + wb * w[(size_t)c * ng + b];
      }
      out[(size_t)c * n + i] = v;
    }
  }
  *h = nh ? median_inplace(w + 3 * ng, nh) : 0.0;
  gdi_free(w);
  return st;
}

static gdStatus check_settings(const gdKineticsSettings* s, const gdGrf* g, char* err, size_t err_sz) {
  GD_RETURN_IF(!(s->body_mass > 0.0) || !isfinite(s->body_mass), GD_ERR_ARG, err, err_sz,
               "kinetics: body mass %g kg: must be given and > 0", s->body_mass);
  GD_RETURN_IF(!(s->cutoff_hz >= 0.0) || !isfinite(s->cutoff_hz) || !isfinite(s->force_cutoff_hz), GD_ERR_ARG, err,
               err_sz, "kinetics: cut-off %g Hz: must be >= 0 (0 = no filter)", s->cutoff_hz);
  GD_RETURN_IF(s->order < 1 || s->order > GD_FILTER_MAX_ORDER, GD_ERR_ARG, err, err_sz,
               "kinetics: filter order %d: must be 1..%d", s->order, GD_FILTER_MAX_ORDER);
  GD_RETURN_IF(!(s->contact_threshold_N >= 0.0) || !isfinite(s->contact_threshold_N), GD_ERR_ARG, err, err_sz,
               "kinetics: contact threshold %g N: must be >= 0", s->contact_threshold_N);
  GD_RETURN_IF(!(s->gravity >= 0.0) || !isfinite(s->gravity), GD_ERR_ARG, err, err_sz,
               "kinetics: gravity %g m/s²: must be >= 0", s->gravity);
  if (g && g->n) {
    GD_RETURN_IF(!g->force || !g->cop, GD_ERR_ARG, err, err_sz, "kinetics: GRF %s without force or COP arrays",
                 g->source);
    GD_RETURN_IF(!(g->rate_hz > 0.0) || !isfinite(g->rate_hz) || !isfinite(g->t0), GD_ERR_ARG, err, err_sz,
                 "kinetics: GRF %s: rate %g Hz, t0 %g s", g->source, g->rate_hz, g->t0);
  }
  return GD_OK;
}

/* the marker rate over [0, m) of t, uniform within 5 % */
static gdStatus marker_rate(const double* t, size_t m, double* rate, char* err, size_t err_sz) {
  const double dt = (t[m - 1] - t[0]) / (double)(m - 1);
  GD_RETURN_IF(!(dt > 0.0), GD_ERR_DOMAIN, err, err_sz, "kinetics: time does not increase");
  for (size_t i = 1; i < m; i++)
    GD_RETURN_IF(!(fabs(t[i] - t[i - 1] - dt) <= 0.05 * dt), GD_ERR_DOMAIN, err, err_sz,
                 "kinetics: non-uniform marker sampling at t = %g s (interval %g s, mean %g s)", t[i],
                 t[i] - t[i - 1], dt);
  *rate = 1.0 / dt;
  return GD_OK;
}

/* the per-frame working arrays of the valid stretch, m frames each */
typedef struct kwork {
  double* pos[GD_NPOINT][2];           /* filtered points, forward / up */
  double* com[GD_NE_NSEG][2][3];       /* centre of mass: [seg][axis][position, velocity, acceleration] */
  double* phi[GD_NE_NSEG][3];          /* segment angle about +z: angle, rate, acceleration */
  double* load[3];                     /* sagittal GRF: Ff, Fu, M0 about the origin */
  double* tmp;
} kwork;
enum { KW_ARRAYS = GD_NPOINT * 2 + GD_NE_NSEG * 6 + GD_NE_NSEG * 3 + 3 + 1 };

static void kwork_map(kwork* w, double* base, size_t m) {
  size_t q = 0;
  for (int k = 0; k < GD_NPOINT; k++)
    for (int a = 0; a < 2; a++) w->pos[k][a] = base + m * q++;
  for (int k = 0; k < GD_NE_NSEG; k++)
    for (int a = 0; a < 2; a++)
      for (int d = 0; d < 3; d++) w->com[k][a][d] = base + m * q++;
  for (int k = 0; k < GD_NE_NSEG; k++)
    for (int d = 0; d < 3; d++) w->phi[k][d] = base + m * q++;
  for (int c = 0; c < 3; c++) w->load[c] = base + m * q++;
  w->tmp = base + m * q;
}

/* proximal and distal points of each segment: foot heel -> toe (its joint
 * the ankle), shank knee -> ankle, thigh hip -> knee */
static const int SEG_FROM[GD_NE_NSEG] = {GD_POINT_HEEL, GD_POINT_KNEE, GD_POINT_HIP};
static const int SEG_TO[GD_NE_NSEG] = {GD_POINT_TOE, GD_POINT_ANKLE, GD_POINT_KNEE};
static const int SEG_PROX[GD_NE_NSEG] = {GD_POINT_ANKLE, GD_POINT_KNEE, GD_POINT_HIP};

/* filtered points, centres of mass and segment angles with derivatives */
static gdStatus kinematics(kwork* w, const gdMarkerPoints* pt, size_t first, size_t m, double rate,
                           const gdKineticsSettings* s, gdSegment seg[GD_NE_NSEG], char* err, size_t err_sz) {
  const double* tm = pt->time + first;
  for (int k = 0; k < GD_NPOINT; k++)
    for (int a = 0; a < 2; a++) {
      for (size_t i = 0; i < m; i++) w->pos[k][a][i] = pt->p[k][2 * (first + i) + (size_t)a];
      gdStatus st = lowpass(w->pos[k][a], m, s->cutoff_hz, s->order, rate);
      GD_RETURN_IF(st != GD_OK, st, err, err_sz, "kinetics: marker filter (%s): %s", pt->name[k],
                   gd_status_str(st));
    }
  double len[GD_NE_NSEG];
  for (int k = 0; k < GD_NE_NSEG; k++) {
    for (size_t i = 0; i < m; i++)
      w->tmp[i] = hypot(w->pos[SEG_TO[k]][0][i] - w->pos[SEG_FROM[k]][0][i],
                        w->pos[SEG_TO[k]][1][i] - w->pos[SEG_FROM[k]][1][i]);
    len[k] = median_inplace(w->tmp, m);
  }
  GD_TRY(segments(seg, s, len, err, err_sz));
  const gdTrialSettings ts = {s->cutoff_hz, s->order, 0.05};
  for (int k = 0; k < GD_NE_NSEG; k++) {
    const double fr = seg[k].com / seg[k].length;
    /* q = 0: the raw points (their accelerations, below), q = 1: the filtered */
    for (int q = 0; q < 2; q++)
      for (size_t i = 0; i < m; i++) {
        double from[2], to[2];
        for (int c = 0; c < 2; c++) {
          from[c] = q ? w->pos[SEG_FROM[k]][c][i] : pt->p[SEG_FROM[k]][2 * (first + i) + (size_t)c];
          to[c] = q ? w->pos[SEG_TO[k]][c][i] : pt->p[SEG_TO[k]][2 * (first + i) + (size_t)c];
        }
        double* ph = w->phi[k][q ? 0 : 1];
        double ang = atan2(to[1] - from[1], to[0] - from[0]);
        if (i) ang += 2.0 * GD_PI * round((ph[i - 1] - ang) / (2.0 * GD_PI)); /* unwrap */
        ph[i] = ang;
        for (int c = 0; c < 2; c++) w->com[k][c][q ? 0 : 1][i] = from[c] + fr * (to[c] - from[c]);
      }
    /* accelerations as the two-link trial takes them (gd_trial_hip_acc: the
     * same low-pass, ends continued by a reflection about a fitted quadratic,
     * two central differences); rates of the filtered series */
    gdStatus st = gd_trial_hip_acc(w->phi[k][2], &ts, m, tm, w->phi[k][1], err, err_sz);
    for (int c = 0; c < 2 && st == GD_OK; c++) st = gd_trial_hip_acc(w->com[k][c][2], &ts, m, tm, w->com[k][c][1], err, err_sz);
    if (st == GD_OK) st = gd_filter_derivative(w->phi[k][1], tm, w->phi[k][0], m);
    for (int c = 0; c < 2 && st == GD_OK; c++) st = gd_filter_derivative(w->com[k][c][1], tm, w->com[k][c][0], m);
    GD_RETURN_IF(st != GD_OK, st, err, err_sz, "kinetics: derivatives: %s", gd_status_str(st));
  }
  return GD_OK;
}

/* one frame i of the stretch through the chain, into sample j of res */
static void frame(gdKinetics* res, const kwork* w, const gdSegment seg[GD_NE_NSEG], size_t i, size_t j, double h,
                  const gdKineticsSettings* s) {
  gdNeSegment sg[GD_NE_NSEG];
  for (int k = 0; k < GD_NE_NSEG; k++) {
    sg[k].mass = seg[k].mass;
    sg[k].inertia = seg[k].inertia;
    for (int a = 0; a < 2; a++) {
      sg[k].com[a] = w->com[k][a][0][i];
      sg[k].com_acc[a] = w->com[k][a][2][i];
      sg[k].prox[a] = w->pos[SEG_PROX[k]][a][i];
      sg[k].dist[a] = w->pos[SEG_TO[k]][a][i];
    }
    sg[k].ang_acc = w->phi[k][2][i];
  }
  double ang[GD_NE_NJOINT], vel[GD_NE_NJOINT];
  ang[GD_HIP_FLEXION] = w->phi[GD_NE_THIGH][0][i] + GD_PI / 2;
  vel[GD_HIP_FLEXION] = w->phi[GD_NE_THIGH][1][i];
  ang[GD_KNEE_FLEXION] = w->phi[GD_NE_THIGH][0][i] - w->phi[GD_NE_SHANK][0][i];
  vel[GD_KNEE_FLEXION] = w->phi[GD_NE_THIGH][1][i] - w->phi[GD_NE_SHANK][1][i];
  ang[GD_ANKLE_PLANTARFLEXION] = w->phi[GD_NE_SHANK][0][i] + GD_PI / 2 - w->phi[GD_NE_FOOT][0][i];
  vel[GD_ANKLE_PLANTARFLEXION] = w->phi[GD_NE_SHANK][1][i] - w->phi[GD_NE_FOOT][1][i];
  const gdNeLoad grf = {{w->load[0][i], w->load[1][i]}, {0.0, 0.0}, w->load[2][i]};
  gdNeChainResult r;
  gd_ne_chain(sg, &grf, s->gravity, vel, &r); /* inputs are finite; a NaN result shows as NaN */
  const double M = s->body_mass;
  for (int q = 0; q < GD_NE_NJOINT; q++) {
    res->angle_rad[q][j] = ang[q];
    res->angvel_rad_s[q][j] = vel[q];
    res->moment_Nm[q][j] = r.moment[q];
    res->moment_Nm_per_kg[q][j] = r.moment[q] / M;
    res->force_N[q][2 * j] = r.force[q][0];
    res->force_N[q][2 * j + 1] = r.force[q][1];
    res->power_W[q][j] = r.power[q];
    res->power_W_per_kg[q][j] = r.power[q] / M;
  }
  res->grf_N[2 * j] = grf.force[0];
  res->grf_N[2 * j + 1] = grf.force[1];
  res->contact[j] = grf.force[1] > s->contact_threshold_N;
  if (res->contact[j]) {
    res->cop_m[2 * j] = (grf.moment + h * grf.force[0]) / grf.force[1];
    res->cop_m[2 * j + 1] = h;
  }
}

gdStatus gd_kinetics_compute(gdKinetics* res, const gdTable* t, const gdGrf* g, const gdKineticsSettings* s,
                             char* err, size_t err_sz) {
  GD_RETURN_IF(!res || !t, GD_ERR_ARG, err, err_sz, "gd_kinetics_compute: NULL argument");
  memset(res, 0, sizeof *res);
  for (int q = 0; q < GD_NWARNING; q++) res->warning[q].last_index = -1;
  if (!s) s = &gd_kinetics_default_settings;
  GD_TRY(check_settings(s, g, err, err_sz));
  gdMarkerPoints pt;
  GD_TRY(gd_markers_points(t, &s->markers, s->heel, s->toe, &pt, err, err_sz));
  const char* src = t->source ? t->source : "markers";
  size_t first = 0, m = longest_valid(&pt, &first);
  gdStatus st = GD_OK;
  double* base = NULL;
  if (m < 5) {
    st = gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: %zu frames with all of %s, %s, %s, %s, %s (need 5)", src, m,
                  pt.name[0], pt.name[1], pt.name[2], pt.name[3], pt.name[4]);
    goto done;
  }
  double rate = 0.0;
  st = marker_rate(pt.time + first, m, &rate, err, err_sz);
  if (st != GD_OK) goto done;
  const double fc_f = s->force_cutoff_hz < 0.0 ? s->cutoff_hz : s->force_cutoff_hz;
  if (s->cutoff_hz > 0.0 && !(s->cutoff_hz < 0.5 * rate)) {
    st = gdi_errf(err, err_sz, GD_ERR_DOMAIN, "%s: cut-off %g Hz is not below the markers' Nyquist frequency %g Hz",
                  src, s->cutoff_hz, 0.5 * rate);
    goto done;
  }
  base = gdi_malloc((size_t)KW_ARRAYS * m * sizeof(double));
  if (!base || alloc_result(res, pt.n) != GD_OK) {
    st = gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", src);
    goto done;
  }
  kwork w;
  kwork_map(&w, base, m);
  st = kinematics(&w, &pt, first, m, rate, s, res->seg, err, err_sz);
  if (st != GD_OK) goto done;
  double h = 0.0;
  if (g && g->n) {
    double u[3] = {0, 0, 0};
    u[pt.up_axis] = pt.up_sign;
    st = grf_sagittal(g, pt.forward, u, pt.time + first, m, fc_f, s->order, w.load[0], &h, err, err_sz);
    if (st != GD_OK) goto done;
    snprintf(res->grf_source, sizeof res->grf_source, "%s", g->source);
  } else {
    for (size_t i = 0; i < 3 * m; i++) w.load[0][i] = 0.0;
  }
  memcpy(res->time, pt.time, pt.n * sizeof(double));
  for (size_t i = 0; i < m; i++) frame(res, &w, res->seg, i, first + i, h, s);
  res->n = pt.n;
  res->rate_hz = rate;
  res->first = first;
  res->last = first + m - 1;
  res->cutoff_hz = s->cutoff_hz;
  res->force_cutoff_hz = fc_f;
  res->body_mass = s->body_mass;
  snprintf(res->hip_name, sizeof res->hip_name, "%s", pt.name[GD_POINT_HIP]);
  snprintf(res->knee_name, sizeof res->knee_name, "%s", pt.name[GD_POINT_KNEE]);
  snprintf(res->ankle_name, sizeof res->ankle_name, "%s", pt.name[GD_POINT_ANKLE]);
  snprintf(res->heel_name, sizeof res->heel_name, "%s", pt.name[GD_POINT_HEEL]);
  snprintf(res->toe_name, sizeof res->toe_name, "%s", pt.name[GD_POINT_TOE]);
  res->up_axis = pt.up_axis;
  res->up_sign = pt.up_sign;
  memcpy(res->forward, pt.forward, sizeof res->forward);
  res->filled = pt.filled;
  if (pt.filled) res->warning[GD_WARN_GAP] = (gdWarningStat){pt.filled, (long)res->last};
  res->warning[GD_WARN_EDGE] = (gdWarningStat){4, (long)res->last};
done:
  gdi_free(base);
  gd_markers_points_free(&pt);
  if (st != GD_OK) gd_kinetics_free(res);
  return st;
}
