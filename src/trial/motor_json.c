/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: motor + gearbox description in JSON (cJSON), see
 * include/gaitdyn/trial/actuator.h. Every error names the file and the key, or the
 * line and column of a syntax error. cJSON allocates through gdi_malloc. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <cJSON.h>

#include "gaitdyn/trial/actuator.h"
#include "core/internal.h"
#include "io/io_internal.h"

#define GD_RPM (2.0 * GD_PI / 60.0) /* rad/s per rev/min */
#define MAX_FILE_BYTES ((size_t)1 << 20)

static int alloc_failed = 0;

static void* hook_malloc(size_t n) {
  void* p = gdi_malloc(n);
  if (!p) alloc_failed = 1;
  return p;
}

/* line and column (1-based) of byte pos of text */
static void line_col(const char* text, size_t pos, long* line, long* col) {
  *line = 1;
  *col = 1;
  for (size_t i = 0; i < pos && text[i]; i++) {
    if (text[i] == '\n') {
      (*line)++;
      *col = 1;
    } else {
      (*col)++;
    }
  }
}

static const char* const motor_keys[] = {
    "name",           "comment",    "continuous_torque_Nm", "peak_torque_Nm",
    "stall_torque_Nm", "no_load_speed_rpm", "no_load_speed_rad_s", "gear_ratio",
    "efficiency",     NULL};

/* a positive number under key; *present (nullable) tells whether it exists */
static gdStatus number(const cJSON* o, const char* key, int required, double* out, int* present,
                       const char* what, char* err, size_t err_sz) {
  const cJSON* it = cJSON_GetObjectItemCaseSensitive(o, key);
  if (present) *present = it != NULL;
  if (!it) {
    GD_RETURN_IF(required, GD_ERR_FORMAT, err, err_sz, "%s: key \"%s\": missing (expected a number)",
                 what, key);
    return GD_OK;
  }
  GD_RETURN_IF(!cJSON_IsNumber(it) || !isfinite(it->valuedouble), GD_ERR_FORMAT, err, err_sz,
               "%s: key \"%s\": expected a number", what, key);
  *out = it->valuedouble;
  return GD_OK;
}

