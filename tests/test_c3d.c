/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_c3d: the C3D reader on the c3d.org sample files (every file reads;
 * header values as in PROVENANCE.md; the six Eb015 encodings agree; the
 * gait-pig EVENT and ANALYSIS ground truth; TYPE-2 vs TYPE-4 force plates)
 * and on malformed copies (truncated, corrupted pointers, absurd counts),
 * which must give GD_ERR_FORMAT with a message and never crash. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/io/c3d.h"
#include "core/internal.h"
#include "test.h"
#include "c3d_build.h"

#define S "c3d-org-samples/"

static unsigned char* slurp(const char* path, size_t* n) {
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long sz = ftell(f);
  fseek(f, 0, SEEK_SET);
  unsigned char* b = malloc((size_t)sz);
  if (b && fread(b, 1, (size_t)sz, f) != (size_t)sz) {
    free(b);
    b = NULL;
  }
  fclose(f);
  *n = (size_t)sz;
  return b;
}

static gdC3d* open_ok(const char* rel) {
  gdC3d* c = NULL;
  char err[512] = "";
  gdStatus s = gd_c3d_open(&c, gd_test_path(rel), err, sizeof err);
  GD_CHECK_MSG(s == GD_OK && c, "%s: %s (%s)", rel, gd_status_str(s), err);
  return s == GD_OK ? c : NULL;
}

/* every sample file reads, with the header values of PROVENANCE.md */
static void test_headers(void) {
  static const struct {
    const char* file;
    int proc, is_float, points;
    double rate;
    long first, last;
    double arate;
    int plates, type0;
  } t[] = {
      {S "sample_01/Eb015pi.c3d", 84, 0, 26, 50, 1, 450, 200, 2, 2},
      {S "sample_01/Eb015pr.c3d", 84, 1, 26, 50, 1, 450, 200, 2, 2},
      {S "sample_01/Eb015si.c3d", 86, 0, 26, 50, 1, 450, 200, 2, 2},
      {S "sample_01/Eb015sr.c3d", 86, 1, 26, 50, 1, 450, 200, 2, 2},
      {S "sample_01/Eb015vi.c3d", 85, 0, 26, 50, 1, 450, 200, 2, 2},
      {S "sample_01/Eb015vr.c3d", 85, 1, 26, 50, 1, 450, 200, 2, 2},
      {S "sample_03/gait-raw.c3d", 85, 0, 27, 50, 1, 142, 800, 2, 2},
      {S "sample_03/gait-pig.c3d", 85, 0, 77, 50, 1, 142, 800, 2, 2},
      {S "sample_03/gait-pig-nz.c3d", 84, 1, 85, 120, 300, 600, 1800, 3, 2},
      {S "sample_10/TYPE-2.C3D", 85, 0, 13, 60, 1, 199, 1200, 1, 2},
      {S "sample_10/TYPE-4.C3D", 85, 0, 13, 60, 1, 199, 1200, 1, 4},
      {S "sample_10/TYPE-3.c3d", 85, 0, 21, 60, 1, 515, 60, 4, 3},
      {S "sample_00/Vicon_Motion_Systems_pyCGM2_lower_limb_CGM24_Walking01.c3d", 84, 1, 171, 100, 63, 555, 1000,
       1, 2},
      {S "sample_00/Motion_Analysis_Corporation_Walk1.c3d", 84, 1, 49, 60, 1, 151, 960, 2, 4},
      {S "sample_00/Innovative_Sports_Training_Gait_with_EMG.c3d", 84, 1, 24, 60, 1, 134, 1080, 2, 4},
  };
  for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
    gdC3d* c = open_ok(t[i].file);
    if (!c) continue;
    const gdC3dInfo* in = gd_c3d_info(c);
    GD_CHECK_EQ_INT(in->processor, t[i].proc);
    GD_CHECK_EQ_INT(in->is_float, t[i].is_float);
    GD_CHECK_EQ_INT(in->point_count, t[i].points);
    GD_CHECK_NEAR(in->point_rate, t[i].rate, 1e-4);
    GD_CHECK_EQ_INT(in->first_frame, t[i].first);
    GD_CHECK_EQ_INT(in->frame_count, t[i].last - t[i].first + 1);
    GD_CHECK_NEAR(in->analog_rate, t[i].arate, 1e-3);
    GD_CHECK_EQ_INT(in->force_plate_count, t[i].plates);
    gdC3dPlate pl;
    if (in->force_plate_count > 0 && gd_c3d_plate(c, 0, &pl) == GD_OK) GD_CHECK_EQ_INT(pl.type, t[i].type0);
    /* every label is non-empty and every valid coordinate finite and bounded */
    long nf = in->frame_count, np = in->point_count;
    double* xyz = malloc(sizeof(double) * 3 * (size_t)(nf * np));
    GD_CHECK(gd_c3d_read_points(c, 0, nf, xyz, NULL, NULL) == GD_OK);
    long valid = 0, wild = 0;
    for (long k = 0; k < 3 * nf * np; k++)
      if (!isnan(xyz[k])) {
        valid++;
        if (!(fabs(xyz[k]) < 1e5)) wild++;
      }
    GD_CHECK_MSG(valid > nf * np, "%s: only %ld valid coordinates", t[i].file, valid);
    GD_CHECK_EQ_INT(wild, 0);
    for (int p = 0; p < in->point_count; p++) GD_CHECK(gd_c3d_point_label(c, p)[0] != 0);
    free(xyz);
    gd_c3d_close(c);
  }
}

/* Motion Analysis Walk1: EVENT:SUBJECTS has dimensions [128, 8]; 128 is a
 * valid unsigned dimension byte that a signed reading turns into -128 */
static void test_walk1(void) {
  gdC3d* c = open_ok(S "sample_00/Motion_Analysis_Corporation_Walk1.c3d");
  if (!c) return;
  const gdC3dParam* p = gd_c3d_param(c, "event", "subjects");
  GD_CHECK(p != NULL);
  if (p) {
    GD_CHECK_EQ_INT(p->ndim, 2);
    GD_CHECK_EQ_INT(p->dim[0], 128);
    GD_CHECK_EQ_INT(p->dim[1], 8);
  }
  /* the parameters after it are still read */
  p = gd_c3d_param(c, "EVENT", "GENERIC_FLAGS");
  GD_CHECK(p && p->count == 8);
  GD_CHECK_EQ_INT(gd_c3d_info(c)->param_count, 48);
  GD_CHECK_EQ_INT(gd_c3d_info(c)->event_count, 8);
  gdC3dEvent e;
  /* this writer stores the event names in EVENT:CONTEXTS, LABELS blank */
  GD_CHECK(gd_c3d_event(c, 0, &e) == GD_OK && !strcmp(e.context, "LHS") && !e.label[0]);
  GD_CHECK_NEAR(e.time, 0.566667, 1e-5);
  /* a zero-size parameter (SUBJECTS:LABEL_PREFIXES is [0, 1]) */
  p = gd_c3d_param(c, "SUBJECTS", "LABEL_PREFIXES");
  GD_CHECK(p && p->count == 0);
  gd_c3d_close(c);
}

