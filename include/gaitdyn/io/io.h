/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: tables of time series and the file formats that carry them.
 *
 * A gdTable is what every reader produces and every writer consumes: named
 * double columns of equal length, a unit per column parsed from the name
 * suffix (knee_flexion_deg, hip_torque_Nm, time_s), the source line of every
 * row (for error messages that name the line), and key/value metadata taken
 * from the file header (model source, inDegrees, DataRate, ...).
 *
 * Formats, one source file each (src/io/):
 *   - CSV (RFC 4180, libcsv): header row of names, optional `#` comment and
 *     `# key: value` metadata lines, comma/tab/semicolon, strict numbers;
 *     whole-table reading and a row-by-row reader for enormous files.
 *   - OpenSim .mot/.sto: "Storage" version 1 (nRows/nColumns/inDegrees),
 *     TimeSeriesTable versions 2-3 (DataType/OpenSimVersion) and old SIMM
 *     headers (datacolumns/datarows/range); writes version 1.
 *   - OpenSim .trc marker trajectories (PathFileType 4), mm or m.
 *
 * Units: SI inside. A column's unit comes from its name suffix (table in
 * gd_unit_from_name); degrees and millimetres are converted to SI in one
 * place, gd_table_convert() / gd_table_to_si().
 *
 * Output: every writer (and every CLI command) writes through gdAtomicFile:
 * a temporary file `PATH.tmp.XXXXXX` in the same directory, renamed onto
 * PATH only on success, removed on failure, so no partial output is ever left.
 *
 * Errors: readers return a gdStatus and, when err is not NULL, a message
 * "file:line[:column 'name']: what was expected, got what". The library never
 * prints and never exits. All memory is owned by the returned objects; free
 * them with the matching *_free / *_close (which accept NULL). */
#ifndef GAITDYN_IO_H
#define GAITDYN_IO_H

#include <stddef.h>
#include <stdio.h>

#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------ units */

/* Units recognised from a column-name suffix. GD_UNIT_NONE: the name has no
 * recognised suffix (e.g. "time", "knee_angle_r", "acc_x"); the command that
 * uses the column decides what it means. */
typedef enum gdUnit {
  GD_UNIT_NONE = 0,  /* no recognised suffix */
  GD_UNIT_S,         /* _s      second */
  GD_UNIT_MS,        /* _ms     millisecond */
  GD_UNIT_HZ,        /* _Hz     hertz */
  GD_UNIT_RAD,       /* _rad    radian */
  GD_UNIT_DEG,       /* _deg    degree */
  GD_UNIT_RAD_S,     /* _rad_s  radian per second */
  GD_UNIT_DPS,       /* _dps    degree per second (also _deg_s) */
  GD_UNIT_RAD_S2,    /* _rad_s2 radian per second squared */
  GD_UNIT_DEG_S2,    /* _deg_s2 degree per second squared */
  GD_UNIT_M,         /* _m      metre */
  GD_UNIT_MM,        /* _mm     millimetre */
  GD_UNIT_CM,        /* _cm     centimetre */
  GD_UNIT_M_S,       /* _m_s    metre per second */
  GD_UNIT_M_S2,      /* _m_s2   metre per second squared */
  GD_UNIT_G,         /* _g      standard gravity (accelerometers), 9.80665 m/s² */
  GD_UNIT_KG,        /* _kg     kilogram */
  GD_UNIT_N,         /* _N      newton */
  GD_UNIT_NM,        /* _Nm     newton metre */
  GD_UNIT_W,         /* _W      watt */
  GD_UNIT_J,         /* _J      joule */
  GD_UNIT_N_KG,      /* _N_per_kg  (also _N_kg)  newton per kilogram body mass */
  GD_UNIT_NM_KG,     /* _Nm_per_kg (also _Nm_kg) newton metre per kilogram */
  GD_UNIT_W_KG,      /* _W_per_kg  (also _W_kg)  watt per kilogram */
  GD_UNIT_J_KG,      /* _J_per_kg  (also _J_kg)  joule per kilogram */
  GD_UNIT_PCT,       /* _pct    percent */
  GD_UNIT_NS_M,      /* _Ns_m   newton second per metre (damping) */
  GD_NUNIT
} gdUnit;

