/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: gyroscopes in the main job (analysis layer): a recording of
 * thigh, shank or foot gyroscopes through the gait pipeline (gait.h) into
 * events, strides and their temporal and spatial parameters; and the
 * built-in walker's simulated sensors checked against its exact truth. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "analyze_internal.h"
#include "gaitdyn/gaitdyn.h"
#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_acc.h"
#include "gaitdyn/gyro/gait_map.h"
#include "gaitdyn/gyro/zupt.h"
#include "core/internal.h"

/* ------------------------------------------------- synthetic gyroscopes */


void gdi_gyro_free(gdiGyroRes* g) {
  gdi_free(g->ev);
  gdi_free(g->st);
  gdi_free(g->sp);
  memset(g, 0, sizeof *g);
}

/* stride-length and velocity errors of sp[nst] against the walker's exact
 * S = v·T: mean and RMS (m), velocity RMS (m/s); returns the strides used */
static long stride_errors(const gdStride* st, const gdSpatial* sp, size_t nst, double S, double* mean,
                          double* rms, double* vrms) {
  double se = 0, se2 = 0, ve2 = 0;
  long ns = 0;
  for (size_t k = 0; k < nst; k++) {
    if (!isfinite(sp[k].stride_length)) continue;
    double e = sp[k].stride_length - S;
    double ev = sp[k].velocity - S / (st[k].next_hs_time - st[k].hs_time);
    se += e;
    se2 += e * e;
    ve2 += ev * ev;
    ns++;
  }
  *mean = ns ? se / ns : NAN;
  *rms = ns ? sqrt(se2 / ns) : NAN;
  if (vrms) *vrms = ns ? sqrt(ve2 / ns) : NAN;
  return ns;
}

/* event timing: each true event matched to the nearest detected one of the
 * same leg and type within 0.2 s; the detected ones left over are extra */
static void match_events(gdiGyroRes* g, const gdSynthTrial* tr) {
  for (int side = 0; side < 2; side++) {
    const gdSynthLeg* leg = &tr->leg[side];
    for (size_t i = 0; i < leg->n_events; i++) {
      const gdEvent* e = &leg->events[i];
      double best = INFINITY, d = NAN;
      for (size_t k = 0; k < g->nev; k++)
        if (g->ev[k].side == side && g->ev[k].type == e->type && fabs(g->ev[k].time - e->time) < best)
          best = fabs(g->ev[k].time - e->time), d = g->ev[k].time - e->time;
      if (best <= 0.2) {
        g->matched[e->type]++;
        g->err_mean[e->type] += d;
        g->err_abs[e->type] += fabs(d);
      } else {
        g->missed[e->type]++;
      }
    }
  }
  long ndet[3] = {0, 0, 0};
  for (size_t k = 0; k < g->nev; k++) ndet[g->ev[k].type]++;
  for (int ty = 0; ty < 3; ty++) {
    g->extra[ty] = ndet[ty] > g->matched[ty] ? ndet[ty] - g->matched[ty] : 0;
    if (g->matched[ty]) g->err_mean[ty] /= g->matched[ty], g->err_abs[ty] /= g->matched[ty];
  }
}

/* events, strides and stride lengths from the walker's noisy sagittal
 * gyroscopes, and their errors against the exact truth */
