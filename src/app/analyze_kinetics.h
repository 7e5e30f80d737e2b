/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the main job's whole-cycle kinetics (app layer, private).
 *
 * When an input carries ground reaction forces (C3D force platforms, the
 * GaitAnalysisToolKit FP columns of a marker table, or a --grf file beside a
 * marker file), analyze runs the three-segment inverse dynamics
 * (trial/kinetics.h) per leg, takes stance and swing from the forces, and
 * keeps the strides whose whole stance was measured by a plate under that
 * foot alone ("clean"). Moments and powers over the gait cycle are averaged
 * over the clean strides only; the others are listed with the reason. */
#ifndef GAITDYN_ANALYZE_KINETICS_H
#define GAITDYN_ANALYZE_KINETICS_H

#include <stddef.h>

#include "gaitdyn/io/c3d_grf.h"
#include "gaitdyn/io/grf.h"
#include "gaitdyn/io/io.h"
#include "gaitdyn/trial/kinetics.h"

#define GDI_NCYCLE 101

/* cycle quantities of the whole-cycle kinetics (names in analyze_kinetics.c) */
enum {
  KQ_ANKLE_ANGLE, KQ_HIP_MOMENT, KQ_KNEE_MOMENT, KQ_ANKLE_MOMENT, KQ_HIP_POWER, KQ_KNEE_POWER,
  KQ_ANKLE_POWER, GDI_NKQ
};
extern const char* const gdi_kq_stem[GDI_NKQ];
extern const char* const gdi_kq_unit[GDI_NKQ];

/* one stride HS -> next HS of a leg with forces */
typedef struct gdiKinStride {
  double hs, to, next_hs; /* s; to NaN when none was found */
  int clean;              /* 1: the whole stance on a plate, this foot alone, markers present */
  char why[256];          /* "" when clean, else the reason */
} gdiKinStride;

/* the forces of one input and the markers they go with */
typedef struct gdiKinInput {
  int have_grf;          /* 1 when some force of some foot was read */
  gdTable* markers;      /* marker table (NULL: no markers, so no three-segment kinetics) */
  gdGrf grf[2];          /* [0] right, [1] left (grf.h's order) */
  gdC3dGrf c3d;          /* C3D plates: zeroing and contacts (nplates 0 for other sources) */
  double file_mass_kg;   /* body mass stored in the file, NaN when none */
  char source[256];      /* where the forces came from, in words */
  char note[600];        /* why there are no kinetics although there are forces ("" otherwise) */
} gdiKinInput;

/* one leg's whole-cycle kinetics and strides */
typedef struct gdiKinLeg {
  int present;                 /* kinetics computed */
  gdKinetics k;
  double* hs;                  /* s, heel strikes used (force onsets where the foot was on a plate) */
  double* to;                  /* s, toe-offs used */
  size_t nhs, nto;
  gdiKinStride* stride;        /* nstride strides */
  size_t nstride, nclean;
  size_t run_first, run_count; /* the longest run of consecutive clean strides (run_count 0: none) */
  double mean[GDI_NKQ][GDI_NCYCLE], sd[GDI_NKQ][GDI_NCYCLE];
  char note[600];              /* why there are no kinetics for this leg ("" otherwise) */
} gdiKinLeg;

/* Read the forces of the input at path (format fmt) and, when grf_path is
 * not NULL, of that file, with the markers they go with. An input without
 * forces leaves in->have_grf 0 and is not an error. */
gdStatus gdi_kin_input_read(gdiKinInput* in, const char* path, gdFormat fmt, const char* grf_path,
                            char* err, size_t err_sz);
void gdi_kin_input_free(gdiKinInput* in);

/* Kinetics of one leg (side 0 left, 1 right: analyze's order) with body mass
 * mass_kg and the low-pass cut-off cutoff_hz for markers and forces alike,
 * and the strides from the forces merged with the events hs/to (given by the
 * file or detected). A leg whose markers are missing leaves L->present 0 and
 * returns GD_OK. */
gdStatus gdi_kin_leg(gdiKinLeg* L, const gdiKinInput* in, int side, double mass_kg, double cutoff_hz,
                     const double* hs, size_t nhs, const double* to, size_t nto, char* err,
                     size_t err_sz);
void gdi_kin_leg_free(gdiKinLeg* L);

/* Linear interpolation of the kinetics series x (on L->k.time) at t; NaN
 * outside. */
double gdi_kin_at(const gdiKinLeg* L, const double* x, double t);

#endif /* GAITDYN_ANALYZE_KINETICS_H */
