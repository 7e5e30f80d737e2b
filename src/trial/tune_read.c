/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the sound leg's kinematics for tuning, from any kinematics file
 * gaitdyn reads (include/gaitdyn/trial/tune.h, gd_tune_read_target). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "gaitdyn/core/kinematics.h"
#include "gaitdyn/io/c3d.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/trial/markers.h"
#include "gaitdyn/trial/tune.h"
#include "core/internal.h"

void gd_tune_target_free(gdTuneTarget* t) {
  if (!t) return;
  gdi_free(t->time);
  gdi_free(t->thigh);
  gdi_free(t->shank);
  gdi_free(t->to);
  gdi_free(t->hs);
  gdi_free(t->foot_time);
  gdi_free(t->toe_x);
  gdi_free(t->heel_x);
  memset(t, 0, sizeof *t);
}

static gdStatus alloc_target(gdTuneTarget* t, size_t n) {
  t->n = n;
  t->time = gdi_malloc((n ? n : 1) * sizeof(double));
  t->thigh = gdi_malloc((n ? n : 1) * sizeof(double));
  t->shank = gdi_malloc((n ? n : 1) * sizeof(double));
  return t->time && t->thigh && t->shank ? GD_OK : GD_ERR_NOMEM;
}

/* the heel and toe forward of the hip, when the file has them (the markers
 * found as gd_markers_angles finds the hip; gd_markers_points) */
static gdStatus read_feet(gdTuneTarget* t, const char* path, const gdMarkerSettings* ms) {
  gdCsvOptions o = gd_csv_default_options;
  o.empty = GD_CSV_EMPTY_NAN;
  o.allow_nonfinite = 1;
  gdTable* tb = NULL;
  gdMarkerPoints pt;
  memset(&pt, 0, sizeof pt);
  gdStatus st = gd_io_read(path, GD_FORMAT_AUTO, &o, &tb, NULL, 0);
  if (st == GD_OK) st = gd_markers_points(tb, ms, NULL, NULL, &pt, NULL, 0);
  gd_table_free(tb);
  if (st != GD_OK) return st == GD_ERR_NOMEM ? st : GD_OK; /* no feet: the ankle rule */
  t->foot_time = gdi_malloc(pt.n * sizeof(double));
  t->toe_x = gdi_malloc(pt.n * sizeof(double));
  t->heel_x = gdi_malloc(pt.n * sizeof(double));
  if (t->foot_time && t->toe_x && t->heel_x) {
    t->nfoot = pt.n;
    for (size_t i = 0; i < pt.n; i++) {
      t->foot_time[i] = pt.time[i];
      t->toe_x[i] = pt.p[GD_POINT_TOE][2 * i] - pt.p[GD_POINT_HIP][2 * i];
      t->heel_x[i] = pt.p[GD_POINT_HEEL][2 * i] - pt.p[GD_POINT_HIP][2 * i];
    }
  } else {
    st = GD_ERR_NOMEM;
  }
  gd_markers_points_free(&pt);
  return st;
}

/* markers (C3D, .trc, CSV of markers) and, for a C3D, its events */
static gdStatus read_markers(gdTuneTarget* t, const char* path, int side, char* err,
                             size_t err_sz) {
  gdMarkerSettings ms = gd_markers_default_settings;
  ms.side = side ? GD_MARKERS_LEFT : GD_MARKERS_RIGHT;
  gdTable* a = NULL;
  gdStatus st = gd_markers_read_angles(path, &ms, &a, err, err_sz);
  const double* tv = st == GD_OK ? gd_table_column(a, "time_s") : NULL;
  const double* qt = st == GD_OK ? gd_table_column(a, "thigh_angle_rad") : NULL;
  const double* qs = st == GD_OK ? gd_table_column(a, "shank_angle_rad") : NULL;
  if (st == GD_OK && (!tv || !qt || !qs))
    st = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: marker angles incomplete", path);
  if (st == GD_OK && (st = alloc_target(t, a->nrows)) == GD_OK) {
    memcpy(t->time, tv, a->nrows * sizeof(double));
    memcpy(t->thigh, qt, a->nrows * sizeof(double));
    memcpy(t->shank, qs, a->nrows * sizeof(double));
    const char* used = gd_table_meta(a, "markers");
    snprintf(t->source, sizeof t->source, "markers %s", used ? used : "");
  }
  gd_table_free(a);
  if (st == GD_OK) st = read_feet(t, path, &ms);
  if (st != GD_OK || gd_io_format_from_path(path) != GD_FORMAT_C3D) return st;
  gdC3d* c = NULL;
  GD_TRY(gd_c3d_open(&c, path, err, err_sz));
  const int ne = gd_c3d_info(c)->event_count;
  t->to = gdi_malloc((size_t)(ne > 0 ? ne : 1) * sizeof(double));
  t->hs = gdi_malloc((size_t)(ne > 0 ? ne : 1) * sizeof(double));
  if (!t->to || !t->hs) st = GD_ERR_NOMEM;
  const char* ctx = side ? "Left" : "Right";
  for (int i = 0; i < ne && st == GD_OK; i++) {
    gdC3dEvent e;
    if (gd_c3d_event(c, i, &e) != GD_OK || strcasecmp(e.context, ctx)) continue;
    if (!strcasecmp(e.label, "Foot Strike")) t->hs[t->nhs++] = e.time;
    else if (!strcasecmp(e.label, "Foot Off")) t->to[t->nto++] = e.time;
  }
  gd_c3d_close(c);
  return st;
}

