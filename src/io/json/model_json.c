/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: model parameter files in JSON (cJSON), see include/gaitdyn/core/model.h.
 *
 * Reading: the file is read whole, parsed by cJSON, every object's keys are
 * checked against the known set (unknown keys are errors, so typos do not
 * pass silently), each number is checked where it is read so the message
 * names the JSON key, and the model is finalized. Writing: explicit segment
 * values printed by cJSON with round-trip precision, to a temporary file
 * renamed on success. cJSON's allocations are routed through gdi_malloc while
 * a call runs (cJSON_InitHooks), then the default hooks are restored. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cJSON.h>

#include "gaitdyn/core/anthro.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/io/model_json.h"
#include "core/internal.h"
#include "io/io_internal.h"

#define MAX_FILE_BYTES ((size_t)1 << 20)

/* ---- cJSON allocation hooks --------------------------------------------- */

static int alloc_failed = 0; /* an allocation failed since hooks_on() */

static void* hook_malloc(size_t n) {
  void* p = gdi_malloc(n);
  if (!p) alloc_failed = 1;
  return p;
}

static void hooks_on(void) {
  cJSON_Hooks h = {hook_malloc, gdi_free};
  alloc_failed = 0;
  cJSON_InitHooks(&h);
}

static void hooks_off(void) { cJSON_InitHooks(NULL); }

/* ---- reading helpers ---------------------------------------------------- */

/* constraint on a number */
typedef enum want { ANY = 0, POS, NONNEG } want;

/* parsing context: the name of the text for messages, the error buffer */
typedef struct ctx {
  const char* what;
  char* err;
  size_t err_sz;
} ctx;

/* every key of obj is one of the NULL-terminated list */
static gdStatus check_keys(const ctx* c, const cJSON* obj, const char* path,
                           const char* const* known) {
  for (const cJSON* it = obj->child; it; it = it->next) {
    int ok = 0;
    for (const char* const* k = known; *k; k++)
      if (it->string && !strcmp(it->string, *k)) ok = 1;
    if (!ok) {
      char list[256] = "";
      size_t used = 0;
      for (const char* const* k = known; *k; k++) {
        int n = snprintf(list + used, sizeof list - used, "%s%s", used ? ", " : "", *k);
        if (n < 0 || (size_t)n >= sizeof list - used) break;
        used += (size_t)n;
      }
      return gdi_errf(c->err, c->err_sz, GD_ERR_FORMAT, "%s: %s%s%s: unknown key (known: %s)",
                      c->what, path, *path ? "." : "", it->string ? it->string : "?", list);
    }
    /* a key given twice is ambiguous (cJSON would silently take the first) */
    for (const cJSON* p = obj->child; p != it; p = p->next)
      if (p->string && !strcmp(p->string, it->string))
        return gdi_errf(c->err, c->err_sz, GD_ERR_FORMAT, "%s: %s%s%s: key given twice",
                        c->what, path, *path ? "." : "", it->string);
  }
  return GD_OK;
}

/* an object member that must be an object (or absent when optional) */
static gdStatus get_object(const ctx* c, const cJSON* obj, const char* path, const char* key,
                           int required, const cJSON** res) {
  const cJSON* v = cJSON_GetObjectItemCaseSensitive(obj, key);
  *res = NULL;
  if (!v) {
    GD_RETURN_IF(required, GD_ERR_FORMAT, c->err, c->err_sz, "%s: %s%s%s: missing", c->what,
                 path, *path ? "." : "", key);
    return GD_OK;
  }
  GD_RETURN_IF(!cJSON_IsObject(v), GD_ERR_FORMAT, c->err, c->err_sz,
               "%s: %s%s%s: expected an object {...}", c->what, path, *path ? "." : "", key);
  *res = v;
  return GD_OK;
}

/* a number member with a constraint; absent: error when required, else
   *res is left unchanged */
