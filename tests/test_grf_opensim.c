/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tests for src/io/grf_opensim.c, grf_read.c and grf_build.c: OpenSim
 * ExternalLoads + *_grf.mot, the bare .mot, the CSV layout, the wrench
 * reduction (exact moments), hostile inputs (each error names the file, the
 * element or the column), allocation failure; and the subject01 walk of
 * ../shared/data: body weight, COP under the foot's markers, contact
 * periods against the foot markers' height, xml = bare .mot. */
#include <math.h>

#include "gaitdyn/io/grf_opensim.h"
#include "core/internal.h"
#include "opensim_subject01.h"
#include "test.h"

#define G 9.80665

/* ---------------------------------------------------------- synthetic */

/* an ExternalLoads document with one ExternalForce per (name, body, fid, pid, tid) */
static const char* xml_doc(char* buf, size_t sz, const char* forces, const char* datafile) {
  snprintf(buf, sz,
           "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<OpenSimDocument Version=\"20302\">\n"
           "<ExternalLoads name=\"x\">\n<objects>\n%s</objects>\n<groups/>\n"
           "<datafile> %s </datafile>\n</ExternalLoads>\n</OpenSimDocument>\n",
           forces, datafile);
  return buf;
}

static const char* xml_force(char* buf, size_t sz, const char* name, const char* body, const char* fid,
                             const char* pid, const char* tid, const char* frame) {
  snprintf(buf, sz,
           "<ExternalForce name=\"%s\">\n<isDisabled> false </isDisabled>\n"
           "<applied_to_body> %s </applied_to_body>\n"
           "<force_expressed_in_body> %s </force_expressed_in_body>\n"
           "<point_expressed_in_body> ground </point_expressed_in_body>\n"
           "<force_identifier>%s</force_identifier>\n<point_identifier>%s</point_identifier>\n"
           "<torque_identifier>%s</torque_identifier>\n</ExternalForce>\n",
           name, body, frame, fid, pid, tid);
  return buf;
}

/* a .mot of two plates: plate A (no prefix) and plate B ("1_"), 4 rows at 100 Hz */
static const char* two_plate_mot =
    "grf\nversion=1\nnRows=4\nnColumns=19\ninDegrees=yes\nendheader\n"
    "time\tground_force_vx\tground_force_vy\tground_force_vz\tground_force_px\tground_force_py\tground_force_pz\t"
    "1_ground_force_vx\t1_ground_force_vy\t1_ground_force_vz\t1_ground_force_px\t1_ground_force_py\t1_ground_force_pz\t"
    "ground_torque_x\tground_torque_y\tground_torque_z\t1_ground_torque_x\t1_ground_torque_y\t1_ground_torque_z\n"
    "0.00\t10\t300\t5\t0.1\t0\t0.05\t0\t100\t0\t0.5\t0\t0.05\t0\t1\t0\t0\t0\t0\n"
    "0.01\t10\t300\t5\t0.1\t0\t0.05\t0\t10\t0\t0.5\t0\t0.05\t0\t1\t0\t0\t0\t0\n"
    "0.02\t0\t500\t0\t0\t0\t0\t0\t0\t0\t9\t9\t9\t2\t0\t10\t0\t0\t0\n"
    "0.03\t0\t0\t0\t7\t7\t7\t0\t0\t0\t9\t9\t9\t0\t0\t0\t0\t0\t0\n";

static gdStatus feet_from(const char* mot, const char* xml, gdGrf feet[2], char* err, size_t err_sz) {
  gdTable* t = NULL;
  gdStatus s = gd_opensim_read_mem(mot, strlen(mot), "p.mot", &t, err, err_sz);
  GD_CHECK_MSG(s == GD_OK, "%s", err);
  if (s != GD_OK) return s;
  gdExternalLoads el;
  if (xml) {
    s = gd_extloads_parse(xml, strlen(xml), "p.xml", &el, err, err_sz);
    if (s != GD_OK) {
      gd_table_free(t);
      return s;
    }
  }
  s = gd_grf_from_opensim_table(t, xml ? &el : NULL, xml ? "p.xml" : NULL, NULL, feet, err, err_sz);
  gd_table_free(t);
  return s;
}

