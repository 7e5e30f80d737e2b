/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the main job's whole-cycle kinetics (analyze_kinetics.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analyze_kinetics.h"
#include "gaitdyn/io/grf_read.h"
#include "gaitdyn/io/grf_table.h"
#include "gaitdyn/trial/capacity.h"
#include "core/internal.h"


const char* const gdi_kq_stem[GDI_NKQ] = {"ankle_plantarflexion", "hip_flexion_moment", "knee_flexion_moment",
                                          "ankle_plantarflexion_moment", "hip_power", "knee_power_3seg",
                                          "ankle_power"};
const char* const gdi_kq_unit[GDI_NKQ] = {"deg", "Nm_per_kg", "Nm_per_kg", "Nm_per_kg", "W_per_kg", "W_per_kg",
                                          "W_per_kg"};

/* a contact shorter than this is a knock, not a step; gaps shorter than
 * GAP_S inside a contact are closed (s) */
#define MIN_CONTACT_S 0.05
#define GAP_S 0.02
/* a given or detected event within this of a force event is the same event (s) */
#define SAME_EVENT_S 0.15
#define MAX_STRIDE_S 2.5
#define CONTACT_N 20.0

/* ------------------------------------------------------------- inputs */

void gdi_kin_input_free(gdiKinInput* in) {
  if (!in) return;
  gd_table_free(in->markers);
  gd_grf_free(&in->grf[0]);
  gd_grf_free(&in->grf[1]);
  gd_c3d_grf_free(&in->c3d);
  memset(in, 0, sizeof *in);
}

/* move a foot's series into dst (dst owns it afterwards) */
static void grf_take(gdGrf* dst, gdGrf* src) {
  *dst = *src;
  memset(src, 0, sizeof *src);
  src->side = -1;
}

static gdStatus read_c3d(gdiKinInput* in, const char* path, int want_plates, char* err, size_t err_sz) {
  gdC3d* c = NULL;
  GD_TRY(gd_c3d_open(&c, path, err, err_sz));
  in->file_mass_kg = gd_c3d_body_mass(c);
  gdStatus st = gd_c3d_points_table(c, 1, &in->markers, err, err_sz);
  if (st == GD_OK && want_plates && gd_c3d_info(c)->force_plate_count > 0) {
    char e[512] = "";
    gdStatus s = gd_c3d_grf(c, NULL, &in->c3d, e, sizeof e);
    if (s == GD_ERR_NOMEM) st = s;
    else if (s != GD_OK) {
      /* markers stay usable: the trial is analysed without forces */
      snprintf(in->note, sizeof in->note, "force plates not used: %s", e);
    } else {
      for (int f = 0; f < 2; f++) grf_take(&in->grf[f], &in->c3d.foot[f]);
      in->have_grf = 1;
      snprintf(in->source, sizeof in->source, "%d force platform%s of the C3D file", in->c3d.nplates,
               in->c3d.nplates == 1 ? "" : "s");
    }
  }
  gd_c3d_close(c);
  return st;
}

/* the GaitAnalysisToolKit layout: FP<k> columns beside the markers */
static gdStatus read_gtk(gdiKinInput* in, const char* path, int want_plates, char* err, size_t err_sz) {
  gdCsvOptions o = gd_csv_default_options;
  o.empty = GD_CSV_EMPTY_NAN; /* marker gaps */
  o.allow_nonfinite = 1;
  GD_TRY(gd_csv_read(path, &o, &in->markers, err, err_sz));
  int plates[4];
  int np = want_plates ? gd_grf_gtk_plates(in->markers, plates, 4) : 0;
  if (np == 1) {
    GD_TRY(gd_grf_from_gtk(&in->grf[0], in->markers, plates[0], CONTACT_N, err, err_sz));
    in->have_grf = 1;
    snprintf(in->source, sizeof in->source, "force plate columns FP%d of %s", plates[0], path);
  } else if (np > 1) {
    snprintf(in->note, sizeof in->note,
             "%d force plates in the FP columns and no way to tell which foot is on which: use --grf", np);
  }
  return GD_OK;
}

