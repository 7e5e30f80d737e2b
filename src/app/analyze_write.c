/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the files of the main job's results folder (analysis layer;
 * docs/results.md): timeseries.csv, cycle.csv, kinetics.csv, events.csv,
 * strides.csv, actuator.csv and summary.json, each written atomically (a
 * failing job leaves no partial file). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "analyze_internal.h"
#include "gaitdyn/io/c3d.h"
#include "gaitdyn/io/io.h"
#include "core/internal.h"

const char* const gdi_side_name[2] = {"left", "right"};

/* the 101-point cycle quantities of cycle.csv: name stem, unit suffix */
static const char* const q_stem[NQ] = {"hip_flexion", "knee_flexion", "ankle_plantarflexion", "hip_torque",
                                       "knee_torque", "knee_power", "hip_capacity", "knee_capacity"};
static const char* const q_unit[NQ] = {"deg", "deg", "deg", "Nm", "Nm", "W", "pct", "pct"};

/* create a directory (and accept an existing one) */
gdStatus gdi_results_dir(const char* path, char* err, size_t err_sz) {
  if (mkdir(path, 0777) == 0 || errno == EEXIST) {
    struct stat sb;
    if (stat(path, &sb) == 0 && S_ISDIR(sb.st_mode)) return GD_OK;
  }
  return gdi_errf(err, err_sz, GD_ERR_IO, "%s: cannot create the results directory (%s)", path, strerror(errno));
}

/* write the table t to dir/name with precision significant digits when st
 * is GD_OK, free it, and return the status */
static gdStatus write_table(const char* dir, const char* name, gdTable* t, int precision, gdStatus st, char* err,
                            size_t err_sz) {
  char path[4096];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  gdWriteOptions wo = gd_write_default_options;
  wo.precision = precision;
  if (st == GD_OK) st = gd_csv_write(t, path, &wo, err, err_sz);
  gd_table_free(t);
  return st;
}

/* timeseries.csv: per-sample results of the legs present */
static gdStatus write_timeseries(const char* dir, const gdiLegRes* L, const char* model_desc, char* err,
                                 size_t err_sz) {
  const gdiLegRes* ref = L[0].present ? &L[0] : &L[1];
  size_t n = ref->tr.n;
  gdTable* t = NULL;
  GD_TRY(gd_table_create(&t));
  enum { NV = 10 };
  const char* names[NV] = {"thigh_angle_rad", "shank_angle_rad", "knee_angle_rad", "ankle_plantarflexion_rad",
                           "hip_torque_Nm", "knee_torque_Nm", "damper_torque_Nm", "knee_power_W",
                           "hip_capacity_pct", "knee_capacity_pct"};
  const double* cols[2 * NV + 1];
  double* capcol[2][2] = {{NULL, NULL}, {NULL, NULL}};
  size_t nc = 0;
  gdStatus st = gd_table_add_column(t, "time_s", NULL);
  cols[nc++] = ref->tr.time;
  for (int side = 0; side < 2 && st == GD_OK; side++) {
    const gdiLegRes* l = &L[side];
    if (!l->present || l->tr.n != n) continue;
    for (int j = 0; j < 2 && st == GD_OK; j++) {
      /* capacity covers [cap_i0, cap_i0 + n): NaN elsewhere */
      capcol[side][j] = gdi_malloc(n * sizeof(double));
      if (!capcol[side][j]) st = GD_ERR_NOMEM;
      for (size_t i = 0; st == GD_OK && i < n; i++)
        capcol[side][j][i] = i >= l->cap_i0 && i - l->cap_i0 < l->cap[j]->n ? l->cap[j]->percent[i - l->cap_i0] : NAN;
    }
    if (st != GD_OK) break;
    const double* v[NV] = {l->tr.qt,   l->tr.qs,         l->tr.knee,    l->ankle,        l->tr.tau_hip,
                           l->knee_net, l->tr.tau_damper, l->knee_power, capcol[side][0], capcol[side][1]};
    for (int k = 0; k < NV && st == GD_OK; k++) {
      if (!v[k]) continue; /* the ankle: only where the input has it without forces */
      char name[96];
      snprintf(name, sizeof name, "%s_%s", gdi_side_name[side], names[k]);
      st = gd_table_add_column(t, name, NULL);
      cols[nc++] = v[k];
    }
  }
  double* row = st == GD_OK ? gdi_malloc(nc * sizeof *row) : NULL;
  if (st == GD_OK && !row) st = GD_ERR_NOMEM;
  for (size_t i = 0; st == GD_OK && i < n; i++) {
    for (size_t c = 0; c < nc; c++) row[c] = cols[c][i];
    st = gd_table_append_row(t, row, 0);
  }
  gdi_free(row);
  for (int side = 0; side < 2; side++) gdi_free(capcol[side][0]), gdi_free(capcol[side][1]);
  if (st == GD_OK) st = gd_table_set_meta(t, "model", model_desc);
  if (st == GD_OK)
    st = gd_table_set_meta(t, "note", L[0].whole_cycle || L[1].whole_cycle
                                          ? "two-link model without ground reaction: torques hold in swing; stance values are those of a free leg; capacity from the three-segment moments over the clean strides (kinetics.csv)"
                                          : "two-link model without ground reaction: torques hold in swing; stance values are those of a free leg");
  return write_table(dir, "timeseries.csv", t, 9, st, err, err_sz);
}

