/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of src/core/integrate.c: energy conservation of the undamped double
 * pendulum (RK4, 10 s at 1 kHz), the small-angle period of a single pendulum,
 * 4th-order convergence, semi-implicit Euler, failure handling, and that the
 * per-sample dynamics never touch the heap (this program is linked with
 * -Wl,--wrap=malloc,... so every allocation is counted); the inlined sin/cos
 * and atan2 kernels (src/core/trig_internal.h) against libm, and the fused RK4
 * step against RK4 composed of gd_forward calls. */
#include "dyn_models.h"
#include "core/dynamics_internal.h"
#include "core/internal.h"
#include "test.h"

/* counting shims (GNU ld --wrap, tests/CMakeLists.txt) */
void* __real_malloc(size_t n);
void* __real_calloc(size_t n, size_t k);
void* __real_realloc(void* p, size_t n);
void* __wrap_malloc(size_t n);
void* __wrap_calloc(size_t n, size_t k);
void* __wrap_realloc(void* p, size_t n);
static long n_heap = 0;
void* __wrap_malloc(size_t n) {
  n_heap++;
  return __real_malloc(n);
}
void* __wrap_calloc(size_t n, size_t k) {
  n_heap++;
  return __real_calloc(n, k);
}
void* __wrap_realloc(void* p, size_t n) {
  n_heap++;
  return __real_realloc(p, n);
}

static double total_energy(const gdModel* m, const gdData* d) {
  double E[2];
  gd_energy(m, d, E);
  return E[0] + E[1];
}

/* undamped passive swing: |ΔE|/E < 1e-6 over 10 s at 1 kHz */
static void test_energy_rk4(void) {
  gdModel m = dyn_leg_model();
  gdData d;
  gd_data_init(&d);
  d.q[0] = 0.7;  /* 40° hip flexion */
  d.q[1] = -0.2; /* shank swung forward */
  d.qd[1] = 3.0;
  const double E0 = total_energy(&m, &d);
  double worst = 0;
  for (int k = 0; k < 10000; k++) {
    GD_CHECK_EQ_INT(gd_integrate_rk4(&m, &d, 1e-3), GD_OK);
    worst = fmax(worst, fabs(total_energy(&m, &d) - E0) / E0);
  }
  printf("RK4 10 s at 1 kHz: energy drift %.3g relative (E0 = %.4g J)\n", worst, E0);
  GD_CHECK(worst < 1e-6);
  GD_CHECK_NEAR(d.time, 10.0, 1e-9);
  GD_CHECK_EQ_INT(d.index, 10000);
  GD_CHECK_EQ_INT(d.warning[GD_WARN_NONFINITE].count, 0);
}

/* a (near-)massless shank leaves a compound pendulum: T = 2π sqrt(I_pivot / (m g a)) */
static void test_pendulum_period(void) {
  gdModel m = dyn_leg_model();
  m.shank.mass = 1e-7;
  m.shank.inertia = 1e-9;
  dyn_fill_derived(&m);
  const double Ipivot = m.thigh.mass * m.thigh.com * m.thigh.com + m.thigh.inertia;
  const double T = 2 * M_PI * sqrt(Ipivot / (m.thigh.mass * m.gravity * m.thigh.com));
  gdData d;
  gd_data_init(&d);
  d.q[0] = 0.01;
  const double dt = 1e-4;
  double prev = d.q[0], first = -1, last = -1;
  int crossings = 0;
  for (int k = 0; k < 200000 && crossings < 11; k++) {
    GD_CHECK_EQ_INT(gd_integrate_rk4(&m, &d, dt), GD_OK);
    /* downward zero crossings of θt, linearly interpolated */
    if (prev > 0 && d.q[0] <= 0) {
      const double tc = d.time - dt * d.q[0] / (d.q[0] - prev);
      if (first < 0) first = tc;
      last = tc;
      crossings++;
    }
    prev = d.q[0];
  }
  const double Tm = (last - first) / (crossings - 1);
  printf("single pendulum: period %.8f s, expected %.8f s (rel %.2g)\n", Tm, T, fabs(Tm - T) / T);
  GD_CHECK_EQ_INT(crossings, 11);
  /* the finite amplitude θ0 = 0.01 rad lengthens it by θ0²/16 = 6.25e-6 */
  GD_CHECK_NEAR(Tm, T * (1 + 0.01 * 0.01 / 16), 1e-6 * T);
  GD_CHECK(fabs(Tm - T) > 3e-6 * T);
}

