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
  double per_row;     /* bytes per data row in the first block */
  int threads;        /* gdi_fcsv_stream's threads: 0 (gdi_fcsv_open's) the online CPUs, at most 4; n > 0: n */
  size_t block_bytes; /* gdi_fcsv_stream's blocks: 0 (gdi_fcsv_open's) about chunk_rows rows; n > 0: n bytes */
  int sequential;     /* 1: gdi_fcsv_read and gdi_fcsv_stream read in one thread, block after block,
                         without gdi_fcsv_stream_blocks (0, gdi_fcsv_open's: through it) */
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
 * built: a file left to the table reader then shows one bar). A regular file
 * is parsed in blocks by fc->threads threads (gdi_fcsv_stream_blocks), the
 * chunks appended to the arrays in the file's order. GD_ERR_NOMEM,
 * GD_ERR_UNSUPPORTED (fc->why); on error the arrays are freed. */
gdStatus gdi_fcsv_read(gdiFastCsv* fc, const int* dst, const size_t* off, gdiFcsvGroup* groups, size_t ngroups,
                       size_t* nrows, int* nonfinite, gdProgressFn progress, void* progress_user);

/* gdi_fcsv_read in chunks, in little memory, from the first data row:
 * sink(user, rows) gets the rows a chunk at a time, at most chunk_rows, in
 * the file's order, in rows [0, rows) of the groups' arrays (v NULL on entry;
 * the arrays are the reader's, valid during the call); it returns GD_OK to
 * go on, any other status stops the reading with it. *nrows: all the data
 * rows. A regular file is parsed by fc->threads threads
 * (gdi_fcsv_stream_blocks); the sink runs in the caller's thread. */
typedef gdStatus (*gdiFcsvSink)(void* user, size_t rows);
gdStatus gdi_fcsv_stream(gdiFastCsv* fc, const int* dst, const size_t* off, gdiFcsvGroup* groups, size_t ngroups,
                         size_t chunk_rows, gdiFcsvSink sink, void* sink_user, size_t* nrows, gdProgressFn progress,
                         void* progress_user);

/* gdi_fcsv_stream of a regular file, its blocks parsed by fc->threads
 * threads (gait_csv_blocks.c): the same rows, values and checks, handed to
 * sink in the file's order, at most chunk_rows at a time. *taken 0: not
 * this file (not a regular file, too many columns or groups): nothing done. */
#define GDI_FCSV_BLOCKS_MAXCOLS 1024
gdStatus gdi_fcsv_stream_blocks(gdiFastCsv* fc, const int* dst, const size_t* off, gdiFcsvGroup* groups,
                                size_t ngroups, size_t chunk_rows, gdiFcsvSink sink, void* sink_user, size_t* nrows,
                                gdProgressFn progress, void* progress_user, int* taken);

/* GD_ERR_UNSUPPORTED with the reason in fc->why */
gdStatus gdi_fcsv_unsupported(gdiFastCsv* fc, const char* why);

/* Back to the first data row, for another reading of the file. GD_ERR_UNSUPPORTED (fc->why). */
gdStatus gdi_fcsv_rewind(gdiFastCsv* fc);

/* The layout of a reading's rows: column j goes to base[j][row * step[j]]
 * (NULL: passed over); the columns from nread on are all passed over, so a
 * row's rest is not looked at. */
typedef struct gdiFcsvLayout {
  char delim;
  size_t ncols, nread;
  double* const* base;
  const size_t* step;
} gdiFcsvLayout;

/* base and step of the groups' arrays for dst and off (as gdi_fcsv_read
 * takes them; dst[j] < 0: into *sink, not kept); returns nread. */
size_t gdi_fcsv_bases(double** base, size_t* step, const int* dst, const size_t* off, const gdiFcsvGroup* g,
                      size_t ncols, double* sink);

/* The rows at *pp in [*pp, e) (e just after a '\n', a NUL at e) that start
 * before s, into rows *n.. of the layout, at most up to row cap; *pp and *n
 * are left after the last row parsed. 0: a row this reader does not take
 * (the table reader's). */
int gdi_fcsv_parse_rows(const char** pp, const char* e, const char* s, const gdiFcsvLayout* L, size_t* n, size_t cap,
                        int* nonfinite);

/* Close the file and free the header and the block (not the groups). */
void gdi_fcsv_close(gdiFastCsv* fc);

#endif
