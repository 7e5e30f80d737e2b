/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: a sensor map from JSON (cJSON), include/gaitdyn/io/sensor_map.h.
 * Every key is checked (type, range, unknown keys refused); a map is either
 * read whole or refused with a message naming the file and the key. */
#include <cjson/cJSON.h>
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/core/types.h"
#include "gaitdyn/io/sensor_map.h"
#include "core/internal.h"
#include "io/io_internal.h"

#define MAP_MAX_BYTES (1u << 20)

/* a string value into dst (GD_MAP_NAME bytes) */
static gdStatus copy_name(char* dst, const cJSON* v, const char* name, const char* key, char* err, size_t err_sz) {
  GD_RETURN_IF(!cJSON_IsString(v), GD_ERR_FORMAT, err, err_sz, "%s: %s: expected a string (a column name)", name,
               key);
  GD_RETURN_IF(strlen(v->valuestring) >= GD_MAP_NAME, GD_ERR_FORMAT, err, err_sz,
               "%s: %s: name longer than %d characters", name, key, GD_MAP_NAME - 1);
  snprintf(dst, GD_MAP_NAME, "%s", v->valuestring);
  return GD_OK;
}

/* the factor of a unit name among names[i] -> factors[i] */
static gdStatus unit_factor(const cJSON* v, const char* const* names, const double* factors, size_t n,
                            const char* expected, double* f, const char* name, const char* key, char* err,
                            size_t err_sz) {
  GD_RETURN_IF(!cJSON_IsString(v), GD_ERR_FORMAT, err, err_sz, "%s: %s: expected a unit (%s)", name, key,
               expected);
  for (size_t i = 0; i < n; i++)
    if (!strcmp(v->valuestring, names[i])) {
      *f = factors[i];
      return GD_OK;
    }
  return gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: %s: unknown unit '%s' (expected %s)", name, key, v->valuestring,
                  expected);
}

/* a finite number > 0 */
static gdStatus positive(const cJSON* v, double* x, const char* name, const char* key, char* err, size_t err_sz) {
  GD_RETURN_IF(!cJSON_IsNumber(v) || !isfinite(v->valuedouble) || !(v->valuedouble > 0), GD_ERR_FORMAT, err,
               err_sz, "%s: %s: expected a number > 0", name, key);
  *x = v->valuedouble;
  return GD_OK;
}

/* "gyr"/"acc": an array of 1-3 names (null or "" for an absent axis) */
static gdStatus axes(char dst[3][GD_MAP_NAME], const cJSON* v, const char* name, const char* key, char* err,
                     size_t err_sz) {
  int n = cJSON_IsArray(v) ? cJSON_GetArraySize(v) : -1;
  GD_RETURN_IF(n < 1 || n > 3, GD_ERR_FORMAT, err, err_sz,
               "%s: %s: expected an array of 1-3 column names (axes x, y, z)", name, key);
  for (int k = 0; k < n; k++) {
    const cJSON* c = cJSON_GetArrayItem(v, k);
    if (cJSON_IsNull(c)) continue;
    GD_TRY(copy_name(dst[k], c, name, key, err, err_sz));
  }
  return GD_OK;
}

static const char* const gyr_units[] = {"dps", "deg_s", "rad_s"};
static const double gyr_f[] = {GD_PI / 180.0, GD_PI / 180.0, 1.0};
static const char* const acc_units[] = {"g", "m_s2"};
static const double acc_f[] = {9.80665, 1.0};
static const char* const time_units[] = {"s", "ms", "us"};
static const double time_f[] = {1.0, 1e-3, 1e-6};

/* "device_id": 1-16 hex digits (Xsens DeviceIds are 8, e.g. 00B421AF) */
static gdStatus device_id(char* dst, const cJSON* v, const char* name, const char* key, char* err, size_t err_sz) {
  size_t n = cJSON_IsString(v) ? strlen(v->valuestring) : 0;
  int hex = n >= 1 && n <= 16;
  for (size_t i = 0; hex && i < n; i++) hex = isxdigit((unsigned char)v->valuestring[i]) != 0;
  GD_RETURN_IF(!hex, GD_ERR_FORMAT, err, err_sz, "%s: %s: expected a device ID of 1-16 hex digits (e.g. \"00B421AF\")",
               name, key);
  snprintf(dst, GD_MAP_NAME, "%s", v->valuestring);
  return GD_OK;
}