static gdStatus get_number(const ctx* c, const cJSON* obj, const char* path, const char* key,
                           int required, want w, double* res) {
  const cJSON* v = cJSON_GetObjectItemCaseSensitive(obj, key);
  const char* dot = *path ? "." : "";
  if (!v) {
    GD_RETURN_IF(required, GD_ERR_FORMAT, c->err, c->err_sz, "%s: %s%s%s: missing", c->what,
                 path, dot, key);
    return GD_OK;
  }
  GD_RETURN_IF(!cJSON_IsNumber(v), GD_ERR_FORMAT, c->err, c->err_sz,
               "%s: %s%s%s: expected a number", c->what, path, dot, key);
  const double x = v->valuedouble;
  GD_RETURN_IF(!isfinite(x), GD_ERR_MODEL, c->err, c->err_sz,
               "%s: %s%s%s: not a finite number", c->what, path, dot, key);
  GD_RETURN_IF(w == POS && !(x > 0.0), GD_ERR_MODEL, c->err, c->err_sz,
               "%s: %s%s%s: must be > 0 (got %g)", c->what, path, dot, key, x);
  GD_RETURN_IF(w == NONNEG && !(x >= 0.0), GD_ERR_MODEL, c->err, c->err_sz,
               "%s: %s%s%s: must be >= 0 (got %g)", c->what, path, dot, key, x);
  *res = x;
  return GD_OK;
}

/* a string member; absent: NULL (error when required) */
static gdStatus get_string(const ctx* c, const cJSON* obj, const char* path, const char* key,
                           int required, const char** res) {
  const cJSON* v = cJSON_GetObjectItemCaseSensitive(obj, key);
  const char* dot = *path ? "." : "";
  *res = NULL;
  if (!v) {
    GD_RETURN_IF(required, GD_ERR_FORMAT, c->err, c->err_sz, "%s: %s%s%s: missing", c->what,
                 path, dot, key);
    return GD_OK;
  }
  GD_RETURN_IF(!cJSON_IsString(v), GD_ERR_FORMAT, c->err, c->err_sz,
               "%s: %s%s%s: expected a string", c->what, path, dot, key);
  *res = v->valuestring;
  return GD_OK;
}

static const char* const segment_keys[] = {"mass_kg", "length_m", "com_from_proximal_m",
                                           "inertia_about_com_kgm2", NULL};

/* a segment object with its four keys; com on the segment */
static gdStatus get_segment(const ctx* c, const cJSON* obj, const char* path, gdSegment* s) {
  GD_TRY(check_keys(c, obj, path, segment_keys));
  GD_TRY(get_number(c, obj, path, "mass_kg", 1, POS, &s->mass));
  GD_TRY(get_number(c, obj, path, "length_m", 1, POS, &s->length));
  GD_TRY(get_number(c, obj, path, "com_from_proximal_m", 1, NONNEG, &s->com));
  GD_TRY(get_number(c, obj, path, "inertia_about_com_kgm2", 1, POS, &s->inertia));
  GD_RETURN_IF(s->com > s->length, GD_ERR_MODEL, c->err, c->err_sz,
               "%s: %s.com_from_proximal_m: %g m is beyond the segment length_m %g m", c->what,
               path, s->com, s->length);
  return GD_OK;
}

/* "anthropometry": body mass, height, sex, table, measured lengths */
static gdStatus get_anthro(const ctx* c, const cJSON* obj, gdModel* m) {
  static const char* const keys[] = {"body_mass_kg",   "height_m",       "sex", "table",
                                     "thigh_length_m", "shank_length_m", NULL};
  const char* p = "anthropometry";
  gdAnthroInput in = gd_anthro_default_input;
  const char* s;
  GD_TRY(check_keys(c, obj, p, keys));
  GD_TRY(get_number(c, obj, p, "body_mass_kg", 1, POS, &in.body_mass));
  GD_TRY(get_number(c, obj, p, "height_m", 1, POS, &in.height));
  GD_TRY(get_number(c, obj, p, "thigh_length_m", 0, POS, &in.thigh_length));
  GD_TRY(get_number(c, obj, p, "shank_length_m", 0, POS, &in.shank_length));
  GD_TRY(get_string(c, obj, p, "sex", 0, &s));
  if (s) {
    if (!strcmp(s, "m") || !strcmp(s, "male")) in.sex = GD_SEX_MALE;
    else if (!strcmp(s, "f") || !strcmp(s, "female")) in.sex = GD_SEX_FEMALE;
    else
      return gdi_errf(c->err, c->err_sz, GD_ERR_FORMAT,
                      "%s: anthropometry.sex: '%s' is not one of m, f", c->what, s);
  }
  GD_TRY(get_string(c, obj, p, "table", 0, &s));
  if (s) {
    if (!strcmp(s, "winter") || !strcmp(s, "winter2009")) in.table = GD_ANTHRO_WINTER2009;
    else if (!strcmp(s, "deleva") || !strcmp(s, "deleva1996")) in.table = GD_ANTHRO_DELEVA1996;
    else
      return gdi_errf(c->err, c->err_sz, GD_ERR_FORMAT,
                      "%s: anthropometry.table: '%s' is not one of winter, deleva", c->what, s);
  }
  char e[200];
  gdStatus st = gd_anthro_model(m, &in, e, sizeof e);
  GD_RETURN_IF(st != GD_OK, st, c->err, c->err_sz, "%s: anthropometry: %s", c->what, e);
  return GD_OK;
}

