/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: units of table columns, from the column-name suffix
 * (knee_flexion_deg, hip_torque_Nm, time_s), and the factors between them.
 * SI inside: degrees and millimetres become SI in one place,
 * gd_table_convert() / gd_table_to_si() (table.h). src/io/unit.c. */
#ifndef GAITDYN_UNIT_H
#define GAITDYN_UNIT_H

#include <stddef.h>

#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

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

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_UNIT_H */
