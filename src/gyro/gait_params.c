/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: stride parameters of a gyroscope analysis by number, and their
 * per-side statistics (gyro layer). See include/gaitdyn/gyro/gait_params.h. */
#include <math.h>

#include "gaitdyn/gyro/gait_params.h"
#include "core/internal.h"

static const char* const param_name[GD_GAIT_NPARAM] = {
    "stride_time_s", "stance_s", "swing_s", "stance_pct", "swing_pct", "cadence_steps_min", "step_time_s",
    "double_support_s", "double_support_pct", "stride_length_m", "velocity_m_s"};

const char* gd_gait_param_name(int p) { return p >= 0 && p < GD_GAIT_NPARAM ? param_name[p] : NULL; }

double gd_gait_param_value(const gdGaitResult* r, const gdSpatial* sp, size_t j, int p) {
  const gdTemporal* t = &r->tp[j];
  switch (p) {
    case 0: return t->stride_time;
    case 1: return t->stance;
    case 2: return t->swing;
    case 3: return t->stance_pct;
    case 4: return t->swing_pct;
    case 5: return t->cadence;
    case 6: return t->step_time;
    case 7: return t->double_support;
    case 8: return t->double_support_pct;
    case 9: return sp ? sp[j].stride_length : NAN;
    case 10: return sp ? sp[j].velocity : NAN;
  }
  return NAN;
}

gdStatus gd_gait_param_stat(gdStat* out, const gdGaitResult* r, const gdSpatial* sp, int p, int side) {
  if (!out || !r || (r->nst && (!r->st || !r->tp)) || p < 0 || p >= GD_GAIT_NPARAM) return GD_ERR_ARG;
  double* v = gdi_malloc((r->nst + 1) * sizeof *v);
  if (!v) return GD_ERR_NOMEM;
  size_t m = 0;
  for (size_t j = 0; j < r->nst; j++)
    if (r->st[j].side == side && !(r->st[j].flags & (GD_STRIDE_TURN | GD_STRIDE_TERMINAL)))
      v[m++] = gd_gait_param_value(r, sp, j, p);
  *out = gd_temporal_stat(v, m, sizeof *v);
  gdi_free(v);
  return GD_OK;
}