/* "prosthesis": {"shank": segment, "foot": {...}} */
static gdStatus get_prosthesis(const ctx* c, const cJSON* obj, gdProsthesis* p) {
  static const char* const keys[] = {"shank", "foot", NULL};
  static const char* const foot_keys[] = {"mass_kg", "com_below_ankle_m",
                                          "inertia_about_com_kgm2", NULL};
  const cJSON *sh, *ft;
  memset(p, 0, sizeof *p);
  GD_TRY(check_keys(c, obj, "prosthesis", keys));
  GD_TRY(get_object(c, obj, "prosthesis", "shank", 1, &sh));
  GD_TRY(get_segment(c, sh, "prosthesis.shank", &p->shank));
  GD_TRY(get_object(c, obj, "prosthesis", "foot", 0, &ft));
  if (ft) {
    GD_TRY(check_keys(c, ft, "prosthesis.foot", foot_keys));
    GD_TRY(get_number(c, ft, "prosthesis.foot", "mass_kg", 1, NONNEG, &p->foot_mass));
    GD_TRY(get_number(c, ft, "prosthesis.foot", "com_below_ankle_m", 1, NONNEG,
                      &p->foot_com_below_ankle));
    GD_TRY(get_number(c, ft, "prosthesis.foot", "inertia_about_com_kgm2", 1, NONNEG,
                      &p->foot_inertia));
  }
  return GD_OK;
}

/* "damper": law and the keys that law needs */
static gdStatus get_damper(const ctx* c, const cJSON* obj, gdDamper* d) {
  static const char* const keys[] = {"law",          "s_m",           "b_m",
                                     "beta_deg",     "viscous_N_s_m", "piston_area_m2",
                                     "orifice_area_m2", "discharge_coefficient", "density_kg_m3",
                                     "friction_N",   "min_opening",   NULL};
  const char* p = "damper";
  const char* law;
  GD_TRY(check_keys(c, obj, p, keys));
  GD_TRY(get_string(c, obj, p, "law", 1, &law));
  if (!strcmp(law, "none")) d->law = GD_DAMPER_NONE;
  else if (!strcmp(law, "viscous")) d->law = GD_DAMPER_VISCOUS;
  else if (!strcmp(law, "orifice")) d->law = GD_DAMPER_ORIFICE;
  else
    return gdi_errf(c->err, c->err_sz, GD_ERR_FORMAT,
                    "%s: damper.law: '%s' is not one of none, viscous, orifice", c->what, law);
  const int on = d->law != GD_DAMPER_NONE;
  double beta_deg = d->beta / GD_DEG;
  GD_TRY(get_number(c, obj, p, "s_m", on, POS, &d->s));
  GD_TRY(get_number(c, obj, p, "b_m", on, POS, &d->b));
  GD_TRY(get_number(c, obj, p, "beta_deg", on, POS, &beta_deg));
  d->beta = beta_deg * GD_DEG;
  GD_TRY(get_number(c, obj, p, "viscous_N_s_m", d->law == GD_DAMPER_VISCOUS, POS, &d->viscous));
  const int orf = d->law == GD_DAMPER_ORIFICE;
  GD_TRY(get_number(c, obj, p, "piston_area_m2", orf, POS, &d->piston_area));
  GD_TRY(get_number(c, obj, p, "orifice_area_m2", orf, POS, &d->orifice_area));
  GD_TRY(get_number(c, obj, p, "discharge_coefficient", orf, POS, &d->discharge));
  GD_TRY(get_number(c, obj, p, "density_kg_m3", orf, POS, &d->density));
  GD_TRY(get_number(c, obj, p, "friction_N", 0, NONNEG, &d->friction));
  GD_TRY(get_number(c, obj, p, "min_opening", 0, POS, &d->min_opening));
  return GD_OK;
}