/* Unit of a column name from its suffix (longest match after the last
 * underscores, case-sensitive: "_N" is newton, "_m" metre). When stem_len is
 * not NULL it receives the length of the name without the suffix (the whole
 * length for GD_UNIT_NONE). Never fails; NULL name gives GD_UNIT_NONE. */
GD_API gdUnit gd_unit_from_name(const char* name, size_t* stem_len);

/* Canonical suffix without the underscore ("deg", "rad_s", "Nm_per_kg"),
 * "" for GD_UNIT_NONE and out-of-range values. */
GD_API const char* gd_unit_suffix(gdUnit u);

/* The SI unit of the same quantity (DEG -> RAD, DPS -> RAD_S, MM -> M,
 * MS -> S, G -> M_S2, ...); SI units and NONE map to themselves. */
GD_API gdUnit gd_unit_si(gdUnit u);

/* Factor f with value_in_to = f * value_in_from. GD_ERR_UNITS when the two
 * units measure different quantities (or either is NONE and they differ). */
GD_API gdStatus gd_unit_factor(gdUnit from, gdUnit to, double* factor);

/* ------------------------------------------------------------------ table */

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

/* -------------------------------------------------------- atomic output */

/* A file being written atomically: data go to PATH.tmp.XXXXXX in the same
 * directory; commit renames it onto PATH, abort removes it. The path "-"
 * writes to stdout directly (commit flushes). */
typedef struct gdAtomicFile gdAtomicFile;

/* Create the temporary file. GD_ERR_IO with "PATH: cannot create ...: reason". */
GD_API gdStatus gd_atomic_open(gdAtomicFile** out, const char* path, char* err, size_t err_sz);

/* The stream to write to (valid until commit/abort). */
GD_API FILE* gd_atomic_stream(gdAtomicFile* a);

/* Flush, check for write errors, close and rename onto the final path; frees
 * a. On any failure the temporary file is removed and GD_ERR_IO returned. */
GD_API gdStatus gd_atomic_commit(gdAtomicFile* a, char* err, size_t err_sz);

/* Close and remove the temporary file, free a. NULL is accepted. */
GD_API void gd_atomic_abort(gdAtomicFile* a);

/* ---------------------------------------------------------------- writers */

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

/* -------------------------------------------------------------------- CSV */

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

/* --------------------------------------------------------- OpenSim .mot/.sto */

/* Read an OpenSim .mot/.sto file: version 1 ("Storage": name, version=1,
 * nRows=, nColumns=, inDegrees=, endheader), versions 2-3 (key=value lines,
 * DataType=double, OpenSimVersion=, endheader) and SIMM headers (name line,
 * datacolumns N, datarows N, range a b, endheader). Values are split on any
 * whitespace; CRLF accepted. The first label must be "time" (its unit is set
 * to seconds); every key=value / "key value" header line becomes metadata
 * (also "name" for the first line). Columns are NOT converted: with
 * inDegrees=yes the rotational coordinates are in degrees and translations
 * in metres, as in the file; the caller decides (gd_opensim_in_degrees).
 * nRows/datarows disagreeing with the data is a warning in t->warning.
 * Errors (file:line[:column]): GD_ERR_IO, GD_ERR_NODATA, GD_ERR_FORMAT (no
 * endheader, row length mismatch, not a number, first label not time),
 * GD_ERR_UNSUPPORTED (DataType other than double, Vec3, UnitVec3,
 * Quaternion, Vec6, SpatialVec), GD_ERR_NOMEM. Vector types (OpenSense
 * orientation files, marker .sto files) have cells "a,b,c" or "~[a,b,c]" and
 * become one column per component: label_x/_y/_z (Vec3, UnitVec3),
 * label_w/_x/_y/_z (Quaternion, scalar first), label_1.._6 (Vec6, SpatialVec). */
GD_API gdStatus gd_opensim_read(const char* path, gdTable** out, char* err, size_t err_sz);

