/* SPDX-License-Identifier: MIT */
/* gaitdyn: the named model presets ("paper", "winter75"). Apart from
 * model.c so that the model does not depend on the anthropometric tables
 * (anthro.c builds on model.c; a preset uses both). Core layer: libm only,
 * no heap, no I/O. */
#include <stdio.h>
#include <string.h>

#include "gaitdyn/core/anthro.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/preset.h"
#include "internal.h"

static const char* const preset_names[] = {"paper", "winter75", NULL};

const char* const* gd_model_preset_names(void) { return preset_names; }

/* the eq. 3.6 constants solved exactly for m2, a2, l1; the thigh and the
   shank length from Winter (2009) Table 4.1 for the body they imply */
static gdStatus preset_paper(gdModel* m, char* err, size_t err_sz) {
  const double g = 9.81;
  const double m2a2sq = 0.0804, m2l1a2 = 0.2553, i2 = 0.032, m2ga2 = 4.57168;
  const double m2a2 = m2ga2 / g;
  const double a2 = m2a2sq / m2a2, m2 = m2a2 / a2, l1 = m2l1a2 / m2a2;
  const double body = m2 / 0.061; /* Winter foot + leg mass fraction */
  gd_model_init(m);
  snprintf(m->name, sizeof m->name, "paper eq. 3.6 (thigh: Winter 2009)");
  snprintf(m->source, sizeof m->source, "paper");
  m->gravity = g;
  m->shank.mass = m2;
  m->shank.com = a2;
  m->shank.inertia = i2;
  m->shank.length = l1 * 0.246 / 0.245;
  m->thigh.length = l1;
  m->thigh.mass = 0.100 * body;
  m->thigh.com = 0.433 * l1;
  m->thigh.inertia = m->thigh.mass * (0.323 * l1) * (0.323 * l1);
  return gd_model_finalize(m, err, err_sz);
}

gdStatus gd_model_preset(gdModel* m, const char* name, char* err, size_t err_sz) {
  GD_RETURN_IF(!m || !name, GD_ERR_ARG, err, err_sz, "preset: NULL argument");
  if (!strcmp(name, "paper")) return preset_paper(m, err, err_sz);
  if (!strcmp(name, "winter75")) {
    gdStatus s = gd_anthro_model(m, &gd_anthro_default_input, err, err_sz);
    if (s == GD_OK) snprintf(m->name, sizeof m->name, "winter75: Winter 2009, 75 kg, 1.75 m");
    return s;
  }
  return gdi_errf(err, err_sz, GD_ERR_ARG, "preset '%s': unknown (known: paper, winter75)", name);
}