/* line and column (1-based) of position pos in text */
static void line_col(const char* text, size_t pos, long* line, long* col) {
  *line = 1;
  *col = 1;
  for (size_t i = 0; i < pos; i++) {
    if (text[i] == '\n') {
      (*line)++;
      *col = 1;
    } else {
      (*col)++;
    }
  }
}

/* the whole model from the parsed root object */
static gdStatus from_root(const ctx* c, const cJSON* root, gdModel* m) {
  static const char* const keys[] = {"name",  "source", "comment", "gravity_m_s2",
                                     "knee_min_deg", "knee_max_deg", "thigh", "shank",
                                     "anthropometry", "prosthesis", "damper", "derived", NULL};
  const cJSON *th, *sh, *an, *pr, *da;
  const char *name, *source, *comment;
  GD_RETURN_IF(!cJSON_IsObject(root), GD_ERR_FORMAT, c->err, c->err_sz,
               "%s: expected a JSON object {...} at the top level", c->what);
  GD_TRY(check_keys(c, root, "", keys));
  GD_TRY(get_string(c, root, "", "name", 0, &name));
  GD_TRY(get_string(c, root, "", "source", 0, &source));
  GD_TRY(get_string(c, root, "", "comment", 0, &comment));
  (void)comment;
  GD_TRY(get_object(c, root, "", "thigh", 0, &th));
  GD_TRY(get_object(c, root, "", "shank", 0, &sh));
  GD_TRY(get_object(c, root, "", "anthropometry", 0, &an));
  GD_TRY(get_object(c, root, "", "prosthesis", 0, &pr));
  GD_TRY(get_object(c, root, "", "damper", 0, &da));

  /* segments: explicit or from anthropometry, not both */
  if (an) {
    GD_RETURN_IF(th || sh, GD_ERR_FORMAT, c->err, c->err_sz,
                 "%s: anthropometry: give either \"anthropometry\" or \"thigh\" and \"shank\", "
                 "not both",
                 c->what);
    GD_TRY(get_anthro(c, an, m));
  } else {
    gd_model_init(m);
    GD_RETURN_IF(!th, GD_ERR_FORMAT, c->err, c->err_sz,
                 "%s: thigh: missing (or give \"anthropometry\")", c->what);
    GD_TRY(get_segment(c, th, "thigh", &m->thigh));
    GD_RETURN_IF(!sh, GD_ERR_FORMAT, c->err, c->err_sz,
                 "%s: shank: missing (or give \"anthropometry\")", c->what);
    GD_TRY(get_segment(c, sh, "shank", &m->shank));
    snprintf(m->source, sizeof m->source, "json");
  }
  if (name) snprintf(m->name, sizeof m->name, "%s", name);
  if (source) snprintf(m->source, sizeof m->source, "%s", source);

  /* scalars */
  double kmin = m->knee_min / GD_DEG, kmax = m->knee_max / GD_DEG;
  GD_TRY(get_number(c, root, "", "gravity_m_s2", 0, POS, &m->gravity));
  GD_TRY(get_number(c, root, "", "knee_min_deg", 0, ANY, &kmin));
  GD_TRY(get_number(c, root, "", "knee_max_deg", 0, ANY, &kmax));
  m->knee_min = kmin * GD_DEG;
  m->knee_max = kmax * GD_DEG;
  if (da) GD_TRY(get_damper(c, da, &m->damper));

  /* prosthesis replaces the shank, then validation */
  char e[200];
  gdStatus st;
  if (pr) {
    gdProsthesis p;
    GD_TRY(get_prosthesis(c, pr, &p));
    st = gd_model_prosthesis(m, &p, e, sizeof e);
  } else {
    st = gd_model_finalize(m, e, sizeof e);
  }
  GD_RETURN_IF(st != GD_OK, st, c->err, c->err_sz, "%s: %s", c->what, e);
  return GD_OK;
}

