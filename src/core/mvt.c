/* SPDX-License-Identifier: MIT */
/* Maximum voluntary joint torque: Anderson, Madigan & Nussbaum 2007 (J Biomech
 * 40:3105), Table 3 means as transcribed in RBDL
 * (addons/muscle/Millard2016TorqueMuscle.cc, Anderson2007Table3Mean).
 * Core code: libm only, no heap, no I/O. */
#include <math.h>
#include <stddef.h>

#include "gaitdyn/core/kinematics.h"
#include "gaitdyn/core/mvt.h"

const gdMvtSettings gd_mvt_default_settings = {
    .clamp_cosine = 1,
    .eccentric = GD_MVT_ECC_MIRRORED,
    .include_passive = 1,
};

/* ---------------------------------------------------------------- table -- */

/* Table 3 means, [joint][direction][age][sex] with sex M, F; columns
 * C1 C2 C3 C4 C5 C6 B1 k1 B2 k2 (docs/methods.md §3.2). */
static const gdMvtParams table[GD_MVT_NJOINT][GD_MVT_NDIRECTION][GD_MVT_NAGE][GD_MVT_NSEX] = {
    /* hip */
    {
        /* extension */
        {
            {{0.161, 0.958, 0.932, 1.578, 3.190, 0.242, -1.210, -6.351, 0.476, 5.910},
             {0.181, 0.697, 1.242, 1.567, 3.164, 0.164, -1.753, -6.358, 0.239, 3.872}},
            {{0.171, 0.922, 1.176, 1.601, 3.236, 0.320, -2.160, -8.073, 0.108, 4.593},
             {0.140, 0.830, 1.241, 1.444, 2.919, 0.317, -1.361, -7.128, 0.013, 6.479}},
            {{0.144, 0.896, 1.125, 1.561, 3.152, 0.477, -2.671, -7.850, 0.092, 5.192},
             {0.138, 0.707, 1.542, 1.613, 3.256, 0.360, -0.758, -7.545, 0.018, 6.061}},
        },
        /* flexion */
        {
            {{0.113, 0.738, -0.214, 2.095, 4.267, 0.218, 1.210, -6.351, -0.476, 5.910},
             {0.127, 0.650, -0.350, 2.136, 4.349, 0.156, 1.753, -6.358, -0.239, 3.872}},
            {{0.107, 0.712, -0.192, 2.038, 4.145, 0.206, 2.160, -8.073, -0.108, 4.593},
             {0.091, 0.812, -0.196, 2.145, 4.366, 0.186, 1.361, -7.128, -0.013, 6.479}},
            {{0.101, 0.762, -0.269, 1.875, 3.819, 0.296, 2.671, -7.850, -0.092, 5.192},
             {0.081, 0.625, -0.422, 2.084, 4.245, 0.196, 0.758, -7.545, -0.018, 6.061}},
        },
    },
    /* knee */
    {
        /* extension */
        {
            {{0.163, 1.258, 1.133, 1.517, 3.952, 0.095, 0, 0, -6.250, -4.521},
             {0.159, 1.187, 1.274, 1.393, 3.623, 0.173, 0, 0, -8.033, -5.250}},
            {{0.156, 1.225, 1.173, 1.518, 3.954, 0.266, 0, 0, -12.830, -5.127},
             {0.128, 1.286, 1.141, 1.332, 3.469, 0.233, 0, 0, -6.576, -4.466}},
            {{0.137, 1.310, 1.067, 1.141, 3.152, 0.386, 0, 0, -10.519, -5.662},
             {0.124, 1.347, 1.140, 1.066, 2.855, 0.464, 0, 0, -8.800, -6.763}},
        },
        /* flexion */
        {
            {{0.087, 0.869, 0.522, 2.008, 5.233, 0.304, 0, 0, 6.250, -4.521},
             {0.080, 0.873, 0.635, 1.698, 4.412, 0.175, 0, 0, 8.033, -5.250}},
            {{0.081, 0.986, 0.523, 1.830, 4.777, 0.230, 0, 0, 12.830, -5.127},
             {0.060, 0.967, 0.402, 1.693, 4.410, 0.349, 0, 0, 6.576, -4.466}},
            {{0.069, 0.838, 0.437, 1.718, 4.476, 0.414, 0, 0, 10.519, -5.662},
             {0.060, 0.897, 0.445, 1.121, 2.922, 0.389, 0, 0, 8.800, -6.763}},
        },
    },
    /* ankle */
    {
        /* extension = plantarflexion */
        {
            {{0.095, 1.391, 0.408, 0.987, 3.558, 0.295, -0.0005781, -5.819, 0.967, 6.090},
             {0.104, 1.399, 0.424, 0.862, 3.109, 0.189, -0.005218, -4.875, 0.470, 6.425}},
            {{0.114, 1.444, 0.551, 0.593, 2.128, 0.350, -0.001311, -10.943, 0.377, 8.916},
             {0.093, 1.504, 0.381, 0.860, 3.126, 0.349, -2.888e-05, -17.189, 0.523, 7.888}},
            {{0.106, 1.465, 0.498, 0.490, 1.767, 0.571, -5.693e-05, -21.088, 0.488, 7.309},
             {0.125, 1.299, 0.580, 0.587, 1.819, 0.348, -2.35e-05, -12.567, 0.331, 6.629}},
        },
        /* flexion = dorsiflexion */
        {
            {{0.033, 1.510, -0.187, 0.699, 1.940, 0.828, 0.0005781, -5.819, -0.967, 6.090},
             {0.027, 1.079, -0.302, 0.864, 2.399, 0.771, 0.005218, -4.875, -0.470, 6.425}},
            {{0.028, 1.293, -0.284, 0.634, 1.759, 0.999, 0.001311, -10.943, -0.377, 8.916},
             {0.024, 1.308, -0.254, 0.596, 1.654, 1.006, 2.888e-05, -17.189, -0.523, 7.888}},
            {{0.029, 1.419, -0.174, 0.561, 1.558, 1.198, 5.693e-05, -21.088, -0.488, 7.309},
             {0.022, 1.096, -0.369, 0.458, 1.242, 1.401, 2.35e-05, -12.567, -0.331, 6.629}},
        },
    },
};

