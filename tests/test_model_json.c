/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests of src/io/json/model_json.c: write -> read round trip, each bad-value
 * class with a message naming the file and the key, anthropometry and
 * prosthesis sections, allocation failures. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gaitdyn/core/anthro.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/preset.h"
#include "gaitdyn/io/model_json.h"
#include "core/internal.h"
#include "test.h"

static const char* tmp_path(const char* name) {
  static char buf[1024];
  snprintf(buf, sizeof buf, "%s/%s", GD_TEST_TMPDIR, name);
  return buf;
}

static const char* good =
    "{\"name\": \"subject A\", \"gravity_m_s2\": 9.81,\n"
    " \"thigh\": {\"mass_kg\": 8.0, \"length_m\": 0.42, \"com_from_proximal_m\": 0.18,\n"
    "           \"inertia_about_com_kgm2\": 0.14},\n"
    " \"shank\": {\"mass_kg\": 3.5, \"length_m\": 0.43, \"com_from_proximal_m\": 0.25,\n"
    "           \"inertia_about_com_kgm2\": 0.06}}";

/* parse text; expect status s and all of the fragments in the message */
static void expect(const char* text, gdStatus s, const char* frag1, const char* frag2) {
  gdModel m;
  char err[512] = "";
  gdStatus got = gd_model_parse_json(&m, text, strlen(text), "model.json", err, sizeof err);
  GD_CHECK_MSG(got == s, "status %d, expected %d for: %s (%s)", (int)got, (int)s, text, err);
  if (frag1) GD_CHECK_MSG(strstr(err, frag1) != NULL, "'%s' lacks '%s'", err, frag1);
  if (frag2) GD_CHECK_MSG(strstr(err, frag2) != NULL, "'%s' lacks '%s'", err, frag2);
}

/* replace the first occurrence of a in the good text with b */
static const char* edit(const char* a, const char* b) {
  static char buf[2048];
  const char* p = strstr(good, a);
  if (!p) return good;
  snprintf(buf, sizeof buf, "%.*s%s%s", (int)(p - good), good, b, p + strlen(a));
  return buf;
}

static void test_parse(void) {
  gdModel m;
  char err[512] = "";
  GD_CHECK(gd_model_parse_json(&m, good, strlen(good), "model.json", err, sizeof err) == GD_OK);
  GD_CHECK(!strcmp(m.name, "subject A"));
  GD_CHECK(!strcmp(m.source, "json"));
  GD_CHECK_NEAR(m.thigh.mass, 8.0, 0);
  GD_CHECK_NEAR(m.shank.inertia, 0.06, 0);
  GD_CHECK_NEAR(m.h, 3.5 * 0.42 * 0.25, 1e-15);
  GD_CHECK(m.damper.law == GD_DAMPER_NONE);
}

