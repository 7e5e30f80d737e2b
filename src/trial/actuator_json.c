/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: actuator-demand results as JSON (cJSON), see
 * include/gaitdyn/trial/actuator.h. Units are in the key names; non-finite numbers
 * become null. cJSON allocates through gdi_malloc. */
#include <math.h>
#include <stdlib.h>

#include <cJSON.h>

#include "gaitdyn/trial/actuator.h"
#include "core/internal.h"

/* a number, or null when not finite; returns 0 on allocation failure */
static int num(cJSON* o, const char* key, double v) {
  cJSON* it = isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull();
  if (!it) return 0;
  return cJSON_AddItemToObject(o, key, it) ? 1 : (cJSON_Delete(it), 0);
}

static int stat(cJSON* o, const char* key, gdActuatorStat s) {
  cJSON* x = cJSON_AddObjectToObject(o, key);
  return x && num(x, "mean", s.mean) && num(x, "sd", s.sd) && num(x, "max", s.max);
}

static int array(cJSON* o, const char* key, const double* v, int n) {
  cJSON* a = cJSON_AddArrayToObject(o, key);
  if (!a) return 0;
  for (int i = 0; i < n; i++) {
    cJSON* it = isfinite(v[i]) ? cJSON_CreateNumber(v[i]) : cJSON_CreateNull();
    if (!it || !cJSON_AddItemToArray(a, it)) {
      cJSON_Delete(it);
      return 0;
    }
  }
  return 1;
}

static int motor_obj(cJSON* root, const gdMotor* m) {
  if (!m) return cJSON_AddNullToObject(root, "motor") != NULL;
  cJSON* o = cJSON_AddObjectToObject(root, "motor");
  return o && cJSON_AddStringToObject(o, "name", m->name) &&
         num(o, "continuous_torque_Nm", m->continuous_torque) &&
         num(o, "peak_torque_Nm", m->peak_torque) &&
         num(o, "stall_torque_Nm", m->stall_torque > 0 ? m->stall_torque : m->peak_torque) &&
         num(o, "no_load_speed_rad_s", m->no_load_speed) && num(o, "gear_ratio", m->ratio) &&
         num(o, "efficiency", m->efficiency);
}

static int window_obj(cJSON* a, const gdActuatorStride* w) {
  cJSON* o = cJSON_CreateObject();
  if (!o || !cJSON_AddItemToArray(a, o)) {
    cJSON_Delete(o);
    return 0;
  }
  return num(o, "t0_s", w->t0) && num(o, "t1_s", w->t1) &&
         num(o, "peak_torque_Nm", w->peak_torque) && num(o, "rms_torque_Nm", w->rms_torque) &&
         num(o, "peak_power_pos_W", w->peak_power_pos) &&
         num(o, "peak_power_neg_W", w->peak_power_neg) && num(o, "work_pos_J", w->work_pos) &&
         num(o, "work_neg_J", w->work_neg) && num(o, "work_J", w->work) &&
         num(o, "peak_speed_rad_s", w->peak_speed) && num(o, "damper_work_J", w->damper_work) &&
         num(o, "damper_share", w->damper_share) && num(o, "damper_peak_Nm", w->damper_peak);
}

static int check_obj(cJSON* o, const gdActuatorResult* r) {
  if (!r->has_check) return cJSON_AddNullToObject(o, "check") != NULL;
  const gdActuatorCheck* c = &r->check;
  cJSON* x = cJSON_AddObjectToObject(o, "check");
  return x && num(x, "joint_peak_torque_Nm", c->joint_peak_torque) &&
         num(x, "joint_continuous_torque_Nm", c->joint_cont_torque) &&
         num(x, "joint_max_speed_rad_s", c->joint_max_speed) &&
         num(x, "motor_peak_torque_Nm", c->motor_peak_torque) &&
         num(x, "motor_rms_torque_Nm", c->motor_rms_torque) &&
         num(x, "motor_peak_speed_rad_s", c->motor_peak_speed) &&
         num(x, "torque_margin", c->torque_margin) && num(x, "speed_margin", c->speed_margin) &&
         num(x, "rms_margin", c->rms_margin) && num(x, "envelope_margin", c->envelope_margin) &&
         num(x, "worst_time_s", c->t_worst) && cJSON_AddBoolToObject(x, "pass", c->pass);
}

