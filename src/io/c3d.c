/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: C3D reader (see include/gaitdyn/io/c3d.h).
 *
 * Layout (c3d.org "The C3D File Format User Guide"; cross-checked against the
 * c3d.org sample files): 512-byte blocks; header block (16-bit words: word 1
 * byte 1 = first parameter block, word 2 = points, word 3 = analog values per
 * frame, words 4-5 = first/last frame, word 6 = max gap, words 7-8 = scale,
 * word 9 = data start block, word 10 = analog samples per frame, words 11-12 =
 * frame rate, words 151-234 = header events); parameter section (4-byte
 * header whose byte 3 = block count and byte 4 = 83 + processor, then records
 * [name length (negative = locked), group id (negative = group), name,
 * int16 offset to the next record counted from the offset word itself,
 * then for a group: description; for a parameter: type, ndim, dims, data,
 * description]); data section (per frame: points X Y Z residual-word, then
 * analog samples sample-major).
 *
 * Every read is bounds-checked against the file size; the whole file is
 * parsed and decoded once at open. */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/io/c3d.h"
#include "core/internal.h"
#include "io_internal.h"

#define BLOCK 512

typedef struct c3dGroup {
  char name[129]; /* up to 128 characters (name length byte -128) */
  const char* desc;
  int id;
  int locked;
} c3dGroup;

/* arena chunk for the handle's small allocations (names, values) */
typedef struct arenaChunk {
  struct arenaChunk* next;
} arenaChunk;

struct gdC3d {
  char name[256];
  unsigned char* buf; /* the whole file */
  size_t size;
  gdC3dInfo info;
  arenaChunk* arena;
  c3dGroup* groups;
  gdC3dParam* params;
  const char** point_labels;
  double* xyz;   /* frames*points*3 */
  double* resid; /* frames*points */
  int* cams;     /* frames*points */
  const char** analog_labels;
  const char** analog_units;
  double* analog; /* samples*channels */
  gdC3dEvent* events;
  gdC3dPlate* plates;
  char warn[2048]; /* what was repaired, one line each */
  struct damaged {
    int gid;
    char name[129];
    int ndim, dim[7];
    size_t need, have;
  } damaged[16]; /* parameters whose data overrun their record (dropped) */
  int ndamaged;
};

/* ------------------------------------------------------------------------ */
/* small helpers */

/* add a line to the handle's warnings (what was repaired); cut when full */
#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static void warnf(gdC3d* c, const char* fmt, ...) {
  size_t n = strlen(c->warn);
  if (n + 2 >= sizeof c->warn) return;
  if (n) c->warn[n++] = '\n';
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(c->warn + n, sizeof c->warn - n, fmt, ap);
  va_end(ap);
  c->info.warning_count++;
}

static void* arena_alloc(gdC3d* c, size_t n) {
  arenaChunk* a = gdi_malloc(sizeof(arenaChunk) + n + 16);
  if (!a) return NULL;
  a->next = c->arena;
  c->arena = a;
  /* keep the payload aligned for doubles */
  return (void*)((char*)a + ((sizeof(arenaChunk) + 15) & ~(size_t)15));
}

static char* arena_strndup(gdC3d* c, const unsigned char* s, size_t n) {
  char* r = arena_alloc(c, n + 1);
  if (!r) return NULL;
  memcpy(r, s, n);
  r[n] = 0;
  return r;
}

static int ieq(const char* a, const char* b) {
  for (; *a && *b; a++, b++)
    if (toupper((unsigned char)*a) != toupper((unsigned char)*b)) return 0;
  return *a == *b;
}

/* trimmed copy of n bytes (trailing blanks/NULs removed, stops at NUL) */
static char* trim_dup(gdC3d* c, const char* s, size_t n) {
  size_t len = 0;
  while (len < n && s[len]) len++;
  while (len && (s[len - 1] == ' ' || s[len - 1] == '\t')) len--;
  size_t b = 0;
  while (b < len && s[b] == ' ') b++;
  return arena_strndup(c, (const unsigned char*)s + b, len - b);
}

static unsigned rd_u16(const gdC3d* c, size_t off) {
  const unsigned char* b = c->buf + off;
  if (c->info.processor == GD_C3D_MIPS) return ((unsigned)b[0] << 8) | b[1];
  return b[0] | ((unsigned)b[1] << 8);
}

static int rd_i16(const gdC3d* c, size_t off) {
  unsigned u = rd_u16(c, off);
  return u >= 0x8000u ? (int)u - 0x10000 : (int)u;
}

/* DEC (VAX F) float: bytes b0 b1 b2 b3 hold the 16-bit words of
 * [sign | exponent(8, bias 128) | mantissa(23)] high word first, each word
 * little-endian; value = (-1)^s * 0.1m (binary) * 2^(e-128); e = 0 is zero. */
static double dec_float(const unsigned char* b) {
  uint32_t u = (uint32_t)b[2] | ((uint32_t)b[3] << 8) | ((uint32_t)b[0] << 16) | ((uint32_t)b[1] << 24);
  int e = (int)((u >> 23) & 0xffu);
  if (e == 0) return 0.0;
  double m = 0.5 + (double)(u & 0x7fffffu) / 16777216.0;
  double v = ldexp(m, e - 128);
  return (u >> 31) ? -v : v;
}

static double rd_f32(const gdC3d* c, size_t off) {
  const unsigned char* b = c->buf + off;
  if (c->info.processor == GD_C3D_DEC) return dec_float(b);
  uint32_t u;
  if (c->info.processor == GD_C3D_MIPS)
    u = ((uint32_t)b[0] << 24) | ((uint32_t)b[1] << 16) | ((uint32_t)b[2] << 8) | b[3];
  else
    u = (uint32_t)b[0] | ((uint32_t)b[1] << 8) | ((uint32_t)b[2] << 16) | ((uint32_t)b[3] << 24);
  float f;
  memcpy(&f, &u, sizeof f);
  return (double)f;
}

/* ------------------------------------------------------------------------ */
/* parameter section */

/* The records are read up to the declared block count, or on to the data
 * start of the header when they run past it (Vicon Workstation 5.2 writes
 * such files: said in a warning). A parameter whose dimensions need more data
 * than its record holds is dropped and listed in c->damaged (parse() decides
 * whether the file can be read without it). */
