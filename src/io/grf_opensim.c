/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn io: OpenSim ground reaction forces (grf_opensim.h): the
 * ExternalLoads XML (libexpat, allocations through gdi_malloc) and the
 * mapping of its ExternalForces, or of the conventional column names, onto
 * the columns of the *_grf.mot. */
#include <ctype.h>
#include <expat.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/io/grf_opensim.h"
#include "grf_internal.h"

#define GD_XML_MAX ((size_t)16 << 20) /* largest ExternalLoads document, bytes */

/* ------------------------------------------------------------ foot names */

/* 1 when s (length n) is a foot body stem */
static int foot_stem(const char* s, size_t n) {
  static const char* const stems[] = {"calcn", "calcaneus", "toes", "toe", "foot", "talus", "hindfoot",
                                      "forefoot", NULL};
  for (const char* const* p = stems; *p; p++)
    if (strlen(*p) == n && !strncmp(*p, s, n)) return 1;
  return 0;
}

/* side named by a prefix or suffix token ("r", "right", ...): 0, 1 or -1 */
static int side_token(const char* s, size_t n) {
  if ((n == 1 && s[0] == 'r') || (n == 5 && !strncmp(s, "right", 5))) return GD_GRF_RIGHT;
  if ((n == 1 && s[0] == 'l') || (n == 4 && !strncmp(s, "left", 4))) return GD_GRF_LEFT;
  return -1;
}

/* foot of a body name: calcn_r, toes_l, r_foot, foot_left... (case-insensitive) */
static int body_side(const char* body) {
  char b[64];
  size_t n = strlen(body);
  if (n == 0 || n >= sizeof b) return -1;
  for (size_t i = 0; i <= n; i++) b[i] = (char)tolower((unsigned char)body[i]);
  const char* us = strchr(b, '_');
  const char* ue = strrchr(b, '_');
  if (!us) return -1;
  int side = side_token(ue + 1, strlen(ue + 1)); /* stem_side */
  if (side >= 0 && foot_stem(b, (size_t)(ue - b))) return side;
  side = side_token(b, (size_t)(us - b)); /* side_stem */
  if (side >= 0 && foot_stem(us + 1, strlen(us + 1))) return side;
  return -1;
}

/* ------------------------------------------------------------------- XML */

/* what the element being read is */
enum { F_NONE = 0, F_BODY, F_FFRAME, F_PFRAME, F_FID, F_PID, F_TID, F_DISABLED, F_APPLIES, F_DATAFILE };

typedef struct XmlState {
  XML_Parser p;
  gdExternalLoads* el;
  const char* name;
  int depth;
  int loads_depth;  /* depth of the ExternalLoads element, 0 outside */
  int force_depth;  /* depth of the ExternalForce being read, 0 outside */
  int seen_loads;
  int field, field_depth; /* element whose text is collected */
  long field_line;
  const char* field_name;
  char text[1024];
  size_t tlen;
  int text_over;
  int has_body, has_fid;
  gdStatus s;
  char* err;
  size_t err_sz;
} XmlState;

