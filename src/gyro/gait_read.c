/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: a gyroscope recording from a CSV or an OpenSim .sto file into a
 * gdGaitInput (analysis layer; see include/gaitdyn/gyro/gait.h). Columns are
 * recognised by name and unit (CSV, scalar .sto) or by IMU name (OpenSense
 * Vec3 .sto), converted to rad/s, short NaN runs interpolated, uneven
 * timestamps resampled onto a uniform grid (imu.h).
 *
 * The .sto layout, from opensim-core (OpenSim/Common/STOFileAdapter.h,
 * DelimFileAdapter.h, OpenSim/Analyses/IMUDataReporter.cpp,
 * OpenSim/Simulation/OpenSense/OpenSenseUtilities.cpp, IMU.h):
 *     DataRate=100.000000
 *     DataType=Vec3
 *     version=3
 *     OpenSimVersion=4.5
 *     endheader
 *     time<TAB>pelvis_imu<TAB>femur_r_imu<TAB>tibia_r_imu ...
 *     0.01<TAB>0.1,-0.2,0.03<TAB>...
 * columns tab separated, the components of a cell comma separated, rates in
 * rad/s; gd_opensim_read parses it into label_x, label_y, label_z columns. */
#include <ctype.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_map.h"
#include "gaitdyn/gyro/gait_read.h"
#include "gaitdyn/gyro/imu.h"
#include "gaitdyn/io/io.h"
#include "core/internal.h"
#include "gait_csv_fast.h"
#include "gait_read_internal.h"


const gdGaitReadOptions gd_gait_read_default_options = {
    .rate_hz = 0.0,
    .axis = -1,
    .flip = 0,
    .max_gap_s = 0.1,
    .min_duration_s = 2.0,
    .progress = NULL,
    .progress_user = NULL,
    .threads = 0,
};

static const char* const side_name[2] = {"left", "right"};
static const char* const seg_name[GD_NSEG] = {"thigh", "shank", "foot"};

typedef gdiGaitCol gyroCol;

/* have[side][seg][k]: gyroscope axis k (0..2) or accelerometer axis k − ACC (3..5) found */
#define ACC 3

/* the source line of row i (0 when t holds no rows: the one-pass reader's header) */
static long row_line(const gdTable* t, size_t i) { return t->line && i < t->nrows ? t->line[i] : 0; }

/* "path:line: column 'name'" (CSV), "path:line:col: column 'name'" (.sto),
 * "path:line:col: column 'imu' component x" (Vec3 cell) for row i */
static const char* where_col(char* w, size_t wsz, const char* path, const gdTable* t, const gyroCol* g,
                             size_t i) {
  const char* name = t->col[g->col].name;
  if (!g->fcol) snprintf(w, wsz, "%s:%ld: column '%s'", path, row_line(t, i), name);
  else if (!g->vec) snprintf(w, wsz, "%s:%ld:%zu: column '%s'", path, row_line(t, i), g->fcol, name);
  else {
    size_t len = strlen(name);
    snprintf(w, wsz, "%s:%ld:%zu: column '%.*s' component %c", path, row_line(t, i), g->fcol,
             (int)(len > 2 ? len - 2 : len), name, 'x' + g->axis);
  }
  return w;
}

/* parse "<side>_<seg>_<kind>_<axis>_<unit>" (name of length len, kind "gyr"
 * or "acc"); returns 1 if the prefix matches, with *unit pointing at the
 * unit suffix */
static int parse_sensor_name(const char* name, size_t len, const char* kind, int* side, int* seg,
                             int* axis, const char** unit) {
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      char pre[32];
      snprintf(pre, sizeof pre, "%s_%s_%s_", side_name[s], seg_name[g], kind);
      size_t lp = strlen(pre);
      if (len < lp + 2 || strncmp(name, pre, lp) != 0) continue;
      char a = name[lp];
      if ((a != 'x' && a != 'y' && a != 'z') || name[lp + 1] != '_') continue;
      *side = s, *seg = g, *axis = a - 'x';
      *unit = name + lp + 2;
      return 1;
    }
  return 0;
}

static int parse_gyro_name(const char* name, size_t len, int* side, int* seg, int* axis, const char** unit) {
  return parse_sensor_name(name, len, "gyr", side, seg, axis, unit);
}

static int parse_acc_name(const char* name, size_t len, int* side, int* seg, int* axis, const char** unit) {
  return parse_sensor_name(name, len, "acc", side, seg, axis, unit);
}

/* interpolate NaN runs up to maxgap samples linearly (held at the ends) in
 * x[stride * i], i < n; returns the first sample of a longer run (or of an
 * all-NaN channel), or -1 */
static long fill_gaps(double* x, size_t stride, size_t n, size_t maxgap, size_t* run_len) {
  size_t i = 0;
  while (i < n) {
    if (!isnan(x[stride * i])) {
      i++;
      continue;
    }
    size_t j = i;
    while (j < n && isnan(x[stride * j])) j++;
    size_t len = j - i;
    if (len > maxgap || (i == 0 && j == n)) {
      *run_len = len;
      return (long)i;
    }
    for (size_t q = i; q < j; q++) {
      if (i == 0) x[stride * q] = x[stride * j];
      else if (j == n) x[stride * q] = x[stride * (i - 1)];
      else
        x[stride * q] = x[stride * (i - 1)] + (x[stride * j] - x[stride * (i - 1)]) * (double)(q - i + 1) / (double)(len + 1);
    }
    i = j;
  }
  return -1;
}

void gd_gait_recording_free(gdGaitRecording* rec) {
  if (!rec) return;
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      gdi_free(rec->gyro[s][g]);
      gdi_free(rec->acc[s][g]);
    }
  memset(rec, 0, sizeof *rec);
}

gdStatus gd_gait_csv_has_gyro(const char* path, int* found, char* err, size_t err_sz) {
  GD_RETURN_IF(!path || !found, GD_ERR_ARG, err, err_sz, "gait: no path or result");
  *found = 0;
  FILE* f = fopen(path, "rb");
  GD_RETURN_IF(!f, GD_ERR_IO, err, err_sz, "%s: cannot open", path);
  fclose(f);
  /* the header as gd_gait_read_csv reads it (comment and blank lines, any line
   * ending, quotes, blanks around names, lines of any length); a file whose
   * header does not read holds no gyroscope columns to route by */
  gdCsvOptions co = gd_csv_default_options;
  co.empty = GD_CSV_EMPTY_NAN;
  co.allow_nonfinite = 1;
  gdCsvReader* r = NULL;
  char msg[256];
  if (gd_csv_open(path, &co, &r, msg, sizeof msg) != GD_OK) return GD_OK;
  const gdTable* h = gd_csv_reader_header(r);
  for (size_t c = 0; h && c < h->ncols && !*found; c++) {
    int s, g, a;
    const char* unit;
    const char* name = h->col[c].name;
    if (name && parse_gyro_name(name, strlen(name), &s, &g, &a, &unit)) *found = 1;
  }
  gd_csv_close(r);
  return GD_OK;
}

/* columns of the table: gyroscope channels with their units (gc[ng]);
 * have[side][seg][axis] marks the channels found */