static gdStatus from_root(gdMotor* m, const cJSON* root, const char* what, char* err,
                          size_t err_sz) {
  GD_RETURN_IF(!cJSON_IsObject(root), GD_ERR_FORMAT, err, err_sz,
               "%s: expected a JSON object at the top level", what);
  /* every key must be known: a typo must not pass silently */
  for (const cJSON* it = root->child; it; it = it->next) {
    int ok = 0;
    for (const char* const* k = motor_keys; *k; k++)
      if (it->string && !strcmp(it->string, *k)) ok = 1;
    GD_RETURN_IF(!ok, GD_ERR_FORMAT, err, err_sz,
                 "%s: key \"%s\": unknown (known: name, continuous_torque_Nm, peak_torque_Nm, "
                 "stall_torque_Nm, no_load_speed_rpm | no_load_speed_rad_s, gear_ratio, efficiency)",
                 what, it->string ? it->string : "");
    /* a key given twice is ambiguous (cJSON would silently take the first) */
    for (const cJSON* p = root->child; p != it; p = p->next)
      GD_RETURN_IF(!strcmp(p->string, it->string), GD_ERR_FORMAT, err, err_sz,
                   "%s: key \"%s\": given twice", what, it->string);
  }
  memset(m, 0, sizeof *m);
  const cJSON* name = cJSON_GetObjectItemCaseSensitive(root, "name");
  if (name) {
    GD_RETURN_IF(!cJSON_IsString(name), GD_ERR_FORMAT, err, err_sz,
                 "%s: key \"name\": expected a string", what);
    snprintf(m->name, sizeof m->name, "%s", name->valuestring);
  }
  GD_TRY(number(root, "continuous_torque_Nm", 1, &m->continuous_torque, NULL, what, err, err_sz));
  GD_TRY(number(root, "peak_torque_Nm", 1, &m->peak_torque, NULL, what, err, err_sz));
  GD_TRY(number(root, "stall_torque_Nm", 0, &m->stall_torque, NULL, what, err, err_sz));
  GD_TRY(number(root, "gear_ratio", 1, &m->ratio, NULL, what, err, err_sz));
  GD_TRY(number(root, "efficiency", 1, &m->efficiency, NULL, what, err, err_sz));
  /* no-load speed in rev/min or rad/s, exactly one of them */
  int has_rpm = 0, has_rad = 0;
  double rpm = 0, rad = 0;
  GD_TRY(number(root, "no_load_speed_rpm", 0, &rpm, &has_rpm, what, err, err_sz));
  GD_TRY(number(root, "no_load_speed_rad_s", 0, &rad, &has_rad, what, err, err_sz));
  GD_RETURN_IF(has_rpm == has_rad, GD_ERR_FORMAT, err, err_sz,
               "%s: key \"no_load_speed_rpm\" or \"no_load_speed_rad_s\": give exactly one", what);
  m->no_load_speed = has_rpm ? rpm * GD_RPM : rad;
  /* ranges, with the key named */
#define GD_KEYCHECK(cond, key, text) \
  GD_RETURN_IF(!(cond), GD_ERR_FORMAT, err, err_sz, "%s: key \"%s\": %s", what, key, text)
  GD_KEYCHECK(m->continuous_torque > 0, "continuous_torque_Nm", "expected a positive number");
  GD_KEYCHECK(m->peak_torque > 0, "peak_torque_Nm", "expected a positive number");
  GD_KEYCHECK(m->peak_torque >= m->continuous_torque, "peak_torque_Nm",
              "expected at least continuous_torque_Nm");
  GD_KEYCHECK(m->stall_torque >= 0, "stall_torque_Nm", "expected a number >= 0 (0 = peak torque)");
  GD_KEYCHECK(m->no_load_speed > 0, has_rpm ? "no_load_speed_rpm" : "no_load_speed_rad_s",
              "expected a positive number");
  GD_KEYCHECK(m->ratio > 0, "gear_ratio", "expected a positive number");
  GD_KEYCHECK(m->efficiency > 0 && m->efficiency <= 1, "efficiency", "expected a number in (0, 1]");
#undef GD_KEYCHECK
  return GD_OK;
}

gdStatus gd_motor_json_parse(gdMotor* m, const char* text, size_t len, const char* what, char* err,
                             size_t err_sz) {
  GD_RETURN_IF(!m || !text, GD_ERR_ARG, err, err_sz, "motor json: NULL argument");
  if (!what) what = "motor json";
  GD_RETURN_IF(len == 0, GD_ERR_FORMAT, err, err_sz, "%s: empty file (expected a JSON object)", what);
  /* parse, locating a syntax error by line and column */
  cJSON_Hooks h = {hook_malloc, gdi_free};
  alloc_failed = 0;
  cJSON_InitHooks(&h);
  const char* end = NULL;
  cJSON* root = cJSON_ParseWithLengthOpts(text, len, &end, 0);
  if (!root) {
    cJSON_InitHooks(NULL);
    GD_RETURN_IF(alloc_failed, GD_ERR_NOMEM, err, err_sz, "%s: out of memory", what);
    size_t pos = end && end >= text && end <= text + len ? (size_t)(end - text) : 0;
    long line, col;
    line_col(text, pos, &line, &col);
    return gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld:%ld: JSON syntax error (or truncated file)",
                    what, line, col);
  }
  gdMotor tmp;
  gdStatus st = from_root(&tmp, root, what, err, err_sz);
  cJSON_Delete(root);
  cJSON_InitHooks(NULL);
  if (st == GD_OK) *m = tmp;
  return st;
}

gdStatus gd_motor_json_load(gdMotor* m, const char* path, char* err, size_t err_sz) {
  GD_RETURN_IF(!m || !path, GD_ERR_ARG, err, err_sz, "motor json: NULL argument");
  char* buf;
  size_t n;
  GD_TRY(gdi_read_file(path, MAX_FILE_BYTES, "motor", &buf, &n, err, err_sz));
  gdStatus st = gd_motor_json_parse(m, buf, n, path, err, err_sz);
  gdi_free(buf);
  return st;
}