/* stop the parse with a message "name:line: ..." */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static void xml_fail(XmlState* x, gdStatus s, const char* fmt, ...) {
  if (x->s != GD_OK) return;
  char msg[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  x->s = gdi_errf(x->err, x->err_sz, s, "%s:%lu: %s", x->name, (unsigned long)XML_GetCurrentLineNumber(x->p),
                  msg);
  XML_StopParser(x->p, XML_FALSE);
}

static const struct {
  const char* tag;
  int field;
} force_fields[] = {{"applied_to_body", F_BODY},        {"force_expressed_in_body", F_FFRAME},
                    {"point_expressed_in_body", F_PFRAME}, {"force_identifier", F_FID},
                    {"point_identifier", F_PID},        {"torque_identifier", F_TID},
                    {"isDisabled", F_DISABLED},         {"appliesForce", F_APPLIES},
                    {NULL, F_NONE}};

static gdExternalForce* cur_force(XmlState* x) { return &x->el->force[x->el->n]; }

static void start_force(XmlState* x, const XML_Char** attr) {
  if (x->el->n >= GD_EXTLOADS_MAX_FORCES) {
    xml_fail(x, GD_ERR_FORMAT, "more than %d ExternalForce elements", GD_EXTLOADS_MAX_FORCES);
    return;
  }
  gdExternalForce* f = cur_force(x);
  memset(f, 0, sizeof *f);
  strcpy(f->force_frame, "ground");
  strcpy(f->point_frame, "ground");
  f->side = -1;
  f->line = (long)XML_GetCurrentLineNumber(x->p);
  for (size_t i = 0; attr[i]; i += 2)
    if (!strcmp(attr[i], "name")) {
      if (strlen(attr[i + 1]) >= sizeof f->name) {
        xml_fail(x, GD_ERR_FORMAT, "ExternalForce name longer than %zu characters", sizeof f->name - 1);
        return;
      }
      strcpy(f->name, attr[i + 1]);
    }
  x->force_depth = x->depth;
  x->has_body = x->has_fid = 0;
}

static void XMLCALL on_start(void* ud, const XML_Char* tag, const XML_Char** attr) {
  XmlState* x = ud;
  x->depth++;
  if (!x->loads_depth && !x->seen_loads && !strcmp(tag, "ExternalLoads")) {
    x->loads_depth = x->depth;
    x->seen_loads = 1;
  } else if (x->loads_depth && !x->force_depth && !strcmp(tag, "ExternalForce")) {
    start_force(x, attr);
  } else if (x->force_depth && x->depth == x->force_depth + 1) {
    for (size_t i = 0; force_fields[i].tag; i++)
      if (!strcmp(tag, force_fields[i].tag)) {
        x->field = force_fields[i].field;
        x->field_name = force_fields[i].tag;
      }
  } else if (x->loads_depth && !x->force_depth && x->depth == x->loads_depth + 1 && !strcmp(tag, "datafile")) {
    x->field = F_DATAFILE;
    x->field_name = "datafile";
  }
  if (x->field && !x->field_depth) {
    x->field_depth = x->depth;
    x->field_line = (long)XML_GetCurrentLineNumber(x->p);
    x->tlen = 0;
    x->text_over = 0;
  }
}

static void XMLCALL on_text(void* ud, const XML_Char* s, int len) {
  XmlState* x = ud;
  if (!x->field || x->depth != x->field_depth || len <= 0) return;
  if (x->tlen + (size_t)len >= sizeof x->text) {
    x->text_over = 1;
    return;
  }
  memcpy(x->text + x->tlen, s, (size_t)len);
  x->tlen += (size_t)len;
}

/* the collected text, trimmed, into dst of dst_sz bytes */
static void store(XmlState* x, char* dst, size_t dst_sz) {
  x->text[x->tlen] = '\0';
  char* s = x->text;
  while (*s && isspace((unsigned char)*s)) s++;
  size_t n = strlen(s);
  while (n && isspace((unsigned char)s[n - 1])) n--;
  if (x->text_over || n >= dst_sz) {
    xml_fail(x, GD_ERR_FORMAT, "<%s> is longer than %zu characters", x->field_name, dst_sz - 1);
    return;
  }
  memcpy(dst, s, n);
  dst[n] = '\0';
}

/* a boolean element's value */
static int xml_bool(XmlState* x, int* v) {
  char b[16];
  store(x, b, sizeof b);
  if (x->s != GD_OK) return 0;
  for (char* c = b; *c; c++) *c = (char)tolower((unsigned char)*c);
  if (!strcmp(b, "true") || !strcmp(b, "1")) *v = 1;
  else if (!strcmp(b, "false") || !strcmp(b, "0")) *v = 0;
  else {
    xml_fail(x, GD_ERR_FORMAT, "<%s> is '%s', expected true or false", x->field_name, b);
    return 0;
  }
  return 1;
}

static void end_field(XmlState* x) {
  if (x->field == F_DATAFILE) {
    store(x, x->el->datafile, sizeof x->el->datafile);
    x->el->datafile_line = x->field_line;
    return;
  }
  gdExternalForce* f = cur_force(x);
  int v;
  switch (x->field) {
    case F_BODY: store(x, f->body, sizeof f->body); x->has_body = 1; break;
    case F_FFRAME: store(x, f->force_frame, sizeof f->force_frame); break;
    case F_PFRAME: store(x, f->point_frame, sizeof f->point_frame); break;
    case F_FID: store(x, f->force_id, sizeof f->force_id); x->has_fid = 1; break;
    case F_PID: store(x, f->point_id, sizeof f->point_id); break;
    case F_TID: store(x, f->torque_id, sizeof f->torque_id); break;
    case F_DISABLED: if (xml_bool(x, &v)) f->disabled |= v; break;
    case F_APPLIES: if (xml_bool(x, &v)) f->disabled |= !v; break;
    default: break;
  }
}

static void end_force(XmlState* x) {
  gdExternalForce* f = cur_force(x);
  const char* what = !x->has_body || !f->body[0] ? "applied_to_body" : !x->has_fid || !f->force_id[0] ? "force_identifier" : NULL;
  if (what) {
    xml_fail(x, GD_ERR_FORMAT, "ExternalForce '%s' (line %ld) has no <%s>", f->name, f->line, what);
    return;
  }
  /* OpenSim leaves these "Unassigned" when unset */
  if (!strcmp(f->point_id, "Unassigned")) f->point_id[0] = '\0';
  if (!strcmp(f->torque_id, "Unassigned")) f->torque_id[0] = '\0';
  if (!f->force_frame[0]) strcpy(f->force_frame, "ground");
  if (!f->point_frame[0]) strcpy(f->point_frame, "ground");
  f->side = body_side(f->body);
  x->el->n++;
}

static void XMLCALL on_end(void* ud, const XML_Char* tag) {
  XmlState* x = ud;
  (void)tag;
  if (x->field_depth == x->depth) {
    end_field(x);
    x->field = x->field_depth = 0;
  } else if (x->force_depth == x->depth) {
    end_force(x);
    x->force_depth = 0;
  } else if (x->loads_depth == x->depth) {
    x->loads_depth = 0;
  }
  x->depth--;
}

static void XMLCALL on_doctype(void* ud, const XML_Char* name, const XML_Char* sysid, const XML_Char* pubid,
                               int has_internal_subset) {
  (void)name, (void)sysid, (void)pubid, (void)has_internal_subset;
  xml_fail(ud, GD_ERR_FORMAT, "a DOCTYPE is not accepted in an ExternalLoads file");
}

static const XML_Memory_Handling_Suite xml_mem = {gdi_malloc, gdi_realloc, gdi_free};

gdStatus gd_extloads_parse(const char* data, size_t size, const char* name, gdExternalLoads* out, char* err,
                           size_t err_sz) {
  if (!out || (!data && size)) return gdi_errf(err, err_sz, GD_ERR_ARG, "gd_extloads_parse: NULL argument");
  if (!name) name = "<memory>";
  memset(out, 0, sizeof *out);
  GD_RETURN_IF(size > GD_XML_MAX, GD_ERR_FORMAT, err, err_sz, "%s: %zu bytes, more than the %zu accepted", name,
               size, GD_XML_MAX);
  XmlState x = {0};
  x.el = out;
  x.name = name;
  x.err = err;
  x.err_sz = err_sz;
  x.p = XML_ParserCreate_MM(NULL, &xml_mem, NULL);
  if (!x.p) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory for the XML parser", name);
  XML_SetUserData(x.p, &x);
  XML_SetElementHandler(x.p, on_start, on_end);
  XML_SetCharacterDataHandler(x.p, on_text);
  XML_SetStartDoctypeDeclHandler(x.p, on_doctype);
  if (XML_Parse(x.p, data ? data : "", (int)size, XML_TRUE) == XML_STATUS_ERROR && x.s == GD_OK) {
    enum XML_Error e = XML_GetErrorCode(x.p);
    x.s = gdi_errf(err, err_sz, e == XML_ERROR_NO_MEMORY ? GD_ERR_NOMEM : GD_ERR_FORMAT, "%s:%lu:%lu: XML: %s",
                   name, (unsigned long)XML_GetCurrentLineNumber(x.p),
                   (unsigned long)XML_GetCurrentColumnNumber(x.p) + 1, XML_ErrorString(e));
  }
  XML_ParserFree(x.p);
  if (x.s == GD_OK && !x.seen_loads)
    x.s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: no <ExternalLoads> element (not an OpenSim external loads file)",
                   name);
  if (x.s != GD_OK) memset(out, 0, sizeof *out);
  return x.s;
}

