/* SPDX-License-Identifier: MIT */
/* gaitdyn: the two-link thigh/shank model with a hydraulic knee damper.
 *
 * Paper section II, Table 1, with the angle convention of docs/conventions.md:
 * hip at the origin, x forward, y up; θt thigh angle from the downward vertical,
 * positive forward; θs shank angle from the downward vertical, positive
 * backward; knee flexion θk = θt + θs.
 *
 * A gdModel is a plain struct (no heap) so it can live in static memory on a
 * microcontroller. Fill it (by hand, from a preset: preset.h, from
 * anthropometry: anthro.h, or from a JSON file: gaitdyn/io/model_json.h),
 * then call gd_model_finalize() once: it validates every value and computes
 * the derived constants. Afterwards treat it as immutable and pass it as
 * const gdModel*. */
#ifndef GAITDYN_MODEL_H
#define GAITDYN_MODEL_H

#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GD_NAME_MAX 64

/* One rigid segment in the sagittal plane. */
typedef struct gdSegment {
  double mass;    /* kg */
  double length;  /* m, proximal joint to distal joint (shank: knee to ankle) */
  double com;     /* m, centre of mass from the proximal joint, along the segment */
  double inertia; /* kg·m², about the centre of mass, sagittal (medio-lateral) axis */
} gdSegment;

/* Force law of the hydraulic knee damper. */
typedef enum gdDamperLaw {
  GD_DAMPER_NONE = 0, /* no damper: zero torque */
  GD_DAMPER_VISCOUS,  /* F = -c·ẋ / opening (linear piston damping) */
  GD_DAMPER_ORIFICE,  /* sharp-edged orifice: F = -sgn(ẋ) ρ Ap³ ẋ² / (2 Cd² Ao²) */
  GD_NDAMPERLAW
} gdDamperLaw;

/* Damper geometry and force law (paper Table 1: s, b; β and the law are
 * documented in docs/damper.md with their sources). The damper is pinned at
 * distance s from the knee axis on the thigh and b on the shank; the included
 * angle at the knee axis between the two pins is γ = β + θk. */
typedef struct gdDamper {
  gdDamperLaw law;
  double s;            /* m, knee axis to the thigh-side pin */
  double b;            /* m, knee axis to the shank-side pin */
  double beta;         /* rad, included angle γ at full extension (θk = 0) */
  double viscous;      /* N·s/m, piston damping at full valve opening (VISCOUS) */
  double piston_area;  /* m², effective piston area Ap (ORIFICE) */
  double orifice_area; /* m², orifice area Ao at full valve opening (ORIFICE) */
  double discharge;    /* -, orifice discharge coefficient Cd (ORIFICE) */
  double density;      /* kg/m³, fluid density ρ (ORIFICE) */
  double friction;     /* N, Coulomb seal friction (0 = off) */
  double min_opening;  /* -, smallest valve opening accepted, in (0, 1] */
} gdDamper;

/* The leg model. Fields above "derived" are inputs; gd_model_finalize()
 * validates them and fills the derived constants. */
typedef struct gdModel {
  char name[GD_NAME_MAX];   /* free text, e.g. "paper" or a subject id */
  char source[GD_NAME_MAX]; /* parameter origin: "paper", "winter2009", "deleva1996", "json", "prosthesis", ... */
  double gravity;           /* m/s², magnitude, acts along -y */
  gdSegment thigh;          /* hip to knee */
  gdSegment shank;          /* knee to ankle, foot rigidly attached (its mass, com, inertia included) */
  gdDamper damper;          /* passive knee damper (law NONE for a biological knee) */
  double knee_min;          /* rad, lower end of the valid knee flexion range (e.g. -0.1) */
  double knee_max;          /* rad, upper end of the valid knee flexion range (e.g. 2.4) */

  /* derived by gd_model_finalize(); read-only */
  double d11; /* kg·m², m1 a1² + I1 + m2 l1² */
  double d22; /* kg·m², m2 a2² + I2 */
  double h;   /* kg·m², m2 l1 a2 (thigh-shank coupling) */
  double g1;  /* N·m, (m1 a1 + m2 l1) g */
  double g2;  /* N·m, m2 a2 g */
} gdModel;

