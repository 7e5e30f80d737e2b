/* SPDX-License-Identifier: GPL-3.0-or-later */
/* C3D files built in memory by the tests (Intel byte order): the header
 * words, groups and parameters of the c3d.org user guide, so every feature
 * a test needs has a known answer. Header-only; test programs only. */
#ifndef GD_TEST_C3D_BUILD_H
#define GD_TEST_C3D_BUILD_H

#include <stdlib.h>
#include <string.h>

static inline void put16le(unsigned char* p, unsigned v) {
  p[0] = (unsigned char)(v & 0xff);
  p[1] = (unsigned char)(v >> 8);
}


typedef struct wbuf {
  unsigned char* b;
  size_t n, cap;
} wbuf;

static inline void wput(wbuf* w, const void* p, size_t n) {
  if (w->n + n > w->cap) {
    w->cap = (w->n + n) * 2 + 1024;
    w->b = realloc(w->b, w->cap);
  }
  memcpy(w->b + w->n, p, n);
  w->n += n;
}
static inline void w8(wbuf* w, int v) {
  unsigned char c = (unsigned char)v;
  wput(w, &c, 1);
}
static inline void w16(wbuf* w, int v) {
  w8(w, v & 0xff);
  w8(w, (v >> 8) & 0xff);
}
static inline void wf(wbuf* w, float f) { wput(w, &f, 4); }

static inline void wgroup(wbuf* w, int id, const char* name, int locked, const char* desc) {
  int n = (int)strlen(name);
  w8(w, locked ? -n : n);
  w8(w, -id);
  wput(w, name, (size_t)n);
  w16(w, 2 + 1 + (int)strlen(desc));
  w8(w, (int)strlen(desc));
  wput(w, desc, strlen(desc));
}

/* parameter with raw data bytes */
static inline void wparam(wbuf* w, int gid, const char* name, int locked, int type, int ndim, const int* dims,
                   const void* data, const char* desc) {
  int n = (int)strlen(name);
  size_t cnt = 1;
  for (int k = 0; k < ndim; k++) cnt *= (size_t)dims[k];
  size_t nb = cnt * (size_t)abs(type);
  w8(w, locked ? -n : n);
  w8(w, gid);
  wput(w, name, (size_t)n);
  w16(w, (int)(2 + 2 + ndim + nb + 1 + strlen(desc)));
  w8(w, type);
  w8(w, ndim);
  for (int k = 0; k < ndim; k++) w8(w, dims[k]);
  wput(w, data, nb);
  w8(w, (int)strlen(desc));
  wput(w, desc, strlen(desc));
}
static inline void wp16(wbuf* w, int gid, const char* name, int ndim, const int* dims, const short* v) {
  unsigned char tmp[512];
  size_t cnt = 1;
  for (int k = 0; k < ndim; k++) cnt *= (size_t)dims[k];
  for (size_t i = 0; i < cnt; i++) tmp[2 * i] = (unsigned char)(v[i] & 0xff), tmp[2 * i + 1] = (unsigned char)((v[i] >> 8) & 0xff);
  wparam(w, gid, name, 0, 2, ndim, dims, tmp, "");
}
static inline void wpf(wbuf* w, int gid, const char* name, int ndim, const int* dims, const float* v) {
  wparam(w, gid, name, 0, 4, ndim, dims, v, "");
}

/* the 512-byte header block (Intel; parameters from block 2) */
static inline void c3d_header(unsigned char hdr[512], int npts, int analog_words, int first, int last, float scale,
                              int data_start, int aper, float rate) {
  memset(hdr, 0, 512);
  hdr[0] = 2;
  hdr[1] = 0x50;
  put16le(hdr + 2, (unsigned)npts);
  put16le(hdr + 4, (unsigned)analog_words);
  put16le(hdr + 6, (unsigned)first);
  put16le(hdr + 8, (unsigned)last);
  memcpy(hdr + 12, &scale, 4);
  put16le(hdr + 16, (unsigned)data_start);
  put16le(hdr + 18, (unsigned)aper);
  memcpy(hdr + 20, &rate, 4);
}

/* the 4-byte start of the parameter section: nblocks blocks, Intel */
static inline void c3d_param_start(wbuf* w, int nblocks) {
  w8(w, 1);
  w8(w, 0x50);
  w8(w, nblocks);
  w8(w, 84);
}

/* a CHAR parameter of n strings of width wd (names padded with blanks) */
static inline void wpstr(wbuf* w, int gid, const char* name, int wd, int n, const char* const* v) {
  char* buf = calloc((size_t)wd * (size_t)n + 1, 1);
  for (int i = 0; i < n; i++) {
    size_t l = strlen(v[i]);
    memset(buf + (size_t)i * (size_t)wd, ' ', (size_t)wd);
    memcpy(buf + (size_t)i * (size_t)wd, v[i], l < (size_t)wd ? l : (size_t)wd);
  }
  int d[2] = {wd, n};
  wparam(w, gid, name, 0, -1, 2, d, buf, "");
  free(buf);
}

#endif