gdStatus gd_extloads_read(const char* path, gdExternalLoads* out, char* err, size_t err_sz) {
  if (!path || !out) return gdi_errf(err, err_sz, GD_ERR_ARG, "gd_extloads_read: NULL argument");
  memset(out, 0, sizeof *out);
  char* data;
  size_t size;
  GD_TRY(gdi_read_file(path, GD_XML_MAX, NULL, &data, &size, err, err_sz));
  gdStatus s = gd_extloads_parse(data, size, path, out, err, err_sz);
  gdi_free(data);
  return s;
}

/* ------------------------------------------------ forces onto the columns */

/* "xml:line: ExternalForce 'name'" or "mot: force set 'id'" for messages */
static void force_label(char* buf, size_t sz, const gdExternalForce* f, const char* xml_name, const gdTable* t) {
  if (xml_name) snprintf(buf, sz, "%s:%ld: ExternalForce '%s'", xml_name, f->line, f->name);
  else snprintf(buf, sz, "%s: force set '%s'", t->source ? t->source : "<table>", f->force_id);
}

/* columns <id>x, <id>y, <id>z (x or X ...) into c; what names them in messages */
static gdStatus id_columns(const gdTable* t, const char* id, const char* what, const char* label, long c[3],
                           char* err, size_t err_sz) {
  static const char ax[2][3] = {{'x', 'y', 'z'}, {'X', 'Y', 'Z'}};
  for (int a = 0; a < 3; a++) {
    char nm[160];
    c[a] = -1;
    for (int u = 0; u < 2 && c[a] < 0; u++) {
      snprintf(nm, sizeof nm, "%s%c", id, ax[u][a]);
      c[a] = gd_table_find(t, nm);
    }
    if (c[a] < 0) {
      snprintf(nm, sizeof nm, "%s%c", id, ax[0][a]);
      return gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: %s column '%s' is not in %s", label, what, nm,
                      t->source ? t->source : "the data file");
    }
  }
  return GD_OK;
}