/* the six Eb015 files: same data in Intel/DEC/SGI, int and real */
static void test_eb015(void) {
  static const char* f[] = {"pi", "pr", "si", "sr", "vi", "vr"};
  gdC3d* ref = open_ok(S "sample_01/Eb015pi.c3d");
  if (!ref) return;
  const gdC3dInfo* ri = gd_c3d_info(ref);
  size_t n = (size_t)(ri->frame_count * ri->point_count);
  size_t na = (size_t)(ri->frame_count * ri->analog_per_frame * ri->analog_count);
  double* a = malloc(3 * n * sizeof(double));
  double* b = malloc(3 * n * sizeof(double));
  double* aa = malloc(na * sizeof(double));
  double* ab = malloc(na * sizeof(double));
  gd_c3d_read_points(ref, 0, ri->frame_count, a, NULL, NULL);
  gd_c3d_read_analog(ref, 0, ri->frame_count * ri->analog_per_frame, aa);
  for (int k = 1; k < 6; k++) {
    char rel[128];
    snprintf(rel, sizeof rel, S "sample_01/Eb015%s.c3d", f[k]);
    gdC3d* c = open_ok(rel);
    if (!c) continue;
    const gdC3dInfo* in = gd_c3d_info(c);
    GD_CHECK_EQ_INT(in->frame_count, ri->frame_count);
    GD_CHECK_EQ_INT(in->point_count, ri->point_count);
    GD_CHECK(gd_c3d_read_points(c, 0, in->frame_count, b, NULL, NULL) == GD_OK);
    double maxd = 0;
    long nanmis = 0;
    for (size_t i = 0; i < 3 * n; i++) {
      if (isnan(a[i]) != isnan(b[i])) nanmis++;
      else if (!isnan(a[i]) && fabs(a[i] - b[i]) > maxd) maxd = fabs(a[i] - b[i]);
    }
    GD_CHECK_EQ_INT(nanmis, 0);
    /* within the integer scale (0.0833 mm) */
    GD_CHECK_MSG(maxd <= fabs(ri->point_scale) + 1e-9, "%s: max point difference %g mm", rel, maxd);
    GD_CHECK(gd_c3d_read_analog(c, 0, in->frame_count * in->analog_per_frame, ab) == GD_OK);
    double maxa = 0;
    for (size_t i = 0; i < na; i++)
      if (fabs(aa[i] - ab[i]) > maxa) maxa = fabs(aa[i] - ab[i]);
    GD_CHECK_MSG(maxa <= 1e-3 * (1 + fabs(aa[0])), "%s: max analog difference %g", rel, maxa);
    for (int p = 0; p < in->point_count; p++) GD_CHECK(!strcmp(gd_c3d_point_label(c, p), gd_c3d_point_label(ref, p)));
    GD_CHECK_EQ_INT(in->event_count, ri->event_count);
    gd_c3d_close(c);
  }
  /* a known value: RFT1 in frame 1 */
  GD_CHECK(!strcmp(gd_c3d_point_label(ref, 0), "RFT1"));
  GD_CHECK_NEAR(a[0], 248.583, 1e-3);
  GD_CHECK_NEAR(a[2], 37.4167, 1e-3);
  free(a);
  free(b);
  free(aa);
  free(ab);
  gd_c3d_close(ref);
}

/* gait-pig: EVENT times and ANALYSIS values of PROVENANCE.md */
static void test_gait_pig(void) {
  gdC3d* c = open_ok(S "sample_03/gait-pig.c3d");
  if (!c) return;
  static const struct {
    const char* ctx;
    const char* label;
    double t;
  } ev[] = {{"Left", "Foot Strike", 0.570},   {"Right", "Foot Strike", 1.03625}, {"Left", "Foot Off", 1.1525},
            {"Left", "Foot Strike", 1.520},   {"Right", "Foot Off", 1.61125},    {"Right", "Foot Strike", 2.000},
            {"Left", "Foot Off", 2.120},      {"Left", "Foot Strike", 2.480},    {"Right", "Foot Off", 2.600}};
  GD_CHECK_EQ_INT(gd_c3d_info(c)->event_count, 9);
  for (int i = 0; i < 9 && i < gd_c3d_info(c)->event_count; i++) {
    gdC3dEvent e;
    GD_CHECK(gd_c3d_event(c, i, &e) == GD_OK);
    GD_CHECK_MSG(!strcmp(e.context, ev[i].ctx) && !strcmp(e.label, ev[i].label), "event %d: %s %s", i, e.context,
                 e.label);
    GD_CHECK_NEAR(e.time, ev[i].t, 1e-5);
  }
  /* ANALYSIS: (context, name) -> value */
  const gdC3dParam* names = gd_c3d_param(c, "ANALYSIS", "NAMES");
  const gdC3dParam* ctx = gd_c3d_param(c, "ANALYSIS", "CONTEXTS");
  const gdC3dParam* val = gd_c3d_param(c, "ANALYSIS", "VALUES");
  GD_CHECK(names && ctx && val && val->count == 21);
  static const struct {
    const char* ctx;
    const char* name;
    double v, tol;
  } an[] = {{"Right", "Stride Time", 0.964, 6e-4},    {"Right", "Stride Length", 1271.4, 0.05},
            {"Right", "Step Length", 650.7, 0.05},    {"Right", "Walking Speed", 1319.3, 0.05},
            {"Right", "Foot Off", 59.7, 0.05},        {"Left", "Stride Time", 0.95, 1e-4},
            {"Left", "Stride Length", 1305.4, 0.05},  {"Left", "Step Length", 689.1, 0.05},
            {"Left", "Walking Speed", 1374.1, 0.05}};
  for (size_t k = 0; names && ctx && val && k < sizeof an / sizeof an[0]; k++) {
    int found = 0;
    for (size_t i = 0; i < val->count; i++) {
      char nm[64], cx[32];
      gd_c3d_param_string(names, i, nm, sizeof nm);
      gd_c3d_param_string(ctx, i, cx, sizeof cx);
      if (!strcmp(nm, an[k].name) && !strcmp(cx, an[k].ctx)) {
        GD_CHECK_NEAR(val->values[i], an[k].v, an[k].tol);
        found = 1;
        break;
      }
    }
    GD_CHECK_MSG(found, "ANALYSIS %s %s missing", an[k].ctx, an[k].name);
  }
  /* Plug-in Gait outputs are POINT channels; a prefixed label is found by
   * its bare name */
  GD_CHECK(gd_c3d_point_find(c, "LKneeAngles") >= 0);
  GD_CHECK(gd_c3d_point_find(c, "A22:RKNE") == gd_c3d_point_find(c, "rkne"));
  /* force plate 1 carries the stance of about 0.57-1.15 s (left foot): its
   * vertical force peaks near body weight and the centre of pressure lies on
   * the plate (corners x 455-945 mm, y 327-862 mm) */
  long n = gd_c3d_info(c)->frame_count * gd_c3d_info(c)->analog_per_frame;
  double* F = malloc(sizeof(double) * 3 * (size_t)n);
  double* P = malloc(sizeof(double) * 3 * (size_t)n);
  GD_CHECK(gd_c3d_read_plate(c, 0, 0, n, 50.0, F, NULL, P) == GD_OK);
  double fz = 0;
  long off = 0, on = 0;
  for (long s = 0; s < n; s++) {
    if (F[3 * s + 2] > fz) fz = F[3 * s + 2];
    if (isnan(P[3 * s])) continue;
    on++;
    if (P[3 * s] < 0.44 || P[3 * s] > 0.96 || P[3 * s + 1] < 0.31 || P[3 * s + 1] > 0.88) off++;
  }
  GD_CHECK(fz > 600 && fz < 900);
  GD_CHECK(on > 300);
  GD_CHECK_MSG(off == 0, "%ld of %ld COP samples off the plate", off, on);
  gdC3dPlate pl;
  GD_CHECK(gd_c3d_plate(c, 0, &pl) == GD_OK);
  /* the moment channels say "Nm" but hold N·mm (centre of pressure check) */
  GD_CHECK_NEAR(pl.moment_to_Nm, 0.001, 1e-12);
  free(F);
  free(P);
  gd_c3d_close(c);
}

