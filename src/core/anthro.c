/* SPDX-License-Identifier: MIT */
/* gaitdyn: segment inertial parameters from body mass and height (Winter 2009
 * Table 4.1; de Leva 1996 Table 4), see include/gaitdyn/core/anthro.h.
 * Core layer: libm only, no heap. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/core/anthro.h"
#include "internal.h"

const gdAnthroInput gd_anthro_default_input = {
    75.0,                 /* body_mass, kg */
    1.75,                 /* height, m */
    GD_SEX_MALE,          /* sex */
    GD_ANTHRO_WINTER2009, /* table */
    0.0,                  /* thigh_length, m: from the table */
    0.0,                  /* shank_length, m: from the table */
};

/* one table row: length as a fraction of height, mass fraction of body mass,
   com from proximal and radius of gyration about the com as fractions of the
   segment length */
typedef struct row {
  double length, mass, com, rho;
} row;

/* Winter (2009) Table 4.1, lengths from Fig. 4.1 (sex-neutral); "foot + leg"
   uses the leg length (knee to ankle) */
static const row winter[GD_NANTHROSEGMENT] = {
    {0.245, 0.100, 0.433, 0.323},  /* thigh */
    {0.246, 0.0465, 0.433, 0.302}, /* leg */
    {0.152, 0.0145, 0.50, 0.475},  /* foot */
    {0.246, 0.061, 0.606, 0.416},  /* foot + leg */
};
#define WINTER_ANKLE_HEIGHT 0.039 /* of height (Fig. 4.1) */

/* de Leva (1996) Table 4, lengths (m) over the reference height (male
   1.741 m, female 1.735 m); radius: the transverse (medio-lateral) column */
static const row deleva[2][3] = {
    {
        {0.4222 / 1.741, 0.1416, 0.4095, 0.329}, /* male thigh */
        {0.4340 / 1.741, 0.0433, 0.4459, 0.249}, /* male shank */
        {0.2581 / 1.741, 0.0137, 0.4415, 0.245}, /* male foot (heel to toe) */
    },
    {
        {0.3685 / 1.735, 0.1478, 0.3612, 0.364}, /* female thigh */
        {0.4323 / 1.735, 0.0481, 0.4416, 0.267}, /* female shank */
        {0.2283 / 1.735, 0.0129, 0.4014, 0.279}, /* female foot */
    },
};

const char* gd_anthro_table_name(gdAnthroTable t) {
  switch (t) {
    case GD_ANTHRO_WINTER2009: return "winter2009";
    case GD_ANTHRO_DELEVA1996: return "deleva1996";
    default: return "?";
  }
}

/* segment from a row with an optional measured length */
static void from_row(gdSegment* res, const row* r, double body_mass, double height,
                     double measured) {
  const double len = measured > 0.0 ? measured : r->length * height;
  const double rg = r->rho * len;
  res->length = len;
  res->mass = r->mass * body_mass;
  res->com = r->com * len;
  res->inertia = res->mass * rg * rg;
}

/* body mass, height and the optional lengths are finite and positive */
static gdStatus check_input(const gdAnthroInput* in, char* err, size_t err_sz) {
  GD_RETURN_IF(!isfinite(in->body_mass) || in->body_mass <= 0.0, GD_ERR_MODEL, err, err_sz,
               "body mass: must be a finite number > 0 kg (got %g)", in->body_mass);
  GD_RETURN_IF(!isfinite(in->height) || in->height <= 0.0, GD_ERR_MODEL, err, err_sz,
               "height: must be a finite number > 0 m (got %g)", in->height);
  GD_RETURN_IF(!isfinite(in->thigh_length) || in->thigh_length < 0.0, GD_ERR_MODEL, err, err_sz,
               "thigh length: must be a finite number > 0 m, or 0 for the table (got %g)",
               in->thigh_length);
  GD_RETURN_IF(!isfinite(in->shank_length) || in->shank_length < 0.0, GD_ERR_MODEL, err, err_sz,
               "shank length: must be a finite number > 0 m, or 0 for the table (got %g)",
               in->shank_length);
  GD_RETURN_IF(in->sex != GD_SEX_MALE && in->sex != GD_SEX_FEMALE, GD_ERR_ARG, err, err_sz,
               "sex: unknown value %d", (int)in->sex);
  GD_RETURN_IF((int)in->table < 0 || in->table >= GD_NANTHROTABLE, GD_ERR_ARG, err, err_sz,
               "anthropometric table: unknown value %d", (int)in->table);
  return GD_OK;
}

gdStatus gd_anthro_segment(gdSegment* res, const gdAnthroInput* in, gdAnthroSegment seg,
                           char* err, size_t err_sz) {
  GD_RETURN_IF(!res || !in, GD_ERR_ARG, err, err_sz, "anthropometry: NULL argument");
  GD_RETURN_IF((int)seg < 0 || seg >= GD_NANTHROSEGMENT, GD_ERR_ARG, err, err_sz,
               "anthropometry: unknown segment %d", (int)seg);
  GD_TRY(check_input(in, err, err_sz));
  const double M = in->body_mass, H = in->height;
  const double measured = seg == GD_SEG_THIGH ? in->thigh_length
                          : seg == GD_SEG_FOOT ? 0.0
                                               : in->shank_length;
  if (in->table == GD_ANTHRO_WINTER2009) {
    from_row(res, &winter[seg], M, H, measured);
    return GD_OK;
  }
  /* de Leva: thigh, shank and foot are rows; shank + foot is lumped */
  const row* t = deleva[in->sex == GD_SEX_FEMALE ? 1 : 0];
  if (seg != GD_SEG_SHANK_FOOT) {
    from_row(res, &t[seg], M, H, measured);
    return GD_OK;
  }
  gdSegment shank, foot;
  from_row(&shank, &t[GD_SEG_SHANK], M, H, measured);
  from_row(&foot, &t[GD_SEG_FOOT], M, H, 0.0);
  /* foot com on the shank axis one ankle height below the ankle */
  const double pos = shank.length + WINTER_ANKLE_HEIGHT * H;
  GD_RETURN_IF(gd_model_lump(res, &shank, foot.mass, pos, foot.inertia) != GD_OK, GD_ERR_MODEL,
               err, err_sz, "anthropometry: shank and foot cannot be combined");
  return GD_OK;
}

gdStatus gd_anthro_model(gdModel* m, const gdAnthroInput* in, char* err, size_t err_sz) {
  GD_RETURN_IF(!m || !in, GD_ERR_ARG, err, err_sz, "anthropometry: NULL argument");
  gd_model_init(m);
  GD_TRY(gd_anthro_segment(&m->thigh, in, GD_SEG_THIGH, err, err_sz));
  GD_TRY(gd_anthro_segment(&m->shank, in, GD_SEG_SHANK_FOOT, err, err_sz));
  const char* tname = gd_anthro_table_name(in->table);
  const int measured = in->thigh_length > 0.0 || in->shank_length > 0.0;
  snprintf(m->source, sizeof m->source, "%s%s", tname, measured ? "+measured" : "");
  snprintf(m->name, sizeof m->name, "%s %.4g kg %.4g m %s", tname, in->body_mass, in->height,
           in->sex == GD_SEX_FEMALE ? "female" : "male");
  return gd_model_finalize(m, err, err_sz);
}