/* cycle.csv: 101-point curves per side: the two-link quantities and
 * capacity over the strides analysed, the three-segment kinetics over the
 * clean strides */
static gdStatus write_cycle(const char* dir, const gdiLegRes* L, char* err, size_t err_sz) {
  enum { MAXC = 2 * (NQ + GDI_NKQ) };
  const double* mean[MAXC];
  const double* sd[MAXC];
  size_t nc = 0;
  gdTable* t = NULL;
  GD_TRY(gd_table_create(&t));
  gdStatus st = gd_table_add_column(t, "gait_cycle_pct", NULL);
  for (int side = 0; side < 2 && st == GD_OK; side++) {
    const gdiLegRes* l = &L[side];
    char name[128];
    for (int q = 0; l->present && l->n_cycle_strides && q < NQ && st == GD_OK; q++) {
      if (l->whole_cycle && q == Q_KNEE_POW) continue; /* in the kinetics curves, per kg */
      if (q == Q_ANKLE && !l->ankle) continue;           /* with forces: in the kinetics curves */
      snprintf(name, sizeof name, "%s_%s_mean_%s", gdi_side_name[side], q_stem[q], q_unit[q]);
      st = gd_table_add_column(t, name, NULL);
      snprintf(name, sizeof name, "%s_%s_sd_%s", gdi_side_name[side], q_stem[q], q_unit[q]);
      if (st == GD_OK) st = gd_table_add_column(t, name, NULL);
      mean[nc] = l->cycle_mean[q], sd[nc++] = l->cycle_sd[q];
    }
    for (int q = 0; l->kin.present && l->kin.nclean && q < GDI_NKQ && st == GD_OK; q++) {
      snprintf(name, sizeof name, "%s_%s_mean_%s", gdi_side_name[side], gdi_kq_stem[q], gdi_kq_unit[q]);
      st = gd_table_add_column(t, name, NULL);
      snprintf(name, sizeof name, "%s_%s_sd_%s", gdi_side_name[side], gdi_kq_stem[q], gdi_kq_unit[q]);
      if (st == GD_OK) st = gd_table_add_column(t, name, NULL);
      mean[nc] = l->kin.mean[q], sd[nc++] = l->kin.sd[q];
    }
  }
  if (!nc) {
    gd_table_free(t);
    return st;
  }
  double row[1 + 2 * MAXC];
  for (int i = 0; st == GD_OK && i < NCYCLE; i++) {
    row[0] = i;
    for (size_t c = 0; c < nc; c++) row[1 + 2 * c] = mean[c][i], row[2 + 2 * c] = sd[c][i];
    st = gd_table_append_row(t, row, 0);
  }
  char key[64], buf[64];
  for (int side = 0; side < 2 && st == GD_OK; side++) {
    if (!L[side].present) continue;
    snprintf(key, sizeof key, "%s_strides", gdi_side_name[side]);
    snprintf(buf, sizeof buf, "%d", L[side].n_cycle_strides);
    st = gd_table_set_meta(t, key, buf);
    if (st != GD_OK || !L[side].kin.present) continue;
    snprintf(key, sizeof key, "%s_clean_strides", gdi_side_name[side]);
    snprintf(buf, sizeof buf, "%zu", L[side].kin.nclean);
    st = gd_table_set_meta(t, key, buf);
  }
  if (st == GD_OK && (L[0].kin.present || L[1].kin.present))
    st = gd_table_set_meta(t, "kinetics",
                           "three-segment net internal moments (N·m/kg) and powers (W/kg) over the clean strides; "
                           "hip/knee torque and capacity of a leg with clean strides are the three-segment ones over "
                           "its run of consecutive clean strides");
  return write_table(dir, "cycle.csv", t, 7, st, err, err_sz);
}