/* TYPE-2 and TYPE-4 describe the same recording; TYPE-4 applies the full
 * calibration matrix (cross-talk), TYPE-2 only its diagonal: forces agree
 * within a few percent, COP within about 2 cm. The TYPE-4 value is also
 * recomputed here from its analog channels and the matrix of matrix.pdf. */
static void test_type2_type4(void) {
  gdC3d* c2 = open_ok(S "sample_10/TYPE-2.C3D");
  gdC3d* c4 = open_ok(S "sample_10/TYPE-4.C3D");
  if (!c2 || !c4) {
    gd_c3d_close(c2);
    gd_c3d_close(c4);
    return;
  }
  long n = gd_c3d_info(c2)->frame_count * gd_c3d_info(c2)->analog_per_frame;
  GD_CHECK_EQ_INT(n, gd_c3d_info(c4)->frame_count * gd_c3d_info(c4)->analog_per_frame);
  double* F2 = malloc(sizeof(double) * 3 * (size_t)n);
  double* F4 = malloc(sizeof(double) * 3 * (size_t)n);
  double* P2 = malloc(sizeof(double) * 3 * (size_t)n);
  double* P4 = malloc(sizeof(double) * 3 * (size_t)n);
  double* M4 = malloc(sizeof(double) * 3 * (size_t)n);
  double* A4 = malloc(sizeof(double) * 6 * (size_t)n);
  GD_CHECK(gd_c3d_read_plate(c2, 0, 0, n, 50, F2, NULL, P2) == GD_OK);
  GD_CHECK(gd_c3d_read_plate(c4, 0, 0, n, 50, F4, M4, P4) == GD_OK);
  GD_CHECK(gd_c3d_read_analog(c4, 0, n, A4) == GD_OK);
  double peak = 0, se = 0, dcop = 0, maxrel = 0, secop = 0;
  long m = 0;
  for (long s = 0; s < n; s++) {
    if (fabs(F2[3 * s + 2]) > peak) peak = fabs(F2[3 * s + 2]);
    if (isnan(P2[3 * s]) || isnan(P4[3 * s])) continue;
    m++;
    se += (F2[3 * s + 2] - F4[3 * s + 2]) * (F2[3 * s + 2] - F4[3 * s + 2]);
    double d = hypot(P2[3 * s] - P4[3 * s], P2[3 * s + 1] - P4[3 * s + 1]);
    if (d > dcop) dcop = d;
    secop += d * d;
    double r = fabs(F2[3 * s + 2] - F4[3 * s + 2]) / fabs(F2[3 * s + 2]);
    if (r > maxrel) maxrel = r;
  }
  GD_CHECK(m > 500);
  double rms = sqrt(se / (double)(m ? m : 1));
  printf("TYPE-2 vs TYPE-4: %ld loaded samples, peak Fz %.1f N, Fz RMS diff %.2f N (%.2f%% of peak), "
         "max rel %.2f%%, COP diff RMS %.1f mm, max %.1f mm\n",
         m, peak, rms, 100 * rms / peak, 100 * maxrel, 1000 * sqrt(secop / (double)(m ? m : 1)), 1000 * dcop);
  GD_CHECK(peak > 300);
  GD_CHECK(rms < 0.03 * peak);
  GD_CHECK(sqrt(secop / (double)(m ? m : 1)) < 0.020);
  GD_CHECK(dcop < 0.03);
  /* by hand: plate axes from the corners are x = +X, y = -Y, z = -Z (lab);
   * Fz(lab) = -(column Fz of CAL_MATRIX in matrix.pdf . volts) */
  static const double calz[6] = {0.046, -0.019, 5.988, 0.000, 0.000, -0.002};
  long s = 1644;
  double fz = 0;
  for (int k = 0; k < 6; k++) fz += calz[k] * A4[6 * s + k];
  GD_CHECK_NEAR(F4[3 * s + 2], -fz, 1e-3 * fabs(fz) + 1e-6);
  free(F2);
  free(F4);
  free(P2);
  free(P4);
  free(M4);
  free(A4);
  gd_c3d_close(c2);
  gd_c3d_close(c4);
}