/* the column of the first name present, converted to radians; -1 if none */
static gdStatus angle(gdTable* t, const char* a, const char* b, long* col, const char* path,
                      char* err, size_t err_sz) {
  const char* names[] = {a, b, NULL};
  *col = gd_table_find_any(t, names);
  if (*col < 0) return GD_OK;
  const gdUnit u = t->col[*col].unit;
  if (u == GD_UNIT_DEG) return gd_table_convert(t, (size_t)*col, GD_UNIT_RAD);
  if (u == GD_UNIT_RAD) return GD_OK;
  return gdi_errf(err, err_sz, GD_ERR_UNITS, "%s: column '%s': expected an angle in _deg or _rad",
                  path, t->col[*col].name);
}

/* which pair of columns a CSV holds for the side */
typedef enum pairKind { P_SEGMENTS, P_JOINTS, P_SWING, P_NONE } pairKind;

static gdStatus find_pair(gdTable* t, int side, const char* path, long c[2], pairKind* kind,
                          char* err, size_t err_sz) {
  static const char* const stems[3][2] = {
      {"thigh_angle", "shank_angle"}, {"hip_flexion", "knee_flexion"}, {"thigh_angle", "knee_flexion"}};
  const char* pre = side ? "left_" : "right_";
  for (int k = 0; k < 3; k++) {
    char a1[64], b1[64];
    snprintf(a1, sizeof a1, "%s%s", pre, stems[k][0]);
    snprintf(b1, sizeof b1, "%s%s", pre, stems[k][1]);
    GD_TRY(angle(t, a1, stems[k][0], &c[0], path, err, err_sz));
    GD_TRY(angle(t, b1, stems[k][1], &c[1], path, err, err_sz));
    if (c[0] >= 0 && c[1] >= 0) {
      *kind = (pairKind)k;
      return GD_OK;
    }
  }
  *kind = P_NONE;
  return GD_OK;
}