/* local error of one RK4 step is O(dt⁵): halving dt divides it by about 32 */
static void test_order(void) {
  gdModel m = dyn_leg_model();
  gdData d0;
  gd_data_init(&d0);
  d0.q[0] = 0.8, d0.q[1] = 0.3, d0.qd[0] = -2.0, d0.qd[1] = 1.0;
  d0.tau_hip = 3.0;
  double err[3];
  for (int r = 0; r < 3; r++) {
    const double h = 0.04 / (1 << r);
    gdData a = d0, ref = d0;
    gd_integrate_rk4(&m, &a, h);
    for (int k = 0; k < 1000; k++) gd_integrate_rk4(&m, &ref, h / 1000);
    err[r] = hypot(a.q[0] - ref.q[0], a.q[1] - ref.q[1]);
  }
  printf("RK4 one-step errors %.3g, %.3g, %.3g: ratios %.1f, %.1f (32 for O(dt^5))\n", err[0],
         err[1], err[2], err[0] / err[1], err[1] / err[2]);
  GD_CHECK(err[0] / err[1] > 24 && err[0] / err[1] < 40);
  GD_CHECK(err[1] / err[2] > 24 && err[1] / err[2] < 40);
}

/* semi-implicit Euler: bounded energy error, 1st order */
static void test_euler(void) {
  gdModel m = dyn_leg_model();
  gdData d;
  gd_data_init(&d);
  d.q[0] = 0.7, d.q[1] = -0.2;
  const double E0 = total_energy(&m, &d);
  double worst = 0;
  for (int k = 0; k < 10000; k++) {
    GD_CHECK_EQ_INT(gd_integrate_euler(&m, &d, 1e-3), GD_OK);
    worst = fmax(worst, fabs(total_energy(&m, &d) - E0) / E0);
  }
  printf("semi-implicit Euler 10 s at 1 kHz: energy error %.3g relative\n", worst);
  GD_CHECK(worst < 2e-2);
  GD_CHECK(worst > 1e-7); /* it is first order: not as good as RK4 */
}

/* bad dt, non-finite inputs and results: state untouched, warning counted */
static void test_failures(void) {
  gdModel m = dyn_leg_model();
  gdData d;
  gd_data_init(&d);
  d.q[0] = 0.3;
  GD_CHECK_EQ_INT(gd_integrate_rk4(&m, &d, 0.0), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_integrate_rk4(&m, &d, NAN), GD_ERR_ARG);
  GD_CHECK_EQ_INT(gd_integrate_euler(&m, &d, -1.0), GD_ERR_ARG);
  for (int k = 0; k < 5; k++) gd_integrate_rk4(&m, &d, 1e-3);
  const gdData before = d;
  d.tau_hip = NAN;
  GD_CHECK_EQ_INT(gd_integrate_rk4(&m, &d, 1e-3), GD_ERR_NONFINITE);
  GD_CHECK_EQ_INT(d.warning[GD_WARN_NONFINITE].count, 1);
  GD_CHECK_EQ_INT(d.warning[GD_WARN_NONFINITE].last_index, 5);
  GD_CHECK_NEAR(d.q[0], before.q[0], 0);
  GD_CHECK_NEAR(d.qd[1], before.qd[1], 0);
  GD_CHECK_NEAR(d.time, before.time, 0);
  GD_CHECK_EQ_INT(d.index, 5);
  /* a finite but enormous torque overflows inside the step */
  d.tau_hip = 1e306;
  GD_CHECK_EQ_INT(gd_integrate_rk4(&m, &d, 1.0), GD_ERR_NONFINITE);
  GD_CHECK_EQ_INT(d.warning[GD_WARN_NONFINITE].count, 2);
  GD_CHECK(isfinite(d.q[0]) && isfinite(d.qd[0]));
  d.tau_hip = 1e306;
  GD_CHECK_EQ_INT(gd_integrate_euler(&m, &d, 1e5), GD_ERR_NONFINITE);
  GD_CHECK(isfinite(d.q[0]) && isfinite(d.qd[0]));
}

