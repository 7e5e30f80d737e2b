/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of actuator demand (src/trial/actuator.c) and its JSON files
 * (src/trial/motor_json.c, src/trial/actuator_json.c): energy per stride equals
 * the integral of power (closed forms), spring and damper work, RMS and peak
 * torque, motor margins, windows, errors, allocation failures. */
#include <math.h>

#include <cJSON.h>

#include "gaitdyn/trial/actuator.h"
#include "core/internal.h"
#include "test.h"

#define PI 3.14159265358979323846
#define N 2001

static double t[N], w[N], tau[N], td[N];

/* τ = A sin(x), ω = B cos(x + φ), x = 2π t / T over two periods */
static void make(double A, double B, double phi, double T) {
  for (int i = 0; i < N; i++) {
    t[i] = 2.0 * T * i / (N - 1);
    double x = 2 * PI * t[i] / T;
    tau[i] = A * sin(x);
    w[i] = B * cos(x + phi);
    td[i] = 0.0;
  }
}

static gdActuatorInput input(const double* hs, size_t nhs, const double* to, size_t nto,
                             gdActuatorWindow win) {
  gdActuatorInput in;
  memset(&in, 0, sizeof in);
  snprintf(in.label, sizeof in.label, "synthetic");
  in.speed = 1.2;
  in.n = N;
  in.time = t;
  in.velocity = w;
  in.torque = tau;
  in.heel_strike = hs;
  in.n_heel_strike = nhs;
  in.toe_off = to;
  in.n_toe_off = nto;
  in.window = win;
  return in;
}

/* the energy of each stride is the integral of power: closed form
 * W = ∫ A sin x · B cos(x + φ) dt = −A B T sin(φ) / 2 */
static void test_energy(void) {
  const double A = 30.0, B = 4.0, phi = 0.7, T = 1.1;
  make(A, B, phi, T);
  double hs[] = {0.0, T, 2 * T};
  gdActuatorInput in = input(hs, 3, NULL, 0, GD_WINDOW_STRIDE);
  gdActuatorResult* r = NULL;
  char err[256] = "";
  GD_CHECK(gd_actuator_run(&in, NULL, &r, err, sizeof err) == GD_OK);
  if (!r) return;
  GD_CHECK_EQ_INT(r->n_windows, 2);
  double want = -A * B * T * sin(phi) / 2.0;
  /* positive and negative parts by a fine midpoint rule of the exact power */
  double wp = 0, wn = 0;
  const int M = 200000;
  for (int i = 0; i < M; i++) {
    double x = 2 * PI * (i + 0.5) / M;
    double p = A * sin(x) * B * cos(x + phi) * T / M;
    if (p > 0) wp += p; else wn += p;
  }
  for (int k = 0; k < 2; k++) {
    const gdActuatorStride* s = &r->win[k];
    GD_CHECK_NEAR(s->work, want, 2e-3 * fabs(want));
    GD_CHECK_NEAR(s->work_pos + s->work_neg, s->work, 1e-12);
    GD_CHECK_NEAR(s->work_pos, wp, 2e-3 * wp);
    GD_CHECK_NEAR(s->work_neg, wn, 2e-3 * fabs(wn));
    GD_CHECK_NEAR(s->peak_torque, A, 1e-3);
    GD_CHECK_NEAR(s->rms_torque, A / sqrt(2.0), 1e-3);
    /* P = AB/2 [sin(2x + φ) − sin φ]: extremes AB/2 (±1 − sin φ) */
    GD_CHECK_NEAR(s->peak_power_pos, A * B / 2 * (1 - sin(phi)), 0.05);
    GD_CHECK_NEAR(s->peak_power_neg, -A * B / 2 * (1 + sin(phi)), 0.05);
    GD_CHECK_NEAR(s->peak_speed, B, 1e-3);
    GD_CHECK(isnan(s->damper_share));
  }
  GD_CHECK_NEAR(r->work.mean, want, 2e-3 * fabs(want));
  GD_CHECK(r->work.sd < 1e-6);
  /* the 101-point cycle of torque: A sin(2π c/100) */
  GD_CHECK_NEAR(r->cycle_torque[25], A, 1e-3);
  GD_CHECK_NEAR(r->cycle_torque[50], 0.0, 1e-6);
  GD_CHECK_NEAR(r->cycle_speed[0], B * cos(phi), 1e-6);
  GD_CHECK(r->n_points >= N);
  gd_actuator_free(r);

  /* the same integral of power on an irregular window */
  double a = gd_actuator_work(t, tau, N, 0.3, 0.3 + T / 2, NULL, NULL); /* ∫A sin over half a period from x0 */
  double x0 = 2 * PI * 0.3 / T;
  GD_CHECK_NEAR(a, A * T / (2 * PI) * (cos(x0) - cos(x0 + PI)), 1e-3);
}