gdStatus gd_model_parse_json(gdModel* m, const char* text, size_t len, const char* what,
                             char* err, size_t err_sz) {
  GD_RETURN_IF(!m || !text, GD_ERR_ARG, err, err_sz, "model json: NULL argument");
  ctx c = {what ? what : "model json", err, err_sz};
  /* parse, locating a syntax error by line and column */
  const char* end = NULL;
  hooks_on();
  cJSON* root = cJSON_ParseWithLengthOpts(text, len, &end, 0);
  if (!root) {
    hooks_off();
    GD_RETURN_IF(len == 0, GD_ERR_FORMAT, err, err_sz, "%s: empty file (expected a JSON object)",
                 c.what);
    size_t pos = end && end >= text && end <= text + len ? (size_t)(end - text) : 0;
    long line, col;
    line_col(text, pos, &line, &col);
    /* cJSON reports an allocation failure like a syntax error: tell them apart */
    GD_RETURN_IF(alloc_failed, GD_ERR_NOMEM, err, err_sz, "%s: out of memory", c.what);
    return gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld:%ld: JSON syntax error (or truncated file)",
                    c.what, line, col);
  }
  gdStatus st = from_root(&c, root, m);
  cJSON_Delete(root);
  hooks_off();
  return st;
}

gdStatus gd_model_load_json(gdModel* m, const char* path, char* err, size_t err_sz) {
  GD_RETURN_IF(!m || !path, GD_ERR_ARG, err, err_sz, "model json: NULL argument");
  char* buf;
  size_t n;
  GD_TRY(gdi_read_file(path, MAX_FILE_BYTES, "model", &buf, &n, err, err_sz));
  gdStatus st = gd_model_parse_json(m, buf, n, path, err, err_sz);
  gdi_free(buf);
  return st;
}

/* ---- writing ------------------------------------------------------------ */

/* add a number with the fewest of 15-17 significant digits that read back
   exactly (cJSON's own printing may round the last digit), remembering an
   allocation failure */
static void add_num(cJSON* obj, const char* key, double v, int* fail) {
  char num[40];
  for (int digits = 15; digits <= 17; digits++) {
    snprintf(num, sizeof num, "%.*g", digits, v);
    if (strtod(num, NULL) == v) break;
  }
  if (!cJSON_AddRawToObject(obj, key, num)) *fail = 1;
}

/* add an object (NULL = failed to create); on failure it is deleted */
static void add_obj(cJSON* obj, const char* key, cJSON* item, int* fail) {
  if (!item) {
    *fail = 1;
    return;
  }
  if (!cJSON_AddItemToObject(obj, key, item)) {
    cJSON_Delete(item);
    *fail = 1;
  }
}

static cJSON* segment_json(const gdSegment* s, int* fail) {
  cJSON* o = cJSON_CreateObject();
  if (!o) {
    *fail = 1;
    return NULL;
  }
  add_num(o, "mass_kg", s->mass, fail);
  add_num(o, "length_m", s->length, fail);
  add_num(o, "com_from_proximal_m", s->com, fail);
  add_num(o, "inertia_about_com_kgm2", s->inertia, fail);
  return o;
}