const gdMvtParams* gd_mvt_params(gdMvtJoint joint, gdMvtDirection dir, gdMvtSex sex,
                                 gdMvtAgeGroup age) {
  if ((unsigned)joint >= GD_MVT_NJOINT || (unsigned)dir >= GD_MVT_NDIRECTION ||
      (unsigned)sex >= GD_MVT_NSEX || (unsigned)age >= GD_MVT_NAGE)
    return NULL;
  return &table[joint][dir][age][sex];
}

/* ------------------------------------------------------- velocity factor -- */

/* Anderson's hyperbola-like fraction [2C4C5 + x(C5 − 3C4)] / [2C4C5 + x(2C5 − 4C4)] */
static double fraction(const gdMvtParams* p, double x) {
  double a = 2.0 * p->c4 * p->c5;
  return (a + x * (p->c5 - 3.0 * p->c4)) / (a + x * (2.0 * p->c5 - 4.0 * p->c4));
}

double gd_mvt_omega_max(const gdMvtParams* p) {
  double den = 3.0 * p->c4 - p->c5;
  if (!(den > 0.0)) return INFINITY;
  return 2.0 * p->c4 * p->c5 / den;
}

double gd_mvt_velocity_factor(const gdMvtParams* p, double omega, gdMvtEccentric ecc) {
  double wmax = gd_mvt_omega_max(p);
  /* concentric: the fraction, clamped at 0 from ω_max on (its pole lies beyond ω_max) */
  if (omega >= 0.0) {
    if (omega >= wmax) return 0.0;
    return fraction(p, omega);
  }
  /* eccentric, signed variant: fraction of the signed ω (not mirrored) */
  if (ecc == GD_MVT_ECC_SIGNED) return fraction(p, omega) * (1.0 - p->c6 * omega);
  /* eccentric, mirrored: fraction of |ω| times the rise (1 − C6 ω), 0 from |ω| = ω_max on */
  double w = -omega;
  double f = (w >= wmax) ? 0.0 : fraction(p, w) * (1.0 - p->c6 * omega);
  if (ecc == GD_MVT_ECC_FLOOR && f < 1.0) f = 1.0;
  return f;
}

