/* SPDX-License-Identifier: MIT */
/* gaitdyn: initialisation of the per-run data of the leg (include/gaitdyn/core/dynamics.h). */
#include <string.h>

#include "gaitdyn/core/dynamics.h"
#include "internal.h"

/* reset the data to a hanging, resting leg with the valve fully open */
void gd_data_init(gdData* d) {
  memset(d, 0, sizeof *d);
  d->valve = 1.0;
  gdi_warnings_clear(d->warning);
}
