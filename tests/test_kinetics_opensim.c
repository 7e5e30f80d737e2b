/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The three-segment kinetics (kinetics.h) on OpenSim's gait2354 subject01
 * walk1: markers of subject01_walk1.trc (knee and ankle centres rebuilt from
 * the static trial's epicondyle and malleolus markers in the thigh and shank
 * clusters), ground reaction forces from subject01_walk1_grf.xml through
 * gd_grf_read, against OpenSim's inverse dynamics
 * (OutputReference/ResultsInverseDynamics/inverse_dynamics.sto, 0.40-1.60 s).
 *
 * Signs (gait2354, subject01_simbody.osim): hip_flexion, knee_angle and
 * ankle_angle are rotations about the parent's +z (to the subject's right;
 * the ankle axis is oblique, z component 0.979). +z turns a segment's
 * downward axis forward, so hip_flexion + is flexion, knee_angle + is
 * extension (range -120..10 deg: negative in flexion), ankle_angle + is
 * dorsiflexion (the toes rise). The ID moments are generalised forces in
 * the same senses, hence
 *   hip flexion moment         = + hip_flexion_x_moment
 *   knee flexion moment        = - knee_angle_x_moment
 *   ankle plantarflexion moment = - ankle_angle_x_moment
 * (docs/conventions.md §5, §9). Per leg and per stance or swing inside the
 * ID window: correlation, RMS difference in N·m and as % of the reference's
 * range over the window. The knee centre is carried by the shank cluster
 * (the thigh cluster's soft-tissue motion in terminal stance moves it by a
 * few cm: the left knee's stance r drops from 0.97 to 0.94; printed too). */
#include <math.h>

#include "gaitdyn/io/grf_read.h"
#include "gaitdyn/trial/kinetics.h"
#include "gaitdyn/trial/markers.h"
#include "opensim_subject01.h"
#include "test.h"


/* add virtual marker <S>.<name>: the midpoint of <S>.<joint>.Lat and .Med of
 * the static trial, carried by the <S>.<seg>.Upper/Front/Rear cluster (CAST) */
static int centre(gdTable* walk, const gdTable* stat, const char* S, const char* name, const char* joint,
                  const char* seg) {
  char nm[32], lat[32], med[32], cl[3][32], err[256] = "";
  static const char* const POS[3] = {"Upper", "Front", "Rear"};
  snprintf(nm, 32, "%s.%s", S, name);
  snprintf(lat, 32, "%s.%s.Lat", S, joint), snprintf(med, 32, "%s.%s.Med", S, joint);
  for (int k = 0; k < 3; k++) snprintf(cl[k], 32, "%s.%s.%s", S, seg, POS[k]);
  const char* targets[2] = {lat, med};
  const char* cluster[3] = {cl[0], cl[1], cl[2]};
  gdStatus s = gd_markers_add_virtual(walk, stat, nm, targets, 2, cluster, err, sizeof err);
  GD_CHECK_MSG(s == GD_OK, "%s", err);
  return s == GD_OK;
}

/* knee and ankle centres of one side: <S>.KJC and <S>.AJC carried by the
 * shank cluster, <S>.KJC.thigh by the thigh cluster */
static int add_centres(gdTable* walk, const gdTable* stat, int side) {
  const char* S = side ? "L" : "R";
  return centre(walk, stat, S, "KJC", "Knee", "Shank") && centre(walk, stat, S, "KJC.thigh", "Knee", "Thigh") &&
         centre(walk, stat, S, "AJC", "Ankle", "Shank");
}

/* correlation and RMS difference of a[i], b[i] over i in [i0, i1) where both are finite */
static size_t compare(const double* a, const double* b, size_t i0, size_t i1, double* r, double* rms) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0, sd = 0;
  size_t n = 0;
  for (size_t i = i0; i < i1; i++) {
    if (!isfinite(a[i]) || !isfinite(b[i])) continue;
    sa += a[i], sb += b[i], saa += a[i] * a[i], sbb += b[i] * b[i], sab += a[i] * b[i];
    sd += (a[i] - b[i]) * (a[i] - b[i]);
    n++;
  }
  if (n < 3) {
    *r = *rms = NAN;
    return n;
  }
  double va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  *r = (sab - sa * sb / n) / sqrt(va * vb);
  *rms = sqrt(sd / n);
  return n;
}

static const char* const JNAME[GD_NE_NJOINT] = {"ankle", "knee", "hip"};

