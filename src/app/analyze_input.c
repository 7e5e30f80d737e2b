/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the kinematics of a recorded input for the main job (analysis
 * layer): thigh and shank angles of one or both legs on their time base, and
 * the events the file gives, from an angle table (CSV with units in the column
 * names), an OpenSim IK file (.mot/.sto), or markers (.c3d, .trc, a
 * GaitAnalysisToolKit marker CSV). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "analyze_internal.h"
#include "gaitdyn/core/kinematics.h"
#include "gaitdyn/io/c3d.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/trial/markers.h"
#include "core/internal.h"


void gdi_kinematics_free(gdiLegInput* in) {
  gdi_free(in->t);
  gdi_free(in->pelvis_x);
  for (int k = 0; k < 2; k++) {
    gdi_free(in->qt[k]);
    gdi_free(in->qs[k]);
    gdi_free(in->ts[k]);
    gdi_free(in->hs[k]);
    gdi_free(in->to[k]);
  }
  memset(in, 0, sizeof *in);
}


/* foot strikes and foot offs of the C3D EVENT group, per side */
static gdStatus read_c3d_events(gdiLegInput* in, const char* path, char* err, size_t err_sz) {
  gdC3d* c = NULL;
  GD_TRY(gd_c3d_open(&c, path, err, err_sz));
  int ne = gd_c3d_info(c)->event_count;
  gdStatus st = GD_OK;
  for (int side = 0; side < 2 && st == GD_OK; side++) {
    in->hs[side] = gdi_malloc((size_t)(ne > 0 ? ne : 1) * sizeof(double));
    in->to[side] = gdi_malloc((size_t)(ne > 0 ? ne : 1) * sizeof(double));
    if (!in->hs[side] || !in->to[side]) st = GD_ERR_NOMEM;
  }
  for (int i = 0; i < ne && st == GD_OK; i++) {
    gdC3dEvent e;
    if (gd_c3d_event(c, i, &e) != GD_OK) continue;
    int side = !strcasecmp(e.context, "Left") ? 0 : !strcasecmp(e.context, "Right") ? 1 : -1;
    if (side < 0) continue;
    if (!strcasecmp(e.label, "Foot Strike")) in->hs[side][in->nhs[side]++] = e.time;
    else if (!strcasecmp(e.label, "Foot Off")) in->to[side][in->nto[side]++] = e.time;
  }
  gd_c3d_close(c);
  return st;
}

/* thigh and shank angles of both legs from markers (C3D, .trc) */
static gdStatus read_marker_kinematics(gdiLegInput* in, const char* path, gdFormat fmt, char* err,
                                       size_t err_sz) {
  gdStatus st = GD_OK;
  int found = 0;
  char first_err[1024] = "";
  for (int side = 0; side < 2 && st == GD_OK; side++) {
    gdMarkerSettings ms = gd_markers_default_settings;
    ms.side = side == 0 ? GD_MARKERS_LEFT : GD_MARKERS_RIGHT;
    gdTable* t = NULL;
    char e[1024] = "";
    gdStatus s = gd_markers_read_angles(path, &ms, &t, e, sizeof e);
    if (s == GD_ERR_NODATA) {
      /* this leg has no markers: analyse the other one */
      if (!first_err[0]) snprintf(first_err, sizeof first_err, "%s", e);
      gd_table_free(t);
      continue;
    }
    if (s != GD_OK) {
      gd_table_free(t);
      return gdi_errf(err, err_sz, s, "%s", e);
    }
    const double* tv = gd_table_column(t, "time_s");
    const double* qt = gd_table_column(t, "thigh_angle_rad");
    const double* qs = gd_table_column(t, "shank_angle_rad");
    if (!tv || !qt || !qs) st = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: marker angles incomplete", path);
    if (st == GD_OK) {
      in->ns[side] = t->nrows;
      in->ts[side] = gdi_dup_array(tv, t->nrows);
      in->qt[side] = gdi_dup_array(qt, t->nrows);
      in->qs[side] = gdi_dup_array(qs, t->nrows);
      if (!in->ts[side] || !in->qt[side] || !in->qs[side]) st = GD_ERR_NOMEM;
      const char* used = gd_table_meta(t, "markers");
      snprintf(in->note[side], sizeof in->note[side], "%s", used ? used : "markers");
      found = 1;
    }
    gd_table_free(t);
  }
  if (st == GD_OK && !found)
    st = gdi_errf(err, err_sz, GD_ERR_NODATA, "%s", first_err[0] ? first_err : "no leg markers found");
  if (st == GD_OK && fmt == GD_FORMAT_C3D) st = read_c3d_events(in, path, err, err_sz);
  return st;
}

