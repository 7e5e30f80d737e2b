/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: controller settings from JSON (cJSON), include/gaitdyn/core/control.h.
 *
 * Every key carries its unit in its name: angles in degrees ("_deg"), all
 * else SI ("_s", "_hz", "_Nm_per_rad", ...); values are converted to the SI
 * fields of gdCtrlSettings here, the one place. Keys absent keep the value
 * the caller passed in (usually gd_ctrl_default_settings). Unknown keys,
 * wrong types and out-of-range values are errors naming the file and key.
 * docs/controller.md lists every key. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/core/control.h"
#include "gaitdyn/io/controller_json.h"
#include "core/internal.h"
#include "io/io_internal.h"


/* how a key maps to a field */
typedef enum kind { K_REAL, K_ANGLE } kind;

typedef struct keyspec {
  const char* key;   /* JSON key */
  size_t off;        /* offset of the gdReal field */
  kind k;            /* K_ANGLE: degrees in the file */
  double lo;         /* smallest accepted value (file units) */
  int lo_open;       /* 1: value must be > lo */
  double hi;         /* largest accepted value (file units) */
} keyspec;

#define F(field) offsetof(gdCtrlSettings, field)
#define BIG 1e12

/* top-level numeric keys */
static const keyspec top_keys[] = {
    {"sample_rate_hz", F(sample_rate), K_REAL, 0, 1, 1e6},
    {"thigh_length_m", F(thigh_length), K_REAL, 0, 1, 2},
    {"shank_length_m", F(shank_length), K_REAL, 0, 1, 2},
    {"body_weight_N", F(body_weight), K_REAL, 0, 1, 1e5},
    {"contact_load_bw", F(contact_load), K_REAL, 0, 0, 10},
    {"unload_load_bw", F(unload_load), K_REAL, 0, 0, 10},
    {"rate_filter_per_s", F(rate_filter), K_REAL, 0, 0, 1e6},
    {"alpha0_deg", F(alpha0), K_ANGLE, 0, 1, 180},
    {"c_d_deg_per_m", F(c_d), K_ANGLE, -BIG, 0, BIG},
    {"c_v_deg_s_per_m", F(c_v), K_ANGLE, -BIG, 0, BIG},
    {"dalpha_thr_deg", F(dalpha_thr), K_ANGLE, 0, 0, 90},
    {"clearance_ratio", F(clearance_ratio), K_REAL, 0, 1, 1},
    {"k_flex_Nms_per_rad", F(k_flex), K_REAL, 0, 0, BIG},
    {"passive_time_s", F(passive_time), K_REAL, 0, 0, 10},
    {"passive_rate_min_rad_s", F(passive_rate_min), K_REAL, -BIG, 0, BIG},
    {"alpha_extend_deg", F(alpha_extend), K_ANGLE, 0, 1, 180},
    {"k_extend_Nm_per_rad", F(k_extend), K_REAL, 0, 0, BIG},
    {"b_extend_Nms_per_rad", F(b_extend), K_REAL, 0, 0, BIG},
    {"theta_extend_deg", F(theta_extend), K_ANGLE, -28, 0, 143},
    {"rate_delay_s", F(rate_delay), K_REAL, 0, 0, 10},
    {"k_h1_Nms_per_rad", F(k_h1), K_REAL, 0, 0, BIG},
    {"k_h2", F(k_h2), K_REAL, 0, 0, BIG},
    {"k_stop_Nm_per_rad", F(k_stop), K_REAL, 0, 0, BIG},
    {"dalpha_max_rad_s", F(dalpha_max), K_REAL, 0, 1, BIG},
    {"k_ext_Nm_per_m", F(k_ext), K_REAL, 0, 0, BIG},
    {"hip_kp_Nm_per_rad", F(hip_kp), K_REAL, 0, 0, BIG},
    {"hip_kd_Nms_per_rad", F(hip_kd), K_REAL, 0, 0, BIG},
};

/* keys of "pd" */
static const keyspec pd_keys[] = {
    {"kp_Nm_per_rad", offsetof(gdPdTrackSettings, kp), K_REAL, 0, 0, BIG},
    {"kd_Nms_per_rad", offsetof(gdPdTrackSettings, kd), K_REAL, 0, 0, BIG},
    {"torque_max_Nm", offsetof(gdPdTrackSettings, torque_max), K_REAL, 0, 0, BIG},
    {"rate_max_Nm_per_s", offsetof(gdPdTrackSettings, rate_max), K_REAL, 0, 0, BIG},
};