gdStatus gdi_kin_input_read(gdiKinInput* in, const char* path, gdFormat fmt, const char* grf_path,
                            char* err, size_t err_sz) {
  memset(in, 0, sizeof *in);
  in->grf[0].side = in->grf[1].side = -1;
  in->file_mass_kg = NAN;
  int own_plates = grf_path == NULL;
  gdStatus st = GD_OK;
  if (fmt == GD_FORMAT_C3D) st = read_c3d(in, path, own_plates, err, err_sz);
  else if (fmt == GD_FORMAT_CSV) st = read_gtk(in, path, own_plates, err, err_sz);
  else if (fmt == GD_FORMAT_TRC) st = gd_trc_read(path, &in->markers, err, err_sz);
  if (st == GD_OK && grf_path) {
    gdGrf feet[2];
    memset(feet, 0, sizeof feet);
    st = gd_grf_read(grf_path, NULL, feet, err, err_sz);
    if (st == GD_OK) {
      for (int f = 0; f < 2; f++) grf_take(&in->grf[f], &feet[f]);
      in->have_grf = 1;
      snprintf(in->source, sizeof in->source, "%s", grf_path);
    }
  }
  if (st == GD_OK && in->have_grf && !in->markers)
    snprintf(in->note, sizeof in->note,
             "no marker trajectories in %s: the strides come from the forces, but moments over the whole cycle "
             "need the foot's position (give the markers, .trc or .c3d, with --grf)", path);
  if (st != GD_OK) gdi_kin_input_free(in);
  return st;
}

/* ------------------------------------------------------------- events */

/* contact runs [on[k], off[k]] of one foot's force: crossings of the
 * threshold, gaps under GAP_S closed, runs under MIN_CONTACT_S dropped.
 * The arrays get at most cap entries; *nrun their count. */
static gdStatus force_runs(const gdGrf* g, double* on, double* off, size_t cap, size_t* nrun) {
  *nrun = 0;
  if (!g || g->n < 2 || !(g->rate_hz > 0)) return GD_OK;
  size_t n = g->n;
  double* t = gdi_malloc(n * sizeof *t);
  double* fy = gdi_malloc(n * sizeof *fy);
  double* up = gdi_malloc(cap * sizeof *up);
  double* dn = gdi_malloc(cap * sizeof *dn);
  gdStatus st = !t || !fy || !up || !dn ? GD_ERR_NOMEM : GD_OK;
  size_t nup = 0, ndn = 0;
  if (st == GD_OK) {
    for (size_t i = 0; i < n; i++) {
      t[i] = g->t0 + (double)i / g->rate_hz;
      fy[i] = g->force[3 * i + (size_t)g->up_axis];
    }
    st = gd_capacity_contact_events(t, fy, n, CONTACT_N, up, cap, &nup, dn, cap, &ndn);
  }
  /* pair each rise with the next fall; a contact still open at the end of
   * the record keeps its rise (a heel strike, off NaN); one open at the start
   * keeps its fall (a toe-off, on NaN) */
  size_t j = 0;
  if (st == GD_OK && ndn && (!nup || dn[0] < up[0])) {
    on[*nrun] = NAN;
    off[(*nrun)++] = dn[j++];
  }
  for (size_t i = 0; st == GD_OK && i < nup && *nrun < cap; i++) {
    while (j < ndn && dn[j] <= up[i]) j++;
    double fall = j < ndn ? dn[j] : NAN;
    if (*nrun && isfinite(off[*nrun - 1]) && up[i] - off[*nrun - 1] < GAP_S) {
      off[*nrun - 1] = fall;
      continue;
    }
    on[*nrun] = up[i];
    off[(*nrun)++] = fall;
  }
  size_t k = 0;
  for (size_t i = 0; i < *nrun; i++)
    if (!(off[i] - on[i] < MIN_CONTACT_S)) on[k] = on[i], off[k] = off[i], k++; /* open runs stay */
  *nrun = k;
  gdi_free(t);
  gdi_free(fy);
  gdi_free(up);
  gdi_free(dn);
  return st;
}