/* kinetics.csv: the three-segment results per sample of the legs that have
 * them (both legs come from the same marker table, so share its clock) */
static gdStatus write_kinetics(const char* dir, const gdiLegRes* L, const gdiKinInput* kin, char* err,
                               size_t err_sz) {
  const gdKinetics* ref = L[1].kin.present ? &L[1].kin.k : L[0].kin.present ? &L[0].kin.k : NULL;
  if (!ref) return GD_OK;
  static const char* const jn[GD_NE_NJOINT] = {"ankle_plantarflexion", "knee_flexion", "hip_flexion"};
  static const char* const pn[GD_NE_NJOINT] = {"ankle", "knee", "hip"};
  enum { MAXC = 1 + 2 * (6 * GD_NE_NJOINT + 4) };
  const double* col[MAXC];
  size_t stride[MAXC], nc = 0;
  double* contact[2] = {NULL, NULL};
  gdTable* t = NULL;
  GD_TRY(gd_table_create(&t));
  gdStatus st = gd_table_add_column(t, "time_s", NULL);
  col[nc] = ref->time, stride[nc++] = 1;
  for (int side = 0; side < 2 && st == GD_OK; side++) {
    if (!L[side].kin.present || L[side].kin.k.n != ref->n) continue;
    contact[side] = gdi_malloc(ref->n * sizeof(double));
    if (!contact[side]) st = GD_ERR_NOMEM;
    for (size_t i = 0; st == GD_OK && i < ref->n; i++) contact[side][i] = L[side].kin.k.contact[i];
  }
  for (int side = 0; side < 2 && st == GD_OK; side++) {
    const gdKinetics* k = &L[side].kin.k;
    if (!L[side].kin.present || k->n != ref->n) continue;
    char name[128];
#define KCOL(arr, step, ...)                                       \
  do {                                                             \
    snprintf(name, sizeof name, __VA_ARGS__);                      \
    if (st == GD_OK) st = gd_table_add_column(t, name, NULL);      \
    col[nc] = (arr), stride[nc++] = (step);                        \
  } while (0)
    for (int j = GD_NE_NJOINT - 1; j >= 0; j--) {
      KCOL(k->angle_rad[j], 1, "%s_%s_rad", gdi_side_name[side], jn[j]);
      KCOL(k->moment_Nm[j], 1, "%s_%s_moment_Nm", gdi_side_name[side], jn[j]);
      KCOL(k->moment_Nm_per_kg[j], 1, "%s_%s_moment_Nm_per_kg", gdi_side_name[side], jn[j]);
      KCOL(k->power_W[j], 1, "%s_%s_power_W", gdi_side_name[side], pn[j]);
      KCOL(k->power_W_per_kg[j], 1, "%s_%s_power_W_per_kg", gdi_side_name[side], pn[j]);
    }
    KCOL(k->grf_N, 2, "%s_grf_forward_N", gdi_side_name[side]);
    KCOL(k->grf_N + 1, 2, "%s_grf_up_N", gdi_side_name[side]);
    KCOL(k->cop_m, 2, "%s_cop_forward_m", gdi_side_name[side]);
    KCOL(contact[side], 1, "%s_contact", gdi_side_name[side]);
#undef KCOL
  }
  double* row = st == GD_OK ? gdi_malloc(nc * sizeof *row) : NULL;
  if (st == GD_OK && !row) st = GD_ERR_NOMEM;
  for (size_t i = 0; st == GD_OK && i < ref->n; i++) {
    for (size_t c = 0; c < nc; c++) row[c] = col[c][i * stride[c]];
    st = gd_table_append_row(t, row, 0);
  }
  gdi_free(row);
  gdi_free(contact[0]);
  gdi_free(contact[1]);
  char buf[512];
  snprintf(buf, sizeof buf, "%g", ref->cutoff_hz);
  if (st == GD_OK) st = gd_table_set_meta(t, "marker_cutoff_hz", buf);
  snprintf(buf, sizeof buf, "%g", ref->force_cutoff_hz);
  if (st == GD_OK) st = gd_table_set_meta(t, "force_cutoff_hz", buf);
  if (st == GD_OK) st = gd_table_set_meta(t, "forces", kin->source);
  snprintf(buf, sizeof buf, "%g", ref->body_mass);
  if (st == GD_OK) st = gd_table_set_meta(t, "body_mass_kg", buf);
  if (st == GD_OK)
    st = gd_table_set_meta(t, "convention",
                           "net internal joint moments, positive sense in the name (hip flexion, knee flexion, ankle "
                           "plantarflexion); power = moment x joint angular velocity; sagittal plane (forward, up)");
  return write_table(dir, "kinetics.csv", t, 7, st, err, err_sz);
}

