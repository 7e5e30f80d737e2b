/* SPDX-License-Identifier: MIT */
/* gaitdyn: maximum voluntary joint torque (Anderson, Madigan & Nussbaum 2007).
 *
 * Anderson DE, Madigan ML, Nussbaum MA. Maximum voluntary joint torque as a
 * function of joint angle and angular velocity: model development and
 * application to the lower limb. J Biomech 40(14):3105-3113, 2007.
 * Table 3 means (36 rows: hip, knee, ankle x extension/flexion x sex x three
 * age groups), as transcribed in RBDL (addons/muscle/Millard2016TorqueMuscle.cc).
 *
 * The model, for one joint, one direction and one subject:
 *
 *   T_max(θ, ω) = T_active + T_passive
 *   T_active    = C1 · max(0, cos(C2 (θ − C3))) · f(ω) · m g h
 *   T_passive   = B1 e^(k1 θ) + B2 e^(k2 θ)                 (Anderson eq. 1, N·m)
 *   f(ω ≥ 0)    = [2C4C5 + ω(C5 − 3C4)] / [2C4C5 + ω(2C5 − 4C4)]   (concentric)
 *   f(ω < 0)    = [2C4C5 + |ω|(C5 − 3C4)] / [2C4C5 + |ω|(2C5 − 4C4)] · (1 − C6 ω)
 *                                                              (eccentric, mirrored)
 *
 * with g = 9.81 m/s² (the value used by the table's authors' transcription),
 * m body mass (kg), h body height (m). f(0) = 1, f(C4) = 0.75, f(C5) = 0.5,
 * f = 0 at ω_max = 2C4C5/(3C4 − C5) (when 3C4 > C5).
 *
 * ANDERSON'S CONVENTION (inferred from C3 with physiology; docs/methods.md §3.1,
 * docs/strength.md §1.1):
 *   θ   hip: flexion +;  knee: flexion +, 0 = full extension;  ankle:
 *       dorsiflexion +, 0 = foot perpendicular to the shank.
 *   ω   positive = concentric, i.e. the joint moves in the direction of the
 *       torque whose capacity is asked for.
 *   The "extension" direction of the ankle is plantarflexion, "flexion" is
 *   dorsiflexion.
 *
 * MAPPING TO GAITDYN'S CONVENTION (docs/conventions.md, docs/strength.md):
 *   θt thigh from the downward vertical, forward +; θs shank from the downward
 *   vertical, backward +; knee flexion θk = θt + θs.
 *   hip angle   = θt − pelvis_tilt, pelvis_tilt the rotation of the pelvis
 *                 about the medio-lateral axis in the sense of θt (OpenSim's
 *                 pelvis_tilt sign; 0 for the two-link model with a vertical
 *                 trunk, i.e. hip angle = θt) — docs/conventions.md §5,
 *                 gd_kinematics_to_joints();
 *   knee angle  = θk = θt + θs (same sense and zero as Anderson);
 *   ω (Anderson) = +θ̇_joint for the flexion direction, −θ̇_joint for the
 *                 extension direction (gd_mvt_omega()).
 *   gaitdyn joint torques (hip T1, knee τk) are flexion +; a positive torque
 *   asks for flexion capacity, a negative one for extension capacity.
 *
 * KNOWN ARTEFACTS OF THE PUBLISHED FORM and what is done here (docs/strength.md):
 *   - the cosine is negative beyond ±π/(2C2) of C3: clamped at zero
 *     (gdMvtSettings.clamp_cosine, default on);
 *   - concentric speeds at or beyond ω_max: the fraction would go negative
 *     (and, further out, through a pole): f is clamped at 0 there; T_active = 0;
 *   - ankle plantarflexion rows with 3C4 < C5 never reach f = 0 (f tends to
 *     (C5 − 3C4)/(2C5 − 4C4) > 0): reported as gd_mvt_omega_max() = INFINITY and
 *     the GD_MVT_FLAG_NO_OMEGA_MAX flag; the published curve is kept;
 *   - mirrored eccentric f falls below 1 at slow eccentric speeds (e.g. knee
 *     extension young male f(−1) ≈ 0.90) and back to 0 at |ω| = ω_max:
 *     kept by default (flag GD_MVT_FLAG_ECC_BELOW_ISO), or floored at 1 with
 *     GD_MVT_ECC_FLOOR;
 *   - the passive exponentials grow without bound outside the measured range
 *     of motion (e.g. hip at 170°: 10⁶ N·m): kept, flagged
 *     GD_MVT_FLAG_PASSIVE_LARGE when |passive| exceeds the peak isometric torque;
 *   - one MATLAB transcription keeps the signed ω in the eccentric fraction
 *     (pole at ω ≈ −6.5 rad/s for knee extension): available as
 *     GD_MVT_ECC_SIGNED for comparison only.
 *
 * Everything here is per-sample core code: libm only, no heap, no I/O. */