static int cmp_double(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

/* events = the finite force events f[nf] plus those of e[ne] not within
 * SAME_EVENT_S of one, sorted; returns the count */
static size_t merge_events(double* res, const double* f, size_t nf, const double* e, size_t ne) {
  size_t n = 0;
  for (size_t i = 0; i < nf; i++)
    if (isfinite(f[i])) res[n++] = f[i];
  for (size_t i = 0; i < ne; i++) {
    int same = 0;
    for (size_t k = 0; k < nf && !same; k++) same = isfinite(f[k]) && fabs(e[i] - f[k]) < SAME_EVENT_S;
    if (!same) res[n++] = e[i];
  }
  qsort(res, n, sizeof *res, cmp_double);
  return n;
}

/* the force run that starts at t (within 1 ms), or -1 */
static long run_at(const double* on, size_t nrun, double t) {
  for (size_t k = 0; k < nrun; k++)
    if (fabs(on[k] - t) < 1e-3) return (long)k;
  return -1;
}

/* why a stance [hs, to] has no clean force: a rejected C3D contact of this
 * foot or of nobody in it, or no plate under it */
static void why_not_clean(char* why, size_t size, const gdiKinInput* in, int gside, double hs, double to) {
  double end = isfinite(to) ? to : hs + 0.3;
  for (size_t k = 0; k < in->c3d.ncontacts; k++) {
    const gdC3dContact* c = &in->c3d.contacts[k];
    if (c->status == GD_CONTACT_CLEAN || c->t_end < hs || c->t_start > end) continue;
    if (c->side >= 0 && c->side != gside && c->status != GD_CONTACT_BOTH_FEET) continue;
    snprintf(why, size, "plate %d: %s", c->plate + 1, c->reason[0] ? c->reason : gd_c3d_contact_status_str(c->status));
    return;
  }
  snprintf(why, size, "stance off the force plates");
}

/* stride list from the heel strikes and toe-offs used, each marked clean
 * when its stance is one whole force run and the kinetics cover it */
static gdStatus strides(gdiKinLeg* L, const gdiKinInput* in, int gside, const double* on, const double* off,
                        size_t nrun) {
  L->stride = gdi_calloc(L->nhs ? L->nhs : 1, sizeof *L->stride);
  if (!L->stride) return GD_ERR_NOMEM;
  const gdKinetics* k = &L->k;
  double t_first = L->present ? k->time[k->first] : NAN, t_last = L->present ? k->time[k->last] : NAN;
  for (size_t i = 0; i + 1 < L->nhs; i++) {
    double hs = L->hs[i], next = L->hs[i + 1], to = NAN;
    if (next - hs > MAX_STRIDE_S) continue;
    for (size_t j = 0; j < L->nto && !isfinite(to); j++)
      if (L->to[j] > hs && L->to[j] < next) to = L->to[j];
    gdiKinStride* s = &L->stride[L->nstride++];
    *s = (gdiKinStride){hs, to, next, 0, ""};
    long r = run_at(on, nrun, hs);
    if (r < 0 || !isfinite(to) || !(fabs(off[r] - to) <= 1e-3)) why_not_clean(s->why, sizeof s->why, in, gside, hs, to);
    else if (!L->present) snprintf(s->why, sizeof s->why, "no markers for the moments");
    else if (!(hs >= t_first && next <= t_last)) snprintf(s->why, sizeof s->why, "markers missing during the stride");
    else s->clean = 1;
    L->nclean += (size_t)s->clean;
  }
  /* the longest run of consecutive clean strides */
  for (size_t i = 0; i < L->nstride;) {
    size_t j = i;
    while (j < L->nstride && L->stride[j].clean &&
           (j == i || fabs(L->stride[j].hs - L->stride[j - 1].next_hs) < 1e-9))
      j++;
    if (j - i > L->run_count) L->run_first = i, L->run_count = j - i;
    i = j > i ? j : i + 1;
  }
  return GD_OK;
}

/* ------------------------------------------------------- cycle curves */

static gdStatus kin_cycle(gdiKinLeg* L) {
  const gdKinetics* k = &L->k;
  double* per_deg = gdi_malloc(k->n * sizeof *per_deg);
  if (!per_deg) return GD_ERR_NOMEM;
  for (size_t i = 0; i < k->n; i++) per_deg[i] = k->angle_rad[GD_ANKLE_PLANTARFLEXION][i] * (180.0 / GD_PI);
  const double* src[GDI_NKQ] = {
      per_deg, k->moment_Nm_per_kg[GD_HIP_FLEXION], k->moment_Nm_per_kg[GD_KNEE_FLEXION],
      k->moment_Nm_per_kg[GD_ANKLE_PLANTARFLEXION], k->power_W_per_kg[GD_HIP_FLEXION],
      k->power_W_per_kg[GD_KNEE_FLEXION], k->power_W_per_kg[GD_ANKLE_PLANTARFLEXION]};
  double sum[GDI_NKQ][GDI_NCYCLE] = {{0}}, sum2[GDI_NKQ][GDI_NCYCLE] = {{0}}, buf[GDI_NCYCLE];
  gdStatus st = GD_OK;
  size_t ns = 0;
  for (size_t j = 0; j < L->nstride && st == GD_OK; j++) {
    const gdiKinStride* s = &L->stride[j];
    if (!s->clean) continue;
    for (int q = 0; q < GDI_NKQ && st == GD_OK; q++) {
      st = gd_capacity_normalize(buf, GDI_NCYCLE, k->time + k->first, src[q] + k->first, k->last - k->first + 1,
                                 s->hs, s->next_hs);
      for (int i = 0; st == GD_OK && i < GDI_NCYCLE; i++) {
        sum[q][i] += buf[i];
        sum2[q][i] += buf[i] * buf[i];
      }
    }
    ns++;
  }
  for (int q = 0; q < GDI_NKQ; q++)
    for (int i = 0; i < GDI_NCYCLE; i++) {
      double m = ns ? sum[q][i] / (double)ns : NAN;
      double var = ns > 1 ? (sum2[q][i] - (double)ns * m * m) / (double)(ns - 1) : 0.0;
      L->mean[q][i] = m;
      L->sd[q][i] = ns ? sqrt(fmax(var, 0.0)) : NAN;
    }
  gdi_free(per_deg);
  return st;
}

/* ---------------------------------------------------------------- leg */

void gdi_kin_leg_free(gdiKinLeg* L) {
  if (!L) return;
  gd_kinetics_free(&L->k);
  gdi_free(L->hs);
  gdi_free(L->to);
  gdi_free(L->stride);
  memset(L, 0, sizeof *L);
}

double gdi_kin_at(const gdiKinLeg* L, const double* x, double t) {
  const gdKinetics* k = &L->k;
  if (!L->present || !k->n || !(t >= k->time[0]) || !(t <= k->time[k->n - 1])) return NAN;
  double f = (t - k->time[0]) * k->rate_hz;
  size_t i = (size_t)f;
  if (i >= k->n - 1) return x[k->n - 1];
  /* the marker clock is uniform within 1 %: step to the bracketing samples */
  while (i > 0 && k->time[i] > t) i--;
  while (i + 2 < k->n && k->time[i + 1] < t) i++;
  double a = (t - k->time[i]) / (k->time[i + 1] - k->time[i]);
  return x[i] + a * (x[i + 1] - x[i]);
}

gdStatus gdi_kin_leg(gdiKinLeg* L, const gdiKinInput* in, int side, double mass_kg, double cutoff_hz,
                     const double* hs, size_t nhs, const double* to, size_t nto, char* err,
                     size_t err_sz) {
  memset(L, 0, sizeof *L);
  int gside = side == 1 ? 0 : 1; /* grf.h: 0 right, 1 left */
  const gdGrf* g = in->grf[gside].n ? &in->grf[gside] : NULL;
  /* a plate nobody assigned (GTK's FP columns) belongs to the leg with markers */
  if (!g && in->grf[0].n && in->grf[0].side < 0) g = &in->grf[0];
  gdStatus st = GD_OK;
  if (in->markers) {
    gdKineticsSettings ks = gd_kinetics_default_settings;
    ks.markers.side = side == 1 ? GD_MARKERS_RIGHT : GD_MARKERS_LEFT;
    ks.body_mass = mass_kg;
    ks.cutoff_hz = cutoff_hz;
    char e[512] = "";
    st = gd_kinetics_compute(&L->k, in->markers, g, &ks, e, sizeof e);
    if (st == GD_ERR_NODATA) {
      /* this leg lacks a marker the foot needs: strides from the forces only */
      gd_kinetics_free(&L->k);
      snprintf(L->note, sizeof L->note, "no three-segment kinetics: %s", e);
      st = GD_OK;
    } else if (st != GD_OK) {
      return gdi_errf(err, err_sz, st, "%s", e);
    } else {
      L->present = 1;
    }
  }
  /* stance from the forces, merged with the events the file gave or the
   * kinematics detected */
  size_t cap = (g ? g->n / 2 : 0) + 2;
  double* on = gdi_malloc(cap * sizeof *on);
  double* off = gdi_malloc(cap * sizeof *off);
  size_t nrun = 0;
  st = !on || !off ? GD_ERR_NOMEM : force_runs(g, on, off, cap, &nrun);
  if (st == GD_OK) {
    L->hs = gdi_malloc((nrun + nhs + 1) * sizeof *L->hs);
    L->to = gdi_malloc((nrun + nto + 1) * sizeof *L->to);
    if (!L->hs || !L->to) st = GD_ERR_NOMEM;
  }
  if (st == GD_OK) {
    L->nhs = merge_events(L->hs, on, nrun, hs, nhs);
    L->nto = merge_events(L->to, off, nrun, to, nto);
    st = strides(L, in, gside, on, off, nrun);
  }
  if (st == GD_OK && L->present) st = kin_cycle(L);
  gdi_free(on);
  gdi_free(off);
  return st;
}
