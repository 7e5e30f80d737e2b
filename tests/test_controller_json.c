/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests of src/io/json/controller_json.c: keys and units into the settings,
 * impedance sets by name and in full, and clear rejection (file and key
 * named) of unknown keys, wrong types, out-of-range values, malformed JSON
 * and cross-field violations; the settings stay unchanged on failure. */
#include <stdio.h>
#include <string.h>

#include "gaitdyn/core/control.h"
#include "gaitdyn/io/controller_json.h"
#include "test.h"

#define DEG 0.017453292519943295

/* parse text into defaults; expect status st and, on failure, needle in err */
static gdCtrlSettings parse(const char* text, gdStatus st, const char* needle) {
  gdCtrlSettings s = gd_ctrl_default_settings;
  char err[512] = "";
  gdStatus got = gd_ctrl_parse_json(&s, text, "ctl.json", err, sizeof err);
  GD_CHECK_MSG(got == st, "status %d, expected %d for %s (%s)", got, st, text, err);
  if (needle) GD_CHECK_MSG(strstr(err, needle) != NULL, "'%s' not in '%s'", needle, err);
  if (st != GD_OK)
    GD_CHECK(memcmp(&s, &gd_ctrl_default_settings, sizeof s) == 0); /* unchanged */
  return s;
}

int main(void) {
  /* empty object: the defaults */
  gdCtrlSettings s = parse("{}", GD_OK, NULL);
  GD_CHECK(memcmp(&s, &gd_ctrl_default_settings, sizeof s) == 0);

  /* keys with units */
  s = parse("{\"type\": \"geyer\", \"sample_rate_hz\": 500, \"alpha0_deg\": 80,"
            " \"k_flex_Nms_per_rad\": 20, \"c_v_deg_s_per_m\": 4, \"pd\": {\"torque_max_Nm\": 60}}",
            GD_OK, NULL);
  GD_CHECK_EQ_INT(s.type, GD_CTRL_GEYER);
  GD_CHECK_NEAR(s.sample_rate, 500, 0);
  GD_CHECK_NEAR(s.alpha0, 80 * DEG, 1e-6);
  GD_CHECK_NEAR(s.k_flex, 20, 0);
  GD_CHECK_NEAR(s.c_v, 4 * DEG, 1e-6);
  GD_CHECK_NEAR(s.pd.torque_max, 60, 0);
  GD_CHECK_NEAR(s.pd.kp, gd_ctrl_default_settings.pd.kp, 0);

  /* impedance by set name */
  s = parse("{\"type\": \"impedance\", \"impedance\": \"B\"}", GD_OK, NULL);
  GD_CHECK(memcmp(&s.imp, &gd_imp_set_b, sizeof s.imp) == 0);

  /* impedance in full: state 2 edited on top of set B, threshold in deg/s */
  s = parse("{\"type\": \"impedance\", \"impedance\": {\"base\": \"B\", \"states\": [{}, {},"
            " {\"knee\": {\"k_Nm_per_rad\": 30, \"theta_e_deg\": 55, \"cubic_below\": true},"
            "  \"exit\": {\"any\": false, \"conditions\": [{\"signal\": \"knee_angle_deg\", \"op\": \">\", \"value\": 50},"
            "  {\"signal\": \"knee_rate_deg_s\", \"op\": \"<\", \"value\": 3}]}}, {}]}}",
            GD_OK, NULL);
  GD_CHECK_NEAR(s.imp.state[2].knee.k, 30, 0);
  GD_CHECK_NEAR(s.imp.state[2].knee.theta_e, 55 * DEG, 1e-6);
  GD_CHECK_EQ_INT(s.imp.state[2].knee.cubic_below, 1);
  GD_CHECK_NEAR(s.imp.state[2].cond[1].threshold, 3 * DEG, 1e-7); /* the deg/s reading of the OSL guard */
  GD_CHECK_EQ_INT(s.imp.state[2].cond[1].signal, GD_SIG_KNEE_RATE);
  GD_CHECK_EQ_INT(s.imp.state[2].cond[1].above, 0);
  GD_CHECK_NEAR(s.imp.state[0].knee.k, gd_imp_set_b.state[0].knee.k, 0);

  /* rejections, each naming the file and the key */
  parse("{\"k_flex\": 3}", GD_ERR_ARG, "ctl.json: unknown key 'k_flex'");
  parse("{\"k_flex_Nms_per_rad\": -3}", GD_ERR_ARG, "key 'k_flex_Nms_per_rad': -3 is out of range");
  parse("{\"sample_rate_hz\": \"fast\"}", GD_ERR_ARG, "key 'sample_rate_hz': expected a number");
  parse("{\"sample_rate_hz\": 0}", GD_ERR_ARG, "expected > 0");
  parse("{\"type\": \"fuzzy\"}", GD_ERR_ARG, "key 'type'");
  parse("{\"pd\": {\"torque\": 3}}", GD_ERR_ARG, "unknown key 'pd.torque'");
  parse("{\"impedance\": \"C\"}", GD_ERR_ARG, "key 'impedance'");
  parse("{\"impedance\": {\"states\": [{}, {}]}}", GD_ERR_ARG, "array of 4 states");
  parse("{\"impedance\": {\"states\": [{}, {}, {\"knee\": {\"k_Nm_per_rad\": -1}}, {}]}}", GD_ERR_ARG,
        "impedance.states[2].knee.k_Nm_per_rad");
  parse("{\"impedance\": {\"states\": [{}, {\"exit\": {\"conditions\": [{\"signal\": \"speed\", \"op\": \"<\", \"value\": 1}]}}, {}, {}]}}",
        GD_ERR_ARG, "impedance.states[1].exit.conditions[0].signal");
  parse("{\"impedance\": {\"states\": [{}, {\"exit\": {\"conditions\": [{\"signal\": \"load_bw\", \"op\": \"=\", \"value\": 1}]}}, {}, {}]}}",
        GD_ERR_ARG, "conditions[0].op");
  /* cross-field rule from gd_ctrl_check */
  parse("{\"contact_load_bw\": 0.1, \"unload_load_bw\": 0.3}", GD_ERR_ARG, "unload_load");
  /* malformed JSON: line and column */
  parse("{\n  \"type\": \"paper\",\n  \"k_flex_Nms_per_rad\": 13,\n}", GD_ERR_FORMAT, "ctl.json:4:");
  parse("[1, 2]", GD_ERR_ARG, "expected an object");

  /* file round trip and a missing file */
  char path[512];
  snprintf(path, sizeof path, "%s/ctl_test.json", GD_TEST_TMPDIR);
  FILE* f = fopen(path, "w");
  GD_CHECK(f != NULL);
  if (f) {
    fputs("{\"type\": \"impedance\", \"impedance\": \"A\", \"body_weight_N\": 600}\n", f);
    fclose(f);
  }
  gdCtrlSettings t = gd_ctrl_default_settings;
  char err[512];
  GD_CHECK_EQ_INT(gd_ctrl_load_json(&t, path, err, sizeof err), GD_OK);
  GD_CHECK_EQ_INT(t.type, GD_CTRL_IMPEDANCE);
  GD_CHECK_NEAR(t.body_weight, 600, 0);
  remove(path);
  GD_CHECK_EQ_INT(gd_ctrl_load_json(&t, "/nonexistent/ctl.json", err, sizeof err), GD_ERR_IO);
  GD_CHECK(strstr(err, "/nonexistent/ctl.json") != NULL);
  return gd_test_result();
}