static gdStatus parse_params(gdC3d* c, size_t pstart, size_t data_off, char* err, size_t err_sz) {
  const char* fn = c->name;
  const unsigned char* b = c->buf;
  size_t limit = c->size, declared = c->size, reached = pstart + 4;
  int nblocks = b[pstart + 2];
  c->info.param_blocks = nblocks;
  if (nblocks > 0 && pstart + (size_t)nblocks * BLOCK < limit) declared = limit = pstart + (size_t)nblocks * BLOCK;
  if (data_off > limit) limit = data_off < c->size ? data_off : c->size;

  /* first pass: count records so arrays can be sized */
  int cap_groups = 0, cap_params = 0;
  for (int pass = 0; pass < 2; pass++) {
    size_t p = pstart + 4;
    int ng = 0, np = 0;
    if (pass == 1) {
      c->groups = gdi_calloc((size_t)cap_groups + 1, sizeof(c3dGroup));
      c->params = gdi_calloc((size_t)cap_params + 1, sizeof(gdC3dParam));
      if (!c->groups || !c->params) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", fn);
    }
    while (p + 2 <= limit) {
      int nlen = (signed char)b[p];
      int gid = (signed char)b[p + 1];
      if (nlen == 0 || gid == 0) break;
      int n = abs(nlen);
      size_t q = p + 2 + (size_t)n;
      GD_RETURN_IF(q + 2 > limit, GD_ERR_FORMAT, err, err_sz,
                   "%s: byte %zu: parameter record name runs past the parameter section", fn, p);
      int off = rd_i16(c, q);
      size_t next = off > 0 ? q + (size_t)off : 0;
      GD_RETURN_IF(off < 0, GD_ERR_FORMAT, err, err_sz,
                   "%s: byte %zu: negative next-record pointer %d (expected a forward offset)", fn, q, off);
      GD_RETURN_IF(off > 0 && (off < 2 || next > limit), GD_ERR_FORMAT, err, err_sz,
                   "%s: byte %zu: next-record pointer %d points outside the parameter section", fn, q, off);
      size_t body = q + 2;
      size_t body_end = off > 0 ? next : limit;
      size_t rec_end = off > 0 ? next : body + 1; /* the last record: to the end of its data */
      if (gid < 0) {
        /* group: description length and text (clamped to the record) */
        if (pass == 1) {
          c3dGroup* g = &c->groups[ng];
          memcpy(g->name, b + p + 2, (size_t)n);
          g->name[n] = 0;
          g->id = -gid;
          g->locked = nlen < 0;
          size_t dl = body < body_end ? b[body] : 0;
          if (body + 1 + dl > body_end) dl = body + 1 <= body_end ? body_end - body - 1 : 0;
          g->desc = arena_strndup(c, b + body + 1, dl);
          if (!g->desc) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", fn);
        }
        ng++;
      } else {
        /* parameter: type, dimensions, data, description */
        GD_RETURN_IF(body + 2 > body_end, GD_ERR_FORMAT, err, err_sz,
                     "%s: byte %zu: parameter record too short for its type and dimensions", fn, p);
        int type = (signed char)b[body];
        int ndim = b[body + 1];
        GD_RETURN_IF(type != -1 && type != 1 && type != 2 && type != 4, GD_ERR_FORMAT, err, err_sz,
                     "%s: byte %zu: parameter type %d (expected -1, 1, 2 or 4)", fn, body, type);
        GD_RETURN_IF(ndim > 7, GD_ERR_FORMAT, err, err_sz,
                     "%s: byte %zu: %d dimensions (expected at most 7)", fn, body + 1, ndim);
        GD_RETURN_IF(body + 2 + (size_t)ndim > body_end, GD_ERR_FORMAT, err, err_sz,
                     "%s: byte %zu: parameter dimensions run past the record", fn, body + 2);
        /* dimensions are unsigned bytes (a dimension of 128..255 is valid) */
        size_t count = 1;
        for (int k = 0; k < ndim; k++) count *= b[body + 2 + k];
        size_t data = body + 2 + (size_t)ndim;
        size_t nbytes = count * (size_t)abs(type);
        if (off == 0) rec_end = data + (nbytes < body_end - data ? nbytes : body_end - data);
        if (nbytes > body_end - data) {
          if (pass == 1 && c->ndamaged < (int)(sizeof c->damaged / sizeof c->damaged[0])) {
            struct damaged* d = &c->damaged[c->ndamaged++];
            d->gid = gid;
            memcpy(d->name, b + p + 2, (size_t)n);
            d->name[n] = 0;
            d->ndim = ndim;
            for (int k = 0; k < ndim; k++) d->dim[k] = b[body + 2 + k];
            d->need = nbytes;
            d->have = body_end - data;
          }
        } else if (pass == 1) {
          gdC3dParam* pr = &c->params[np];
          char* name = arena_strndup(c, b + p + 2, (size_t)n);
          if (!name) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", fn);
          pr->name = name;
          pr->group_id = gid;
          pr->type = (gdC3dType)type;
          pr->locked = nlen < 0;
          pr->ndim = ndim;
          for (int k = 0; k < ndim; k++) pr->dim[k] = b[body + 2 + k];
          pr->count = count;
          size_t de = data + nbytes;
          size_t dl = de < body_end ? b[de] : 0;
          if (de + 1 + dl > body_end) dl = de + 1 <= body_end ? body_end - de - 1 : 0;
          pr->description = arena_strndup(c, b + de + 1, dl);
          if (!pr->description) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", fn);
          if (type == -1) {
            pr->text = (const char*)b + data;
          } else {
            double* v = arena_alloc(c, (count ? count : 1) * sizeof(double));
            if (!v) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", fn);
            for (size_t k = 0; k < count; k++) {
              if (type == 1) v[k] = b[data + k];
              else if (type == 2) v[k] = rd_i16(c, data + 2 * k);
              else v[k] = rd_f32(c, data + 4 * k);
            }
            pr->values = v;
          }
        }
        if (nbytes <= body_end - data) np++;
      }
      if (rec_end > reached) reached = rec_end;
      if (off == 0) break;
      p = next;
    }
    cap_groups = ng;
    cap_params = np;
    if (pass == 1) {
      c->info.group_count = ng;
      c->info.param_count = np;
    }
  }
  if (reached > declared)
    warnf(c,
          "the parameter section runs to byte %zu, past its declared %d blocks (byte %zu), and ends before the data "
          "start: read in full",
          reached, nblocks, declared);
  /* resolve group names */
  for (int i = 0; i < c->info.param_count; i++) {
    c->params[i].group = "";
    for (int g = 0; g < c->info.group_count; g++)
      if (c->groups[g].id == c->params[i].group_id) {
        c->params[i].group = c->groups[g].name;
        break;
      }
  }
  return GD_OK;
}

/* ------------------------------------------------------------------------ */
/* parameter lookup */

const gdC3dParam* gd_c3d_param(const gdC3d* c, const char* group, const char* name) {
  if (!c || !group || !name) return NULL;
  for (int i = 0; i < c->info.param_count; i++)
    if (ieq(c->params[i].group, group) && ieq(c->params[i].name, name)) return &c->params[i];
  return NULL;
}

const gdC3dParam* gd_c3d_param_at(const gdC3d* c, int i) {
  if (!c || i < 0 || i >= c->info.param_count) return NULL;
  return &c->params[i];
}

const char* gd_c3d_group(const gdC3d* c, int i, const char** description, int* id, int* locked) {
  if (!c || i < 0 || i >= c->info.group_count) return NULL;
  if (description) *description = c->groups[i].desc;
  if (id) *id = c->groups[i].id;
  if (locked) *locked = c->groups[i].locked;
  return c->groups[i].name;
}

/* number of dim[0]-wide strings in a CHAR parameter */
static size_t str_count(const gdC3dParam* p) {
  if (p->ndim == 0) return 1;
  if (p->dim[0] == 0) return 0;
  return p->count / (size_t)p->dim[0];
}

static size_t str_width(const gdC3dParam* p) { return p->ndim == 0 ? 1 : (size_t)p->dim[0]; }

gdStatus gd_c3d_param_string(const gdC3dParam* p, size_t i, char* buf, size_t buf_sz) {
  if (!p || !buf || !buf_sz) return GD_ERR_ARG;
  buf[0] = 0;
  if (p->type != GD_C3D_CHAR || i >= str_count(p)) return GD_ERR_ARG;
  size_t w = str_width(p);
  const char* s = p->text + i * w;
  size_t len = 0;
  while (len < w && s[len]) len++;
  while (len && (s[len - 1] == ' ' || s[len - 1] == '\t')) len--;
  size_t b0 = 0;
  while (b0 < len && s[b0] == ' ') b0++;
  len -= b0;
  if (len >= buf_sz) len = buf_sz - 1;
  memcpy(buf, s + b0, len);
  buf[len] = 0;
  return GD_OK;
}