/* two ExternalForces on one foot add up; torques fold into the COP */
static void test_reduction(void) {
  char fa[1024], fb[1024], forces[2100], doc[4096], err[512] = "";
  xml_force(fa, sizeof fa, "A", "calcn_r", "ground_force_v", "ground_force_p", "ground_torque_", "ground");
  xml_force(fb, sizeof fb, "B", "calcn_r", "1_ground_force_v", "1_ground_force_p", "1_ground_torque_", "ground");
  snprintf(forces, sizeof forces, "%s%s", fa, fb);
  gdGrf feet[2];
  gdStatus s = feet_from(two_plate_mot, xml_doc(doc, sizeof doc, forces, "p.mot"), feet, err, sizeof err);
  GD_CHECK_MSG(s == GD_OK, "%s", err);
  if (s != GD_OK) return;
  gdGrf* r = &feet[GD_GRF_RIGHT];
  GD_CHECK_EQ_INT(r->n, 4);
  GD_CHECK_EQ_INT(feet[GD_GRF_LEFT].n, 0);
  GD_CHECK_EQ_INT(feet[GD_GRF_LEFT].side, -1);
  GD_CHECK_EQ_INT(r->side, GD_GRF_RIGHT);
  GD_CHECK_EQ_INT(r->up_axis, 1);
  GD_CHECK_NEAR(r->rate_hz, 100, 1e-9);
  GD_CHECK(r->free_moment != NULL);
  GD_CHECK(strstr(r->source, "calcn_r") != NULL);
  /* row 0: 300 N at x 0.1 and 100 N at x 0.5 (both loaded): COP x 0.2; the
   * shear 10 N x and 5 N z at height 0 adds no moment about the plane */
  GD_CHECK_NEAR(r->force[1], 400, 1e-12);
  GD_CHECK_NEAR(r->force[0], 10, 1e-12);
  GD_CHECK_NEAR(r->cop[0], 0.2, 1e-12);
  GD_CHECK_NEAR(r->cop[1], 0.0, 1e-12);
  GD_CHECK_NEAR(r->cop[2], 0.05, 1e-12);
  /* free moment: 1 N·m read plus the vertical moment of the two offset
   * forces about the COP: ((P_i - COP) x F_i)_y = dz Fx - dx Fz summed */
  double fm = 1 + (0.0 * 10 - (-0.1) * 5) + (0.0 * 0 - 0.3 * 0);
  GD_CHECK_NEAR(r->free_moment[0], fm, 1e-12);
  /* row 1: plate B below 20 N is unloaded: plate A alone, point kept exactly */
  GD_CHECK_NEAR(r->force[3 + 1], 300, 1e-12);
  GD_CHECK_NEAR(r->cop[3 + 0], 0.1, 0);
  GD_CHECK_NEAR(r->free_moment[1], 1, 1e-12);
  /* row 2: 500 N up at the origin with a torque (2, 0, 10) N·m: the COP moves
   * so that COP x F = T (x = T_z / F_y, z = -T_x / F_y), no free moment */
  GD_CHECK_NEAR(r->cop[6 + 0], 10.0 / 500, 1e-15);
  GD_CHECK_NEAR(r->cop[6 + 2], -2.0 / 500, 1e-15);
  GD_CHECK_NEAR(r->free_moment[2], 0, 1e-15);
  /* row 3: nothing loaded: force 0, COP NaN, free moment 0 */
  GD_CHECK(r->force[9] == 0 && r->force[10] == 0 && r->force[11] == 0);
  GD_CHECK(isnan(r->cop[9]) && isnan(r->cop[10]) && isnan(r->cop[11]));
  GD_CHECK(r->free_moment[3] == 0);
  gd_grf_free(&feet[0]);
  gd_grf_free(&feet[1]);

  /* the bare .mot: unprefixed = right, 1_ = left */
  s = feet_from(two_plate_mot, NULL, feet, err, sizeof err);
  GD_CHECK_MSG(s == GD_OK, "%s", err);
  if (s == GD_OK) {
    GD_CHECK_EQ_INT(feet[0].side, GD_GRF_RIGHT);
    GD_CHECK_EQ_INT(feet[1].side, GD_GRF_LEFT);
    GD_CHECK_NEAR(feet[0].cop[0], 0.1, 0);
    GD_CHECK_NEAR(feet[1].cop[0], 0.5, 0);
    GD_CHECK(isnan(feet[1].cop[3])); /* 10 N: unloaded */
    GD_CHECK(strstr(feet[1].source, "calcn_l") != NULL);
  }
  gd_grf_free(&feet[0]);
  gd_grf_free(&feet[1]);
}

