/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn io: CSV tables (RFC 4180, parsed by libcsv).
 *
 * Layout read: optional "# key: value" metadata and "#" comment lines, one
 * or more header rows of column names, then rows of numbers. The reader
 * feeds libcsv one physical line at a time, so every field is known with its
 * line and column, memory stays bounded by one line (row-by-row reading),
 * and comment/blank lines between rows are skipped. Numbers are parsed
 * strictly (gdi_parse_number). */
#include <csv.h>
#include <math.h>
#include <stdarg.h>
#include <string.h>

#include "io_internal.h"

const gdCsvOptions gd_csv_default_options = {
    .delim = 0, /* detect */
    .comment = '#',
    .header_rows = 1,
    .empty = GD_CSV_EMPTY_ERROR,
    .allow_nonfinite = 0,
    .progress = NULL,
    .progress_user = NULL,
};
const gdWriteOptions gd_write_default_options = {
    .precision = 0, /* 17 */
    .delim = ',',
    .write_meta = 1,
    .name = NULL,
    .in_degrees = -1, /* from the table */
};

/* libcsv parser state "row not begun" (csv_parser.pstate) */
#define PSTATE_ROW_NOT_BEGUN 0

struct gdCsvReader {
  gdiLines L;
  struct csv_parser p;
  int p_init;
  gdCsvOptions o;
  gdTable* hdr;        /* zero-row table: columns, units, metadata, source */
  /* header collection */
  int in_header;       /* header rows still to read */
  int hrow;            /* header rows read so far */
  char** hnames;       /* joined names per column (grown while reading the header) */
  size_t hn, hcap;     /* columns seen in the current header row, capacity */
  size_t hfirst;       /* number of columns of the first header row */
  long hline;          /* line of the first header row */
  /* the row being parsed */
  double* row;
  size_t nfield;
  long row_line;
  /* completed rows not yet returned */
  double* q;
  long* qline;
  size_t qn, qhead, qcap;
  /* first error met by the callbacks */
  gdStatus st;
  char msg[512];
  int eof;
};

/* blanks that libcsv trims around unquoted fields: space, and tab unless it separates */
static int space_only(unsigned char c) { return c == ' '; }
static int space_tab(unsigned char c) { return c == ' ' || c == '\t'; }