/* first value of a numeric parameter, or def */
static double pnum(const gdC3d* c, const char* g, const char* n, double def) {
  const gdC3dParam* p = gd_c3d_param(c, g, n);
  if (!p || p->type == GD_C3D_CHAR || p->count == 0) return def;
  return p->values[0];
}

/* element i of the concatenation BASE, BASE2, BASE3... (C3D's way to go past
 * 255 entries); numeric: writes *v; CHAR: returns the trimmed string */
static const gdC3dParam* pcat(const gdC3d* c, const char* g, const char* base, size_t i, size_t* local) {
  char nm[40];
  for (int k = 1; k <= 64; k++) {
    if (k == 1) snprintf(nm, sizeof nm, "%s", base);
    else snprintf(nm, sizeof nm, "%s%d", base, k);
    const gdC3dParam* p = gd_c3d_param(c, g, nm);
    if (!p) return NULL;
    size_t n = p->type == GD_C3D_CHAR ? str_count(p) : p->count;
    if (i < n) {
      *local = i;
      return p;
    }
    i -= n;
  }
  return NULL;
}

static double pcat_num(const gdC3d* c, const char* g, const char* base, size_t i, double def) {
  size_t l;
  const gdC3dParam* p = pcat(c, g, base, i, &l);
  if (!p || p->type == GD_C3D_CHAR) return def;
  return p->values[l];
}

static char* pcat_str(gdC3d* c, const char* g, const char* base, size_t i) {
  size_t l;
  const gdC3dParam* p = pcat(c, g, base, i, &l);
  if (!p || p->type != GD_C3D_CHAR) return arena_strndup(c, (const unsigned char*)"", 0);
  return trim_dup(c, p->text + l * str_width(p), str_width(p));
}

static double unit_to_m(const char* u) {
  if (ieq(u, "mm")) return 0.001;
  if (ieq(u, "cm")) return 0.01;
  if (ieq(u, "m")) return 1.0;
  if (ieq(u, "in")) return 0.0254;
  return 1.0;
}

/* non-negative integer from an int16 parameter that may hold 32768..65535
 * (stored negative); absurd or non-finite values map into [0, 2e9] */
static double as_u16(double v) {
  if (!(v > -65536.0)) return 0;
  if (v < 0) return v + 65536.0;
  return v > 2e9 ? 2e9 : v;
}

/* a parameter value as an integer clamped to [lo, hi] (NaN -> lo), so no
 * out-of-range float-to-integer conversion can happen */
static long to_long(double v, long lo, long hi) {
  if (!(v >= (double)lo)) return lo;
  if (v > (double)hi) return hi;
  return (long)v;
}

/* ------------------------------------------------------------------------ */
/* events */

static int event_cmp(const void* a, const void* b) {
  double ta = ((const gdC3dEvent*)a)->time, tb = ((const gdC3dEvent*)b)->time;
  return (ta > tb) - (ta < tb);
}

static gdStatus load_events(gdC3d* c) {
  const gdC3dParam* times = gd_c3d_param(c, "EVENT", "TIMES");
  const gdC3dParam* labels = gd_c3d_param(c, "EVENT", "LABELS");
  long n = 0;
  if (times && times->type != GD_C3D_CHAR && times->count >= 2) {
    n = to_long(pnum(c, "EVENT", "USED", -1), -1, 1000000000L);
    if (n < 0) n = (long)(times->count / 2);
    if ((size_t)n > times->count / 2) n = (long)(times->count / 2);
  }
  if (n > 0) {
    c->events = gdi_calloc((size_t)n, sizeof(gdC3dEvent));
    if (!c->events) return GD_ERR_NOMEM;
    for (long i = 0; i < n; i++) {
      gdC3dEvent* e = &c->events[i];
      e->time = times->values[2 * i] * 60.0 + times->values[2 * i + 1];
      e->label = pcat_str(c, "EVENT", "LABELS", (size_t)i);
      e->context = pcat_str(c, "EVENT", "CONTEXTS", (size_t)i);
      e->description = pcat_str(c, "EVENT", "DESCRIPTIONS", (size_t)i);
      if (!e->label || !e->context || !e->description) return GD_ERR_NOMEM;
    }
  } else if (!labels) {
    /* header events: word 151 count (<= 18), words 153-188 times,
     * words 199-234 four-character labels */
    n = (long)rd_u16(c, 300);
    if (n > 18) n = 0;
    if (n > 0) {
      c->events = gdi_calloc((size_t)n, sizeof(gdC3dEvent));
      if (!c->events) return GD_ERR_NOMEM;
      for (long i = 0; i < n; i++) {
        gdC3dEvent* e = &c->events[i];
        e->time = rd_f32(c, 304 + 4 * (size_t)i);
        e->label = trim_dup(c, (const char*)c->buf + 396 + 4 * i, 4);
        e->context = arena_strndup(c, (const unsigned char*)"", 0);
        e->description = e->context;
        if (!e->label || !e->context) return GD_ERR_NOMEM;
      }
    }
  }
  if (n > 1) qsort(c->events, (size_t)n, sizeof(gdC3dEvent), event_cmp);
  c->info.event_count = (int)n;
  return GD_OK;
}

/* ------------------------------------------------------------------------ */
/* force platforms */

/* moment-channel unit to N·m per unit */
static double moment_factor(const char* u, double point_to_m) {
  if (ieq(u, "Nmm") || ieq(u, "N.mm") || ieq(u, "N*mm") || ieq(u, "N-mm")) return 0.001;
  if (ieq(u, "Nm") || ieq(u, "N.m") || ieq(u, "N*m") || ieq(u, "N-m")) return 1.0;
  return point_to_m; /* N times the point unit */
}

static void cross3(double r[3], const double a[3], const double b[3]) {
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}

static int unit3(double v[3]) {
  double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(n > 0)) return 0;
  v[0] /= n, v[1] /= n, v[2] /= n;
  return 1;
}

/* force, moment about the surface centre (N, N·m) and centre of pressure
 * (m, NaN below fz_min) of one analog sample a, in the plate frame */