/* r_/l_ prefixes and the side-infixed names of newer exporters */
static void test_conventional_names(void) {
  static const char* heads[] = {"r_ground_force_v%c", "ground_force_r_v%c", "R_ground_force_v%c", NULL};
  static const char* lefts[] = {"l_ground_force_v%c", "ground_force_l_v%c", "left_ground_force_v%c", NULL};
  for (int k = 0; heads[k]; k++) {
    char mot[2048], nm[6][64], cols[1024] = "";
    for (int sd = 0; sd < 2; sd++)
      for (int a = 0; a < 3; a++) {
        snprintf(nm[3 * sd + a], sizeof nm[0], sd ? lefts[k] : heads[k], "xyz"[a]);
      }
    for (int sd = 0; sd < 2; sd++)
      for (int a = 0; a < 3; a++) {
        char p[64];
        snprintf(p, sizeof p, "%s", nm[3 * sd + a]);
        char* v = strstr(p, "_v");
        v[1] = 'p';
        size_t l = strlen(cols);
        snprintf(cols + l, sizeof cols - l, "\t%s\t%s", nm[3 * sd + a], p);
      }
    snprintf(mot, sizeof mot,
             "x\nversion=1\nendheader\ntime%s\n0\t1\t0.1\t400\t0\t3\t0.3\t2\t0.2\t50\t0\t4\t0.4\n"
             "0.01\t1\t0.1\t400\t0\t3\t0.3\t2\t0.2\t50\t0\t4\t0.4\n",
             cols);
    gdGrf feet[2];
    char err[512] = "";
    gdStatus s = feet_from(mot, NULL, feet, err, sizeof err);
    GD_CHECK_MSG(s == GD_OK, "%s: %s", heads[k], err);
    if (s != GD_OK) continue;
    GD_CHECK_NEAR(feet[0].force[1], 400, 0);
    GD_CHECK_NEAR(feet[1].force[1], 50, 0);
    GD_CHECK_NEAR(feet[0].cop[0], 0.1, 0);
    GD_CHECK_NEAR(feet[1].cop[2], 0.4, 0);
    GD_CHECK(feet[0].free_moment == NULL);
    gd_grf_free(&feet[0]);
    gd_grf_free(&feet[1]);
  }
}

/* the CSV layout: z up guessed from the forces, COP in mm, a free moment */
static void test_csv(void) {
  const char* path = gd_test_put("grf_z_up.csv",
                                 "time_s,left_grf_x_N,left_grf_y_N,left_grf_z_N,left_cop_x_mm,left_cop_y_mm,"
                                 "left_cop_z_mm,left_free_moment_Nm\n"
                                 "0.000,20,5,600,100,200,0,1.5\n"
                                 "0.002,20,5,600,110,200,0,1.5\n"
                                 "0.004,0,0,0,,,,\n");
  gdGrf feet[2];
  char err[512] = "";
  gdStatus s = gd_grf_read(path, NULL, feet, err, sizeof err);
  GD_CHECK_MSG(s == GD_OK, "%s", err);
  if (s == GD_OK) {
    GD_CHECK_EQ_INT(feet[GD_GRF_RIGHT].n, 0);
    const gdGrf* l = &feet[GD_GRF_LEFT];
    GD_CHECK_EQ_INT(l->n, 3);
    GD_CHECK_EQ_INT(l->up_axis, 2);
    GD_CHECK_NEAR(l->rate_hz, 500, 1e-9);
    GD_CHECK_NEAR(l->cop[3], 0.110, 1e-15);
    GD_CHECK_NEAR(l->cop[1], 0.200, 1e-15);
    GD_CHECK_NEAR(l->free_moment[0], 1.5, 1e-12);
    GD_CHECK(isnan(l->cop[6]) && l->free_moment[2] == 0 && l->force[8] == 0);
  }
  gd_grf_free(&feet[0]);
  gd_grf_free(&feet[1]);
  /* the metadata names the vertical: y here, though z carries more force */
  path = gd_test_put("grf_meta_up.csv",
                     "# up_axis: y\ntime_s,right_grf_x_N,right_grf_y_N,right_grf_z_N,right_cop_x_m,right_cop_y_m,"
                     "right_cop_z_m\n0,0,100,900,0.1,0,0.2\n0.01,0,100,900,0.1,0,0.2\n");
  s = gd_grf_read(path, NULL, feet, err, sizeof err);
  GD_CHECK_MSG(s == GD_OK, "%s", err);
  if (s == GD_OK) {
    GD_CHECK_EQ_INT(feet[0].up_axis, 1);
    GD_CHECK(feet[0].free_moment == NULL);
  }
  gd_grf_free(&feet[0]);
  gd_grf_free(&feet[1]);
}

/* expect status want and a message holding every part */
static void expect_err(gdStatus got, gdStatus want, const char* err, const char* part1, const char* part2,
                       const char* what) {
  GD_CHECK_MSG(got == want, "%s: status %d, expected %d (%s)", what, got, want, err);
  if (part1) GD_CHECK_MSG(strstr(err, part1) != NULL, "%s: message '%s' lacks '%s'", what, err, part1);
  if (part2) GD_CHECK_MSG(strstr(err, part2) != NULL, "%s: message '%s' lacks '%s'", what, err, part2);
}

