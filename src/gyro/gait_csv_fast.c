/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the one-pass block reader of gyroscope CSVs (gait_csv_fast.h).
 *
 * Why not the table reader for long recordings: gd_csv_read copies every
 * line, hands it to libcsv field by field (a callback per field), parses each
 * field as a NUL-terminated string and keeps every column of every row plus a
 * line number per row: for 24 h at 100 Hz, 4 sensors x 3 axes (1 GB) that is
 * 2.6 GB and 80 MB/s. Here the numbers are parsed where they lie in the read
 * block, straight into the recording's arrays.
 *
 * Why by hand and not a Debian library: libcsv (used by the table reader)
 * tokenises through callbacks and needs a copy per field to NUL-terminate it;
 * Debian packages no exact decimal-to-double parser for C that reads from a
 * length-bounded buffer (the fast_float / fast-double-parser libraries are
 * C++ headers, not packaged for C; strtod needs a NUL or a delimiter it does
 * not know and is 4x slower, docs/benchmarks.md §4). The number form taken
 * here is the one Clinger's exact fast path takes (gdi_fcsv_number below);
 * every other field goes to the table reader's own parser, gdi_parse_number.
 *
 * Exactly as the table reader, or not at all: rows are physical lines ended
 * by LF or CRLF (a last line without one included); blank lines and lines
 * starting with '#' between rows are skipped; a field is a number, NaN/Inf
 * as strtod spells them, or empty (NaN), with blanks around it. Anything the
 * table reader would read differently or refuse stops this reader
 * (GD_ERR_UNSUPPORTED) and the caller falls back to the table reader. */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "gait_csv_fast.h"
#include "gaitdyn/io/io.h"
#include "core/internal.h"
#include "io/io_internal.h"

gdStatus gdi_fcsv_unsupported(gdiFastCsv* fc, const char* why) {
  snprintf(fc->why, sizeof fc->why, "%s", why);
  return GD_ERR_UNSUPPORTED;
}

/* read more bytes behind the unused rest of the block; at the end of the
 * file a last line without a newline gets one. Returns bytes added (0: end). */
static size_t refill(gdiFastCsv* fc) {
  size_t rest = fc->len - fc->pos;
  memmove(fc->buf, fc->buf + fc->pos, rest);
  fc->len = rest, fc->pos = 0;
  size_t got = 0;
  while (!fc->eof && fc->len < GDI_FCSV_BLOCK) {
    size_t k = fread(fc->buf + fc->len, 1, GDI_FCSV_BLOCK - fc->len, fc->f);
    if (k == 0) {
      fc->eof = 1; /* a read error shows as ferror; the caller checks */
      break;
    }
    fc->len += k, got += k;
  }
  if (fc->eof && fc->len > 0 && fc->buf[fc->len - 1] != '\n') {
    fc->buf[fc->len++] = '\n';
    got++;
  }
  fc->buf[fc->len] = '\0';
  return got;
}

/* s[0..n) holds only blanks and line ends (a blank line of the table reader) */
static int blank_line(const char* s, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (s[i] != ' ' && s[i] != '\t' && s[i] != '\r' && s[i] != '\n') return 0;
  return 1;
}

/* the delimiter gd_csv_read detects from the first header line */
static char detect_delim(const char* s, size_t n) {
  int tab = memchr(s, '\t', n) != NULL, semi = memchr(s, ';', n) != NULL, comma = memchr(s, ',', n) != NULL;
  return tab ? '\t' : semi && !comma ? ';' : ',';
}

