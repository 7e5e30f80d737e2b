/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests for src/app/analyze_kinetics.c: stance from the forces merged with
 * the other events, the clean-stride rule, and the main job end to end on
 * the real treadmill trial (GTK subject 7) and the overground C3D trial
 * with two plates (gait-pig). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/analyze_kinetics.h"
#include "gaitdyn/app/analyze.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/gaitdyn.h"
#include "gaitdyn/io/io.h"
#include "core/internal.h"
#include "test.h"

/* a right foot's vertical force at 1 kHz: 600 N during [on[k], off[k]) */
static void make_grf(gdGrf* g, const double* on, const double* off, int nrun, double dur) {
  memset(g, 0, sizeof *g);
  g->rate_hz = 1000.0;
  g->n = (size_t)(dur * g->rate_hz) + 1;
  g->up_axis = 1;
  g->side = 0;
  g->force = calloc(3 * g->n, sizeof(double));
  g->cop = calloc(3 * g->n, sizeof(double));
  for (size_t i = 0; i < g->n; i++) {
    double t = (double)i / g->rate_hz;
    for (int k = 0; k < nrun; k++)
      if (t >= on[k] && t < off[k]) g->force[3 * i + 1] = 600.0;
  }
}

/* force onsets replace the given heel strikes near them; knocks under 50 ms
 * are not steps; a 10 ms drop inside a stance does not split it; strides
 * whose stance no plate measured say so */
static void test_events_from_forces(void) {
  gdiKinInput in;
  memset(&in, 0, sizeof in);
  in.grf[1].side = -1;
  in.have_grf = 1;
  /* stances on the plate at 1.00-1.60 s (with a 10 ms drop at 1.30 s) and
   * 3.20-3.80 s, a 30 ms knock at 2.50 s */
  const double on[4] = {1.0, 1.31, 2.5, 3.2}, off[4] = {1.30, 1.6, 2.53, 3.8};
  make_grf(&in.grf[0], on, off, 4, 5.0);
  /* the kinematics' events: heel strikes 40 ms late, one stride off the plates */
  const double hs[4] = {1.04, 2.14, 3.24, 4.34}, to[4] = {1.62, 2.72, 3.82, 4.92};
  gdiKinLeg L;
  char err[512] = "";
  GD_CHECK_MSG(gdi_kin_leg(&L, &in, 1, 70.0, 6.0, hs, 4, to, 4, err, sizeof err) == GD_OK, "%s", err);
  GD_CHECK(!L.present);
  GD_CHECK_EQ_INT(L.nhs, 4);
  GD_CHECK_EQ_INT(L.nto, 4);
  GD_CHECK_NEAR(L.hs[0], 1.0, 1.5e-3); /* the force onset, not the kinematic 1.04 */
  GD_CHECK_NEAR(L.hs[1], 2.14, 1e-12); /* off the plates: as given */
  GD_CHECK_NEAR(L.hs[2], 3.2, 1.5e-3);
  GD_CHECK_NEAR(L.to[0], 1.6, 1.5e-3); /* one stance: the 10 ms drop is closed */
  GD_CHECK_NEAR(L.to[2], 3.8, 1.5e-3);
  GD_CHECK_EQ_INT(L.nstride, 3);
  GD_CHECK(!L.stride[0].clean && strstr(L.stride[0].why, "no markers"));
  GD_CHECK(!L.stride[1].clean && strstr(L.stride[1].why, "off the force plates"));
  GD_CHECK_EQ_INT(L.nclean, 0);
  gdi_kin_leg_free(&L);
  /* the left leg has no force: its events stay as given */
  GD_CHECK(gdi_kin_leg(&L, &in, 0, 70.0, 6.0, hs, 4, to, 4, err, sizeof err) == GD_OK);
  GD_CHECK_EQ_INT(L.nhs, 4);
  GD_CHECK_NEAR(L.hs[0], 1.04, 1e-12);
  gdi_kin_leg_free(&L);
  gdi_kin_input_free(&in);
}

/* a column of a CSV written by the main job */
static double* csv_column(const char* path, const char* name, size_t* n) {
  gdCsvOptions o = gd_csv_default_options;
  o.allow_nonfinite = 1;
  o.empty = GD_CSV_EMPTY_NAN;
  gdTable* t = NULL;
  char err[512];
  if (gd_csv_read(path, &o, &t, err, sizeof err) != GD_OK) return NULL;
  const double* c = gd_table_column(t, name);
  double* r = c ? malloc(t->nrows * sizeof *r) : NULL;
  if (r) memcpy(r, c, t->nrows * sizeof *r), *n = t->nrows;
  gd_table_free(t);
  return r;
}