/* record the first error only */
static void fail(gdCsvReader* r, gdStatus s, const char* fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static void fail(gdCsvReader* r, gdStatus s, const char* fmt, ...) {
  if (r->st != GD_OK) return;
  r->st = s;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(r->msg, sizeof r->msg, fmt, ap);
  va_end(ap);
}

/* ---- header rows: collect names, joining rows with '_' */

static void header_field(gdCsvReader* r, const char* s, size_t len) {
  if (r->hn == r->hcap) {
    size_t cap = r->hcap ? 2 * r->hcap : 16;
    char** n = gdi_realloc(r->hnames, cap * sizeof *n);
    if (!n) {
      fail(r, GD_ERR_NOMEM, "%s:%ld: out of memory", r->L.name, r->L.lineno);
      return;
    }
    for (size_t i = r->hcap; i < cap; i++) n[i] = NULL;
    r->hnames = n;
    r->hcap = cap;
  }
  /* trim blanks around a name */
  while (len && (*s == ' ' || *s == '\t')) s++, len--;
  while (len && (s[len - 1] == ' ' || s[len - 1] == '\t')) len--;
  char* old = r->hnames[r->hn];
  size_t ol = old ? strlen(old) : 0;
  if (r->hrow > 0 && r->hn >= r->hfirst) {
    fail(r, GD_ERR_FORMAT, "%s:%ld: header row %d has more fields than the first header row (%zu)",
         r->L.name, r->L.lineno, r->hrow + 1, r->hfirst);
    return;
  }
  /* join with the name part of the previous header rows */
  char* n = gdi_malloc(ol + len + 2);
  if (!n) {
    fail(r, GD_ERR_NOMEM, "%s:%ld: out of memory", r->L.name, r->L.lineno);
    return;
  }
  size_t k = 0;
  if (ol) {
    memcpy(n, old, ol);
    k = ol;
    if (len) n[k++] = '_';
  }
  memcpy(n + k, s, len);
  n[k + len] = '\0';
  gdi_free(old);
  r->hnames[r->hn] = n;
  r->hn++;
}

/* a header row is complete; after the last one build the columns */
static void header_end(gdCsvReader* r) {
  if (r->hrow == 0) r->hfirst = r->hn;
  else if (r->hn != r->hfirst)
    fail(r, GD_ERR_FORMAT, "%s:%ld: header row %d has %zu fields, the first header row has %zu",
         r->L.name, r->L.lineno, r->hrow + 1, r->hn, r->hfirst);
  r->hrow++;
  r->hn = 0;
  if (r->hrow < r->o.header_rows || r->st != GD_OK) return;
  r->in_header = 0;
  /* columns: empty names numbered, duplicates refused */
  for (size_t j = 0; j < r->hfirst && r->st == GD_OK; j++) {
    char buf[32];
    const char* name = r->hnames[j];
    if (!name || !*name) {
      snprintf(buf, sizeof buf, "column_%zu", j + 1);
      name = buf;
    }
    long dup = gd_table_find(r->hdr, name);
    if (dup >= 0) {
      char q[64];
      gdi_quote_field(q, sizeof q, name);
      fail(r, GD_ERR_FORMAT, "%s:%ld: duplicated column name '%s' (columns %ld and %zu)", r->L.name,
           r->hline, q, dup + 1, j + 1);
      break;
    }
    if (gd_table_add_column(r->hdr, name, NULL) != GD_OK)
      fail(r, GD_ERR_NOMEM, "%s:%ld: out of memory", r->L.name, r->L.lineno);
  }
  if (r->st != GD_OK) return;
  r->row = gdi_malloc((r->hfirst ? r->hfirst : 1) * sizeof(double));
  if (!r->row) fail(r, GD_ERR_NOMEM, "%s: out of memory", r->L.name);
}

/* ---- data rows: parse numbers as the fields arrive */

static void data_field(gdCsvReader* r, const char* s) {
  size_t j = r->nfield++;
  if (j == 0) r->row_line = r->L.lineno;
  if (j >= r->hdr->ncols) return; /* ragged: reported at the end of the row */
  double v = NAN;
  int res = gdi_parse_number(s, &v);
  if (res == GDI_NUM_OK) {
    r->row[j] = v;
    return;
  }
  /* names and values of a binary file are quoted printable, never raw */
  char name[64];
  gdi_quote_field(name, sizeof name, r->hdr->col[j].name);
  char q[64];
  switch (res) {
    case GDI_NUM_OK:
      break;
    case GDI_NUM_EMPTY:
      if (r->o.empty == GD_CSV_EMPTY_NAN) v = NAN;
      else
        fail(r, GD_ERR_FORMAT, "%s:%ld:%zu '%s': expected a number, got an empty field", r->L.name,
             r->L.lineno, j + 1, name);
      break;
    case GDI_NUM_NONFINITE:
    case GDI_NUM_RANGE:
      if (!r->o.allow_nonfinite) {
        gdi_quote_field(q, sizeof q, gdi_lskip(s));
        fail(r, GD_ERR_NONFINITE, "%s:%ld:%zu '%s': expected a finite number, got '%s'%s", r->L.name,
             r->L.lineno, j + 1, name, q, res == GDI_NUM_RANGE ? " (out of the double range)" : "");
      }
      break;
    default: {
      gdi_quote_field(q, sizeof q, gdi_lskip(s));
      /* mostly non-text bytes: say so rather than echo them */
      size_t bad = 0, len = strlen(s);
      for (size_t k = 0; k < len; k++) bad += (unsigned char)s[k] < 32 || (unsigned char)s[k] >= 127;
      fail(r, GD_ERR_FORMAT, "%s:%ld:%zu '%s': expected a number, got '%s'%s", r->L.name, r->L.lineno,
           j + 1, name, q, len && 4 * bad >= len ? " (binary data? expected a text table)" : "");
    }
  }
  r->row[j] = v;
}

static void data_end(gdCsvReader* r) {
  size_t n = r->nfield;
  r->nfield = 0;
  if (r->st != GD_OK) return;
  if (n != r->hdr->ncols) {
    fail(r, GD_ERR_FORMAT, "%s:%ld: row has %zu field%s, the header has %zu columns%s", r->L.name,
         r->row_line, n, n == 1 ? "" : "s", r->hdr->ncols,
         n < r->hdr->ncols ? " (truncated line?)" : " (extra separator?)");
    return;
  }
  /* queue the row */
  if (r->qn == r->qcap) {
    size_t cap = r->qcap ? 2 * r->qcap : 4;
    double* q = gdi_realloc(r->q, cap * r->hdr->ncols * sizeof(double) + sizeof(double));
    if (!q) {
      fail(r, GD_ERR_NOMEM, "%s: out of memory", r->L.name);
      return;
    }
    r->q = q;
    long* ql = gdi_realloc(r->qline, cap * sizeof(long));
    if (!ql) {
      fail(r, GD_ERR_NOMEM, "%s: out of memory", r->L.name);
      return;
    }
    r->qline = ql;
    r->qcap = cap;
  }
  memcpy(r->q + r->qn * r->hdr->ncols, r->row, r->hdr->ncols * sizeof(double));
  r->qline[r->qn] = r->row_line;
  r->qn++;
}

/* libcsv callbacks */
static void cb_field(void* s, size_t len, void* data) {
  gdCsvReader* r = data;
  if (r->st != GD_OK) return;
  if (r->in_header) header_field(r, s ? (const char*)s : "", s ? len : 0);
  else data_field(r, s ? (const char*)s : "");
}

static void cb_row(int c, void* data) {
  (void)c;
  gdCsvReader* r = data;
  if (r->st != GD_OK) return;
  if (r->in_header) header_end(r);
  else data_end(r);
}

/* ---- lines */

static int is_blank(const char* s, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (s[i] != ' ' && s[i] != '\t' && s[i] != '\r' && s[i] != '\n') return 0;
  return 1;
}

/* "# key: value" before the header becomes metadata */
static gdStatus comment_meta(gdCsvReader* r, char* line, size_t len) {
  len = gdi_rstrip(line, len);
  char* s = (char*)gdi_lskip(line + 1);
  char* colon = strchr(s, ':');
  if (!colon || colon == s || colon - s > 64) return GD_OK;
  char* ke = colon;
  while (ke > s && (ke[-1] == ' ' || ke[-1] == '\t')) ke--;
  if (ke == s) return GD_OK;
  *ke = '\0';
  const char* v = gdi_lskip(colon + 1);
  gdStatus st = gd_table_set_meta(r->hdr, s, v);
  if (st != GD_OK) fail(r, st, "%s:%ld: out of memory", r->L.name, r->L.lineno);
  return st;
}

/* delimiter of a header line when not given */
static char detect_delim(const char* s) {
  if (strchr(s, '\t')) return '\t';
  if (strchr(s, ';') && !strchr(s, ',')) return ';';
  return ',';
}

/* feed one physical line to libcsv */
static void feed(gdCsvReader* r, const char* s, size_t n) {
  if (csv_parse(&r->p, s, n, cb_field, cb_row, r) != n && r->st == GD_OK) {
    int e = csv_error(&r->p);
    if (e == CSV_ENOMEM || e == CSV_ETOOBIG) fail(r, GD_ERR_NOMEM, "%s:%ld: out of memory", r->L.name, r->L.lineno);
    else
      fail(r, GD_ERR_FORMAT, "%s:%ld: malformed quoted field (RFC 4180: a quote inside an unquoted field, or text after a closing quote)",
           r->L.name, r->L.lineno);
  }
}

/* read and feed lines until a row is queued, the input ends or an error */
static void pump(gdCsvReader* r, char* err, size_t err_sz) {
  while (r->qhead == r->qn && !r->eof && r->st == GD_OK) {
    r->qhead = r->qn = 0;
    int got = 0;
    gdStatus s = gdi_lines_next(&r->L, &got, r->msg, sizeof r->msg);
    if (s != GD_OK) {
      r->st = s;
      break;
    }
    if (!got) {
      /* end of input: flush a last line without newline, catch an open quote */
      r->eof = 1;
      if (r->p_init && csv_fini(&r->p, cb_field, cb_row, r) != 0)
        fail(r, GD_ERR_FORMAT, "%s:%ld: unterminated quoted field at the end of the file", r->L.name,
             r->L.lineno);
      break;
    }
    char* line = r->L.buf;
    size_t len = r->L.len;
    /* between rows: skip blank lines and comments; metadata before the header */
    if (r->p.pstate == PSTATE_ROW_NOT_BEGUN) {
      if (is_blank(line, len)) continue;
      if (r->o.comment && line[0] == r->o.comment) {
        if (r->in_header && r->hrow == 0) comment_meta(r, line, len);
        continue;
      }
    }
    /* the first header line: GTK's '%' prefix, delimiter detection, parser set-up */
    if (!r->p_init) {
      if (line[0] == '%') {
        line++;
        len--;
      }
      if (!r->o.delim) r->o.delim = detect_delim(line);
      if (csv_init(&r->p, CSV_STRICT | CSV_STRICT_FINI | CSV_APPEND_NULL) != 0) {
        fail(r, GD_ERR_NOMEM, "%s: out of memory", r->L.name);
        break;
      }
      r->p_init = 1;
      csv_set_delim(&r->p, (unsigned char)r->o.delim);
      csv_set_space_func(&r->p, r->o.delim == '\t' ? space_only : space_tab);
      csv_set_realloc_func(&r->p, gdi_realloc);
      csv_set_free_func(&r->p, gdi_free);
      r->hline = r->L.lineno;
    }
    feed(r, line, len);
  }
  (void)err;
  (void)err_sz;
}

/* ---- the reader */

static gdStatus reader_start(gdCsvReader* r, const gdCsvOptions* opts, char* err, size_t err_sz) {
  r->o = opts ? *opts : gd_csv_default_options;
  if (r->o.header_rows < 1) r->o.header_rows = 1;
  if (r->o.header_rows > 16) return gdi_errf(err, err_sz, GD_ERR_ARG, "header_rows must be 1..16");
  if (r->o.delim == '"' || r->o.delim == '\n' || r->o.delim == '\r' || r->o.delim == r->o.comment) {
    if (r->o.delim) return gdi_errf(err, err_sz, GD_ERR_ARG, "invalid CSV delimiter");
  }
  /* csv_init is done on the first header line; until then pstate must read "not begun" */
  r->p.pstate = PSTATE_ROW_NOT_BEGUN;
  r->in_header = 1;
  if (gd_table_create(&r->hdr) != GD_OK || !(r->hdr->source = gdi_strdup(r->L.name))) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", r->L.name);
  /* read up to the end of the header rows */
  while (r->in_header && !r->eof && r->st == GD_OK) pump(r, err, err_sz);
  if (r->st != GD_OK) return gdi_errf(err, err_sz, r->st, "%s", r->msg);
  if (r->in_header) {
    if (r->hrow == 0 && r->hn == 0)
      return gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: empty file (expected a header row of column names)",
                      r->L.name);
    return gdi_errf(err, err_sz, GD_ERR_NODATA, "%s:%ld: the file ends inside the header (%d of %d header rows)",
                    r->L.name, r->L.lineno, r->hrow, r->o.header_rows);
  }
  return GD_OK;
}