/* events.csv from the gyroscope events ev[nev] (synthetic check or a
 * gyroscope recording), or else the kinematic events of the legs L (nullable) */
gdStatus gdi_results_events(const char* dir, const gdiLegRes* L, const gdEvent* ev, size_t nev, char* err,
                             size_t err_sz) {
  char path[4096];
  snprintf(path, sizeof path, "%s/events.csv", dir);
  gdAtomicFile* af = NULL;
  GD_TRY(gd_atomic_open(&af, path, err, err_sz));
  FILE* f = gd_atomic_stream(af);
  fputs("time_s,side,event\n", f);
  if (ev && nev) {
    for (size_t k = 0; k < nev; k++)
      fprintf(f, "%.6f,%s,%s\n", ev[k].time, gdi_side_name[ev[k].side], gd_events_type_str(ev[k].type));
  } else {
    for (int side = 0; L && side < 2; side++) {
      if (!L[side].present) continue;
      for (size_t k = 0; k < L[side].nhs; k++) fprintf(f, "%.6f,%s,HS\n", L[side].hs[k], gdi_side_name[side]);
      for (size_t k = 0; k < L[side].nto; k++) fprintf(f, "%.6f,%s,TO\n", L[side].to[k], gdi_side_name[side]);
    }
  }
  return gd_atomic_commit(af, err, err_sz);
}

/* stride k (HS k -> HS k + 1) of leg l, with its toe-off: 1 when complete
 * (a toe-off inside, at most 2.5 s) */
static int leg_stride(const gdiLegRes* l, size_t k, double* to) {
  double h0 = l->hs[k], h1 = l->hs[k + 1];
  *to = NAN;
  for (size_t j = 0; j < l->nto; j++)
    if (l->to[j] > h0 && l->to[j] < h1) *to = l->to[j];
  return isfinite(*to) && h1 - h0 <= 2.5;
}

/* strides.csv: temporal (and, from gyroscopes, spatial) parameters of the
 * gyroscope strides st[nst] with sp[nst] (sp nullable: no stride length), or
 * else of the kinematic events of the legs L (nullable) */
