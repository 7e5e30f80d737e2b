/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the rows of gdi_fcsv_stream parsed in blocks, by helper threads
 * ahead of the caller's thread (gait_csv_fast.h; docs/gyro.md §5.1).
 *
 * The data bytes of the file are cut into blocks of a fixed size. A block's
 * rows are the rows that start in it: the first starts after the first line
 * end at or after the byte before the block, the last may run on past the
 * block's end and is read through. So any thread can read (pread) and parse
 * any block without knowing the others, into a slot of its own, and the
 * caller's thread hands the slots' rows to the sink in the file's order,
 * parsing blocks itself while the next one is not ready. The numbers, the
 * checks, the rows and their order are those of the one-thread reading
 * (gait_csv_fast.c's parser on the same bytes); only the sink's chunks are
 * cut at other rows. Threads: POSIX threads; a worker that cannot be started
 * leaves its share to the caller's thread (the result is the same). Nothing
 * is allocated by a worker (the allocation counters of src/io/alloc.c are
 * the caller's). */
#define _XOPEN_SOURCE 700 /* pread, sysconf */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include "core/internal.h"
#include "gait_csv_fast.h"

#define MAX_THREADS 4               /* the caller's and up to 3 workers */
#define NSLOT (2 * MAX_THREADS)     /* blocks read ahead at most */
#define AHEAD ((size_t)64 << 10)    /* bytes read past a block for its last row (more when needed) */

enum { SLOT_FREE, SLOT_BUSY, SLOT_READY };

typedef struct slot {
  size_t b;        /* the block */
  int state;
  char* buf;       /* the byte before the block (none for block 0), the block, what follows */
  size_t len;      /* bytes in buf */
  const char* p;   /* the next row to parse */
  const char* end; /* just after the last row's line end */
  const char* stop;/* rows start before this */
  double* v[GDI_FCSV_GROUPS];
  double* base[GDI_FCSV_BLOCKS_MAXCOLS];
  double sink_val;
  size_t rows;
  int nonfinite, bad; /* bad: a row not taken, or a read error (why) */
  const char* why;
} slot;

typedef struct pool {
  gdiFastCsv* fc;
  int fd;
  const int* dst;
  const size_t* off;
  const gdiFcsvGroup* groups;
  size_t ngroups, cap, ncols, nread;
  size_t step[GDI_FCSV_BLOCKS_MAXCOLS];
  long long data0;    /* byte of the first data row */
  long long size;     /* of the file when the reading began */
  size_t bsize, nblocks, bufcap;
  size_t next_claim, next_use; /* the next block to parse, to hand to the sink */
  int quit;
  slot s[NSLOT];
  size_t nslot;
  pthread_mutex_t mu;
  pthread_cond_t work, ready;
} pool;

/* len bytes from offset into buf; *eof when the file ended first; -1 on a read error */
static long long read_at(int fd, char* buf, size_t len, long long offset, int* eof) {
  size_t got = 0;
  while (got < len) {
    ssize_t k = pread(fd, buf + got, len - got, (off_t)(offset + (long long)got));
    if (k < 0) return -1;
    if (k == 0) {
      *eof = 1;
      break;
    }
    got += (size_t)k;
  }
  return (long long)got;
}

/* the block's bytes read, and its rows found: [p, end) holds the rows that
 * start before stop. 0: a read error or a line longer than a block. */
static int block_bytes(pool* P, slot* S) {
  long long start = P->data0 + (long long)(S->b * P->bsize), from = S->b ? start - 1 : start;
  size_t lead = S->b ? 1 : 0, want = lead + P->bsize + (P->bsize < AHEAD ? P->bsize : AHEAD);
  int eof = 0;
  long long got = read_at(P->fd, S->buf, want, from, &eof);
  if (got < 0) return S->why = "read error", 0;
  S->len = (size_t)got;
  for (;;) {
    if (eof && S->len > 0 && S->buf[S->len - 1] != '\n') S->buf[S->len++] = '\n'; /* a last line without one */
    S->buf[S->len] = '\0';
    const char* nl = S->b ? memchr(S->buf, '\n', S->len) : NULL;
    size_t first = !S->b ? 0 : nl ? (size_t)(nl - S->buf) + 1 : S->len;
    size_t stop = lead + P->bsize < S->len ? lead + P->bsize : S->len;
    S->p = S->buf + first, S->stop = S->buf + stop, S->end = S->p;
    if (first >= stop) return 1; /* no row starts here */
    const char* last = memchr(S->buf + stop - 1, '\n', S->len - (stop - 1));
    if (last) return S->end = last + 1, 1;
    if (eof || S->len >= P->bufcap) return S->why = "a line longer than a block", 0;
    size_t more = P->bufcap - S->len; /* the last row runs on: read it through (twice as much each time) */
    if (more > S->len + 64) more = S->len + 64;
    got = read_at(P->fd, S->buf + S->len, more, from + (long long)S->len, &eof);
    if (got < 0) return S->why = "read error", 0;
    S->len += (size_t)got;
  }
}

/* rows of the slot from S->p on into its arrays (at most cap) */
static void block_rows(pool* P, slot* S) {
  gdiFcsvLayout L = {P->fc->delim, P->ncols, P->nread, S->base, P->step};
  S->rows = 0;
  if (!gdi_fcsv_parse_rows(&S->p, S->end, S->stop, &L, &S->rows, P->cap, &S->nonfinite))
    S->bad = 1, S->why = "a row the table reader reads (or refuses)";
}

static void block_parse(pool* P, slot* S) {
  S->rows = 0, S->nonfinite = 0, S->bad = 0;
  if (!block_bytes(P, S)) S->bad = 1;
  else block_rows(P, S);
}

/* under the lock: the next block to parse, its slot marked busy (NULL: none now) */
static slot* claim(pool* P) {
  if (P->quit || P->next_claim >= P->nblocks || P->next_claim >= P->next_use + P->nslot) return NULL;
  slot* S = &P->s[P->next_claim % P->nslot];
  S->b = P->next_claim++;
  S->state = SLOT_BUSY;
  return S;
}

/* parse S with the lock released, then mark it ready (lock held on entry and return) */
static void parse_unlocked(pool* P, slot* S) {
  pthread_mutex_unlock(&P->mu);
  block_parse(P, S);
  pthread_mutex_lock(&P->mu);
  S->state = SLOT_READY;
  pthread_cond_broadcast(&P->ready);
}

static void* worker(void* user) {
  pool* P = user;
  pthread_mutex_lock(&P->mu);
  while (!P->quit) {
    slot* S = claim(P);
    if (S) parse_unlocked(P, S);
    else pthread_cond_wait(&P->work, &P->mu);
  }
  pthread_mutex_unlock(&P->mu);
  return NULL;
}

/* the next block in the file's order, parsed (by a worker or here) */
static slot* next_ready(pool* P) {
  slot* want = &P->s[P->next_use % P->nslot];
  pthread_mutex_lock(&P->mu);
  while (!(want->state == SLOT_READY && want->b == P->next_use)) {
    slot* S = claim(P);
    if (S) parse_unlocked(P, S);
    else pthread_cond_wait(&P->ready, &P->mu);
  }
  pthread_mutex_unlock(&P->mu);
  return want;
}

static void release_slot(pool* P, slot* S) {
  pthread_mutex_lock(&P->mu);
  S->state = SLOT_FREE;
  P->next_use++;
  pthread_cond_broadcast(&P->work);
  pthread_mutex_unlock(&P->mu);
}

/* the slot's rows to the sink, cap at a time (a block with more rows than
 * cap is finished here); the groups' arrays are the slot's meanwhile */
static gdStatus hand_on(pool* P, slot* S, gdiFcsvGroup* groups, gdiFcsvSink sink, void* sink_user, size_t* total) {
  for (;;) {
    if (S->bad) return gdi_fcsv_unsupported(P->fc, S->why);
    P->fc->nonfinite |= S->nonfinite;
    for (size_t k = 0; k < P->ngroups; k++) groups[k].v = S->v[k];
    gdStatus st = S->rows ? sink(sink_user, S->rows) : GD_OK;
    for (size_t k = 0; k < P->ngroups; k++) groups[k].v = NULL;
    *total += S->rows;
    if (st != GD_OK || !(S->p < S->stop)) return st;
    block_rows(P, S);
  }
}

static void pool_free(pool* P) {
  for (size_t i = 0; i < P->nslot; i++) {
    gdi_free(P->s[i].buf);
    for (size_t k = 0; k < P->ngroups; k++) gdi_free(P->s[i].v[k]);
  }
}

/* the slots' buffers and arrays, each slot's column bases */
static gdStatus pool_alloc(pool* P, size_t nslot) {
  P->nslot = nslot;
  for (size_t i = 0; i < nslot; i++) {
    slot* S = &P->s[i];
    if (!(S->buf = gdi_malloc(P->bufcap + GDI_FCSV_SLACK))) return GD_ERR_NOMEM;
    gdiFcsvGroup g[GDI_FCSV_GROUPS];
    for (size_t k = 0; k < P->ngroups; k++) {
      if (!(S->v[k] = gdi_malloc(P->cap * P->groups[k].stride * sizeof(double)))) return GD_ERR_NOMEM;
      g[k] = (gdiFcsvGroup){P->groups[k].stride, S->v[k]};
    }
    P->nread = gdi_fcsv_bases(S->base, P->step, P->dst, P->off, g, P->ncols, &S->sink_val);
  }
  return GD_OK;
}

/* threads to read with: the online CPUs, at most MAX_THREADS (want > 0: that many) */
static size_t thread_count(int want) {
  long cpus = want > 0 ? want : sysconf(_SC_NPROCESSORS_ONLN);
  return cpus < 1 ? 1 : cpus > MAX_THREADS ? MAX_THREADS : (size_t)cpus;
}

/* the block size: about cap rows of the first block's length, at most 1/200 of the data (the
 * progress is reported block by block, every 1/200 of the file as gd_csv_read reports it) */
static size_t block_size(const gdiFastCsv* fc, size_t cap, long long data_bytes) {
  if (fc->block_bytes) return fc->block_bytes;
  double b = fmin(0.9 * fc->per_row * (double)cap, (double)data_bytes / 200.0);
  return b < 512.0 ? 512 : b > (double)GDI_FCSV_BLOCK ? GDI_FCSV_BLOCK : (size_t)b;
}

static gdStatus run(pool* P, size_t threads, gdiFcsvGroup* groups, gdiFcsvSink sink, void* sink_user, size_t* total,
                    gdProgressFn progress, void* progress_user) {
  pthread_t tid[MAX_THREADS];
  size_t started = 0;
  for (size_t i = 1; i < threads; i++)
    if (pthread_create(&tid[started], NULL, worker, P) == 0) started++;
  gdStatus st = GD_OK;
  double next_report = 0.0;
  while (st == GD_OK && P->next_use < P->nblocks) {
    slot* S = next_ready(P);
    st = hand_on(P, S, groups, sink, sink_user, total);
    P->fc->consumed = (double)(P->data0 + (long long)((S->b + 1) * P->bsize));
    release_slot(P, S);
    double f = P->fc->size > 0 ? P->fc->consumed / P->fc->size : 0.0;
    if (st == GD_OK && progress && f >= next_report && f < 1.0) {
      progress(progress_user, P->fc->progress_lo + (P->fc->progress_hi - P->fc->progress_lo) * f, "reading");
      next_report = f + 0.005;
    }
  }
  pthread_mutex_lock(&P->mu);
  P->quit = 1;
  pthread_cond_broadcast(&P->work);
  pthread_mutex_unlock(&P->mu);
  for (size_t i = 0; i < started; i++) pthread_join(tid[i], NULL);
  return st;
}

gdStatus gdi_fcsv_stream_blocks(gdiFastCsv* fc, const int* dst, const size_t* off, gdiFcsvGroup* groups,
                                size_t ngroups, size_t chunk_rows, gdiFcsvSink sink, void* sink_user, size_t* nrows,
                                gdProgressFn progress, void* progress_user, int* taken) {
  *taken = 0;
  struct stat sb;
  int fd = fileno(fc->f);
  if (fd < 0 || fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode) || fc->hdr->ncols > GDI_FCSV_BLOCKS_MAXCOLS ||
      ngroups > GDI_FCSV_GROUPS || chunk_rows == 0)
    return GD_OK;
  pool* P = gdi_calloc(1, sizeof *P);
  if (!P) return GD_ERR_NOMEM;
  *taken = 1;
  P->fc = fc, P->fd = fd, P->dst = dst, P->off = off, P->groups = groups, P->ngroups = ngroups;
  P->cap = chunk_rows, P->ncols = fc->hdr->ncols;
  P->data0 = fc->data_offset, P->size = (long long)sb.st_size;
  P->bsize = block_size(fc, chunk_rows, P->size - P->data0);
  P->bufcap = 1 + P->bsize + GDI_FCSV_BLOCK;
  P->nblocks = P->size > P->data0 ? (size_t)((P->size - P->data0 + (long long)P->bsize - 1) / (long long)P->bsize) : 0;
  size_t threads = thread_count(fc->threads), total = 0;
  gdStatus st = pool_alloc(P, threads > 1 ? NSLOT : 1);
  if (st == GD_OK && pthread_mutex_init(&P->mu, NULL) != 0) st = GD_ERR_NOMEM;
  else if (st == GD_OK) {
    pthread_cond_init(&P->work, NULL);
    pthread_cond_init(&P->ready, NULL);
    st = run(P, threads, groups, sink, sink_user, &total, progress, progress_user);
    pthread_cond_destroy(&P->work);
    pthread_cond_destroy(&P->ready);
    pthread_mutex_destroy(&P->mu);
  }
  *nrows = total;
  pool_free(P);
  gdi_free(P);
  return st;
}