void gd_csv_close(gdCsvReader* r) {
  if (!r) return;
  if (r->p_init) csv_free(&r->p);
  gdi_lines_close(&r->L);
  gd_table_free(r->hdr);
  for (size_t i = 0; i < r->hcap; i++) gdi_free(r->hnames ? r->hnames[i] : NULL);
  gdi_free(r->hnames);
  gdi_free(r->row);
  gdi_free(r->q);
  gdi_free(r->qline);
  gdi_free(r);
}

gdStatus gd_csv_open(const char* path, const gdCsvOptions* opts, gdCsvReader** out, char* err,
                     size_t err_sz) {
  if (!out) return gdi_errf(err, err_sz, GD_ERR_ARG, "no reader");
  *out = NULL;
  gdCsvReader* r = gdi_calloc(1, sizeof *r);
  if (!r) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", path ? path : "");
  gdStatus s = gdi_lines_open(&r->L, path, err, err_sz);
  if (s == GD_OK) s = reader_start(r, opts, err, err_sz);
  if (s != GD_OK) {
    gd_csv_close(r);
    return s;
  }
  *out = r;
  return GD_OK;
}

const gdTable* gd_csv_reader_header(const gdCsvReader* r) { return r ? r->hdr : NULL; }

gdStatus gd_csv_next(gdCsvReader* r, double* values, long* line, char* err, size_t err_sz) {
  if (!r || (!values && r->hdr && r->hdr->ncols)) return gdi_errf(err, err_sz, GD_ERR_ARG, "no reader or buffer");
  pump(r, err, err_sz);
  /* rows queued before an error are returned first */
  if (r->qhead < r->qn) {
    memcpy(values, r->q + r->qhead * r->hdr->ncols, r->hdr->ncols * sizeof(double));
    if (line) *line = r->qline[r->qhead];
    r->qhead++;
    return GD_OK;
  }
  if (r->st != GD_OK) return gdi_errf(err, err_sz, r->st, "%s", r->msg);
  return GD_ERR_NODATA;
}