/* header word 9: the data start block */
static long in_data_start(const unsigned char* b) { return b[16] | (b[17] << 8); }

/* open a modified memory copy; expect a clean error with a message */
static void expect_error(const unsigned char* b, size_t n, const char* what, gdStatus want) {
  gdC3d* c = NULL;
  char err[512] = "";
  gdStatus s = gd_c3d_open_memory(&c, b, n, "bad.c3d", err, sizeof err);
  GD_CHECK_MSG(s == want, "%s: got %s (%s)", what, gd_status_str(s), err);
  GD_CHECK_MSG(c == NULL, "%s: handle returned on error", what);
  GD_CHECK_MSG(strncmp(err, "bad.c3d:", 8) == 0, "%s: message '%s'", what, err);
  gd_c3d_close(c);
}

/* ------------------------------------------------------------------------ */
/* a synthetic C3D file (Intel), built here so every feature has a known answer */

/* variant: is_float; frames; frames_mode 0 = POINT:FRAMES int16 (saturated
 * at 65535 when larger) + TRIAL fields, 1 = POINT:FRAMES float, no TRIAL */
static unsigned char* build_c3d(int is_float, long frames, int frames_mode, size_t* size) {
  wbuf w = {NULL, 0, 0};
  const int npts = 2, nch = 7, aper = 2, nblocks = 4, data_start = 2 + nblocks;
  const float scale = is_float ? -0.5f : 0.5f;
  /* header block */
  unsigned char hdr[512];
  memset(hdr, 0, sizeof hdr);
  hdr[0] = 2;
  hdr[1] = 0x50;
  put16le(hdr + 2, npts);
  put16le(hdr + 4, nch * aper);
  put16le(hdr + 6, 1);
  put16le(hdr + 8, frames > 65535 ? 65535 : (unsigned)frames);
  put16le(hdr + 10, 10);
  memcpy(hdr + 12, &scale, 4);
  put16le(hdr + 16, data_start);
  put16le(hdr + 18, aper);
  float rate = 100.0f;
  memcpy(hdr + 20, &rate, 4);
  /* header events: 2 events at 0.5 s and 1.25 s */
  put16le(hdr + 300, 2);
  float et[2] = {0.5f, 1.25f};
  memcpy(hdr + 304, et, 8);
  memcpy(hdr + 396, "HS1 TO1 ", 8);
  wput(&w, hdr, 512);
  /* parameter section */
  size_t pstart = w.n;
  w8(&w, 1);
  w8(&w, 0x50);
  w8(&w, nblocks);
  w8(&w, 84);
  /* a locked group, and parameters of the byte type before their group */
  {
    int d1[1] = {3};
    unsigned char bytes[3] = {200, 1, 255};
    wparam(&w, 5, "BYTES", 1, 1, 1, d1, bytes, "unsigned bytes");
  }
  wgroup(&w, 5, "MYGROUP", 1, "locked test group");
  wgroup(&w, 1, "POINT", 0, "3-D point parameters");
  wgroup(&w, 2, "ANALOG", 0, "");
  wgroup(&w, 3, "TRIAL", 0, "");
  wgroup(&w, 4, "FORCE_PLATFORM", 0, "");
  {
    short v = npts;
    wp16(&w, 1, "USED", 0, NULL, &v);
    wpf(&w, 1, "SCALE", 0, NULL, &scale);
    wpf(&w, 1, "RATE", 0, NULL, &rate);
    int d2[2] = {4, 1};
    wparam(&w, 1, "LABELS", 0, -1, 2, d2, "HIPA", "");
    wparam(&w, 1, "LABELS2", 0, -1, 2, d2, "KNEB", "continuation");
    int du[1] = {2};
    wparam(&w, 1, "UNITS", 0, -1, 1, du, "mm", "");
    v = data_start;
    wp16(&w, 1, "DATA_START", 0, NULL, &v);
    if (frames_mode == 1) {
      float ff = (float)frames;
      wpf(&w, 1, "FRAMES", 0, NULL, &ff);
    } else {
      short fr = (short)(frames > 65535 ? -1 : (frames > 32767 ? frames - 65536 : frames));
      wp16(&w, 1, "FRAMES", 0, NULL, &fr);
      int d[1] = {2};
      short st[2] = {1, 0}, en[2] = {(short)(frames & 0xffff), (short)(frames >> 16)};
      wp16(&w, 3, "ACTUAL_START_FIELD", 1, d, st);
      wp16(&w, 3, "ACTUAL_END_FIELD", 1, d, en);
    }
  }
  {
    short v = nch;
    wp16(&w, 2, "USED", 0, NULL, &v);
    float ar = 200.0f, gen = 0.5f;
    wpf(&w, 2, "RATE", 0, NULL, &ar);
    wpf(&w, 2, "GEN_SCALE", 0, NULL, &gen);
    int d[1] = {nch};
    float sc[7] = {2, 2, 2, 200, 200, 200, 1};
    wpf(&w, 2, "SCALE", 1, d, sc);
    short off[7] = {2048, 2048, 2048, 2048, 2048, 2048, 0};
    wp16(&w, 2, "OFFSET", 1, d, off);
    int dl[2] = {4, nch};
    wparam(&w, 2, "LABELS", 0, -1, 2, dl, "FX1 FY1 FZ1 MX1 MY1 MZ1 BIG ", "");
    wparam(&w, 2, "UNITS", 0, -1, 2, dl, "N   N   N   Nmm Nmm Nmm V   ", "");
    int df[1] = {8};
    if (!is_float) wparam(&w, 2, "FORMAT", 0, -1, 1, df, "UNSIGNED", "");
  }
  {
    short v = 1;
    wp16(&w, 4, "USED", 0, NULL, &v);
    int d1[1] = {1};
    short ty = 2;
    wp16(&w, 4, "TYPE", 1, d1, &ty);
    int dc[3] = {3, 4, 1};
    float corners[12] = {400, 600, 0, 0, 600, 0, 0, 0, 0, 400, 0, 0};
    wpf(&w, 4, "CORNERS", 3, dc, corners);
    int dor[2] = {3, 1};
    float org[3] = {0, 0, -40};
    wpf(&w, 4, "ORIGIN", 2, dor, org);
    int dch[2] = {6, 1};
    short ch[6] = {1, 2, 3, 4, 5, 6};
    wp16(&w, 4, "CHANNEL", 2, dch, ch);
  }
  /* the last record: next pointer 0 */
  {
    short v = 7;
    int n = 4;
    w8(&w, n);
    w8(&w, 5);
    wput(&w, "LAST", 4);
    w16(&w, 0);
    w8(&w, 2);
    w8(&w, 0);
    w16(&w, v);
    w8(&w, 0);
  }
  while (w.n < pstart + (size_t)nblocks * 512) w8(&w, 0);
  /* data: HIPA = (f*0.5, 2, 3) with residual 2 counts and cameras 0x05;
   * KNEB invalid on even frames; analog: a plate loaded with F = (10, 20,
   * 500) N and M_o = (-49200, -25400, 3000) N·mm, channel 7 raw 65000 */
  static const double raw[7] = {2058, 2068, 2548, 1556, 1794, 2078, 65000};
  for (long f = 0; f < frames; f++) {
    for (int p = 0; p < npts; p++) {
      double x = p == 0 ? (double)(f % 1000) * 0.5 : 10, y = 2, z = 3;
      int wv = p == 0 ? (0x05 << 8) | 2 : (f % 2 == 0 ? -1 : 0);
      if (is_float) {
        wf(&w, (float)x), wf(&w, (float)y), wf(&w, (float)z), wf(&w, (float)wv);
      } else {
        w16(&w, (int)lround(x / 0.5)), w16(&w, (int)lround(y / 0.5)), w16(&w, (int)lround(z / 0.5)), w16(&w, wv);
      }
    }
    for (int s = 0; s < aper; s++)
      for (int k = 0; k < nch; k++) {
        if (is_float) wf(&w, (float)raw[k]);
        else w16(&w, (int)raw[k]);
      }
  }
  while (w.n % 512) w8(&w, 0);
  *size = w.n;
  return w.b;
}