/* the per-sample pipeline and the batch path allocate nothing */
static void test_no_heap(void) {
  /* positive control: the shim sees an allocation made inside the library */
  long h0 = n_heap;
  void* p = gdi_malloc(16);
  gdi_free(p);
  GD_CHECK_EQ_INT(n_heap - h0, 1);

  gdModel m = dyn_leg_model();
  m.damper = gd_damper_default;
  gdData d;
  gd_data_init(&d);
  d.q[0] = 0.5;
  d.valve = 0.4;
  enum { N = 1000 };
  static double a[6][N], th[N], tk[N];
  for (int i = 0; i < N; i++)
    for (int k = 0; k < 6; k++) a[k][i] = dyn_uniform(-2, 2);
  h0 = n_heap;
  for (int k = 0; k < 5000; k++) {
    gd_integrate_rk4(&m, &d, 1e-3);
    gd_integrate_euler(&m, &d, 1e-4);
    gd_inverse(&m, &d);
    gd_check_fwdinv(&m, &d);
  }
  gd_inverse_batch(&m, N, a[0], a[1], a[2], a[3], a[4], a[5], NULL, th, tk);
  printf("per-sample dynamics, 20000 calls + a batch of %d: %ld heap allocations\n", N,
         n_heap - h0);
  GD_CHECK_EQ_INT(n_heap - h0, 0);
}

/* |a − b| in units in the last place of b (b != 0) */
static double ulp_err(double a, double b) {
  if (a == b) return 0;
  const double u = nextafter(fabs(b), INFINITY) - fabs(b);
  return fabs(a - b) / u;
}

/* gdi_sincos within 1 ulp of libm sin and cos, gdi_atan2 within 2 ulp of
 * atan2; the inputs they hand to libm (and signed zeros) bit for bit */
static void test_trig_kernels(void) {
  double es = 0, ec = 0, ea = 0;
  for (long i = 0; i < 400000; i++) {
    double x;
    if (i < 200000) x = -20.0 + 40.0 * (double)i / 2e5; /* every angle of the leg */
    else if (i < 300000) x = dyn_uniform(-1e5, 1e5);
    else x = nextafter(1.5707963267948966 * (double)(i % 64 - 32), (i & 1) ? 1e9 : -1e9);
    double s, c;
    gdi_sincos(x, &s, &c);
    const double a = ulp_err(s, sin(x)), b = ulp_err(c, cos(x));
    if (a > es) es = a;
    if (b > ec) ec = b;
  }
  for (long i = 0; i < 400000; i++) {
    double y = dyn_uniform(-2, 2), x = dyn_uniform(-2, 2);
    if (i % 3 == 0) y *= 1e-6;
    if (i % 7 == 0) x *= 1e-9;
    const double a = ulp_err(gdi_atan2(y, x), atan2(y, x));
    if (a > ea) ea = a;
  }
  printf("inlined kernels against libm: sin %.2f, cos %.2f, atan2 %.2f ulp at most\n", es, ec,
         ea);
  GD_CHECK(es <= 1.0 && ec <= 1.0 && ea <= 2.0);
  /* signed zeros, infinities, NaN and huge arguments */
  const double sx[] = {0.0, -0.0, 1e-300, -1e-300, 4.9e-324, 1e6, -3e7, INFINITY, NAN};
  for (int k = 0; k < 9; k++) {
    double s, c;
    gdi_sincos(sx[k], &s, &c);
    GD_CHECK(isnan(sx[k]) || isinf(sx[k]) ? isnan(s) && isnan(c)
                                          : s == sin(sx[k]) && signbit(s) == signbit(sin(sx[k])) &&
                                                c == cos(sx[k]));
  }
  const double sp[][2] = {{0, 1},   {-0.0, 1},     {0, -1},   {-0.0, -1},     {1, 0},
                          {1, -0.0}, {-1, 0},      {0, 0},    {-0.0, -0.0},   {INFINITY, 1},
                          {1, INFINITY}, {-INFINITY, -INFINITY}, {1e-300, 1e300}, {3, -3}};
  for (int k = 0; k < 14; k++) {
    const double a = gdi_atan2(sp[k][0], sp[k][1]), b = atan2(sp[k][0], sp[k][1]);
    GD_CHECK(a == b && signbit(a) == signbit(b));
  }
  GD_CHECK(isnan(gdi_atan2(NAN, 1)) && isnan(gdi_atan2(1, NAN)));
}