/* read all rows of an open reader into its header table and hand it over */
static gdStatus read_all(gdCsvReader* r, gdTable** out, char* err, size_t err_sz) {
  gdTable* t = r->hdr;
  double* row = gdi_malloc((t->ncols ? t->ncols : 1) * sizeof(double));
  if (!row) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", r->L.name);
  gdStatus s;
  long line = 0;
  double next_report = 0.0; /* report every 1/200 of the input */
  while ((s = gd_csv_next(r, row, &line, err, err_sz)) == GD_OK) {
    s = gd_table_append_row(t, row, line);
    if (s != GD_OK) {
      s = gdi_errf(err, err_sz, s, "%s:%ld: out of memory", r->L.name, line);
      break;
    }
    if (r->o.progress) {
      double f = gdi_lines_fraction(&r->L);
      if (f >= next_report && f < 1.0) {
        r->o.progress(r->o.progress_user, f, "reading");
        next_report = f + 0.005;
      }
    }
  }
  gdi_free(row);
  if (s != GD_ERR_NODATA) return s;
  if (r->o.progress) r->o.progress(r->o.progress_user, 1.0, "reading");
  r->hdr = NULL;
  *out = t;
  return GD_OK;
}

gdStatus gd_csv_read(const char* path, const gdCsvOptions* opts, gdTable** out, char* err,
                     size_t err_sz) {
  if (!out) return gdi_errf(err, err_sz, GD_ERR_ARG, "no output table");
  *out = NULL;
  gdCsvReader* r = NULL;
  GD_TRY(gd_csv_open(path, opts, &r, err, err_sz));
  gdStatus s = read_all(r, out, err, err_sz);
  gd_csv_close(r);
  return s;
}