static gdStatus find_columns(const gdTable* t, const char* path, long hline, int sto, const gdGaitReadOptions* o,
                             gyroCol* gc, size_t* ng, int have[2][GD_NSEG][6], char* err, size_t err_sz) {
  *ng = 0;
  for (size_t c = 0; c < t->ncols; c++) {
    int s, g, ax;
    const char* unit;
    const char* name = t->col[c].name;
    if (parse_acc_name(name, strlen(name), &s, &g, &ax, &unit)) {
      /* accelerometer: specific force in m/s^2 or in units of standard gravity */
      double f;
      if (!strcmp(unit, "m_s2")) f = 1.0;
      else if (!strcmp(unit, "g")) f = GD_GAIT_STANDARD_GRAVITY;
      else
        return gdi_errf(err, err_sz, GD_ERR_UNITS, "%s:%ld: column '%s': unknown unit '%s' (expected m_s2 or g)",
                        path, hline, name, unit);
      GD_RETURN_IF(have[s][g][ACC + ax], GD_ERR_FORMAT, err, err_sz,
                   "%s:%ld: column '%s': %s %s accelerometer axis %c given twice", path, hline, name, side_name[s],
                   seg_name[g], 'x' + ax);
      have[s][g][ACC + ax] = 1;
      gc[(*ng)++] = (gyroCol){c, s, g, ax, f, sto ? c + 1 : 0, 0, 1};
      continue;
    }
    if (!parse_gyro_name(name, strlen(name), &s, &g, &ax, &unit)) continue;
    double f;
    if (!strcmp(unit, "dps") || !strcmp(unit, "deg_s")) f = GD_PI / 180.0;
    else if (!strcmp(unit, "rad_s")) f = 1.0;
    else
      return gdi_errf(err, err_sz, GD_ERR_UNITS, "%s:%ld: column '%s': unknown unit '%s' (expected dps or rad_s)",
                      path, hline, name, unit);
    GD_RETURN_IF(have[s][g][ax], GD_ERR_FORMAT, err, err_sz, "%s:%ld: column '%s': %s %s axis %c given twice",
                 path, hline, name, side_name[s], seg_name[g], 'x' + ax);
    have[s][g][ax] = 1;
    gc[(*ng)++] = (gyroCol){c, s, g, ax, f, sto ? c + 1 : 0, 0, 0};
  }
  int nevent = 0; /* the sensors events come from: shanks and feet */
  for (int s = 0; s < 2; s++)
    for (int ax = 0; ax < 3; ax++) nevent += have[s][GD_SHANK][ax] + have[s][GD_FOOT][ax];
  GD_RETURN_IF(nevent == 0, GD_ERR_NODATA, err, err_sz,
               "%s:%ld: no shank or foot gyroscope column (expected {left,right}_{shank|foot}_gyr_{x,y,z}_"
               "{dps|rad_s}%s)",
               path, hline, sto ? ", or DataType=Vec3 IMU columns such as tibia_r_imu" : "");
  if (o->axis >= 0)
    for (int s = 0; s < 2; s++)
      for (int g = 0; g < GD_NSEG; g++) {
        int any = have[s][g][0] + have[s][g][1] + have[s][g][2];
        GD_RETURN_IF(any && !have[s][g][o->axis], GD_ERR_NODATA, err, err_sz,
                     "%s:%ld: --axis %c but there is no %s_%s_gyr_%c_* column", path, hline, 'x' + o->axis,
                     side_name[s], seg_name[g], 'x' + o->axis);
      }
  return GD_OK;
}

/* the longest run of missing samples interpolated at rate (NaN runs; gaps
 * between time stamps), at most n */
size_t gdi_gait_gap_samples(double max_gap_s, double rate, size_t n) {
  double g = floor(max_gap_s * rate);
  return g < (double)n ? (size_t)g : n;
}

/* the time stamps tv[0..n) (column tc of t) finite and strictly increasing;
 * the message is the table's (gd_table_check_time) when t holds the rows */
static gdStatus check_time(const gdTable* t, const double* tv, size_t tc, size_t n, char* err, size_t err_sz) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(tv[i]) || (i > 0 && !(tv[i] > tv[i - 1])))
      return t->nrows == n ? gd_table_check_time(t, tc, err, err_sz)
                           : gdi_errf(err, err_sz, GD_ERR_FORMAT, "time not increasing");
  return GD_OK;
}

/* time stamps tv (none when NULL) further apart than the grid at rate
 * (the given one, else the time stamps' own) can bridge: more missing grid
 * samples than a NaN run may have, plus half a sample for jitter. Resampling
 * would fill them like a NaN run, and a few rows far apart would make the
 * grid, and its memory, as large as the time span asks. */
static gdStatus check_time_gaps(const gdTable* t, const double* tv, const char* path, const gdGaitReadOptions* o,
                                double rate, size_t n, char* err, size_t err_sz) {
  if (!tv) return GD_OK;
  double maxgap = (double)gdi_gait_gap_samples(o->max_gap_s, rate, n);
  for (size_t i = 0; i + 1 < n; i++) {
    double missing = (tv[i + 1] - tv[i]) * rate - 1.0;
    GD_RETURN_IF(missing > maxgap + 0.5, GD_ERR_NODATA, err, err_sz,
                 "%s:%ld: time jumps by %g s (from %g s): %.0f samples at %g Hz missing, more than the %g s "
                 "that are interpolated",
                 path, row_line(t, i + 1), tv[i + 1] - tv[i], tv[i], missing, rate, o->max_gap_s);
  }
  /* the grid's samples fit a size (with at most 32 channels of 8 bytes) */
  double grid = floor((tv[n - 1] - tv[0]) * rate) + 1.0;
  GD_RETURN_IF(!(grid < (double)(SIZE_MAX / 256)), GD_ERR_NOMEM, err, err_sz,
               "%s: out of memory (%g samples of %g s at %g Hz)", path, grid, tv[n - 1] - tv[0], rate);
  return GD_OK;
}

/* The recording is built in its own arrays: rec->gyro / rec->acc [side][seg],
 * n×3 interleaved, first holding the file's values (missing axes 0), then
 * checked, gap-filled and scaled in place, resampled sensor by sensor. */
#define CH_STRIDE 3

/* the samples of channel g: chan(...)[CH_STRIDE * i] */
static double* chan(gdGaitRecording* rec, const gyroCol* g) {
  return (g->acc ? rec->acc : rec->gyro)[g->side][g->seg] + g->axis;
}

/* the sensors' axes that no column gives hold 0 */
static void zero_missing(gdGaitRecording* rec, int have[2][GD_NSEG][6], size_t n) {
  for (int a = 0; a < 2; a++)
    for (int s = 0; s < 2; s++)
      for (int g = 0; g < GD_NSEG; g++) {
        double* v = (a ? rec->acc : rec->gyro)[s][g];
        for (int k = 0; k < 3 && v; k++)
          if (!have[s][g][a * ACC + k])
            for (size_t i = 0; i < n; i++) v[CH_STRIDE * i + (size_t)k] = 0.0;
      }
}

/* the sensor arrays from the table's columns */
static gdStatus fill_from_table(gdGaitRecording* rec, const gdTable* t, const gyroCol* gc, size_t ng,
                                int have[2][GD_NSEG][6]) {
  size_t n = t->nrows;
  for (int a = 0; a < 2; a++)
    for (int s = 0; s < 2; s++)
      for (int g = 0; g < GD_NSEG; g++) {
        if (!(have[s][g][a * ACC] || have[s][g][a * ACC + 1] || have[s][g][a * ACC + 2])) continue;
        double* v = (a ? rec->acc : rec->gyro)[s][g] = gdi_malloc(CH_STRIDE * n * sizeof *v);
        if (!v) return GD_ERR_NOMEM;
      }
  for (size_t k = 0; k < ng; k++) {
    const double* c = t->col[gc[k].col].v;
    double* v = chan(rec, &gc[k]);
    for (size_t i = 0; i < n; i++) v[CH_STRIDE * i] = c[i];
  }
  zero_missing(rec, have, n);
  return GD_OK;
}