typedef struct Phase {
  size_t i0, i1; /* reference rows [i0, i1) */
  int stance;
} Phase;

/* worst figures over the phases of both legs */
typedef struct Worst {
  double stance_r[GD_NE_NJOINT], swing_r[GD_NE_NJOINT], swing_rms[GD_NE_NJOINT], window_r[GD_NE_NJOINT];
} Worst;

/* one leg: the kinetics against the ID reference, printed; the worst figures into w */
static void leg(const gdTable* walk, const char* kn, const char* an, const gdTable* id, const gdGrf* foot, int side,
                double mass, double force_cutoff, const char* label, Worst* w) {
  char err[512] = "";
  gdKineticsSettings ks = gd_kinetics_default_settings;
  ks.markers.side = side ? GD_MARKERS_LEFT : GD_MARKERS_RIGHT;
  ks.markers.knee = kn;
  ks.markers.ankle = an;
  ks.body_mass = mass;
  ks.force_cutoff_hz = force_cutoff;
  gdKinetics k;
  gdStatus s = gd_kinetics_compute(&k, walk, foot, &ks, err, sizeof err);
  GD_CHECK_MSG(s == GD_OK, "%s", err);
  if (s != GD_OK) {
    gd_kinetics_free(&k);
    return;
  }
  /* the reference, signs mapped to ours (header comment) */
  const char c = side ? 'l' : 'r';
  char nm[3][64];
  snprintf(nm[GD_HIP_FLEXION], 64, "hip_flexion_%c_moment", c);
  snprintf(nm[GD_KNEE_FLEXION], 64, "knee_angle_%c_moment", c);
  snprintf(nm[GD_ANKLE_PLANTARFLEXION], 64, "ankle_angle_%c_moment", c);
  static const double SIGN[GD_NE_NJOINT] = {-1, -1, +1}; /* ankle, knee, hip */
  const double* tref = gd_table_column(id, "time");
  size_t m = id->nrows;
  double* ref[GD_NE_NJOINT];
  double* ours[GD_NE_NJOINT];
  int* contact = malloc(m * sizeof *contact);
  for (int j = 0; j < GD_NE_NJOINT; j++) {
    const double* v = gd_table_column(id, nm[j]);
    GD_CHECK_MSG(v != NULL, "%s not in the reference", nm[j]);
    ref[j] = malloc(m * sizeof(double));
    ours[j] = malloc(m * sizeof(double));
    for (size_t i = 0; i < m; i++) {
      ref[j][i] = v ? SIGN[j] * v[i] : NAN;
      ours[j][i] = NAN;
    }
  }
  for (size_t i = 0; i < m; i++) {
    contact[i] = -1;
    for (size_t f = 0; f < k.n; f++)
      if (fabs(k.time[f] - tref[i]) < 1e-3) {
        for (int j = 0; j < GD_NE_NJOINT; j++) ours[j][i] = k.moment_Nm[j][f];
        contact[i] = k.contact[f];
      }
  }
  /* phases: runs of equal contact inside the window */
  Phase ph[16];
  size_t np = 0;
  for (size_t i = 0; i < m && np < 16;) {
    size_t e = i;
    while (e < m && contact[e] == contact[i]) e++;
    if (contact[i] >= 0 && e - i >= 5) ph[np++] = (Phase){i, e, contact[i]};
    i = e;
  }
  for (int j = 0; j < GD_NE_NJOINT; j++) {
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < m; i++)
      if (isfinite(ref[j][i])) lo = fmin(lo, ref[j][i]), hi = fmax(hi, ref[j][i]);
    double r, rms;
    compare(ours[j], ref[j], 0, m, &r, &rms);
    w->window_r[j] = isfinite(r) ? fmin(w->window_r[j], r) : -2;
    printf("subject01 %s %-5s (%s): whole window r %.3f, RMS %.1f N·m = %.1f %% of range %.1f N·m\n",
           side ? "left " : "right", JNAME[j], label, r, rms, 100 * rms / (hi - lo), hi - lo);
    for (size_t p = 0; p < np; p++) {
      size_t n = compare(ours[j], ref[j], ph[p].i0, ph[p].i1, &r, &rms);
      printf("    %-6s %.3f-%.3f s (%zu frames): r %.3f, RMS %.1f N·m = %.1f %% of range\n",
             ph[p].stance ? "stance" : "swing", tref[ph[p].i0], tref[ph[p].i1 - 1], n, r, rms,
             100 * rms / (hi - lo));
      double* wr = ph[p].stance ? w->stance_r : w->swing_r;
      wr[j] = isfinite(r) ? fmin(wr[j], r) : -2;
      if (!ph[p].stance) w->swing_rms[j] = fmax(w->swing_rms[j], isfinite(rms) ? rms : INFINITY);
    }
  }
  for (int j = 0; j < GD_NE_NJOINT; j++) {
    free(ref[j]);
    free(ours[j]);
  }
  free(contact);
  gd_kinetics_free(&k);
}