/* RK4 of four gd_forward calls (the definition of the step) */
static gdStatus rk4_reference(const gdModel* m, gdData* d, double dt) {
  gdData s = *d;
  double q0[2] = {d->q[0], d->q[1]}, v0[2] = {d->qd[0], d->qd[1]}, ka[4][2], kv[4][2];
  const double c[4] = {0, 0.5 * dt, 0.5 * dt, dt};
  for (int j = 0; j < 4; j++) {
    for (int i = 0; i < 2; i++) {
      s.q[i] = q0[i] + (j ? c[j] * kv[j - 1][i] : 0.0);
      s.qd[i] = v0[i] + (j ? c[j] * ka[j - 1][i] : 0.0);
      kv[j][i] = s.qd[i];
    }
    const gdStatus st = gd_forward(m, &s);
    if (st != GD_OK) return st;
    ka[j][0] = s.qdd[0], ka[j][1] = s.qdd[1];
  }
  for (int i = 0; i < 2; i++) {
    d->q[i] = q0[i] + dt / 6.0 * (kv[0][i] + 2.0 * kv[1][i] + 2.0 * kv[2][i] + kv[3][i]);
    d->qd[i] = v0[i] + dt / 6.0 * (ka[0][i] + 2.0 * ka[1][i] + 2.0 * ka[2][i] + ka[3][i]);
  }
  for (int w = 0; w < GD_NWARNING; w++) d->warning[w] = s.warning[w];
  d->time += dt;
  d->index++;
  /* the new knee against the model's range (dynamics.h) */
  const double k = d->q[0] + d->q[1];
  if (k < m->knee_min || k > m->knee_max)
    d->warning[GD_WARN_KNEE_RANGE].count++, d->warning[GD_WARN_KNEE_RANGE].last_index = d->index;
  if (k < 0.0)
    d->warning[GD_WARN_HYPEREXTENSION].count++,
        d->warning[GD_WARN_HYPEREXTENSION].last_index = d->index;
  return GD_OK;
}

/* the fused step (shared trigonometry, rotated stage angles, hoisted damper
 * constants) equals RK4 of gd_forward to rounding: both damper laws, a
 * clamped valve, a moving hip, fast and slow swings, 1 ms and 20 ms steps */
