/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: both feet's ground reaction forces from a C3D file's force
 * platforms (see include/gaitdyn/io/c3d_grf.h and docs/c3d.md).
 *
 * Vectors are lab frame, SI. For a plate with surface centre C, upward unit
 * normal n and wrench (F, M about C), the centre of pressure on the surface
 * is C + r with r = n x M / (n . F) (the point of the surface about which the
 * moment is parallel to n) and the free moment is T = n . (M - r x F). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/io/c3d_grf.h"
#include "core/internal.h"

const gdC3dGrfOptions gd_c3d_grf_default_options = {20.0, 0.1, 1};

#define FOOT_NEAR_M 0.15     /* a foot farther than this from the COP is not the plate's */
#define ON_PLATE_HEIGHT 0.10 /* a marker within this of the surface may stand on it, m */
#define ON_PLATE_SPEED 0.5   /* ... and moves slower than this, m/s */
#define ON_PLATE_MIN_S 0.04  /* ... for at least this long */
#define OVER_HEIGHT 0.15     /* zeroing: a foot marker this low over the plate may load it */
#define OFF_PLATE_M 0.05     /* a foot marker this far outside the outline: the foot is partly off */
#define MIN_CONTACT_S 0.05
#define GAP_S 0.02
#define MAX_LOAD 1e6         /* N, N*m: no force plate reads more */
#define MAX_BYTES 2e9        /* working memory refused beyond this */