gdStatus gdi_gyro_synthetic(gdiGyroRes* g, const gdSynthTrial* tr) {
  memset(g, 0, sizeof *g);
  size_t cap = gd_events_capacity(tr->n, tr->rate_hz, NULL);
  g->ev = gdi_malloc(2 * (cap ? cap : 1) * sizeof *g->ev);
  g->st = gdi_malloc((cap ? cap : 1) * sizeof *g->st);
  g->sp = gdi_malloc((cap ? cap : 1) * sizeof *g->sp);
  if (!g->ev || !g->st || !g->sp) return GD_ERR_NOMEM;
  for (int side = 0; side < 2; side++) {
    size_t nev = 0;
    GD_TRY(gd_events_detect(g->ev + g->nev, cap, &nev, tr->leg[side].shank.gyro, tr->n, tr->t[0],
                            tr->rate_hz, side, NULL));
    g->nev += nev;
  }
  gd_events_sort(g->ev, g->nev);
  for (int side = 0; side < 2; side++) {
    size_t nst = 0;
    GD_TRY(gd_events_strides(g->st + g->nst, cap - g->nst, &nst, g->ev, g->nev, side, 2.5));
    g->nst += nst;
  }
  gdSpatialInput in;
  memset(&in, 0, sizeof in);
  for (int side = 0; side < 2; side++) {
    in.thigh_rate[side] = tr->leg[side].thigh.gyro;
    in.shank_rate[side] = tr->leg[side].shank.gyro;
    in.thigh_length[side] = tr->thigh_length;
    in.shank_length[side] = tr->shank_length;
  }
  in.n = tr->n;
  in.t0 = tr->t[0];
  in.rate_hz = tr->rate_hz;
  /* the walker rolls over a human foot: the human settings (chord form), as for recordings */
  GD_TRY(gd_spatial_compute(g->sp, g->st, g->nst, &in, &gd_spatial_human_settings));

  match_events(g, tr);

  /* stride length and velocity against the walker's exact S = v·T */
  stride_errors(g->st, g->sp, g->nst, tr->stride_length, &g->sl_mean_err, &g->sl_rmse, &g->v_rmse);

  /* the stride-length method alone: the same noisy gyroscopes between the
   * walker's exact events, so event timing and geometry errors show apart */
  size_t ntrue = tr->leg[0].n_strides + tr->leg[1].n_strides;
  gdStride* tst = gdi_malloc((ntrue ? ntrue : 1) * sizeof *tst);
  gdSpatial* tsp = gdi_malloc((ntrue ? ntrue : 1) * sizeof *tsp);
  gdStatus st = !tst || !tsp ? GD_ERR_NOMEM : GD_OK;
  if (st == GD_OK) {
    memcpy(tst, tr->leg[0].strides, tr->leg[0].n_strides * sizeof *tst);
    memcpy(tst + tr->leg[0].n_strides, tr->leg[1].strides, tr->leg[1].n_strides * sizeof *tst);
    st = gd_spatial_compute(tsp, tst, ntrue, &in, &gd_spatial_human_settings);
  }
  double mean_true;
  if (st == GD_OK)
    g->n_true_ev = stride_errors(tst, tsp, ntrue, tr->stride_length, &mean_true, &g->sl_rmse_true_ev, NULL);
  gdi_free(tst);
  gdi_free(tsp);
  GD_TRY(st);
  g->stride_length_true = tr->stride_length;
  g->stride_time_true = tr->stride_time;
  g->speed_true = tr->speed;
  return GD_OK;
}

void gdi_json_gyro(cJSON* root, const gdiGyroRes* g) {
  cJSON* o = cJSON_AddObjectToObject(root, "gyroscope_check");
  cJSON_AddStringToObject(o, "what",
                          "simulated thigh and shank gyroscopes of the walker (white noise 0.01 rad/s, bias SD "
                          "0.03 rad/s, drift, 1 % scale error) through event detection and stride length, "
                          "against the walker's exact truth. The walker's loading response is smooth (no "
                          "heel-strike transient), so its shank-rate valleys sit about 70 ms after its "
                          "contacts: the event errors are mostly the walker's, and the stride length with "
                          "the exact events shows the method's own error. The chord form loses about 0.15 % "
                          "of stride length per ms of heel-strike delay (docs/stride-length.md section 6), "
                          "which is most of its error with the detected events");
  const char* ty[3] = {"heel_strike", "toe_off", "mid_swing"};
  for (int k = 0; k < 3; k++) {
    cJSON* e = cJSON_AddObjectToObject(o, ty[k]);
    gdi_json_num(e, "mean_error_ms", 1e3 * g->err_mean[k]);
    gdi_json_num(e, "mean_abs_error_ms", 1e3 * g->err_abs[k]);
    cJSON_AddNumberToObject(e, "matched", (double)g->matched[k]);
    cJSON_AddNumberToObject(e, "missed", (double)g->missed[k]);
    cJSON_AddNumberToObject(e, "extra", (double)g->extra[k]);
  }
  gdi_json_num(o, "stride_length_true_m", g->stride_length_true);
  gdi_json_num(o, "stride_length_mean_error_m", g->sl_mean_err);
  gdi_json_num(o, "stride_length_rmse_m", g->sl_rmse);
  gdi_json_num(o, "stride_length_rmse_pct", 100 * g->sl_rmse / g->stride_length_true);
  gdi_json_num(o, "velocity_rmse_m_s", g->v_rmse);
  gdi_json_num(o, "stride_length_rmse_true_events_m", g->sl_rmse_true_ev);
  gdi_json_num(o, "stride_length_rmse_true_events_pct", 100 * g->sl_rmse_true_ev / g->stride_length_true);
  cJSON_AddStringToObject(o, "stride_length_method", "chord (gd_spatial_human_settings, as for recordings)");
  cJSON_AddNumberToObject(o, "strides", (double)g->nst);
}