/* each bad input class */
static void test_bad(void) {
  expect(edit("\"mass_kg\": 8.0, ", ""), GD_ERR_FORMAT, "model.json: thigh.mass_kg: missing", 0);
  expect(edit("\"mass_kg\": 8.0", "\"mass_kg\": -8.0"), GD_ERR_MODEL, "thigh.mass_kg", "> 0");
  expect(edit("\"mass_kg\": 8.0", "\"mass_kg\": 0"), GD_ERR_MODEL, "thigh.mass_kg", "> 0");
  expect(edit("\"mass_kg\": 8.0", "\"mass_kg\": \"8\""), GD_ERR_FORMAT, "thigh.mass_kg",
         "expected a number");
  expect(edit("\"mass_kg\": 8.0", "\"mass_kg\": 1e999"), GD_ERR_MODEL, "thigh.mass_kg",
         "not a finite");
  expect(edit("\"mass_kg\": 8.0", "\"mass_kg\": NaN"), GD_ERR_FORMAT, "model.json:2:", "syntax");
  expect(edit("\"mass_kg\": 8.0", "\"mas_kg\": 8.0"), GD_ERR_FORMAT, "thigh.mas_kg",
         "unknown key");
  expect(edit("\"gravity_m_s2\": 9.81", "\"gravity_m_s2\": 0"), GD_ERR_MODEL, "gravity_m_s2", 0);
  expect(edit("\"gravity_m_s2\": 9.81", "\"gravity\": 9.81"), GD_ERR_FORMAT, "gravity",
         "unknown key");
  expect(edit("\"com_from_proximal_m\": 0.25", "\"com_from_proximal_m\": 0.5"), GD_ERR_MODEL,
         "shank.com_from_proximal_m", "beyond");
  expect(edit("\"com_from_proximal_m\": 0.18", "\"com_from_proximal_m\": -0.1"), GD_ERR_MODEL,
         "thigh.com_from_proximal_m", ">= 0");
  expect(edit("\"inertia_about_com_kgm2\": 0.06", "\"inertia_about_com_kgm2\": 0"), GD_ERR_MODEL,
         "shank.inertia_about_com_kgm2", 0);
  expect(edit(" \"shank\"", " \"shonk\""), GD_ERR_FORMAT, "shonk", "unknown key");
  expect(edit("\"thigh\": {", "\"thigh\": 3, \"derived\": {"), GD_ERR_FORMAT, "thigh", "object");
  expect("{\"thigh\": {\"mass_kg\": 8.0, \"length_m\": 0.42, \"com_from_proximal_m\": 0.18, "
         "\"inertia_about_com_kgm2\": 0.14}}",
         GD_ERR_FORMAT, "model.json: shank: missing", 0);
  expect("", GD_ERR_FORMAT, "model.json", "empty");
  expect("[1, 2]", GD_ERR_FORMAT, "model.json", "object");
  expect("{\"name\": \"x\",\n \"thigh\": {\"mass_kg\": 8.0,", GD_ERR_FORMAT, "model.json:2:",
         "syntax");
  expect(edit("\"gravity_m_s2\": 9.81", "\"knee_min_deg\": 50, \"knee_max_deg\": 10"),
         GD_ERR_MODEL, "model.json", "knee_min");
  /* damper: law and its keys */
  expect(edit("\"gravity_m_s2\": 9.81", "\"damper\": {\"law\": \"magic\"}"), GD_ERR_FORMAT,
         "damper.law", "magic");
  expect(edit("\"gravity_m_s2\": 9.81", "\"damper\": {\"law\": \"viscous\", \"s_m\": 0.05}"),
         GD_ERR_FORMAT, "damper.b_m: missing", 0);
  expect(edit("\"gravity_m_s2\": 9.81",
              "\"damper\": {\"law\": \"viscous\", \"s_m\": 0.05, \"b_m\": 0.2, \"beta_deg\": 20,"
              " \"viscous_N_s_m\": -5}"),
         GD_ERR_MODEL, "damper.viscous_N_s_m", 0);
  expect(edit("\"gravity_m_s2\": 9.81",
              "\"damper\": {\"law\": \"viscous\", \"s_m\": 0.05, \"b_m\": 0.2, \"beta_deg\": 5,"
              " \"viscous_N_s_m\": 500}"),
         GD_ERR_MODEL, "model.json", "damper.beta");
  expect(edit("\"gravity_m_s2\": 9.81",
              "\"damper\": {\"law\": \"orifice\", \"s_m\": 0.05, \"b_m\": 0.2, \"beta_deg\": 20,"
              " \"piston_area_m2\": 5e-4, \"orifice_area_m2\": 2e-6, \"density_kg_m3\": 870}"),
         GD_ERR_FORMAT, "damper.discharge_coefficient: missing", 0);
  /* anthropometry and segments together */
  expect(edit("\"gravity_m_s2\": 9.81",
              "\"anthropometry\": {\"body_mass_kg\": 70, \"height_m\": 1.7}"),
         GD_ERR_FORMAT, "not both", 0);
}

/* anthropometry, prosthesis and damper sections */
static void test_sections(void) {
  gdModel m, ref;
  char err[512] = "";
  const char* a =
      "{\"anthropometry\": {\"body_mass_kg\": 75, \"height_m\": 1.75, \"sex\": \"f\","
      " \"table\": \"deleva\"}}";
  GD_CHECK(gd_model_parse_json(&m, a, strlen(a), "a.json", err, sizeof err) == GD_OK);
  gdAnthroInput in = gd_anthro_default_input;
  in.table = GD_ANTHRO_DELEVA1996;
  in.sex = GD_SEX_FEMALE;
  GD_CHECK(gd_anthro_model(&ref, &in, NULL, 0) == GD_OK);
  GD_CHECK_NEAR(m.thigh.mass, ref.thigh.mass, 0);
  GD_CHECK_NEAR(m.shank.inertia, ref.shank.inertia, 0);
  GD_CHECK(!strcmp(m.source, "deleva1996"));
  const char* bad = "{\"anthropometry\": {\"body_mass_kg\": 75, \"height_m\": 1.75, "
                    "\"table\": \"dempster\"}}";
  GD_CHECK(gd_model_parse_json(&m, bad, strlen(bad), "a.json", err, sizeof err) == GD_ERR_FORMAT);
  GD_CHECK(strstr(err, "a.json: anthropometry.table") != NULL);
  const char* nomass = "{\"anthropometry\": {\"height_m\": 1.75}}";
  GD_CHECK(gd_model_parse_json(&m, nomass, strlen(nomass), "a.json", err, sizeof err) ==
           GD_ERR_FORMAT);
  GD_CHECK(strstr(err, "anthropometry.body_mass_kg: missing") != NULL);

  const char* p =
      "{\"anthropometry\": {\"body_mass_kg\": 75, \"height_m\": 1.75},"
      " \"prosthesis\": {\"shank\": {\"mass_kg\": 1.2, \"length_m\": 0.42,"
      " \"com_from_proximal_m\": 0.15, \"inertia_about_com_kgm2\": 0.012},"
      " \"foot\": {\"mass_kg\": 0.6, \"com_below_ankle_m\": 0.04, \"inertia_about_com_kgm2\": 0.0015}},"
      " \"damper\": {\"law\": \"viscous\", \"s_m\": 0.05, \"b_m\": 0.2, \"beta_deg\": 20,"
      " \"viscous_N_s_m\": 500}}";
  GD_CHECK(gd_model_parse_json(&m, p, strlen(p), "p.json", err, sizeof err) == GD_OK);
  GD_CHECK(!strcmp(m.source, "winter2009+prosthesis"));
  GD_CHECK_NEAR(m.shank.mass, 1.8, 1e-15);
  GD_CHECK_NEAR(m.thigh.mass, 7.5, 1e-12);
  GD_CHECK(m.damper.law == GD_DAMPER_VISCOUS);
  GD_CHECK_NEAR(m.damper.beta, 20 * 3.14159265358979323846 / 180, 1e-15);
  GD_CHECK_NEAR(m.damper.viscous, 500, 0);
}

