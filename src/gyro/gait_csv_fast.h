/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn (private): the one-pass reader of gyroscope CSVs behind
 * gd_gait_read_csv and gd_gait_read_csv_map (src/gyro/gait_csv_fast.c).
 *
 * It reads the file in blocks of GDI_FCSV_BLOCK bytes and parses each row's
 * numbers straight into the caller's arrays (the columns the recording needs;
 * the others are only checked to be numbers), so memory is the recording plus
 * one block. It takes only the files it reads exactly as the table reader
 * (gd_csv_read) does, bit for bit: anything else — a quote, a lone CR, a
 * field that is not a number, NaN or empty, a row with too many or too few
 * fields, a NUL byte, a line longer than a block — makes it stop with
 * GD_ERR_UNSUPPORTED and a reason, and the caller reads the file with the
 * table reader, which then gives its own answer (and its error naming the
 * file, line and column). Numbers: see gdi_fcsv_number in the .c file. */
#ifndef GAITDYN_GAIT_CSV_FAST_H
#define GAITDYN_GAIT_CSV_FAST_H

#include <stddef.h>
#include <stdio.h>

#include "gaitdyn/core/types.h"
#include "gaitdyn/io/table.h"

#define GDI_FCSV_BLOCK ((size_t)4 << 20) /* bytes read at a time (and longest line taken) */
#define GDI_FCSV_GROUPS 16               /* output arrays */
#define GDI_FCSV_SLACK 2                 /* bytes after a block's data: a last line end, a NUL */

/* one output array: rows × stride doubles, grown by the reader */
typedef struct gdiFcsvGroup {
  size_t stride; /* doubles per row */
  double* v;     /* owned by the caller once read (gdi_free) */
} gdiFcsvGroup;

typedef struct gdiFastCsv {
  const char* path;
  FILE* f;
  char* buf;          /* GDI_FCSV_BLOCK + GDI_FCSV_SLACK bytes */
  size_t len, pos;    /* bytes in buf, bytes of buf used */
  int eof;
  double size;        /* file size for the progress (0: unknown) */
  double consumed;    /* bytes parsed */
  char delim;
  gdTable* hdr;       /* the header as gd_csv_read reads it (zero rows) */
  size_t rows_est;    /* data rows expected from the size and the first block */
  int nonfinite;      /* a NaN or Inf (or empty) field was read */
  char why[160];      /* the reason for GD_ERR_UNSUPPORTED */
  long data_offset;   /* byte of the file where the data rows start */
  double progress_lo, progress_hi; /* the fraction of the file read is reported as lo + (hi − lo)·f
                                      (0, 1 from gdi_fcsv_open; a caller reading the file several
                                      times gives each reading its share) */
} gdiFastCsv;

/* Open path and read its header (header_rows rows; blank and '#' lines
 * around them as the table reader skips them) into fc->hdr. GD_ERR_NOMEM;
 * GD_ERR_UNSUPPORTED for anything the table reader should read (including a
 * file that cannot be opened or whose header is wrong). */
gdStatus gdi_fcsv_open(gdiFastCsv* fc, const char* path, int header_rows);

#define GDI_FCSV_SKIP (-2) /* dst[j] of a column passed over unread (a file already checked) */

/* Read every data row. Column j of the file goes to groups[dst[j]].v[row *
 * stride + off[j]] (dst[j] < 0: checked, not kept; GDI_FCSV_SKIP: not even
 * checked); the groups' arrays are
 * allocated here (v NULL on entry). *nrows: the data rows; *nonfinite: 1 when
 * a field was NaN, Inf or empty (0: every value finite). progress (nullable)
 * gets the fraction of the file read, stage "reading", every 1/200 of it as
 * gd_csv_read reports it (the final 1 is the caller's, once the recording is
 * built: a file left to the table reader then shows one bar). GD_ERR_NOMEM,
 * GD_ERR_UNSUPPORTED (fc->why); on error the arrays are freed. */
gdStatus gdi_fcsv_read(gdiFastCsv* fc, const int* dst, const size_t* off, gdiFcsvGroup* groups, size_t ngroups,
                       size_t* nrows, int* nonfinite, gdProgressFn progress, void* progress_user);

/* gdi_fcsv_read in chunks, in little memory: the groups' arrays (v NULL on
 * entry) hold chunk_rows rows, and each time they are full, and once at the
 * end with the rest, sink(user, rows) gets them (rows [0, rows) of the
 * arrays; it returns GD_OK to go on, any other status stops the reading
 * with it). *nrows: all the data rows. The arrays are freed at the end. */
typedef gdStatus (*gdiFcsvSink)(void* user, size_t rows);
gdStatus gdi_fcsv_stream(gdiFastCsv* fc, const int* dst, const size_t* off, gdiFcsvGroup* groups, size_t ngroups,
                         size_t chunk_rows, gdiFcsvSink sink, void* sink_user, size_t* nrows, gdProgressFn progress,
                         void* progress_user);

/* Count the data rows (*nrows) and read field col of each (col >= 0) into
 * *v (allocated here, the caller frees it also on error; NULL for col < 0),
 * parsed as gdi_fcsv_read parses it, from the reader's position on: a quick
 * reading of one column (the rows' other fields are not looked at, so a later
 * gdi_fcsv_read may still refuse the file). GD_ERR_NOMEM; GD_ERR_UNSUPPORTED
 * (fc->why): a field not read here. */
gdStatus gdi_fcsv_scan(gdiFastCsv* fc, long col, double** v, size_t* nrows);

/* Back to the first data row, for another reading of the file. GD_ERR_UNSUPPORTED (fc->why). */
gdStatus gdi_fcsv_rewind(gdiFastCsv* fc);

/* Close the file and free the header and the block (not the groups). */
void gdi_fcsv_close(gdiFastCsv* fc);

#endif