/* a spring τ = −kθ with θ = a sin x: no net work per cycle, W+ = −W− = k a² */
static void test_spring_and_damper(void) {
  const double k = 50.0, amp = 0.5, T = 1.0;
  for (int i = 0; i < N; i++) {
    t[i] = 2.0 * T * i / (N - 1);
    double x = 2 * PI * t[i] / T;
    tau[i] = -k * amp * sin(x);
    w[i] = amp * 2 * PI / T * cos(x);
    td[i] = 0.0;
  }
  double hs[] = {0.0, T, 2 * T};
  gdActuatorInput in = input(hs, 3, NULL, 0, GD_WINDOW_STRIDE);
  gdActuatorResult* r = NULL;
  GD_CHECK(gd_actuator_run(&in, NULL, &r, NULL, 0) == GD_OK);
  if (r) {
    GD_CHECK(fabs(r->win[0].work) < 1e-6);
    GD_CHECK_NEAR(r->win[0].work_pos, k * amp * amp, 1e-3);
    GD_CHECK_NEAR(r->win[0].work_neg, -k * amp * amp, 1e-3);
  }
  gd_actuator_free(r);

  /* viscous damper τd = −c ω supplies all of the net torque: share 1, no actuator */
  const double c = 3.0;
  for (int i = 0; i < N; i++) tau[i] = td[i] = -c * w[i];
  in.damper_torque = td;
  GD_CHECK(gd_actuator_run(&in, NULL, &r, NULL, 0) == GD_OK);
  if (r) {
    double omega_amp = amp * 2 * PI / T;
    GD_CHECK(r->has_damper);
    GD_CHECK_NEAR(r->win[0].damper_work, -c * omega_amp * omega_amp * T / 2, 1e-3);
    GD_CHECK_NEAR(r->win[0].damper_share, 1.0, 1e-9);
    GD_CHECK(r->win[0].peak_torque < 1e-12 && fabs(r->win[0].work) < 1e-12);
    GD_CHECK_NEAR(r->win[0].damper_peak, c * omega_amp, 1e-3);
  }
  gd_actuator_free(r);
  /* half from the damper: the actuator does the other half of the negative work */
  for (int i = 0; i < N; i++) td[i] = -0.5 * c * w[i];
  GD_CHECK(gd_actuator_run(&in, NULL, &r, NULL, 0) == GD_OK);
  if (r) {
    GD_CHECK_NEAR(r->win[0].damper_share, 0.5, 1e-9);
    GD_CHECK_NEAR(r->win[0].work, r->win[0].damper_work, 1e-9);
  }
  gd_actuator_free(r);
}