/* every sensor array resampled from the time stamps tv onto the grid at rate */
static gdStatus resample_all(gdGaitRecording* rec, const double* tv, size_t* n, double rate, const char* path,
                             char* err, size_t err_sz) {
  size_t nn = 0;
  for (int a = 0; a < 2; a++)
    for (int s = 0; s < 2; s++)
      for (int g = 0; g < GD_NSEG; g++) {
        double** v = &(a ? rec->acc : rec->gyro)[s][g];
        if (!*v) continue;
        double* u = NULL;
        gdStatus st = gd_imu_resample(&u, &nn, tv, *v, *n, CH_STRIDE, rate, NULL);
        if (st == GD_ERR_NOMEM) return st;
        if (st != GD_OK) return gdi_errf(err, err_sz, st, "%s: resampling failed: %s", path, gd_status_str(st));
        gdi_free(*v);
        *v = u;
      }
  *n = nn;
  rec->resampled = 1;
  return GD_OK;
}

/* the channels' checks, NaN runs filled (gaps 0: the caller knows there is
 * no NaN), values scaled to rad/s and m/s^2 (in one pass with the checks) */
static gdStatus check_channels(gdGaitRecording* rec, const gdTable* t, const char* path, const gdGaitReadOptions* o,
                               const gyroCol* gc, size_t ng, size_t n, size_t maxgap, int gaps, char* err,
                               size_t err_sz) {
  for (size_t k = 0; k < ng; k++) {
    size_t len = 0;
    double* v = chan(rec, &gc[k]);
    long bad = gaps ? fill_gaps(v, CH_STRIDE, n, maxgap, &len) : -1;
    char w[600];
    GD_RETURN_IF(bad >= 0, GD_ERR_NONFINITE, err, err_sz,
                 "%s: %zu missing (NaN) samples from here, longer than the %.1f s that are interpolated",
                 where_col(w, sizeof w, path, t, &gc[k], (size_t)bad), len, o->max_gap_s);
    /* beyond the high-g range of body-worn accelerometers, or any MEMS gyroscope's range
     * (±2000 deg/s is the usual full scale) */
    const double f = gc[k].factor, lim = gc[k].acc ? GD_GAIT_MAX_ACC : GD_GAIT_MAX_RATE;
    for (size_t i = 0; i < n; i++) {
      double x = v[CH_STRIDE * i], y = x * f;
      if (isfinite(x) && !(fabs(y) > lim)) {
        v[CH_STRIDE * i] = y;
        continue;
      }
      GD_RETURN_IF(!isfinite(x), GD_ERR_NONFINITE, err, err_sz, "%s: value is not finite",
                   where_col(w, sizeof w, path, t, &gc[k], i));
      if (gc[k].acc)
        return gdi_errf(err, err_sz, GD_ERR_DOMAIN,
                        "%s: %g is not a specific force of a body segment (more than %.0f m/s^2 = 100 g, wrong unit?)",
                        where_col(w, sizeof w, path, t, &gc[k], i), x, GD_GAIT_MAX_ACC);
      return gdi_errf(err, err_sz, GD_ERR_DOMAIN,
                      "%s: %g is not an angular rate of a body segment (more than %.0f rad/s, wrong unit?)",
                      where_col(w, sizeof w, path, t, &gc[k], i), x, GD_GAIT_MAX_RATE);
    }
  }
  return GD_OK;
}

/* an accelerometer measures gravity plus the segment's acceleration: over a recording
 * its mean magnitude is about 1 g; 3-axis means outside 0.5-2 g are a wrong unit */
static gdStatus check_gravity(const gdGaitRecording* rec, int have[2][GD_NSEG][6], size_t n, const char* path,
                              char* err, size_t err_sz) {
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      if (!(have[s][g][ACC] && have[s][g][ACC + 1] && have[s][g][ACC + 2])) continue;
      double sum = 0.0;
      for (size_t i = 0; i < n; i++) {
        const double* f = rec->acc[s][g] + CH_STRIDE * i;
        sum += sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
      }
      double m = sum / (double)n;
      GD_RETURN_IF(!(m >= 0.5 * GD_GAIT_STANDARD_GRAVITY && m <= 2.0 * GD_GAIT_STANDARD_GRAVITY), GD_ERR_DOMAIN,
                   err, err_sz,
                   "%s:1: columns %s_%s_acc_{x,y,z}: mean specific force %.4g m/s^2 over the recording, where "
                   "gravity alone gives 9.81 (expected 0.5-2 g; wrong unit?)",
                   path, side_name[s], seg_name[g], m);
    }
  return GD_OK;
}

/* the recording once its sensor arrays hold the file's n rows (tv: the time
 * stamps, NULL when evenly spaced at the given rate; t: the table, for the
 * names and lines of messages; gaps 0: no NaN among them): checks, gaps,
 * units, resampling */
static gdStatus build(gdGaitRecording* rec, const gdTable* t, const double* tv, long tc, const char* path,
                      const gdGaitReadOptions* o, const gyroCol* gc, size_t ng, int have[2][GD_NSEG][6], size_t n,
                      int gaps, char* err, size_t err_sz) {
  /* time base: the time column (tc >= 0), or the given rate for evenly spaced rows */
  double rate = o->rate_hz > 0 ? o->rate_hz : NAN;
  if (tc >= 0) GD_TRY(check_time(t, tv, (size_t)tc, n, err, err_sz));
  else
    GD_RETURN_IF(!isfinite(rate), GD_ERR_ARG, err, err_sz,
                 "%s:1: no time_s column; give --rate HZ for evenly spaced rows", path);

  /* gaps: NaN runs up to max_gap_s are interpolated */
  double rate_est = tc >= 0 ? gd_imu_rate_from_time(tv, n) : rate;
  if (!(rate_est > 0)) return GD_ERR_NOMEM; /* times increase strictly: only its scratch can fail */
  size_t maxgap = gdi_gait_gap_samples(o->max_gap_s, rate_est, n);
  GD_TRY(check_time_gaps(t, tc >= 0 ? tv : NULL, path, o, isfinite(rate) ? rate : rate_est, n, err, err_sz));
  GD_TRY(check_channels(rec, t, path, o, gc, ng, n, maxgap, gaps, err, err_sz));
  GD_TRY(check_gravity(rec, have, n, path, err, err_sz));

  /* uneven or re-rated timestamps (worst interval more than 1 % off):
   * linear resampling onto a uniform grid */
  double t0 = 0.0;
  if (tc >= 0) {
    t0 = tv[0];
    if (!isfinite(rate)) rate = rate_est;
    double dt = 1.0 / rate, worst = 0;
    for (size_t i = 0; i + 1 < n; i++) worst = fmax(worst, fabs(tv[i + 1] - tv[i] - dt));
    if (worst > 0.01 * dt) GD_TRY(resample_all(rec, tv, &n, rate, path, err, err_sz));
  }

  /* the input of the analysis; an accelerometer on a segment without a gyroscope is kept
   * and noted (its sagittal axis comes from the gyroscope, anchor.h) */
  gdGaitInput* gi = &rec->in;
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) gi->gyro[s][g] = rec->gyro[s][g];
  gdi_gait_describe(rec, have, o, n, t0, rate);
  GD_RETURN_IF((double)n < o->min_duration_s * rate, GD_ERR_NODATA, err, err_sz,
               "%s: %.2f s of data; at least %g s are needed", path, (double)n / rate, o->min_duration_s);
  return GD_OK;
}