#ifndef GAITDYN_MVT_H
#define GAITDYN_MVT_H

#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* gravity used to scale the normalised torque C1 (m/s²) */
#define GD_MVT_GRAVITY 9.81

typedef enum gdMvtJoint { GD_MVT_HIP = 0, GD_MVT_KNEE, GD_MVT_ANKLE, GD_MVT_NJOINT } gdMvtJoint;

/* direction of the torque; for the ankle EXTENSION = plantarflexion and
 * FLEXION = dorsiflexion */
typedef enum gdMvtDirection { GD_MVT_EXTENSION = 0, GD_MVT_FLEXION, GD_MVT_NDIRECTION } gdMvtDirection;

typedef enum gdMvtSex { GD_MVT_MALE = 0, GD_MVT_FEMALE, GD_MVT_NSEX } gdMvtSex;

/* Anderson's age groups: 18-25 y, 55-65 y, over 65 y */
typedef enum gdMvtAgeGroup {
  GD_MVT_AGE_18_25 = 0,
  GD_MVT_AGE_55_65,
  GD_MVT_AGE_65_PLUS,
  GD_MVT_NAGE
} gdMvtAgeGroup;

/* One row of Anderson 2007 Table 3 (means). */
typedef struct gdMvtParams {
  double c1; /* -, peak isometric torque / (m g h) */
  double c2; /* 1/rad, width of the torque-angle cosine: π/(θmax − θmin) */
  double c3; /* rad, angle of peak isometric torque (Anderson's convention) */
  double c4; /* rad/s, speed where f = 0.75 */
  double c5; /* rad/s, speed where f = 0.5 */
  double c6; /* s/rad, eccentric rise */
  double b1; /* N·m, passive term 1 amplitude */
  double k1; /* 1/rad, passive term 1 rate */
  double b2; /* N·m, passive term 2 amplitude */
  double k2; /* 1/rad, passive term 2 rate */
} gdMvtParams;

/* The subject the table is scaled to. */
typedef struct gdMvtSubject {
  gdMvtSex sex;
  gdMvtAgeGroup age;
  double mass;   /* kg, body mass, > 0 */
  double height; /* m, body height, > 0 */
} gdMvtSubject;

/* Eccentric branch variants (docs/strength.md §1.2). */
typedef enum gdMvtEccentric {
  GD_MVT_ECC_MIRRORED = 0, /* default: |ω| in the fraction, times (1 − C6 ω) (RBDL, ProtoMotions) */
  GD_MVT_ECC_FLOOR,        /* mirrored, but never below isometric: max(f, 1) for ω < 0 */
  GD_MVT_ECC_SIGNED,       /* signed ω in the fraction (one MATLAB transcription; has a pole) */
  GD_MVT_NECC
} gdMvtEccentric;

/* Options of the evaluation. */
typedef struct gdMvtSettings {
  int clamp_cosine;         /* 1 = cos(C2(θ−C3)) clamped at 0 (default); 0 = published, may go negative */
  gdMvtEccentric eccentric; /* eccentric branch (default GD_MVT_ECC_MIRRORED) */
  int include_passive;      /* 1 = add B1 e^(k1θ) + B2 e^(k2θ) (default); 0 = active only */
} gdMvtSettings;

/* clamp_cosine 1, mirrored eccentric branch, passive included */
GD_API extern const gdMvtSettings gd_mvt_default_settings;

/* flags of a gdMvtResult (bit set) */
#define GD_MVT_FLAG_COS_CLAMPED   0x01 /* angle outside ±π/(2C2) of C3: cosine clamped at 0 */
#define GD_MVT_FLAG_BEYOND_OMEGA  0x02 /* |ω| ≥ ω_max: velocity factor clamped at 0 */
#define GD_MVT_FLAG_NO_OMEGA_MAX  0x04 /* row with 3C4 ≤ C5: f never reaches 0 (ankle plantarflexion) */
#define GD_MVT_FLAG_ECC_BELOW_ISO 0x08 /* eccentric and f < 1 (mirrored-branch dip) */
#define GD_MVT_FLAG_NEGATIVE      0x10 /* active + passive < 0: passive opposes more than active gives */
#define GD_MVT_FLAG_PASSIVE_LARGE 0x20 /* |passive| > peak isometric active torque: the exponentials are
                                          extrapolated far beyond the measured range of motion */