/* the cJSON tree of a model; NULL on allocation failure */
static cJSON* model_tree(const gdModel* m) {
  int fail = 0;
  cJSON* r = cJSON_CreateObject();
  if (!r) return NULL;
  char name[GD_NAME_MAX], source[GD_NAME_MAX];
  snprintf(name, sizeof name, "%s", m->name);
  snprintf(source, sizeof source, "%s", m->source);
  if (!cJSON_AddStringToObject(r, "name", name)) fail = 1;
  if (!cJSON_AddStringToObject(r, "source", source)) fail = 1;
  add_num(r, "gravity_m_s2", m->gravity, &fail);
  add_num(r, "knee_min_deg", m->knee_min / GD_DEG, &fail);
  add_num(r, "knee_max_deg", m->knee_max / GD_DEG, &fail);
  add_obj(r, "thigh", segment_json(&m->thigh, &fail), &fail);
  add_obj(r, "shank", segment_json(&m->shank, &fail), &fail);
  /* damper: the law and the values it uses */
  cJSON* d = cJSON_CreateObject();
  if (d) {
    const gdDamper* dm = &m->damper;
    static const char* const laws[] = {"none", "viscous", "orifice"};
    if (!cJSON_AddStringToObject(d, "law", laws[dm->law < GD_NDAMPERLAW ? dm->law : 0]))
      fail = 1;
    if (dm->law != GD_DAMPER_NONE) {
      add_num(d, "s_m", dm->s, &fail);
      add_num(d, "b_m", dm->b, &fail);
      add_num(d, "beta_deg", dm->beta / GD_DEG, &fail);
      if (dm->law == GD_DAMPER_VISCOUS) add_num(d, "viscous_N_s_m", dm->viscous, &fail);
      if (dm->law == GD_DAMPER_ORIFICE) {
        add_num(d, "piston_area_m2", dm->piston_area, &fail);
        add_num(d, "orifice_area_m2", dm->orifice_area, &fail);
        add_num(d, "discharge_coefficient", dm->discharge, &fail);
        add_num(d, "density_kg_m3", dm->density, &fail);
      }
      add_num(d, "friction_N", dm->friction, &fail);
    }
    add_num(d, "min_opening", dm->min_opening, &fail);
  }
  add_obj(r, "damper", d, &fail);
  /* derived constants, for the reader's information (ignored on load) */
  cJSON* dv = cJSON_CreateObject();
  if (dv) {
    add_num(dv, "d11_kgm2", m->d11, &fail);
    add_num(dv, "d22_kgm2", m->d22, &fail);
    add_num(dv, "h_kgm2", m->h, &fail);
    add_num(dv, "g1_Nm", m->g1, &fail);
    add_num(dv, "g2_Nm", m->g2, &fail);
  }
  add_obj(r, "derived", dv, &fail);
  if (fail) {
    cJSON_Delete(r);
    return NULL;
  }
  return r;
}

gdStatus gd_model_to_json(const gdModel* m, char** res, char* err, size_t err_sz) {
  GD_RETURN_IF(!m || !res, GD_ERR_ARG, err, err_sz, "model json: NULL argument");
  *res = NULL;
  hooks_on();
  cJSON* tree = model_tree(m);
  char* text = tree ? cJSON_Print(tree) : NULL;
  cJSON_Delete(tree);
  hooks_off();
  GD_RETURN_IF(!text, GD_ERR_NOMEM, err, err_sz, "model json: out of memory");
  *res = text;
  return GD_OK;
}

void gd_model_json_free(char* s) { gdi_free(s); }

gdStatus gd_model_save_json(const gdModel* m, const char* path, char* err, size_t err_sz) {
  GD_RETURN_IF(!m || !path, GD_ERR_ARG, err, err_sz, "model json: NULL argument");
  char* text = NULL;
  GD_TRY(gd_model_to_json(m, &text, err, err_sz));
  /* temporary file beside the target, renamed on success */
  size_t plen = strlen(path);
  char* tmp = gdi_malloc(plen + 8);
  if (!tmp) {
    gdi_free(text);
    return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", path);
  }
  snprintf(tmp, plen + 8, "%s.tmp", path);
  FILE* f = fopen(tmp, "wb");
  gdStatus st = GD_OK;
  if (!f) {
    st = gdi_errf(err, err_sz, GD_ERR_IO, "%s: cannot create: %s", tmp, strerror(errno));
  } else {
    int bad = fputs(text, f) < 0 || fputc('\n', f) == EOF;
    bad |= fclose(f) != 0;
    if (bad) st = gdi_errf(err, err_sz, GD_ERR_IO, "%s: write error", tmp);
    else if (rename(tmp, path) != 0)
      st = gdi_errf(err, err_sz, GD_ERR_IO, "%s: cannot rename to %s: %s", tmp, path,
                    strerror(errno));
    if (st != GD_OK) remove(tmp);
  }
  gdi_free(tmp);
  gdi_free(text);
  return st;
}