void gdi_gait_describe(gdGaitRecording* rec, int have[2][GD_NSEG][6], const gdGaitReadOptions* o, size_t n,
                       double t0, double rate) {
  gdGaitInput* gi = &rec->in;
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) gi->naxes[s][g] = have[s][g][0] + have[s][g][1] + have[s][g][2];
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      int na = have[s][g][ACC] + have[s][g][ACC + 1] + have[s][g][ACC + 2];
      if (!na) continue;
      rec->acc_naxes[s][g] = na;
      if (!gi->naxes[s][g]) {
        size_t ln = strlen(rec->note);
        if (ln + 3 < sizeof rec->note)
          snprintf(rec->note + ln, sizeof rec->note - ln, "%s%s %s accelerometer without a gyroscope (not anchored)",
                   ln ? "; " : "", side_name[s], seg_name[g]);
      }
    }
  gi->n = n, gi->t0 = t0, gi->rate_hz = rate;
  if (o->axis >= 0) {
    gi->axis_given = 1;
    gi->axis[o->axis] = o->flip ? -1.0 : 1.0;
  }
}

/* the options of both readers */
static gdStatus check_options(const char* path, const gdGaitReadOptions* o, char* err, size_t err_sz) {
  GD_RETURN_IF(o->axis > 2 || !(o->max_gap_s >= 0) || !(o->min_duration_s >= 0) || o->threads < 0, GD_ERR_ARG, err,
               err_sz, "%s: read options out of range (axis %d, max gap %g s, min duration %g s, threads %d)", path,
               o->axis, o->max_gap_s, o->min_duration_s, o->threads);
  return GD_OK;
}

/* the end of the readers: free the working set; on failure no partial
 * recording is left (an out-of-memory gets its message here) */
static gdStatus read_finish(gdStatus st, gdGaitRecording* rec, const char* path, gdTable* t, gyroCol* gc,
                            char* err, size_t err_sz) {
  if (st == GD_ERR_NOMEM) gdi_errf(err, err_sz, st, "%s: out of memory", path);
  gdi_free(gc);
  gd_table_free(t);
  if (st != GD_OK) gd_gait_recording_free(rec);
  return st;
}

/* the CSV table: NaN and empty fields allowed (gaps are filled afterwards) */
static gdStatus read_table(const char* path, const gdGaitReadOptions* o, int header_rows, gdTable** t, char* err,
                           size_t err_sz) {
  gdCsvOptions co = gd_csv_default_options;
  co.empty = GD_CSV_EMPTY_NAN;
  co.allow_nonfinite = 1;
  co.header_rows = header_rows;
  co.progress = o->progress;
  co.progress_user = o->progress_user;
  return gd_csv_read(path, &co, t, err, err_sz);
}

/* ------------------------------------------------------------------------ */
/* OpenSim .sto: IMU angular velocities (DataType=Vec3) or scalar columns */

#define STO_LINE_MAX (1 << 20) /* longest header or label line looked at */

/* the next line of f into *buf (grown; line break removed); 0 at the end of
 * the file, -1 out of memory, -2 longer than STO_LINE_MAX (not a header) */
static int next_line(FILE* f, char** buf, size_t* cap) {
  size_t len = 0;
  for (;;) {
    if (*cap - len < 2) {
      size_t nc = *cap ? 2 * *cap : 512;
      if (nc > STO_LINE_MAX) return -2;
      char* b = gdi_realloc(*buf, nc);
      if (!b) return -1;
      *buf = b, *cap = nc;
    }
    if (!fgets(*buf + len, (int)(*cap - len), f)) {
      (*buf)[len] = '\0';
      return len > 0;
    }
    len += strlen(*buf + len);
    if (len && (*buf)[len - 1] == '\n') break;
  }
  while (len && ((*buf)[len - 1] == '\n' || (*buf)[len - 1] == '\r')) len--;
  (*buf)[len] = '\0';
  return 1;
}

/* what the header says (the keys OpenSim's own reader uses, DelimFileAdapter) */
typedef struct stoHeader {
  int endheader;      /* 1: an "endheader" line was found */
  char datatype[64];  /* DataType= value ("" when absent) */
  long datatype_line; /* its line */
  int in_degrees;     /* inDegrees=yes */
  double data_rate;   /* DataRate= value, Hz (NaN when absent) */
  char* labels;       /* the label line after endheader (owned; NULL when none) */
  long label_line;
} stoHeader;

/* text without leading and trailing blanks, in place */
static char* trim(char* s) {
  while (*s == ' ' || *s == '\t') s++;
  size_t n = strlen(s);
  while (n && (s[n - 1] == ' ' || s[n - 1] == '\t')) s[--n] = '\0';
  return s;
}

/* case-insensitive equality of a[0..n) and b */
static int ieqn(const char* a, size_t n, const char* b) {
  for (size_t i = 0; i < n; i++, b++)
    if (!*b || tolower((unsigned char)a[i]) != tolower((unsigned char)*b)) return 0;
  return *b == '\0';
}

/* scan the header of path up to and including the label line */
static gdStatus sto_header(const char* path, stoHeader* h, char* err, size_t err_sz) {
  memset(h, 0, sizeof *h);
  h->data_rate = NAN;
  FILE* f = fopen(path, "rb");
  GD_RETURN_IF(!f, GD_ERR_IO, err, err_sz, "%s: cannot open", path);
  char* buf = NULL;
  size_t cap = 0;
  long line = 0;
  int r;
  while ((r = next_line(f, &buf, &cap)) > 0) {
    line++;
    char* s = trim(buf);
    if (!h->endheader) {
      if (!strcmp(s, "endheader")) {
        h->endheader = 1;
        continue;
      }
      char* eq = strchr(s, '=');
      if (!eq || eq == s) continue;
      *eq = '\0';
      char *k = trim(s), *v = trim(eq + 1);
      if (!strcmp(k, "DataType")) {
        snprintf(h->datatype, sizeof h->datatype, "%s", v);
        h->datatype_line = line;
      } else if (!strcmp(k, "inDegrees")) {
        h->in_degrees = ieqn(v, strlen(v), "yes") || ieqn(v, strlen(v), "true") || !strcmp(v, "1");
      } else if (!strcmp(k, "DataRate")) {
        char* e;
        double d = strtod(v, &e);
        if (e != v && !*trim(e) && d > 0 && isfinite(d)) h->data_rate = d;
      }
      continue;
    }
    if (!*s) continue; /* blank lines before the labels */
    size_t n = strlen(s) + 1;
    h->labels = gdi_malloc(n);
    if (h->labels) memcpy(h->labels, s, n);
    h->label_line = line;
    break;
  }
  gdi_free(buf);
  fclose(f);
  /* a line too long for a header ends the scan: the table reader names it */
  GD_RETURN_IF(r == -1 || (h->label_line && !h->labels), GD_ERR_NOMEM, err, err_sz, "%s:%ld: out of memory", path,
               line + 1);
  return GD_OK;
}

/* an IMU on a thigh, shank or foot from its label: {femur|thigh|tibia|shank|calcn|foot}_
 * {r|l|right|left} or {r|l|right|left}_{femur|...}, with or without "_imu", any case
 * (OpenSense names an IMU after its body: femur_r_imu, tibia_l_imu, calcn_r_imu) */