/* column (in radians) of one of the candidate names; -1 when none; an
 * error when its unit is not an angle */
static gdStatus angle_column(gdTable* t, const char* const* names, long* col, const char* path, char* err,
                             size_t err_sz) {
  *col = gd_table_find_any(t, names);
  if (*col < 0) return GD_OK;
  gdUnit u = t->col[*col].unit;
  if (u == GD_UNIT_RAD) return GD_OK;
  if (u == GD_UNIT_DEG) return gd_table_convert(t, (size_t)*col, GD_UNIT_RAD);
  return gdi_errf(err, err_sz, GD_ERR_UNITS, "%s: column '%s': expected an angle in _deg or _rad", path,
                  t->col[*col].name);
}

/* the thigh and shank angle arrays of one leg, n samples each (freed with the input) */
static gdStatus leg_angles(gdiLegInput* in, int side, size_t n) {
  in->qt[side] = gdi_malloc(n * sizeof(double));
  in->qs[side] = gdi_malloc(n * sizeof(double));
  return in->qt[side] && in->qs[side] ? GD_OK : GD_ERR_NOMEM;
}

/* kinematics of a CSV file: [left_|right_]thigh_angle + shank_angle, or
 * hip_flexion + knee_flexion (optional pelvis_tilt), units in the names */
static gdStatus read_csv_kinematics(gdiLegInput* in, const char* path, char* err, size_t err_sz) {
  gdTable* t = NULL;
  GD_TRY(gd_csv_read(path, NULL, &t, err, err_sz));
  gdStatus st = GD_OK;
  long tc = gd_table_find_any(t, (const char* const[]){"time_s", "time", NULL});
  if (tc < 0) st = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: no time column (expected time_s)", path);
  if (st == GD_OK && t->col[tc].unit != GD_UNIT_S && t->col[tc].unit != GD_UNIT_NONE)
    st = gd_table_convert(t, (size_t)tc, GD_UNIT_S);
  if (st == GD_OK) st = gd_table_check_time(t, (size_t)tc, err, err_sz);
  int found = 0;
  const char* prefix[3] = {"left_", "right_", ""};
  for (int p = 0; p < 3 && st == GD_OK; p++) {
    int side = p == 2 ? 1 : p;
    if (in->qt[side]) continue;
    char a[4][64];
    const char* nt[2] = {a[0], NULL};
    const char* ns[2] = {a[1], NULL};
    const char* nh[2] = {a[2], NULL};
    const char* nk[2] = {a[3], NULL};
    snprintf(a[0], 64, "%sthigh_angle", prefix[p]);
    snprintf(a[1], 64, "%sshank_angle", prefix[p]);
    snprintf(a[2], 64, "%ship_flexion", prefix[p]);
    snprintf(a[3], 64, "%sknee_flexion", prefix[p]);
    long ct, cs, ch, ck;
    st = angle_column(t, nt, &ct, path, err, err_sz);
    if (st == GD_OK) st = angle_column(t, ns, &cs, path, err, err_sz);
    if (st == GD_OK) st = angle_column(t, nh, &ch, path, err, err_sz);
    if (st == GD_OK) st = angle_column(t, nk, &ck, path, err, err_sz);
    if (st != GD_OK) break;
    int seg = ct >= 0 && cs >= 0, joint = ch >= 0 && ck >= 0;
    if (!seg && !joint) continue;
    size_t n = t->nrows;
    const size_t cols[2] = {(size_t)(seg ? ct : ch), (size_t)(seg ? cs : ck)};
    st = gd_table_check_finite(t, cols, 2, err, err_sz);
    if (st != GD_OK) break;
    st = leg_angles(in, side, n);
    if (st != GD_OK) break;
    for (size_t i = 0; i < n; i++) {
      if (seg) {
        in->qt[side][i] = t->col[ct].v[i];
        in->qs[side][i] = t->col[cs].v[i];
      } else {
        double q[2];
        gd_kinematics_from_joints(q, t->col[ch].v[i], t->col[ck].v[i], 0.0);
        in->qt[side][i] = q[0];
        in->qs[side][i] = q[1];
      }
    }
    found = 1;
  }
  if (st == GD_OK && !found)
    st = gdi_errf(err, err_sz, GD_ERR_NODATA,
                  "%s: no leg angles (expected [left_|right_]thigh_angle_deg|_rad with shank_angle_deg|_rad, or "
                  "hip_flexion_deg|_rad with knee_flexion_deg|_rad)", path);
  if (st == GD_OK) {
    in->n = t->nrows;
    in->t = gdi_dup_array(t->col[tc].v, in->n);
    if (!in->t) st = GD_ERR_NOMEM;
  }
  gd_table_free(t);
  return st;
}