/* an Xsens sensor: found by exactly one of file and device_id; the export's
 * own gyroscope columns in rad/s unless the map names others */
static gdStatus xsens_sensor(gdSensorMapEntry* e, double* gu, double* au, const char* name, char* err,
                             size_t err_sz) {
  GD_RETURN_IF(!e->file[0] == !e->device_id[0], GD_ERR_FORMAT, err, err_sz,
               "%s: sensors.%s: give one of \"file\" and \"device_id\" (format xsens)", name, e->sensor);
  if (!e->gyr[0][0] && !e->gyr[1][0] && !e->gyr[2][0])
    for (int k = 0; k < 3; k++) snprintf(e->gyr[k], GD_MAP_NAME, "Gyr_%c", 'X' + k);
  if (isnan(*gu)) *gu = 1.0; /* MT Manager exports rad/s */
  if (isnan(*au)) *au = 1.0; /* and m/s^2 */
  return GD_OK;
}

/* one sensor object (xsens: the map's format is GD_MAP_FORMAT_XSENS) */
static gdStatus sensor(gdSensorMapEntry* e, const cJSON* o, int xsens, const char* name, char* err, size_t err_sz) {
  char key[GD_MAP_NAME + 32];
  GD_RETURN_IF(!cJSON_IsObject(o), GD_ERR_FORMAT, err, err_sz, "%s: sensors.%s: expected an object", name,
               e->sensor);
  double gs = 1.0, as = 1.0, gu = NAN, au = NAN;
  for (const cJSON* c = o->child; c; c = c->next) {
    snprintf(key, sizeof key, "sensors.%s.%s", e->sensor, c->string);
    if (xsens && !strcmp(c->string, "file")) GD_TRY(copy_name(e->file, c, name, key, err, err_sz));
    else if (xsens && !strcmp(c->string, "device_id")) GD_TRY(device_id(e->device_id, c, name, key, err, err_sz));
    else if (!strcmp(c->string, "gyr")) GD_TRY(axes(e->gyr, c, name, key, err, err_sz));
    else if (!strcmp(c->string, "acc")) GD_TRY(axes(e->acc, c, name, key, err, err_sz));
    else if (!strcmp(c->string, "gyr_scale")) GD_TRY(positive(c, &gs, name, key, err, err_sz));
    else if (!strcmp(c->string, "acc_scale")) GD_TRY(positive(c, &as, name, key, err, err_sz));
    else if (!strcmp(c->string, "gyr_unit"))
      GD_TRY(unit_factor(c, gyr_units, gyr_f, 3, "dps or rad_s", &gu, name, key, err, err_sz));
    else if (!strcmp(c->string, "acc_unit"))
      GD_TRY(unit_factor(c, acc_units, acc_f, 2, "g or m_s2", &au, name, key, err, err_sz));
    else
      return gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: %s: unknown key (expected %sgyr, gyr_unit, gyr_scale, acc, "
                      "acc_unit, acc_scale)", name, key, xsens ? "file or device_id, " : "");
  }
  if (xsens) GD_TRY(xsens_sensor(e, &gu, &au, name, err, err_sz));
  int ng = !!e->gyr[0][0] + !!e->gyr[1][0] + !!e->gyr[2][0];
  int na = !!e->acc[0][0] + !!e->acc[1][0] + !!e->acc[2][0];
  GD_RETURN_IF(!ng, GD_ERR_FORMAT, err, err_sz, "%s: sensors.%s: no gyroscope column (\"gyr\": [x, y, z])", name,
               e->sensor);
  GD_RETURN_IF(isnan(gu), GD_ERR_FORMAT, err, err_sz, "%s: sensors.%s: no gyr_unit (dps or rad_s)", name,
               e->sensor);
  GD_RETURN_IF(na && isnan(au), GD_ERR_FORMAT, err, err_sz, "%s: sensors.%s: no acc_unit (g or m_s2)", name,
               e->sensor);
  e->gyr_to_rad_s = gs * gu;
  e->acc_to_m_s2 = na ? as * au : 0.0;
  return GD_OK;
}