gdStatus gdi_results_strides(const char* dir, const gdiLegRes* L, const gdStride* st, const gdSpatial* sp,
                              size_t nst, int* count, char* err, size_t err_sz) {
  char path[4096];
  snprintf(path, sizeof path, "%s/strides.csv", dir);
  gdAtomicFile* af = NULL;
  GD_TRY(gd_atomic_open(&af, path, err, err_sz));
  FILE* f = gd_atomic_stream(af);
  fputs("side,hs_s,to_s,next_hs_s,stride_time_s,stance_s,swing_s,stance_pct,swing_pct,stride_length_m,velocity_m_s,"
        "stride_length_method,terminal,turn\n", f);
  count[0] = count[1] = 0;
  if (st && nst) {
    for (size_t k = 0; k < nst; k++) {
      const gdStride* s = &st[k];
      double T = s->next_hs_time - s->hs_time, stance = s->to_time - s->hs_time;
      fprintf(f, "%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f,%.2f,%.4f,%.4f,%s,%d,%d\n", gdi_side_name[s->side], s->hs_time,
              s->to_time, s->next_hs_time, T, stance, T - stance, 100 * stance / T, 100 * (T - stance) / T,
              sp ? sp[k].stride_length : NAN, sp ? sp[k].velocity : NAN,
              sp ? gd_spatial_method_str(sp[k].method) : "none", (s->flags & GD_STRIDE_TERMINAL) ? 1 : 0,
              (s->flags & GD_STRIDE_TURN) ? 1 : 0);
      count[s->side]++;
    }
  } else {
    for (int side = 0; L && side < 2; side++) {
      const gdiLegRes* l = &L[side];
      if (!l->present) continue;
      for (size_t k = 0; k + 1 < l->nhs; k++) {
        double h0 = l->hs[k], h1 = l->hs[k + 1], to;
        if (!leg_stride(l, k, &to)) continue;
        double T = h1 - h0;
        fprintf(f, "%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f,%.2f,nan,nan,none,0,0\n", gdi_side_name[side], h0, to, h1, T,
                to - h0, h1 - to, 100 * (to - h0) / T, 100 * (h1 - to) / T);
        count[side]++;
      }
    }
  }
  return gd_atomic_commit(af, err, err_sz);
}


gdStatus gdi_results_actuator(const char* dir, const gdiActRow* rows, size_t n, char* err, size_t err_sz) {
  char path[4096 + 16];
  snprintf(path, sizeof path, "%s/actuator.csv", dir);
  gdAtomicFile* af = NULL;
  GD_TRY(gd_atomic_open(&af, path, err, err_sz));
  FILE* f = gd_atomic_stream(af);
  fputs("label,speed_m_s,window,n_windows,knee_peak_torque_Nm,knee_rms_torque_Nm,knee_peak_positive_power_W,"
        "knee_peak_negative_power_W,knee_positive_work_J,knee_negative_work_J,knee_peak_speed_rad_s,"
        "hip_peak_torque_Nm,hip_peak_positive_power_W,motor_pass,motor_torque_margin,motor_speed_margin,"
        "motor_rms_margin\n", f);
  for (size_t i = 0; i < n; i++) {
    const gdActuatorResult* k = rows[i].knee;
    const gdActuatorResult* h = rows[i].hip;
    if (!k || !h) continue; /* a gyroscope recording: no demand */
    fprintf(f, "\"%s\",%.3f,%s,%zu,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,", rows[i].label, rows[i].speed,
            gd_actuator_window_str(k->window), k->n_windows, k->peak_torque.mean, k->rms_torque.mean,
            k->peak_power_pos.mean, k->peak_power_neg.mean, k->work_pos.mean, k->work_neg.mean,
            k->peak_speed.mean, h->peak_torque.mean, h->peak_power_pos.mean);
    if (k->has_check)
      fprintf(f, "%s,%.4f,%.4f,%.4f\n", k->check.pass ? "pass" : "fail", k->check.torque_margin,
              k->check.speed_margin, k->check.rms_margin);
    else
      fputs("none,nan,nan,nan\n", f);
  }
  return gd_atomic_commit(af, err, err_sz);
}

/* JSON number that stays valid for non-finite values (null) */
void gdi_json_num(cJSON* o, const char* key, double v) {
  if (isfinite(v)) cJSON_AddNumberToObject(o, key, v);
  else cJSON_AddNullToObject(o, key);
}