static void plate_sample(const gdC3dPlate* pl, const double* a, double lf, double mf, double fz_min,
                         double F[3], double M[3], double P[2]) {
  double org[3] = {pl->origin[0] * lf, pl->origin[1] * lf, pl->origin[2] * lf};
  double t[3] = {0, 0, 0};
  if (pl->type == 1) {
    /* Fx Fy Fz, centre of pressure Px Py on the surface (plate frame, from
     * the surface centre) and Tz the free moment: the same wrench about the
     * surface centre is M = (Px, Py, 0) x F + (0, 0, Tz) */
    double r[3] = {a[pl->channel[3]] * pl->cop_to_m, a[pl->channel[4]] * pl->cop_to_m, 0};
    for (int j = 0; j < 3; j++) F[j] = a[pl->channel[j]];
    cross3(M, r, F);
    M[2] += a[pl->channel[5]] * mf;
  } else if (pl->type == 3) {
    /* Kistler: fx12 fx34 fy14 fy23 fz1 fz2 fz3 fz4, sensor offsets a, b in
     * ORIGIN x, y and az0 in ORIGIN z (Kistler type 9281 manual) */
    double ch[8];
    for (int k = 0; k < 8; k++) ch[k] = a[pl->channel[k]];
    F[0] = ch[0] + ch[1];
    F[1] = ch[2] + ch[3];
    F[2] = ch[4] + ch[5] + ch[6] + ch[7];
    M[0] = org[1] * (ch[4] + ch[5] - ch[6] - ch[7]);
    M[1] = org[0] * (ch[5] + ch[6] - ch[4] - ch[7]);
    M[2] = org[1] * (ch[1] - ch[0]) + org[0] * (ch[2] - ch[3]);
    double oz[3] = {0, 0, org[2]};
    cross3(t, F, oz);
  } else {
    /* types 2 and 4: Fx Fy Fz Mx My Mz about the transducer origin, type 4
     * through the 6x6 calibration matrix; moment moved to the surface
     * centre: M_c = M_o + F x origin */
    double raw[6], d[6];
    for (int k = 0; k < 6; k++) raw[k] = a[pl->channel[k]];
    if (pl->type == 4) {
      for (int r = 0; r < 6; r++) {
        d[r] = 0;
        for (int k = 0; k < 6; k++) d[r] += pl->cal[r][k] * raw[k];
      }
    } else {
      memcpy(d, raw, sizeof d);
    }
    for (int j = 0; j < 3; j++) {
      F[j] = d[j];
      M[j] = d[3 + j] * mf;
    }
    cross3(t, F, org);
  }
  for (int j = 0; j < 3; j++) M[j] += t[j];
  /* centre of pressure on the surface, plate frame: (-My/Fz, Mx/Fz) */
  P[0] = P[1] = NAN;
  if (fabs(F[2]) >= fz_min && F[2] != 0) {
    P[0] = -M[1] / F[2];
    P[1] = M[0] / F[2];
  }
}

/* fraction of loaded samples (|Fz| above 20 % of its peak) whose centre of
 * pressure lies within 1.5 half-diagonals of the plate centre */
static double cop_on_plate(const gdC3d* c, const gdC3dPlate* pl, double mf) {
  double lf = c->info.point_to_m, half = 0;
  for (int k = 0; k < 4; k++) {
    double d2 = 0;
    for (int j = 0; j < 3; j++) {
      double m = 0;
      for (int q = 0; q < 4; q++) m += pl->corners[q][j] / 4.0;
      d2 += (pl->corners[k][j] - m) * (pl->corners[k][j] - m);
    }
    if (sqrt(d2) * lf > half) half = sqrt(d2) * lf;
  }
  long n = c->info.frame_count * c->info.analog_per_frame;
  size_t na = (size_t)c->info.analog_count;
  double F[3], M[3], P[2], fzmax = 0;
  for (long s = 0; s < n; s++) {
    plate_sample(pl, c->analog + (size_t)s * na, lf, mf, INFINITY, F, M, P);
    if (fabs(F[2]) > fzmax) fzmax = fabs(F[2]);
  }
  if (!(fzmax > 0) || !(half > 0)) return 1.0;
  long in = 0, tot = 0;
  for (long s = 0; s < n; s++) {
    plate_sample(pl, c->analog + (size_t)s * na, lf, mf, 0.2 * fzmax, F, M, P);
    if (isnan(P[0])) continue;
    tot++;
    if (hypot(P[0], P[1]) <= 1.5 * half) in++;
  }
  return tot ? (double)in / (double)tot : 1.0;
}


static gdStatus load_plates(gdC3d* c) {
  const gdC3dParam* type = gd_c3d_param(c, "FORCE_PLATFORM", "TYPE");
  const gdC3dParam* chan = gd_c3d_param(c, "FORCE_PLATFORM", "CHANNEL");
  const gdC3dParam* corn = gd_c3d_param(c, "FORCE_PLATFORM", "CORNERS");
  const gdC3dParam* orig = gd_c3d_param(c, "FORCE_PLATFORM", "ORIGIN");
  const gdC3dParam* cal = gd_c3d_param(c, "FORCE_PLATFORM", "CAL_MATRIX");
  long n = to_long(pnum(c, "FORCE_PLATFORM", "USED", 0), 0, 1000000L);
  if (n <= 0 || !type || !chan || !corn || type->type == GD_C3D_CHAR || chan->type == GD_C3D_CHAR ||
      corn->type == GD_C3D_CHAR)
    return GD_OK;
  size_t nch = chan->ndim >= 1 ? (size_t)chan->dim[0] : 6;
  if (nch == 0) return GD_OK;
  /* only the plates that the parameters describe completely */
  if ((size_t)n > type->count) n = (long)type->count;
  if ((size_t)n > chan->count / nch) n = (long)(chan->count / nch);
  if ((size_t)n > corn->count / 12) n = (long)(corn->count / 12);
  if (n <= 0) return GD_OK;
  c->plates = gdi_calloc((size_t)n, sizeof(gdC3dPlate));
  if (!c->plates) return GD_ERR_NOMEM;
  for (long i = 0; i < n; i++) {
    gdC3dPlate* pl = &c->plates[i];
    pl->type = (int)to_long(type->values[i], -1, 1000);
    for (int k = 0; k < 8; k++) {
      pl->channel[k] = -1;
      if ((size_t)k < nch) {
        long ch = to_long(chan->values[(size_t)i * nch + (size_t)k], 0, 1000000000L);
        if (ch >= 1 && ch <= c->info.analog_count) pl->channel[k] = (int)(ch - 1);
      }
    }
    for (int k = 0; k < 4; k++)
      for (int j = 0; j < 3; j++) pl->corners[k][j] = corn->values[(size_t)i * 12 + (size_t)k * 3 + (size_t)j];
    if (orig && orig->type != GD_C3D_CHAR && orig->count >= (size_t)(i + 1) * 3)
      for (int j = 0; j < 3; j++) pl->origin[j] = orig->values[(size_t)i * 3 + (size_t)j];
    /* ORIGIN points from the transducer to the surface centre; its z is
     * below the surface (some writers store it with the opposite sign) */
    if (pl->origin[2] > 0)
      for (int j = 0; j < 3; j++) pl->origin[j] = -pl->origin[j];
    for (int r = 0; r < 6; r++)
      for (int k = 0; k < 6; k++) pl->cal[r][k] = r == k;
    /* CAL_MATRIX(6,6,n), first index fastest = output load r (Fx..Mz), second
     * = input channel k (c3d.org sample_10 readme: the moment *columns* carry
     * the x1000 to N·mm; the transposed reading gives a 687 N plate load with
     * Fy = 347 N where TYPE-2 of the same trial gives 398 N, Fy = -10 N) */
    if (pl->type == 4 && cal && cal->type != GD_C3D_CHAR && cal->ndim >= 2 && cal->dim[0] == 6 &&
        cal->dim[1] == 6 && cal->count >= (size_t)(i + 1) * 36)
      for (int r = 0; r < 6; r++)
                for (int k = 0; k < 6; k++) pl->cal[r][k] = cal->values[(size_t)i * 36 + (size_t)k * 6 + (size_t)r];
    /* moment unit: declared, checked against the plate size */
    pl->moment_to_Nm = 1.0;
    pl->cop_to_m = c->info.point_to_m;
    int complete = pl->type >= 1 && pl->type <= 4;
    for (int k = 0; k < (pl->type == 3 ? 8 : 6); k++)
      if (pl->channel[k] < 0) complete = 0;
    if (pl->type == 4 && !(cal && cal->type != GD_C3D_CHAR && cal->ndim >= 2 && cal->dim[0] == 6 &&
                           cal->dim[1] == 6 && cal->count >= (size_t)(i + 1) * 36))
      complete = 0;
    pl->complete = complete;
    if (complete && pl->type == 1) {
      /* centre of pressure in its channels' length unit (else the point unit), Tz as a moment */
      const char* cu = c->analog_units[pl->channel[3]];
      if (ieq(cu, "mm") || ieq(cu, "cm") || ieq(cu, "m") || ieq(cu, "in")) pl->cop_to_m = unit_to_m(cu);
      pl->moment_to_Nm = moment_factor(c->analog_units[pl->channel[5]], c->info.point_to_m);
    } else if (complete && pl->type != 3) {
      double mf = moment_factor(c->analog_units[pl->channel[3]], c->info.point_to_m);
      pl->moment_to_Nm = mf;
      if (cop_on_plate(c, pl, mf) < 0.5) {
        if (cop_on_plate(c, pl, mf * 0.001) >= 0.5) pl->moment_to_Nm = mf * 0.001;
        else if (cop_on_plate(c, pl, mf * 1000.0) >= 0.5) pl->moment_to_Nm = mf * 1000.0;
      }
    }
  }
  c->info.force_plate_count = (int)n;
  return GD_OK;
}

