/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: the normative part of summary.json (app layer, private). */
#ifndef GAITDYN_APP_NORMATIVE_INTERNAL_H
#define GAITDYN_APP_NORMATIVE_INTERNAL_H

#include <cjson/cJSON.h>
#include <stddef.h>

#include "gaitdyn/core/model.h"

/* Add "normative" {source, file, speed_class, dimensionless_speed, leg_length_m},
 * "gait_variable_scores_deg" and "gait_profile_score_deg" to root from
 * dir/cycle.csv and the default normative file (gd_normative_default_path).
 * The speed is root's synthetic_truth.speed_m_s when present (else unknown:
 * class Free); the leg length is the model's thigh + shank. No normative file
 * or no cycle.csv: a "normative" object with a note only. GD_ERR_FORMAT for a
 * malformed normative file or cycle.csv. */
gdStatus gdi_normative_json(cJSON* root, const char* dir, const gdModel* m, char* err, size_t err_sz);

#endif