/* one leg's whole-cycle kinetics: strides clean or not (and why), peaks */
static void json_kinetics(cJSON* o, const gdiKinLeg* K) {
  if (K->note[0]) cJSON_AddStringToObject(o, "note", K->note);
  cJSON_AddNumberToObject(o, "strides", (double)K->nstride);
  cJSON_AddNumberToObject(o, "clean_strides", (double)K->nclean);
  cJSON* a = cJSON_AddArrayToObject(o, "stride_list");
  for (size_t j = 0; j < K->nstride; j++) {
    const gdiKinStride* s = &K->stride[j];
    cJSON* e = cJSON_CreateObject();
    gdi_json_num(e, "hs_s", s->hs);
    gdi_json_num(e, "to_s", s->to);
    gdi_json_num(e, "next_hs_s", s->next_hs);
    cJSON_AddBoolToObject(e, "clean", s->clean);
    if (!s->clean) cJSON_AddStringToObject(e, "why_not", s->why);
    cJSON_AddItemToArray(a, e);
  }
  if (!K->present) return;
  const gdKinetics* k = &K->k;
  char used[400];
  snprintf(used, sizeof used, "hip %s, knee %s, ankle %s, heel %s, toe %s", k->hip_name, k->knee_name, k->ankle_name,
           k->heel_name, k->toe_name);
  cJSON_AddStringToObject(o, "markers", used);
  gdi_json_num(o, "body_mass_kg", k->body_mass);
  gdi_json_num(o, "marker_cutoff_hz", k->cutoff_hz);
  gdi_json_num(o, "force_cutoff_hz", k->force_cutoff_hz);
  static const char* const jn[GD_NE_NJOINT] = {"ankle", "knee", "hip"};
  for (int j = GD_NE_NJOINT - 1; j >= 0 && K->nclean; j--) {
    /* peaks of the mean clean-stride curves */
    cJSON* c = cJSON_AddObjectToObject(o, jn[j]);
    const double* mom = K->mean[j == GD_HIP_FLEXION ? KQ_HIP_MOMENT : j == GD_KNEE_FLEXION ? KQ_KNEE_MOMENT : KQ_ANKLE_MOMENT];
    const double* pow = K->mean[j == GD_HIP_FLEXION ? KQ_HIP_POWER : j == GD_KNEE_FLEXION ? KQ_KNEE_POWER : KQ_ANKLE_POWER];
    double mmax = -INFINITY, mmin = INFINITY, pmax = -INFINITY, pmin = INFINITY;
    for (int i = 0; i < GDI_NCYCLE; i++) {
      mmax = fmax(mmax, mom[i]), mmin = fmin(mmin, mom[i]);
      pmax = fmax(pmax, pow[i]), pmin = fmin(pmin, pow[i]);
    }
    gdi_json_num(c, "max_moment_Nm_per_kg", mmax);
    gdi_json_num(c, "min_moment_Nm_per_kg", mmin);
    gdi_json_num(c, "max_power_W_per_kg", pmax);
    gdi_json_num(c, "min_power_W_per_kg", pmin);
  }
}

/* summary figures of one leg into a JSON object */
static void json_leg(cJSON* o, const gdiLegRes* l) {
  cJSON_AddNumberToObject(o, "samples", (double)l->tr.n);
  cJSON_AddNumberToObject(o, "rate_hz", l->tr.rate_hz);
  cJSON_AddStringToObject(o, "events", l->events_source ? l->events_source : "given");
  cJSON_AddNumberToObject(o, "heel_strikes", (double)l->nhs);
  cJSON_AddNumberToObject(o, "strides_in_cycle", l->n_cycle_strides);
  const char* jn[2] = {"hip", "knee"};
  for (int j = 0; j < 2; j++) {
    cJSON* c = cJSON_AddObjectToObject(o, jn[j]);
    const gdCapacityResult* cap = l->cap[j];
    const gdActuatorResult* act = l->act[j];
    cJSON_AddNumberToObject(c, "peak_capacity_swing_pct", cap->peak_swing);
    cJSON_AddNumberToObject(c, "peak_capacity_stance_pct", cap->peak_stance);
    cJSON_AddNumberToObject(c, "peak_torque_Nm", act->peak_torque.max);
    cJSON_AddNumberToObject(c, "rms_torque_Nm", act->rms_torque.mean);
    cJSON_AddNumberToObject(c, "peak_positive_power_W", act->peak_power_pos.max);
    cJSON_AddNumberToObject(c, "peak_negative_power_W", act->peak_power_neg.mean);
  }
  cJSON_AddStringToObject(o, "capacity_and_demand",
                          l->whole_cycle ? "three-segment moments over the run of consecutive clean strides, whole strides"
                                         : "two-link torques (a free leg in stance)");
  if (l->kin.nhs || l->kin.present || l->kin.note[0]) json_kinetics(cJSON_AddObjectToObject(o, "kinetics"), &l->kin);
}

/* what the trial says, for the report's first rows: walking speed, stride
 * time and cadence, stride length (speed x stride time), stance % per side,
 * over the complete strides of strides.csv */