/* ------------------------------------------------- gyroscope recordings */

/* summary.json of a gyroscope recording: what it is, then the analysis's
 * summary (gait_summary.h) */
static gdStatus json_gyro_recording(cJSON* root, const gdGaitRecording* rec, const gdGaitResult* r,
                                    const gdSpatial* sp, const char* sl_note) {
  cJSON_AddStringToObject(root, "input_type", "gyroscopes");
  cJSON_AddStringToObject(root, "validity",
                          "a gyroscope recording gives events, strides and their temporal and spatial parameters; "
                          "no joint angles, so no torques, capacity or actuator demand");
  return gdi_json_gait(root, r, sp, sl_note, rec->resampled);
}


static void slice_progress(void* user, double f, const char* stage) {
  const gdiInputSlice* q = user;
  (void)stage;
  if (q->s->progress) q->s->progress(q->s->progress_user, q->base + q->span * f, q->name);
}

/* the recording: through the settings' sensor map (either format), else by its columns */
static gdStatus read_gyro(gdGaitRecording* rec, const char* path, const gdAnalyzeSettings* s,
                          const gdGaitReadOptions* ro, char* err, size_t err_sz) {
  if (!s->map_path) return gd_gait_read(rec, path, ro, err, err_sz);
  gdSensorMap map;
  memset(rec, 0, sizeof *rec);
  GD_TRY(gd_gait_map_read(s->map_path, &map, err, err_sz));
  return gd_gait_read_map(rec, &path, 1, &map, ro, err, err_sz);
}

/* with settings.hs_impact: the legs whose heel strikes the impact refined
 * into summary.json ("hs_impact"), counted in sum; none: why, in sum's note
 * (summary.json then stays as without the option) */
static gdStatus hs_impact_result(cJSON* root, const gdGaitResult* r, const gdGaitAcc* acc, const char* path,
                                 gdAnalyzeSummary* sum) {
  char why[192];
  unsigned legs = gd_gait_hs_impact_legs(r, acc, why, sizeof why);
  if (!legs) {
    snprintf(sum->hs_impact_note, sizeof sum->hs_impact_note, "%.120s: %s", path, why);
    return GD_OK;
  }
  sum->n_hs_impact_inputs++;
  cJSON* o = cJSON_AddObjectToObject(root, "hs_impact");
  cJSON* a = o ? cJSON_AddArrayToObject(o, "legs") : NULL;
  if (!a) return GD_ERR_NOMEM;
  for (int side = 0; side < 2; side++)
    if (legs & (1u << side)) cJSON_AddItemToArray(a, cJSON_CreateString(gdi_side_name[side]));
  gdi_json_num(o, "window_before_s", GD_HS_IMPACT_BEFORE_S);
  gdi_json_num(o, "window_after_s", GD_HS_IMPACT_AFTER_S);
  cJSON_AddStringToObject(o, "method",
                          "heel strike at the peak of the shank's specific-force magnitude within the window around "
                          "the gyroscope's heel strike, less the leg's median lag of those peaks (docs/gyro.md 4.2)");
  return GD_OK;
}

/* the pipeline on a recording (acc nullable: no impact refinement; done
 * non-NULL: its status, r already computed), its failures in words */
