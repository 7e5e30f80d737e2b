/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: CSV tables (RFC 4180, libcsv): header row of names, optional `#`
 * comment and `# key: value` metadata lines, comma/tab/semicolon, strict
 * numbers; whole-table reading and writing, and a row-by-row reader and
 * writer for enormous files. src/io/csv.c. */
#ifndef GAITDYN_CSV_H
#define GAITDYN_CSV_H

#include <stddef.h>
#include <stdio.h>

#include "gaitdyn/core/types.h"
#include "gaitdyn/io/table.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How empty fields are read. */
typedef enum gdCsvEmpty {
  GD_CSV_EMPTY_ERROR = 0, /* an empty field is an error naming line and column */
  GD_CSV_EMPTY_NAN        /* an empty field reads as NaN (gaps, missing markers) */
} gdCsvEmpty;

/* CSV reading options. Start from gd_csv_default_options. */
typedef struct gdCsvOptions {
  char delim;            /* ',', '\t', ';'; 0 = detect from the header line
                            (tab if it has one, else ';' if it has one and no ',', else ',') */
  char comment;          /* lines starting with it are comments (default '#'); "# key: value"
                            lines before the header become metadata; 0 = none */
  int header_rows;       /* rows of column names (default 1). With 2 or more (gaitmap's
                            "sensor"/"axis" rows) the names of a column are joined with '_',
                            skipping empty parts. A header line starting with '%' (GTK
                            rawdata.txt) has the '%' removed. Empty names become
                            "column_<n>" (1-based). */
  gdCsvEmpty empty;      /* empty fields: error (default) or NaN */
  int allow_nonfinite;   /* 0 (default): "nan", "inf" and overflowing numbers are errors;
                            1: read as NaN/±Inf */
  gdProgressFn progress; /* gd_csv_read / gd_csv_read_mem: called with the fraction of the
                            input's bytes read (stage "reading"), at most ~200 times, and
                            with 1 at the end of a successful read; NULL (default): none */
  void* progress_user;   /* passed to progress */
} gdCsvOptions;

/* {',' detection (0), '#', 1, GD_CSV_EMPTY_ERROR, 0, no progress} */
GD_API extern const gdCsvOptions gd_csv_default_options;

/* Read a whole CSV file into a new table (opts NULL: defaults). Rows must all
 * have the header's number of fields; every field must be a number (strtod
 * on the whole field, surrounding blanks allowed, hex refused). Errors (all
 * with file:line[:column 'name']): GD_ERR_IO (cannot open/read),
 * GD_ERR_NODATA (empty file or no header), GD_ERR_FORMAT (ragged row,
 * duplicated column name, not a number, NUL byte/binary data, unterminated
 * quote), GD_ERR_NONFINITE (nan/inf/overflow when not allowed), GD_ERR_NOMEM.
 * A table with a header and zero rows is returned as GD_OK. */
GD_API gdStatus gd_csv_read(const char* path, const gdCsvOptions* opts, gdTable** out,
                            char* err, size_t err_sz);

/* Parse CSV from memory (name is used in messages; NULL: "<memory>"). */
GD_API gdStatus gd_csv_read_mem(const char* data, size_t size, const char* name,
                                const gdCsvOptions* opts, gdTable** out, char* err, size_t err_sz);

/* Write a table as CSV to path atomically (opts NULL: defaults). The header
 * has the column names (units in the suffixes); metadata as "# key: value". */
GD_API gdStatus gd_csv_write(const gdTable* t, const char* path, const gdWriteOptions* opts,
                             char* err, size_t err_sz);

/* Write a table as CSV to an open stream (for gdAtomicFile users). */
GD_API gdStatus gd_csv_write_stream(const gdTable* t, FILE* f, const gdWriteOptions* opts);

/* Row-by-row CSV writer (atomic, like gd_csv_write) for outputs too long to
 * hold: the header (names, metadata) comes from a table whose rows, if
 * any, are ignored. */
typedef struct gdCsvWriter gdCsvWriter;

/* Create PATH.tmp.XXXXXX and write the metadata and header. GD_ERR_IO,
 * GD_ERR_NOMEM, GD_ERR_NODATA (no columns). */
GD_API gdStatus gd_csv_writer_open(gdCsvWriter** out, const char* path, const gdTable* header,
                                   const gdWriteOptions* opts, char* err, size_t err_sz);

/* Append one row of header->ncols values (NaN written as an empty field). */
GD_API gdStatus gd_csv_writer_row(gdCsvWriter* w, const double* values);

/* Finish: commit = 1 renames onto PATH (GD_ERR_IO if anything failed to
 * write), commit = 0 removes the temporary file. Frees w (NULL accepted). */
GD_API gdStatus gd_csv_writer_close(gdCsvWriter* w, int commit, char* err, size_t err_sz);

/* Row-by-row CSV reader for files too big to load (memory stays bounded by
 * one line plus the columns). */
typedef struct gdCsvReader gdCsvReader;

/* Open path and read its metadata and header. The returned reader's column
 * names/units are described by a zero-row table (gd_csv_reader_header). */
GD_API gdStatus gd_csv_open(const char* path, const gdCsvOptions* opts, gdCsvReader** out,
                            char* err, size_t err_sz);

/* Header (column names, units, metadata) as a table with no rows; owned by r. */
GD_API const gdTable* gd_csv_reader_header(const gdCsvReader* r);

/* Read the next row into values (ncols doubles). *line receives its source
 * line (nullable). Returns GD_OK with a row, GD_ERR_NODATA at the end of the
 * file (no message), or an error with the same messages as gd_csv_read. */
GD_API gdStatus gd_csv_next(gdCsvReader* r, double* values, long* line, char* err, size_t err_sz);

/* Close the reader. NULL is accepted. */
GD_API void gd_csv_close(gdCsvReader* r);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_CSV_H */