/* ------------------------------------------------------------------------ */
/* open */

/* A parameter dropped because its data overrun its record: refused when the
 * data cannot be decoded without it (POINT USED/SCALE/RATE/DATA_START/FRAMES;
 * ANALOG USED/RATE/SCALE/OFFSET/GEN_SCALE/FORMAT while analog channels are
 * used), else a warning. */
static gdStatus check_damaged(gdC3d* c, long ach, long h_analog, char* err, size_t err_sz) {
  static const char* const point_need[] = {"USED", "SCALE", "RATE", "DATA_START", "FRAMES", NULL};
  static const char* const analog_need[] = {"USED", "RATE", "SCALE", "OFFSET", "GEN_SCALE", "FORMAT", NULL};
  for (int i = 0; i < c->ndamaged; i++) {
    const struct damaged* d = &c->damaged[i];
    const char* g = "?";
    for (int k = 0; k < c->info.group_count; k++)
      if (c->groups[k].id == d->gid) g = c->groups[k].name;
    char dims[48] = "";
    size_t n = 0;
    for (int k = 0; k < d->ndim && n < sizeof dims; k++)
      n += (size_t)snprintf(dims + n, sizeof dims - n, k ? ",%d" : "[%d", d->dim[k]);
    if (n && n < sizeof dims) snprintf(dims + n, sizeof dims - n, "]");
    int need = 0;
    for (int k = 0; ieq(g, "POINT") && point_need[k]; k++) need |= ieq(d->name, point_need[k]);
    for (int k = 0; ieq(g, "ANALOG") && (ach > 0 || h_analog > 0) && analog_need[k]; k++)
      need |= ieq(d->name, analog_need[k]);
    GD_RETURN_IF(need, GD_ERR_FORMAT, err, err_sz,
                 "%s: %s:%s %s needs %zu bytes of data but its record holds %zu: the data cannot be decoded without "
                 "it",
                 c->name, g, d->name, dims, d->need, d->have);
    warnf(c, "%s:%s %s needs %zu bytes of data but its record holds %zu: ignored%s", g, d->name, dims, d->need, d->have,
          ieq(g, "ANALOG") && ach == 0 ? " (ANALOG:USED is 0)" : "");
  }
  return GD_OK;
}