static gdStatus gyro_analyze(gdGaitResult* r, const gdGaitRecording* rec, const gdGaitAcc* acc,
                             const gdGaitSettings* gs, const gdStatus* done, const char* path, char* err,
                             size_t err_sz) {
  gdStatus st = done ? *done : gd_gait_analyze_acc(r, &rec->in, acc, gs); /* done: already run */
  if (st == GD_ERR_NODATA)
    return gdi_errf(err, err_sz, st,
                    "%s: no walking found: no mid-swing peak of the shank or foot rate above 25 deg/s (standing "
                    "still, or the sensor is not on the shank or foot?)", path);
  if (st != GD_OK) return gdi_errf(err, err_sz, st, "%s: gait analysis failed: %s", path, gd_status_str(st));
  if (r->nst == 0)
    return gdi_errf(err, err_sz, GD_ERR_NODATA,
                    "%s: no walking found: %zu events but no complete stride (HS, TO, MS, next HS)", path, r->nev);
  return GD_OK;
}

/* summary.json's head for a recording: version, input, the reader's note,
 * the segment lengths of the stride length */
static void json_gyro_input(cJSON* root, const gdModel* m, const char* path, const gdGaitRecording* rec) {
  cJSON_AddStringToObject(root, "gaitdyn_version", GD_VERSION_STRING);
  cJSON_AddStringToObject(root, "input", path);
  if (rec->note[0]) cJSON_AddStringToObject(root, "input_note", rec->note);
  cJSON* mo = cJSON_AddObjectToObject(root, "model");
  cJSON_AddStringToObject(mo, "name", m->name);
  cJSON_AddStringToObject(mo, "source", m->source);
  gdi_json_num(mo, "thigh_length_m", m->thigh.length);
  gdi_json_num(mo, "shank_length_m", m->shank.length);
}

/* stride length and velocity of the strides of r: from the thigh and shank
 * rates with the model's segment lengths when a leg has a thigh gyroscope
 * (human recordings: gd_spatial_human_settings), and by zero-velocity
 * updates of the legs with a 3-axis foot IMU and no thigh (zupt.h); *note says
 * how (or why not) */
static gdStatus gyro_stride_length(gdSpatial** spp, const char** note, const gdModel* m, const gdGaitResult* r,
                                   const gdGaitRecording* rec, const char* path, char* err, size_t err_sz) {
  gdSpatial* sp = gdi_calloc(r->nst + 1, sizeof *sp);
  *spp = sp;
  if (!sp) return GD_ERR_NOMEM;
  int any_thigh = rec->in.naxes[0][GD_THIGH] || rec->in.naxes[1][GD_THIGH];
  gdStatus st = GD_OK;
  if (any_thigh) {
    gdSpatialInput si;
    memset(&si, 0, sizeof si);
    for (int side = 0; side < 2; side++) {
      si.thigh_rate[side] = r->w[side][GD_THIGH];
      si.shank_rate[side] = r->w[side][GD_SHANK];
      si.thigh_length[side] = m->thigh.length;
      si.shank_length[side] = m->shank.length;
    }
    si.n = r->n, si.t0 = r->t0, si.rate_hz = r->rate_hz;
    st = gd_spatial_compute(sp, r->st, r->nst, &si, &gd_spatial_human_settings);
    if (st != GD_OK && st != GD_ERR_NOMEM)
      return gdi_errf(err, err_sz, st, "%s: stride length failed: %s", path, gd_status_str(st));
    GD_TRY(st);
  } else {
    *note = "not computed: no thigh gyroscope";
    gd_spatial_init(sp, r->st, r->nst);
  }
  size_t nz = 0;
  st = gd_zupt_gait(sp, &nz, r, rec, NULL);
  if (st == GD_OK && nz && !r->w[0][GD_THIGH] && !r->w[1][GD_THIGH])
    *note = "foot IMUs: zero-velocity updates (no thigh)";
  if (st != GD_OK && st != GD_ERR_NOMEM)
    gdi_errf(err, err_sz, st, "%s: foot stride length failed: %s", path, gd_status_str(st));
  return st;
}