static void test_synthetic(void) {
  static const struct {
    int is_float;
    long frames;
    int mode;
  } v[] = {{0, 300, 0}, {1, 300, 0}, {1, 70000, 0}, {1, 70000, 1}, {0, 40000, 0}};
  for (size_t k = 0; k < sizeof v / sizeof v[0]; k++) {
    size_t n;
    unsigned char* b = build_c3d(v[k].is_float, v[k].frames, v[k].mode, &n);
    gdC3d* c = NULL;
    char err[512] = "";
    gdStatus s = gd_c3d_open_memory(&c, b, n, "synthetic.c3d", err, sizeof err);
    GD_CHECK_MSG(s == GD_OK, "variant %zu: %s", k, err);
    if (s != GD_OK) {
      free(b);
      continue;
    }
    const gdC3dInfo* in = gd_c3d_info(c);
    GD_CHECK_EQ_INT(in->frame_count, v[k].frames); /* 65535+ via TRIAL or float FRAMES */
    GD_CHECK_EQ_INT(in->is_float, v[k].is_float);
    GD_CHECK_EQ_INT(in->point_count, 2);
    GD_CHECK_EQ_INT(in->analog_per_frame, 2);
    GD_CHECK_EQ_INT(in->max_gap, 10);
    GD_CHECK(!strcmp(gd_c3d_point_label(c, 1), "KNEB")); /* LABELS2 */
    GD_CHECK_EQ_INT(gd_c3d_point_find(c, "kneb"), 1);
    /* groups: ids, locked flag, a parameter stored before its group */
    int id = 0, locked = 0;
    const char* desc = NULL;
    GD_CHECK(!strcmp(gd_c3d_group(c, 0, &desc, &id, &locked), "MYGROUP") && id == 5 && locked == 1);
    GD_CHECK(!strcmp(desc, "locked test group"));
    const gdC3dParam* p = gd_c3d_param(c, "MYGROUP", "BYTES");
    GD_CHECK(p && p->type == GD_C3D_BYTE && p->locked && p->count == 3 && p->values[0] == 200 && p->values[2] == 255);
    GD_CHECK(p && !strcmp(p->description, "unsigned bytes"));
    p = gd_c3d_param(c, "mygroup", "last");
    GD_CHECK(p && p->values[0] == 7 && p->ndim == 0);
    /* points: values, residual (2 counts x 0.5), cameras, invalid -> NaN */
    double xyz[3 * 2 * 4], res[2 * 4];
    int cam[2 * 4];
    GD_CHECK(gd_c3d_read_points(c, 2, 4, xyz, res, cam) == GD_OK);
    GD_CHECK_NEAR(xyz[0], 1.0, 1e-12);
    GD_CHECK_NEAR(xyz[1], 2.0, 1e-12);
    GD_CHECK_NEAR(res[0], 1.0, 1e-12);
    GD_CHECK_EQ_INT(cam[0], 5);
    GD_CHECK(isnan(xyz[3]) && res[1] == -1); /* frame 2: KNEB invalid */
    GD_CHECK_NEAR(xyz[6 + 3], 10.0, 1e-12);   /* frame 3: KNEB valid */
    GD_CHECK(gd_c3d_read_points(c, in->frame_count - 1, 2, xyz, NULL, NULL) == GD_ERR_ARG);
    /* analog: (raw - offset) * scale * gen_scale; unsigned raw 65000 */
    double a[7];
    GD_CHECK(gd_c3d_read_analog(c, 5, 1, a) == GD_OK);
    GD_CHECK_NEAR(a[0], 10, 1e-9);
    GD_CHECK_NEAR(a[2], 500, 1e-9);
    GD_CHECK_NEAR(a[3], -49200, 1e-9);
    GD_CHECK_NEAR(a[6], 32500, 1e-9);
    GD_CHECK(!strcmp(gd_c3d_analog_units(c, 3), "Nmm"));
    /* header events (no EVENT group) */
    GD_CHECK_EQ_INT(in->event_count, 2);
    gdC3dEvent e;
    GD_CHECK(gd_c3d_event(c, 1, &e) == GD_OK && !strcmp(e.label, "TO1"));
    GD_CHECK_NEAR(e.time, 1.25, 1e-7);
    /* force plate: F = (10, 20, 500) N; moment about the surface centre
     * (-50, -25, 3) N·m; COP (0.05, -0.10) from the centre (0.2, 0.3) m */
    double F[3], M[3], P[3];
    GD_CHECK(gd_c3d_read_plate(c, 0, 7, 1, 10, F, M, P) == GD_OK);
    GD_CHECK_NEAR(F[0], 10, 1e-9);
    GD_CHECK_NEAR(F[2], 500, 1e-9);
    GD_CHECK_NEAR(M[0], -50, 1e-9);
    GD_CHECK_NEAR(M[1], -25, 1e-9);
    GD_CHECK_NEAR(M[2], 3, 1e-9);
    GD_CHECK_NEAR(P[0], 0.25, 1e-9);
    GD_CHECK_NEAR(P[1], 0.20, 1e-9);
    GD_CHECK_NEAR(P[2], 0.0, 1e-9);
    gd_c3d_close(c);
    /* a block short of the data: the whole frames present, said; less than
     * one frame: a clean error */
    c = NULL;
    GD_CHECK(gd_c3d_open_memory(&c, b, n - 512, "short.c3d", NULL, 0) == GD_OK);
    GD_CHECK(c && gd_c3d_info(c)->frame_count < v[k].frames && strstr(gd_c3d_warnings(c), "whole frames"));
    gd_c3d_close(c);
    expect_error(b, (size_t)(in_data_start(b) - 1) * 512 + 10, "synthetic truncated", GD_ERR_FORMAT);
    free(b);
  }
}