/* keys of an impedance joint */
static const keyspec joint_keys[] = {
    {"k_Nm_per_rad", offsetof(gdImpJoint, k), K_REAL, 0, 0, BIG},
    {"b_Nms_per_rad", offsetof(gdImpJoint, b), K_REAL, 0, 0, BIG},
    {"theta_e_deg", offsetof(gdImpJoint, theta_e), K_ANGLE, -360, 0, 360},
    {"k3_Nm_per_rad3", offsetof(gdImpJoint, k3), K_REAL, 0, 0, BIG},
    {"theta_c_deg", offsetof(gdImpJoint, theta_c), K_ANGLE, -360, 0, 360},
    {"spring_below_deg", offsetof(gdImpJoint, spring_below), K_ANGLE, -360, 0, 360},
};

/* guard signals with their file units: factor to SI */
static const struct {
  const char* name;
  int signal;
  double factor;
} signals[] = {
    {"knee_angle_deg", GD_SIG_KNEE_ANGLE, GD_DEG}, {"knee_angle_rad", GD_SIG_KNEE_ANGLE, 1},
    {"knee_rate_deg_s", GD_SIG_KNEE_RATE, GD_DEG}, {"knee_rate_rad_s", GD_SIG_KNEE_RATE, 1},
    {"ankle_angle_deg", GD_SIG_ANKLE_ANGLE, GD_DEG}, {"ankle_angle_rad", GD_SIG_ANKLE_ANGLE, 1},
    {"ankle_rate_deg_s", GD_SIG_ANKLE_RATE, GD_DEG}, {"ankle_rate_rad_s", GD_SIG_ANKLE_RATE, 1},
    {"load_bw", GD_SIG_LOAD, 1}, {"time_s", GD_SIG_TIME, 1},
};
#define NSIGNALS (sizeof signals / sizeof signals[0])

#define NKEYS(a) (sizeof(a) / sizeof((a)[0]))

/* ------------------------------------------------------------------------ */
/* helpers                                                                  */

/* one numeric key into its field; path names the key in messages */
static gdStatus set_number(void* base, const keyspec* ks, const cJSON* v, const char* name,
                           const char* path, char* err, size_t err_sz) {
  if (!cJSON_IsNumber(v))
    return gdi_errf(err, err_sz, GD_ERR_ARG, "%s: key '%s': expected a number", name, path);
  const double x = v->valuedouble;
  const int low = ks->lo_open ? !(x > ks->lo) : !(x >= ks->lo);
  if (!isfinite(x) || low || x > ks->hi) {
    char hi[48] = "";
    if (ks->hi < BIG) snprintf(hi, sizeof hi, " and <= %g", ks->hi);
    if (ks->lo <= -BIG)
      return gdi_errf(err, err_sz, GD_ERR_ARG, "%s: key '%s': expected a finite number", name, path);
    return gdi_errf(err, err_sz, GD_ERR_ARG, "%s: key '%s': %g is out of range, expected %s %g%s",
                    name, path, x, ks->lo_open ? ">" : ">=", ks->lo, hi);
  }
  *(gdReal*)((char*)base + ks->off) = (gdReal)(ks->k == K_ANGLE ? x * GD_DEG : x);
  return GD_OK;
}

/* every member of obj must be in keys (or in extra, handled by the caller) */
static gdStatus set_object(void* base, const keyspec* keys, size_t nkeys, const cJSON* obj,
                           const char* const* extra, const char* name, const char* prefix,
                           char* err, size_t err_sz) {
  if (!cJSON_IsObject(obj))
    return gdi_errf(err, err_sz, GD_ERR_ARG, "%s: key '%s': expected an object", name,
                    prefix[0] ? prefix : "(top level)");
  for (const cJSON* it = obj->child; it; it = it->next) {
    char path[160];
    snprintf(path, sizeof path, "%s%s%s", prefix, prefix[0] ? "." : "", it->string);
    /* a key given twice is ambiguous (the later one would silently win) */
    for (const cJSON* p = obj->child; p != it; p = p->next)
      if (p->string && it->string && !strcmp(p->string, it->string))
        return gdi_errf(err, err_sz, GD_ERR_ARG, "%s: key '%s' given twice", name, path);
    size_t i = 0;
    while (i < nkeys && strcmp(keys[i].key, it->string)) i++;
    if (i < nkeys) {
      GD_TRY(set_number(base, &keys[i], it, name, path, err, err_sz));
      continue;
    }
    int known = 0;
    for (const char* const* e = extra; e && *e; e++) known |= !strcmp(*e, it->string);
    if (!known)
      return gdi_errf(err, err_sz, GD_ERR_ARG, "%s: unknown key '%s' (docs/controller.md lists the keys)",
                      name, path);
  }
  return GD_OK;
}

/* an impedance parameter set name */
static int set_by_name(const char* s, gdImpSettings* out) {
  if (!strcmp(s, "A") || !strcmp(s, "a")) {
    *out = gd_imp_set_a;
    return 1;
  }
  if (!strcmp(s, "B") || !strcmp(s, "b")) {
    *out = gd_imp_set_b;
    return 1;
  }
  return 0;
}