static void test_motor(void) {
  /* joint: 30 N·m, 5 rad/s; φ = 0 puts the torque peak where ω = 0 */
  make(30.0, 5.0, 0.0, 1.0);
  double hs[] = {0.0, 1.0, 2.0};
  gdActuatorInput in = input(hs, 3, NULL, 0, GD_WINDOW_STRIDE);
  gdMotor m = {"test motor", 0.3, 1.0, 0.0, 5000.0 * 2 * PI / 60, 50.0, 0.8};
  gdActuatorResult* r = NULL;
  char err[256] = "";
  GD_CHECK(gd_actuator_run(&in, &m, &r, err, sizeof err) == GD_OK);
  if (r) {
    const gdActuatorCheck* c = &r->check;
    GD_CHECK(r->has_check);
    GD_CHECK_NEAR(c->joint_peak_torque, 40.0, 1e-9);
    GD_CHECK_NEAR(c->joint_cont_torque, 12.0, 1e-9);
    GD_CHECK_NEAR(c->joint_max_speed, 5000.0 * 2 * PI / 60 / 50, 1e-9);
    /* peak torque at ω = 0 counts as driving: 30 / (50 · 0.8) = 0.75 N·m */
    GD_CHECK_NEAR(c->motor_peak_torque, 0.75, 1e-6);
    GD_CHECK_NEAR(c->torque_margin, 0.25, 1e-6);
    GD_CHECK_NEAR(c->motor_peak_speed, 250.0, 1e-3);
    GD_CHECK_NEAR(c->speed_margin, 1.0 - 250.0 / (5000.0 * 2 * PI / 60), 1e-6);
    /* RMS between the back-driven and the driven scaling of A/√2 */
    double lo = 30.0 / sqrt(2.0) * 0.8 / 50, hi = 30.0 / sqrt(2.0) / (50 * 0.8);
    GD_CHECK(c->motor_rms_torque > lo && c->motor_rms_torque < hi);
    GD_CHECK(c->rms_margin < 0.0); /* ~0.46 N·m RMS > 0.3 N·m continuous */
    GD_CHECK(!c->pass);
    GD_CHECK(c->envelope_margin > -1 && c->envelope_margin < c->torque_margin + 1e-12);
  }
  gd_actuator_free(r);
  /* a larger continuous rating passes */
  m.continuous_torque = 0.6;
  GD_CHECK(gd_actuator_run(&in, &m, &r, err, sizeof err) == GD_OK);
  if (r) {
    GD_CHECK(r->check.rms_margin > 0 && r->check.pass);
    GD_CHECK(r->check.envelope_margin >= 0);
  }
  gd_actuator_free(r);
  /* a slow motor fails on speed and on the envelope */
  m.no_load_speed = 200.0;
  GD_CHECK(gd_actuator_run(&in, &m, &r, err, sizeof err) == GD_OK);
  if (r) GD_CHECK(r->check.speed_margin < 0 && r->check.envelope_margin < 0 && !r->check.pass);
  gd_actuator_free(r);
  /* invalid motor */
  m.efficiency = 1.5;
  GD_CHECK(gd_actuator_run(&in, &m, &r, err, sizeof err) == GD_ERR_ARG && strstr(err, "efficiency"));
}

static void test_windows(void) {
  make(10.0, 2.0, 0.3, 1.0);
  double hs[] = {0.0, 1.0, 2.0}, to[] = {0.6, 1.6};
  gdActuatorResult* r = NULL;
  char err[256] = "";
  gdActuatorInput in = input(hs, 3, to, 2, GD_WINDOW_SWING);
  GD_CHECK(gd_actuator_run(&in, NULL, &r, err, sizeof err) == GD_OK);
  if (r) {
    GD_CHECK_EQ_INT(r->n_windows, 2);
    GD_CHECK_NEAR(r->win[0].t0, 0.6, 1e-12);
    GD_CHECK_NEAR(r->win[0].t1, 1.0, 1e-12);
  }
  gd_actuator_free(r);
  in.window = GD_WINDOW_STANCE;
  GD_CHECK(gd_actuator_run(&in, NULL, &r, err, sizeof err) == GD_OK);
  if (r) GD_CHECK(r->n_windows == 2 && fabs(r->win[1].t1 - 1.6) < 1e-12);
  gd_actuator_free(r);
  /* swing + stance work = stride work */
  double sw = 0, st = 0, all = 0;
  in.window = GD_WINDOW_SWING;
  gd_actuator_run(&in, NULL, &r, NULL, 0);
  if (r) sw = r->win[0].work;
  gd_actuator_free(r);
  in.window = GD_WINDOW_STANCE;
  gd_actuator_run(&in, NULL, &r, NULL, 0);
  if (r) st = r->win[0].work;
  gd_actuator_free(r);
  in.window = GD_WINDOW_STRIDE;
  gd_actuator_run(&in, NULL, &r, NULL, 0);
  if (r) all = r->win[0].work;
  gd_actuator_free(r);
  GD_CHECK_NEAR(sw + st, all, 1e-9);
  /* a swing whose heel strike before it lies outside the data still counts */
  double hs_late[] = {1.0}, to_early[] = {0.6};
  in = input(hs_late, 1, to_early, 1, GD_WINDOW_SWING);
  GD_CHECK(gd_actuator_run(&in, NULL, &r, err, sizeof err) == GD_OK && r && r->n_windows == 1);
  if (r) GD_CHECK_NEAR(r->win[0].t0, 0.6, 1e-12);
  gd_actuator_free(r);
  /* ALL needs no events */
  in = input(NULL, 0, NULL, 0, GD_WINDOW_ALL);
  GD_CHECK(gd_actuator_run(&in, NULL, &r, NULL, 0) == GD_OK && r && r->n_windows == 1);
  gd_actuator_free(r);
  /* errors */
  in = input(NULL, 0, NULL, 0, GD_WINDOW_SWING);
  GD_CHECK(gd_actuator_run(&in, NULL, &r, err, sizeof err) == GD_ERR_ARG && r == NULL);
  double far[] = {5.0, 6.0};
  in = input(far, 2, NULL, 0, GD_WINDOW_STRIDE);
  GD_CHECK(gd_actuator_run(&in, NULL, &r, err, sizeof err) == GD_ERR_NODATA);
  GD_CHECK(strstr(err, "no complete stride") != NULL);
  in = input(hs, 3, NULL, 0, GD_WINDOW_STRIDE);
  w[10] = NAN;
  GD_CHECK(gd_actuator_run(&in, NULL, &r, err, sizeof err) == GD_ERR_NONFINITE && strstr(err, "sample 10"));
  w[10] = 0.0;
  gdActuatorWindow win;
  GD_CHECK(gd_actuator_window_parse("swing", &win) == GD_OK && win == GD_WINDOW_SWING);
  GD_CHECK(gd_actuator_window_parse("nope", &win) == GD_ERR_ARG);
  /* allocation failures: reported, nothing leaks */
  gdMotor m = {"m", 0.5, 1.0, 0.0, 600.0, 50.0, 0.9};
  for (long k = 1; k <= 12; k++) {
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(k);
    gdStatus s = gd_actuator_run(&in, &m, &r, NULL, 0);
    gdi_alloc_fail_at(0);
    GD_CHECK(s == GD_OK || s == GD_ERR_NOMEM);
    if (s == GD_OK) gd_actuator_free(r);
    GD_CHECK_EQ_INT(gdi_alloc_outstanding(), 0);
  }
}

