/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the leg model (gdModel, gaitdyn/core/model.h) as a JSON file:
 * load, parse, save (io layer: src/io/json/model_json.c, cJSON). */
#ifndef GAITDYN_MODEL_JSON_H
#define GAITDYN_MODEL_JSON_H

#include "gaitdyn/core/model.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* JSON model file (cJSON). Keys (SI units in the key names; every key of an
 * object must be known, unknown keys are an error so typos do not pass):
 *   "name": string (optional), "source": string (optional, default "json"),
 *   "gravity_m_s2": number (optional, default 9.81),
 *   "knee_min_deg", "knee_max_deg": numbers (optional, default -10 / 140),
 *   "thigh": {"mass_kg", "length_m", "com_from_proximal_m", "inertia_about_com_kgm2"},
 *   "shank": {... the same four keys, shank with the foot rigidly attached ...},
 *   or instead of "thigh"/"shank" (not both):
 *   "anthropometry": {"body_mass_kg", "height_m", "sex": "m"|"f" (default m),
 *                     "table": "winter"|"deleva" (default winter),
 *                     "thigh_length_m", "shank_length_m" (optional, measured)},
 *   "prosthesis": {"shank": {four segment keys}, "foot": {"mass_kg",
 *                  "com_below_ankle_m", "inertia_about_com_kgm2"}} (optional,
 *                  replaces the shank after the above),
 *   "damper": {"law": "none"|"viscous"|"orifice", "s_m", "b_m", "beta_deg",
 *              "viscous_N_s_m", "piston_area_m2", "orifice_area_m2",
 *              "discharge_coefficient", "density_kg_m3", "friction_N",
 *              "min_opening"} (optional; the keys the law needs are required).
 * Errors go to err as "<path>: <key>: <what>" (e.g. "model.json: thigh.mass_kg:
 * missing"; "model.json:3:14: JSON syntax error" for a parse error) and the
 * model is finalized (validation messages carry the file name too).
 * Returns GD_ERR_IO (cannot read), GD_ERR_FORMAT (syntax, missing/unknown key,
 * wrong type), GD_ERR_MODEL (a value fails validation), GD_ERR_NOMEM.
 * The JSON functions set cJSON's global allocation hooks for the duration of
 * the call (gaitdyn's allocator, then cJSON's defaults): do not call them
 * concurrently with other cJSON users in other threads. */
GD_API gdStatus gd_model_load_json(gdModel* m, const char* path, char* err, size_t err_sz);

/* Parse a model from JSON text (len bytes; the text need not be
 * NUL-terminated); what names the text in messages (e.g. a file name). */
GD_API gdStatus gd_model_parse_json(gdModel* m, const char* text, size_t len, const char* what,
                                    char* err, size_t err_sz);

/* Write m (finalized) as JSON with explicit "thigh"/"shank" values (so that
 * gd_model_load_json() gives the same model back: each number is written
 * with the fewest of 15-17 digits that read back exactly, so masses, lengths
 * and inertias return bit for bit, angles (written in degrees) to 1e-15 rad)
 * to path;
 * written to path.tmp and renamed on success.
 * Also records the derived constants under "derived" (ignored on load). */
GD_API gdStatus gd_model_save_json(const gdModel* m, const char* path, char* err, size_t err_sz);

/* The same JSON into a newly allocated NUL-terminated string (*res, free
 * with gd_free()). */
GD_API gdStatus gd_model_to_json(const gdModel* m, char** res, char* err, size_t err_sz);
/* Same as gd_free (kept for existing callers). */
GD_API void gd_model_json_free(char* s);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_MODEL_JSON_H */