/* angle columns of a CSV (or markers when it has none) */
static gdStatus read_csv(gdTuneTarget* t, const char* path, int side, char* err, size_t err_sz) {
  gdTable* tb = NULL;
  /* gaps are allowed until the columns are chosen (markers have them) */
  gdCsvOptions o = gd_csv_default_options;
  o.empty = GD_CSV_EMPTY_NAN;
  o.allow_nonfinite = 1;
  GD_TRY(gd_csv_read(path, &o, &tb, err, err_sz));
  long c[2] = {-1, -1}, tc = gd_table_find_any(tb, (const char* const[]){"time_s", "time", NULL});
  pairKind kind = P_NONE;
  gdStatus st = find_pair(tb, side, path, c, &kind, err, err_sz);
  if (st == GD_OK && kind == P_NONE) {
    gd_table_free(tb);
    char e[512] = "";
    st = read_markers(t, path, side, e, sizeof e);
    if (st == GD_ERR_NODATA || st == GD_ERR_FORMAT)
      return gdi_errf(err, err_sz, st,
                      "%s: no leg angles (expected time_s with [right_|left_]thigh_angle + "
                      "shank_angle, hip_flexion + knee_flexion or thigh_angle + knee_flexion, "
                      "_deg or _rad) and no markers (%s)", path, e);
    if (st != GD_OK) gdi_errf(err, err_sz, st, "%s", e);
    return st;
  }
  if (st == GD_OK && tc < 0)
    st = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: no time column (expected time_s)", path);
  if (st == GD_OK) st = gd_table_check_time(tb, (size_t)tc, err, err_sz);
  const size_t cols[2] = {(size_t)c[0], (size_t)c[1]};
  if (st == GD_OK) st = gd_table_check_finite(tb, cols, 2, err, err_sz);
  if (st == GD_OK) st = alloc_target(t, tb->nrows);
  for (size_t i = 0; st == GD_OK && i < tb->nrows; i++) {
    const double x = tb->col[c[0]].v[i], y = tb->col[c[1]].v[i];
    double q[2] = {x, y};
    if (kind == P_JOINTS) gd_kinematics_from_joints(q, x, y, 0.0);
    if (kind == P_SWING) q[1] = y - x; /* θs = θk − θt */
    t->time[i] = tb->col[tc].v[i];
    t->thigh[i] = q[0];
    t->shank[i] = q[1];
  }
  if (st == GD_OK) {
    t->whole = kind == P_SWING && gd_table_find(tb, "controller_state") >= 0;
    snprintf(t->source, sizeof t->source, "%s, %s", tb->col[c[0]].name, tb->col[c[1]].name);
  }
  gd_table_free(tb);
  return st;
}

/* an OpenSim IK file: pelvis_tilt, hip_flexion_<s>, knee_angle_<s> */
static gdStatus read_mot(gdTuneTarget* t, const char* path, int side, char* err, size_t err_sz) {
  gdTable* tb = NULL;
  GD_TRY(gd_opensim_read(path, &tb, err, err_sz));
  const double k = gd_opensim_in_degrees(tb) ? 0.017453292519943295 : 1.0;
  const char* hn = side ? "hip_flexion_l" : "hip_flexion_r";
  const char* kn = side ? "knee_angle_l" : "knee_angle_r";
  const long tc = gd_table_find(tb, "time"), pc = gd_table_find(tb, "pelvis_tilt");
  const long hc = gd_table_find(tb, hn), kc = gd_table_find(tb, kn);
  gdStatus st = GD_OK;
  if (tc < 0 || hc < 0 || kc < 0)
    st = gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: expected columns time, %s and %s", path, hn, kn);
  const size_t used[3] = {(size_t)hc, (size_t)kc, (size_t)(pc >= 0 ? pc : hc)};
  if (st == GD_OK) st = gd_table_check_time(tb, (size_t)tc, err, err_sz);
  if (st == GD_OK) st = gd_table_check_finite(tb, used, 3, err, err_sz);
  if (st == GD_OK) st = alloc_target(t, tb->nrows);
  for (size_t i = 0; st == GD_OK && i < tb->nrows; i++) {
    double q[2];
    gd_kinematics_from_opensim(q, pc >= 0 ? k * tb->col[pc].v[i] : 0.0, k * tb->col[hc].v[i],
                               k * tb->col[kc].v[i]);
    t->time[i] = tb->col[tc].v[i];
    t->thigh[i] = q[0];
    t->shank[i] = q[1];
  }
  if (st == GD_OK)
    snprintf(t->source, sizeof t->source, "%s, %s%s", hn, kn, pc >= 0 ? ", pelvis_tilt" : "");
  gd_table_free(tb);
  return st;
}

gdStatus gd_tune_read_target(gdTuneTarget* t, const char* path, int side, char* err,
                             size_t err_sz) {
  GD_RETURN_IF(!t || !path, GD_ERR_ARG, err, err_sz, "tune: NULL argument");
  memset(t, 0, sizeof *t);
  gdStatus st;
  switch (gd_io_format_from_path(path)) {
    case GD_FORMAT_C3D:
    case GD_FORMAT_TRC:
      st = read_markers(t, path, side, err, err_sz);
      break;
    case GD_FORMAT_MOT:
      st = read_mot(t, path, side, err, err_sz);
      break;
    default:
      st = read_csv(t, path, side, err, err_sz);
      break;
  }
  if (st != GD_OK) gd_tune_target_free(t);
  if (st == GD_ERR_NOMEM) gdi_errf(err, err_sz, st, "%s: out of memory", path);
  return st;
}