/* Default knee range of gd_model_init(), rad: -10° (hyperextension) to 140°. */
#define GD_MODEL_KNEE_MIN_DEFAULT (-0.17453292519943295)
#define GD_MODEL_KNEE_MAX_DEFAULT (2.4434609527920612)
/* Standard gravity, m/s² (the paper's value). */
#define GD_MODEL_GRAVITY_DEFAULT 9.81

/* A prosthetic shank replacing the biological shank + foot: the pylon (with
 * the part of the knee unit below the knee axis, the adapter and the
 * socket-side parts that move with the shank) and a prosthetic foot rigidly
 * attached below the ankle. The foot's centre of mass is placed on the shank
 * axis, foot_com_below_ankle below the ankle (distal +); gd_model_prosthesis()
 * lumps the two with the parallel-axis theorem. */
typedef struct gdProsthesis {
  gdSegment shank;             /* pylon: mass kg, length m (knee axis to ankle), com m from knee, inertia kg·m² about its com */
  double foot_mass;            /* kg, 0 = no separate foot (already in shank) */
  double foot_com_below_ankle; /* m, along the shank axis, from the ankle, distal + (>= 0) */
  double foot_inertia;         /* kg·m², foot about its own com, sagittal axis (>= 0) */
} gdProsthesis;

/* Set m to an empty model with defaults: name "", source "manual", gravity
 * GD_MODEL_GRAVITY_DEFAULT, knee range GD_MODEL_KNEE_{MIN,MAX}_DEFAULT, no
 * damper (law GD_DAMPER_NONE, min_opening 0.05), all segment values 0 (so that
 * gd_model_finalize() fails until they are filled). m must not be NULL. */
GD_API void gd_model_init(gdModel* m);

/* Validate every input field of m and fill the derived constants d11, d22, h,
 * g1, g2 (docs/conventions.md §3: D = [d11, -h cos θk; -h cos θk, d22],
 * C θ̇ = h sin θk [θ̇s², θ̇t²], G = [g1 sin θt, g2 sin θs]). Rejects, with a
 * message naming the field in err (nullable): NaN/Inf anywhere; mass, length
 * or inertia <= 0; com outside [0, length]; gravity <= 0; knee_min >=
 * knee_max or outside [-π, π]; with a damper law set: s, b <= 0, β outside
 * (0, π], β + knee_min <= 0 or β + knee_max >= 2π (damper length would
 * vanish), the law's own constants <= 0 (viscous; piston/orifice area,
 * discharge coefficient in (0, 1], density), friction < 0, min_opening
 * outside (0, 1]; derived constants that overflow (e.g. a mass of 1e308 kg).
 * Returns GD_OK or GD_ERR_MODEL (GD_ERR_ARG for m NULL).
 * With all values valid, D is positive definite at every angle (its
 * determinant is >= m1 a1² + I1 times I2 plus positive terms). libm only, no
 * heap. Call it again after any change. */
GD_API gdStatus gd_model_finalize(gdModel* m, char* err, size_t err_sz);

/* Lump a point-mass-plus-inertia body b (mass mb kg at distance pos_b m from
 * the proximal joint along the segment axis, inertia ib kg·m² about its own
 * centre of mass) into segment a by the parallel-axis theorem:
 * m = ma + mb, com = (ma ca + mb pos_b)/m,
 * I = Ia + ma (ca − com)² + ib + mb (pos_b − com)². The length of a is kept.
 * res may equal a. mb = 0 copies a. Returns GD_ERR_ARG for negative or
 * non-finite values or m <= 0. */
GD_API gdStatus gd_model_lump(gdSegment* res, const gdSegment* a, double mb, double pos_b,
                              double ib);

/* Replace the shank of m (whatever its origin) with a prosthesis (pylon +
 * foot lumped by gd_model_lump() with the foot at length + foot_com_below_ankle)
 * and finalize m. The thigh, gravity, damper and knee range are kept; source
 * becomes "<previous source>+prosthesis" (e.g. "winter2009+prosthesis"). Errors name the prosthesis field ("prosthesis.foot_mass: ..."). */
GD_API gdStatus gd_model_prosthesis(gdModel* m, const gdProsthesis* p, char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_MODEL_H */
