/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: tables of time series (gdTable), what every reader produces and
 * every writer consumes: named double columns of equal length, a unit per
 * column parsed from the name suffix (unit.h), the source line of every row
 * (for error messages that name the line), and key/value metadata taken
 * from the file header (model source, inDegrees, DataRate, ...); and the
 * options the table writers share (gdWriteOptions). src/io/table.c.
 *
 * Errors: functions return a gdStatus and, when err is not NULL, a message
 * "file:line[:column 'name']: what was expected, got what". The library never
 * prints and never exits. All memory is owned by the returned objects; free
 * them with the matching *_free / *_close (which accept NULL). */
#ifndef GAITDYN_TABLE_H
#define GAITDYN_TABLE_H

#include <stddef.h>

#include "gaitdyn/core/types.h"
#include "gaitdyn/io/unit.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One column. Members are read-only for users; change them through the
 * gd_table_* functions. */
typedef struct gdColumn {
  char* name;   /* as in the file (NUL-terminated, non-empty, unique) */
  gdUnit unit;  /* from the name suffix, or set by the reader/command */
  double* v;    /* nrows values */
} gdColumn;

/* One metadata entry from a file header. */
typedef struct gdMeta {
  char* key;    /* e.g. "inDegrees", "DataRate", "model" */
  char* value;  /* e.g. "yes", "60.00" */
} gdMeta;

/* A time-series table. All members are read-only for users (use the
 * functions below to change a table). */
typedef struct gdTable {
  size_t nrows;     /* number of rows (samples) */
  size_t ncols;     /* number of columns */
  gdColumn* col;    /* ncols columns */
  long* line;       /* nrows source line numbers (1-based; 0 = not from a file) */
  size_t nmeta;     /* number of metadata entries */
  gdMeta* meta;     /* nmeta entries, in header order */
  char* source;     /* path the table was read from (for messages), or NULL */
  char warning[256];/* last non-fatal remark of the reader ("" when none), e.g.
                       "f.mot:3: nRows=73 but the file has 70 data rows" */
  /* private */
  size_t cap_rows, cap_cols, cap_meta;
} gdTable;

/* New empty table (no rows, no columns). GD_ERR_NOMEM, GD_ERR_ARG (out NULL). */
GD_API gdStatus gd_table_create(gdTable** out);

/* Free a table and everything it owns. NULL is accepted. */
GD_API void gd_table_free(gdTable* t);

/* Append a column named name (unit from its suffix). Existing rows get NaN.
 * GD_ERR_ARG for an empty name or a name already present (duplicates are
 * never allowed); index (nullable) receives the new column's index. */
GD_API gdStatus gd_table_add_column(gdTable* t, const char* name, size_t* index);

/* Append one row: values holds t->ncols doubles; line is the source line
 * (0 when not from a file). GD_ERR_NOMEM leaves the table unchanged. */
GD_API gdStatus gd_table_append_row(gdTable* t, const double* values, long line);

/* Rename a column (unit re-parsed from the new name). GD_ERR_ARG when col is
 * out of range or the name is empty or used by another column. */
GD_API gdStatus gd_table_rename(gdTable* t, size_t col, const char* name);

/* Set the unit of a column without changing its values or name (for a
 * command or a reader that knows it, e.g. OpenSim's "time" is in seconds). */
GD_API gdStatus gd_table_set_unit(gdTable* t, size_t col, gdUnit unit);

/* Convert a column to another unit of the same quantity, in place: values
 * scaled, unit set and the name suffix replaced (knee_deg -> knee_rad; a name
 * without suffix gets one appended). This is the one place where degrees,
 * millimetres etc. become SI. GD_ERR_UNITS for incompatible units. */
GD_API gdStatus gd_table_convert(gdTable* t, size_t col, gdUnit to);

/* Convert every column with a known non-SI unit to SI (gd_table_convert
 * with gd_unit_si()). */
GD_API gdStatus gd_table_to_si(gdTable* t);

/* Index of the column named exactly name, or -1. */
GD_API long gd_table_find(const gdTable* t, const char* name);

/* Index of the first column matching one of names[0..] (a NULL-terminated
 * list), or -1. Each candidate is tried in order, first as an exact name,
 * then case-insensitively, then against each column's stem (name without
 * unit suffix), so {"knee_flexion", NULL} finds "knee_flexion_deg". */
GD_API long gd_table_find_any(const gdTable* t, const char* const* names);

/* Values of the column named exactly name, or NULL. */
GD_API const double* gd_table_column(const gdTable* t, const char* name);

/* Set (replace or append) a metadata entry. */
GD_API gdStatus gd_table_set_meta(gdTable* t, const char* key, const char* value);

/* Value of a metadata key (exact match), or NULL. */
GD_API const char* gd_table_meta(const gdTable* t, const char* key);

/* Check that column col is a usable time base: at least one row, every value
 * finite and each strictly greater than the one before. On failure err names
 * the line of the first offending row, e.g. "walk.csv:12: time 0.1 s is not
 * after 0.1 s at line 11 (time must increase strictly)". GD_ERR_FORMAT,
 * GD_ERR_NODATA (no rows), GD_ERR_ARG. */
GD_API gdStatus gd_table_check_time(const gdTable* t, size_t col, char* err, size_t err_sz);

/* Check that every value of the given columns is finite (cols NULL: all
 * columns). err: "file:line:column 'name': value is NaN (empty field?)".
 * GD_ERR_NONFINITE, GD_ERR_ARG. */
GD_API gdStatus gd_table_check_finite(const gdTable* t, const size_t* cols, size_t ncols,
                                      char* err, size_t err_sz);


/* Options shared by the writers. */
typedef struct gdWriteOptions {
  int precision;         /* significant digits of %.*g, 1..17; 0 = 17 (round-trips every double) */
  char delim;            /* CSV field separator: ',' (default), '\t' or ';' */
  int write_meta;        /* CSV: write metadata as "# key: value" lines first (1 = yes) */
  const char* name;      /* .mot/.sto first header line (NULL: "gaitdyn"); .trc file name */
  int in_degrees;        /* .mot/.sto inDegrees flag: -1 = from the table's metadata
                            or the units of its columns, 0 = no, 1 = yes */
} gdWriteOptions;

/* {precision 0, ',', write_meta 1, name NULL, in_degrees -1} */
GD_API extern const gdWriteOptions gd_write_default_options;

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_TABLE_H */
