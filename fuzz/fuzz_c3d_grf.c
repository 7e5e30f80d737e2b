/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: force-plate parsing of a C3D file through gd_c3d_grf
 * (FORCE_PLATFORM TYPE/CHANNEL/CORNERS/ORIGIN/CAL_MATRIX, analog scaling,
 * zeroing, contacts, foot assignment, several plates per foot).
 *
 * Properties: a refused file leaves a message and nothing allocated; an
 * accepted one gives both feet n = frames x analog samples per frame at the
 * analog rate from the file's start time, finite forces, a COP that is
 * finite exactly where the foot carries a force and NaN elsewhere, free
 * moments finite and 0 where unloaded; every contact on a plate of the file,
 * inside the record, its foot -1..1, a clean contact's foot loaded over it;
 * the same result a second time (no hidden state), and without zeroing. */
#include <string.h>

#include "fuzz_common.h"
#include "gaitdyn/io/c3d_grf.h"

static void check(const gdC3d* c, const gdC3dGrf* g) {
  const gdC3dInfo* in = gd_c3d_info(c);
  size_t ns = (size_t)in->frame_count * (size_t)in->analog_per_frame;
  GD_FUZZ_REQUIRE(g->nplates == in->force_plate_count && g->plate != NULL);
  GD_FUZZ_REQUIRE(g->up_axis >= 0 && g->up_axis <= 2);
  for (int s = 0; s < 2; s++) {
    const gdGrf* f = &g->foot[s];
    GD_FUZZ_REQUIRE(f->n == ns && f->side == s && f->up_axis == g->up_axis);
    GD_FUZZ_REQUIRE(f->rate_hz == in->analog_rate && f->t0 == in->start_time);
    GD_FUZZ_REQUIRE(memchr(f->source, 0, sizeof f->source) != NULL);
    for (size_t k = 0; k < ns; k++) {
      const double* F = f->force + 3 * k;
      const double* P = f->cop + 3 * k;
      GD_FUZZ_REQUIRE(isfinite(F[0]) && isfinite(F[1]) && isfinite(F[2]) && isfinite(f->free_moment[k]));
      int loaded = F[0] != 0 || F[1] != 0 || F[2] != 0;
      GD_FUZZ_REQUIRE(loaded ? isfinite(P[0]) && isfinite(P[1]) && isfinite(P[2])
                             : isnan(P[0]) && isnan(P[1]) && isnan(P[2]) && f->free_moment[k] == 0);
    }
  }
  for (size_t k = 0; k < g->ncontacts; k++) {
    const gdC3dContact* ct = &g->contacts[k];
    GD_FUZZ_REQUIRE(ct->plate >= 0 && ct->plate < g->nplates);
    GD_FUZZ_REQUIRE(ct->first >= 0 && ct->first < ct->end && (size_t)ct->end <= ns);
    GD_FUZZ_REQUIRE(ct->t_start <= ct->t_end && ct->peak_N > 0);
    GD_FUZZ_REQUIRE(ct->side >= -1 && ct->side <= 1);
    GD_FUZZ_REQUIRE(memchr(ct->reason, 0, sizeof ct->reason) != NULL);
    GD_FUZZ_REQUIRE(strcmp(gd_c3d_contact_status_str(ct->status), "?") != 0);
    GD_FUZZ_REQUIRE((ct->status == GD_CONTACT_CLEAN) == (ct->reason[0] == 0));
    if (ct->status == GD_CONTACT_CLEAN) GD_FUZZ_REQUIRE(ct->side >= 0);
  }
  for (int i = 0; i < g->nplates; i++) GD_FUZZ_REQUIRE(memchr(g->plate[i].note, 0, sizeof g->plate[i].note) != NULL);
}

static int same(const gdC3dGrf* a, const gdC3dGrf* b) {
  if (a->ncontacts != b->ncontacts) return 0;
  for (size_t k = 0; k < a->ncontacts; k++)
    if (a->contacts[k].status != b->contacts[k].status || a->contacts[k].side != b->contacts[k].side) return 0;
  for (int s = 0; s < 2; s++)
    for (size_t k = 0; k < 3 * a->foot[s].n; k++)
      if (!gd_fuzz_same(a->foot[s].force[k], b->foot[s].force[k]) || !gd_fuzz_same(a->foot[s].cop[k], b->foot[s].cop[k]))
        return 0;
  return 1;
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  gdC3d* c = NULL;
  char err[512] = "";
  if (gd_c3d_open_memory(&c, data, size, "fuzz.c3d", err, sizeof err) != GD_OK) return 0;
  const gdC3dInfo* in = gd_c3d_info(c);
  /* a memory budget: plates x samples */
  double work = (double)in->force_plate_count * (double)in->frame_count * (double)in->analog_per_frame;
  if (work > 4e6) {
    gd_c3d_close(c);
    return 0;
  }
  gdC3dGrf g, h;
  gdC3dGrfOptions o = gd_c3d_grf_default_options;
  for (int pass = 0; pass < 2; pass++) {
    o.zero = pass == 0;
    err[0] = 0;
    gdStatus s = gd_c3d_grf(c, &o, &g, err, sizeof err);
    if (s != GD_OK) {
      GD_FUZZ_REQUIRE(err[0] != '\0' && strstr(err, "fuzz.c3d") != NULL);
      GD_FUZZ_REQUIRE(g.foot[0].force == NULL && g.foot[1].force == NULL && g.contacts == NULL && g.plate == NULL);
      break;
    }
    check(c, &g);
    if (pass == 0) {
      GD_FUZZ_REQUIRE(gd_c3d_grf(c, &o, &h, err, sizeof err) == GD_OK);
      GD_FUZZ_REQUIRE(same(&g, &h));
      gd_c3d_grf_free(&h);
    }
    gd_c3d_grf_free(&g);
  }
  gd_c3d_close(c);
  return 0;
}