static void test_malformed(void) {
  size_t n;
  unsigned char* orig = slurp(gd_test_path(S "sample_01/Eb015pi.c3d"), &n);
  GD_CHECK(orig != NULL);
  if (!orig) return;
  unsigned char* b = malloc(n);

  /* truncated: empty, inside the header, inside the parameters, inside the
   * data, one byte short of the data */
  gdC3d* c = NULL;
  GD_CHECK(gd_c3d_open_memory(&c, orig, n, "ok.c3d", NULL, 0) == GD_OK);
  const gdC3dInfo* in = gd_c3d_info(c);
  size_t data_end = (size_t)(in->data_start - 1) * 512 +
                    (size_t)in->frame_count * ((size_t)in->point_count * 8 + (size_t)in->analog_count * 4 * 2);
  gd_c3d_close(c);
  size_t cuts[] = {0, 100, 511, 512, 520, 700, 1024, 2000, 5000, (size_t)(in_data_start(orig) - 1) * 512 + 100};
  for (size_t k = 0; k < sizeof cuts / sizeof cuts[0]; k++) {
    char what[64];
    snprintf(what, sizeof what, "truncated at %zu", cuts[k]);
    expect_error(orig, cuts[k], what, GD_ERR_FORMAT);
  }
  /* inside the data: the whole frames present are read, with a warning
   * (tested in test_repairs) */
  /* exactly at the data end still reads */
  GD_CHECK(gd_c3d_open_memory(&c, orig, data_end, "ok.c3d", NULL, 0) == GD_OK);
  gd_c3d_close(c);

  /* parameter pointer: 0, 1, past the end */
  memcpy(b, orig, n);
  b[0] = 0;
  expect_error(b, n, "parameter pointer 0", GD_ERR_FORMAT);
  b[0] = 1;
  expect_error(b, n, "parameter pointer 1", GD_ERR_FORMAT);
  b[0] = 255;
  expect_error(b, n, "parameter pointer 255", GD_ERR_FORMAT);
  /* pointer to a data block: no processor byte there */
  b[0] = 20;
  expect_error(b, n, "parameter pointer into data", GD_ERR_FORMAT);

  /* processor byte */
  memcpy(b, orig, n);
  b[512 + 3] = 99;
  expect_error(b, n, "processor 99", GD_ERR_FORMAT);

  /* first record's next pointer: negative, and far beyond the section */
  memcpy(b, orig, n);
  {
    size_t p = 512 + 4, q = p + 2 + (size_t)abs((signed char)b[p]);
    put16le(b + q, 0xfff0);
    expect_error(b, n, "negative next pointer", GD_ERR_FORMAT);
    put16le(b + q, 0x7fff);
    expect_error(b, n, "next pointer out of range", GD_ERR_FORMAT);
  }

  /* absurd counts: POINT:USED 30000 (data would not fit), and an invalid
   * parameter type */
  memcpy(b, orig, n);
  {
    c = NULL;
    GD_CHECK(gd_c3d_open_memory(&c, orig, n, "ok.c3d", NULL, 0) == GD_OK);
    const gdC3dParam* used = gd_c3d_param(c, "POINT", "USED");
    GD_CHECK(used && used->type == GD_C3D_INT16);
    /* locate the value bytes: search the name in the parameter section */
    size_t at = 0;
    for (size_t i = 512; used && i + 4 < 512 * 12; i++)
      if (!memcmp(b + i, "USED", 4) && (signed char)b[i - 1] == used->group_id && abs((signed char)b[i - 2]) == 4) {
        at = i;
        break;
      }
    GD_CHECK(at > 0);
    if (at) {
      /* name, offset word, type, ndim=0, value */
      size_t val = at + 4 + 2 + 2;
      put16le(b + val, 30000);
      expect_error(b, n, "POINT:USED 30000", GD_ERR_FORMAT);
      memcpy(b, orig, n);
      b[at + 4 + 2] = 3; /* type 3 does not exist */
      expect_error(b, n, "parameter type 3", GD_ERR_FORMAT);
      memcpy(b, orig, n);
      b[at + 4 + 3] = 7; /* 7 dimensions of garbage bytes */
      {
        gdC3d* d = NULL;
        char err[256] = "";
        gdStatus s = gd_c3d_open_memory(&d, b, n, "bad.c3d", err, sizeof err);
        GD_CHECK_MSG(s == GD_ERR_FORMAT || s == GD_OK, "7 dims: %s", err);
        gd_c3d_close(d);
      }
    }
    gd_c3d_close(c);
  }

  /* a group name of 128 characters (name length byte -128, locked): found
   * by libFuzzer as a write past a 128-byte name buffer */
  {
    unsigned char* g = calloc(1, 3 * 512);
    g[0] = 2, g[1] = 0x50, g[512 + 2] = 1, g[512 + 3] = 84;
    size_t p = 512 + 4;
    g[p] = 0x80, g[p + 1] = 0xff; /* -128 characters, group id -1 */
    memset(g + p + 2, 'G', 128);
    put16le(g + p + 130, 3);
    g[p + 132] = 0;
    put16le(g + 16, 3); /* data start block 3 */
    float hz = 50.0f;
    memcpy(g + 20, &hz, 4); /* header frame rate */
    gdC3d* d = NULL;
    char err[256] = "";
    GD_CHECK_MSG(gd_c3d_open_memory(&d, g, 3 * 512, "long.c3d", err, sizeof err) == GD_OK, "%s", err);
    int locked = 0;
    const char* nm = d ? gd_c3d_group(d, 0, NULL, NULL, &locked) : NULL;
    GD_CHECK(nm && strlen(nm) == 128 && locked);
    gd_c3d_close(d);
    free(g);
  }

  /* random corruption of header and parameter bytes: never a crash, either
   * OK or a clean error with a message */
  srand(12345);
  long oks = 0, errs = 0;
  for (int it = 0; it < 3000; it++) {
    memcpy(b, orig, n);
    int flips = 1 + rand() % 8;
    for (int k = 0; k < flips; k++) b[rand() % (512 * 10)] = (unsigned char)rand();
    gdC3d* d = NULL;
    char err[256] = "";
    size_t len = (it % 3 == 0) ? (size_t)rand() % n : n;
    gdStatus s = gd_c3d_open_memory(&d, b, len, "fuzz.c3d", err, sizeof err);
    if (s == GD_OK) {
      oks++;
      const gdC3dInfo* fi = gd_c3d_info(d);
      /* read everything the handle offers */
      size_t np = (size_t)fi->point_count * (size_t)fi->frame_count;
      double* x = malloc(3 * np * sizeof(double) + 8);
      GD_CHECK(gd_c3d_read_points(d, 0, fi->frame_count, x, NULL, NULL) == GD_OK);
      free(x);
      for (int e = 0; e < fi->event_count; e++) {
        gdC3dEvent ev;
        GD_CHECK(gd_c3d_event(d, e, &ev) == GD_OK && ev.label);
      }
      gd_c3d_close(d);
    } else {
      errs++;
      GD_CHECK_MSG(s == GD_ERR_FORMAT && err[0], "fuzz %d: %s '%s'", it, gd_status_str(s), err);
      GD_CHECK(d == NULL);
    }
  }
  printf("corruption: %ld opened, %ld clean errors\n", oks, errs);
  GD_CHECK(errs > 100);
  free(b);
  free(orig);
}