static int parse_imu_name(const char* name, size_t len, int* side, int* seg) {
  static const char* const segw[6] = {"femur", "thigh", "tibia", "shank", "calcn", "foot"};
  static const int segv[6] = {GD_THIGH, GD_THIGH, GD_SHANK, GD_SHANK, GD_FOOT, GD_FOOT};
  static const char* const sidew[4] = {"l", "left", "r", "right"};
  if (len > 4 && ieqn(name + len - 4, 4, "_imu")) len -= 4;
  for (int a = 0; a < 6; a++)
    for (int b = 0; b < 4; b++) {
      size_t la = strlen(segw[a]), lb = strlen(sidew[b]);
      if (len != la + 1 + lb) continue;
      int seg_first = ieqn(name, la, segw[a]) && name[la] == '_' && ieqn(name + la + 1, lb, sidew[b]);
      int side_first = ieqn(name, lb, sidew[b]) && name[lb] == '_' && ieqn(name + lb + 1, la, segw[a]);
      if (seg_first || side_first) {
        *seg = segv[a];
        *side = b < 2 ? 0 : 1;
        return 1;
      }
    }
  return 0;
}

/* append ", name" (or "name" first) to a list, "..." once it is full */
static void list_add(char* list, size_t sz, const char* name, size_t len) {
  size_t n = strlen(list);
  if (n + 4 >= sz || !strcmp(list + (n >= 3 ? n - 3 : 0), "...")) return;
  if (n + len + 6 >= sz) snprintf(list + n, sz - n, "%s...", n ? ", " : "");
  else snprintf(list + n, sz - n, "%s%.*s", n ? ", " : "", (int)len, name);
}

/* the IMU columns of a Vec3 table (label_x, label_y, label_z each) */
static gdStatus find_imu_columns(const gdTable* t, const char* path, const stoHeader* h, gyroCol* gc, size_t* ng,
                                 int have[2][GD_NSEG][6], char* note, size_t note_sz, char* err, size_t err_sz) {
  static const char* const side_adj[2] = {"left", "right"};
  double f = h->in_degrees ? GD_PI / 180.0 : 1.0;
  size_t first[2][GD_NSEG] = {{0, 0, 0}, {0, 0, 0}};
  char all[200] = "", ignored[200] = "";
  size_t nignored = 0;
  *ng = 0;
  for (size_t c = 1; c + 2 < t->ncols; c += 3) {
    const char* nm = t->col[c].name;
    size_t len = strlen(nm) - 2, fcol = 2 + (c - 1) / 3; /* without the "_x" */
    list_add(all, sizeof all, nm, len);
    int s, g;
    if (!parse_imu_name(nm, len, &s, &g)) {
      list_add(ignored, sizeof ignored, nm, len);
      nignored++;
      continue;
    }
    if (first[s][g]) {
      const char* pn = t->col[1 + 3 * (first[s][g] - 2)].name;
      return gdi_errf(err, err_sz, GD_ERR_FORMAT,
                      "%s:%ld:%zu: column '%.*s': a second %s %s IMU (the first is column %zu '%.*s')", path,
                      h->label_line, fcol, (int)len, nm, side_adj[s], seg_name[g], first[s][g],
                      (int)(strlen(pn) - 2), pn);
    }
    first[s][g] = fcol;
    for (int ax = 0; ax < 3; ax++) {
      have[s][g][ax] = 1;
      gc[(*ng)++] = (gyroCol){c + (size_t)ax, s, g, ax, f, fcol, 1, 0};
    }
  }
  GD_RETURN_IF(!first[0][GD_SHANK] && !first[1][GD_SHANK] && !first[0][GD_FOOT] && !first[1][GD_FOOT],
               GD_ERR_NODATA, err, err_sz,
               "%s:%ld: no shank or foot IMU (expected a column tibia_r_imu, tibia_l_imu, calcn_r_imu or "
               "calcn_l_imu; shank_r, right_foot, ... with or without _imu are also accepted); the file has %s",
               path, h->label_line, all[0] ? all : "no IMU columns");
  if (nignored)
    snprintf(note, note_sz, "ignored %zu IMU column%s on no thigh, shank or foot: %s", nignored,
             nignored == 1 ? "" : "s", ignored);
  return GD_OK;
}

/* the file name says accelerations (OpenSense's <base>_linear_accelerations.sto) */
static int name_says_accel(const char* path) {
  const char* b = path;
  for (const char* p = path; *p; p++)
    if (*p == '/' || *p == '\\') b = p + 1;
  for (; *b; b++)
    if (ieqn(b, 5, "accel")) return 1;
  return 0;
}

/* append "; text" to a note */
static void note_add(char* note, size_t sz, const char* text) {
  size_t n = strlen(note);
  if (n + 3 < sz) snprintf(note + n, sz - n, "%s%s", n ? "; " : "", text);
}

gdStatus gd_gait_read_sto(gdGaitRecording* rec, const char* path, const gdGaitReadOptions* opt, char* err,
                          size_t err_sz) {
  GD_RETURN_IF(!rec || !path, GD_ERR_ARG, err, err_sz, "gait: no recording or path");
  memset(rec, 0, sizeof *rec);
  const gdGaitReadOptions* o = opt ? opt : &gd_gait_read_default_options;
  GD_TRY(check_options(path, o, err, err_sz));

  /* the header first: a table of another kind is refused before its data is read */
  stoHeader h;
  GD_TRY(sto_header(path, &h, err, err_sz));
  gdi_free(h.labels);
  const char* dt = h.datatype;
  int vec = !strcmp(dt, "Vec3");
  if (!strcmp(dt, "Quaternion"))
    return gdi_errf(err, err_sz, GD_ERR_UNSUPPORTED,
                    "%s:%ld: DataType=Quaternion holds IMU orientations, not angular velocities (expected "
                    "DataType=Vec3 rates in rad/s, e.g. OpenSense's <base>_angular_velocity.sto)",
                    path, h.datatype_line);
  if (dt[0] && !vec && strcmp(dt, "double"))
    return gdi_errf(err, err_sz, GD_ERR_UNSUPPORTED,
                    "%s:%ld: DataType=%s is not an angular-velocity table (expected DataType=Vec3 with one x,y,z "
                    "cell per IMU in rad/s, or double columns named {left,right}_{thigh,shank,foot}_gyr_{x,y,z}_"
                    "{dps|rad_s})",
                    path, h.datatype_line, dt);
  if (vec && name_says_accel(path))
    return gdi_errf(err, err_sz, GD_ERR_FORMAT,
                    "%s: the file name says accelerations (OpenSense writes <base>_linear_accelerations.sto in "
                    "the same Vec3 layout as angular velocities); expected the angular velocities "
                    "(<base>_angular_velocity.sto)",
                    path);

  /* the table (tab-separated cells, x,y,z components; NaN kept for the gap filling) */
  gdTable* t = NULL;
  GD_TRY(gd_opensim_read(path, &t, err, err_sz));
  rec->rows = t->nrows;
  int have[2][GD_NSEG][6] = {{{0}}};
  size_t ng = 0;
  gyroCol* gc = gdi_calloc(t->ncols + 1, sizeof *gc);
  gdStatus st = gc ? GD_OK : GD_ERR_NOMEM;
  if (st == GD_OK && t->nrows < 2) st = gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: no data rows", path);
  if (st == GD_OK)
    st = vec ? find_imu_columns(t, path, &h, gc, &ng, have, rec->note, sizeof rec->note, err, err_sz)
             : find_columns(t, path, h.label_line, 1, o, gc, &ng, have, err, err_sz);
  if (st == GD_OK) st = fill_from_table(rec, t, gc, ng, have);
  if (st == GD_OK) st = build(rec, t, t->col[0].v, 0, path, o, gc, ng, have, t->nrows, 1, err, err_sz);
  /* the time stamps are what counts; a header DataRate they contradict is noted */
  if (st == GD_OK && isfinite(h.data_rate)) {
    double fs = gd_imu_rate_from_time(t->col[0].v, t->nrows);
    if (fs > 0 && fabs(fs - h.data_rate) > 0.01 * h.data_rate) {
      char msg[160];
      snprintf(msg, sizeof msg, "the header's DataRate=%g Hz disagrees with the time stamps (%.6g Hz), which are used",
               h.data_rate, fs);
      note_add(rec->note, sizeof rec->note, msg);
    }
  }
  return read_finish(st, rec, path, t, gc, err, err_sz);
}

