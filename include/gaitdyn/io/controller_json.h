/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: controller settings (gdCtrlSettings, gaitdyn/core/control.h)
 * from JSON (io layer: src/io/json/controller_json.c, cJSON). */
#ifndef GAITDYN_CONTROLLER_JSON_H
#define GAITDYN_CONTROLLER_JSON_H

#include "gaitdyn/core/control.h"
#include "gaitdyn/core/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Read controller settings from a JSON file: start from *s as given (e.g.
 * gd_ctrl_default_settings) and overwrite the keys present. Angles are given
 * in degrees in keys ending "_deg", everything else in SI with the unit in
 * the key name (docs/controller.md lists every key). Unknown keys, wrong
 * types, out-of-range values and failed gd_ctrl_check are rejected with
 * "FILE: key 'KEY': what is expected" in err (nullable): GD_ERR_IO when the
 * file cannot be read, GD_ERR_FORMAT for bad JSON (with line:column),
 * GD_ERR_ARG for bad values. On failure *s is unchanged. */
GD_API gdStatus gd_ctrl_load_json(gdCtrlSettings* s, const char* path, char* err, size_t err_sz);

/* Same from a NUL-terminated JSON text; name is used in messages. */
GD_API gdStatus gd_ctrl_parse_json(gdCtrlSettings* s, const char* text, const char* name,
                                   char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif
#endif /* GAITDYN_CONTROLLER_JSON_H */