/* one impedance state: knee, ankle, exit */
static gdStatus set_imp_state(gdImpState* st, const cJSON* obj, int idx, const char* name,
                              char* err, size_t err_sz) {
  char prefix[64];
  snprintf(prefix, sizeof prefix, "impedance.states[%d]", idx);
  static const char* const extra[] = {"knee", "ankle", "exit", "name", NULL};
  GD_TRY(set_object(st, NULL, 0, obj, extra, name, prefix, err, err_sz));
  static const char* const jextra[] = {"cubic_below", NULL};
  const char* jn[2] = {"knee", "ankle"};
  gdImpJoint* js[2] = {&st->knee, &st->ankle};
  for (int j = 0; j < 2; j++) {
    const cJSON* o = cJSON_GetObjectItemCaseSensitive(obj, jn[j]);
    if (!o) continue;
    char p[96];
    snprintf(p, sizeof p, "%s.%s", prefix, jn[j]);
    GD_TRY(set_object(js[j], joint_keys, NKEYS(joint_keys), o, jextra, name, p, err, err_sz));
    const cJSON* cb = cJSON_GetObjectItemCaseSensitive(o, "cubic_below");
    if (cb) {
      if (!cJSON_IsBool(cb))
        return gdi_errf(err, err_sz, GD_ERR_ARG, "%s: key '%s.cubic_below': expected true or false",
                        name, p);
      js[j]->cubic_below = cJSON_IsTrue(cb);
    }
  }
  const cJSON* ex = cJSON_GetObjectItemCaseSensitive(obj, "exit");
  if (!ex) return GD_OK;
  char p[96];
  snprintf(p, sizeof p, "%s.exit", prefix);
  static const char* const eextra[] = {"any", "conditions", NULL};
  GD_TRY(set_object(st, NULL, 0, ex, eextra, name, p, err, err_sz));
  const cJSON* any = cJSON_GetObjectItemCaseSensitive(ex, "any");
  if (any) {
    if (!cJSON_IsBool(any))
      return gdi_errf(err, err_sz, GD_ERR_ARG, "%s: key '%s.any': expected true or false", name, p);
    st->any = cJSON_IsTrue(any);
  }
  const cJSON* conds = cJSON_GetObjectItemCaseSensitive(ex, "conditions");
  if (!conds) return GD_OK;
  const int n = cJSON_GetArraySize(conds);
  if (!cJSON_IsArray(conds) || n < 1 || n > 2)
    return gdi_errf(err, err_sz, GD_ERR_ARG, "%s: key '%s.conditions': expected an array of 1 or 2 conditions",
                    name, p);
  st->cond[0].signal = st->cond[1].signal = GD_SIG_NONE;
  for (int i = 0; i < n; i++) {
    const cJSON* c = cJSON_GetArrayItem(conds, i);
    const cJSON* sig = cJSON_GetObjectItemCaseSensitive(c, "signal");
    const cJSON* op = cJSON_GetObjectItemCaseSensitive(c, "op");
    const cJSON* val = cJSON_GetObjectItemCaseSensitive(c, "value");
    size_t k = 0;
    if (cJSON_IsString(sig))
      while (k < NSIGNALS && strcmp(signals[k].name, sig->valuestring)) k++;
    if (!cJSON_IsString(sig) || k == NSIGNALS)
      return gdi_errf(err, err_sz, GD_ERR_ARG,
                      "%s: key '%s.conditions[%d].signal': expected one of knee_angle_deg, "
                      "knee_rate_deg_s, knee_rate_rad_s, ankle_angle_deg, ankle_rate_deg_s, "
                      "ankle_rate_rad_s, load_bw, time_s (or the _rad forms)",
                      name, p, i);
    if (!cJSON_IsString(op) || (strcmp(op->valuestring, "<") && strcmp(op->valuestring, ">")))
      return gdi_errf(err, err_sz, GD_ERR_ARG, "%s: key '%s.conditions[%d].op': expected \"<\" or \">\"",
                      name, p, i);
    if (!cJSON_IsNumber(val) || !isfinite(val->valuedouble))
      return gdi_errf(err, err_sz, GD_ERR_ARG, "%s: key '%s.conditions[%d].value': expected a number",
                      name, p, i);
    st->cond[i].signal = signals[k].signal;
    st->cond[i].above = op->valuestring[0] == '>';
    st->cond[i].threshold = (gdReal)(val->valuedouble * signals[k].factor);
  }
  return GD_OK;
}

/* line and column of a byte offset */
static void line_col(const char* text, const char* at, int* line, int* col) {
  *line = 1;
  *col = 1;
  for (const char* p = text; p < at && *p; p++) {
    if (*p == '\n') {
      (*line)++;
      *col = 1;
    } else {
      (*col)++;
    }
  }
}