void gdi_json_trial(cJSON* root, const gdiLegRes* L, const gdiSpeed* speed) {
  cJSON* o = cJSON_AddObjectToObject(root, "trial");
  double sumT = 0, stance[2] = {0, 0};
  int n = 0, ns[2] = {0, 0};
  for (int side = 0; side < 2; side++)
    for (size_t k = 0; L[side].present && k + 1 < L[side].nhs; k++) {
      double to;
      if (!leg_stride(&L[side], k, &to)) continue;
      double T = L[side].hs[k + 1] - L[side].hs[k];
      sumT += T, n++;
      stance[side] += 100 * (to - L[side].hs[k]) / T, ns[side]++;
    }
  double T = n ? sumT / n : NAN, v = speed ? speed->m_s : NAN;
  gdi_json_num(o, "walking_speed_m_s", v);
  cJSON_AddNumberToObject(o, "strides", n);
  gdi_json_num(o, "stride_time_s", T);
  gdi_json_num(o, "cadence_steps_min", 120 / T);
  gdi_json_num(o, "stride_length_m", v * T);
  cJSON* sp = cJSON_AddObjectToObject(o, "stance_pct");
  for (int side = 0; side < 2; side++)
    if (ns[side]) cJSON_AddNumberToObject(sp, gdi_side_name[side], stance[side] / ns[side]);
}

/* summary.json */
gdStatus gdi_results_summary(const char* dir, cJSON* root, char* err, size_t err_sz) {
  char path[4096];
  snprintf(path, sizeof path, "%s/summary.json", dir);
  return gdi_json_write(path, root, err, err_sz);
}

gdStatus gdi_json_write(const char* path, const cJSON* root, char* err, size_t err_sz) {
  char* text = cJSON_Print(root);
  if (!text) return GD_ERR_NOMEM;
  gdAtomicFile* af = NULL;
  gdStatus st = gd_atomic_open(&af, path, err, err_sz);
  if (st == GD_OK) {
    fputs(text, gd_atomic_stream(af));
    fputc('\n', gd_atomic_stream(af));
    st = gd_atomic_commit(af, err, err_sz);
  }
  cJSON_free(text);
  return st;
}

/* model and subject description */
void gdi_json_model(cJSON* root, const gdModel* m, const gdAnalyzeSettings* s) {
  cJSON* mo = cJSON_AddObjectToObject(root, "model");
  cJSON_AddStringToObject(mo, "name", m->name);
  cJSON_AddStringToObject(mo, "source", m->source);
  gdi_json_num(mo, "thigh_mass_kg", m->thigh.mass);
  gdi_json_num(mo, "thigh_length_m", m->thigh.length);
  gdi_json_num(mo, "shank_mass_kg", m->shank.mass);
  gdi_json_num(mo, "shank_length_m", m->shank.length);
  cJSON_AddStringToObject(mo, "damper", m->damper.law == GD_DAMPER_NONE ? "none"
                                        : m->damper.law == GD_DAMPER_VISCOUS ? "viscous" : "orifice");
  cJSON* su = cJSON_AddObjectToObject(root, "strength_subject");
  cJSON_AddStringToObject(su, "table", "Anderson, Madigan & Nussbaum 2007, Table 3 means");
  cJSON_AddStringToObject(su, "sex", gd_mvt_sex_str(s->subject.sex));
  cJSON_AddStringToObject(su, "age_group", gd_mvt_age_str(s->subject.age));
  gdi_json_num(su, "mass_kg", s->subject.mass);
  gdi_json_num(su, "height_m", s->subject.height);
  cJSON_AddNumberToObject(root, "filter_cutoff_hz", s->trial.cutoff_hz);
  cJSON_AddStringToObject(root, "validity",
                          "the two-link model has no ground reaction force: hip and knee torques are the "
                          "real ones in swing; stance values are those of a free leg. Actuator demand uses the "
                          "swing window.");
}

/* the forces of a trial: where they came from, each plate's zeroing, each
 * contact and whether it was used; the validity statement for whole cycles */