/* read path through gd_grf_read, expecting an error; both feet empty after */
static void read_err(const char* path, gdStatus want, const char* p1, const char* p2, const char* what) {
  gdGrf feet[2];
  char err[512] = "";
  gdStatus s = gd_grf_read(path, NULL, feet, err, sizeof err);
  expect_err(s, want, err, p1, p2, what);
  GD_CHECK(feet[0].n == 0 && feet[1].n == 0 && !feet[0].force && !feet[1].force);
  if (s == GD_OK) {
    gd_grf_free(&feet[0]);
    gd_grf_free(&feet[1]);
  }
}

/* src with the first old replaced by new, into dst */
static char* replace(char* dst, size_t sz, const char* src, const char* old, const char* new_) {
  const char* p = strstr(src, old);
  if (!p) snprintf(dst, sz, "%s", src);
  else snprintf(dst, sz, "%.*s%s%s", (int)(p - src), src, new_, p + strlen(old));
  return dst;
}

static void test_hostile(void) {
  char f[1024], doc[4096];
  gd_test_put("h.mot", two_plate_mot);
  /* missing datafile: the message names the XML and the .mot */
  xml_force(f, sizeof f, "right", "calcn_r", "ground_force_v", "ground_force_p", "ground_torque_", "ground");
  read_err(gd_test_put("h_nofile.xml", xml_doc(doc, sizeof doc, f, "absent_grf.mot")), GD_ERR_IO, "h_nofile.xml:",
           "absent_grf.mot", "missing datafile");
  read_err(gd_test_put("h_nodf.xml", xml_doc(doc, sizeof doc, f, "Unassigned")), GD_ERR_FORMAT, "h_nodf.xml",
           "<datafile>", "datafile Unassigned");
  /* the good one reads */
  gdGrf feet[2];
  char err[512] = "";
  GD_CHECK_MSG(gd_grf_read(gd_test_put("h_ok.xml", xml_doc(doc, sizeof doc, f, "h.mot")), NULL, feet, err,
                           sizeof err) == GD_OK,
               "%s", err);
  gd_grf_free(&feet[0]);
  gd_grf_free(&feet[1]);
  /* a missing column: names the element (line 4) and the column */
  xml_force(f, sizeof f, "right", "calcn_r", "grf_v", "ground_force_p", "ground_torque_", "ground");
  read_err(gd_test_put("h_col.xml", xml_doc(doc, sizeof doc, f, "h.mot")), GD_ERR_FORMAT,
           "h_col.xml:5: ExternalForce 'right'", "'grf_vx'", "missing force column");
  xml_force(f, sizeof f, "right", "calcn_r", "ground_force_v", "ground_force_p", "torque_", "ground");
  read_err(gd_test_put("h_tcol.xml", xml_doc(doc, sizeof doc, f, "h.mot")), GD_ERR_FORMAT, "torque column",
           "'torque_x'", "missing torque column");
  xml_force(f, sizeof f, "right", "calcn_r", "ground_force_v", "", "", "ground");
  read_err(gd_test_put("h_nopt.xml", xml_doc(doc, sizeof doc, f, "h.mot")), GD_ERR_FORMAT, "'right'",
           "point_identifier", "no point");
  /* an unknown body, a body frame */
  xml_force(f, sizeof f, "hand", "hand_r", "ground_force_v", "ground_force_p", "", "ground");
  read_err(gd_test_put("h_body.xml", xml_doc(doc, sizeof doc, f, "h.mot")), GD_ERR_FORMAT, "ExternalForce 'hand'",
           "'hand_r' is not a foot", "unknown body");
  xml_force(f, sizeof f, "right", "calcn_r", "ground_force_v", "ground_force_p", "", "tibia_r");
  read_err(gd_test_put("h_frame.xml", xml_doc(doc, sizeof doc, f, "h.mot")), GD_ERR_UNSUPPORTED,
           "ExternalForce 'right'", "force_expressed_in_body 'tibia_r'", "body frame");
  /* a disabled force is not read; with nothing else there is no data */
  char dis[1200];
  snprintf(dis, sizeof dis, "%s", f);
  char* p = strstr(dis, "false");
  memcpy(p, "true ", 5);
  read_err(gd_test_put("h_dis.xml", xml_doc(doc, sizeof doc, dis, "h.mot")), GD_ERR_NODATA, "no enabled", NULL,
           "disabled");
  /* truncated XML, a DOCTYPE, not ExternalLoads, a missing element, an over-long value */
  xml_force(f, sizeof f, "right", "calcn_r", "ground_force_v", "ground_force_p", "ground_torque_", "ground");
  xml_doc(doc, sizeof doc, f, "h.mot");
  doc[strlen(doc) / 2] = '\0';
  read_err(gd_test_put("h_trunc.xml", doc), GD_ERR_FORMAT, "h_trunc.xml:", "XML:", "truncated xml");
  read_err(gd_test_put("h_dtd.xml", "<?xml version=\"1.0\"?><!DOCTYPE a [<!ENTITY e \"x\">]><a>&e;</a>"),
           GD_ERR_FORMAT, "h_dtd.xml:1", "DOCTYPE", "doctype");
  read_err(gd_test_put("h_other.xml", "<OpenSimDocument><Model/></OpenSimDocument>"), GD_ERR_FORMAT,
           "h_other.xml", "no <ExternalLoads>", "not external loads");
  read_err(gd_test_put("h_nobody.xml",
                       "<ExternalLoads><objects><ExternalForce name=\"q\"><force_identifier>a</force_identifier>"
                       "</ExternalForce></objects></ExternalLoads>"),
           GD_ERR_FORMAT, "'q'", "<applied_to_body>", "no body");
  char longv[300];
  memset(longv, 'a', 200);
  longv[200] = '\0';
  xml_force(f, sizeof f, "right", longv, "ground_force_v", "ground_force_p", "", "ground");
  read_err(gd_test_put("h_long.xml", xml_doc(doc, sizeof doc, f, "h.mot")), GD_ERR_FORMAT, "h_long.xml:",
           "<applied_to_body> is longer", "long value");
  read_err(gd_test_put("h_empty.xml", ""), GD_ERR_FORMAT, "h_empty.xml", "XML", "empty xml");
  /* NaN force, time going back, non-uniform time, a plate of unknown foot */
  char mot[4096];
  read_err(gd_test_put("h_nan.mot", replace(mot, sizeof mot, two_plate_mot, "0.01\t10\t", "0.01\tnan\t")),
           GD_ERR_NONFINITE, "h_nan.mot:9", "'ground_force_vx'", "NaN force");
  read_err(gd_test_put("h_back.mot", replace(mot, sizeof mot, two_plate_mot, "0.02\t0\t500", "0.00\t0\t500")),
           GD_ERR_FORMAT, "h_back.mot:10", "goes back", "time back");
  read_err(gd_test_put("h_grid.mot", replace(mot, sizeof mot, two_plate_mot, "0.02\t0\t500", "0.025\t0\t500")),
           GD_ERR_FORMAT, "h_grid.mot:10", "uniform", "non-uniform time");
  snprintf(mot, sizeof mot, "%s", two_plate_mot);
  while ((p = strstr(mot, "\t1_ground"))) p[1] = '2';
  read_err(gd_test_put("h_2.mot", mot), GD_ERR_FORMAT, "'2_ground_force_vx'", "ExternalLoads", "unknown prefix");
  /* COP NaN where loaded (CSV), a missing COP column, an unknown extension */
  read_err(gd_test_put("h_cop.csv", "time_s,right_grf_x_N,right_grf_y_N,right_grf_z_N,right_cop_x_m,right_cop_y_m,"
                                    "right_cop_z_m\n0,0,0,500,0.1,0.2,0\n0.01,0,0,500,,0.2,0\n"),
           GD_ERR_NONFINITE, "h_cop.csv:3", "'right_cop_x_m'", "COP NaN where loaded");
  read_err(gd_test_put("h_nocop.csv", "time_s,right_grf_x_N,right_grf_y_N,right_grf_z_N\n0,0,0,500\n"),
           GD_ERR_FORMAT, "h_nocop.csv", "right_cop_x_m", "missing COP column");
  read_err(gd_test_put("h.json", "{}"), GD_ERR_UNSUPPORTED, "h.json", ".xml", "extension");
  /* bad options */
  gdGrfOptions o = gd_grf_default_options;
  o.threshold_N = -1;
  GD_CHECK(gd_grf_read(gd_test_put("h2.mot", two_plate_mot), &o, feet, err, sizeof err) == GD_ERR_ARG);
}