static int is_ground(const char* frame) {
  return !strcmp(frame, "ground") || !strcmp(frame, "Ground") || !strcmp(frame, "/ground");
}

/* one enabled ExternalForce checked and resolved to columns */
static gdStatus force_wrench(const gdTable* t, const gdExternalForce* f, const char* xml_name, gdiWrench* w,
                             char* err, size_t err_sz) {
  char label[300];
  force_label(label, sizeof label, f, xml_name, t);
  GD_RETURN_IF(f->side < 0, GD_ERR_FORMAT, err, err_sz,
               "%s: applied_to_body '%s' is not a foot (calcn, toes, foot or talus with an _r or _l side); only "
               "loads on the feet are read",
               label, f->body);
  GD_RETURN_IF(!is_ground(f->force_frame), GD_ERR_UNSUPPORTED, err, err_sz,
               "%s: force_expressed_in_body '%s' is not supported (only forces expressed in ground)", label,
               f->force_frame);
  GD_RETURN_IF(!is_ground(f->point_frame), GD_ERR_UNSUPPORTED, err, err_sz,
               "%s: point_expressed_in_body '%s' is not supported (only points expressed in ground)", label,
               f->point_frame);
  GD_RETURN_IF(!f->point_id[0], GD_ERR_FORMAT, err, err_sz,
               "%s: no point_identifier: the point of application (centre of pressure) is needed", label);
  gdi_wrench_init(w);
  GD_TRY(id_columns(t, f->force_id, "force", label, w->f, err, err_sz));
  GD_TRY(id_columns(t, f->point_id, "point", label, w->p, err, err_sz));
  if (f->torque_id[0]) GD_TRY(id_columns(t, f->torque_id, "torque", label, w->m, err, err_sz));
  return GD_OK;
}

/* side from a conventional prefix: "" r_ R_ right_ -> right, 1_ l_ L_ left_ -> left */
static int prefix_side(const char* pre, size_t n) {
  if (n == 0) return GD_GRF_RIGHT;
  if (pre[n - 1] != '_') return -1;
  char b[16];
  if (n - 1 >= sizeof b) return -1;
  for (size_t i = 0; i + 1 < n; i++) b[i] = (char)tolower((unsigned char)pre[i]);
  b[n - 1] = '\0';
  if (!strcmp(b, "1")) return GD_GRF_LEFT;
  return side_token(b, n - 1);
}