/* allocation failure at every allocation of an open: GD_ERR_NOMEM, no leak */
/* the offset of parameter GROUP:NAME's record in b (its name-length byte),
 * found through the handle's group id; 0 when absent */
static size_t record_of(const gdC3d* c, const unsigned char* b, size_t n, const char* group, const char* name) {
  const gdC3dParam* p = gd_c3d_param(c, group, name);
  size_t len = strlen(name);
  for (size_t i = 514; p && i + len < n; i++)
    if (abs((signed char)b[i]) == (int)len && (signed char)b[i + 1] == p->group_id && !memcmp(b + i + 2, name, len))
      return i;
  return 0;
}

/* a memory copy with a change: opened, its warnings checked */
static gdC3d* open_repaired(const unsigned char* b, size_t n, const char* what, const char* warning) {
  gdC3d* c = NULL;
  char err[512] = "";
  gdStatus s = gd_c3d_open_memory(&c, b, n, "repaired.c3d", err, sizeof err);
  GD_CHECK_MSG(s == GD_OK, "%s: %s", what, err);
  if (s != GD_OK) return NULL;
  GD_CHECK_MSG(strstr(gd_c3d_warnings(c), warning) != NULL, "%s: warnings '%s'", what, gd_c3d_warnings(c));
  GD_CHECK(gd_c3d_info(c)->warning_count >= 1);
  return c;
}

/* issue 13, deliverable 5: files other readers take are read, what was
 * repaired is said, only what cannot be trusted is refused (real files
 * modified in memory) */