gdStatus gd_csv_read_mem(const char* data, size_t size, const char* name, const gdCsvOptions* opts,
                         gdTable** out, char* err, size_t err_sz) {
  if (!out) return gdi_errf(err, err_sz, GD_ERR_ARG, "no output table");
  *out = NULL;
  gdCsvReader* r = gdi_calloc(1, sizeof *r);
  if (!r) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "out of memory");
  gdi_lines_mem(&r->L, data, size, name);
  gdStatus s = reader_start(r, opts, err, err_sz);
  if (s == GD_OK) s = read_all(r, out, err, err_sz);
  gd_csv_close(r);
  return s;
}

/* ---- writer */

/* a name, quoted per RFC 4180 when it holds the separator, a quote or a line break */
static void write_name(FILE* f, const char* s, char delim) {
  if (!strchr(s, delim) && !strpbrk(s, "\"\r\n") && s[0] != '#' && s[0] != '%') {
    fputs(s, f);
    return;
  }
  fputc('"', f);
  for (; *s; s++) {
    if (*s == '"') fputc('"', f);
    fputc(*s, f);
  }
  fputc('"', f);
}

/* metadata lines and the header row */
static void write_header(const gdTable* t, FILE* f, const gdWriteOptions* o, char d) {
  /* metadata as "# key: value" (line breaks in values become spaces) */
  if (o->write_meta)
    for (size_t i = 0; i < t->nmeta; i++) {
      fprintf(f, "# %s: ", t->meta[i].key);
      for (const char* v = t->meta[i].value; *v; v++) fputc(*v == '\n' || *v == '\r' ? ' ' : *v, f);
      fputc('\n', f);
    }
  /* header */
  for (size_t j = 0; j < t->ncols; j++) {
    if (j) fputc(d, f);
    write_name(f, t->col[j].name, d);
  }
  fputc('\n', f);
}