double gd_mvt_omega(gdMvtDirection dir, double joint_velocity) {
  return dir == GD_MVT_FLEXION ? joint_velocity : -joint_velocity;
}

void gd_mvt_angles_from_segments(double* hip, double* knee, double theta_t, double theta_s,
                                 double pelvis_tilt) {
  /* Anderson's hip and knee flexion are gaitdyn's joint angles (kinematics.c) */
  const double q[2] = {theta_t, theta_s};
  gd_kinematics_to_joints(hip, knee, q, pelvis_tilt);
}

/* ---------------------------------------------------------------- torque -- */

gdStatus gd_mvt_torque(const gdMvtSubject* s, gdMvtJoint joint, gdMvtDirection dir, double theta,
                       double omega, const gdMvtSettings* settings, gdMvtResult* out) {
  if (!s || !out) return GD_ERR_ARG;
  const gdMvtParams* p = gd_mvt_params(joint, dir, s->sex, s->age);
  if (!p) return GD_ERR_ARG;
  if (!(s->mass > 0.0) || !isfinite(s->mass) || !(s->height > 0.0) || !isfinite(s->height))
    return GD_ERR_ARG;
  if (!isfinite(theta) || !isfinite(omega)) return GD_ERR_NONFINITE;
  const gdMvtSettings* st = settings ? settings : &gd_mvt_default_settings;
  if ((unsigned)st->eccentric >= GD_MVT_NECC) return GD_ERR_ARG;
  unsigned flags = 0;

  /* peak isometric torque T0 = C1 m g h */
  double t0 = p->c1 * s->mass * GD_MVT_GRAVITY * s->height;

  /* torque-angle cosine, clamped at zero outside ±π/(2 C2) of C3 */
  double fa = cos(p->c2 * (theta - p->c3));
  if (fa < 0.0) {
    flags |= GD_MVT_FLAG_COS_CLAMPED;
    if (st->clamp_cosine) fa = 0.0;
  }

  /* torque-velocity factor and its artefact flags */
  double wmax = gd_mvt_omega_max(p);
  double fv = gd_mvt_velocity_factor(p, omega, st->eccentric);
  if (isinf(wmax)) flags |= GD_MVT_FLAG_NO_OMEGA_MAX;
  if (fabs(omega) >= wmax && st->eccentric != GD_MVT_ECC_SIGNED) flags |= GD_MVT_FLAG_BEYOND_OMEGA;
  if (omega < 0.0 && fv < 1.0) flags |= GD_MVT_FLAG_ECC_BELOW_ISO;

  /* passive exponentials (Anderson eq. 1), + = helps this direction */
  double pas = 0.0;
  if (st->include_passive) pas = p->b1 * exp(p->k1 * theta) + p->b2 * exp(p->k2 * theta);

  out->t0 = t0;
  out->f_angle = fa;
  out->f_vel = fv;
  out->active = t0 * fa * fv;
  out->passive = pas;
  out->total = out->active + pas;
  if (out->total < 0.0) flags |= GD_MVT_FLAG_NEGATIVE;
  if (fabs(pas) > t0) flags |= GD_MVT_FLAG_PASSIVE_LARGE;
  out->flags = flags;
  if (!isfinite(out->total)) return GD_ERR_NONFINITE;
  return GD_OK;
}