static void test_repairs(void) {
  size_t n;
  unsigned char* orig = slurp(gd_test_path(S "sample_03/gait-pig.c3d"), &n);
  GD_CHECK(orig != NULL);
  if (!orig) return;
  unsigned char* b = malloc(n);
  gdC3d* c0 = NULL;
  GD_CHECK(gd_c3d_open_memory(&c0, orig, n, "ok.c3d", NULL, 0) == GD_OK);
  if (!c0) goto out;
  const gdC3dInfo* in0 = gd_c3d_info(c0);
  GD_CHECK_EQ_INT(in0->warning_count, 0);
  GD_CHECK(gd_c3d_warnings(c0)[0] == 0);
  long nf = in0->frame_count, np = in0->point_count;
  double* x0 = malloc(sizeof(double) * 3 * (size_t)(nf * np));
  double* x1 = malloc(sizeof(double) * 3 * (size_t)(nf * np));
  GD_CHECK(gd_c3d_read_points(c0, 0, nf, x0, NULL, NULL) == GD_OK);

  /* 1. the parameter section runs past its declared block count but ends
   * before the data start (Vicon Workstation 5.2): every parameter read */
  memcpy(b, orig, n);
  b[512 + 2] = 2;
  gdC3d* c = open_repaired(b, n, "short block count", "past its declared 2 blocks");
  if (c) {
    GD_CHECK_EQ_INT(gd_c3d_info(c)->param_count, in0->param_count);
    GD_CHECK(gd_c3d_read_points(c, 0, nf, x1, NULL, NULL) == GD_OK);
    GD_CHECK(!memcmp(x0, x1, sizeof(double) * 3 * (size_t)(nf * np)));
    printf("repaired: %s\n", gd_c3d_warnings(c));
    gd_c3d_close(c);
  }
  /* ... but not one that runs into the data */
  memcpy(b, orig, n);
  put16le(b + 16, 4);
  b[512 + 2] = 2;
  expect_error(b, n, "parameters into the data", GD_ERR_FORMAT);

  /* 2. a parameter whose dimensions overrun its record: an unused one is
   * dropped (here ANALOG:DESCRIPTIONS, [50,30] made [50,255]) */
  memcpy(b, orig, n);
  size_t r = record_of(c0, b, n, "ANALOG", "DESCRIPTIONS");
  GD_CHECK(r > 0);
  if (r) {
    size_t dims = r + 2 + 12 + 2 + 2;
    GD_CHECK_EQ_INT(b[dims - 1], 2);
    b[dims + 1] = 255;
    c = open_repaired(b, n, "overrun ANALOG:DESCRIPTIONS", "ANALOG:DESCRIPTIONS [50,255] needs 12750 bytes");
    if (c) {
      GD_CHECK(gd_c3d_param(c, "ANALOG", "DESCRIPTIONS") == NULL);
      GD_CHECK_EQ_INT(gd_c3d_info(c)->param_count, in0->param_count - 1);
      GD_CHECK_EQ_INT(gd_c3d_info(c)->analog_count, in0->analog_count);
      GD_CHECK(!strcmp(gd_c3d_analog_units(c, 2), gd_c3d_analog_units(c0, 2)));
      gd_c3d_close(c);
    }
  }
  /* ANALOG:UNITS [8,30] made [8,200], overrunning, with ANALOG:USED 0 (the analog data are
   * then read as nothing): ignored */
  memcpy(b, orig, n);
  size_t ru = record_of(c0, b, n, "ANALOG", "UNITS"), ra = record_of(c0, b, n, "ANALOG", "USED");
  GD_CHECK(ru > 0 && ra > 0);
  if (ru && ra) {
    b[ru + 2 + 5 + 2 + 2 + 1] = 200;
    put16le(b + ra + 2 + 4 + 2 + 2, 0);
    put16le(b + 4, 0); /* header: no analog words */
    c = open_repaired(b, n, "overrun ANALOG:UNITS, USED 0", "(ANALOG:USED is 0)");
    if (c) {
      GD_CHECK_EQ_INT(gd_c3d_info(c)->analog_count, 0);
      gd_c3d_close(c);
    }
    /* ANALOG:SCALE overrunning while the channels are in use: refused (the
     * analog values cannot be decoded without it) */
    memcpy(b, orig, n);
    size_t rs = record_of(c0, b, n, "ANALOG", "SCALE");
    GD_CHECK(rs > 0);
    if (rs) {
      b[rs + 2 + 5 + 2 + 2] = 250;
      expect_error(b, n, "overrun ANALOG:SCALE", GD_ERR_FORMAT);
      char err[512] = "";
      gdC3d* d = NULL;
      gd_c3d_open_memory(&d, b, n, "bad.c3d", err, sizeof err);
      GD_CHECK_MSG(strstr(err, "ANALOG:SCALE [250] needs 1000 bytes") && strstr(err, "cannot be decoded"), "%s", err);
    }
  }

  /* 3. fewer whole frames than POINT:FRAMES: the frames present are read */
  {
    size_t fb = (size_t)np * 8 + (size_t)in0->analog_count * (size_t)in0->analog_per_frame * 2;
    size_t cut = (size_t)(in0->data_start - 1) * 512 + 100 * fb + fb / 2;
    c = open_repaired(orig, cut, "truncated data", "holds 100 whole frames of the 142 declared");
    if (c) {
      GD_CHECK_EQ_INT(gd_c3d_info(c)->frame_count, 100);
      GD_CHECK(gd_c3d_read_points(c, 0, 100, x1, NULL, NULL) == GD_OK);
      GD_CHECK(!memcmp(x0, x1, sizeof(double) * 3 * (size_t)(100 * np)));
      /* said in the converted table's metadata too */
      gdTable* t = NULL;
      GD_CHECK(gd_c3d_points_table(c, 1, &t, NULL, 0) == GD_OK);
      const char* w = t ? gd_table_meta(t, "c3d_warnings") : NULL;
      GD_CHECK(w && strstr(w, "whole frames"));
      gd_table_free(t);
      gd_c3d_close(c);
    }
  }

  /* time convention: frame f at start_time + f / rate, start_time =
   * (first frame - 1) / rate, 0 when the first frame is numbered 0; the
   * table's time column agrees */
  for (int first = 0; first <= 3; first += 3) {
    memcpy(b, orig, n);
    put16le(b + 6, (unsigned)first);
    put16le(b + 8, (unsigned)(first + nf - 1));
    gdC3d* d = NULL;
    GD_CHECK(gd_c3d_open_memory(&d, b, n, "first.c3d", NULL, 0) == GD_OK);
    if (!d) continue;
    const gdC3dInfo* in = gd_c3d_info(d);
    GD_CHECK_EQ_INT(in->first_frame, first);
    GD_CHECK_NEAR(in->start_time, first ? (first - 1) / 50.0 : 0.0, 1e-12);
    gdTable* t = NULL;
    GD_CHECK(gd_c3d_points_table(d, 1, &t, NULL, 0) == GD_OK);
    if (t) {
      GD_CHECK_NEAR(t->col[1].v[0], in->start_time, 1e-12);
      GD_CHECK_NEAR(t->col[1].v[10], in->start_time + 10 / 50.0, 1e-12);
      GD_CHECK_NEAR(t->col[0].v[0], first, 0);
    }
    gd_table_free(t);
    gd_c3d_close(d);
  }
  free(x0);
  free(x1);
out:
  gd_c3d_close(c0);
  free(b);
  free(orig);
}

static void test_nomem(void) {
  size_t n;
  unsigned char* orig = slurp(gd_test_path(S "sample_03/gait-pig.c3d"), &n);
  if (!orig) return;
  gdi_alloc_reset_counters();
  gdC3d* c = NULL;
  GD_CHECK(gd_c3d_open_memory(&c, orig, n, "g.c3d", NULL, 0) == GD_OK);
  long total = gdi_alloc_count();
  gd_c3d_close(c);
  GD_CHECK_EQ_INT(gdi_alloc_outstanding(), 0);
  long bad = 0;
  for (long k = 1; k <= total; k++) {
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(k);
    c = NULL;
    char err[128] = "";
    gdStatus s = gd_c3d_open_memory(&c, orig, n, "g.c3d", err, sizeof err);
    gdi_alloc_fail_at(0);
    if (s != GD_ERR_NOMEM || c != NULL || gdi_alloc_outstanding() != 0) bad++;
    gd_c3d_close(c);
  }
  GD_CHECK_MSG(bad == 0, "%ld of %ld failure points misbehaved", bad, total);
  free(orig);
}

static void test_args(void) {
  gdC3d* c = (gdC3d*)1;
  char err[128] = "";
  GD_CHECK(gd_c3d_open(&c, "/nonexistent/x.c3d", err, sizeof err) == GD_ERR_IO);
  GD_CHECK(c == NULL && strstr(err, "/nonexistent/x.c3d"));
  GD_CHECK(gd_c3d_open(NULL, "x", NULL, 0) == GD_ERR_ARG);
  gd_c3d_close(NULL);
  GD_CHECK(gd_c3d_info(NULL) == NULL);
}

int main(void) {
  test_args();
  test_synthetic();
  GD_REQUIRE_DATA();
  test_headers();
  test_walk1();
  test_eb015();
  test_gait_pig();
  test_type2_type4();
  test_malformed();
  test_repairs();
  test_nomem();
  return gd_test_result();
}
