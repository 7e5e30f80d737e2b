/* SPDX-License-Identifier: GPL-3.0-or-later */
/* no heap use in the real-time step functions.
 *
 * This executable is linked with -Wl,--wrap=malloc,--wrap=calloc,
 * --wrap=realloc,--wrap=free (tests/CMakeLists.txt): every call to these
 * from the library's objects (and this file) goes through the counting
 * shims below. The step loops of every controller type, the PD tracker and
 * the closed-loop swing step run under the counter, which must stay at 0.
 * A positive control (one gdi_malloc through the library) shows the shim
 * really counts. The state sizes are printed. */
#include <stddef.h>
#include <string.h>

#include "gaitdyn/core/control.h"
#include "gaitdyn/core/dynamics.h"
#include "gaitdyn/core/model.h"
#include "gaitdyn/core/preset.h"
#include "gaitdyn/trial/swing.h"
#include "core/internal.h"
#include "test.h"

/* counting shims (GNU ld --wrap) */
void* __real_malloc(size_t n);
void* __real_calloc(size_t n, size_t m);
void* __real_realloc(void* p, size_t n);
void __real_free(void* p);
void* __wrap_malloc(size_t n);
void* __wrap_calloc(size_t n, size_t m);
void* __wrap_realloc(void* p, size_t n);
void __wrap_free(void* p);

static long n_alloc = 0, n_free = 0;
void* __wrap_malloc(size_t n) {
  n_alloc++;
  return __real_malloc(n);
}
void* __wrap_calloc(size_t n, size_t m) {
  n_alloc++;
  return __real_calloc(n, m);
}
void* __wrap_realloc(void* p, size_t n) {
  n_alloc++;
  return __real_realloc(p, n);
}
void __wrap_free(void* p) {
  if (p) n_free++;
  __real_free(p);
}

/* one controller type over 20000 samples of synthetic gait */
static long run_controller(int type, int set_b) {
  static gdCtrlSettings s;
  s = gd_ctrl_default_settings;
  s.type = type;
  if (set_b) s.imp = gd_imp_set_b;
  gdController c;
  gdCtrlCommand o;
  GD_CHECK_EQ_INT(gd_ctrl_init(&c, &s), GD_OK);
  int transitions = 0;
  long before = n_alloc;
  for (int i = 0; i < 20000; i++) {
    double t = i * 1e-3, ph = fmod(t, 1.0);
    gdCtrlSample x;
    memset(&x, 0, sizeof x);
    x.thigh_angle = (gdReal)(0.4 * sin(6.283 * t));
    x.thigh_rate = (gdReal)(2.5 * cos(6.283 * t));
    x.knee_angle = (gdReal)(0.1 + 1.0 * (ph > 0.55) * sin(3.1416 * (ph - 0.55) / 0.45));
    x.knee_rate = (gdReal)(7.0 * (ph > 0.55) * cos(3.1416 * (ph - 0.55) / 0.45));
    x.ankle_angle = (gdReal)(0.2 * sin(6.283 * t + 1));
    x.ankle_rate = (gdReal)(1.2 * cos(6.283 * t + 1));
    x.load = (gdReal)(ph < 0.6 ? 700 : 0);
    x.knee_ref = (gdReal)(0.3 * sin(6.283 * t));
    gd_ctrl_step(&c, &x, &o);
    transitions += o.changed;
  }
  long used = n_alloc - before;
  printf("  %-10s%s 20000 steps, %4d transitions: %ld allocations\n", gd_ctrl_type_str(type),
         set_b ? " B" : "  ", transitions, used);
  GD_CHECK(type == GD_CTRL_PASSIVE || type == GD_CTRL_PD || transitions > 10);
  return used;
}

int main(void) {
  /* positive control: the shim sees an allocation made inside the library */
  long a0 = n_alloc;
  void* p = gdi_malloc(64);
  GD_CHECK(p != NULL);
  gdi_free(p);
  GD_CHECK_MSG(n_alloc == a0 + 1, "the malloc shim did not count (got %ld)", n_alloc - a0);

  /* controllers */
  for (int type = 0; type < GD_NCTRLTYPE; type++) GD_CHECK_EQ_INT(run_controller(type, 0), 0);
  GD_CHECK_EQ_INT(run_controller(GD_CTRL_IMPEDANCE, 1), 0);

  /* pd tracker */
  gdPdTrack pd;
  gd_pdtrack_init(&pd, &gd_pdtrack_default_settings);
  long before = n_alloc;
  gdReal acc = 0;
  for (int i = 0; i < 20000; i++) acc += gd_pdtrack_step(&pd, (gdReal)sin(i * 1e-3), 0, 0, 0, 0);
  GD_CHECK_EQ_INT(n_alloc - before, 0);
  GD_CHECK(acc == acc);

  /* closed-loop swing: the per-step function (dynamics + damper + controller) */
  gdModel m;
  GD_CHECK_EQ_INT(gd_model_preset(&m, "winter75", NULL, 0), GD_OK);
  gdSwingSettings ss = gd_swing_default_settings;
  gdCtrlSettings cs = gd_ctrl_default_settings;
  gdSwingSim sim;
  GD_CHECK_EQ_INT(gd_swing_init(&sim, &m, &ss, &cs, NULL, 0), GD_OK);
  before = n_alloc;
  int steps = 0;
  while (gd_swing_step(&sim) == GD_OK && !sim.done) steps++;
  GD_CHECK_EQ_INT(n_alloc - before, 0);
  GD_CHECK(steps > 100);
  printf("  swing      %d closed-loop steps: %ld allocations\n", steps, n_alloc - before);

  printf("state sizes: gdController %zu bytes, gdPdTrack %zu bytes, gdCtrlSettings %zu bytes "
         "(const, may live in flash), gdSwingSim %zu bytes\n",
         sizeof(gdController), sizeof(gdPdTrack), sizeof(gdCtrlSettings), sizeof(gdSwingSim));
  GD_CHECK(sizeof(gdController) <= 256);
  return gd_test_result();
}
