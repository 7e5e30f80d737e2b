/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the block reading of the gyroscope CSV reader
 * (src/gyro/gait_csv_blocks.c) against its one-thread sequential reading of
 * the same file, differentially. The first byte picks the block size (1 to
 * 64 bytes, or automatic), the threads (1 to 4) and the rows per chunk (1 to
 * 8, or 4096); the second the columns passed over. Both readings must take
 * or refuse the file alike and, when they take it, give the same rows and
 * every value bit for bit, handed on in the file's order and never more rows
 * a chunk than asked. */
#include "core/internal.h"
#include "fuzz_gyro_common.h"
#include "gyro/gait_csv_fast.h"

#define MAXC 16

typedef struct got {
  const gdiFcsvGroup* g;
  double* v;
  size_t n, cap, chunk;
} got;

static gdStatus collect(void* user, size_t m) {
  got* G = user;
  GD_FUZZ_REQUIRE(m > 0 && m <= G->chunk);
  size_t w = G->g->stride;
  if (G->n + m > G->cap) {
    G->cap = 2 * (G->n + m);
    G->v = realloc(G->v, G->cap * w * sizeof *G->v);
    GD_FUZZ_REQUIRE(G->v != NULL);
  }
  memcpy(G->v + G->n * w, G->g->v, m * w * sizeof *G->v);
  G->n += m;
  return GD_OK;
}

/* the layout: every column into one group, skip picks those passed over */
static size_t layout(const gdiFastCsv* fc, unsigned skip, int* dst, size_t* off) {
  size_t nc = fc->hdr->ncols;
  for (size_t j = 0; j < nc; j++) dst[j] = (skip >> (j % 8)) & 1 ? GDI_FCSV_SKIP : 0, off[j] = j;
  return nc;
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  static const size_t chunks[4] = {1, 3, 8, 4096};
  size_t bytes = data[0] & 0x40 ? 0 : (size_t)(data[0] & 0x3f) + 1, chunk = chunks[(data[0] >> 6) & 3];
  int threads = 1 + (data[1] >> 6);
  unsigned skip = data[1] & 0x3f;
  const char* path = gd_fuzz_put("blocks.csv", data + 2, size - 2);
  gdiFastCsv a, b;
  gdStatus sa = gdi_fcsv_open(&a, path, 1), sb = gdi_fcsv_open(&b, path, 1);
  GD_FUZZ_REQUIRE(sa == sb);
  if (sa != GD_OK || a.hdr->ncols > MAXC) {
    gdi_fcsv_close(&a), gdi_fcsv_close(&b);
    return 0;
  }
  int dst[MAXC];
  size_t off[MAXC], na = 0, nb = 0;
  size_t nc = layout(&a, skip, dst, off);
  gdiFcsvGroup ga = {nc, NULL}, gb = {nc, NULL};
  int nonfinite = 0;
  a.sequential = 1;
  sa = gdi_fcsv_read(&a, dst, off, &ga, 1, &na, &nonfinite, NULL, NULL);
  b.threads = threads, b.block_bytes = bytes;
  got G = {&gb, NULL, 0, 0, chunk};
  sb = gdi_fcsv_stream(&b, dst, off, &gb, 1, chunk, collect, &G, &nb, NULL, NULL);
  GD_FUZZ_REQUIRE((sa == GD_OK) == (sb == GD_OK));
  if (sa == GD_OK) {
    GD_FUZZ_REQUIRE(na == nb && G.n == na && b.nonfinite == nonfinite);
    for (size_t i = 0; i < na; i++) /* the columns read (the others are not written) */
      for (size_t j = 0; j < nc; j++)
        GD_FUZZ_REQUIRE(dst[j] == GDI_FCSV_SKIP || !memcmp(&ga.v[i * nc + j], &G.v[i * nc + j], sizeof *G.v));
  }
  gdi_free(ga.v);
  free(G.v);
  gdi_fcsv_close(&a), gdi_fcsv_close(&b);
  return 0;
}