int main(void) {
  GD_REQUIRE_DATA();
  char err[512] = "";
  gdTable *walk = NULL, *stat = NULL, *id = NULL;
  GD_CHECK_MSG(gd_trc_read(gd_test_path(S01 "subject01_walk1.trc"), &walk, err, sizeof err) == GD_OK, "%s", err);
  GD_CHECK_MSG(gd_trc_read(gd_test_path(S01 "subject01_static.trc"), &stat, err, sizeof err) == GD_OK, "%s", err);
  GD_CHECK_MSG(gd_opensim_read(gd_test_path(S01 "OutputReference/ResultsInverseDynamics/inverse_dynamics.sto"), &id,
                               err, sizeof err) == GD_OK,
               "%s", err);
  gdGrf feet[2];
  GD_CHECK_MSG(gd_grf_read(gd_test_path(S01 "subject01_walk1_grf.xml"), NULL, feet, err, sizeof err) == GD_OK, "%s",
               err);
  double mass = s01_mass();
  if (walk && stat && id && feet[0].n && feet[1].n && add_centres(walk, stat, 0) && add_centres(walk, stat, 1)) {
    static const char* const KN[2][2] = {{"R.KJC", "R.KJC.thigh"}, {"L.KJC", "L.KJC.thigh"}};
    static const char* const AN[2] = {"R.AJC", "L.AJC"};
    /* 0: the library's defaults (forces low-passed at the markers' 6 Hz), knee
     * centre carried by the shank cluster; 1: forces unfiltered (as OpenSim's
     * ID took them); 2: knee centre carried by the thigh cluster */
    static const char* const LABEL[3] = {"forces at 6 Hz, knee from the shank cluster",
                                         "forces unfiltered, knee from the shank cluster",
                                         "forces at 6 Hz, knee from the thigh cluster"};
    for (int pass = 0; pass < 3; pass++) {
      Worst w;
      for (int j = 0; j < GD_NE_NJOINT; j++) w.stance_r[j] = w.swing_r[j] = w.window_r[j] = 1, w.swing_rms[j] = 0;
      for (int side = 0; side < 2; side++)
        leg(walk, KN[side][pass == 2], AN[side], id, &feet[side], side, mass, pass == 1 ? 0 : -1, LABEL[pass], &w);
      printf("subject01 (%s): worst r in stance: ankle %.3f knee %.3f hip %.3f; in swing: ankle %.3f knee %.3f "
             "hip %.3f (RMS at most %.1f, %.1f, %.1f N·m)\n",
             LABEL[pass], w.stance_r[0], w.stance_r[1], w.stance_r[2], w.swing_r[0], w.swing_r[1], w.swing_r[2],
             w.swing_rms[0], w.swing_rms[1], w.swing_rms[2]);
      if (pass) continue;
      /* issue 13's goal: knee and ankle correlation >= 0.95 in every stance */
      GD_CHECK_MSG(w.stance_r[GD_KNEE_FLEXION] >= 0.95, "knee stance r %.3f", w.stance_r[GD_KNEE_FLEXION]);
      GD_CHECK_MSG(w.stance_r[GD_ANKLE_PLANTARFLEXION] >= 0.95, "ankle stance r %.3f",
                   w.stance_r[GD_ANKLE_PLANTARFLEXION]);
      /* swing: small moments, within a few N·m of OpenSim's */
      GD_CHECK(w.swing_rms[GD_KNEE_FLEXION] < 5 && w.swing_rms[GD_ANKLE_PLANTARFLEXION] < 5);
      /* the hip has no goal here (the pelvis is not tracked, the hip centre is
       * Harrington's, not the scaled model's): sign and shape only */
      GD_CHECK(w.window_r[GD_HIP_FLEXION] > 0.7);
    }
  }
  gd_grf_free(&feet[0]);
  gd_grf_free(&feet[1]);
  gd_table_free(walk);
  gd_table_free(stat);
  gd_table_free(id);
  return gd_test_result();
}
