/* SPDX-License-Identifier: MIT */
/* gaitdyn: the two-link leg model: defaults, validation, derived constants,
 * lumping of rigidly attached bodies and prosthetic shanks (the named
 * presets are in preset.c). Core layer: libm only, no heap, no I/O. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/core/model.h"
#include "internal.h"


/* ---- defaults ----------------------------------------------------------- */

void gd_model_init(gdModel* m) {
  memset(m, 0, sizeof *m);
  snprintf(m->source, sizeof m->source, "manual");
  m->gravity = GD_MODEL_GRAVITY_DEFAULT;
  m->knee_min = GD_MODEL_KNEE_MIN_DEFAULT;
  m->knee_max = GD_MODEL_KNEE_MAX_DEFAULT;
  m->damper.law = GD_DAMPER_NONE;
  m->damper.min_opening = 0.05;
}

/* ---- validation --------------------------------------------------------- */

/* a finite value, > 0 */
static gdStatus check_pos(double v, const char* field, char* err, size_t err_sz) {
  GD_RETURN_IF(!isfinite(v), GD_ERR_MODEL, err, err_sz, "%s: not a finite number (%g)", field, v);
  GD_RETURN_IF(v <= 0.0, GD_ERR_MODEL, err, err_sz, "%s: must be > 0 (got %g)", field, v);
  return GD_OK;
}

/* a finite value, >= 0 */
static gdStatus check_nonneg(double v, const char* field, char* err, size_t err_sz) {
  GD_RETURN_IF(!isfinite(v), GD_ERR_MODEL, err, err_sz, "%s: not a finite number (%g)", field, v);
  GD_RETURN_IF(v < 0.0, GD_ERR_MODEL, err, err_sz, "%s: must be >= 0 (got %g)", field, v);
  return GD_OK;
}

/* mass, length, inertia > 0 and the centre of mass on the segment */
static gdStatus check_segment(const gdSegment* s, const char* seg, char* err, size_t err_sz) {
  char field[48];
  snprintf(field, sizeof field, "%s.mass", seg);
  GD_TRY(check_pos(s->mass, field, err, err_sz));
  snprintf(field, sizeof field, "%s.length", seg);
  GD_TRY(check_pos(s->length, field, err, err_sz));
  snprintf(field, sizeof field, "%s.inertia", seg);
  GD_TRY(check_pos(s->inertia, field, err, err_sz));
  GD_RETURN_IF(!isfinite(s->com), GD_ERR_MODEL, err, err_sz, "%s.com: not a finite number (%g)",
               seg, s->com);
  GD_RETURN_IF(s->com < 0.0 || s->com > s->length, GD_ERR_MODEL, err, err_sz,
               "%s.com: centre of mass %g m is outside the segment [0, %g m]", seg, s->com,
               s->length);
  return GD_OK;
}

/* damper geometry and the constants of its law */
static gdStatus check_damper(const gdModel* m, char* err, size_t err_sz) {
  const gdDamper* d = &m->damper;
  GD_RETURN_IF((int)d->law < 0 || d->law >= GD_NDAMPERLAW, GD_ERR_MODEL, err, err_sz,
               "damper.law: unknown law %d", (int)d->law);
  if (d->law == GD_DAMPER_NONE) return GD_OK;
  GD_TRY(check_pos(d->s, "damper.s", err, err_sz));
  GD_TRY(check_pos(d->b, "damper.b", err, err_sz));
  GD_RETURN_IF(!isfinite(d->beta), GD_ERR_MODEL, err, err_sz, "damper.beta: not a finite number");
  GD_RETURN_IF(d->beta <= 0.0 || d->beta > GD_PI, GD_ERR_MODEL, err, err_sz,
               "damper.beta: %g rad is outside (0, pi]", d->beta);
  /* the included angle γ = β + θk must stay in (0, 2π) over the knee range,
     otherwise the pins coincide (s = b) or the damper passes through the axis */
  GD_RETURN_IF(d->beta + m->knee_min <= 0.0 || d->beta + m->knee_max >= 2.0 * GD_PI,
               GD_ERR_MODEL, err, err_sz,
               "damper.beta: included angle beta + knee angle leaves (0, 2 pi) over the knee "
               "range [%g, %g] rad (beta = %g rad)",
               m->knee_min, m->knee_max, d->beta);
  if (d->law == GD_DAMPER_VISCOUS) {
    GD_TRY(check_pos(d->viscous, "damper.viscous", err, err_sz));
  } else {
    GD_TRY(check_pos(d->piston_area, "damper.piston_area", err, err_sz));
    GD_TRY(check_pos(d->orifice_area, "damper.orifice_area", err, err_sz));
    GD_TRY(check_pos(d->discharge, "damper.discharge", err, err_sz));
    GD_RETURN_IF(d->discharge > 1.0, GD_ERR_MODEL, err, err_sz,
                 "damper.discharge: discharge coefficient %g is above 1", d->discharge);
    GD_TRY(check_pos(d->density, "damper.density", err, err_sz));
  }
  GD_TRY(check_nonneg(d->friction, "damper.friction", err, err_sz));
  GD_TRY(check_pos(d->min_opening, "damper.min_opening", err, err_sz));
  GD_RETURN_IF(d->min_opening > 1.0, GD_ERR_MODEL, err, err_sz,
               "damper.min_opening: %g is above 1 (fully open)", d->min_opening);
  return GD_OK;
}

