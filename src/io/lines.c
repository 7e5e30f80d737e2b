/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn io: the line reader and strict number parser shared by the text
 * formats (CSV, .mot/.sto, .trc). */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "io_internal.h"

#define RBUF_SIZE 65536

gdStatus gdi_lines_open(gdiLines* L, const char* path, char* err, size_t err_sz) {
  memset(L, 0, sizeof *L);
  L->name = path;
  if (!path) return gdi_errf(err, err_sz, GD_ERR_ARG, "no file name given");
  L->f = fopen(path, "rb");
  if (!L->f) return gdi_errf(err, err_sz, GD_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
  L->rbuf = gdi_malloc(RBUF_SIZE);
  if (!L->rbuf) {
    fclose(L->f);
    L->f = NULL;
    return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", path);
  }
  L->mem = L->rbuf;
  /* the size, for progress only: a pipe or a file that cannot seek gives 0 */
  if (fseek(L->f, 0, SEEK_END) == 0) {
    long sz = ftell(L->f);
    if (sz > 0) L->size = (double)sz;
  }
  if (fseek(L->f, 0, SEEK_SET) != 0) {
    clearerr(L->f);
    L->size = 0.0;
  }
  return GD_OK;
}

double gdi_lines_fraction(const gdiLines* L) {
  if (!(L->size > 0.0)) return 0.0;
  double f = L->consumed / L->size;
  return f < 1.0 ? f : 1.0;
}

void gdi_lines_mem(gdiLines* L, const char* data, size_t size, const char* name) {
  memset(L, 0, sizeof *L);
  L->name = name ? name : "<memory>";
  L->mem = data ? data : "";
  L->mem_len = data ? size : 0;
  L->size = (double)L->mem_len;
}

/* append n bytes to the current line, growing it geometrically */
static gdStatus line_append(gdiLines* L, const char* s, size_t n, char* err, size_t err_sz) {
  if (L->len + n + 1 > GDI_LINE_MAX)
    return gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld: line longer than %zu bytes (not a text table?)",
                    L->name, L->lineno, (size_t)GDI_LINE_MAX);
  if (L->len + n + 1 > L->cap) {
    size_t cap = L->cap ? L->cap : 256;
    while (cap < L->len + n + 1) cap *= 2;
    char* b = gdi_realloc(L->buf, cap);
    if (!b) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s:%ld: out of memory", L->name, L->lineno);
    L->buf = b;
    L->cap = cap;
  }
  memcpy(L->buf + L->len, s, n);
  L->len += n;
  L->buf[L->len] = '\0';
  return GD_OK;
}

gdStatus gdi_lines_next(gdiLines* L, int* got, char* err, size_t err_sz) {
  *got = 0;
  L->len = 0;
  if (L->buf) L->buf[0] = '\0';
  L->lineno++;
  int have = 0;
  for (;;) {
    /* refill the file buffer when it is used up */
    if (L->mem_pos >= L->mem_len) {
      if (!L->f) break;
      size_t n = fread(L->rbuf, 1, RBUF_SIZE, L->f);
      if (n == 0) {
        if (ferror(L->f))
          return gdi_errf(err, err_sz, GD_ERR_IO, "%s:%ld: read error", L->name, L->lineno);
        break;
      }
      L->mem_len = n;
      L->mem_pos = 0;
    }
    /* copy up to and including the next newline */
    const char* start = L->mem + L->mem_pos;
    size_t avail = L->mem_len - L->mem_pos;
    const char* nl = memchr(start, '\n', avail);
    size_t n = nl ? (size_t)(nl - start) + 1 : avail;
    GD_TRY(line_append(L, start, n, err, err_sz));
    have = 1;
    L->mem_pos += n;
    L->consumed += (double)n;
    if (nl) break;
  }
  if (!have) {
    L->lineno--;
    return GD_OK;
  }
  /* text tables never hold NUL bytes */
  if (memchr(L->buf, '\0', L->len))
    return gdi_errf(err, err_sz, GD_ERR_FORMAT, "%s:%ld: NUL byte in a text file (binary data?)",
                    L->name, L->lineno);
  *got = 1;
  return GD_OK;
}

