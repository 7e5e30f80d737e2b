/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: atomic output files. Every writer (and every CLI command) writes
 * through gdAtomicFile: a temporary file `PATH.tmp.XXXXXX` in the same
 * directory, renamed onto PATH only on success, removed on failure, so no
 * partial output is ever left. src/io/atomic.c. */
#ifndef GAITDYN_ATOMIC_H
#define GAITDYN_ATOMIC_H

#include <stddef.h>
#include <stdio.h>

#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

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

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_ATOMIC_H */