/* ------------------------------------------------------------------------ */
/* public                                                                   */

gdStatus gd_ctrl_parse_json(gdCtrlSettings* s, const char* text, const char* name, char* err,
                            size_t err_sz) {
  if (!name) name = "(json)";
  GD_RETURN_IF(!s || !text, GD_ERR_ARG, err, err_sz, "%s: NULL argument", name);
  const char* end = NULL;
  cJSON* root = cJSON_ParseWithOpts(text, &end, 1);
  if (!root) {
    int line, col;
    line_col(text, end ? end : text, &line, &col);
    return gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%d:%d: malformed JSON (expected a value, "
                    "',' or a closing bracket here)", name, line, col);
  }
  /* work on a copy: *s changes only on success */
  gdCtrlSettings t = *s;
  gdStatus st = GD_OK;
  static const char* const extra[] = {"type", "pd", "impedance", "comment", NULL};
  st = set_object(&t, top_keys, NKEYS(top_keys), root, extra, name, "", err, err_sz);
  /* controller type */
  const cJSON* type = cJSON_GetObjectItemCaseSensitive(root, "type");
  if (st == GD_OK && type) {
    int k = 0;
    while (k < GD_NCTRLTYPE && !(cJSON_IsString(type) && !strcmp(type->valuestring, gd_ctrl_type_str(k)))) k++;
    if (k == GD_NCTRLTYPE)
      st = gdi_errf(err, err_sz, GD_ERR_ARG,
                    "%s: key 'type': expected \"passive\", \"paper\", \"geyer\", \"impedance\" or \"pd\"",
                    name);
    else
      t.type = k;
  }
  /* pd tracker / limiter */
  const cJSON* pd = cJSON_GetObjectItemCaseSensitive(root, "pd");
  if (st == GD_OK && pd) st = set_object(&t.pd, pd_keys, NKEYS(pd_keys), pd, NULL, name, "pd", err, err_sz);
  /* impedance: a set name, or an object with a base set and states */
  const cJSON* imp = cJSON_GetObjectItemCaseSensitive(root, "impedance");
  if (st == GD_OK && imp) {
    if (cJSON_IsString(imp)) {
      if (!set_by_name(imp->valuestring, &t.imp))
        st = gdi_errf(err, err_sz, GD_ERR_ARG, "%s: key 'impedance': expected \"A\", \"B\" or an object", name);
    } else {
      static const char* const iextra[] = {"base", "states", NULL};
      st = set_object(&t, NULL, 0, imp, iextra, name, "impedance", err, err_sz);
      const cJSON* base = cJSON_GetObjectItemCaseSensitive(imp, "base");
      if (st == GD_OK && base && !(cJSON_IsString(base) && set_by_name(base->valuestring, &t.imp)))
        st = gdi_errf(err, err_sz, GD_ERR_ARG, "%s: key 'impedance.base': expected \"A\" or \"B\"", name);
      const cJSON* states = cJSON_GetObjectItemCaseSensitive(imp, "states");
      if (st == GD_OK && states) {
        if (!cJSON_IsArray(states) || cJSON_GetArraySize(states) != 4)
          st = gdi_errf(err, err_sz, GD_ERR_ARG, "%s: key 'impedance.states': expected an array of 4 states",
                        name);
        for (int i = 0; st == GD_OK && i < 4; i++)
          st = set_imp_state(&t.imp.state[i], cJSON_GetArrayItem(states, i), i, name, err, err_sz);
      }
    }
  }
  cJSON_Delete(root);
  if (st != GD_OK) return st;
  /* relations between keys */
  char why[200];
  if (gd_ctrl_check(&t, why, sizeof why) != GD_OK)
    return gdi_errf(err, err_sz, GD_ERR_ARG, "%s: invalid settings: %s", name, why);
  *s = t;
  return GD_OK;
}

gdStatus gd_ctrl_load_json(gdCtrlSettings* s, const char* path, char* err, size_t err_sz) {
  GD_RETURN_IF(!s || !path, GD_ERR_ARG, err, err_sz, "controller settings: NULL argument");
  FILE* f = fopen(path, "rb");
  GD_RETURN_IF(!f, GD_ERR_IO, err, err_sz, "%s: cannot open the file", path);
  /* whole file into memory (settings files are small) */
  char* buf;
  size_t n;
  gdStatus st = gdi_read_stream(f, path, (size_t)1 << 24, "settings", &buf, &n, err, err_sz);
  fclose(f);
  if (st != GD_OK) return st;
  st = gd_ctrl_parse_json(s, buf, path, err, err_sz);
  gdi_free(buf);
  return st;
}