gdStatus gd_gait_read(gdGaitRecording* rec, const char* path, const gdGaitReadOptions* opt, char* err,
                      size_t err_sz) {
  if (path && gd_io_format_from_path(path) == GD_FORMAT_MOT) return gd_gait_read_sto(rec, path, opt, err, err_sz);
  return gd_gait_read_csv(rec, path, opt, err, err_sz);
}

gdStatus gd_gait_sto_has_gyro(const char* path, int* found, char* err, size_t err_sz) {
  GD_RETURN_IF(!path || !found, GD_ERR_ARG, err, err_sz, "gait: no path or result");
  *found = 0;
  stoHeader h;
  GD_TRY(sto_header(path, &h, err, err_sz));
  if (h.endheader && h.labels) {
    /* labels split like gd_opensim_read (gdi_split): at tabs when there are any, each
     * label trimmed of blanks and CRs, else at runs of blanks, tabs and CRs */
    static const char blank[] = " \t\r\n";
    const char* sep = strchr(h.labels, '\t') ? "\t" : blank;
    size_t k = 0;
    for (char* p = h.labels; *p && !*found; k++) {
      size_t len = strcspn(p, sep);
      const char* q = p;
      while (len && memchr(blank, *q, 4)) q++, len--;
      while (len && memchr(blank, q[len - 1], 4)) len--;
      int s, g, a;
      const char* unit;
      if (k > 0 && len && (parse_imu_name(q, len, &s, &g) || (len > 4 && ieqn(q + len - 4, 4, "_imu")) ||
                           parse_gyro_name(q, len, &s, &g, &a, &unit)))
        *found = 1;
      p += strcspn(p, sep);
      p += strspn(p, sep);
    }
  }
  gdi_free(h.labels);
  return GD_OK;
}

/* ------------------------------------------------------------------------ */
/* reading through a sensor map (gait_map.h) */

int gd_gait_map_segment(const char* sensor, int* side, int* seg) {
  return sensor && side && seg && parse_imu_name(sensor, strlen(sensor), side, seg);
}

/* the column named `want` (blanks around it ignored, as the CSV reader trims the header's) */
static long map_column(const gdTable* t, const char* want) {
  char buf[GD_MAP_NAME];
  snprintf(buf, sizeof buf, "%s", want);
  return gd_table_find(t, trim(buf));
}

/* the gyroscope and accelerometer columns the map names */
static gdStatus find_map_columns(const gdTable* t, const char* path, const gdSensorMap* map, gyroCol* gc,
                                 size_t* ng, int have[2][GD_NSEG][6], char* err, size_t err_sz) {
  *ng = 0;
  for (size_t k = 0; k < map->nsensors; k++) {
    const gdSensorMapEntry* e = &map->sensor[k];
    int s, g;
    GD_RETURN_IF(!gd_gait_map_segment(e->sensor, &s, &g), GD_ERR_ARG, err, err_sz,
                 "%s: map sensor '%s' is not a leg segment", path, e->sensor);
    for (int a = 0; a < 2; a++)
      for (int ax = 0; ax < 3; ax++) {
        const char* nm = a ? e->acc[ax] : e->gyr[ax];
        if (!nm[0]) continue;
        long c = map_column(t, nm);
        GD_RETURN_IF(c < 0, GD_ERR_FORMAT, err, err_sz, "%s:1: map sensors.%s: no column '%s' in the file", path,
                     e->sensor, nm);
        GD_RETURN_IF(have[s][g][a * ACC + ax], GD_ERR_FORMAT, err, err_sz,
                     "%s:1: map sensors.%s: axis %c given twice", path, e->sensor, 'x' + ax);
        have[s][g][a * ACC + ax] = 1;
        gc[(*ng)++] = (gyroCol){(size_t)c, s, g, ax, a ? e->acc_to_m_s2 : e->gyr_to_rad_s, 0, 0, a};
      }
  }
  int nevent = 0;
  for (int s = 0; s < 2; s++)
    for (int ax = 0; ax < 3; ax++) nevent += have[s][GD_SHANK][ax] + have[s][GD_FOOT][ax];
  GD_RETURN_IF(!nevent, GD_ERR_NODATA, err, err_sz, "%s: the map names no shank or foot gyroscope", path);
  return GD_OK;
}

/* a sensor's rows that repeat the previous row on every one of its channels
 * (2 or more; ch[c][stride * i]) become NaN, to be interpolated between its
 * own samples; the note says how many. More repeats in a row than maxgap
 * (a sensor that stopped sending) is an error naming the first of them
 * (its line when t holds the rows). */
static gdStatus mark_repeats(double* const* ch, size_t nch, size_t stride, size_t n, const char* sensor, double rate,
                             size_t maxgap, double max_gap_s, const gdTable* t, const char* path, char* note,
                             size_t note_sz, char* err, size_t err_sz) {
  size_t rep = 0, run = 0, longest = 0, first = 0;
  if (nch < 2) return GD_OK;
  /* from the last row back, so a run of repeats compares with the sample itself */
  for (size_t i = n - 1; i > 0; i--) {
    int same = 1;
    for (size_t c = 0; c < nch && same; c++) same = ch[c][stride * i] == ch[c][stride * (i - 1)];
    run = same ? run + 1 : 0;
    if (run > longest) longest = run, first = i;
    if (!same) continue;
    for (size_t c = 0; c < nch; c++) ch[c][stride * i] = NAN;
    rep++;
  }
  GD_RETURN_IF(longest > maxgap, GD_ERR_NODATA, err, err_sz,
               "%s:%ld: map sensors.%s: every channel repeats the row before on %zu rows from here (a sensor that "
               "stopped sending?), longer than the %.1f s that are interpolated; a map without the sensor reads the "
               "others",
               path, row_line(t, first), sensor, longest, max_gap_s);
  gdi_gait_repeats_note(note, note_sz, sensor, rep, n, rate);
  return GD_OK;
}

void gdi_gait_repeats_note(char* note, size_t note_sz, const char* sensor, size_t rep, size_t n, double rate) {
  if (!rep) return;
  char msg[200];
  if (rep * 10 >= n * 3) /* 30 % or more: a sensor slower than the rows */
    snprintf(msg, sizeof msg,
             "%s: %zu of %zu samples repeat the previous one (true rate ~%.0f Hz): interpolated to %.4g Hz",
             sensor, rep, n, rate * (double)(n - rep) / (double)n, rate);
  else
    snprintf(msg, sizeof msg, "%s: %zu repeated sample%s (every channel equal to the previous row) interpolated",
             sensor, rep, rep == 1 ? "" : "s");
  note_add(note, note_sz, msg);
}

/* ------------------------------------------------------------------------ */
/* the CSV readers: the one-pass reader (gait_csv_fast.h), the table reader
 * (gd_csv_read) for every file the first does not take */