/* kinematics of an OpenSim IK file: pelvis_tilt, hip_flexion_l|r, knee_angle_l|r */
static gdStatus read_mot_kinematics(gdiLegInput* in, const char* path, char* err, size_t err_sz) {
  gdTable* t = NULL;
  GD_TRY(gd_opensim_read(path, &t, err, err_sz));
  gdStatus st = GD_OK;
  double k = gd_opensim_in_degrees(t) ? GD_PI / 180.0 : 1.0;
  long tc = gd_table_find(t, "time");
  long pc = gd_table_find(t, "pelvis_tilt");
  if (tc < 0) st = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: no time column", path);
  if (st == GD_OK) st = gd_table_check_time(t, (size_t)tc, err, err_sz);
  int found = 0;
  const char* suf[2] = {"l", "r"};
  for (int side = 0; side < 2 && st == GD_OK; side++) {
    char hn[32], kn[32];
    snprintf(hn, sizeof hn, "hip_flexion_%s", suf[side]);
    snprintf(kn, sizeof kn, "knee_angle_%s", suf[side]);
    long hc = gd_table_find(t, hn), kc = gd_table_find(t, kn);
    if (hc < 0 || kc < 0) continue;
    /* the columns used must be finite (the message names line and column) */
    const size_t used[3] = {(size_t)hc, (size_t)kc, (size_t)(pc >= 0 ? pc : hc)};
    st = gd_table_check_finite(t, used, 3, err, err_sz);
    if (st != GD_OK) break;
    size_t n = t->nrows;
    st = leg_angles(in, side, n);
    if (st != GD_OK) break;
    for (size_t i = 0; i < n; i++) {
      double q[2];
      gd_kinematics_from_opensim(q, pc >= 0 ? k * t->col[pc].v[i] : 0.0, k * t->col[hc].v[i], k * t->col[kc].v[i]);
      in->qt[side][i] = q[0];
      in->qs[side][i] = q[1];
    }
    found = 1;
  }
  if (st == GD_OK && !found)
    st = gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: no hip_flexion_l|r with knee_angle_l|r columns", path);
  if (st == GD_OK) {
    in->n = t->nrows;
    in->t = gdi_dup_array(t->col[tc].v, in->n);
    if (!in->t) st = GD_ERR_NOMEM;
  }
  long xc = gd_table_find(t, "pelvis_tx"); /* OpenSim: X forward, m */
  if (st == GD_OK && xc >= 0) {
    in->pelvis_x = gdi_dup_array(t->col[xc].v, in->n);
    if (!in->pelvis_x) st = GD_ERR_NOMEM;
  }
  gd_table_free(t);
  return st;
}
gdStatus gdi_kinematics_read(gdiLegInput* in, const char* path, gdFormat fmt, char* err, size_t err_sz) {
  gdStatus st;
  memset(in, 0, sizeof *in);
  if (fmt == GD_FORMAT_CSV) {
    st = read_csv_kinematics(in, path, err, err_sz);
    if (st != GD_OK && st != GD_ERR_NOMEM) {
      /* not an angle table: a marker table (the GaitAnalysisToolKit layout, with gaps)? */
      char angles_err[1024];
      snprintf(angles_err, sizeof angles_err, "%s", err ? err : "");
      gdi_kinematics_free(in);
      if (read_marker_kinematics(in, path, fmt, NULL, 0) != GD_OK) {
        if (err) gdi_errf(err, err_sz, st, "%s", angles_err);
      } else {
        st = GD_OK;
      }
    }
  } else if (fmt == GD_FORMAT_MOT) {
    st = read_mot_kinematics(in, path, err, err_sz);
  } else if (fmt == GD_FORMAT_C3D || fmt == GD_FORMAT_TRC) {
    st = read_marker_kinematics(in, path, fmt, err, err_sz);
  } else {
    st = gdi_errf(err, err_sz, GD_ERR_UNSUPPORTED,
                  "%s: unknown input type (expected kinematics as .csv with units in the column names, an OpenSim "
                  ".mot/.sto IK file, or markers as .c3d/.trc)", path);
  }
  if (st != GD_OK) gdi_kinematics_free(in);
  return st;
}