/* "time.column": a name, or an array of 1..GD_MAP_MAX_CLOCKS different names
 * (the first in m->time, the others in m->time_alt) */
static gdStatus clocks(gdSensorMap* m, const cJSON* v, const char* name, char* err, size_t err_sz) {
  m->ntime_alt = 0;
  if (!cJSON_IsArray(v)) return copy_name(m->time, v, name, "time.column", err, err_sz);
  int n = cJSON_GetArraySize(v);
  GD_RETURN_IF(n < 1 || n > GD_MAP_MAX_CLOCKS, GD_ERR_FORMAT, err, err_sz,
               "%s: time.column: expected a column name or an array of 1-%d names (clocks to try in order)", name,
               GD_MAP_MAX_CLOCKS);
  for (int k = 0; k < n; k++) {
    char* dst = k ? m->time_alt[k - 1] : m->time;
    GD_TRY(copy_name(dst, cJSON_GetArrayItem(v, k), name, "time.column", err, err_sz));
    GD_RETURN_IF(!dst[0], GD_ERR_FORMAT, err, err_sz, "%s: time.column: name %d is empty", name, k + 1);
    for (int j = 0; j < k; j++)
      GD_RETURN_IF(!strcmp(dst, j ? m->time_alt[j - 1] : m->time), GD_ERR_FORMAT, err, err_sz,
                   "%s: time.column: '%s' is given twice", name, dst);
  }
  m->ntime_alt = (size_t)n - 1;
  return GD_OK;
}

/* the "time" object */
static gdStatus time_key(gdSensorMap* m, const cJSON* o, const char* name, char* err, size_t err_sz) {
  if (cJSON_IsNull(o)) return GD_OK;
  GD_RETURN_IF(!cJSON_IsObject(o), GD_ERR_FORMAT, err, err_sz,
               "%s: time: expected {\"column\": NAME or [NAME, ...], \"unit\": s|ms|us} or null", name);
  double f = NAN;
  for (const cJSON* c = o->child; c; c = c->next) {
    if (!strcmp(c->string, "column")) GD_TRY(clocks(m, c, name, err, err_sz));
    else if (!strcmp(c->string, "unit"))
      GD_TRY(unit_factor(c, time_units, time_f, 3, "s, ms or us", &f, name, "time.unit", err, err_sz));
    else
      return gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: time.%s: unknown key (expected column, unit)", name,
                      c->string);
  }
  GD_RETURN_IF(!m->time[0] || isnan(f), GD_ERR_FORMAT, err, err_sz, "%s: time: needs both column and unit", name);
  m->time_to_s = f;
  return GD_OK;
}

/* "format": "csv" (default) or "xsens" */
static gdStatus format_key(gdSensorMap* m, const cJSON* root, const char* name, char* err, size_t err_sz) {
  const cJSON* f = cJSON_GetObjectItemCaseSensitive(root, "format");
  if (!f) return GD_OK;
  GD_RETURN_IF(!cJSON_IsString(f) || (strcmp(f->valuestring, "csv") && strcmp(f->valuestring, "xsens")),
               GD_ERR_FORMAT, err, err_sz, "%s: format: expected \"csv\" or \"xsens\"", name);
  m->format = strcmp(f->valuestring, "xsens") ? GD_MAP_FORMAT_CSV : GD_MAP_FORMAT_XSENS;
  return GD_OK;
}

