/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: ground reaction forces of both feet from the force platforms of
 * an open C3D file (c3d.h), as the whole-cycle kinetics takes them (grf.h).
 *
 * For each plate (FORCE_PLATFORM types 1-4, read by gd_c3d_read_plate:
 * force and moment in the lab frame, SI):
 *   1. zeroing: the plate's unloaded period is found (a stretch of at least
 *      zero_window_s where the vertical force is flat, at the lowest such
 *      level, and no foot marker is over the plate); the mean force and
 *      moment there are subtracted (channel offsets: every map from channels
 *      to the wrench is linear for types 2-4; type 1 gives its centre of
 *      pressure itself, only its force and free moment are zeroed). A plate
 *      without such a period is used as recorded and its record says so.
 *   2. the centre of pressure on the plate surface and the free moment
 *      (about the plate normal through the COP) from the zeroed wrench;
 *   3. contacts: runs where the vertical force exceeds threshold_N (gaps
 *      under 20 ms closed);
 *   4. the foot of each contact: for each side the median horizontal
 *      distance from the COP to the foot (the heel-toe segment of the side's
 *      heel and toe markers, else its heel, toe or ankle marker) over the
 *      contact; the nearer side, if it is within 0.15 m. The contact is
 *      rejected (used for neither foot) when the other foot also stands on
 *      the plate during it (a heel or toe marker inside the plate outline,
 *      within 0.1 m of the surface and moving slower than 0.5 m/s for at
 *      least 40 ms) or the COP is nearer the other foot for a quarter of the
 *      contact, when the foot is partly off the plate, when no foot is near
 *      the COP, or when the markers of either foot are missing.
 * Each foot's gdGrf is the sum of its clean contacts on all plates: forces
 * added, moments added about a common point and reduced to the centre of
 * pressure on the ground plane plus a moment about the vertical (so the
 * combined wrench has the moment of the plates' wrenches about every
 * point). Elsewhere force 0, COP NaN, free moment 0.
 *
 * Lab frame of the file, metres (point units converted), newtons, N·m;
 * samples at the analog rate from the time of analog sample 0
 * (gdC3dInfo.start_time, the convention of docs/c3d.md). The up axis is the
 * lab axis closest to the plates' upward normal (c3d.org: the plate z axis,
 * corner 1 - corner 2 cross corner 1 - corner 4, points down). */
#ifndef GAITDYN_C3D_GRF_H
#define GAITDYN_C3D_GRF_H

#include <stddef.h>

#include "gaitdyn/core/types.h"
#include "gaitdyn/io/c3d.h"
#include "gaitdyn/io/grf.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct gdC3dGrfOptions {
  double threshold_N;   /* contact where the vertical force exceeds this, N (> 0; default 20) */
  double zero_window_s; /* shortest unloaded period used for zeroing, s (default 0.1) */
  int zero;             /* 1 (default): zero each plate from its unloaded period; 0: as recorded */
} gdC3dGrfOptions;

/* {20 N, 0.1 s, 1} */
GD_API extern const gdC3dGrfOptions gd_c3d_grf_default_options;

/* why a contact is not used */
typedef enum gdC3dContactStatus {
  GD_CONTACT_CLEAN = 0,     /* one foot on the plate: used */
  GD_CONTACT_BOTH_FEET,     /* the other foot stood on the plate too */
  GD_CONTACT_NO_FOOT,       /* no foot near the centre of pressure */
  GD_CONTACT_NO_MARKERS,    /* a foot's heel/toe/ankle markers are missing */
  GD_CONTACT_SHORT,         /* shorter than 50 ms (a knock, not a step) */
  GD_CONTACT_OFF_PLATE      /* the foot is partly off the plates (a heel or toe marker more than
                               0.05 m outside every plate's outline, median over the contact), or
                               the peak is under half the body weight (without a mass: a third
                               of the file's largest contact peak) */
} gdC3dContactStatus;

/* one contact: a run of one plate's vertical force above the threshold */
typedef struct gdC3dContact {
  int plate;                 /* 0-based plate */
  int side;                  /* foot: 0 right, 1 left, -1 none (status != CLEAN may still name one) */
  long first, end;           /* analog samples [first, end) */
  double t_start, t_end;     /* s, trial clock (time of sample first, of sample end - 1) */
  double peak_N;             /* largest vertical force */
  double dist_m[2];          /* median horizontal COP-to-foot distance, right and left (NaN: no markers) */
  gdC3dContactStatus status; /* GD_CONTACT_CLEAN when used */
  char reason[192];          /* "" when clean, else why not, in words */
} gdC3dContact;

/* what was done to one plate */
typedef struct gdC3dPlateGrf {
  int zeroed;            /* 1: offsets subtracted */
  double t_start, t_end; /* s, first and last sample of the unloaded period used (NaN: none) */
  double zero_s;         /* s, total length of the samples averaged */
  double force_N[3];     /* offset subtracted, lab frame */
  double moment_Nm[3];   /* offset subtracted (about the plate surface centre) */
  int negated;           /* 1: the plate's vertical force pointed down when loaded, so its
                            wrench was negated (ground on foot is up) */
  char note[160];        /* "" or what the user should know ("no unloaded period: ...") */
} gdC3dPlateGrf;

typedef struct gdC3dGrf {
  gdGrf foot[2];            /* [0] right, [1] left; a foot without a clean contact has n samples
                               of force 0 (side still set) */
  int nplates;
  gdC3dPlateGrf* plate;     /* nplates */
  size_t ncontacts;
  gdC3dContact* contacts;   /* ncontacts, by plate then time */
  int up_axis;              /* lab vertical 0 x, 1 y, 2 z */
  double body_mass_kg;      /* from the file's metadata (gd_c3d_body_mass), NaN when absent */
} gdC3dGrf;

/* Ground reaction forces of both feet (opts NULL: defaults) into *out
 * (free with gd_c3d_grf_free). Errors: GD_ERR_NODATA (no force plate, or no
 * analog sample), GD_ERR_UNSUPPORTED (a plate of an unknown type),
 * GD_ERR_FORMAT (a plate whose channels are missing or out of range, whose
 * corners do not span a plane), GD_ERR_ARG (bad options), GD_ERR_NOMEM; the
 * message names the file and the plate. On error *out is left empty. */
GD_API gdStatus gd_c3d_grf(const gdC3d* c, const gdC3dGrfOptions* opts, gdC3dGrf* out, char* err,
                           size_t err_sz);

/* Free what gd_c3d_grf allocated and zero *g (NULL is a no-op). */
GD_API void gd_c3d_grf_free(gdC3dGrf* g);

/* Body mass in kg from the file's metadata: PROCESSING:Bodymass (Vicon
 * Nexus, pyCGM2), SUBJECT:WEIGHT or SUBJECTS:WEIGHT (kg); NaN when absent or
 * outside 1-500 kg. */
GD_API double gd_c3d_body_mass(const gdC3d* c);

/* "clean", "both feet", "no foot", "no markers", "short", "off plate" */
GD_API const char* gd_c3d_contact_status_str(gdC3dContactStatus s);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_C3D_GRF_H */