/* a gyroscope CSV or .sto into dir: reading (gait.h), the pipeline, stride length
 * and velocity with the model's segment lengths when there are thigh
 * gyroscopes (human recordings: gd_spatial_human_settings), events.csv,
 * strides.csv and summary.json. Nothing is written when the input fails. */
gdStatus gdi_gyro_run_file(const gdModel* m, const char* path, const char* dir, const gdiInputSlice* q,
                              const gdNormative* norm, gdAnalyzeSummary* sum, char* err, size_t err_sz) {
  gdGaitRecording rec;
  gdGaitResult r;
  memset(&r, 0, sizeof r);
  gdSpatial* sp = NULL;
  cJSON* root = NULL;
  /* reading a long CSV is most of the time: its progress is the input's */
  gdGaitReadOptions ro = gd_gait_read_default_options;
  ro.threads = q->s->threads;
  if (q->s->progress) {
    ro.progress = slice_progress;
    ro.progress_user = (void*)q;
  }
  gdGaitSettings gs = gd_gait_default_settings;
  if (q->s->events_from) gs.events_from = q->s->events_from;
  GD_TRY(gd_gait_set_toe_offs(&gs, q->s->toe_offs)); /* checked by gd_analyze */
  /* a plain CSV without hs_impact: read and analysed in one (a long one in little memory, gait_read.h) */
  int together = !q->s->map_path && !q->s->hs_impact && gd_io_format_from_path(path) != GD_FORMAT_MOT, analysed = 0;
  gdStatus st = together ? gd_gait_read_analyze_csv(&r, &rec, path, NULL, &ro, &gs, &analysed, err, err_sz)
                         : read_gyro(&rec, path, q->s, &ro, err, err_sz);
  gdStatus done = st;
  if (analysed) st = GD_OK;
  if (st == GD_ERR_ARG && !q->s->map_path)
    return gdi_errf(err, err_sz, GD_ERR_FORMAT,
                    "%s:1: no time_s column (evenly spaced rows without times: gaitdyn gyro --rate HZ)", path);
  if (st != GD_OK) return st;
  /* with hs_impact, the shank accelerometers' impacts time the heel strikes (gait.h) */
  gdGaitAcc acc;
  gd_gait_acc_of_recording(&acc, &rec);
  st = gyro_analyze(&r, &rec, q->s->hs_impact ? &acc : NULL, &gs, analysed ? &done : NULL, path, err, err_sz);

  const char* sl_note = NULL;
  if (st == GD_OK) st = gyro_stride_length(&sp, &sl_note, m, &r, &rec, path, err, err_sz);

  /* the results directory */
  if (st == GD_OK) {
    root = cJSON_CreateObject();
    if (!root) st = GD_ERR_NOMEM;
  }
  if (st == GD_OK) {
    json_gyro_input(root, m, path, &rec);
    st = json_gyro_recording(root, &rec, &r, sp, sl_note);
  }
  if (st == GD_OK && q->s->hs_impact) st = hs_impact_result(root, &r, &acc, path, sum);
  if (st == GD_OK) {
    gdiSpeed speed;
    gdi_speed_strides(&speed, r.st, sp, r.nst);
    st = gdi_normative_json(root, NULL, norm, m, &speed, err, err_sz);
  }
  if (st == GD_OK) st = gdi_results_dir(dir, err, err_sz);
  if (st == GD_OK) st = gdi_results_events(dir, NULL, r.ev, r.nev, err, err_sz);
  int count[2] = {0, 0};
  if (st == GD_OK) st = gdi_results_strides(dir, NULL, r.st, sp, r.nst, count, err, err_sz);
  if (st == GD_OK) st = gdi_results_summary(dir, root, err, err_sz);
  if (st == GD_OK) {
    sum->n_strides[0] = count[0];
    sum->n_strides[1] = count[1];
    sum->n_gyro_inputs++;
    int w = snprintf(sum->first_file, sizeof sum->first_file, "%s/summary.json", dir);
    if (w < 0 || (size_t)w >= sizeof sum->first_file) sum->first_file[0] = 0;
  }
  cJSON_Delete(root);
  gdi_free(sp);
  gd_gait_free(&r);
  gd_gait_recording_free(&rec);
  return st;
}