void gdi_lines_close(gdiLines* L) {
  if (L->f) fclose(L->f);
  gdi_free(L->rbuf);
  gdi_free(L->buf);
  memset(L, 0, sizeof *L);
}

size_t gdi_rstrip(char* s, size_t len) {
  while (len > 0 && (s[len - 1] == '\n' || s[len - 1] == '\r' || s[len - 1] == ' ' || s[len - 1] == '\t'))
    len--;
  s[len] = '\0';
  return len;
}

const char* gdi_lskip(const char* s) {
  while (*s == ' ' || *s == '\t' || *s == '\r') s++;
  return s;
}

/* Clinger's fast path (W. D. Clinger, "How to read floating point numbers
 * accurately", PLDI 1990): a decimal m·10^e with m < 2^53 and |e| <= 22 is
 * m times or divided by 10^|e|, both exact doubles, so one IEEE operation
 * gives the correctly rounded value, the one strtod returns. Plain decimals
 * like "-0.1635" or "12.25e-3" (what instruments and our writers produce)
 * take this path; everything else (more digits, larger exponents, inf, nan,
 * hex, malformed text) returns 0 and goes to strtod. Why by hand: strtod was
 * much of the time of reading a gyroscope CSV (docs/benchmarks.md §4), and a C
 * library for the fast path is not packaged for Debian; equality with strtod,
 * bit for bit, is tested on random decimals (tests/test_csv). Needs
 * FLT_EVAL_METHOD 0 (no extended-precision double rounding); else off. */