static double correlation(const double* a, const double* b, size_t n) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  size_t k = 0;
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(a[i]) || !isfinite(b[i])) continue;
    sa += a[i], sb += b[i], saa += a[i] * a[i], sbb += b[i] * b[i], sab += a[i] * b[i], k++;
  }
  double ma = sa / k, mb = sb / k;
  return (sab / k - ma * mb) / sqrt((saa / k - ma * ma) * (sbb / k - mb * mb));
}

/* the treadmill trial: one plate under the right foot throughout, so every
 * stride is clean; heel strikes where the force rises; the moments in
 * kinetics.csv follow the leg2d reference */
static void test_gtk(void) {
  gdModel m;
  char err[2048] = "";
  GD_CHECK_EQ_INT(gd_model_preset(&m, "winter75", err, sizeof err), GD_OK);
  const char* in = gd_test_path("gtk-leg2d-treadmill-subject7/rawdata.txt");
  char out[4096];
  snprintf(out, sizeof out, "%s/ak_gtk", GD_TEST_TMPDIR);
  gdAnalyzeSettings s = gd_analyze_default_settings;
  s.body_mass_kg = 67.2;
  gdAnalyzeSummary sum;
  GD_CHECK_MSG(gd_analyze(&m, &in, 1, out, &s, &sum, err, sizeof err) == GD_OK, "%s", err);
  GD_CHECK_EQ_INT(sum.n_kinetics, 1);
  GD_CHECK_EQ_INT(sum.n_clean_strides[1], 2);
  GD_CHECK_EQ_INT(sum.n_strides[1], 2);
  /* heel strikes of PROVENANCE.md (FP2.ForY > 20 N): 7.21, 8.41, 9.60 s */
  char path[4200];
  snprintf(path, sizeof path, "%s/strides.csv", out);
  FILE* f = fopen(path, "r");
  char line[512];
  double hs[4];
  int ns = 0;
  while (f && fgets(line, sizeof line, f))
    if (!strncmp(line, "right,", 6) && ns < 4) hs[ns++] = atof(line + 6);
  if (f) fclose(f);
  GD_CHECK_EQ_INT(ns, 2);
  if (ns == 2) {
    GD_CHECK_NEAR(hs[0], 7.21, 0.01);
    GD_CHECK_NEAR(hs[1], 8.41, 0.01);
  }
  snprintf(path, sizeof path, "%s/kinetics.csv", out);
  size_t nk = 0, nr = 0;
  double* knee = csv_column(path, "right_knee_flexion_moment_Nm_per_kg", &nk);
  double* ankle = csv_column(path, "right_ankle_plantarflexion_moment_Nm_per_kg", &nk);
  const char* ref = gd_test_path("gtk-leg2d-treadmill-subject7/refresults.csv");
  double* kref = csv_column(ref, "knee_moment_Nm_per_kg", &nr);
  double* aref = csv_column(ref, "ankle_moment_Nm_per_kg", &nr);
  GD_CHECK(knee && ankle && kref && aref && nk == nr);
  if (knee && ankle && kref && aref && nk == nr) {
    double rk = correlation(knee, kref, nk), ra = correlation(ankle, aref, nk);
    printf("GTK through analyze: knee r %.3f, ankle r %.3f against leg2d\n", rk, ra);
    GD_CHECK(rk > 0.95 && ra > 0.95);
  }
  free(knee), free(ankle), free(kref), free(aref);
}

/* the overground trial: two plates, one contact of each foot; the other
 * strides are off the plates and said to be */
static void test_gait_pig(void) {
  gdModel m;
  char err[2048] = "";
  GD_CHECK_EQ_INT(gd_model_preset(&m, "winter75", err, sizeof err), GD_OK);
  const char* in = gd_test_path("c3d-org-samples/sample_03/gait-pig.c3d");
  char out[4096];
  snprintf(out, sizeof out, "%s/ak_pig", GD_TEST_TMPDIR);
  gdAnalyzeSummary sum;
  GD_CHECK_MSG(gd_analyze(&m, &in, 1, out, NULL, &sum, err, sizeof err) == GD_OK, "%s", err);
  char path[4200];
  snprintf(path, sizeof path, "%s/summary.json", out);
  FILE* f = fopen(path, "rb");
  char* js = calloc(1, 1 << 20);
  size_t len = f && js ? fread(js, 1, (1 << 20) - 1, f) : 0;
  if (f) fclose(f);
  GD_CHECK(len > 0);
  /* both plates' contacts used, each for the foot the EVENT group puts there
   * (left foot strike 0.57 s on plate 1, right 1.036 s on plate 2) */
  GD_CHECK(js && strstr(js, "\"source\":\t\"2 force platforms of the C3D file\""));
  GD_CHECK(js && strstr(js, "stance off the force plates"));
  printf("gait-pig: clean strides left %d, right %d\n", sum.n_clean_strides[0], sum.n_clean_strides[1]);
  free(js);
}

int main(void) {
  test_events_from_forces();
  GD_REQUIRE_DATA();
  test_gtk();
  test_gait_pig();
  return gd_test_result();
}
