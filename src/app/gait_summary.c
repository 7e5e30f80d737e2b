/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the JSON summary of a gyroscope analysis (analysis layer), for
 * `gaitdyn gyro --json` and the job's summary.json. See
 * include/gaitdyn/app/gait_summary.h. */
#include <math.h>
#include <stdio.h>

#include "gaitdyn/app/gait_summary.h"
#include "analyze_internal.h"
#include "gaitdyn/gyro/gait_params.h"
#include "gaitdyn/gyro/imu.h"
#include "core/internal.h"

static const char* const seg_name[GD_NSEG] = {"thigh", "shank", "foot"};

/* each sensor used: its axis, sign and bias and how they were found */
static void json_sensors(cJSON* root, const gdGaitResult* r) {
  cJSON* sens = cJSON_AddArrayToObject(root, "sensors");
  for (int side = 0; side < 2; side++)
    for (int g = 0; g < GD_NSEG; g++) {
      const gdGaitSensor* S = &r->sensor[side][g];
      if (!S->present || !r->w[side][g]) continue;
      cJSON* o = cJSON_CreateObject();
      char nm[32];
      snprintf(nm, sizeof nm, "%s_%s", gdi_side_name[side], seg_name[g]);
      cJSON_AddStringToObject(o, "sensor", nm);
      cJSON_AddItemToObject(o, "axis", cJSON_CreateDoubleArray(S->axis.axis, 3));
      cJSON_AddStringToObject(o, "axis_method", gd_imu_axis_method_str(S->axis.method));
      gdi_json_num(o, S->axis.method == GD_AXIS_HINGE ? "hinge_rms_rad_s" : "explained_variance", S->axis.explained);
      cJSON_AddStringToObject(o, "sign_method", gd_imu_sign_method_str(S->axis.sign_method));
      cJSON_AddItemToObject(o, "bias_rad_s", cJSON_CreateDoubleArray(S->bias, 3));
      cJSON_AddStringToObject(o, "bias_method", gd_imu_bias_method_str(S->bias_method));
      cJSON_AddItemToArray(sens, o);
    }
}

/* per stride parameter and side: mean, SD, CV, n over the walking strides; asymmetry */
static gdStatus json_parameters(cJSON* root, const gdGaitResult* r, const gdSpatial* sp) {
  cJSON* par = cJSON_AddObjectToObject(root, "parameters");
  for (int p = 0; p < GD_GAIT_NPARAM; p++) {
    cJSON* o = cJSON_AddObjectToObject(par, gd_gait_param_name(p));
    double mean[2] = {NAN, NAN};
    for (int side = 0; side < 2; side++) {
      gdStat st;
      GD_TRY(gd_gait_param_stat(&st, r, sp, p, side));
      if (st.n == 0) continue;
      cJSON* q = cJSON_AddObjectToObject(o, gdi_side_name[side]);
      gdi_json_num(q, "mean", st.mean);
      gdi_json_num(q, "sd", st.sd);
      gdi_json_num(q, "cv_pct", st.cv);
      cJSON_AddNumberToObject(q, "n", (double)st.n);
      mean[side] = st.mean;
    }
    double asym = gd_temporal_asymmetry(mean[0], mean[1]);
    if (isfinite(asym)) cJSON_AddNumberToObject(o, "asymmetry_pct", asym);
  }
  return GD_OK;
}

gdStatus gdi_json_gait(cJSON* root, const gdGaitResult* r, const gdSpatial* sp, const char* sl_note, int resampled) {
  gdi_json_num(root, "rate_hz", r->rate_hz);
  cJSON_AddBoolToObject(root, "resampled", resampled);
  gdi_json_num(root, "duration_s", (double)r->n / r->rate_hz);
  gdi_json_num(root, "still_s", r->still_s);
  json_sensors(root, r);
  cJSON* ev = cJSON_AddObjectToObject(root, "events");
  for (int side = 0; side < 2; side++) {
    double c[3] = {0, 0, 0};
    for (size_t j = 0; j < r->nev; j++)
      if (r->ev[j].side == side) c[r->ev[j].type]++;
    if (!c[0] && !c[1] && !c[2]) continue;
    cJSON* o = cJSON_AddObjectToObject(ev, gdi_side_name[side]);
    for (int t = 0; t < 3; t++) cJSON_AddNumberToObject(o, gd_events_type_str((gdEventType)t), c[t]);
    if (r->event_segment[side]) cJSON_AddStringToObject(o, "sensor", seg_name[r->event_segment[side]]);
    if (r->toe_off_marker[side]) cJSON_AddStringToObject(o, "toe_offs", gd_gait_toe_off_marker_str(r->toe_off_marker[side]));
  }
  cJSON_AddNumberToObject(root, "strides", (double)r->nst);
  cJSON_AddNumberToObject(root, "bouts", r->nbout);
  cJSON_AddNumberToObject(root, "turn_strides", (double)r->n_turn);
  cJSON_AddNumberToObject(root, "terminal_strides", (double)r->n_terminal);
  if (sl_note) cJSON_AddStringToObject(root, "stride_length_note", sl_note);
  return json_parameters(root, r, sp);
}

gdStatus gd_gait_summary_write(const char* path, const char* input, const char* input_note, const gdGaitResult* r,
                               const gdSpatial* sp, const char* stride_length_note, int resampled, char* err,
                               size_t err_sz) {
  GD_RETURN_IF(!path || !input || !r, GD_ERR_ARG, err, err_sz, "gait summary: no path, input or result");
  cJSON* root = cJSON_CreateObject();
  if (!root) return GD_ERR_NOMEM;
  cJSON_AddStringToObject(root, "input", input);
  if (input_note && input_note[0]) cJSON_AddStringToObject(root, "input_note", input_note);
  gdStatus st = gdi_json_gait(root, r, sp, stride_length_note, resampled);
  if (st == GD_OK) st = gdi_json_write(path, root, err, err_sz);
  cJSON_Delete(root);
  return st;
}