/* write -> read gives the same model */
static void same(const gdModel* a, const gdModel* b) {
  GD_CHECK(!strcmp(a->name, b->name));
  GD_CHECK(!strcmp(a->source, b->source));
  const double* x = &a->gravity;
  GD_CHECK_NEAR(a->gravity, b->gravity, 0);
  GD_CHECK(!memcmp(&a->thigh, &b->thigh, sizeof a->thigh));
  GD_CHECK(!memcmp(&a->shank, &b->shank, sizeof a->shank));
  GD_CHECK_NEAR(a->knee_min, b->knee_min, 1e-15);
  GD_CHECK_NEAR(a->knee_max, b->knee_max, 1e-15);
  GD_CHECK(a->damper.law == b->damper.law);
  GD_CHECK_NEAR(a->damper.s, b->damper.s, 0);
  GD_CHECK_NEAR(a->damper.beta, b->damper.beta, 1e-15);
  GD_CHECK_NEAR(a->damper.discharge, b->damper.discharge, 0);
  GD_CHECK_NEAR(a->d11, b->d11, 1e-15);
  GD_CHECK_NEAR(a->g1, b->g1, 1e-13);
  (void)x;
}

static void test_round_trip(void) {
  gdModel m, r;
  char err[512] = "";
  const char* path = tmp_path("model_rt.json");
  /* paper preset, a de Leva model, and an orifice damper */
  GD_CHECK(gd_model_preset(&m, "paper", err, sizeof err) == GD_OK);
  GD_CHECK(gd_model_save_json(&m, path, err, sizeof err) == GD_OK);
  GD_CHECK_MSG(gd_model_load_json(&r, path, err, sizeof err) == GD_OK, "%s", err);
  same(&m, &r);
  gdAnthroInput in = gd_anthro_default_input;
  in.table = GD_ANTHRO_DELEVA1996;
  in.thigh_length = 0.411;
  GD_CHECK(gd_anthro_model(&m, &in, err, sizeof err) == GD_OK);
  m.damper.law = GD_DAMPER_ORIFICE;
  m.damper.s = 0.04; m.damper.b = 0.18; m.damper.beta = 0.4; m.damper.piston_area = 4.9e-4;
  m.damper.orifice_area = 3.1e-6; m.damper.discharge = 0.62; m.damper.density = 870;
  m.damper.friction = 5;
  m.knee_max = 2.0;
  GD_CHECK(gd_model_finalize(&m, err, sizeof err) == GD_OK);
  GD_CHECK(gd_model_save_json(&m, path, err, sizeof err) == GD_OK);
  GD_CHECK_MSG(gd_model_load_json(&r, path, err, sizeof err) == GD_OK, "%s", err);
  same(&m, &r);
  /* no temporary file left */
  char tmp[1100];
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  FILE* f = fopen(tmp, "r");
  GD_CHECK(f == NULL);
  if (f) fclose(f);
  /* string form */
  char* s = NULL;
  GD_CHECK(gd_model_to_json(&m, &s, err, sizeof err) == GD_OK);
  GD_CHECK(s && strstr(s, "\"deleva1996+measured\"") && strstr(s, "\"derived\""));
  gd_free(s);
  /* missing file and unwritable path */
  GD_CHECK(gd_model_load_json(&r, tmp_path("no_such_model.json"), err, sizeof err) == GD_ERR_IO);
  GD_CHECK(strstr(err, "no_such_model.json") != NULL);
  GD_CHECK(gd_model_save_json(&m, "/nonexistent-dir/x.json", err, sizeof err) == GD_ERR_IO);
}