static gdStatus parse(gdC3d* c, char* err, size_t err_sz) {
  const char* fn = c->name;
  const unsigned char* b = c->buf;
  GD_RETURN_IF(c->size < BLOCK, GD_ERR_FORMAT, err, err_sz,
               "%s: byte 0: file has %zu bytes, shorter than the 512-byte C3D header", fn, c->size);
  int pb = b[0];
  GD_RETURN_IF(pb < 2, GD_ERR_FORMAT, err, err_sz,
               "%s: byte 0: parameter block pointer %d (expected >= 2, the block after the header)", fn, pb);
  size_t pstart = (size_t)(pb - 1) * BLOCK;
  GD_RETURN_IF(pstart + 4 > c->size, GD_ERR_FORMAT, err, err_sz,
               "%s: byte 0: parameter block %d lies beyond the end of the file (%zu bytes)", fn, pb, c->size);
  int proc = b[pstart + 3];
  GD_RETURN_IF(proc < 84 || proc > 86, GD_ERR_FORMAT, err, err_sz,
               "%s: byte %zu: processor type %d (expected 84 Intel, 85 DEC or 86 SGI/MIPS; is this a C3D file?)",
               fn, pstart + 3, proc);
  c->info.processor = (gdC3dProcessor)proc;
  c->info.header_param_block = pb;
  size_t hdr_data = (size_t)rd_u16(c, 16);
  GD_TRY(parse_params(c, pstart, hdr_data > 1 ? (hdr_data - 1) * BLOCK : 0, err, err_sz));

  /* header words (1-based word w at byte 2(w-1)) */
  long h_points = (long)rd_u16(c, 2);
  long h_analog = (long)rd_u16(c, 4);
  long h_first = (long)rd_u16(c, 6);
  long h_last = (long)rd_u16(c, 8);
  c->info.max_gap = (int)rd_u16(c, 10);
  double h_scale = rd_f32(c, 12);
  long h_start = (long)rd_u16(c, 16);
  long h_aper = (long)rd_u16(c, 18);
  double h_rate = rd_f32(c, 20);

  /* points */
  double used = as_u16(pnum(c, "POINT", "USED", (double)h_points));
  GD_RETURN_IF(used > 65535, GD_ERR_FORMAT, err, err_sz, "%s: POINT:USED %.0f (expected 0..65535)", fn, used);
  c->info.point_count = (int)used;
  c->info.point_scale = pnum(c, "POINT", "SCALE", h_scale);
  GD_RETURN_IF(!isfinite(c->info.point_scale), GD_ERR_FORMAT, err, err_sz, "%s: POINT:SCALE is not finite", fn);
  c->info.is_float = c->info.point_scale < 0;
  c->info.point_rate = pnum(c, "POINT", "RATE", h_rate);
  if (!(c->info.point_rate > 0 && c->info.point_rate < 1e7)) c->info.point_rate = h_rate;
  GD_RETURN_IF(!(c->info.point_rate > 0 && c->info.point_rate < 1e7), GD_ERR_FORMAT, err, err_sz,
               "%s: point rate %g Hz (expected a positive rate in POINT:RATE or header word 11)", fn,
               c->info.point_rate);
  {
    const gdC3dParam* u = gd_c3d_param(c, "POINT", "UNITS");
    if (u && u->type == GD_C3D_CHAR) gd_c3d_param_string(u, 0, c->info.point_units, sizeof c->info.point_units);
    c->info.point_to_m = unit_to_m(c->info.point_units);
  }

  /* frames: header words 4-5, or POINT:FRAMES (unsigned or float) and
   * TRIAL:ACTUAL_START/END_FIELD (two words each) when the header saturates */
  long first = h_first;
  long frames = h_last >= h_first ? h_last - h_first + 1 : 0;
  const gdC3dParam* pf = gd_c3d_param(c, "POINT", "FRAMES");
  if (pf && pf->type != GD_C3D_CHAR && pf->count >= 1) {
    double v = pf->type == GD_C3D_FLOAT ? pf->values[0] : as_u16(pf->values[0]);
    if (v > (double)frames && v < 2147483647.0) frames = (long)v;
  }
  const gdC3dParam* ts = gd_c3d_param(c, "TRIAL", "ACTUAL_START_FIELD");
  const gdC3dParam* te = gd_c3d_param(c, "TRIAL", "ACTUAL_END_FIELD");
  if (ts && te && ts->type == GD_C3D_INT16 && te->type == GD_C3D_INT16 && ts->count >= 2 && te->count >= 2) {
    long s = (long)as_u16(ts->values[0]) + 65536L * (long)as_u16(ts->values[1]);
    long e = (long)as_u16(te->values[0]) + 65536L * (long)as_u16(te->values[1]);
    if (e >= s && e - s + 1 > frames) {
      frames = e - s + 1;
      first = s;
    }
  }
  c->info.first_frame = first;
  c->info.frame_count = frames;
  c->info.start_time = (double)(first > 0 ? first - 1 : 0) / c->info.point_rate;

  /* analog channels and samples per frame */
  long ach = (long)as_u16(pnum(c, "ANALOG", "USED", 0));
  GD_RETURN_IF(ach > 65535, GD_ERR_FORMAT, err, err_sz, "%s: ANALOG:USED %ld (expected 0..65535)", fn, ach);
  double arate = pnum(c, "ANALOG", "RATE", 0);
  long aper = 0;
  if (ach > 0) {
    double q = arate / c->info.point_rate;
    if (q >= 0.5 && q < 65536.0) aper = lround(q);
    if (aper <= 0 && h_analog > 0) aper = h_analog / ach;
    if (aper <= 0) aper = h_aper;
    GD_RETURN_IF(aper <= 0 || aper > 65535, GD_ERR_FORMAT, err, err_sz,
                 "%s: %ld analog channels but %ld samples per frame (ANALOG:RATE %g Hz, POINT:RATE %g Hz)", fn,
                 ach, aper, arate, c->info.point_rate);
  }
  GD_TRY(check_damaged(c, ach, h_analog, err, err_sz));
  c->info.analog_count = (int)ach;
  c->info.analog_per_frame = (int)aper;
  c->info.analog_rate = c->info.point_rate * (double)aper;

  /* data section size, checked before anything is allocated */
  double ds = pnum(c, "POINT", "DATA_START", (double)h_start);
  long start = (long)as_u16(ds);
  if (start <= 0) start = h_start;
  c->info.data_start = (int)start;
  GD_RETURN_IF(start < 2, GD_ERR_FORMAT, err, err_sz, "%s: data start block %ld (expected >= 2)", fn, start);
  size_t ws = c->info.is_float ? 4 : 2;
  size_t npts = (size_t)c->info.point_count;
  size_t frame_bytes = npts * 4 * ws + (size_t)ach * (size_t)aper * ws;
  size_t doff = (size_t)(start - 1) * BLOCK;
  GD_RETURN_IF(doff > c->size, GD_ERR_FORMAT, err, err_sz,
               "%s: data start block %ld lies beyond the end of the file (%zu bytes)", fn, start, c->size);
  if (frame_bytes > 0 && (size_t)frames > (c->size - doff) / frame_bytes) {
    size_t whole = (c->size - doff) / frame_bytes;
    GD_RETURN_IF(whole == 0, GD_ERR_FORMAT, err, err_sz,
                 "%s: byte %zu: truncated data: %ld frames of %zu bytes need %.0f bytes, the file has %zu after "
                 "the data start, not one whole frame",
                 fn, doff, frames, frame_bytes, (double)frames * (double)frame_bytes, c->size - doff);
    warnf(c, "the data section holds %zu whole frames of the %ld declared (%zu bytes after the data start, %zu per "
             "frame): read the %zu present",
          whole, frames, c->size - doff, frame_bytes, whole);
    frames = (long)whole;
    c->info.frame_count = frames;
  }
  size_t nf = (size_t)frames;

  /* labels */
  if (npts) {
    c->point_labels = gdi_calloc(npts, sizeof(char*));
    if (!c->point_labels) return GD_ERR_NOMEM;
    for (size_t i = 0; i < npts; i++)
      if (!(c->point_labels[i] = pcat_str(c, "POINT", "LABELS", i))) return GD_ERR_NOMEM;
  }
  if (ach) {
    c->analog_labels = gdi_calloc((size_t)ach, sizeof(char*));
    c->analog_units = gdi_calloc((size_t)ach, sizeof(char*));
    if (!c->analog_labels || !c->analog_units) return GD_ERR_NOMEM;
    for (size_t i = 0; i < (size_t)ach; i++) {
      if (!(c->analog_labels[i] = pcat_str(c, "ANALOG", "LABELS", i))) return GD_ERR_NOMEM;
      if (!(c->analog_units[i] = pcat_str(c, "ANALOG", "UNITS", i))) return GD_ERR_NOMEM;
    }
  }

  /* decode points: int16 * scale or float; residual word low byte =
   * residual / |scale|, bits 8-14 = cameras, negative = invalid */
  if (npts && nf) {
    c->xyz = gdi_malloc(nf * npts * 3 * sizeof(double));
    c->resid = gdi_malloc(nf * npts * sizeof(double));
    c->cams = gdi_malloc(nf * npts * sizeof(int));
    if (!c->xyz || !c->resid || !c->cams) return GD_ERR_NOMEM;
  }
  if (ach && nf) {
    c->analog = gdi_malloc(nf * (size_t)aper * (size_t)ach * sizeof(double));
    if (!c->analog) return GD_ERR_NOMEM;
  }
  double sc = c->info.point_scale, asc = fabs(sc);
  int unsig = 0;
  {
    const gdC3dParam* f = gd_c3d_param(c, "ANALOG", "FORMAT");
    char s[16];
    if (f && f->type == GD_C3D_CHAR && gd_c3d_param_string(f, 0, s, sizeof s) == GD_OK && ieq(s, "UNSIGNED"))
      unsig = 1;
  }
  /* per-channel (raw - offset) * scale * gen_scale */
  double* ascale = NULL;
  double* aoff = NULL;
  if (ach) {
    ascale = arena_alloc(c, (size_t)ach * sizeof(double));
    aoff = arena_alloc(c, (size_t)ach * sizeof(double));
    if (!ascale || !aoff) return GD_ERR_NOMEM;
    double gen = pnum(c, "ANALOG", "GEN_SCALE", 1.0);
    for (long k = 0; k < ach; k++) {
      ascale[k] = pcat_num(c, "ANALOG", "SCALE", (size_t)k, 1.0) * gen;
      aoff[k] = pcat_num(c, "ANALOG", "OFFSET", (size_t)k, 0.0);
      if (unsig) aoff[k] = as_u16(aoff[k]);
    }
  }
  for (size_t f = 0; frame_bytes && f < nf; f++) {
    size_t o = doff + f * frame_bytes;
    for (size_t i = 0; i < npts; i++, o += 4 * ws) {
      double x, y, z, w;
      if (ws == 2) {
        x = rd_i16(c, o) * sc;
        y = rd_i16(c, o + 2) * sc;
        z = rd_i16(c, o + 4) * sc;
        w = rd_i16(c, o + 6);
      } else {
        x = rd_f32(c, o);
        y = rd_f32(c, o + 4);
        z = rd_f32(c, o + 8);
        w = rd_f32(c, o + 12);
      }
      size_t k = f * npts + i;
      if (!(w >= 0) || w > 65535.0) {
        c->xyz[3 * k] = c->xyz[3 * k + 1] = c->xyz[3 * k + 2] = NAN;
        c->resid[k] = -1;
        c->cams[k] = 0;
      } else {
        long iw = (long)w;
        c->xyz[3 * k] = x;
        c->xyz[3 * k + 1] = y;
        c->xyz[3 * k + 2] = z;
        c->resid[k] = (double)(iw & 0xff) * asc;
        c->cams[k] = (int)((iw >> 8) & 0x7f);
      }
    }
    for (size_t s = 0; s < (size_t)aper; s++)
      for (size_t k = 0; k < (size_t)ach; k++, o += ws) {
        double raw;
        if (ws == 2) raw = unsig ? (double)rd_u16(c, o) : (double)rd_i16(c, o);
        else raw = rd_f32(c, o);
        c->analog[(f * (size_t)aper + s) * (size_t)ach + k] = (raw - aoff[k]) * ascale[k];
      }
  }
  GD_TRY(load_events(c));
  GD_TRY(load_plates(c));
  return GD_OK;
}