static gdStatus parse_root(gdSensorMap* m, const cJSON* root, const char* name, char* err, size_t err_sz) {
  GD_RETURN_IF(!cJSON_IsObject(root), GD_ERR_FORMAT, err, err_sz, "%s: expected a JSON object", name);
  GD_TRY(format_key(m, root, name, err, err_sz));
  int xsens = m->format == GD_MAP_FORMAT_XSENS;
  const cJSON* sensors = NULL;
  for (const cJSON* c = root->child; c; c = c->next) {
    GD_RETURN_IF(xsens && (!strcmp(c->string, "time") || !strcmp(c->string, "header_rows")), GD_ERR_FORMAT, err,
                 err_sz, "%s: %s: not with format xsens (the exports' own SampleTimeFine or PacketCounter is the "
                 "clock)", name, c->string);
    if (!strcmp(c->string, "sensors")) sensors = c;
    else if (!strcmp(c->string, "format")) continue; /* read first */
    else if (!strcmp(c->string, "time")) GD_TRY(time_key(m, c, name, err, err_sz));
    else if (!strcmp(c->string, "header_rows")) {
      /* range first: converting a double outside int's range is undefined */
      GD_RETURN_IF(!cJSON_IsNumber(c) || !(c->valuedouble >= 1 && c->valuedouble <= 8) ||
                       c->valuedouble != floor(c->valuedouble),
                   GD_ERR_FORMAT, err, err_sz, "%s: header_rows: expected an integer 1-8", name);
      m->header_rows = (int)c->valuedouble;
    } else if (!strcmp(c->string, "rate_hz")) {
      GD_TRY(positive(c, &m->rate_hz, name, "rate_hz", err, err_sz));
    } else if (!strcmp(c->string, "comment")) {
      continue; /* free text for the reader of the map */
    } else
      return gdi_errf(err, err_sz, GD_ERR_FORMAT,
                      "%s: %s: unknown key (expected sensors, format, time, rate_hz, header_rows, comment)", name, c->string);
  }
  GD_RETURN_IF(!cJSON_IsObject(sensors) || !sensors->child, GD_ERR_FORMAT, err, err_sz,
               "%s: sensors: expected an object of one or more sensors (\"left_shank\": {...})", name);
  for (const cJSON* c = sensors->child; c; c = c->next) {
    GD_RETURN_IF(m->nsensors == GD_MAP_MAX_SENSORS, GD_ERR_FORMAT, err, err_sz, "%s: sensors: more than %d",
                 name, GD_MAP_MAX_SENSORS);
    gdSensorMapEntry* e = &m->sensor[m->nsensors++];
    GD_RETURN_IF(strlen(c->string) >= GD_MAP_NAME, GD_ERR_FORMAT, err, err_sz,
                 "%s: sensors: name longer than %d characters", name, GD_MAP_NAME - 1);
    snprintf(e->sensor, sizeof e->sensor, "%s", c->string);
    GD_TRY(sensor(e, c, xsens, name, err, err_sz));
  }
  return GD_OK;
}

gdStatus gd_sensor_map_parse(const char* text, size_t len, const char* name, gdSensorMap* m, char* err,
                             size_t err_sz) {
  GD_RETURN_IF(!text || !m, GD_ERR_ARG, err, err_sz, "sensor map: no text or map");
  if (!name) name = "map";
  memset(m, 0, sizeof *m);
  m->header_rows = 1;
  m->time_to_s = 1.0;
  const char* end = NULL;
  cJSON* root = cJSON_ParseWithLengthOpts(text, len, &end, 0);
  if (!root) {
    long line = 1;
    for (const char* p = text; end && p < end && p < text + len; p++) line += *p == '\n';
    return gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld: not valid JSON", name, line);
  }
  gdStatus st = parse_root(m, root, name, err, err_sz);
  cJSON_Delete(root);
  if (st != GD_OK) memset(m, 0, sizeof *m);
  return st;
}

gdStatus gd_sensor_map_read(const char* path, gdSensorMap* m, char* err, size_t err_sz) {
  GD_RETURN_IF(!path || !m, GD_ERR_ARG, err, err_sz, "sensor map: no path or map");
  char* buf = NULL;
  size_t n = 0;
  GD_TRY(gdi_read_file(path, MAP_MAX_BYTES, "sensor map", &buf, &n, err, err_sz));
  gdStatus st = gd_sensor_map_parse(buf, n, path, m, err, err_sz);
  gdi_free(buf);
  return st;
}