/* every allocation failure is reported and leaks nothing */
static void test_alloc_failures(void) {
  gdModel m, r;
  char err[512] = "";
  const char* path = tmp_path("model_alloc.json");
  GD_CHECK(gd_model_preset(&m, "winter75", err, sizeof err) == GD_OK);
  int ok_seen = 0;
  for (long n = 1; n < 400 && !ok_seen; n++) {
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(n);
    gdStatus s = gd_model_save_json(&m, path, err, sizeof err);
    if (s == GD_OK) ok_seen = 1;
    else GD_CHECK_MSG(s == GD_ERR_NOMEM, "fail at %ld: status %d", n, (int)s);
    GD_CHECK_EQ_INT(gdi_alloc_outstanding(), 0);
  }
  GD_CHECK(ok_seen);
  ok_seen = 0;
  for (long n = 1; n < 400 && !ok_seen; n++) {
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(n);
    gdStatus s = gd_model_load_json(&r, path, err, sizeof err);
    if (s == GD_OK) ok_seen = 1;
    else GD_CHECK_MSG(s == GD_ERR_NOMEM, "fail at %ld: status %d %s", n, (int)s, err);
    GD_CHECK_EQ_INT(gdi_alloc_outstanding(), 0);
  }
  GD_CHECK(ok_seen);
  gdi_alloc_reset_counters();
}

/* deterministic mutation fuzzing of the parser: byte flips, insertions,
   deletions and truncations of valid files never crash, always return a
   known status with a message, and leak nothing (ASan/UBSan in CI) */
static void test_mutations(void) {
  const char* seeds[2] = {good,
                          "{\"anthropometry\": {\"body_mass_kg\": 75, \"height_m\": 1.75, \"sex\": \"f\"},"
                          " \"damper\": {\"law\": \"orifice\", \"s_m\": 0.05, \"b_m\": 0.2, \"beta_deg\": 20,"
                          " \"piston_area_m2\": 5e-4, \"orifice_area_m2\": 2e-6, \"discharge_coefficient\": 0.7,"
                          " \"density_kg_m3\": 870}}"};
  static const char alphabet[] = "{}[]\",:0123456789.-+eE \n\tabcnulltruefalse_\\";
  unsigned long r = 88172645463325252UL;
  long ok = 0, bad = 0;
  gdi_alloc_reset_counters();
  for (int it = 0; it < 20000; it++) {
    char buf[2048];
    const char* seed = seeds[it % 2];
    size_t n = strlen(seed);
    memcpy(buf, seed, n);
    /* 1-4 random edits */
    r ^= r << 13, r ^= r >> 7, r ^= r << 17;
    int edits = 1 + (int)(r % 4);
    for (int e = 0; e < edits; e++) {
      r ^= r << 13, r ^= r >> 7, r ^= r << 17;
      size_t pos = n ? (size_t)(r % n) : 0;
      int kind = (int)((r >> 20) % 4);
      char ch = alphabet[(r >> 32) % (sizeof alphabet - 1)];
      if (kind == 0 && n) buf[pos] = ch;
      else if (kind == 1 && n + 1 < sizeof buf) {
        memmove(buf + pos + 1, buf + pos, n - pos);
        buf[pos] = ch;
        n++;
      } else if (kind == 2 && n) {
        memmove(buf + pos, buf + pos + 1, n - pos - 1);
        n--;
      } else {
        n = pos;
      }
    }
    gdModel m;
    char err[512] = "";
    gdStatus st = gd_model_parse_json(&m, buf, n, "fuzz.json", err, sizeof err);
    if (st == GD_OK) {
      ok++;
      GD_CHECK(gd_model_finalize(&m, NULL, 0) == GD_OK);
    } else {
      bad++;
      GD_CHECK_MSG(st == GD_ERR_FORMAT || st == GD_ERR_MODEL, "status %d: %s", (int)st, err);
      GD_CHECK_MSG(!strncmp(err, "fuzz.json", 9), "message without the file name: %s", err);
    }
  }
  GD_CHECK_EQ_INT(gdi_alloc_outstanding(), 0);
  GD_CHECK(ok > 100 && bad > 1000);
  printf("mutation fuzzing: %ld accepted, %ld rejected with a message, no leaks\n", ok, bad);
}

int main(void) {
  test_mutations();
  test_parse();
  test_bad();
  test_sections();
  test_round_trip();
  test_alloc_failures();
  return gd_test_result();
}