/* the columns of a CSV: by name and unit, or by the map; *tc the time column (-1: none) */
gdStatus gdi_gait_csv_columns(const gdTable* t, const char* path, const gdSensorMap* map,
                                 const gdGaitReadOptions* o, gyroCol* gc, size_t* ng, int have[2][GD_NSEG][6],
                                 long* tc, char* err, size_t err_sz) {
  if (!map) {
    GD_TRY(find_columns(t, path, 1, 0, o, gc, ng, have, err, err_sz));
    *tc = gd_table_find(t, "time_s");
    return GD_OK;
  }
  GD_TRY(find_map_columns(t, path, map, gc, ng, have, err, err_sz));
  *tc = -1;
  for (size_t k = 0; map->time[0] && k <= map->ntime_alt; k++) {
    const char* nm = k ? map->time_alt[k - 1] : map->time;
    long c = map_column(t, nm);
    GD_RETURN_IF(c < 0, GD_ERR_FORMAT, err, err_sz, "%s:1: map time column '%s' is not in the file", path, nm);
    for (size_t j = 0; j < *ng; j++)
      GD_RETURN_IF(gc[j].col == (size_t)c, GD_ERR_FORMAT, err, err_sz,
                   "%s:1: map time column '%s' is also a sensor's %s column", path, nm, gc[j].acc ? "acc" : "gyr");
    if (!k) *tc = c;
  }
  return GD_OK;
}

/* the map's clock when its first time column (*tc, values *tv, scaled to s)
 * does not increase strictly: the first of its other time columns that does,
 * scaled in place, and the note says so; else the first one's error. Only
 * when t holds the rows (the one-pass reader leaves such a file to the table
 * reader, which comes here with every column). */
static gdStatus map_clock(gdGaitRecording* rec, const gdTable* t, long* tc, double** tv, const gdSensorMap* map,
                          size_t n, char* err, size_t err_sz) {
  gdStatus st = check_time(t, *tv, (size_t)*tc, n, err, err_sz);
  if (st == GD_OK || t->nrows != n) return st;
  size_t bad = 0; /* the first row whose time is not a number or not after the one before */
  while (bad < n && isfinite((*tv)[bad]) && (bad == 0 || (*tv)[bad] > (*tv)[bad - 1])) bad++;
  for (size_t k = 0; k < map->ntime_alt; k++) {
    long c = map_column(t, map->time_alt[k]);
    double* v = t->col[c].v;
    for (size_t i = 0; i < n; i++) v[i] *= map->time_to_s;
    char unused[8];
    if (check_time(t, v, (size_t)c, n, unused, sizeof unused) != GD_OK) continue;
    char msg[3 * GD_MAP_NAME];
    snprintf(msg, sizeof msg, "time from '%s': the map's first clock, '%s', does not increase at line %ld",
             map->time_alt[k], map->time, row_line(t, bad));
    note_add(rec->note, sizeof rec->note, msg);
    *tc = c, *tv = v;
    if (err_sz) err[0] = '\0'; /* the first clock's error is not this reading's */
    return GD_OK;
  }
  return st;
}

/* 1 when every row of the channels ch[c][stride * i] equals the first */
static int all_same(double* const* ch, size_t nch, size_t stride, size_t n) {
  for (size_t c = 0; c < nch; c++)
    for (size_t i = 1; i < n; i++)
      if (!(ch[c][stride * i] == ch[c][0])) return 0;
  return 1;
}

/* a sensor left out: its channels taken from gc[0..*ng) and have */
static void drop_sensor(gyroCol* gc, size_t* ng, int have[2][GD_NSEG][6], int s, int g) {
  size_t m = 0;
  for (size_t c = 0; c < *ng; c++)
    if (!(gc[c].side == s && gc[c].seg == g)) gc[m++] = gc[c];
  *ng = m;
  memset(have[s][g], 0, sizeof have[s][g]);
}

/* what a map does before the recording is built: the time in seconds, checked;
 * every sensor's repeated rows made gaps (its channels in the table's columns
 * when t holds the rows, else in the sensor arrays); a sensor whose every row
 * is the same (one that was not recording) left out and noted, when t holds
 * the rows (else GD_ERR_UNSUPPORTED: the table reader does it) */
static gdStatus map_prepare(gdGaitRecording* rec, const gdTable* t, double** tvp, long* tcp, const gdSensorMap* map,
                            const char* path, const gdGaitReadOptions* o, gyroCol* gc, size_t* ng,
                            int have[2][GD_NSEG][6], size_t n, char* err, size_t err_sz) {
  if (*tcp >= 0) {
    for (size_t i = 0; i < n; i++) (*tvp)[i] *= map->time_to_s;
    GD_TRY(map_clock(rec, t, tcp, tvp, map, n, err, err_sz));
  }
  double rate_t = *tcp >= 0 ? gd_imu_rate_from_time(*tvp, n) : NAN;
  double rate = o->rate_hz > 0 ? o->rate_hz : rate_t;
  /* the longest NaN run build() fills, from the same rate */
  size_t maxgap = gdi_gait_gap_samples(o->max_gap_s, *tcp >= 0 ? rate_t : o->rate_hz, n);
  int in_table = t->nrows == n, events = 0;
  char dropped[GD_MAP_MAX_SENSORS * GD_MAP_NAME] = "";
  for (size_t k = 0; k < map->nsensors; k++) {
    int s, g;
    gd_gait_map_segment(map->sensor[k].sensor, &s, &g);
    double* ch[6];
    size_t nch = 0, stride = in_table ? 1 : CH_STRIDE;
    for (size_t c = 0; c < *ng; c++)
      if (gc[c].side == s && gc[c].seg == g) ch[nch++] = in_table ? t->col[gc[c].col].v : chan(rec, &gc[c]);
    if (nch >= 2 && all_same(ch, nch, stride, n)) {
      GD_RETURN_IF(!in_table, GD_ERR_UNSUPPORTED, err, err_sz, "a sensor without data");
      char msg[GD_MAP_NAME + 96];
      snprintf(msg, sizeof msg, "%s: no data (each of its %zu rows the same: a sensor not recording): left out",
               map->sensor[k].sensor, n);
      note_add(rec->note, sizeof rec->note, msg);
      size_t ld = strlen(dropped);
      snprintf(dropped + ld, sizeof dropped - ld, "%s%s", ld ? ", " : "", map->sensor[k].sensor);
      drop_sensor(gc, ng, have, s, g);
      continue;
    }
    events += g != GD_THIGH && nch > 0;
    GD_TRY(mark_repeats(ch, nch, stride, n, map->sensor[k].sensor, rate, maxgap, o->max_gap_s, t, path, rec->note,
                        sizeof rec->note, err, err_sz));
  }
  GD_RETURN_IF(!events, GD_ERR_NODATA, err, err_sz,
               "%s: no shank or foot gyroscope of the map has data (%s: each of the %zu rows the same)", path, dropped,
               n);
  return GD_OK;
}

/* the CSV through the table reader */
static gdStatus read_csv_table(gdGaitRecording* rec, const char* path, const gdSensorMap* map,
                               const gdGaitReadOptions* o, char* err, size_t err_sz) {
  gdTable* t = NULL;
  GD_TRY(read_table(path, o, map && map->header_rows > 0 ? map->header_rows : 1, &t, err, err_sz));
  size_t n = rec->rows = t->nrows;
  int have[2][GD_NSEG][6] = {{{0}}};
  size_t ng = 0;
  long tc = -1;
  gyroCol* gc = gdi_calloc(map ? 6 * map->nsensors + 1 : t->ncols + 1, sizeof *gc);
  gdStatus st = gc ? GD_OK : GD_ERR_NOMEM;
  if (st == GD_OK && n < 2) st = gdi_errf(err, err_sz, GD_ERR_NODATA, "%s: no data rows", path);
  if (st == GD_OK) st = gdi_gait_csv_columns(t, path, map, o, gc, &ng, have, &tc, err, err_sz);
  double* tv = tc >= 0 ? t->col[tc].v : NULL;
  if (st == GD_OK && map) st = map_prepare(rec, t, &tv, &tc, map, path, o, gc, &ng, have, n, err, err_sz);
  if (st == GD_OK) st = fill_from_table(rec, t, gc, ng, have);
  if (st == GD_OK) st = build(rec, t, tv, tc, path, o, gc, ng, have, n, 1, err, err_sz);
  return read_finish(st, rec, path, t, gc, err, err_sz);
}