gdStatus gdi_fcsv_open(gdiFastCsv* fc, const char* path, int header_rows) {
  memset(fc, 0, sizeof *fc);
  fc->path = path;
  fc->f = fopen(path, "rb");
  if (!fc->f) return gdi_fcsv_unsupported(fc, "cannot open");
  setvbuf(fc->f, NULL, _IONBF, 0); /* blocks go straight into buf */
  if (fseek(fc->f, 0, SEEK_END) == 0) {
    long sz = ftell(fc->f);
    if (sz > 0) fc->size = (double)sz;
  }
  if (fseek(fc->f, 0, SEEK_SET) != 0) return gdi_fcsv_unsupported(fc, "cannot seek");
  fc->buf = gdi_malloc(GDI_FCSV_BLOCK + GDI_FCSV_SLACK);
  if (!fc->buf) return GD_ERR_NOMEM;
  refill(fc);
  if (ferror(fc->f)) return gdi_fcsv_unsupported(fc, "read error");
  /* the header rows: the first header_rows lines that are not blank or comments */
  const char* b = fc->buf;
  size_t p = 0, first = 0;
  int rows = 0;
  while (rows < header_rows) {
    const char* nl = memchr(b + p, '\n', fc->len - p);
    if (!nl) return gdi_fcsv_unsupported(fc, "no header in the first block");
    size_t n = (size_t)(nl - (b + p)) + 1;
    if (memchr(b + p, '\0', n)) return gdi_fcsv_unsupported(fc, "NUL byte");
    if (!blank_line(b + p, n) && b[p] != '#') {
      if (memchr(b + p, '"', n)) return gdi_fcsv_unsupported(fc, "quoted header");
      const char* cr = memchr(b + p, '\r', n);
      if (cr && cr != nl - 1) return gdi_fcsv_unsupported(fc, "CR inside a header line");
      if (rows++ == 0) {
        first = p;
        fc->delim = detect_delim(b + p, n);
      }
    }
    p += n;
  }
  (void)first;
  /* the names exactly as the table reader makes them */
  gdCsvOptions co = gd_csv_default_options;
  co.empty = GD_CSV_EMPTY_NAN;
  co.allow_nonfinite = 1;
  co.header_rows = header_rows;
  co.delim = fc->delim;
  char msg[256];
  gdStatus st = gd_csv_read_mem(fc->buf, p, path, &co, &fc->hdr, msg, sizeof msg);
  if (st == GD_ERR_NOMEM) return st;
  if (st != GD_OK) return gdi_fcsv_unsupported(fc, "header");
  fc->pos = p;
  fc->consumed = (double)p;
  fc->data_offset = (long)p;
  fc->progress_hi = 1.0;
  /* rows expected: from the lines of the rest of the first block */
  size_t lines = 0, probe = fc->len - p < ((size_t)256 << 10) ? fc->len - p : (size_t)256 << 10;
  for (const char* q = fc->buf + p; (q = memchr(q, '\n', (size_t)(fc->buf + p + probe - q))) != NULL; q++) lines++;
  /* a row has at least a delimiter per column (blank lines would make the guess huge) */
  double per_row = fmax(lines ? (double)probe / (double)lines : 64.0, (double)fc->hdr->ncols);
  double est = fc->size > 0 ? (fc->size - (double)p) / per_row : (double)lines;
  fc->per_row = per_row;
  fc->rows_est = (size_t)(1.25 * est) + 4096;
  return GD_OK;
}

void gdi_fcsv_close(gdiFastCsv* fc) {
  if (fc->f) fclose(fc->f);
  gdi_free(fc->buf);
  gd_table_free(fc->hdr);
  memset(fc, 0, sizeof *fc);
}

/* Clinger's fast path, as gdi_parse_number takes it (src/io/lines.c): a
 * decimal [sign] digits [. digits] [e [sign] digits] with mantissa m <= 2^53
 * (so at most 16 significant digits) and decimal exponent |e| <= 22 is m
 * times or divided by 10^|e|, both exact doubles, so the one IEEE operation
 * gives the correctly rounded value, the one strtod gives. Every number taken
 * here gdi_parse_number takes too, with the same m, e and operation, so the
 * same bits: m holds exactly the digits from the first non-zero one on (at
 * most 19 digits are read, so m cannot overflow), which is what that parser
 * counts against its 16, and m <= 2^53 < 10^16 implies it. Here the number is
 * read in place (*pp is left on the character after it); 0: not this form
 * (or more than 19 digits), the caller hands the field to gdi_parse_number.
 * Needs FLT_EVAL_METHOD 0, else always 0. */