static void test_rk4_fused(void) {
  double worst = 0;
  for (int c = 0; c < 6; c++) {
    gdModel m = dyn_leg_model();
    m.damper = gd_damper_default;
    if (c == 1) m.damper.law = GD_DAMPER_VISCOUS;
    if (c == 2) m.damper.law = GD_DAMPER_NONE;
    if (c == 3) m.damper.friction = 0;
    gdData a;
    gd_data_init(&a);
    a.q[0] = -0.2, a.q[1] = 0.9, a.qd[0] = 2.5, a.qd[1] = 1.5;
    if (c == 4) a.qd[0] = 40.0, a.qd[1] = -30.0; /* stage angles beyond the rotation bound */
    a.valve = c == 1 ? 0.001 : 0.6;               /* 0.001: clamped and counted */
    if (c == 5) a.hip_acc[0] = 2.0, a.hip_acc[1] = -3.0;
    gdData b = a;
    const double dt = c == 4 ? 0.02 : 1e-3;
    for (int k = 0; k < 1000; k++) {
      a.tau_knee = b.tau_knee = 3.0 * sin(0.01 * k);
      a.tau_hip = b.tau_hip = 5.0 * cos(0.013 * k);
      GD_CHECK_EQ_INT(gd_integrate_rk4(&m, &a, dt), GD_OK);
      GD_CHECK_EQ_INT(rk4_reference(&m, &b, dt), GD_OK);
      for (int i = 0; i < 2; i++) {
        const double e = fmax(fabs(a.q[i] - b.q[i]), 1e-2 * fabs(a.qd[i] - b.qd[i]));
        if (e > worst) worst = e;
      }
    }
    for (int w = 0; w < GD_NWARNING; w++) {
      GD_CHECK_EQ_INT(a.warning[w].count, b.warning[w].count);
      GD_CHECK_EQ_INT(a.warning[w].last_index, b.warning[w].last_index);
    }
    GD_CHECK(c != 1 || a.warning[GD_WARN_VALVE].count == 4000);
    /* the derived fields describe the start of the last step */
    gdData f = a, g = a;
    GD_CHECK_EQ_INT(gd_integrate_rk4(&m, &g, dt), GD_OK);
    GD_CHECK_EQ_INT(gd_forward(&m, &f), GD_OK);
    for (int i = 0; i < 4; i++) GD_CHECK_NEAR(g.M[i], f.M[i], 1e-14);
    for (int i = 0; i < 2; i++) {
      GD_CHECK_NEAR(g.c[i], f.c[i], 1e-12 * (1 + fabs(f.c[i])));
      GD_CHECK_NEAR(g.g[i], f.g[i], 1e-13 * (1 + fabs(f.g[i])));
      GD_CHECK_NEAR(g.qdd[i], f.qdd[i], 1e-12 * (1 + fabs(f.qdd[i])));
    }
    GD_CHECK_NEAR(g.tau_damper, f.tau_damper, 1e-12 * (1 + fabs(f.tau_damper)));
  }
  printf("fused RK4 against RK4 of gd_forward, 6 x 1000 steps: worst |dq| (or |dqd|/100) %.3g\n",
         worst);
  GD_CHECK(worst < 1e-12);
}

int main(void) {
  test_no_heap();
  test_energy_rk4();
  test_pendulum_period();
  test_order();
  test_euler();
  test_failures();
  test_trig_kernels();
  test_rk4_fused();
  /* numerical health: a passive swing released with the knee hyperextended
   * counts the knee-range warnings at the steps where they happen, and a
   * state inside the range counts none */
  {
    gdModel mk = dyn_leg_model();
    mk.knee_min = -0.1;
    mk.knee_max = 2.4;
    gdData dk;
    gd_data_init(&dk);
    dk.q[0] = 0.3;
    dk.q[1] = -0.6; /* knee -0.3 rad */
    GD_CHECK(gd_integrate_rk4(&mk, &dk, 1e-3) == GD_OK);
    GD_CHECK(dk.warning[GD_WARN_KNEE_RANGE].count == 1);
    GD_CHECK(dk.warning[GD_WARN_HYPEREXTENSION].count == 1);
    GD_CHECK_EQ_INT(dk.warning[GD_WARN_KNEE_RANGE].last_index, 1);
    gd_data_init(&dk);
    dk.q[0] = 0.3;
    dk.q[1] = 0.2;
    for (int i = 0; i < 10; i++) GD_CHECK(gd_integrate_rk4(&mk, &dk, 1e-3) == GD_OK);
    GD_CHECK(dk.warning[GD_WARN_KNEE_RANGE].count == 0);
    GD_CHECK(gd_inverse(&mk, &dk) == GD_OK);
    GD_CHECK(dk.warning[GD_WARN_KNEE_RANGE].count == 0);
    dk.q[1] = 2.5; /* knee 2.8 rad, beyond knee_max */
    GD_CHECK(gd_inverse(&mk, &dk) == GD_OK);
    GD_CHECK(dk.warning[GD_WARN_KNEE_RANGE].count == 1);
  }
  return gd_test_result();
}