static const double pow10_exact[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                       1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

static int parse_fast(const char* s, double* out) {
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD == 0
  const char* p = s;
  int neg = 0;
  if (*p == '-' || *p == '+') neg = *p++ == '-';
  uint64_t m = 0;
  int digits = 0, any = 0, e = 0;
  for (; *p >= '0' && *p <= '9'; p++, any = 1) {
    if (m || *p != '0') digits++;
    m = m * 10 + (uint64_t)(*p - '0');
    if (digits > 16) return 0;
  }
  if (*p == '.') {
    for (p++; *p >= '0' && *p <= '9'; p++, any = 1) {
      if (m || *p != '0') digits++;
      m = m * 10 + (uint64_t)(*p - '0');
      e--;
      if (digits > 16) return 0;
    }
  }
  if (!any) return 0;
  if (*p == 'e' || *p == 'E') {
    p++;
    int eneg = 0, ex = 0, edig = 0;
    if (*p == '-' || *p == '+') eneg = *p++ == '-';
    for (; *p >= '0' && *p <= '9'; p++, edig++) {
      if (ex > 1000) return 0;
      ex = ex * 10 + (*p - '0');
    }
    if (!edig) return 0;
    e += eneg ? -ex : ex;
  }
  /* the trailing blanks gdi_parse_number allows: blanks, then line ends */
  while (*p == ' ' || *p == '\t' || *p == '\r') p++;
  while (*p == '\r' || *p == '\n') p++;
  if (*p != '\0' || m > ((uint64_t)1 << 53) || e < -22 || e > 22) return 0;
  double v = (double)m;
  v = e < 0 ? v / pow10_exact[-e] : v * pow10_exact[e];
  *out = neg ? -v : v;
  return 1;
#else
  (void)s;
  (void)out;
  return 0;
#endif
}

int gdi_parse_number(const char* s, double* out) {
  /* skip blanks; an empty field is reported as such */
  s = gdi_lskip(s);
  if (*s == '\0' || *s == '\r' || *s == '\n') return GDI_NUM_EMPTY;
  if (parse_fast(s, out)) return GDI_NUM_OK;
  /* refuse hexadecimal numbers, which strtod would accept */
  for (const char* p = s; *p; p++)
    if (*p == 'x' || *p == 'X') return GDI_NUM_BAD;
  char* end = NULL;
  errno = 0;
  double v = strtod(s, &end);
  if (end == s) return GDI_NUM_BAD;
  int range = errno == ERANGE;
  /* the whole field must be consumed (trailing blanks allowed) */
  end = (char*)gdi_lskip(end);
  while (*end == '\r' || *end == '\n') end++;
  if (*end != '\0') return GDI_NUM_BAD;
  *out = v;
  if (range && isinf(v)) return GDI_NUM_RANGE;
  if (!isfinite(v)) return GDI_NUM_NONFINITE;
  return GDI_NUM_OK;
}

char* gdi_strndup(const char* s, size_t n) {
  char* d = gdi_malloc(n + 1);
  if (!d) return NULL;
  memcpy(d, s, n);
  d[n] = '\0';
  return d;
}

char* gdi_strdup(const char* s) { return gdi_strndup(s, strlen(s)); }

void gdi_quote_field(char* dst, size_t dst_sz, const char* s) {
  size_t i = 0;
  if (!dst_sz) return;
  for (; s && s[i] && i + 4 < dst_sz && i < 40; i++) {
    unsigned char c = (unsigned char)s[i];
    dst[i] = (c >= 32 && c < 127) ? (char)c : '?';
  }
  if (s && s[i] && i + 4 < dst_sz) {
    dst[i++] = '.';
    dst[i++] = '.';
    dst[i++] = '.';
  }
  dst[i] = '\0';
}

void gdi_format_number(char buf[32], double v, int precision) {
  /* non-finite values as the tokens the readers give back (nan, inf, -inf) */
  if (isnan(v)) {
    strcpy(buf, "nan");
    return;
  }
  if (isinf(v)) {
    strcpy(buf, v > 0 ? "inf" : "-inf");
    return;
  }
  if (precision > 0 && precision <= 17) {
    snprintf(buf, 32, "%.*g", precision, v);
    return;
  }
  /* round trip: the shortest of 15, 16, 17 significant digits that reads back exactly */
  for (int p = 15; p <= 17; p++) {
    snprintf(buf, 32, "%.*g", p, v);
    if (p == 17 || strtod(buf, NULL) == v) return;
  }
}

void gdi_write_number(FILE* f, double v, int precision) {
  char buf[32];
  gdi_format_number(buf, v, precision);
  fputs(buf, f);
}

gdStatus gdi_split(char* s, int tabs, gdiFields* f) {
  f->n = 0;
  char* p = s;
  for (;;) {
    char* start;
    if (tabs) {
      /* tab separated: empty cells kept, blanks around a cell trimmed */
      start = p;
      char* e = strchr(p, '\t');
      char* next = e ? e + 1 : NULL;
      if (e) *e = '\0';
      start = (char*)gdi_lskip(start);
      gdi_rstrip(start, strlen(start));
      p = next;
    } else {
      /* whitespace separated: runs of blanks are one separator */
      p = (char*)gdi_lskip(p);
      while (*p == '\r' || *p == '\n') p++;
      if (!*p) break;
      start = p;
      while (*p && *p != ' ' && *p != '\t' && *p != '\r' && *p != '\n') p++;
      if (*p) *p++ = '\0';
    }
    if (f->n == f->cap) {
      size_t cap = f->cap ? 2 * f->cap : 64;
      char** v = gdi_realloc(f->v, cap * sizeof *v);
      if (!v) return GD_ERR_NOMEM;
      f->v = v;
      f->cap = cap;
    }
    f->v[f->n++] = start;
    if (tabs && !p) break;
  }
  return GD_OK;
}

void gdi_fields_free(gdiFields* f) {
  gdi_free(f->v);
  f->v = NULL;
  f->n = f->cap = 0;
}

/* ---- whole-table readers over a file or a memory buffer */

gdStatus gdi_lines_parse_file(gdiLineParser parse, const char* path, gdTable** out, char* err, size_t err_sz) {
  if (!out) return gdi_errf(err, err_sz, GD_ERR_ARG, "no output table");
  *out = NULL;
  gdiLines L;
  GD_TRY(gdi_lines_open(&L, path, err, err_sz));
  gdStatus s = parse(&L, out, err, err_sz);
  gdi_lines_close(&L);
  return s;
}

gdStatus gdi_lines_parse_mem(gdiLineParser parse, const char* data, size_t size, const char* name, gdTable** out,
                             char* err, size_t err_sz) {
  if (!out) return gdi_errf(err, err_sz, GD_ERR_ARG, "no output table");
  *out = NULL;
  gdiLines L;
  gdi_lines_mem(&L, data, size, name);
  gdStatus s = parse(&L, out, err, err_sz);
  gdi_lines_close(&L);
  return s;
}