static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross3(double r[3], const double a[3], const double b[3]) {
  double t[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  memcpy(r, t, sizeof t);
}

static int unit3(double v[3]) {
  double n = sqrt(dot3(v, v));
  if (!(n > 0) || !isfinite(n)) return 0;
  for (int j = 0; j < 3; j++) v[j] /= n;
  return 1;
}

/* ------------------------------------------------------------------------ */
/* foot markers */

enum { REAR, FRONT, ANKLE, NMARK };
static const char* const HEEL[] = {"%sHEE", "%s.Heel", "%sHEEL", "%sCAL", "%s_HEE", "%s_Heel", NULL};
static const char* const TOE[] = {"%sTOE", "%s.Toe", "%s.TO", "%s.Toe.Tip", "%sMT2", "%sFMH", "%sTOE2", "%sMT5",
                                  "%sPM1", "%sMT1", "%s_TOE", "%s_Toe", NULL};
static const char* const ANK[] = {"%sANK", "%s.Ankle", "%s.Ankle.Lat", "%sLMAL", "%sLMA", "%sLM", "%s_ANK",
                                  "%s_Ankle_Lat", "%sAJC", NULL};

static int find_one(const gdC3d* c, const char* const* names, const char* side) {
  char nm[64];
  for (int k = 0; names[k]; k++) {
    snprintf(nm, sizeof nm, names[k], side);
    int i = gd_c3d_point_find(c, nm);
    if (i >= 0) return i;
  }
  return -1;
}

typedef struct footMarks {
  int idx[2][NMARK]; /* [side][REAR/FRONT/ANKLE] point index, -1 if absent */
  const double* xyz; /* frames x points x 3, point units */
  long nframes;
  int npoints;
  double to_m;
  double rate; /* frames/s */
} footMarks;

/* position (m) of marker `which` of side at frame f; 0 when absent/invalid */
static int mark_at(const footMarks* fm, int side, int which, long f, double p[3]) {
  int i = fm->idx[side][which];
  if (i < 0 || f < 0 || f >= fm->nframes) return 0;
  const double* q = fm->xyz + 3 * ((size_t)f * (size_t)fm->npoints + (size_t)i);
  if (!(isfinite(q[0]) && isfinite(q[1]) && isfinite(q[2]))) return 0;
  for (int j = 0; j < 3; j++) p[j] = q[j] * fm->to_m;
  return 1;
}

/* horizontal distance (normal to u) from point x to the foot at frame f:
 * to the segment rear (heel, else ankle) - front (toe), else the one point */
static double foot_dist(const footMarks* fm, int side, long f, const double x[3], const double u[3]) {
  double a[3], b[3];
  int ha = mark_at(fm, side, REAR, f, a) || mark_at(fm, side, ANKLE, f, a);
  int hb = mark_at(fm, side, FRONT, f, b);
  if (!ha && !hb) return NAN;
  if (!ha) memcpy(a, b, sizeof a);
  if (!hb) memcpy(b, a, sizeof b);
  double ab[3], ax[3];
  for (int j = 0; j < 3; j++) ab[j] = b[j] - a[j], ax[j] = x[j] - a[j];
  double abu = dot3(ab, u), axu = dot3(ax, u);
  for (int j = 0; j < 3; j++) ab[j] -= abu * u[j], ax[j] -= axu * u[j];
  double L2 = dot3(ab, ab), t = L2 > 0 ? dot3(ax, ab) / L2 : 0;
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  double d[3];
  for (int j = 0; j < 3; j++) d[j] = ax[j] - t * ab[j];
  return sqrt(dot3(d, d));
}

/* ------------------------------------------------------------------------ */
/* plate geometry and wrench */

typedef struct plate {
  double ctr[3], n[3], ax[3], ay[3]; /* surface centre (m), upward normal, in-plane axes */
  double hx, hy;                     /* half extents along ax, ay (m) */
  int type;
  double *F, *M, *cop, *T;           /* ns x 3 (T: ns), zeroed */
  double* up;                        /* ns: F . n */
  double f0[3];                      /* force offset removed by zeroing */
} plate;

/* marker p (m) over the plate: inside the outline grown by margin, lower than h above it */
static int over_plate(const plate* pl, const double p[3], double margin, double h) {
  double r[3];
  for (int j = 0; j < 3; j++) r[j] = p[j] - pl->ctr[j];
  return fabs(dot3(r, pl->ax)) <= pl->hx + margin && fabs(dot3(r, pl->ay)) <= pl->hy + margin &&
         dot3(r, pl->n) < h;
}

static gdStatus plate_geometry(const gdC3d* c, int i, plate* pl, const char* fn, char* err, size_t err_sz) {
  gdC3dPlate g;
  GD_TRY(gd_c3d_plate(c, i, &g));
  double lf = gd_c3d_info(c)->point_to_m;
  pl->type = g.type;
  double az[3];
  for (int j = 0; j < 3; j++) {
    pl->ax[j] = (g.corners[0][j] - g.corners[1][j]) * lf;
    pl->ay[j] = (g.corners[0][j] - g.corners[3][j]) * lf;
    pl->ctr[j] = 0;
    for (int k = 0; k < 4; k++) pl->ctr[j] += g.corners[k][j] * lf / 4.0;
  }
  cross3(az, pl->ax, pl->ay);
  GD_RETURN_IF(!unit3(pl->ax) || !unit3(az), GD_ERR_FORMAT, err, err_sz,
               "%s: force plate %d: FORCE_PLATFORM:CORNERS do not span a plane", fn, i + 1);
  cross3(pl->ay, az, pl->ax);
  for (int j = 0; j < 3; j++) pl->n[j] = -az[j]; /* the plate z axis points down */
  pl->hx = pl->hy = 0;
  for (int k = 0; k < 4; k++) {
    double r[3];
    for (int j = 0; j < 3; j++) r[j] = g.corners[k][j] * lf - pl->ctr[j];
    if (fabs(dot3(r, pl->ax)) > pl->hx) pl->hx = fabs(dot3(r, pl->ax));
    if (fabs(dot3(r, pl->ay)) > pl->hy) pl->hy = fabs(dot3(r, pl->ay));
  }
  return GD_OK;
}

/* COP and free moment of sample s from the (zeroed) wrench; type 1 keeps the
 * plate's own COP (pcop) */
static void cop_sample(plate* pl, long s, const double* pcop) {
  double* F = pl->F + 3 * s;
  double* M = pl->M + 3 * s;
  double* P = pl->cop + 3 * s;
  double fn = dot3(F, pl->n), r[3], rf[3], d[3];
  pl->up[s] = fn;
  if (pl->type == 1) {
    for (int j = 0; j < 3; j++) r[j] = pcop[3 * s + j] - pl->ctr[j];
  } else if (fn != 0) {
    cross3(r, pl->n, M);
    for (int j = 0; j < 3; j++) r[j] /= fn;
  } else {
    r[0] = r[1] = r[2] = NAN;
  }
  /* type 1: M was made from the recorded force; its zeroed moment is the
   * free moment's plus r x (F + f0) */
  double Fr[3] = {F[0], F[1], F[2]};
  if (pl->type == 1)
    for (int j = 0; j < 3; j++) Fr[j] += pl->f0[j];
  cross3(rf, r, Fr);
  for (int j = 0; j < 3; j++) {
    P[j] = pl->ctr[j] + r[j];
    d[j] = M[j] - rf[j];
  }
  pl->T[s] = dot3(pl->n, d);
  if (!isfinite(P[0] + P[1] + P[2]) || !isfinite(pl->T[s])) {
    P[0] = P[1] = P[2] = NAN;
    pl->T[s] = 0;
  }
}

/* any foot marker (either side) over the plate at frame f */
static int foot_over(const footMarks* fm, const plate* pl, long f) {
  for (int s = 0; s < 2; s++)
    for (int w = 0; w < NMARK; w++) {
      double p[3];
      if (mark_at(fm, s, w, f, p) && over_plate(pl, p, 0.05, OVER_HEIGHT)) return 1;
    }
  return 0;
}

/* the plate's vertical force in windows of W samples (step W/2): mean, SD,
 * and whether a foot marker is over the plate (SD set to infinity) */
typedef struct windows {
  long W, step, n;
  double *mean, *sd;
  double quiet; /* SD below which a window is flat */
} windows;

static gdStatus make_windows(windows* w, const plate* pl, long ns, int aper, double arate, double len_s,
                             const footMarks* fm) {
  w->W = lround(len_s * arate);
  if (w->W < 4) w->W = 4;
  w->step = w->W / 2;
  w->n = ns >= w->W ? (ns - w->W) / w->step + 1 : 0;
  w->mean = gdi_malloc(((size_t)w->n + 1) * 2 * sizeof(double));
  if (!w->mean) return GD_ERR_NOMEM;
  w->sd = w->mean + w->n + 1;
  double min_sd = INFINITY;
  for (long k = 0; k < w->n; k++) {
    long a = k * w->step, e = a + w->W;
    double m = 0, q = 0;
    for (long s = a; s < e; s++) m += pl->up[s];
    m /= (double)w->W;
    for (long s = a; s < e; s++) q += (pl->up[s] - m) * (pl->up[s] - m);
    w->mean[k] = m;
    w->sd[k] = sqrt(q / (double)w->W);
    for (long f = a / aper; f <= (e - 1) / aper; f++)
      if (foot_over(fm, pl, f)) {
        w->sd[k] = INFINITY;
        break;
      }
    if (w->sd[k] < min_sd) min_sd = w->sd[k];
  }
  w->quiet = fmax(2.0, 3.0 * min_sd);
  return GD_OK;
}

/* The ground pushes up: the loads are the excursions above the unloaded
 * level. Where the excursions from the flat, foot-free windows' mean level
 * point down (more than 5 thresholds, and 3 times the largest upward one),
 * the plate stores the other sign: its wrench is negated. */
static void orient_plate(plate* pl, long ns, windows* w, double thr, gdC3dPlateGrf* z) {
  double lo = INFINITY, hi = -INFINITY, level = 0;
  long nq = 0;
  for (long k = 0; k < w->n; k++)
    if (w->sd[k] < w->quiet) level += w->mean[k], nq++;
  if (nq) level /= (double)nq;
  else {
    for (long s = 0; s < ns; s++) level += pl->up[s];
    level /= (double)(ns ? ns : 1);
  }
  for (long s = 0; s < ns; s++) {
    if (pl->up[s] < lo) lo = pl->up[s];
    if (pl->up[s] > hi) hi = pl->up[s];
  }
  if (!(level - lo > 3.0 * (hi - level) && level - lo > 5.0 * thr)) return;
  z->negated = 1;
  for (long k = 0; k < 3 * ns; k++) pl->F[k] = -pl->F[k], pl->M[k] = -pl->M[k];
  for (long s = 0; s < ns; s++) pl->up[s] = -pl->up[s];
  for (long k = 0; k < w->n; k++) w->mean[k] = -w->mean[k];
}

/* zeroing (see the header): z gets what was done */
static void zero_plate(plate* pl, long ns, const windows* w, double arate, double t0, const gdC3dGrfOptions* o,
                       gdC3dPlateGrf* z) {
  z->t_start = z->t_end = NAN;
  double level = INFINITY;
  for (long k = 0; k < w->n; k++)
    if (w->sd[k] < w->quiet && w->mean[k] < level) level = w->mean[k];
  if (!isfinite(level)) {
    snprintf(z->note, sizeof z->note,
             w->n ? "no unloaded period: the vertical force is never flat for %.3g s with no foot over the plate; "
                    "used as recorded"
                  : "record shorter than the %.3g s unloaded period sought: used as recorded",
             o->zero_window_s);
    return;
  }
  double tol = fmax(5.0, 0.25 * o->threshold_N), sF[3] = {0, 0, 0}, sM[3] = {0, 0, 0};
  long cnt = 0, last = -1, first = -1;
  for (long k = 0; k < w->n; k++) {
    if (!(w->sd[k] < w->quiet && fabs(w->mean[k] - level) < tol)) continue;
    for (long s = k * w->step > last ? k * w->step : last + 1; s < k * w->step + w->W; s++) {
      for (int j = 0; j < 3; j++) sF[j] += pl->F[3 * s + j], sM[j] += pl->M[3 * s + j];
      cnt++;
      if (first < 0) first = s;
      last = s;
    }
  }
  for (int j = 0; j < 3; j++) {
    z->force_N[j] = pl->f0[j] = sF[j] / (double)cnt;
    z->moment_Nm[j] = sM[j] / (double)cnt;
  }
  for (long s = 0; s < ns; s++) {
    for (int j = 0; j < 3; j++) pl->F[3 * s + j] -= z->force_N[j], pl->M[3 * s + j] -= z->moment_Nm[j];
    pl->up[s] = dot3(pl->F + 3 * s, pl->n);
  }
  z->zeroed = 1;
  z->t_start = t0 + (double)first / arate;
  z->t_end = t0 + (double)last / arate;
  z->zero_s = (double)cnt / arate;
}

/* why plate i cannot be read (status s from gd_c3d_read_plate), in words */
static gdStatus plate_problem(const gdC3d* c, int i, gdStatus s, const char* fn, char* err, size_t err_sz) {
  gdC3dPlate g;
  gd_c3d_plate(c, i, &g);
  GD_RETURN_IF(g.type < 1 || g.type > 4, GD_ERR_UNSUPPORTED, err, err_sz,
               "%s: force plate %d: FORCE_PLATFORM:TYPE %d (expected 1, 2, 3 or 4)", fn, i + 1, g.type);
  const gdC3dParam* ch = gd_c3d_param(c, "FORCE_PLATFORM", "CHANNEL");
  int nch = g.type == 3 ? 8 : 6, per = ch && ch->ndim >= 1 ? ch->dim[0] : 6;
  for (int k = 0; k < nch; k++) {
    if (g.channel[k] >= 0) continue;
    GD_RETURN_IF(k >= per, GD_ERR_FORMAT, err, err_sz,
                 "%s: force plate %d: FORCE_PLATFORM:CHANNEL has %d channels per plate, type %d needs %d", fn,
                 i + 1, per, g.type, nch);
    return gdi_errf(err, err_sz, GD_ERR_FORMAT,
                    "%s: force plate %d: FORCE_PLATFORM:CHANNEL(%d,%d) = %.10g is not an analog channel (1..%d)", fn,
                    i + 1, k + 1, i + 1, ch ? ch->values[(size_t)i * (size_t)per + (size_t)k] : 0.0,
                    gd_c3d_info(c)->analog_count);
  }
  if (g.type == 4) {
    const gdC3dParam* cal = gd_c3d_param(c, "FORCE_PLATFORM", "CAL_MATRIX");
    char dims[64] = "absent";
    if (cal) {
      size_t n = (size_t)snprintf(dims, sizeof dims, "%s[", cal->type == GD_C3D_CHAR ? "char" : "");
      for (int k = 0; k < cal->ndim && n < sizeof dims; k++)
        n += (size_t)snprintf(dims + n, sizeof dims - n, k ? ",%d" : "%d", cal->dim[k]);
      if (n < sizeof dims) snprintf(dims + n, sizeof dims - n, "]");
    }
    return gdi_errf(err, err_sz, GD_ERR_FORMAT,
                    "%s: force plate %d: TYPE 4 needs a numeric FORCE_PLATFORM:CAL_MATRIX [6,6,%d] (found %s)", fn,
                    i + 1, gd_c3d_info(c)->force_plate_count, dims);
  }
  return gdi_errf(err, err_sz, s, "%s: force plate %d cannot be read (%s)", fn, i + 1, gd_status_str(s));
}

/* read plate i (wrench, sign, zeroing, COP) into pl */
static gdStatus load_plate(const gdC3d* c, int i, plate* pl, long ns, const footMarks* fm, const gdC3dGrfOptions* o,
                           gdC3dPlateGrf* z, const char* fn, char* err, size_t err_sz) {
  const gdC3dInfo* in = gd_c3d_info(c);
  GD_TRY(plate_geometry(c, i, pl, fn, err, err_sz));
  pl->F = gdi_malloc((size_t)ns * 10 * sizeof(double));
  if (!pl->F) return GD_ERR_NOMEM;
  pl->M = pl->F + 3 * ns;
  pl->cop = pl->M + 3 * ns;
  pl->T = pl->cop + 3 * ns;
  pl->up = gdi_malloc((size_t)ns * sizeof(double));
  double* pcop = pl->type == 1 ? gdi_malloc((size_t)ns * 3 * sizeof(double)) : NULL;
  if (!pl->up || (pl->type == 1 && !pcop)) {
    gdi_free(pcop);
    return GD_ERR_NOMEM;
  }
  gdStatus s = gd_c3d_read_plate(c, i, 0, ns, 0.0, pl->F, pl->M, pcop);
  if (s != GD_OK && s != GD_ERR_NOMEM) s = plate_problem(c, i, s, fn, err, err_sz);
  /* beyond any plate's range (1 MN, 1 MN*m): a wrong scale or garbage, not a load */
  for (long k = 0; s == GD_OK && k < ns; k++) {
    for (int j = 0; j < 3 && s == GD_OK; j++)
      if (!(fabs(pl->F[3 * k + j]) <= MAX_LOAD) || !(fabs(pl->M[3 * k + j]) <= MAX_LOAD))
        s = gdi_errf(err, err_sz, GD_ERR_FORMAT,
                     "%s: force plate %d: analog sample %ld gives force (%g, %g, %g) N, moment (%g, %g, %g) N*m: "
                     "beyond any force plate's range (ANALOG:SCALE or GEN_SCALE wrong?)",
                     fn, i + 1, k, pl->F[3 * k], pl->F[3 * k + 1], pl->F[3 * k + 2], pl->M[3 * k], pl->M[3 * k + 1],
                     pl->M[3 * k + 2]);
    pl->up[k] = dot3(pl->F + 3 * k, pl->n);
  }
  windows w = {0};
  if (s == GD_OK) s = make_windows(&w, pl, ns, in->analog_per_frame, in->analog_rate, o->zero_window_s, fm);
  if (s == GD_OK) {
    orient_plate(pl, ns, &w, o->threshold_N, z);
    if (o->zero) zero_plate(pl, ns, &w, in->analog_rate, in->start_time, o, z);
    else snprintf(z->note, sizeof z->note, "not zeroed (option)");
    for (long k = 0; k < ns; k++) cop_sample(pl, k, pcop);
  }
  gdi_free(w.mean);
  gdi_free(pcop);
  return s;
}

/* ------------------------------------------------------------------------ */
/* contacts */

static int cmp_double(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

/* median of the finite values of v[0..n) (sorted in place), NaN when none */
static double median(double* v, long n) {
  long m = 0;
  for (long k = 0; k < n; k++)
    if (isfinite(v[k])) v[m++] = v[k];
  if (!m) return NAN;
  qsort(v, (size_t)m, sizeof *v, cmp_double);
  return m % 2 ? v[m / 2] : 0.5 * (v[m / 2 - 1] + v[m / 2]);
}

/* frames during which a foot marker of side stands on the plate (see header) */
static long frames_on_plate(const footMarks* fm, const plate* pl, int side, long f0, long f1) {
  long n = 0;
  for (long f = f0; f <= f1; f++) {
    int on = 0;
    for (int w = REAR; w <= FRONT && !on; w++) {
      double p[3], a[3], b[3];
      if (!mark_at(fm, side, w, f, p) || !over_plate(pl, p, 0.0, ON_PLATE_HEIGHT)) continue;
      long fa = f > 0 ? f - 1 : f, fb = f + 1 < fm->nframes ? f + 1 : f;
      if (fa == fb || !mark_at(fm, side, w, fa, a) || !mark_at(fm, side, w, fb, b)) continue;
      double v[3];
      for (int j = 0; j < 3; j++) v[j] = (b[j] - a[j]) * fm->rate / (double)(fb - fa);
      double vn = dot3(v, pl->n);
      for (int j = 0; j < 3; j++) v[j] -= vn * pl->n[j];
      on = sqrt(dot3(v, v)) < ON_PLATE_SPEED;
    }
    n += on;
  }
  return n;
}

/* how far p lies outside every plate's outline (0 inside one), m */
static double outside(const plate* all, int np, const double p[3]) {
  double best = INFINITY;
  for (int i = 0; i < np; i++) {
    double r[3];
    for (int j = 0; j < 3; j++) r[j] = p[j] - all[i].ctr[j];
    double o = fmax(fmax(fabs(dot3(r, all[i].ax)) - all[i].hx, fabs(dot3(r, all[i].ay)) - all[i].hy), 0.0);
    if (o < best) best = o;
  }
  return best;
}

/* median over frames f0..f1 of how far the side's heel (or ankle) and toe
 * markers lie outside the plates (a foot may stand on two), m (work: f1 - f0
 * + 1 doubles) */
static double off_plate(const footMarks* fm, const plate* all, int np, int side, long f0, long f1, double* work) {
  for (long f = f0; f <= f1; f++) {
    double worst = NAN;
    for (int w = REAR; w < NMARK; w++) {
      double p[3];
      if (w == ANKLE && fm->idx[side][REAR] >= 0) continue; /* the ankle stands in for a missing heel */
      if (!mark_at(fm, side, w, f, p)) continue;
      double o = outside(all, np, p);
      if (!(o <= worst)) worst = o;
    }
    work[f - f0] = worst;
  }
  double m = median(work, f1 - f0 + 1);
  return isfinite(m) ? m : 0.0;
}

static const char* side_name(int s) { return s == 0 ? "right" : "left"; }

/* classify one contact: its foot and whether it is clean */
static gdStatus classify(gdC3dContact* ct, const plate* all, int np, const footMarks* fm, int aper, double light_N,
                         const char* light_why, double* work) {
  const plate* pl = &all[ct->plate];
  long f0 = ct->first / aper, f1 = (ct->end - 1) / aper, nf = f1 - f0 + 1;
  double dur = (double)(ct->end - ct->first) / (fm->rate * aper);
  double* d[2] = {work, work + nf};
  long nearer_other[2] = {0, 0}, both = 0;
  for (long f = f0; f <= f1; f++) {
    long s = f * aper + aper / 2;
    if (s < ct->first) s = ct->first;
    if (s >= ct->end) s = ct->end - 1;
    const double* P = pl->cop + 3 * s;
    for (int k = 0; k < 2; k++) d[k][f - f0] = isfinite(P[0]) ? foot_dist(fm, k, f, P, pl->n) : NAN;
    if (isfinite(d[0][f - f0]) && isfinite(d[1][f - f0])) {
      both++;
      if (d[1][f - f0] + 0.03 < d[0][f - f0]) nearer_other[0]++; /* left clearly nearer */
      if (d[0][f - f0] + 0.03 < d[1][f - f0]) nearer_other[1]++;
    }
  }
  for (int k = 0; k < 2; k++) ct->dist_m[k] = median(d[k], nf);
  ct->side = -1;
  ct->status = GD_CONTACT_CLEAN;
  ct->reason[0] = 0;
  int have[2] = {isfinite(ct->dist_m[0]), isfinite(ct->dist_m[1])};
  if (have[0] || have[1]) ct->side = !have[1] ? 0 : !have[0] ? 1 : ct->dist_m[1] < ct->dist_m[0];
  if (dur < MIN_CONTACT_S) {
    ct->status = GD_CONTACT_SHORT;
    snprintf(ct->reason, sizeof ct->reason, "%.0f ms above the threshold (a knock, not a step)", 1000 * dur);
    return GD_OK;
  }
  if (!have[0] && !have[1]) {
    ct->status = GD_CONTACT_NO_MARKERS;
    snprintf(ct->reason, sizeof ct->reason, "no heel, toe or ankle marker of either foot during the contact");
    return GD_OK;
  }
  int s = ct->side, o = 1 - s;
  if (!(ct->dist_m[s] <= FOOT_NEAR_M)) {
    ct->status = GD_CONTACT_NO_FOOT;
    snprintf(ct->reason, sizeof ct->reason, "no foot within %.2f m of the centre of pressure (nearest: %s, %.3f m)",
             FOOT_NEAR_M, side_name(s), ct->dist_m[s]);
    return GD_OK;
  }
  if (!have[o]) {
    ct->status = GD_CONTACT_NO_MARKERS;
    snprintf(ct->reason, sizeof ct->reason,
             "the %s foot's markers are missing: a second foot on the plate cannot be ruled out", side_name(o));
    return GD_OK;
  }
  double off = off_plate(fm, all, np, s, f0, f1, d[0]);
  if (off > OFF_PLATE_M) {
    ct->status = GD_CONTACT_OFF_PLATE;
    snprintf(ct->reason, sizeof ct->reason,
             "the %s foot is partly off the plate (heel or toe marker %.3f m outside its outline)", side_name(s), off);
    return GD_OK;
  }
  if (ct->peak_N < light_N) {
    ct->status = GD_CONTACT_OFF_PLATE;
    snprintf(ct->reason, sizeof ct->reason,
             "peak %.0f N, under %.0f N (%s): the %s foot is mostly off the plate or the plate misreads",
             ct->peak_N, light_N, light_why, side_name(s));
    return GD_OK;
  }
  long on = frames_on_plate(fm, pl, o, f0, f1);
  if (on >= 2 && (double)on / fm->rate >= ON_PLATE_MIN_S) {
    ct->status = GD_CONTACT_BOTH_FEET;
    snprintf(ct->reason, sizeof ct->reason, "the %s foot also stands on the plate (%.0f ms of the %.0f ms contact)",
             side_name(o), 1000.0 * (double)on / fm->rate, 1000 * dur);
    return GD_OK;
  }
  if (both > 0 && nearer_other[s] * 4 > both) {
    ct->status = GD_CONTACT_BOTH_FEET;
    snprintf(ct->reason, sizeof ct->reason,
             "the centre of pressure is nearer the %s foot for %.0f%% of the contact: both feet load the plate",
             side_name(o), 100.0 * (double)nearer_other[s] / (double)both);
  }
  return GD_OK;
}

/* runs of pl->up above the threshold, gaps under GAP_S closed; appended to
 * *cts (capacity *cap) */
static gdStatus find_contacts(const plate* pl, int ip, long ns, double arate, double t0, double thr,
                              gdC3dContact** cts, size_t* n, size_t* cap) {
  long gap = lround(GAP_S * arate), k = 0;
  while (k < ns) {
    while (k < ns && !(pl->up[k] > thr)) k++;
    if (k >= ns) break;
    long a = k, e = k;
    for (;;) {
      while (e < ns && pl->up[e] > thr) e++;
      long g = e;
      while (g < ns && !(pl->up[g] > thr) && g - e <= gap) g++;
      if (g < ns && g - e <= gap && pl->up[g] > thr) {
        e = g;
        continue;
      }
      break;
    }
    if (*n == *cap) {
      size_t nc = *cap ? 2 * *cap : 16;
      gdC3dContact* r = gdi_realloc(*cts, nc * sizeof *r);
      if (!r) return GD_ERR_NOMEM;
      *cts = r;
      *cap = nc;
    }
    gdC3dContact* ct = &(*cts)[(*n)++];
    memset(ct, 0, sizeof *ct);
    ct->plate = ip;
    ct->first = a;
    ct->end = e;
    ct->t_start = t0 + (double)a / arate;
    ct->t_end = t0 + (double)(e - 1) / arate;
    for (long s = a; s < e; s++)
      if (pl->up[s] > ct->peak_N) ct->peak_N = pl->up[s];
    k = e;
  }
  return GD_OK;
}

/* a clean contact whose foot also loads a plate whose contact is rejected
 * (at the same time, near that foot) carries only part of the foot's load */
static void reject_partial(gdC3dContact* cts, size_t n) {
  for (size_t i = 0; i < n; i++) {
    gdC3dContact* c = &cts[i];
    if (c->status != GD_CONTACT_CLEAN) continue;
    for (size_t j = 0; j < n; j++) {
      const gdC3dContact* r = &cts[j];
      if (r->status == GD_CONTACT_CLEAN || r->status == GD_CONTACT_SHORT || r->plate == c->plate) continue;
      if (r->first >= c->end || c->first >= r->end || !(r->dist_m[c->side] <= FOOT_NEAR_M)) continue;
      c->status = r->status;
      snprintf(c->reason, sizeof c->reason, "the %s foot also loads plate %d, whose contact is not used (%s)",
               side_name(c->side), r->plate + 1, gd_c3d_contact_status_str(r->status));
      break;
    }
  }
}

/* ------------------------------------------------------------------------ */
/* one foot: its clean contacts on every plate, added */

static gdStatus build_foot(gdGrf* g, int side, const plate* pl, int np, const gdC3dContact* cts, size_t nc, long ns,
                           const double u[3], int up_axis, double arate, double t0) {
  g->force = gdi_calloc((size_t)ns * 3, sizeof(double));
  g->cop = gdi_malloc((size_t)ns * 3 * sizeof(double));
  g->free_moment = gdi_calloc((size_t)ns, sizeof(double));
  if (!g->force || !g->cop || !g->free_moment) return GD_ERR_NOMEM;
  g->n = (size_t)ns;
  g->rate_hz = arate;
  g->t0 = t0;
  g->side = side;
  g->up_axis = up_axis;
  for (long s = 0; s < 3 * ns; s++) g->cop[s] = NAN;
  /* per sample: which plates load this foot */
  unsigned char* use = gdi_calloc((size_t)ns * (size_t)np, 1);
  if (!use) return GD_ERR_NOMEM;
  int used[64] = {0};
  for (size_t k = 0; k < nc; k++) {
    if (cts[k].status != GD_CONTACT_CLEAN || cts[k].side != side) continue;
    for (long s = cts[k].first; s < cts[k].end; s++) use[(size_t)s * (size_t)np + (size_t)cts[k].plate] = 1;
    if (cts[k].plate < 64) used[cts[k].plate] = 1;
  }
  size_t len = (size_t)snprintf(g->source, sizeof g->source, "C3D plate");
  int nused = 0;
  for (int i = 0; i < np && i < 64; i++)
    if (used[i] && len < sizeof g->source)
      len += (size_t)snprintf(g->source + len, sizeof g->source - len, "%s%d", nused++ ? "+" : " ", i + 1);
  if (!nused) snprintf(g->source, sizeof g->source, "C3D plates (no clean contact)");
  for (long s = 0; s < ns; s++) {
    double F[3] = {0, 0, 0}, M[3] = {0, 0, 0}, Q0[3] = {0, 0, 0}, h = 0;
    int any = 0;
    for (int i = 0; i < np; i++) {
      if (!use[(size_t)s * (size_t)np + (size_t)i]) continue;
      const double* Fi = pl[i].F + 3 * s;
      const double* Pi = pl[i].cop + 3 * s;
      if (!isfinite(Pi[0])) continue;
      if (!any) memcpy(Q0, Pi, sizeof Q0);
      any = 1;
      double r[3], rf[3];
      for (int j = 0; j < 3; j++) r[j] = Pi[j] - Q0[j];
      cross3(rf, r, Fi);
      for (int j = 0; j < 3; j++) {
        F[j] += Fi[j];
        M[j] += rf[j] + pl[i].T[s] * pl[i].n[j];
      }
      h += dot3(Fi, u) * dot3(r, u);
    }
    double fu = dot3(F, u);
    if (!any || !(fu > 0)) continue;
    /* down to the force-weighted height, then the point where M is vertical */
    double d[3], df[3], MQ[3], r[3], rf[3];
    for (int j = 0; j < 3; j++) d[j] = u[j] * h / fu;
    cross3(df, d, F);
    for (int j = 0; j < 3; j++) MQ[j] = M[j] - df[j];
    cross3(r, u, MQ);
    for (int j = 0; j < 3; j++) r[j] /= fu;
    cross3(rf, r, F);
    double t = 0;
    for (int j = 0; j < 3; j++) t += u[j] * (MQ[j] - rf[j]);
    if (!isfinite(t + Q0[0] + d[0] + r[0] + Q0[1] + d[1] + r[1] + Q0[2] + d[2] + r[2])) continue;
    for (int j = 0; j < 3; j++) {
      g->force[3 * s + j] = F[j];
      g->cop[3 * s + j] = Q0[j] + d[j] + r[j];
    }
    g->free_moment[s] = t;
  }
  gdi_free(use);
  return GD_OK;
}

/* ------------------------------------------------------------------------ */

const char* gd_c3d_contact_status_str(gdC3dContactStatus s) {
  switch (s) {
    case GD_CONTACT_CLEAN: return "clean";
    case GD_CONTACT_BOTH_FEET: return "both feet";
    case GD_CONTACT_NO_FOOT: return "no foot";
    case GD_CONTACT_NO_MARKERS: return "no markers";
    case GD_CONTACT_SHORT: return "short";
    case GD_CONTACT_OFF_PLATE: return "off plate";
  }
  return "?";
}

double gd_c3d_body_mass(const gdC3d* c) {
  static const char* const where[][2] = {{"PROCESSING", "Bodymass"}, {"SUBJECT", "WEIGHT"}, {"SUBJECTS", "WEIGHT"}};
  for (size_t k = 0; k < sizeof where / sizeof where[0]; k++) {
    const gdC3dParam* p = gd_c3d_param(c, where[k][0], where[k][1]);
    if (p && p->type != GD_C3D_CHAR && p->count >= 1 && p->values[0] >= 1 && p->values[0] <= 500)
      return p->values[0];
  }
  return NAN;
}

void gd_c3d_grf_free(gdC3dGrf* g) {
  if (!g) return;
  gd_grf_free(&g->foot[0]);
  gd_grf_free(&g->foot[1]);
  gdi_free(g->plate);
  gdi_free(g->contacts);
  memset(g, 0, sizeof *g);
}

static void free_plates(plate* pl, int np) {
  for (int i = 0; pl && i < np; i++) {
    gdi_free(pl[i].F);
    gdi_free(pl[i].up);
  }
  gdi_free(pl);
}

/* the foot markers and all point data (xyz owned by the caller) */
static gdStatus load_marks(const gdC3d* c, footMarks* fm, double** xyz) {
  const gdC3dInfo* in = gd_c3d_info(c);
  static const char* const sides[2] = {"R", "L"};
  memset(fm, 0, sizeof *fm);
  fm->nframes = in->frame_count;
  fm->npoints = in->point_count;
  fm->to_m = in->point_to_m;
  fm->rate = in->point_rate;
  for (int s = 0; s < 2; s++) {
    fm->idx[s][REAR] = find_one(c, HEEL, sides[s]);
    fm->idx[s][FRONT] = find_one(c, TOE, sides[s]);
    fm->idx[s][ANKLE] = find_one(c, ANK, sides[s]);
  }
  *xyz = NULL;
  size_t n = (size_t)in->frame_count * (size_t)in->point_count * 3;
  if (n) {
    *xyz = gdi_malloc(n * sizeof(double));
    if (!*xyz) return GD_ERR_NOMEM;
    GD_TRY(gd_c3d_read_points(c, 0, in->frame_count, *xyz, NULL, NULL));
  } else {
    for (int s = 0; s < 2; s++)
      for (int w = 0; w < NMARK; w++) fm->idx[s][w] = -1;
  }
  fm->xyz = *xyz;
  return GD_OK;
}

/* lab up: the axis nearest the plates' mean upward normal (+1 / -1 in *sign) */
static int up_axis_of(const plate* pl, int np, double u[3]) {
  double m[3] = {0, 0, 0};
  for (int i = 0; i < np; i++)
    for (int j = 0; j < 3; j++) m[j] += pl[i].n[j];
  int a = 2;
  for (int j = 0; j < 3; j++)
    if (fabs(m[j]) > fabs(m[a])) a = j;
  u[0] = u[1] = u[2] = 0;
  u[a] = m[a] < 0 ? -1 : 1;
  return a;
}

static gdStatus grf_run(const gdC3d* c, const gdC3dGrfOptions* o, gdC3dGrf* out, plate* pl, footMarks* fm,
                        char* err, size_t err_sz) {
  const gdC3dInfo* in = gd_c3d_info(c);
  const char* fn = gd_c3d_name(c);
  long ns = in->frame_count * (long)in->analog_per_frame;
  int np = in->force_plate_count;
  for (int i = 0; i < np; i++)
    GD_TRY(load_plate(c, i, &pl[i], ns, fm, o, &out->plate[i], fn, err, err_sz));
  double u[3];
  out->up_axis = up_axis_of(pl, np, u);
  size_t cap = 0;
  for (int i = 0; i < np; i++)
    GD_TRY(find_contacts(&pl[i], i, ns, in->analog_rate, in->start_time, o->threshold_N, &out->contacts,
                         &out->ncontacts, &cap));
  double* work = gdi_malloc(((size_t)in->frame_count + 2) * 2 * sizeof(double));
  if (!work) return GD_ERR_NOMEM;
  /* a step carries half the body weight at least; without a mass, a third
   * of the file's largest contact */
  double light = 0, peak = 0;
  char why[48];
  for (size_t k = 0; k < out->ncontacts; k++) peak = fmax(peak, out->contacts[k].peak_N);
  if (isfinite(out->body_mass_kg)) {
    light = 0.5 * 9.81 * out->body_mass_kg;
    snprintf(why, sizeof why, "half the body weight");
  } else {
    light = peak / 3;
    snprintf(why, sizeof why, "a third of the largest contact's peak");
  }
  for (size_t k = 0; k < out->ncontacts; k++)
    classify(&out->contacts[k], pl, np, fm, in->analog_per_frame, light, why, work);
  gdi_free(work);
  reject_partial(out->contacts, out->ncontacts);
  for (int s = 0; s < 2; s++)
    GD_TRY(build_foot(&out->foot[s], s, pl, np, out->contacts, out->ncontacts, ns, u, out->up_axis,
                      in->analog_rate, in->start_time));
  return GD_OK;
}

gdStatus gd_c3d_grf(const gdC3d* c, const gdC3dGrfOptions* opts, gdC3dGrf* out, char* err, size_t err_sz) {
  if (!out) return gdi_errf(err, err_sz, GD_ERR_ARG, "gd_c3d_grf: out is NULL");
  memset(out, 0, sizeof *out);
  out->foot[0].side = out->foot[1].side = -1;
  if (!c) return gdi_errf(err, err_sz, GD_ERR_ARG, "gd_c3d_grf: no C3D handle");
  gdC3dGrfOptions o = opts ? *opts : gd_c3d_grf_default_options;
  GD_RETURN_IF(!(o.threshold_N > 0 && isfinite(o.threshold_N)), GD_ERR_ARG, err, err_sz,
               "gd_c3d_grf: threshold_N %g must be a finite number > 0", o.threshold_N);
  GD_RETURN_IF(!(o.zero_window_s > 0 && o.zero_window_s < 1e6), GD_ERR_ARG, err, err_sz,
               "gd_c3d_grf: zero_window_s %g must be a positive number of seconds", o.zero_window_s);
  const gdC3dInfo* in = gd_c3d_info(c);
  long ns = in->frame_count * (long)in->analog_per_frame;
  const char* fn = gd_c3d_name(c);
  if (in->force_plate_count <= 0) {
    static const char* const need[] = {"TYPE", "CHANNEL", "CORNERS"};
    const gdC3dParam* used = gd_c3d_param(c, "FORCE_PLATFORM", "USED");
    for (int k = 0; used && used->type != GD_C3D_CHAR && used->count && used->values[0] >= 1 && k < 3; k++) {
      const gdC3dParam* p = gd_c3d_param(c, "FORCE_PLATFORM", need[k]);
      GD_RETURN_IF(!p || p->type == GD_C3D_CHAR, GD_ERR_NODATA, err, err_sz,
                   "%s: FORCE_PLATFORM:USED is %g but FORCE_PLATFORM:%s is %s", fn, used->values[0], need[k],
                   p ? "text" : "missing");
    }
    return gdi_errf(err, err_sz, GD_ERR_NODATA,
                    "%s: no force plate (FORCE_PLATFORM:USED 0 or absent, or TYPE, CHANNEL and CORNERS "
                    "describe none completely)",
                    fn);
  }
  GD_RETURN_IF(ns <= 0 || in->analog_count <= 0, GD_ERR_NODATA, err, err_sz,
               "%s: %d force plates but no analog samples", fn, in->force_plate_count);
  GD_RETURN_IF((double)in->force_plate_count * (double)ns * 12 * sizeof(double) > MAX_BYTES, GD_ERR_NOMEM, err,
               err_sz, "%s: %d force plates x %ld analog samples: more than %.0f GB of working memory", fn,
               in->force_plate_count, ns, MAX_BYTES / 1e9);
  out->nplates = in->force_plate_count;
  out->body_mass_kg = gd_c3d_body_mass(c);
  out->plate = gdi_calloc((size_t)out->nplates, sizeof *out->plate);
  plate* pl = gdi_calloc((size_t)out->nplates, sizeof *pl);
  double* xyz = NULL;
  footMarks fm;
  gdStatus s = out->plate && pl ? load_marks(c, &fm, &xyz) : GD_ERR_NOMEM;
  if (s == GD_OK) s = grf_run(c, &o, out, pl, &fm, err, err_sz);
  free_plates(pl, out->nplates);
  gdi_free(xyz);
  if (s != GD_OK) {
    if (s == GD_ERR_NOMEM) gdi_errf(err, err_sz, s, "%s: out of memory for the force plates", fn);
    gd_c3d_grf_free(out);
    out->foot[0].side = out->foot[1].side = -1;
  }
  return s;
}
