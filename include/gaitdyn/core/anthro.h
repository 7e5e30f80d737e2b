/* SPDX-License-Identifier: MIT */
/* gaitdyn: segment inertial parameters from body mass and height.
 *
 * Two tables (docs/methods.md §4):
 *   - Winter (2009), Biomechanics and Motor Control of Human Movement, 4th ed.,
 *     Table 4.1 (mass fraction, com fraction from proximal, radius of gyration
 *     about the com, all as fractions of the segment length) with segment
 *     lengths from Winter Fig. 4.1 (thigh 0.245 H, leg 0.246 H, foot 0.152 H,
 *     ankle height 0.039 H). The same for both sexes.
 *   - de Leva (1996), J Biomech 29(9):1223-1230, Table 4 (adjusted
 *     Zatsiorsky-Seluyanov), per sex; lengths scaled by H / reference height
 *     (male 1.741 m, female 1.735 m). Radius of gyration for sagittal
 *     (flexion/extension, medio-lateral axis) rotation: the "transverse"
 *     column (thigh 0.329 M / 0.364 F, shank 0.249 / 0.267, foot 0.245 /
 *     0.279), which is the medio-lateral axis (Gurchiek 2018; docs/methods.md §4.2).
 *
 * The model's shank carries the foot rigidly (as in the paper):
 *   - Winter: the "foot + leg" row (mass 0.061, com 0.606, ρ 0.416 of the
 *     leg length knee → ankle);
 *   - de Leva: shank and foot lumped with the parallel-axis theorem, the foot
 *     centre of mass placed on the shank axis one ankle height (0.039 H,
 *     Winter) below the ankle. Winter's own foot + leg row implies the foot
 *     com 0.161 leg lengths = 0.0395 H below the ankle, so both tables place
 *     the foot alike.
 * Core layer: libm only, no heap. */
#ifndef GAITDYN_ANTHRO_H
#define GAITDYN_ANTHRO_H

#include "gaitdyn/core/model.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum gdAnthroTable {
  GD_ANTHRO_WINTER2009 = 0, /* Winter 2009, Table 4.1 */
  GD_ANTHRO_DELEVA1996,     /* de Leva 1996, Table 4 */
  GD_NANTHROTABLE
} gdAnthroTable;

typedef enum gdSex { GD_SEX_MALE = 0, GD_SEX_FEMALE } gdSex;

/* Segments of the tables. */
typedef enum gdAnthroSegment {
  GD_SEG_THIGH = 0,  /* hip joint centre to knee joint centre */
  GD_SEG_SHANK,      /* knee to ankle, without the foot */
  GD_SEG_FOOT,       /* heel to toe (com and inertia about its own com) */
  GD_SEG_SHANK_FOOT, /* knee to ankle with the foot rigidly attached (the model's shank) */
  GD_NANTHROSEGMENT
} gdAnthroSegment;

/* Subject description. */
typedef struct gdAnthroInput {
  double body_mass;    /* kg, > 0 */
  double height;       /* m, > 0 */
  gdSex sex;           /* used by de Leva; Winter is sex-neutral */
  gdAnthroTable table; /* which table */
  double thigh_length; /* m, measured hip-knee length; 0 = from the table and height */
  double shank_length; /* m, measured knee-ankle length; 0 = from the table and height */
} gdAnthroInput;

/* Defaults: 75 kg, 1.75 m, male, Winter, lengths from the table (the CLI's
 * model when no model option is given). */
GD_API extern const gdAnthroInput gd_anthro_default_input;

/* One segment from a table: res gets mass (kg), length (m), com from the
 * proximal end (m) and inertia about the com (kg·m², sagittal axis). The
 * measured lengths of in (when > 0) replace the table lengths for the thigh
 * and the shank; the com and the radius of gyration scale with the length.
 * For GD_SEG_FOOT, length is the foot length and com is from the heel.
 * Returns GD_ERR_ARG (NULL, bad enum) or GD_ERR_MODEL (non-positive or
 * non-finite mass/height/length) with the field named in err (nullable). */
GD_API gdStatus gd_anthro_segment(gdSegment* res, const gdAnthroInput* in, gdAnthroSegment seg,
                                  char* err, size_t err_sz);

/* Fill m with thigh and shank-with-foot from in (gd_model_init first, then
 * gd_model_finalize): name "<table> <mass> kg <height> m <sex>", source
 * "winter2009" or "deleva1996" (with "+measured" when a length was given). */
GD_API gdStatus gd_anthro_model(gdModel* m, const gdAnthroInput* in, char* err, size_t err_sz);

/* Static names: "winter2009" / "deleva1996" ("?" for a bad value). */
GD_API const char* gd_anthro_table_name(gdAnthroTable t);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_ANTHRO_H */
