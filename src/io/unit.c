/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn io: units recognised from column-name suffixes, and the one place
 * where non-SI units (degrees, millimetres, g, ...) get their SI factors. */
#include <string.h>

#include "io_internal.h"


/* one unit: canonical suffix, quantity (units of one quantity convert into
 * each other), factor to the SI unit of that quantity */
typedef struct unit_def {
  const char* suffix;
  int quantity;
  double to_si;
  gdUnit si;
} unit_def;

enum { Q_NONE, Q_TIME, Q_FREQ, Q_ANGLE, Q_ANGVEL, Q_ANGACC, Q_LEN, Q_VEL, Q_ACC, Q_MASS, Q_FORCE,
       Q_TORQUE, Q_POWER, Q_ENERGY, Q_FORCE_KG, Q_TORQUE_KG, Q_POWER_KG, Q_ENERGY_KG, Q_PCT, Q_DAMP };

static const unit_def units[GD_NUNIT] = {
  [GD_UNIT_NONE] = {"", Q_NONE, 1.0, GD_UNIT_NONE},
  [GD_UNIT_S] = {"s", Q_TIME, 1.0, GD_UNIT_S},
  [GD_UNIT_MS] = {"ms", Q_TIME, 1e-3, GD_UNIT_S},
  [GD_UNIT_HZ] = {"Hz", Q_FREQ, 1.0, GD_UNIT_HZ},
  [GD_UNIT_RAD] = {"rad", Q_ANGLE, 1.0, GD_UNIT_RAD},
  [GD_UNIT_DEG] = {"deg", Q_ANGLE, GD_PI / 180.0, GD_UNIT_RAD},
  [GD_UNIT_RAD_S] = {"rad_s", Q_ANGVEL, 1.0, GD_UNIT_RAD_S},
  [GD_UNIT_DPS] = {"dps", Q_ANGVEL, GD_PI / 180.0, GD_UNIT_RAD_S},
  [GD_UNIT_RAD_S2] = {"rad_s2", Q_ANGACC, 1.0, GD_UNIT_RAD_S2},
  [GD_UNIT_DEG_S2] = {"deg_s2", Q_ANGACC, GD_PI / 180.0, GD_UNIT_RAD_S2},
  [GD_UNIT_M] = {"m", Q_LEN, 1.0, GD_UNIT_M},
  [GD_UNIT_MM] = {"mm", Q_LEN, 1e-3, GD_UNIT_M},
  [GD_UNIT_CM] = {"cm", Q_LEN, 1e-2, GD_UNIT_M},
  [GD_UNIT_M_S] = {"m_s", Q_VEL, 1.0, GD_UNIT_M_S},
  [GD_UNIT_M_S2] = {"m_s2", Q_ACC, 1.0, GD_UNIT_M_S2},
  [GD_UNIT_G] = {"g", Q_ACC, 9.80665, GD_UNIT_M_S2},
  [GD_UNIT_KG] = {"kg", Q_MASS, 1.0, GD_UNIT_KG},
  [GD_UNIT_N] = {"N", Q_FORCE, 1.0, GD_UNIT_N},
  [GD_UNIT_NM] = {"Nm", Q_TORQUE, 1.0, GD_UNIT_NM},
  [GD_UNIT_W] = {"W", Q_POWER, 1.0, GD_UNIT_W},
  [GD_UNIT_J] = {"J", Q_ENERGY, 1.0, GD_UNIT_J},
  [GD_UNIT_N_KG] = {"N_per_kg", Q_FORCE_KG, 1.0, GD_UNIT_N_KG},
  [GD_UNIT_NM_KG] = {"Nm_per_kg", Q_TORQUE_KG, 1.0, GD_UNIT_NM_KG},
  [GD_UNIT_W_KG] = {"W_per_kg", Q_POWER_KG, 1.0, GD_UNIT_W_KG},
  [GD_UNIT_J_KG] = {"J_per_kg", Q_ENERGY_KG, 1.0, GD_UNIT_J_KG},
  [GD_UNIT_PCT] = {"pct", Q_PCT, 1.0, GD_UNIT_PCT},
  [GD_UNIT_NS_M] = {"Ns_m", Q_DAMP, 1.0, GD_UNIT_NS_M},
};

/* accepted spellings besides the canonical suffixes */
static const struct { const char* suffix; gdUnit unit; } aliases[] = {
  {"deg_s", GD_UNIT_DPS},  {"N_kg", GD_UNIT_N_KG}, {"Nm_kg", GD_UNIT_NM_KG},
  {"W_kg", GD_UNIT_W_KG},  {"J_kg", GD_UNIT_J_KG},
};

/* does name end in "_" + suffix (with something before the underscore)? */
static int has_suffix(const char* name, size_t n, const char* suffix) {
  size_t k = strlen(suffix);
  if (k == 0 || n < k + 2) return 0;
  return name[n - k - 1] == '_' && memcmp(name + n - k, suffix, k) == 0;
}

gdUnit gd_unit_from_name(const char* name, size_t* stem_len) {
  size_t n = name ? strlen(name) : 0;
  gdUnit best = GD_UNIT_NONE;
  size_t best_k = 0;
  /* longest matching suffix wins: "_rad_s" before "_s", "_Nm_per_kg" before "_kg" */
  for (int u = 1; u < GD_NUNIT; u++) {
    size_t k = strlen(units[u].suffix);
    if (k > best_k && has_suffix(name, n, units[u].suffix)) {
      best = (gdUnit)u;
      best_k = k;
    }
  }
  for (size_t i = 0; i < sizeof aliases / sizeof aliases[0]; i++) {
    size_t k = strlen(aliases[i].suffix);
    if (k > best_k && has_suffix(name, n, aliases[i].suffix)) {
      best = aliases[i].unit;
      best_k = k;
    }
  }
  if (stem_len) *stem_len = best == GD_UNIT_NONE ? n : n - best_k - 1;
  return best;
}

const char* gd_unit_suffix(gdUnit u) {
  if ((int)u < 0 || u >= GD_NUNIT) return "";
  return units[u].suffix;
}

gdUnit gd_unit_si(gdUnit u) {
  if ((int)u < 0 || u >= GD_NUNIT) return GD_UNIT_NONE;
  return units[u].si;
}

gdStatus gd_unit_factor(gdUnit from, gdUnit to, double* factor) {
  if ((int)from < 0 || from >= GD_NUNIT || (int)to < 0 || to >= GD_NUNIT || !factor) return GD_ERR_ARG;
  if (from == to) {
    *factor = 1.0;
    return GD_OK;
  }
  if (units[from].quantity != units[to].quantity || units[from].quantity == Q_NONE) return GD_ERR_UNITS;
  *factor = units[from].to_si / units[to].to_si;
  return GD_OK;
}