static int trial_obj(cJSON* a, const gdActuatorResult* r) {
  cJSON* o = cJSON_CreateObject();
  if (!o || !cJSON_AddItemToArray(a, o)) {
    cJSON_Delete(o);
    return 0;
  }
  if (!cJSON_AddStringToObject(o, "label", r->label) || !num(o, "speed_m_s", r->speed) ||
      !cJSON_AddStringToObject(o, "window", gd_actuator_window_str(r->window)) ||
      !num(o, "n_windows", (double)r->n_windows) ||
      !cJSON_AddBoolToObject(o, "has_damper", r->has_damper))
    return 0;
  cJSON* ws = cJSON_AddArrayToObject(o, "windows");
  if (!ws) return 0;
  for (size_t k = 0; k < r->n_windows; k++)
    if (!window_obj(ws, &r->win[k])) return 0;
  cJSON* s = cJSON_AddObjectToObject(o, "summary");
  if (!s || !stat(s, "peak_torque_Nm", r->peak_torque) || !stat(s, "rms_torque_Nm", r->rms_torque) ||
      !stat(s, "peak_power_pos_W", r->peak_power_pos) ||
      !stat(s, "peak_power_neg_W", r->peak_power_neg) || !stat(s, "work_pos_J", r->work_pos) ||
      !stat(s, "work_neg_J", r->work_neg) || !stat(s, "work_J", r->work) ||
      !stat(s, "peak_speed_rad_s", r->peak_speed) || !stat(s, "damper_share", r->damper_share))
    return 0;
  if (!check_obj(o, r)) return 0;
  /* the torque-speed operating points (every sample inside a window) */
  cJSON* op = cJSON_AddObjectToObject(o, "operating_points");
  if (!op || !array(op, "speed_rad_s", r->op_speed, (int)r->n_points) ||
      !array(op, "torque_Nm", r->op_torque, (int)r->n_points) || !array(op, "power_W", r->op_power, (int)r->n_points))
    return 0;
  cJSON* cy = cJSON_AddObjectToObject(o, "cycle");
  if (!cy) return 0;
  double pct[101];
  for (int i = 0; i < r->n_cycle && i < 101; i++) pct[i] = 100.0 * i / (r->n_cycle - 1);
  return array(cy, "gait_cycle_pct", pct, r->n_cycle) &&
         array(cy, "torque_mean_Nm", r->cycle_torque, r->n_cycle) &&
         array(cy, "torque_sd_Nm", r->cycle_torque_sd, r->n_cycle) &&
         array(cy, "speed_mean_rad_s", r->cycle_speed, r->n_cycle);
}

gdStatus gd_actuator_json(char** text, const char* joint, const gdActuatorResult* const* res,
                          size_t n, const gdMotor* motor, char* err, size_t err_sz) {
  GD_RETURN_IF(!text || (n && !res) || !joint, GD_ERR_ARG, err, err_sz, "actuator json: NULL argument");
  *text = NULL;
  for (size_t i = 0; i < n; i++)
    GD_RETURN_IF(!res[i] || res[i]->n_cycle > 101, GD_ERR_ARG, err, err_sz,
                 "actuator json: result %zu missing or malformed", i);
  cJSON_Hooks h = {gdi_malloc, gdi_free};
  cJSON_InitHooks(&h);
  cJSON* root = cJSON_CreateObject();
  int ok = root && cJSON_AddStringToObject(root, "joint", joint) && motor_obj(root, motor);
  cJSON* trials = ok ? cJSON_AddArrayToObject(root, "trials") : NULL;
  ok = ok && trials;
  for (size_t i = 0; ok && i < n; i++) ok = trial_obj(trials, res[i]);
  char* out = ok ? cJSON_Print(root) : NULL;
  cJSON_Delete(root);
  cJSON_InitHooks(NULL);
  GD_RETURN_IF(!out, GD_ERR_NOMEM, err, err_sz, "actuator json: out of memory");
  *text = out;
  return GD_OK;
}

void gd_actuator_json_free(char* text) { gdi_free(text); }
