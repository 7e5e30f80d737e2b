/* SPDX-License-Identifier: MIT */
/* The heap-free vsnprintf of format.h, and the wrappers the linker puts in
 * place of newlib's vsnprintf and snprintf (--wrap). */
#include "format.h"

#include <stdint.h>

int __wrap_vsnprintf(char* buf, size_t n, const char* fmt, va_list ap);
int __wrap_snprintf(char* buf, size_t n, const char* fmt, ...);

/* the output: the first n - 1 characters are kept, all are counted */
typedef struct {
  char* buf;
  size_t n, len;
} Out;

static void put(Out* o, char c) {
  if (o->len + 1 < o->n) o->buf[o->len] = c;
  o->len++;
}

/* one conversion's characters s[0..len) padded to `width` */
static void field(Out* o, const char* s, size_t len, int width, int left, char pad) {
  size_t w = width > 0 ? (size_t)width : 0u;
  size_t i = 0;
  if (!left && pad == '0' && len && (s[0] == '-')) put(o, s[i++]); /* sign before zeros */
  for (size_t k = len; !left && k < w; k++) put(o, pad);
  for (; i < len; i++) put(o, s[i]);
  for (size_t k = len; left && k < w; k++) put(o, ' ');
}

/* digits of u in `base` written backwards ending at end; at least `min`
 * (32-bit: long and size_t on the target; no 64-bit division linked) */
static char* utoa(char* end, unsigned long u, unsigned base, int min) {
  char* p = end;
  do {
    *--p = "0123456789abcdef"[u % base];
    u /= base;
  } while (u || end - p < min);
  return p;
}

/* 10^k in float for 0 <= k <= 9 */
static float pow10f_small(int k) {
  float p = 1.0f;
  while (k-- > 0) p *= 10.0f;
  return p;
}

/* x >= 0 in fixed point with prec (0..9) decimals into s; returns the end */
static char* fixed(char* s, float x, int prec) {
  const uint32_t scale = (uint32_t)pow10f_small(prec);
  uint32_t ip = (uint32_t)x; /* x - ip is exact in float */
  uint32_t fp = (uint32_t)((x - (float)ip) * (float)scale + 0.5f);
  if (fp >= scale) fp -= scale, ip++;
  char d[12];
  for (char* p = utoa(d + 12, ip, 10, 1); p < d + 12;) *s++ = *p++;
  if (prec > 0) {
    *s++ = '.';
    for (char* p = utoa(d + 12, fp, 10, prec); p < d + 12;) *s++ = *p++;
  }
  return s;
}

/* x > 0 (finite) in %g style with p (1..7) significant digits, trailing
 * zeros dropped; returns the end */
static char* general(char* s, float x, int p) {
  int e = 0; /* x = m·10^e, 1 <= m < 10 */
  while (x >= 10.0f) x /= 10.0f, e++;
  while (x < 1.0f) x *= 10.0f, e--;
  uint32_t d = (uint32_t)(x * pow10f_small(p - 1) + 0.5f); /* p digits */
  if (d >= (uint32_t)pow10f_small(p)) d /= 10u, e++;
  char buf[12];
  char* digits = utoa(buf + 12, d, 10, p);
  int nd = p;
  while (nd > 1 && digits[nd - 1] == '0') nd--; /* trailing zeros */
  if (e < -4 || e >= p) { /* d.ddde±XX */
    *s++ = digits[0];
    if (nd > 1) *s++ = '.';
    for (int i = 1; i < nd; i++) *s++ = digits[i];
    *s++ = 'e';
    *s++ = e < 0 ? '-' : '+';
    for (char* q = utoa(buf + 12, (unsigned)(e < 0 ? -e : e), 10, 2); q < buf + 12;) *s++ = *q++;
  } else if (e < 0) { /* 0.000ddd */
    *s++ = '0';
    *s++ = '.';
    for (int i = -1; i > e; i--) *s++ = '0';
    for (int i = 0; i < nd; i++) *s++ = digits[i];
  } else { /* ddd.ddd */
    for (int i = 0; i <= e; i++) *s++ = i < nd ? digits[i] : '0';
    if (nd > e + 1) *s++ = '.';
    for (int i = e + 1; i < nd; i++) *s++ = digits[i];
  }
  return s;
}