/* conventional name of one force set whose force x column is name; 0 when it is not one */
static gdStatus conventional_set(const gdTable* t, const char* name, gdExternalForce* f, int* found, char* err,
                                 size_t err_sz) {
  static const char vx[] = "ground_force_vx";
  size_t n = strlen(name), k = sizeof vx - 1;
  *found = 0;
  if (n < k || strcmp(name + n - k, vx) || n - k >= 64) {
    /* ground_force_<s>_vx */
    const char* g = strstr(name, "ground_force_");
    if (!g || n < 4 || strcmp(name + n - 3, "_vx")) return GD_OK;
    const char* s = g + 13;
    size_t sl = (size_t)(name + n - 3 - s);
    char b[8];
    if (sl == 0 || sl >= sizeof b) return GD_OK;
    for (size_t i = 0; i < sl; i++) b[i] = (char)tolower((unsigned char)s[i]);
    int side = side_token(b, sl);
    if (side < 0) return GD_OK;
    memset(f, 0, sizeof *f);
    int pre = (int)(g - name);
    snprintf(f->force_id, sizeof f->force_id, "%.*sground_force_%.*s_v", pre, name, (int)sl, s);
    snprintf(f->point_id, sizeof f->point_id, "%.*sground_force_%.*s_p", pre, name, (int)sl, s);
    snprintf(f->torque_id, sizeof f->torque_id, "%.*sground_torque_%.*s_", pre, name, (int)sl, s);
    f->side = side;
  } else {
    int pre = (int)(n - k);
    memset(f, 0, sizeof *f);
    snprintf(f->force_id, sizeof f->force_id, "%.*sground_force_v", pre, name);
    snprintf(f->point_id, sizeof f->point_id, "%.*sground_force_p", pre, name);
    snprintf(f->torque_id, sizeof f->torque_id, "%.*sground_torque_", pre, name);
    f->side = prefix_side(name, (size_t)pre);
    GD_RETURN_IF(f->side < 0, GD_ERR_FORMAT, err, err_sz,
                 "%s: column '%s': the foot cannot be told from the prefix '%.*s' (right: none, r_, R_; left: 1_, "
                 "l_, L_); read the forces through their ExternalLoads .xml",
                 t->source ? t->source : "<table>", name, pre, name);
  }
  strcpy(f->body, f->side == GD_GRF_RIGHT ? "calcn_r" : "calcn_l");
  strcpy(f->force_frame, "ground");
  strcpy(f->point_frame, "ground");
  snprintf(f->name, sizeof f->name, "%.63s", f->force_id);
  char tx[160];
  snprintf(tx, sizeof tx, "%sx", f->torque_id);
  if (gd_table_find(t, tx) < 0) f->torque_id[0] = '\0';
  *found = 1;
  return GD_OK;
}

gdStatus gd_extloads_from_columns(const gdTable* t, gdExternalLoads* el, char* err, size_t err_sz) {
  if (!t || !el) return gdi_errf(err, err_sz, GD_ERR_ARG, "gd_extloads_from_columns: NULL argument");
  memset(el, 0, sizeof *el);
  const char* src = t->source ? t->source : "<table>";
  gdStatus s = GD_OK;
  for (size_t j = 0; s == GD_OK && j < t->ncols; j++) {
    gdExternalForce f;
    int found;
    s = conventional_set(t, t->col[j].name, &f, &found, err, err_sz);
    if (s != GD_OK || !found) continue;
    if (el->n == GD_EXTLOADS_MAX_FORCES)
      s = gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s: column '%s': more than %d force sets", src, t->col[j].name,
                   GD_EXTLOADS_MAX_FORCES);
    else
      el->force[el->n++] = f;
  }
  if (s == GD_OK && el->n == 0)
    s = gdi_errf(err, err_sz, GD_ERR_NODATA,
                 "%s: no ground reaction force columns (ground_force_vx, 1_ground_force_vx, ground_force_r_vx, ...)",
                 src);
  if (s != GD_OK) memset(el, 0, sizeof *el);
  return s;
}

