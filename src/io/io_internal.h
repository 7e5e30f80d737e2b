/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn io internals shared by the format readers (never installed).
 *
 * - gdiLines: a line reader over a file or a memory buffer that counts lines,
 *   refuses NUL bytes (binary data) and bounds the line length, so every
 *   parser reports "file:line" and none reads an unbounded line.
 * - gdi_parse_number: strict number parsing (strtod over the whole field).
 * - gdi_read_file/gdi_read_stream: a whole file into memory, bounded. */
#ifndef GAITDYN_IO_INTERNAL_H
#define GAITDYN_IO_INTERNAL_H

#include <stdio.h>

#include "gaitdyn/io/io.h"
#include "core/internal.h"

/* longest accepted line, bytes (a longer one is reported as malformed) */
#define GDI_LINE_MAX ((size_t)64 << 20)

typedef struct gdiLines {
  FILE* f;            /* NULL when reading memory */
  const char* mem;    /* memory input (or the file read buffer) */
  size_t mem_len, mem_pos;
  char* rbuf;         /* file read buffer */
  char* buf;          /* current line, NUL-terminated, newline kept */
  size_t len, cap;
  long lineno;        /* 1-based number of the current line */
  const char* name;   /* for messages */
  double size;        /* bytes of the input (file size when known, else 0) */
  double consumed;    /* bytes of the input handed out as lines so far */
} gdiLines;

/* fraction of the input consumed, in [0, 1] (0 when the size is unknown) */
double gdi_lines_fraction(const gdiLines* L);

/* open a file (GD_ERR_IO "name: cannot open: reason") */
gdStatus gdi_lines_open(gdiLines* L, const char* path, char* err, size_t err_sz);
/* read from memory; name used in messages (NULL: "<memory>") */
void gdi_lines_mem(gdiLines* L, const char* data, size_t size, const char* name);
/* next line into L->buf/L->len (newline kept); *got = 0 at end of input.
 * GD_ERR_FORMAT for a NUL byte or an over-long line, GD_ERR_IO, GD_ERR_NOMEM */
gdStatus gdi_lines_next(gdiLines* L, int* got, char* err, size_t err_sz);
void gdi_lines_close(gdiLines* L);

/* the whole file at path in *data, NUL-terminated (gdi_free it), *size bytes
 * without the NUL. At most max bytes: a longer file is GD_ERR_FORMAT
 * "path: larger than max bytes; not a WHAT file" (what NULL: without the
 * last part). GD_ERR_IO "path: cannot open: reason" or "path: read error",
 * GD_ERR_NOMEM "path: out of memory". On error *data is NULL. */
gdStatus gdi_read_file(const char* path, size_t max, const char* what, char** data, size_t* size, char* err,
                       size_t err_sz);
/* the same from f (left open) to its end, name in the messages; for readers
 * that open the file themselves */
gdStatus gdi_read_stream(FILE* f, const char* name, size_t max, const char* what, char** data, size_t* size,
                         char* err, size_t err_sz);

/* a reader that parses a whole table from lines */
typedef gdStatus (*gdiLineParser)(gdiLines* L, gdTable** out, char* err, size_t err_sz);

/* run parse over the file at path, or over size bytes at data (name used in
 * messages): *out is NULL on error; GD_ERR_ARG when out is NULL */
gdStatus gdi_lines_parse_file(gdiLineParser parse, const char* path, gdTable** out, char* err, size_t err_sz);
gdStatus gdi_lines_parse_mem(gdiLineParser parse, const char* data, size_t size, const char* name, gdTable** out,
                             char* err, size_t err_sz);

/* strip trailing CR/LF and blanks of L->buf in place; returns the new length */
size_t gdi_rstrip(char* s, size_t len);
/* pointer past leading blanks (space, tab, carriage return) */
const char* gdi_lskip(const char* s);

/* fields of a line, pointing into the line (split in place) */
typedef struct gdiFields {
  char** v;
  size_t n, cap;
} gdiFields;
/* split s in place: tabs = 1 on every tab (empty cells kept, cells trimmed),
 * tabs = 0 on runs of whitespace. GD_ERR_NOMEM */
gdStatus gdi_split(char* s, int tabs, gdiFields* f);
void gdi_fields_free(gdiFields* f);

/* number parse results */
enum { GDI_NUM_OK = 0, GDI_NUM_EMPTY, GDI_NUM_BAD, GDI_NUM_NONFINITE, GDI_NUM_RANGE };
/* strict number: optional blanks, a decimal number (no hex) consuming the
 * whole NUL-terminated field, optional blanks */
int gdi_parse_number(const char* s, double* out);

/* duplicate a string (n bytes) through gdi_malloc; NULL on failure */
char* gdi_strndup(const char* s, size_t n);
char* gdi_strdup(const char* s);

/* quote at most 40 characters of a field for a message, non-printables as '?' */
void gdi_quote_field(char* dst, size_t dst_sz, const char* s);

/* format a number: precision 1..17 significant digits, or 0 for the
 * shortest text that reads back to the same double; nan, inf, -inf */
void gdi_format_number(char buf[32], double v, int precision);
void gdi_write_number(FILE* f, double v, int precision);

#endif
