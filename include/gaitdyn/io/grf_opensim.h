/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: OpenSim ground reaction forces: the ExternalLoads .xml and the
 * *_grf.mot (or .sto) it names, or the .mot alone.
 *
 * ExternalLoads (OpenSimDocument > ExternalLoads > objects > ExternalForce):
 * each enabled ExternalForce gives the body it is applied to (a foot:
 * calcn, toes, foot or talus with an r/l side, e.g. calcn_r, toes_l, r_foot),
 * the frames its force and point are expressed in (only "ground" is
 * supported; OpenSim's default when the element is absent) and the column
 * identifiers: force_identifier "ground_force_v" means the columns
 * ground_force_vx, _vy, _vz (x/y/z in either case), point_identifier the
 * centre of pressure, torque_identifier (optional) the torque applied to the
 * body besides the force at the point. <datafile> names the .mot, relative to
 * the XML's folder. A DOCTYPE (entities) is refused.
 *
 * Without the XML the conventional names are used: ground_force_v{x,y,z},
 * ground_force_p{x,y,z}, ground_torque_{x,y,z} with a prefix giving the foot
 * ("" and "r_", "R_", "right_": right; "1_", "l_", "L_", "left_": left) or
 * the side inside (ground_force_r_vx, ground_torque_l_x). A set whose foot
 * cannot be told (e.g. "2_") is refused: give the XML.
 *
 * OpenSim's lab frame is Y up (gdGrf.up_axis 1), X forward in gait data. */
#ifndef GAITDYN_GRF_OPENSIM_H
#define GAITDYN_GRF_OPENSIM_H

#include "gaitdyn/io/grf_read.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GD_EXTLOADS_MAX_FORCES 16

/* One ExternalForce element. */
typedef struct gdExternalForce {
  char name[64];        /* its name attribute ("" when none) */
  char body[64];        /* applied_to_body */
  char force_frame[64]; /* force_expressed_in_body ("ground" when absent) */
  char point_frame[64]; /* point_expressed_in_body ("ground" when absent) */
  char force_id[128];   /* force_identifier */
  char point_id[128];   /* point_identifier ("" when absent) */
  char torque_id[128];  /* torque_identifier ("" when absent) */
  int disabled;         /* isDisabled true, or appliesForce false */
  int side;             /* foot of body: GD_GRF_RIGHT, GD_GRF_LEFT, -1 not a foot */
  long line;            /* line of the element in the XML */
} gdExternalForce;

/* An ExternalLoads document. */
typedef struct gdExternalLoads {
  size_t n;                                     /* ExternalForce elements */
  gdExternalForce force[GD_EXTLOADS_MAX_FORCES];
  char datafile[1024];                          /* as written ("" when absent) */
  long datafile_line;
} gdExternalLoads;

/* Parse an ExternalLoads document of size bytes (name used in messages).
 * Checks the XML and the structure only (no file is opened): GD_ERR_FORMAT
 * "name:line:column: ..." for malformed or truncated XML, a DOCTYPE, no
 * ExternalLoads element, an ExternalForce without applied_to_body or
 * force_identifier, more than GD_EXTLOADS_MAX_FORCES forces, an over-long
 * value; GD_ERR_NOMEM. */
GD_API gdStatus gd_extloads_parse(const char* data, size_t size, const char* name,
                                  gdExternalLoads* out, char* err, size_t err_sz);

/* gd_extloads_parse on a file (at most 16 MiB). */
GD_API gdStatus gd_extloads_read(const char* path, gdExternalLoads* out, char* err, size_t err_sz);

/* The description a bare .mot stands for: one ExternalForce per force set
 * found under the conventional names (header comment), named after its
 * force identifier, applied to calcn_r or calcn_l by the prefix, in ground,
 * line 0; torque_identifier only when its x column exists. GD_ERR_FORMAT
 * for a set whose foot the prefix does not tell or more than
 * GD_EXTLOADS_MAX_FORCES sets, GD_ERR_NODATA when there is none (el left
 * empty on error). */
GD_API gdStatus gd_extloads_from_columns(const gdTable* t, gdExternalLoads* el, char* err, size_t err_sz);

/* The feet from a .mot/.sto table (first column "time") and a description:
 * el NULL uses the conventional names. Every enabled force must be applied to
 * a foot, in the ground frame, with a point identifier, and its columns must
 * exist (xml_name NULL: messages name the force set and the table instead
 * of the XML element): otherwise GD_ERR_FORMAT / GD_ERR_UNSUPPORTED naming the element
 * (xml_name:line: ExternalForce 'right': ...) and the column. */
GD_API gdStatus gd_grf_from_opensim_table(const gdTable* t, const gdExternalLoads* el,
                                          const char* xml_name, const gdGrfOptions* opts,
                                          gdGrf feet[2], char* err, size_t err_sz);

/* Read an ExternalLoads .xml (and its datafile) or a bare .mot/.sto. */
GD_API gdStatus gd_grf_opensim_read(const char* path, const gdGrfOptions* opts, gdGrf feet[2],
                                    char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_GRF_OPENSIM_H */