static const double pow10_exact[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                       1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

static inline int gdi_fcsv_number(const char** pp, double* out) {
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD == 0
  const char* p = *pp;
  int neg = *p == '-';
  p += neg || *p == '+';
  const char* d0 = p;
  uint64_t m = 0;
  unsigned c;
  while ((c = (unsigned char)*p - '0') < 10u) m = m * 10 + c, p++;
  long nd = p - d0, e = 0;
  if (*p == '.') {
    const char* f0 = ++p;
    while ((c = (unsigned char)*p - '0') < 10u) m = m * 10 + c, p++;
    e = -(p - f0);
    nd -= e;
  }
  if (nd == 0 || nd > 19) return 0;
  if ((*p | 0x20) == 'e') {
    p++;
    int eneg = *p == '-';
    p += eneg || *p == '+';
    const char* x0 = p;
    long ex = 0;
    while ((c = (unsigned char)*p - '0') < 10u && p - x0 < 4) ex = ex * 10 + c, p++;
    if (p == x0 || c < 10u) return 0;
    e += eneg ? -ex : ex;
  }
  if (m > ((uint64_t)1 << 53) || e < -22 || e > 22) return 0;
  double v = (double)m;
  v = e < 0 ? v / pow10_exact[-e] : v * pow10_exact[e];
  *out = neg ? -v : v;
  *pp = p;
  return 1;
#else
  (void)pp;
  (void)out;
  return 0;
#endif
}

/* a field the fast path does not take, s[0..n) (no delimiter, no line end):
 * the table reader's parser on a NUL-terminated copy; 0 when the table reader
 * would refuse it or read it differently, 2 for NaN or Inf, else 1 */
static int slow_field(const char* s, size_t n, double* out) {
  char tmp[128];
  if (n >= sizeof tmp || memchr(s, '"', n) || memchr(s, '\0', n) || memchr(s, '\r', n)) return 0;
  memcpy(tmp, s, n);
  tmp[n] = '\0';
  double v = NAN;
  int r = gdi_parse_number(tmp, &v);
  if (r == GDI_NUM_BAD) return 0;
  *out = r == GDI_NUM_EMPTY ? NAN : v; /* NaN and Inf are kept: the recording's checks judge them */
  return isfinite(*out) ? 1 : 2;
}

/* the output arrays for cap rows (grown, contents kept) */
static gdStatus grow(gdiFcsvGroup* g, size_t ng, size_t cap) {
  for (size_t k = 0; k < ng; k++) {
    double* v = g[k].v ? gdi_realloc(g[k].v, cap * g[k].stride * sizeof *v) : gdi_malloc(cap * g[k].stride * sizeof *v);
    if (!v) return GD_ERR_NOMEM;
    g[k].v = v;
  }
  return GD_OK;
}

size_t gdi_fcsv_bases(double** base, size_t* step, const int* dst, const size_t* off, const gdiFcsvGroup* g,
                      size_t ncols, double* sink) {
  size_t nread = 0;
  for (size_t j = 0; j < ncols; j++) {
    base[j] = dst[j] == GDI_FCSV_SKIP ? NULL : dst[j] < 0 ? sink : g[dst[j]].v + off[j];
    step[j] = dst[j] < 0 ? 0 : g[dst[j]].stride;
    if (base[j]) nread = j + 1;
  }
  return nread;
}

/* one data row at *pp (it ends at a '\n' before e) into row i (*nonfinite
 * set on a NaN or Inf); 0: not a row this reader takes. The columns from
 * L->nread on are all skipped: the row is passed over to its end unread. */
static int parse_row(const char** pp, const char* e, const gdiFcsvLayout* L, size_t i, int* nonfinite) {
  const char* p = *pp;
  const char delim = L->delim;
  const size_t ncols = L->ncols;
  double* const* base = L->base;
  const size_t* step = L->step;
  for (size_t j = 0;; j++) {
    const char* f = p;
    double v;
    if (j == L->nread && j < ncols) { /* the rest unread (another reading checks it) */
      *pp = (const char*)memchr(p, '\n', (size_t)(e - p)) + 1;
      return 1;
    }
    if (j < ncols && !base[j]) { /* a field not wanted: passed over */
      while (*p != delim && *p != '\n') p++;
      if (*p == delim) {
        p++;
        continue;
      }
      if (j + 1 != ncols) return 0;
      *pp = p + 1;
      return 1;
    }
    int fast = gdi_fcsv_number(&p, &v) && (*p == delim || *p == '\n' || (*p == '\r' && p[1] == '\n'));
    if (!fast) {
      for (p = f; *p != delim && *p != '\n';) p++;
      size_t n = (size_t)(p - f);
      int crlf = n && f[n - 1] == '\r' && *p == '\n';
      int r = slow_field(f, n - (size_t)crlf, &v);
      if (!r) return 0;
      *nonfinite |= r == 2;
      p -= crlf; /* back on the CR of a CRLF */
    }
    if (j < ncols) base[j][i * step[j]] = v;
    if (*p == delim) {
      p++;
      continue;
    }
    if (*p == '\r') p++;
    if (*p != '\n' || j + 1 != ncols) return 0; /* ragged, or text after a number */
    *pp = p + 1;
    return 1;
  }
}

int gdi_fcsv_parse_rows(const char** pp, const char* e, const char* s, const gdiFcsvLayout* L, size_t* n, size_t cap,
                        int* nonfinite) {
  const char* p = *pp;
  size_t i = *n;
  while (p < s && i < cap) {
    char c = *p;
    if (c == '#' || c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      const char* nl = memchr(p, '\n', (size_t)(e - p));
      size_t len = (size_t)(nl - p) + 1;
      if (c == '#' || blank_line(p, len)) {
        if (memchr(p, '\0', len)) return 0;
        p = nl + 1;
        continue;
      }
    }
    if (!parse_row(&p, e, L, i, nonfinite)) return 0;
    i++;
  }
  *pp = p;
  *n = i;
  return 1;
}

/* the rows of buf[pos..end) (end just after a '\n') that start before stop,
 * at most up to row cap; 0 on a row not taken */
static int parse_rows(gdiFastCsv* fc, size_t end, size_t stop, const gdiFcsvLayout* L, size_t* n, size_t cap) {
  const char* p = fc->buf + fc->pos;
  int ok = gdi_fcsv_parse_rows(&p, fc->buf + end, fc->buf + stop, L, n, cap, &fc->nonfinite);
  fc->pos = (size_t)(p - fc->buf);
  return ok;
}

/* the rows of the file into the groups' arrays: grown as needed (sink
 * NULL), else handed to sink every cap rows and at the end */
static gdStatus read_rows(gdiFastCsv* fc, const int* dst, const size_t* off, gdiFcsvGroup* groups, size_t ngroups,
                          size_t cap, gdiFcsvSink sink, void* sink_user, size_t* nrows, gdProgressFn progress,
                          void* progress_user) {
  size_t ncols = fc->hdr->ncols, n = 0, total = 0;
  double** base = gdi_malloc((ncols + 1) * sizeof *base);
  size_t* step = gdi_malloc((ncols + 1) * sizeof *step);
  double sink_val = 0.0, next_report = 0.0;
  gdiFcsvLayout L = {fc->delim, ncols, ncols, base, step};
  gdStatus st = base && step ? grow(groups, ngroups, cap) : GD_ERR_NOMEM;
  if (st == GD_ERR_NOMEM && !sink && base && step && cap > 65536) { /* the guess too large to reserve: grow as needed */
    for (size_t k = 0; k < ngroups; k++) gdi_free(groups[k].v), groups[k].v = NULL;
    st = grow(groups, ngroups, cap = 65536);
  }
  if (st == GD_OK) L.nread = gdi_fcsv_bases(base, step, dst, off, groups, ncols, &sink_val);
  while (st == GD_OK) {
    /* the complete lines of the block */
    size_t end = fc->len;
    while (end > fc->pos && fc->buf[end - 1] != '\n') end--;
    if (end == fc->pos) {
      if (fc->len - fc->pos >= GDI_FCSV_BLOCK) st = gdi_fcsv_unsupported(fc, "a line longer than a block");
      else if (refill(fc) == 0) break;
      if (st == GD_OK && ferror(fc->f)) st = gdi_fcsv_unsupported(fc, "read error");
      continue;
    }
    /* up to the next progress report: every 1/200 of the file, as gd_csv_read */
    size_t pos0 = fc->pos, stop = end;
    if (progress && fc->size > 0) {
      double ahead = next_report * fc->size - fc->consumed;
      if (ahead < (double)(end - pos0)) stop = pos0 + (ahead > 0 ? (size_t)ahead : 0) + 1;
    }
    if (!parse_rows(fc, end, stop, &L, &n, cap)) {
      st = gdi_fcsv_unsupported(fc, "a row the table reader reads (or refuses)");
      break;
    }
    fc->consumed += (double)(fc->pos - pos0);
    if (n == cap && sink) { /* a full chunk to the caller */
      st = sink(sink_user, n);
      total += n, n = 0;
    } else if (n == cap) { /* more rows than expected */
      cap += cap / 2 + 4096;
      st = grow(groups, ngroups, cap);
      if (st == GD_OK) L.nread = gdi_fcsv_bases(base, step, dst, off, groups, ncols, &sink_val);
    }
    double f = fc->size > 0 ? fc->consumed / fc->size : 0.0;
    if (progress && f >= next_report && f < 1.0) {
      progress(progress_user, fc->progress_lo + (fc->progress_hi - fc->progress_lo) * f, "reading");
      next_report = f + 0.005;
    }
  }
  if (st == GD_OK && sink && n) st = sink(sink_user, n);
  *nrows = total + n;
  gdi_free(base);
  gdi_free(step);
  return st;
}

gdStatus gdi_fcsv_stream(gdiFastCsv* fc, const int* dst, const size_t* off, gdiFcsvGroup* groups, size_t ngroups,
                         size_t chunk_rows, gdiFcsvSink sink, void* sink_user, size_t* nrows, gdProgressFn progress,
                         void* progress_user) {
  int taken = 0;
  gdStatus st = fc->sequential ? GD_OK
                               : gdi_fcsv_stream_blocks(fc, dst, off, groups, ngroups, chunk_rows, sink, sink_user,
                                                        nrows, progress, progress_user, &taken);
  if (taken) return st;
  st = read_rows(fc, dst, off, groups, ngroups, chunk_rows, sink, sink_user, nrows, progress, progress_user);
  for (size_t k = 0; k < ngroups; k++) gdi_free(groups[k].v), groups[k].v = NULL;
  return st;
}

gdStatus gdi_fcsv_rewind(gdiFastCsv* fc) {
  if (fseek(fc->f, fc->data_offset, SEEK_SET) != 0) return gdi_fcsv_unsupported(fc, "cannot seek");
  fc->len = fc->pos = 0;
  fc->eof = 0;
  fc->nonfinite = 0;
  fc->consumed = (double)fc->data_offset;
  refill(fc);
  return ferror(fc->f) ? gdi_fcsv_unsupported(fc, "read error") : GD_OK;
}

/* gdi_fcsv_read through the blocks: each chunk appended to the arrays of out */
typedef struct appendRows {
  gdiFcsvGroup* out;
  const gdiFcsvGroup* in;
  size_t ngroups, n, cap, first_cap;
} appendRows;

static gdStatus append_rows(void* user, size_t m) {
  appendRows* A = user;
  if (A->n + m > A->cap) {
    size_t cap = A->cap ? A->cap + A->cap / 2 + m : A->first_cap + m;
    gdStatus st = grow(A->out, A->ngroups, cap);
    if (st != GD_OK && !A->cap && cap > 65536) st = grow(A->out, A->ngroups, cap = 65536 + m); /* the guess too large */
    if (st != GD_OK) return st;
    A->cap = cap;
  }
  for (size_t k = 0; k < A->ngroups; k++)
    memcpy(A->out[k].v + A->n * A->out[k].stride, A->in[k].v, m * A->out[k].stride * sizeof(double));
  A->n += m;
  return GD_OK;
}

gdStatus gdi_fcsv_read(gdiFastCsv* fc, const int* dst, const size_t* off, gdiFcsvGroup* groups, size_t ngroups,
                       size_t* nrows, int* nonfinite, gdProgressFn progress, void* progress_user) {
  size_t n = 0;
  int taken = 0;
  gdStatus st = GD_OK;
  if (!fc->sequential && ngroups <= GDI_FCSV_GROUPS) {
    gdiFcsvGroup in[GDI_FCSV_GROUPS];
    for (size_t k = 0; k < ngroups; k++) in[k] = (gdiFcsvGroup){groups[k].stride, NULL}, groups[k].v = NULL;
    appendRows A = {groups, in, ngroups, 0, 0, fc->rows_est};
    st = gdi_fcsv_stream_blocks(fc, dst, off, in, ngroups, 4096, append_rows, &A, &n, progress, progress_user, &taken);
  }
  if (!taken) st = read_rows(fc, dst, off, groups, ngroups, fc->rows_est, NULL, NULL, &n, progress, progress_user);
  if (st != GD_OK) {
    for (size_t k = 0; k < ngroups; k++) gdi_free(groups[k].v), groups[k].v = NULL;
    return st;
  }
  /* give back the rows not used (mremap for large blocks: no copy) */
  for (size_t k = 0; k < ngroups && n; k++) {
    double* v = gdi_realloc(groups[k].v, n * groups[k].stride * sizeof *v);
    if (v) groups[k].v = v;
  }
  *nrows = n;
  *nonfinite = fc->nonfinite;
  return GD_OK;
}