gdStatus gd_grf_from_opensim_table(const gdTable* t, const gdExternalLoads* el, const char* xml_name,
                                   const gdGrfOptions* opts, gdGrf feet[2], char* err, size_t err_sz) {
  if (!t || !feet) return gdi_errf(err, err_sz, GD_ERR_ARG, "gd_grf_from_opensim_table: NULL argument");
  gdi_grf_feet_clear(feet);
  gdGrfOptions o;
  GD_TRY(gdi_grf_options(opts, &o, err, err_sz));
  static const char* const tnames[] = {"time", "time_s", NULL};
  long tc = gd_table_find_any(t, tnames);
  GD_RETURN_IF(tc < 0, GD_ERR_FORMAT, err, err_sz, "%s: no time column", t->source ? t->source : "<table>");
  gdExternalLoads conv;
  if (!el) {
    GD_TRY(gd_extloads_from_columns(t, &conv, err, err_sz));
    el = &conv;
    xml_name = NULL;
  }
  gdiWrench w[2][GD_EXTLOADS_MAX_FORCES];
  const gdExternalForce* first[2] = {NULL, NULL};
  size_t nw[2] = {0, 0};
  for (size_t k = 0; k < el->n && k < GD_EXTLOADS_MAX_FORCES; k++) {
    const gdExternalForce* f = &el->force[k];
    if (f->disabled) continue;
    gdiWrench wr;
    GD_TRY(force_wrench(t, f, xml_name, &wr, err, err_sz));
    if (!first[f->side]) first[f->side] = f;
    w[f->side][nw[f->side]++] = wr;
  }
  GD_RETURN_IF(!nw[0] && !nw[1], GD_ERR_NODATA, err, err_sz, "%s: no enabled ExternalForce",
               xml_name ? xml_name : (t->source ? t->source : "<table>"));
  int up = o.up_axis >= 0 ? o.up_axis : 1;
  for (int s = 0; s < 2; s++) {
    if (!nw[s]) continue;
    char src[160];
    if (nw[s] == 1)
      snprintf(src, sizeof src, "%.30s (%s '%.16s')", first[s]->body, xml_name ? "ExternalLoads" : ".mot",
               xml_name ? first[s]->name : first[s]->force_id);
    else
      snprintf(src, sizeof src, "%.30s (%s, %zu forces)", first[s]->body, xml_name ? "ExternalLoads" : ".mot",
               nw[s]);
    gdStatus st = gdi_grf_build(t, (size_t)tc, w[s], nw[s], up, o.threshold_N, s, src, &feet[s], err, err_sz);
    if (st != GD_OK) {
      gd_grf_free(&feet[0]);
      gd_grf_free(&feet[1]);
      return st;
    }
  }
  return GD_OK;
}

/* the datafile path: absolute, or relative to the XML's folder ('\' read as '/') */
static gdStatus data_path(const char* xml, const gdExternalLoads* el, char* out, size_t sz, char* err,
                          size_t err_sz) {
  GD_RETURN_IF(!el->datafile[0] || !strcmp(el->datafile, "Unassigned"), GD_ERR_FORMAT, err, err_sz,
               "%s: ExternalLoads has no <datafile> (the .mot holding the forces)", xml);
  char df[sizeof el->datafile];
  strcpy(df, el->datafile);
  for (char* c = df; *c; c++)
    if (*c == '\\') *c = '/';
  const char* slash = strrchr(xml, '/');
  int dir = df[0] == '/' || !slash ? 0 : (int)(slash - xml + 1);
  int n = snprintf(out, sz, "%.*s%s", dir, xml, df);
  GD_RETURN_IF(n < 0 || (size_t)n >= sz, GD_ERR_FORMAT, err, err_sz, "%s:%ld: <datafile> path too long", xml,
               el->datafile_line);
  return GD_OK;
}

gdStatus gd_grf_opensim_read(const char* path, const gdGrfOptions* opts, gdGrf feet[2], char* err,
                             size_t err_sz) {
  if (!path || !feet) return gdi_errf(err, err_sz, GD_ERR_ARG, "gd_grf_opensim_read: NULL argument");
  gdi_grf_feet_clear(feet);
  size_t n = strlen(path);
  int xml = n >= 4 && path[n - 4] == '.' && tolower((unsigned char)path[n - 3]) == 'x' &&
            tolower((unsigned char)path[n - 2]) == 'm' && tolower((unsigned char)path[n - 1]) == 'l';
  gdExternalLoads* el = NULL;
  char mot[4096];
  if (xml) {
    el = gdi_malloc(sizeof *el);
    if (!el) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", path);
    gdStatus s = gd_extloads_read(path, el, err, err_sz);
    if (s == GD_OK) s = data_path(path, el, mot, sizeof mot, err, err_sz);
    if (s != GD_OK) {
      gdi_free(el);
      return s;
    }
  } else {
    snprintf(mot, sizeof mot, "%s", path);
  }
  gdTable* t = NULL;
  gdStatus s = gd_opensim_read(mot, &t, err, err_sz);
  if (s != GD_OK && xml) {
    /* say which XML named the file */
    char inner[512];
    snprintf(inner, sizeof inner, "%s", err ? err : "");
    gdi_errf(err, err_sz, s, "%s:%ld: <datafile>: %s", path, el->datafile_line, inner);
  }
  if (s == GD_OK) s = gd_grf_from_opensim_table(t, el, xml ? path : NULL, opts, feet, err, err_sz);
  gd_table_free(t);
  gdi_free(el);
  return s;
}