/* one row (row i of t, or the values v); NaN as an empty field */
static void write_row(FILE* f, const gdTable* t, size_t i, const double* v, size_t ncols, int precision, char d) {
  for (size_t j = 0; j < ncols; j++) {
    if (j) fputc(d, f);
    double x = t ? t->col[j].v[i] : v[j];
    if (!isnan(x)) gdi_write_number(f, x, precision);
    else if (ncols == 1) fputs("\"\"", f); /* a blank line would be skipped on reading */
  }
  fputc('\n', f);
}

gdStatus gd_csv_write_stream(const gdTable* t, FILE* f, const gdWriteOptions* opts) {
  if (!t || !f) return GD_ERR_ARG;
  gdWriteOptions o = opts ? *opts : gd_write_default_options;
  char d = o.delim ? o.delim : ',';
  if (t->ncols == 0) return GD_ERR_NODATA;
  write_header(t, f, &o, d);
  for (size_t i = 0; i < t->nrows; i++) write_row(f, t, i, NULL, t->ncols, o.precision, d);
  return ferror(f) ? GD_ERR_IO : GD_OK;
}

struct gdCsvWriter {
  gdAtomicFile* a;
  size_t ncols;
  int precision;
  char delim;
};

gdStatus gd_csv_writer_open(gdCsvWriter** out, const char* path, const gdTable* header,
                            const gdWriteOptions* opts, char* err, size_t err_sz) {
  if (!out || !header) return gdi_errf(err, err_sz, GD_ERR_ARG, "no writer or header");
  *out = NULL;
  if (header->ncols == 0) return gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: no columns to write", path ? path : "");
  gdWriteOptions o = opts ? *opts : gd_write_default_options;
  gdCsvWriter* w = gdi_calloc(1, sizeof *w);
  if (!w) return gdi_errf(err, err_sz, GD_ERR_NOMEM, "%s: out of memory", path ? path : "");
  gdStatus s = gd_atomic_open(&w->a, path, err, err_sz);
  if (s != GD_OK) {
    gdi_free(w);
    return s;
  }
  w->ncols = header->ncols;
  w->precision = o.precision;
  w->delim = o.delim ? o.delim : ',';
  write_header(header, gd_atomic_stream(w->a), &o, w->delim);
  *out = w;
  return GD_OK;
}

gdStatus gd_csv_writer_row(gdCsvWriter* w, const double* values) {
  if (!w || !values) return GD_ERR_ARG;
  FILE* f = gd_atomic_stream(w->a);
  write_row(f, NULL, 0, values, w->ncols, w->precision, w->delim);
  return ferror(f) ? GD_ERR_IO : GD_OK;
}

gdStatus gd_csv_writer_close(gdCsvWriter* w, int commit, char* err, size_t err_sz) {
  if (!w) return GD_OK;
  gdStatus s = GD_OK;
  if (commit) s = gd_atomic_commit(w->a, err, err_sz);
  else gd_atomic_abort(w->a);
  gdi_free(w);
  return s;
}

gdStatus gd_csv_write(const gdTable* t, const char* path, const gdWriteOptions* opts, char* err,
                      size_t err_sz) {
  if (!t) return gdi_errf(err, err_sz, GD_ERR_ARG, "no table");
  if (t->ncols == 0) return gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: the table has no columns", path ? path : "");
  gdAtomicFile* a = NULL;
  GD_TRY(gd_atomic_open(&a, path, err, err_sz));
  gdStatus s = gd_csv_write_stream(t, gd_atomic_stream(a), opts);
  if (s != GD_OK) {
    gd_atomic_abort(a);
    return gdi_errf(err, err_sz, s, "%s: write error", path);
  }
  return gd_atomic_commit(a, err, err_sz);
}