gdStatus gd_mvt_capacity(const gdMvtSubject* s, gdMvtJoint joint, double joint_torque,
                         double theta, double joint_velocity, const gdMvtSettings* settings,
                         gdMvtDirection* dir_out, gdMvtResult* out) {
  if (!isfinite(joint_torque) || !isfinite(joint_velocity)) return GD_ERR_NONFINITE;
  /* direction of the demanded torque, Anderson ω in that direction */
  gdMvtDirection dir = joint_torque >= 0.0 ? GD_MVT_FLEXION : GD_MVT_EXTENSION;
  if (dir_out) *dir_out = dir;
  return gd_mvt_torque(s, joint, dir, theta, gd_mvt_omega(dir, joint_velocity), settings, out);
}

/* ----------------------------------------------------------------- names -- */

const char* gd_mvt_joint_str(gdMvtJoint j) {
  static const char* const names[] = {"hip", "knee", "ankle"};
  return (unsigned)j < GD_MVT_NJOINT ? names[j] : "?";
}

const char* gd_mvt_direction_str(gdMvtDirection d) {
  static const char* const names[] = {"extension", "flexion"};
  return (unsigned)d < GD_MVT_NDIRECTION ? names[d] : "?";
}

const char* gd_mvt_sex_str(gdMvtSex s) {
  static const char* const names[] = {"m", "f"};
  return (unsigned)s < GD_MVT_NSEX ? names[s] : "?";
}

const char* gd_mvt_age_str(gdMvtAgeGroup a) {
  static const char* const names[] = {"18-25", "55-65", "65+"};
  return (unsigned)a < GD_MVT_NAGE ? names[a] : "?";
}

/* ASCII case-insensitive equality */
static int same(const char* a, const char* b) {
  for (; *a && *b; a++, b++) {
    char x = (*a >= 'A' && *a <= 'Z') ? (char)(*a + 32) : *a;
    char y = (*b >= 'A' && *b <= 'Z') ? (char)(*b + 32) : *b;
    if (x != y) return 0;
  }
  return *a == *b;
}

/* look text up in a NULL-terminated list of (name, value) pairs */
typedef struct alias {
  const char* name;
  int value;
} alias;

static gdStatus lookup(const char* text, const alias* list, int* out) {
  if (!text) return GD_ERR_ARG;
  for (; list->name; list++)
    if (same(text, list->name)) {
      *out = list->value;
      return GD_OK;
    }
  return GD_ERR_ARG;
}

#define GD_MVT_PARSER(fn, type, ...)                        \
  gdStatus fn(const char* text, type* out) {                 \
    static const alias list[] = {__VA_ARGS__, {NULL, 0}};    \
    int v = 0;                                               \
    if (!out || lookup(text, list, &v) != GD_OK) return GD_ERR_ARG; \
    *out = (type)v;                                          \
    return GD_OK;                                            \
  }

GD_MVT_PARSER(gd_mvt_joint_parse, gdMvtJoint, {"hip", GD_MVT_HIP}, {"knee", GD_MVT_KNEE},
              {"ankle", GD_MVT_ANKLE})
GD_MVT_PARSER(gd_mvt_direction_parse, gdMvtDirection, {"extension", GD_MVT_EXTENSION},
              {"ext", GD_MVT_EXTENSION}, {"plantarflexion", GD_MVT_EXTENSION},
              {"flexion", GD_MVT_FLEXION}, {"flex", GD_MVT_FLEXION},
              {"dorsiflexion", GD_MVT_FLEXION})
GD_MVT_PARSER(gd_mvt_sex_parse, gdMvtSex, {"m", GD_MVT_MALE}, {"male", GD_MVT_MALE},
              {"f", GD_MVT_FEMALE}, {"female", GD_MVT_FEMALE})
GD_MVT_PARSER(gd_mvt_age_parse, gdMvtAgeGroup, {"18-25", GD_MVT_AGE_18_25},
              {"young", GD_MVT_AGE_18_25}, {"55-65", GD_MVT_AGE_55_65},
              {"middle", GD_MVT_AGE_55_65}, {"65+", GD_MVT_AGE_65_PLUS},
              {">65", GD_MVT_AGE_65_PLUS},
              {"older", GD_MVT_AGE_65_PLUS})