static void test_motor_json(void) {
  gdMotor m;
  char err[512] = "";
  const char* good =
      "{\"name\": \"EC45 + 1:80\", \"continuous_torque_Nm\": 0.3, \"peak_torque_Nm\": 1.2,\n"
      " \"no_load_speed_rpm\": 6000, \"gear_ratio\": 80, \"efficiency\": 0.85}";
  GD_CHECK(gd_motor_json_parse(&m, good, strlen(good), "m.json", err, sizeof err) == GD_OK);
  GD_CHECK_NEAR(m.no_load_speed, 6000 * 2 * PI / 60, 1e-9);
  GD_CHECK(m.ratio == 80 && m.efficiency == 0.85 && !strcmp(m.name, "EC45 + 1:80"));
  GD_CHECK(gd_actuator_motor_check(&m, NULL, 0) == GD_OK);
  static const struct {
    const char* text;
    const char* want;
  } bad[] = {
      {"{\"continuous_torque_Nm\": 0.3, \"peak_torque_Nm\": 1.2, \"no_load_speed_rpm\": 6000, "
       "\"efficiency\": 0.85}",
       "m.json: key \"gear_ratio\": missing"},
      {"{\"continuous_torque_Nm\": 0.3, \"peak_torque_Nm\": 1.2, \"no_load_speed_rpm\": 6000, "
       "\"gear_ratio\": 80, \"efficiency\": 1.2}",
       "key \"efficiency\": expected a number in (0, 1]"},
      {"{\"continuous_torque_Nm\": 0.3, \"peak_torque_Nm\": \"big\", \"no_load_speed_rpm\": 6000, "
       "\"gear_ratio\": 80, \"efficiency\": 0.9}",
       "key \"peak_torque_Nm\": expected a number"},
      {"{\"continuous_torque_Nm\": 0.3, \"peak_torque_Nm\": 1, \"no_load_speed_rpm\": 6000, "
       "\"no_load_speed_rad_s\": 600, \"gear_ratio\": 80, \"efficiency\": 0.9}",
       "give exactly one"},
      {"{\"continous_torque_Nm\": 0.3}", "key \"continous_torque_Nm\": unknown"},
      {"{\"continuous_torque_Nm\": 0.3,\n \"peak_torque_Nm\": 1.2,,\n}", "m.json:2:"},
      {"[1, 2]", "expected a JSON object"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    err[0] = 0;
    GD_CHECK(gd_motor_json_parse(&m, bad[i].text, strlen(bad[i].text), "m.json", err, sizeof err) ==
             GD_ERR_FORMAT);
    GD_CHECK_MSG(strstr(err, bad[i].want) != NULL, "case %zu: '%s' lacks '%s'", i, err, bad[i].want);
  }
  GD_CHECK(gd_motor_json_load(&m, "/nonexistent/motor.json", err, sizeof err) == GD_ERR_IO);
  GD_CHECK(strstr(err, "/nonexistent/motor.json") != NULL);
  /* round trip through a file */
  char path[1024];
  snprintf(path, sizeof path, "%s/test_actuator_motor.json", GD_TEST_TMPDIR);
  FILE* f = fopen(path, "w");
  if (f) {
    fputs(good, f);
    fclose(f);
    GD_CHECK(gd_motor_json_load(&m, path, err, sizeof err) == GD_OK && m.peak_torque == 1.2);
    remove(path);
  }
}

static void test_demand_json(void) {
  make(30.0, 4.0, 0.7, 1.0);
  double hs[] = {0.0, 1.0, 2.0};
  gdActuatorInput in = input(hs, 3, NULL, 0, GD_WINDOW_STRIDE);
  gdMotor m = {"m", 0.5, 1.0, 0.0, 600.0, 50.0, 0.9};
  gdActuatorResult* r = NULL;
  GD_CHECK(gd_actuator_run(&in, &m, &r, NULL, 0) == GD_OK);
  if (!r) return;
  const gdActuatorResult* list[1] = {r};
  char* text = NULL;
  GD_CHECK(gd_actuator_json(&text, "knee", list, 1, &m, NULL, 0) == GD_OK && text);
  cJSON* root = text ? cJSON_Parse(text) : NULL;
  GD_CHECK(root != NULL);
  if (root) {
    cJSON* tr = cJSON_GetArrayItem(cJSON_GetObjectItem(root, "trials"), 0);
    GD_CHECK(!strcmp(cJSON_GetObjectItem(root, "joint")->valuestring, "knee"));
    cJSON* w0 = cJSON_GetArrayItem(cJSON_GetObjectItem(tr, "windows"), 0);
    GD_CHECK_NEAR(cJSON_GetObjectItem(w0, "work_J")->valuedouble, r->win[0].work, 1e-9);
    GD_CHECK(cJSON_IsNull(cJSON_GetObjectItem(w0, "damper_share")));
    cJSON* chk = cJSON_GetObjectItem(tr, "check");
    GD_CHECK(cJSON_IsBool(cJSON_GetObjectItem(chk, "pass")));
    GD_CHECK_EQ_INT(cJSON_GetArraySize(cJSON_GetObjectItem(cJSON_GetObjectItem(tr, "cycle"), "torque_mean_Nm")), 101);
    GD_CHECK_NEAR(cJSON_GetObjectItem(tr, "speed_m_s")->valuedouble, 1.2, 1e-12);
    cJSON* op = cJSON_GetObjectItem(tr, "operating_points");
    GD_CHECK_EQ_INT(cJSON_GetArraySize(cJSON_GetObjectItem(op, "torque_Nm")), (long)r->n_points);
    GD_CHECK_NEAR(cJSON_GetArrayItem(cJSON_GetObjectItem(op, "speed_rad_s"), 5)->valuedouble, r->op_speed[5], 1e-12);
    cJSON_Delete(root);
  }
  gd_free(text);
  /* allocation failures inside cJSON: reported as GD_ERR_NOMEM, nothing leaks */
  const char* good = "{\"continuous_torque_Nm\": 0.3, \"peak_torque_Nm\": 1.2, \"no_load_speed_rpm\": 6000, "
                     "\"gear_ratio\": 80, \"efficiency\": 0.85}";
  int nomem = 0;
  for (long k = 1; k <= 40; k++) {
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(k);
    text = NULL;
    gdStatus s1 = gd_actuator_json(&text, "knee", list, 1, &m, NULL, 0);
    gdMotor mm;
    gdi_alloc_reset_counters();
    gdi_alloc_fail_at(k);
    gdStatus s2 = gd_motor_json_parse(&mm, good, strlen(good), "m.json", NULL, 0);
    gdi_alloc_fail_at(0);
    GD_CHECK((s1 == GD_OK) == (text != NULL));
    GD_CHECK(s1 == GD_OK || s1 == GD_ERR_NOMEM);
    GD_CHECK(s2 == GD_OK || s2 == GD_ERR_NOMEM);
    nomem += s1 == GD_ERR_NOMEM;
    gd_free(text);
    GD_CHECK_EQ_INT(gdi_alloc_outstanding(), 0);
  }
  GD_CHECK(nomem > 0);
  gd_actuator_free(r);
}

int main(void) {
  test_energy();
  test_spring_and_damper();
  test_motor();
  test_windows();
  test_motor_json();
  test_demand_json();
  return gd_test_result();
}