/* Parse .mot/.sto from memory (name used in messages). */
GD_API gdStatus gd_opensim_read_mem(const char* data, size_t size, const char* name,
                                    gdTable** out, char* err, size_t err_sz);

/* 1 when the table's metadata says inDegrees=yes, 0 when no or absent. */
GD_API int gd_opensim_in_degrees(const gdTable* t);

/* Write a .mot/.sto "Storage" version 1 file atomically: name line,
 * version=1, nRows, nColumns, inDegrees, endheader, tab-separated labels and
 * values (opts->precision digits, '.' decimal separator). The time column
 * (found by gd_table_find_any {"time", "time_s"}) is written first as
 * "time"; GD_ERR_FORMAT if there is none. Other names are written unchanged. */
GD_API gdStatus gd_opensim_write(const gdTable* t, const char* path, const gdWriteOptions* opts,
                                 char* err, size_t err_sz);

/* ------------------------------------------------------------------ .trc */

/* Read an OpenSim .trc marker file (PathFileType 4): the 8 keys of lines
 * 2-3 become metadata (DataRate, Units, ...), markers come from line 4 and
 * the X1/Y1/Z1 labels from line 5. The table has "frame", "time_s" and, per
 * marker M, columns "M_x_<u>", "M_y_<u>", "M_z_<u>" with u the file's Units
 * (mm or m). Empty cells (marker gaps) read as NaN. Errors as for
 * gd_opensim_read; GD_ERR_UNITS for Units other than mm, cm or m. */
GD_API gdStatus gd_trc_read(const char* path, gdTable** out, char* err, size_t err_sz);

/* Parse .trc from memory (name used in messages). */
GD_API gdStatus gd_trc_read_mem(const char* data, size_t size, const char* name, gdTable** out,
                                char* err, size_t err_sz);

/* Write a .trc file atomically from a table with a time column (time_s or
 * time) and marker triples "M_x_<u>", "M_y_<u>", "M_z_<u>" (u mm or m, the
 * same for all markers; an optional "frame" column is used for Frame#,
 * otherwise frames count from 1). DataRate comes from the "DataRate"
 * metadata, else from the median time step (GD_ERR_NODATA when neither
 * exists, e.g. a single sample). GD_ERR_FORMAT when the columns do not form
 * triples, GD_ERR_UNITS for mixed units. */
GD_API gdStatus gd_trc_write(const gdTable* t, const char* path, const gdWriteOptions* opts,
                             char* err, size_t err_sz);

/* ------------------------------------------------- format by file name */

typedef enum gdFormat {
  GD_FORMAT_AUTO = 0, /* from the file name extension */
  GD_FORMAT_CSV,      /* .csv, .tsv, .txt */
  GD_FORMAT_MOT,      /* .mot, .sto (OpenSim Storage) */
  GD_FORMAT_TRC,      /* .trc */
  GD_FORMAT_C3D,      /* .c3d (read by the C3D module) */
  GD_NFORMAT
} gdFormat;

/* Format from a path's extension (case-insensitive); GD_FORMAT_AUTO when
 * unknown. */
GD_API gdFormat gd_io_format_from_path(const char* path);

/* Format from a name ("csv", "mot", "sto", "trc", "c3d"); GD_FORMAT_AUTO when unknown. */
GD_API gdFormat gd_io_format_from_name(const char* name);

/* Short name of a format ("csv", "mot", "trc", "c3d"; "auto"). */
GD_API const char* gd_io_format_name(gdFormat f);

/* Read any table format (fmt AUTO: from the extension; csv_opts used for
 * CSV, NULL = defaults). C3D gives the marker trajectories
 * (gd_c3d_points_table with markers_only = 1: frame, time_s, M_x_<u>...).
 * GD_ERR_UNSUPPORTED for an unknown extension. */
GD_API gdStatus gd_io_read(const char* path, gdFormat fmt, const gdCsvOptions* csv_opts,
                           gdTable** out, char* err, size_t err_sz);

/* Write a table in a format (AUTO: from the extension) atomically. */
GD_API gdStatus gd_io_write(const gdTable* t, const char* path, gdFormat fmt,
                            const gdWriteOptions* opts, char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_IO_H */