void gd_c3d_close(gdC3d* c) {
  if (!c) return;
  while (c->arena) {
    arenaChunk* n = c->arena->next;
    gdi_free(c->arena);
    c->arena = n;
  }
  gdi_free(c->groups);
  gdi_free(c->params);
  gdi_free((void*)c->point_labels);
  gdi_free(c->xyz);
  gdi_free(c->resid);
  gdi_free(c->cams);
  gdi_free((void*)c->analog_labels);
  gdi_free((void*)c->analog_units);
  gdi_free(c->analog);
  gdi_free(c->events);
  gdi_free(c->plates);
  gdi_free(c->buf);
  gdi_free(c);
}

/* take ownership of buf (size bytes) and parse it */
static gdStatus open_owned(gdC3d** out, unsigned char* buf, size_t size, const char* name, char* err,
                           size_t err_sz) {
  gdC3d* c = gdi_calloc(1, sizeof *c);
  if (!c) {
    gdi_free(buf);
    return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", name);
  }
  snprintf(c->name, sizeof c->name, "%s", name);
  c->buf = buf;
  c->size = size;
  gdStatus s = parse(c, err, err_sz);
  if (s != GD_OK) {
    if (s == GD_ERR_NOMEM) gdi_errf(err, err_sz, s, "%s: out of memory", name);
    gd_c3d_close(c);
    return s;
  }
  *out = c;
  return GD_OK;
}

gdStatus gd_c3d_open_memory(gdC3d** out, const void* buf, size_t size, const char* name, char* err,
                            size_t err_sz) {
  if (!out) return gdi_errf(err, err_sz, GD_ERR_ARG, "gd_c3d_open_memory: out is NULL");
  *out = NULL;
  if (!name) name = "<memory>";
  if (!buf && size) return gdi_errf(err, err_sz, GD_ERR_ARG, "%s: buffer is NULL", name);
  unsigned char* copy = gdi_malloc(size ? size : 1);
  if (!copy) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", name);
  if (size) memcpy(copy, buf, size);
  return open_owned(out, copy, size, name, err, err_sz);
}

gdStatus gd_c3d_open(gdC3d** out, const char* path, char* err, size_t err_sz) {
  if (!out || !path) return gdi_errf(err, err_sz, GD_ERR_ARG, "gd_c3d_open: NULL argument");
  *out = NULL;
  FILE* f = fopen(path, "rb");
  if (!f) return gdi_errf(err, err_sz, GD_ERR_IO, "%s: cannot open for reading", path);
  /* read the whole file (C3D trials are at most a few hundred MB) */
  char* buf;
  size_t n;
  const gdStatus st = gdi_read_stream(f, path, (size_t)1 << 34, "C3D", &buf, &n, err, err_sz);
  fclose(f);
  if (st != GD_OK) return st;
  return open_owned(out, (unsigned char*)buf, n, path, err, err_sz);
}

/* ------------------------------------------------------------------------ */
/* accessors */

const gdC3dInfo* gd_c3d_info(const gdC3d* c) { return c ? &c->info : NULL; }

const char* gd_c3d_name(const gdC3d* c) { return c ? c->name : ""; }

const char* gd_c3d_warnings(const gdC3d* c) { return c ? c->warn : ""; }

const char* gd_c3d_point_label(const gdC3d* c, int i) {
  if (!c || i < 0 || i >= c->info.point_count) return "";
  return c->point_labels[i];
}

int gd_c3d_point_find(const gdC3d* c, const char* name) {
  if (!c || !name) return -1;
  for (int i = 0; i < c->info.point_count; i++)
    if (ieq(c->point_labels[i], name)) return i;
  /* a prefixed label "SUBJECT:NAME" matches NAME */
  for (int i = 0; i < c->info.point_count; i++) {
    const char* colon = strrchr(c->point_labels[i], ':');
    if (colon && ieq(colon + 1, name)) return i;
  }
  return -1;
}

gdStatus gd_c3d_read_points(const gdC3d* c, long first, long nframes, double* xyz, double* residual,
                            int* cameras) {
  if (!c || first < 0 || nframes < 0 || first > c->info.frame_count || nframes > c->info.frame_count - first)
    return GD_ERR_ARG;
  size_t np = (size_t)c->info.point_count;
  size_t k0 = (size_t)first * np, n = (size_t)nframes * np;
  if (!n) return GD_OK;
  if (!xyz) return GD_ERR_ARG;
  memcpy(xyz, c->xyz + 3 * k0, 3 * n * sizeof(double));
  if (residual) memcpy(residual, c->resid + k0, n * sizeof(double));
  if (cameras) memcpy(cameras, c->cams + k0, n * sizeof(int));
  return GD_OK;
}

const char* gd_c3d_analog_label(const gdC3d* c, int i) {
  if (!c || i < 0 || i >= c->info.analog_count) return "";
  return c->analog_labels[i];
}

const char* gd_c3d_analog_units(const gdC3d* c, int i) {
  if (!c || i < 0 || i >= c->info.analog_count) return "";
  return c->analog_units[i];
}

static long analog_samples(const gdC3d* c) { return c->info.frame_count * c->info.analog_per_frame; }

gdStatus gd_c3d_read_analog(const gdC3d* c, long first, long nsamples, double* out) {
  if (!c || first < 0 || nsamples < 0 || first > analog_samples(c) || nsamples > analog_samples(c) - first)
    return GD_ERR_ARG;
  size_t na = (size_t)c->info.analog_count;
  if (!nsamples || !na) return GD_OK;
  if (!out) return GD_ERR_ARG;
  memcpy(out, c->analog + (size_t)first * na, (size_t)nsamples * na * sizeof(double));
  return GD_OK;
}

gdStatus gd_c3d_event(const gdC3d* c, int i, gdC3dEvent* out) {
  if (!c || !out || i < 0 || i >= c->info.event_count) return GD_ERR_ARG;
  *out = c->events[i];
  return GD_OK;
}

gdStatus gd_c3d_plate(const gdC3d* c, int i, gdC3dPlate* out) {
  if (!c || !out || i < 0 || i >= c->info.force_plate_count) return GD_ERR_ARG;
  *out = c->plates[i];
  return GD_OK;
}