/* Result of one evaluation (all N·m unless noted). */
typedef struct gdMvtResult {
  double total;    /* N·m, T_active + T_passive (may be < 0, see GD_MVT_FLAG_NEGATIVE) */
  double active;   /* N·m, C1 m g h · cosine · f */
  double passive;  /* N·m, B1 e^(k1θ) + B2 e^(k2θ), + = helps this direction */
  double t0;       /* N·m, peak isometric torque C1 m g h */
  double f_angle;  /* -, cosine factor (after clamping) */
  double f_vel;    /* -, velocity factor f(ω) (after clamping) */
  unsigned flags;  /* GD_MVT_FLAG_* */
} gdMvtResult;

/* Table 3 row for (joint, direction, sex, age). NULL if any index is out of
 * range. The pointer refers to static storage. */
GD_API const gdMvtParams* gd_mvt_params(gdMvtJoint joint, gdMvtDirection dir, gdMvtSex sex,
                                        gdMvtAgeGroup age);

/* Velocity factor f(ω) of one row (Anderson's ω: + = concentric), with the
 * eccentric variant ecc; concentric values at or beyond ω_max are clamped at 0,
 * the result is never negative except for GD_MVT_ECC_SIGNED beyond its pole.
 * p must not be NULL. */
GD_API double gd_mvt_velocity_factor(const gdMvtParams* p, double omega, gdMvtEccentric ecc);

/* Concentric speed where f = 0: 2C4C5/(3C4 − C5) rad/s, or INFINITY when
 * 3C4 ≤ C5 (the curve never crosses zero). p must not be NULL. */
GD_API double gd_mvt_omega_max(const gdMvtParams* p);

/* Anderson's ω for a direction from the joint angular velocity in gaitdyn's
 * sense (flexion +, rad/s; for the ankle dorsiflexion +): +qd for FLEXION,
 * −qd for EXTENSION. */
GD_API double gd_mvt_omega(gdMvtDirection dir, double joint_velocity);

/* Anderson hip and knee angles (rad) from gaitdyn's segment angles:
 * hip = θt − pelvis_tilt, knee = θt + θs (gd_kinematics_to_joints). pelvis_tilt
 * (rad, OpenSim sign, same sense as θt) is 0 for the two-link model.
 * Either output may be NULL. */
GD_API void gd_mvt_angles_from_segments(double* hip, double* knee, double theta_t,
                                        double theta_s, double pelvis_tilt);

/* Maximum voluntary torque of a subject at joint angle theta (rad, Anderson's
 * convention) and Anderson angular velocity omega (rad/s, + = concentric),
 * in direction dir. settings NULL = gd_mvt_default_settings. The magnitude is
 * returned (≥ 0 unless GD_MVT_FLAG_NEGATIVE); it acts in direction dir.
 * Returns GD_ERR_ARG for NULL s/out, out-of-range enums or a mass/height that
 * is not positive and finite, GD_ERR_NONFINITE for a non-finite theta/omega.
 * No heap, no I/O. */
GD_API gdStatus gd_mvt_torque(const gdMvtSubject* s, gdMvtJoint joint, gdMvtDirection dir,
                              double theta, double omega, const gdMvtSettings* settings,
                              gdMvtResult* out);

/* Maximum torque a joint can produce in the direction of a demanded torque,
 * from gaitdyn-sense quantities: joint_torque (N·m, flexion +) selects the
 * direction (≥ 0: flexion, < 0: extension), theta the Anderson joint angle
 * (rad) and joint_velocity (rad/s, flexion +) gives ω = gd_mvt_omega(dir, qd).
 * *dir_out (nullable) receives the direction. Same errors as gd_mvt_torque. */
GD_API gdStatus gd_mvt_capacity(const gdMvtSubject* s, gdMvtJoint joint, double joint_torque,
                                double theta, double joint_velocity, const gdMvtSettings* settings,
                                gdMvtDirection* dir_out, gdMvtResult* out);

/* Static names, for messages and file headers: "hip"/"knee"/"ankle",
 * "extension"/"flexion", "m"/"f", "18-25"/"55-65"/"65+"; "?" when out of range. */
GD_API const char* gd_mvt_joint_str(gdMvtJoint j);
GD_API const char* gd_mvt_direction_str(gdMvtDirection d);
GD_API const char* gd_mvt_sex_str(gdMvtSex s);
GD_API const char* gd_mvt_age_str(gdMvtAgeGroup a);

/* Parse those names back (also "male"/"female", "ext"/"flex", ">65", "young",
 * "plantarflexion" = extension, "dorsiflexion" = flexion). GD_ERR_ARG when
 * the text is unknown or NULL; out must not be NULL. */
GD_API gdStatus gd_mvt_joint_parse(const char* text, gdMvtJoint* out);
GD_API gdStatus gd_mvt_direction_parse(const char* text, gdMvtDirection* out);
GD_API gdStatus gd_mvt_sex_parse(const char* text, gdMvtSex* out);
GD_API gdStatus gd_mvt_age_parse(const char* text, gdMvtAgeGroup* out);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_MVT_H */