/* every allocation failing in turn: NOMEM, nothing left allocated */
static void test_alloc_failure(void) {
  char f[1024], doc[4096];
  gd_test_put("a.mot", two_plate_mot);
  xml_force(f, sizeof f, "right", "calcn_r", "ground_force_v", "ground_force_p", "ground_torque_", "ground");
  const char* path = gd_test_put("a.xml", xml_doc(doc, sizeof doc, f, "a.mot"));
  long n;
  for (n = 1; n < 400; n++) {
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(n);
    gdGrf feet[2];
    char err[512] = "";
    gdStatus s = gd_grf_read(path, NULL, feet, err, sizeof err);
    gdi_alloc_fail_at(0);
    if (s == GD_OK) {
      gd_grf_free(&feet[0]);
      gd_grf_free(&feet[1]);
      GD_CHECK(gdi_alloc_outstanding() == 0);
      break;
    }
    GD_CHECK_MSG(s == GD_ERR_NOMEM, "fail at %ld: %d %s", n, s, err);
    GD_CHECK_MSG(gdi_alloc_outstanding() == 0, "leak when allocation %ld fails", n);
  }
  GD_CHECK(n > 5 && n < 400);
}

/* ------------------------------------------------------- subject01 walk */


/* contact periods of a foot: starts/ends (sample indices) of runs of loaded samples */
static size_t contacts(const gdGrf* g, size_t* on, size_t* off, size_t max) {
  size_t k = 0;
  for (size_t i = 0; i < g->n && k < max; i++) {
    int ld = !isnan(g->cop[3 * i]);
    int prev = i > 0 && !isnan(g->cop[3 * (i - 1)]);
    if (ld && !prev) on[k] = i;
    if (!ld && prev) off[k++] = i;
  }
  if (k < max && g->n && !isnan(g->cop[3 * (g->n - 1)])) off[k++] = g->n;
  return k;
}