gdStatus gd_model_finalize(gdModel* m, char* err, size_t err_sz) {
  GD_RETURN_IF(!m, GD_ERR_ARG, err, err_sz, "model: NULL");
  /* gravity and knee range */
  GD_TRY(check_pos(m->gravity, "gravity", err, err_sz));
  GD_RETURN_IF(!isfinite(m->knee_min) || !isfinite(m->knee_max), GD_ERR_MODEL, err, err_sz,
               "knee_min/knee_max: not finite");
  GD_RETURN_IF(m->knee_min < -GD_PI || m->knee_max > GD_PI, GD_ERR_MODEL, err, err_sz,
               "knee_min/knee_max: range [%g, %g] rad is outside [-pi, pi]", m->knee_min,
               m->knee_max);
  GD_RETURN_IF(m->knee_min >= m->knee_max, GD_ERR_MODEL, err, err_sz,
               "knee_min/knee_max: knee_min %g rad must be below knee_max %g rad", m->knee_min,
               m->knee_max);
  /* segments and damper */
  GD_TRY(check_segment(&m->thigh, "thigh", err, err_sz));
  GD_TRY(check_segment(&m->shank, "shank", err, err_sz));
  GD_TRY(check_damper(m, err, err_sz));
  /* the strings are NUL-terminated */
  m->name[GD_NAME_MAX - 1] = '\0';
  m->source[GD_NAME_MAX - 1] = '\0';

  /* derived constants of D, C, G (docs/conventions.md §3) */
  const double m1 = m->thigh.mass, a1 = m->thigh.com, i1 = m->thigh.inertia, l1 = m->thigh.length;
  const double m2 = m->shank.mass, a2 = m->shank.com, i2 = m->shank.inertia;
  m->d11 = m1 * a1 * a1 + i1 + m2 * l1 * l1;
  m->d22 = m2 * a2 * a2 + i2;
  m->h = m2 * l1 * a2;
  m->g1 = (m1 * a1 + m2 * l1) * m->gravity;
  m->g2 = m2 * a2 * m->gravity;
  /* finite inputs can still overflow the products (a mass of 1e308 kg) */
  const double dv[5] = {m->d11, m->d22, m->h, m->g1, m->g2};
  static const char* const dn[5] = {"d11 = m1 a1² + I1 + m2 l1²", "d22 = m2 a2² + I2",
                                    "h = m2 l1 a2", "g1 = (m1 a1 + m2 l1) g", "g2 = m2 a2 g"};
  for (int k = 0; k < 5; k++)
    GD_RETURN_IF(!isfinite(dv[k]), GD_ERR_MODEL, err, err_sz,
                 "derived constant %s overflows (%g): segment masses, lengths or inertias too "
                 "large", dn[k], dv[k]);
  return GD_OK;
}

/* ---- lumping and prostheses --------------------------------------------- */

gdStatus gd_model_lump(gdSegment* res, const gdSegment* a, double mb, double pos_b, double ib) {
  if (!res || !a) return GD_ERR_ARG;
  if (!isfinite(mb) || !isfinite(pos_b) || !isfinite(ib) || mb < 0.0 || ib < 0.0)
    return GD_ERR_ARG;
  if (!isfinite(a->mass) || !isfinite(a->com) || !isfinite(a->inertia) || a->mass < 0.0 ||
      a->inertia < 0.0)
    return GD_ERR_ARG;
  const double mt = a->mass + mb;
  if (!(mt > 0.0)) return GD_ERR_ARG;
  /* combined centre of mass, then the parallel-axis theorem for each part */
  const double com = (a->mass * a->com + mb * pos_b) / mt;
  const double da = a->com - com, db = pos_b - com;
  const double inertia = a->inertia + a->mass * da * da + ib + mb * db * db;
  res->length = a->length;
  res->mass = mt;
  res->com = com;
  res->inertia = inertia;
  return GD_OK;
}

gdStatus gd_model_prosthesis(gdModel* m, const gdProsthesis* p, char* err, size_t err_sz) {
  GD_RETURN_IF(!m || !p, GD_ERR_ARG, err, err_sz, "prosthesis: NULL argument");
  /* each input on its own, so the message names the prosthesis field */
  GD_TRY(check_segment(&p->shank, "prosthesis.shank", err, err_sz));
  GD_TRY(check_nonneg(p->foot_mass, "prosthesis.foot_mass", err, err_sz));
  GD_TRY(check_nonneg(p->foot_com_below_ankle, "prosthesis.foot_com_below_ankle", err, err_sz));
  GD_TRY(check_nonneg(p->foot_inertia, "prosthesis.foot_inertia", err, err_sz));
  /* pylon + foot with the foot com on the shank axis below the ankle */
  gdSegment s;
  GD_RETURN_IF(gd_model_lump(&s, &p->shank, p->foot_mass,
                             p->shank.length + p->foot_com_below_ankle, p->foot_inertia) != GD_OK,
               GD_ERR_MODEL, err, err_sz, "prosthesis: shank and foot cannot be combined");
  GD_RETURN_IF(s.com > s.length, GD_ERR_MODEL, err, err_sz,
               "prosthesis: combined centre of mass %g m lies beyond the ankle (%g m); the "
               "two-link model needs it on the shank",
               s.com, s.length);
  m->shank = s;
  char prev[GD_NAME_MAX];
  memcpy(prev, m->source, sizeof prev);
  prev[GD_NAME_MAX - 1] = '\0';
  if (!strstr(prev, "prosthesis"))
    snprintf(m->source, sizeof m->source, "%.40s+prosthesis", prev[0] ? prev : "manual");
  return gd_model_finalize(m, err, err_sz);
}
