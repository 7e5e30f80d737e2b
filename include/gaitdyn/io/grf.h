/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: ground reaction forces of one foot, as the whole-cycle kinetics
 * (three-segment Newton-Euler, kinetics.h) takes them from any source: C3D
 * force platforms, OpenSim *_grf.mot + ExternalLoads, the GaitAnalysisToolKit
 * FP columns, a CSV.
 *
 * Frame: the lab frame of the recording (metres, newtons), axes as the
 * markers of the same trial (so the kinetics projects both onto the same
 * sagittal plane). force is the force of the ground ON the foot; cop the
 * centre of pressure on the ground (NaN where the foot is unloaded);
 * free_moment the moment about the vertical axis through the COP (N·m).
 * Samples are uniform at rate_hz from t0 (the force clock: C3D analog rate,
 * .mot time column); unloaded samples carry force 0 (not NaN). */
#ifndef GAITDYN_GRF_H
#define GAITDYN_GRF_H

#include <stddef.h>

#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct gdGrf {
  size_t n;            /* samples */
  double rate_hz;      /* Hz */
  double t0;           /* s, time of sample 0 on the trial's clock */
  double* force;       /* n x 3, N, lab frame, ground on foot */
  double* cop;         /* n x 3, m, lab frame; NaN where unloaded */
  double* free_moment; /* n, N·m about the vertical through the COP; nullable */
  int side;            /* foot: 0 right, 1 left, -1 not assigned */
  int up_axis;         /* lab vertical of the recording: 0 x, 1 y, 2 z */
  char source[64];     /* where it came from: "FP2", "plate 1", "calcn_r (ExternalLoads)" */
} gdGrf;

/* Free a gdGrf's arrays (not the struct) and zero it; NULL is a no-op. */
GD_API void gd_grf_free(gdGrf* g);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_GRF_H */
