/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the C3D reader (gd_c3d_open_memory) and everything that
 * reads a parsed file: parameters, labels, points, analog, events, force
 * plates and the points table. */
#include <string.h>

#include "fuzz_common.h"
#include "gaitdyn/io/c3d.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  gdC3d* c = NULL;
  char err[512] = "";
  gdStatus s = gd_c3d_open_memory(&c, data, size, "fuzz.c3d", err, sizeof err);
  if (s != GD_OK) {
    GD_FUZZ_REQUIRE(c == NULL);
    GD_FUZZ_REQUIRE(err[0] != '\0');
    return 0;
  }
  const gdC3dInfo* in = gd_c3d_info(c);
  GD_FUZZ_REQUIRE(in != NULL);
  /* groups, parameters and their strings */
  for (int i = 0; i < in->group_count; i++) {
    const char* d = NULL;
    int id = 0, locked = 0;
    GD_FUZZ_REQUIRE(gd_c3d_group(c, i, &d, &id, &locked) != NULL);
  }
  char buf[256];
  for (int i = 0; i < in->param_count; i++) {
    const gdC3dParam* p = gd_c3d_param_at(c, i);
    GD_FUZZ_REQUIRE(p != NULL);
    for (size_t k = 0; k < 4; k++) (void)gd_c3d_param_string(p, k, buf, sizeof buf);
  }
  for (int i = 0; i < in->point_count; i++) GD_FUZZ_REQUIRE(gd_c3d_point_label(c, i) != NULL);
  for (int i = 0; i < in->analog_count; i++) {
    GD_FUZZ_REQUIRE(gd_c3d_analog_label(c, i) != NULL);
    GD_FUZZ_REQUIRE(gd_c3d_analog_units(c, i) != NULL);
  }
  (void)gd_c3d_point_find(c, "RKNE");
  /* data, within a memory budget */
  double np = (double)in->frame_count * (in->point_count > 0 ? in->point_count : 0);
  if (np > 0 && np < 2e6) {
    double* xyz = malloc((size_t)np * 3 * sizeof *xyz);
    double* res = malloc((size_t)np * sizeof *res);
    int* cam = malloc((size_t)np * sizeof *cam);
    if (xyz && res && cam) (void)gd_c3d_read_points(c, 0, in->frame_count, xyz, res, cam);
    free(xyz);
    free(res);
    free(cam);
  }
  long ns = in->frame_count * (long)(in->analog_per_frame > 0 ? in->analog_per_frame : 0);
  double na = (double)ns * (in->analog_count > 0 ? in->analog_count : 0);
  if (na > 0 && na < 4e6) {
    double* a = malloc((size_t)na * sizeof *a);
    if (a) (void)gd_c3d_read_analog(c, 0, ns, a);
    free(a);
  }
  for (int i = 0; i < in->event_count; i++) {
    gdC3dEvent e;
    (void)gd_c3d_event(c, i, &e);
  }
  for (int i = 0; i < in->force_plate_count && i < 16; i++) {
    gdC3dPlate p;
    if (gd_c3d_plate(c, i, &p) != GD_OK) continue;
    if (ns > 0 && ns < 1000000) {
      double* fm = malloc((size_t)ns * 9 * sizeof *fm);
      if (fm) (void)gd_c3d_read_plate(c, i, 0, ns, 10.0, fm, fm + 3 * ns, fm + 6 * ns);
      free(fm);
    }
  }
  /* the points table: frame, time_s, then x/y/z triples */
  if (np < 2e6) {
    gdTable* t = NULL;
    s = gd_c3d_points_table(c, 1, &t, err, sizeof err);
    if (s == GD_OK) {
      gd_fuzz_check_table(t);
      GD_FUZZ_REQUIRE(t->ncols >= 2 && (t->ncols - 2) % 3 == 0);
    } else {
      GD_FUZZ_REQUIRE(t == NULL && err[0] != '\0');
    }
    gd_table_free(t);
  }
  gd_c3d_close(c);
  return 0;
}