/* where the one-pass reader puts each column: the time in group 0 when there
 * is one, then an n×3 group per sensor array; a column given twice is left
 * to the table reader */
static gdStatus fast_layout(const gdTable* h, const gyroCol* gc, size_t ng, int have[2][GD_NSEG][6], long tc,
                            int* dst, size_t* off, gdiFcsvGroup* grp, size_t* ngrp, int slot[2][2][GD_NSEG]) {
  for (size_t j = 0; j < h->ncols; j++) dst[j] = -1, off[j] = 0;
  *ngrp = 0;
  if (tc >= 0) {
    dst[tc] = (int)(*ngrp)++;
    grp[0] = (gdiFcsvGroup){1, NULL};
  }
  for (int a = 0; a < 2; a++)
    for (int s = 0; s < 2; s++)
      for (int g = 0; g < GD_NSEG; g++) {
        slot[a][s][g] = -1;
        if (!(have[s][g][a * ACC] || have[s][g][a * ACC + 1] || have[s][g][a * ACC + 2])) continue;
        slot[a][s][g] = (int)*ngrp;
        grp[(*ngrp)++] = (gdiFcsvGroup){CH_STRIDE, NULL};
      }
  for (size_t k = 0; k < ng; k++) {
    if (dst[gc[k].col] >= 0) return GD_ERR_UNSUPPORTED;
    dst[gc[k].col] = slot[gc[k].acc][gc[k].side][gc[k].seg];
    off[gc[k].col] = (size_t)gc[k].axis;
  }
  return GD_OK;
}

/* the CSV through the one-pass reader; GD_ERR_UNSUPPORTED (why: the reason):
 * a file for the table reader, which then reads it (errors included) */
static gdStatus read_csv_fast(gdGaitRecording* rec, const char* path, const gdSensorMap* map,
                              const gdGaitReadOptions* o, char* why, size_t why_sz) {
  gdiFastCsv fc;
  gdStatus st = gdi_fcsv_open(&fc, path, map && map->header_rows > 0 ? map->header_rows : 1);
  fc.threads = o->threads;
  size_t nc = fc.hdr ? fc.hdr->ncols : 0, ng = 0, ngrp = 0, n = 0;
  gyroCol* gc = gdi_calloc(nc + (map ? 6 * map->nsensors : 0) + 1, sizeof *gc);
  int* dst = gdi_malloc((nc + 1) * sizeof *dst);
  size_t* off = gdi_malloc((nc + 1) * sizeof *off);
  int have[2][GD_NSEG][6] = {{{0}}}, slot[2][2][GD_NSEG];
  long tc = -1;
  int nonfinite = 0;
  gdiFcsvGroup grp[GDI_FCSV_GROUPS];
  if (st == GD_OK && !(gc && dst && off)) st = GD_ERR_NOMEM;
  if (st == GD_OK) st = gdi_gait_csv_columns(fc.hdr, path, map, o, gc, &ng, have, &tc, why, why_sz);
  if (st == GD_OK) st = fast_layout(fc.hdr, gc, ng, have, tc, dst, off, grp, &ngrp, slot);
  if (st == GD_OK) st = gdi_fcsv_read(&fc, dst, off, grp, ngrp, &n, &nonfinite, o->progress, o->progress_user);
  double* tv = NULL;
  if (st == GD_OK) {
    tv = tc >= 0 ? grp[0].v : NULL;
    for (int a = 0; a < 2; a++)
      for (int s = 0; s < 2; s++)
        for (int g = 0; g < GD_NSEG; g++)
          (a ? rec->acc : rec->gyro)[s][g] = slot[a][s][g] >= 0 ? grp[slot[a][s][g]].v : NULL;
    rec->rows = n;
    zero_missing(rec, have, n);
    if (n < 2) st = GD_ERR_NODATA;
  }
  if (st == GD_OK && map) st = map_prepare(rec, fc.hdr, &tv, &tc, map, path, o, gc, &ng, have, n, why, why_sz);
  /* NaN only where a field was (or a map's repeats are): else no gap to fill */
  if (st == GD_OK) st = build(rec, fc.hdr, tv, tc, path, o, gc, ng, have, n, nonfinite || map, why, why_sz);
  if (st == GD_OK && o->progress) o->progress(o->progress_user, 1.0, "reading");
  if (st == GD_ERR_UNSUPPORTED && (fc.why[0] || !why[0]))
    snprintf(why, why_sz, "%s", fc.why[0] ? fc.why : "a column read twice");
  else if (st != GD_OK && st != GD_ERR_NOMEM) st = GD_ERR_UNSUPPORTED; /* the table reader says what */
  gdi_free(tv);
  gdi_free(dst);
  gdi_free(off);
  gdi_fcsv_close(&fc);
  return read_finish(st, rec, path, NULL, gc, why, why_sz);
}

gdStatus gdi_gait_csv_options(gdGaitReadOptions* ro, const char* path, const gdSensorMap* map,
                              const gdGaitReadOptions* opt, char* err, size_t err_sz) {
  *ro = opt ? *opt : gd_gait_read_default_options;
  if (map && !(ro->rate_hz > 0) && !map->time[0]) ro->rate_hz = map->rate_hz; /* the map's rate for untimed rows */
  return check_options(path, ro, err, err_sz);
}

gdStatus gdi_gait_read_csv_mode(gdGaitRecording* rec, const char* path, const gdSensorMap* map,
                                const gdGaitReadOptions* opt, int mode, char* err, size_t err_sz) {
  GD_RETURN_IF(!rec || !path, GD_ERR_ARG, err, err_sz, "gait: no recording or path");
  memset(rec, 0, sizeof *rec);
  GD_RETURN_IF(map && map->nsensors > GD_MAP_MAX_SENSORS, GD_ERR_ARG, err, err_sz,
               "%s: map with %zu sensors (at most %d)", path, map->nsensors, GD_MAP_MAX_SENSORS);
  gdGaitReadOptions ro;
  GD_TRY(gdi_gait_csv_options(&ro, path, map, opt, err, err_sz));
  if (mode != GDI_GAIT_READ_TABLE) {
    char why[512] = "";
    gdStatus st = read_csv_fast(rec, path, map, &ro, why, sizeof why);
    if (st == GD_ERR_NOMEM) return gdi_errf(err, err_sz, st, "%s: out of memory", path);
    if (st != GD_ERR_UNSUPPORTED || mode == GDI_GAIT_READ_FAST)
      return st == GD_OK ? st : gdi_errf(err, err_sz, st, "%s: not for the one-pass reader: %s", path, why);
  }
  return read_csv_table(rec, path, map, &ro, err, err_sz);
}

gdStatus gd_gait_read_csv(gdGaitRecording* rec, const char* path, const gdGaitReadOptions* opt, char* err,
                          size_t err_sz) {
  return gdi_gait_read_csv_mode(rec, path, NULL, opt, GDI_GAIT_READ_AUTO, err, err_sz);
}

gdStatus gd_gait_read_csv_map(gdGaitRecording* rec, const char* path, const gdSensorMap* map,
                              const gdGaitReadOptions* opt, char* err, size_t err_sz) {
  GD_RETURN_IF(!rec || !path || !map, GD_ERR_ARG, err, err_sz, "gait: no recording, path or map");
  return gdi_gait_read_csv_mode(rec, path, map, opt, GDI_GAIT_READ_AUTO, err, err_sz);
}