/* distance in the horizontal (x, z) plane from point p to segment a-b */
static double seg_dist(const double p[3], const double a[3], const double b[3]) {
  double ux = b[0] - a[0], uz = b[2] - a[2], L2 = ux * ux + uz * uz;
  double s = L2 > 0 ? ((p[0] - a[0]) * ux + (p[2] - a[2]) * uz) / L2 : 0;
  s = s < 0 ? 0 : s > 1 ? 1 : s;
  double dx = p[0] - a[0] - s * ux, dz = p[2] - a[2] - s * uz;
  return sqrt(dx * dx + dz * dz);
}

/* marker m of the trc at row i, metres */
static int marker(const gdTable* trc, const char* m, size_t i, double out[3]) {
  for (int a = 0; a < 3; a++) {
    char nm[64];
    snprintf(nm, sizeof nm, "%s_%c_mm", m, "xyz"[a]);
    const double* v = gd_table_column(trc, nm);
    if (!v) return 0;
    out[a] = v[i] / 1000;
  }
  return 1;
}

static void test_subject01(void) {
  char err[512] = "";
  gdGrf feet[2], bare[2];
  gdStatus s = gd_grf_read(gd_test_path(S01 "subject01_walk1_grf.xml"), NULL, feet, err, sizeof err);
  GD_CHECK_MSG(s == GD_OK, "%s", err);
  if (s != GD_OK) return;
  s = gd_grf_read(gd_test_path(S01 "subject01_walk1_grf.mot"), NULL, bare, err, sizeof err);
  GD_CHECK_MSG(s == GD_OK, "%s", err);
  double mass = s01_mass(), bw = mass * G;
  GD_CHECK_NEAR(mass, 72.6, 1e-9);
  printf("subject01: %.1f kg, body weight %.1f N\n", mass, bw);
  for (int sd = 0; sd < 2 && s == GD_OK; sd++) {
    const gdGrf *g = &feet[sd], *b = &bare[sd];
    GD_CHECK_EQ_INT(g->side, sd);
    GD_CHECK_EQ_INT(g->n, 1501);
    GD_CHECK_NEAR(g->rate_hz, 600, 1e-6);
    GD_CHECK_NEAR(g->t0, 0, 0);
    GD_CHECK_EQ_INT(g->up_axis, 1);
    GD_CHECK(strstr(g->source, sd ? "calcn_l" : "calcn_r") != NULL);
    /* the XML and the bare .mot give the same series */
    GD_CHECK(b->n == g->n && b->side == g->side && b->up_axis == g->up_axis && b->rate_hz == g->rate_hz);
    int same = b->n == g->n && g->free_moment && b->free_moment;
    for (size_t i = 0; same && i < g->n; i++) {
      same &= g->free_moment[i] == b->free_moment[i];
      for (int a = 0; a < 3; a++)
        same &= g->force[3 * i + a] == b->force[3 * i + a] &&
                (g->cop[3 * i + a] == b->cop[3 * i + a] || (isnan(g->cop[3 * i + a]) && isnan(b->cop[3 * i + a])));
    }
    GD_CHECK_MSG(same, "foot %d: xml and bare .mot differ", sd);
  }
  /* the reduction keeps the moment of each foot's wrench about the origin:
   * P x F + T of the file's columns = COP x F + free moment (vertical) */
  gdTable* raw = NULL;
  GD_CHECK(gd_opensim_read(gd_test_path(S01 "subject01_walk1_grf.mot"), &raw, err, sizeof err) == GD_OK);
  double worst = 0, fold_max = 0;
  for (int sd = 0; raw && sd < 2; sd++) {
    const char* pre = sd ? "1_" : "";
    const double *c[9];
    static const char* const stems[3] = {"ground_force_v", "ground_force_p", "ground_torque_"};
    for (int k = 0; k < 9; k++) {
      char nm[64];
      snprintf(nm, sizeof nm, "%s%s%c", pre, stems[k / 3], "xyz"[k % 3]);
      c[k] = gd_table_column(raw, nm);
    }
    const gdGrf* g = &feet[sd];
    for (size_t i = 0; i < g->n; i++) {
      if (isnan(g->cop[3 * i])) continue;
      double F[3] = {c[0][i], c[1][i], c[2][i]}, P[3] = {c[3][i], c[4][i], c[5][i]};
      double M[3] = {P[1] * F[2] - P[2] * F[1] + c[6][i], P[2] * F[0] - P[0] * F[2] + c[7][i],
                     P[0] * F[1] - P[1] * F[0] + c[8][i]};
      const double* q = &g->cop[3 * i];
      double N[3] = {q[1] * F[2] - q[2] * F[1], q[2] * F[0] - q[0] * F[2] + g->free_moment[i],
                     q[0] * F[1] - q[1] * F[0]};
      for (int a = 0; a < 3; a++) {
        GD_CHECK(g->force[3 * i + a] == F[a]);
        double d = fabs(M[a] - N[a]);
        if (d > worst) worst = d;
      }
      double dx = q[0] - P[0], dz = q[2] - P[2];
      if (F[1] > 100 && hypot(dx, dz) > fold_max) fold_max = hypot(dx, dz);
      GD_CHECK(q[1] == P[1]);
    }
  }
  gd_table_free(raw);
  printf("subject01: wrench moment kept to %.2g N·m; horizontal torques moved the COP by at most %.1f mm above 100 N\n", worst,
         fold_max * 1000);
  GD_CHECK(worst < 1e-9);
  GD_CHECK(fold_max < 0.02);

  /* body weight: over one whole stride (right contact to right contact) the
   * mean vertical force of both feet is the body weight (the COM starts and
   * ends at the same height and vertical speed) */
  size_t on[2][8], off[2][8], nc[2];
  for (int sd = 0; sd < 2; sd++) nc[sd] = contacts(&feet[sd], on[sd], off[sd], 8);
  GD_CHECK_EQ_INT(nc[0], 3);
  GD_CHECK_EQ_INT(nc[1], 3);
  for (int sd = 0; sd < 2; sd++)
    for (size_t k = 0; k < nc[sd]; k++)
      printf("subject01 %s contact %zu: %.3f-%.3f s\n", sd ? "left" : "right", k, on[sd][k] / 600.0,
             off[sd][k] / 600.0);
  if (nc[0] == 3 && nc[1] == 3) {
    /* the contact times of the data set's description (> 20 N): within a sample */
    GD_CHECK_NEAR(off[0][0] / 600.0, 0.165, 2.0 / 600);
    GD_CHECK_NEAR(on[0][1] / 600.0, 0.618, 2.0 / 600);
    GD_CHECK_NEAR(off[0][1] / 600.0, 1.410, 2.0 / 600);
    GD_CHECK_NEAR(on[0][2] / 600.0, 1.853, 2.0 / 600);
    GD_CHECK_NEAR(off[1][0] / 600.0, 0.788, 2.0 / 600);
    GD_CHECK_NEAR(on[1][1] / 600.0, 1.247, 2.0 / 600);
    GD_CHECK_NEAR(off[1][1] / 600.0, 2.018, 2.0 / 600);
    GD_CHECK_NEAR(on[1][2] / 600.0, 2.460, 2.0 / 600);
    double sum = 0;
    size_t a = on[0][1], z = on[0][2];
    for (size_t i = a; i < z; i++) sum += feet[0].force[3 * i + 1] + feet[1].force[3 * i + 1];
    double mean = sum / (double)(z - a);
    printf("subject01: stride %.3f-%.3f s: mean vertical force %.1f N = %.3f body weight\n", a / 600.0,
           z / 600.0, mean, mean / bw);
    GD_CHECK_NEAR(mean / bw, 1.0, 0.03);
    /* single support: one foot carries the body, vertical force within 0.7-1.3 BW
     * (the two humps and the valley), its mean within 10 % */
    for (int sd = 0; sd < 2; sd++) {
      const gdGrf *g = &feet[sd], *o = &feet[1 - sd];
      double lo = 1e9, hi = 0, acc = 0;
      size_t cnt = 0;
      for (size_t i = 0; i < g->n; i++)
        if (!isnan(g->cop[3 * i]) && isnan(o->cop[3 * i])) {
          double fy = g->force[3 * i + 1] / bw;
          lo = fy < lo ? fy : lo;
          hi = fy > hi ? fy : hi;
          acc += fy;
          cnt++;
        }
      printf("subject01 %s single support: %zu samples, vertical force %.2f-%.2f BW, mean %.3f BW\n",
             sd ? "left" : "right", cnt, lo, hi, acc / (double)cnt);
      GD_CHECK(cnt > 300);
      GD_CHECK(lo > 0.7 && hi < 1.3);
      GD_CHECK_NEAR(acc / (double)cnt, 1.0, 0.1);
    }
  }

  /* the foot markers: the COP lies along the heel-toe line of its own foot
   * while the foot carries weight, and the foot is low in contact, high in swing */
  gdTable* trc = NULL;
  s = gd_trc_read(gd_test_path(S01 "subject01_walk1.trc"), &trc, err, sizeof err);
  GD_CHECK_MSG(s == GD_OK, "%s", err);
  const double* tt = trc ? gd_table_column(trc, "time_s") : NULL;
  for (int sd = 0; tt && sd < 2; sd++) {
    const char* heel = sd ? "L.Heel" : "R.Heel";
    const char* toe = sd ? "L.Toe.Tip" : "R.Toe.Tip";
    const char* oheel = sd ? "R.Heel" : "L.Heel";
    const char* otoe = sd ? "R.Toe.Tip" : "L.Toe.Tip";
    const gdGrf* g = &feet[sd];
    double dmax = 0, own_sum = 0, other_min = 1e9, h_st[2] = {0, 0}, h_sw[2] = {0, 0};
    size_t nst = 0, nsw = 0;
    for (size_t r = 0; r < trc->nrows; r++) {
      long i = lround((tt[r] - g->t0) * g->rate_hz);
      if (i < 0 || (size_t)i >= g->n) continue;
      double hl[3], tp[3], oh[3], ot[3];
      if (!marker(trc, heel, r, hl) || !marker(trc, toe, r, tp) || !marker(trc, oheel, r, oh) ||
          !marker(trc, otoe, r, ot))
        continue;
      if (isnan(g->cop[3 * i])) {
        h_sw[0] += hl[1];
        h_sw[1] += tp[1];
        nsw++;
        continue;
      }
      h_st[0] += hl[1];
      h_st[1] += tp[1];
      nst++;
      if (g->force[3 * i + 1] < 0.2 * bw) continue; /* the COP of a light touch is noisy */
      double d = seg_dist(&g->cop[3 * i], hl, tp), od = seg_dist(&g->cop[3 * i], oh, ot);
      dmax = d > dmax ? d : dmax;
      own_sum += d;
      other_min = od < other_min ? od : other_min;
    }
    for (int k = 0; k < 2; k++) {
      h_st[k] /= (double)nst;
      h_sw[k] /= (double)nsw;
    }
    printf("subject01 %s: COP to own heel-toe line max %.1f mm; to the other foot's min %.1f mm; mean heel/toe "
           "height %.1f/%.1f mm in contact, %.1f/%.1f mm in swing (%zu/%zu frames)\n",
           sd ? "left" : "right", dmax * 1000, other_min * 1000, h_st[0] * 1000, h_st[1] * 1000, h_sw[0] * 1000,
           h_sw[1] * 1000, nst, nsw);
    (void)own_sum;
    GD_CHECK(dmax < 0.05);
    GD_CHECK(other_min > dmax);
    GD_CHECK(h_sw[0] > h_st[0] + 0.02);
  }
  gd_table_free(trc);
  for (int sd = 0; sd < 2; sd++) {
    gd_grf_free(&feet[sd]);
    gd_grf_free(&bare[sd]);
  }
}

int main(void) {
  test_reduction();
  test_conventional_names();
  test_csv();
  test_hostile();
  test_alloc_failure();
  if (gd_test_data()) test_subject01();
  else printf("SKIP subject01: ../shared/data not found\n");
  return gd_test_result();
}