static void json_forces(cJSON* root, const gdiKinInput* kin, const gdiLegRes* L) {
  if (!kin->have_grf && !kin->note[0]) return;
  cJSON* o = cJSON_AddObjectToObject(root, "forces");
  cJSON_AddStringToObject(o, "source", kin->have_grf ? kin->source : "none used");
  if (kin->note[0]) cJSON_AddStringToObject(o, "note", kin->note);
  gdi_json_num(o, "body_mass_in_file_kg", kin->file_mass_kg);
  cJSON* pl = cJSON_AddArrayToObject(o, "plates");
  for (int i = 0; i < kin->c3d.nplates; i++) {
    const gdC3dPlateGrf* p = &kin->c3d.plate[i];
    cJSON* e = cJSON_CreateObject();
    cJSON_AddNumberToObject(e, "plate", i + 1);
    cJSON_AddBoolToObject(e, "zeroed", p->zeroed);
    gdi_json_num(e, "zero_period_start_s", p->t_start);
    gdi_json_num(e, "zero_period_end_s", p->t_end);
    if (p->note[0]) cJSON_AddStringToObject(e, "note", p->note);
    cJSON_AddItemToArray(pl, e);
  }
  cJSON* co = cJSON_AddArrayToObject(o, "contacts");
  for (size_t i = 0; i < kin->c3d.ncontacts; i++) {
    const gdC3dContact* c = &kin->c3d.contacts[i];
    cJSON* e = cJSON_CreateObject();
    cJSON_AddNumberToObject(e, "plate", c->plate + 1);
    cJSON_AddStringToObject(e, "foot", c->side == 0 ? "right" : c->side == 1 ? "left" : "none");
    gdi_json_num(e, "start_s", c->t_start);
    gdi_json_num(e, "end_s", c->t_end);
    gdi_json_num(e, "peak_N", c->peak_N);
    cJSON_AddStringToObject(e, "status", gd_c3d_contact_status_str(c->status));
    if (c->reason[0]) cJSON_AddStringToObject(e, "why_not", c->reason);
    cJSON_AddItemToArray(co, e);
  }
  if (L[0].kin.present || L[1].kin.present)
    cJSON_ReplaceItemInObject(
        root, "validity",
        cJSON_CreateString("hip, knee and ankle moments and powers over the whole gait cycle from the three-segment "
                           "model (foot, shank, thigh) with the measured ground reaction force, averaged over the "
                           "clean strides (legs.<side>.kinetics.stride_list says which and why not); the two-link "
                           "torques of timeseries.csv hold in swing only. Capacity and actuator demand of a leg with "
                           "clean strides use the three-segment moments over whole strides"));
}

/* write every file of one analysed trial */
gdStatus gdi_results_trial(const char* dir, const gdiLegRes* L, const gdiGyroRes* g, const gdiKinInput* kin,
                            const gdModel* m, const gdNormative* norm, const gdiSpeed* speed, cJSON* root,
                            gdAnalyzeSummary* sum, char* err, size_t err_sz) {
  GD_TRY(gdi_results_dir(dir, err, err_sz));
  if (kin) {
    GD_TRY(write_kinetics(dir, L, kin, err, err_sz));
    json_forces(root, kin, L);
    sum->n_kinetics += L[0].kin.present || L[1].kin.present;
    for (int side = 0; side < 2; side++) sum->n_clean_strides[side] = (int)L[side].kin.nclean;
  }
  char desc[256];
  snprintf(desc, sizeof desc, "%s (%s)", m->source, m->name);
  GD_TRY(write_timeseries(dir, L, desc, err, err_sz));
  GD_TRY(write_cycle(dir, L, err, err_sz));
  GD_TRY(gdi_results_events(dir, L, g ? g->ev : NULL, g ? g->nev : 0, err, err_sz));
  int count[2];
  GD_TRY(gdi_results_strides(dir, L, g ? g->st : NULL, g ? g->sp : NULL, g ? g->nst : 0, count, err, err_sz));
  sum->n_strides[0] = count[0];
  sum->n_strides[1] = count[1];
  cJSON* legs = cJSON_AddObjectToObject(root, "legs");
  for (int side = 0; side < 2; side++)
    if (L[side].present) json_leg(cJSON_AddObjectToObject(legs, gdi_side_name[side]), &L[side]);
  if (g) gdi_json_gyro(root, g);
  GD_TRY(gdi_normative_json(root, dir, norm, m, speed, err, err_sz));
  snprintf(sum->first_file, sizeof sum->first_file, "%s/summary.json", dir);
  return GD_OK;
}