/* a %f or %g conversion of x into s (at least 40 characters); returns the
 * length */
static size_t real(char* s, float x, char conv, int prec) {
  char* p = s;
  if (x != x) {
    s[0] = 'n', s[1] = 'a', s[2] = 'n';
    return 3u;
  }
  if (x < 0.0f) *p++ = '-', x = -x;
  if (x > 3.4e38f || (conv == 'f' && x >= 4.0e9f)) {
    p[0] = 'i', p[1] = 'n', p[2] = 'f';
    return (size_t)(p + 3 - s);
  }
  if (conv == 'f') return (size_t)(fixed(p, x, prec > 9 ? 9 : prec) - s);
  if (x == 0.0f) return *p++ = '0', (size_t)(p - s);
  return (size_t)(general(p, x, prec < 1 ? 1 : prec > 7 ? 7 : prec) - s);
}

int fmt_vsnprintf(char* buf, size_t n, const char* fmt, va_list ap) {
  Out o = {buf, n, 0u};
  for (const char* f = fmt; *f; f++) {
    if (*f != '%') {
      put(&o, *f);
      continue;
    }
    const char* start = f++;
    int left = 0;
    char pad = ' ';
    for (; *f == '-' || *f == '0'; f++) {
      if (*f == '-') left = 1;
      else pad = '0';
    }
    int width = 0, prec = -1, lng = 0;
    while (*f >= '0' && *f <= '9') width = 10 * width + (*f++ - '0');
    if (*f == '.')
      for (prec = 0; *++f >= '0' && *f <= '9';) prec = 10 * prec + (*f - '0');
    for (; *f == 'h' || *f == 'l' || *f == 'z'; f++) lng += *f == 'l' ? 1 : 0;
    char s[48];
    char* end = s + sizeof s;
    switch (*f) {
      case 's': {
        const char* str = va_arg(ap, const char*);
        if (!str) str = "(null)";
        size_t len = 0;
        while (str[len] && (prec < 0 || len < (size_t)prec)) len++;
        field(&o, str, len, width, left, ' ');
        break;
      }
      case 'c':
        s[0] = (char)va_arg(ap, int);
        field(&o, s, 1u, width, left, ' ');
        break;
      case 'd':
      case 'i': {
        long long v = lng >= 2 ? va_arg(ap, long long) : lng ? va_arg(ap, long) : va_arg(ap, int);
        if (v > 2147483647LL || v < -2147483647LL) v = 0; /* 64-bit values: not supported */
        char* p = utoa(end, v < 0 ? 0ul - (unsigned long)v : (unsigned long)v, 10, 1);
        if (v < 0) *--p = '-';
        field(&o, p, (size_t)(end - p), width, left, pad);
        break;
      }
      case 'u':
      case 'x': {
        unsigned long long v = lng >= 2 ? va_arg(ap, unsigned long long)
                               : lng    ? va_arg(ap, unsigned long)
                                        : va_arg(ap, unsigned);
        if (v > 0xFFFFFFFFull) v = 0; /* 64-bit values: not supported */
        char* p = utoa(end, (unsigned long)v, *f == 'x' ? 16u : 10u, 1);
        field(&o, p, (size_t)(end - p), width, left, pad);
        break;
      }
      case 'f':
      case 'g':
        field(&o, s, real(s, (float)va_arg(ap, double), *f, prec < 0 ? 6 : prec), width, left, pad);
        break;
      case '%':
        put(&o, '%');
        break;
      default: /* not supported: copied as written */
        for (; start <= f && *start; start++) put(&o, *start);
        if (!*f) f--;
    }
  }
  if (n) buf[o.len < n ? o.len : n - 1] = '\0';
  return (int)o.len;
}

int __wrap_vsnprintf(char* buf, size_t n, const char* fmt, va_list ap) {
  return fmt_vsnprintf(buf, n, fmt, ap);
}

int __wrap_snprintf(char* buf, size_t n, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  const int len = fmt_vsnprintf(buf, n, fmt, ap);
  va_end(ap);
  return len;
}
