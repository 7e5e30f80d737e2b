/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: ground reaction force series (grf.h). */
#include <string.h>

#include "gaitdyn/io/grf.h"
#include "core/internal.h"

void gd_grf_free(gdGrf* g) {
  if (!g) return;
  gdi_free(g->force);
  gdi_free(g->cop);
  gdi_free(g->free_moment);
  memset(g, 0, sizeof *g);
  g->side = -1;
}