gdStatus gd_c3d_read_plate(const gdC3d* c, int i, long first, long nsamples, double fz_min, double* force,
                           double* moment, double* cop) {
  if (!c || i < 0 || i >= c->info.force_plate_count || first < 0 || nsamples < 0 ||
      first > analog_samples(c) || nsamples > analog_samples(c) - first)
    return GD_ERR_ARG;
  const gdC3dPlate* pl = &c->plates[i];
  if (pl->type < 1 || pl->type > 4) return GD_ERR_UNSUPPORTED;
  if (!pl->complete) return GD_ERR_FORMAT;
  double lf = c->info.point_to_m;
  /* plate axes in the lab from the corners (corner 1 - corner 2 = x,
   * corner 1 - corner 4 = y, z = x cross y), centre = mean corner */
  double ax[3], ay[3], az[3], ctr[3] = {0, 0, 0};
  for (int j = 0; j < 3; j++) {
    ax[j] = pl->corners[0][j] - pl->corners[1][j];
    ay[j] = pl->corners[0][j] - pl->corners[3][j];
    for (int k = 0; k < 4; k++) ctr[j] += pl->corners[k][j] * lf / 4.0;
  }
  cross3(az, ax, ay);
  cross3(ay, az, ax);
  if (!unit3(ax) || !unit3(ay) || !unit3(az)) return GD_ERR_FORMAT;
  size_t na = (size_t)c->info.analog_count;
  for (long s = 0; s < nsamples; s++) {
    double F[3], M[3], P[2];
    plate_sample(pl, c->analog + (size_t)(first + s) * na, lf, pl->moment_to_Nm, fz_min, F, M, P);
    for (int j = 0; j < 3; j++) {
      if (force) force[3 * s + j] = ax[j] * F[0] + ay[j] * F[1] + az[j] * F[2];
      if (moment) moment[3 * s + j] = ax[j] * M[0] + ay[j] * M[1] + az[j] * M[2];
      if (cop) cop[3 * s + j] = ax[j] * P[0] + ay[j] * P[1] + ctr[j];
    }
  }
  return GD_OK;
}

/* ------------------------------------------------------------------------ */
/* points as a table */

/* 1 when label is listed in one of the POINT output-type parameters */
static int is_output_point(const gdC3d* c, const char* label) {
  static const char* const kinds[] = {"ANGLES", "FORCES", "MOMENTS", "POWERS", "SCALARS", "REACTIONS"};
  char buf[128];
  for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
    const gdC3dParam* p = gd_c3d_param(c, "POINT", kinds[k]);
    if (!p || p->type != GD_C3D_CHAR) continue;
    for (size_t i = 0; i < str_count(p); i++)
      if (gd_c3d_param_string(p, i, buf, sizeof buf) == GD_OK && ieq(buf, label)) return 1;
  }
  return 0;
}

gdStatus gd_c3d_points_table(const gdC3d* c, int markers_only, gdTable** out, char* err, size_t err_sz) {
  if (!c || !out) return gdi_errf(err, err_sz, GD_ERR_ARG, "gd_c3d_points_table: NULL argument");
  *out = NULL;
  const gdC3dInfo* in = &c->info;
  const char* u = "mm";
  double uf = 1.0; /* table unit per point unit */
  if (ieq(in->point_units, "m")) u = "m";
  else if (ieq(in->point_units, "cm")) u = "cm";
  else if (ieq(in->point_units, "in")) uf = 25.4;
  gdTable* t = NULL;
  gdStatus s = gd_table_create(&t);
  if (s != GD_OK) return gdi_errf(err, err_sz, s, "%s: out of memory", c->name);
  size_t np = (size_t)in->point_count, nf = (size_t)in->frame_count;
  int* sel = gdi_calloc(np + 1, sizeof(int));
  double* row = NULL;
  if (!sel) {
    s = GD_ERR_NOMEM;
    goto fail;
  }
  if ((s = gd_table_add_column(t, "frame", NULL)) != GD_OK) goto fail;
  if ((s = gd_table_add_column(t, "time_s", NULL)) != GD_OK) goto fail;
  size_t nsel = 0;
  for (size_t i = 0; i < np; i++) {
    int out_pt = is_output_point(c, c->point_labels[i]);
    if (markers_only && out_pt) continue;
    /* a unique name without blanks */
    char base[160], name[240];
    snprintf(base, sizeof base, "%.150s", c->point_labels[i][0] ? c->point_labels[i] : "point");
    for (char* q = base; *q; q++)
      if (*q == ' ' || *q == '\t' || *q == ',') *q = '_';
    for (int dup = 1; dup < 100000; dup++) {
      char trial[200];
      if (dup == 1) snprintf(trial, sizeof trial, "%.150s", base);
      else snprintf(trial, sizeof trial, "%.150s_%d", base, dup);
      snprintf(name, sizeof name, out_pt ? "%.190s_x" : "%.190s_x_%s", trial, u);
      if (gd_table_find(t, name) < 0) {
        snprintf(base, sizeof base, "%.158s", trial);
        break;
      }
    }
    static const char ax[3] = {'x', 'y', 'z'};
    for (int k = 0; k < 3; k++) {
      if (out_pt) snprintf(name, sizeof name, "%.160s_%c", base, ax[k]);
      else snprintf(name, sizeof name, "%.160s_%c_%s", base, ax[k], u);
      if ((s = gd_table_add_column(t, name, NULL)) != GD_OK) goto fail;
    }
    sel[nsel++] = (int)i;
  }
  if (nsel == 0) {
    gdi_free(sel);
    gd_table_free(t);
    return gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: no marker points", c->name);
  }
  row = gdi_malloc((2 + 3 * nsel) * sizeof(double));
  if (!row) {
    s = GD_ERR_NOMEM;
    goto fail;
  }
  for (size_t f = 0; f < nf; f++) {
    double fr = (double)(in->first_frame + (long)f);
    row[0] = fr;
    row[1] = in->start_time + (double)f / in->point_rate;
    for (size_t j = 0; j < nsel; j++)
      for (int k = 0; k < 3; k++) row[2 + 3 * j + (size_t)k] = c->xyz[3 * (f * np + (size_t)sel[j]) + (size_t)k] * uf;
    if ((s = gd_table_append_row(t, row, 0)) != GD_OK) goto fail;
  }
  {
    char v[64];
    snprintf(v, sizeof v, "%.10g", in->point_rate);
    if ((s = gd_table_set_meta(t, "DataRate", v)) != GD_OK) goto fail;
    if ((s = gd_table_set_meta(t, "Units", u)) != GD_OK) goto fail;
    if ((s = gd_table_set_meta(t, "source", c->name)) != GD_OK) goto fail;
    if (c->warn[0]) {
      /* one line of metadata: the warnings joined by "; " */
      char w[sizeof c->warn];
      snprintf(w, sizeof w, "%s", c->warn);
      for (char* q = w; *q; q++)
        if (*q == '\n') *q = ';';
      if ((s = gd_table_set_meta(t, "c3d_warnings", w)) != GD_OK) goto fail;
    }
    /* the table's source names the file in later messages */
    size_t ln = strlen(c->name);
    t->source = gdi_malloc(ln + 1);
    if (!t->source) {
      s = GD_ERR_NOMEM;
      goto fail;
    }
    memcpy(t->source, c->name, ln + 1);
  }
  gdi_free(row);
  gdi_free(sel);
  *out = t;
  return GD_OK;
fail:
  gdi_free(row);
  gdi_free(sel);
  gd_table_free(t);
  return gdi_errf(err, err_sz, s, "%s: cannot build the point table (%s)", c->name, gd_status_str(s));
}
