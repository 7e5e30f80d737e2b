/* SPDX-License-Identifier: MIT */
/* gaitdyn: named model presets: the paper's constants and Winter's
 * anthropometry for a default subject (core layer: libm only, no heap). */
#ifndef GAITDYN_PRESET_H
#define GAITDYN_PRESET_H

#include "gaitdyn/core/model.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Fill m (gd_model_init + values + gd_model_finalize) from a named preset:
 *   "paper": the eq. 3.6 constants of the paper (docs/paper-errata.md §7):
 *     m2 a2² = 0.0804 kg·m², m2 l1 a2 = 0.2553 kg·m², I2 = 0.032 kg·m²,
 *     m2 g a2 = 4.57168 N·m with g = 9.81 m/s², solved exactly for
 *     m2 = 2.70118 kg, a2 = 0.172524 m, l1 = 0.547828 m (the rounded
 *     2.701 / 0.1725 / 0.5478 miss m2 g a2 by 2e-4 relative). The paper gives
 *     no thigh mass, com, inertia or shank length; these come from Winter
 *     (2009) Table 4.1 for the body those numbers imply: body mass
 *     M = m2 / 0.061 (Winter's foot + leg fraction) = 44.28 kg, thigh mass
 *     0.100 M = 4.428 kg, thigh com 0.433 l1 = 0.2372 m, thigh inertia
 *     m1 (0.323 l1)² = 0.1386 kg·m², and shank length l1 · 0.246/0.245
 *     (Winter's leg/thigh length ratio) = 0.5501 m. Source "paper".
 *   "winter75": Winter (2009) for 75 kg, 1.75 m (the CLI default), see
 *     gd_anthro_model().
 * Unknown names give GD_ERR_ARG with the list of names in err. */
GD_API gdStatus gd_model_preset(gdModel* m, const char* name, char* err, size_t err_sz);

/* Names of the presets, NULL-terminated (for help texts). */
GD_API const char* const* gd_model_preset_names(void);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_PRESET_H */
