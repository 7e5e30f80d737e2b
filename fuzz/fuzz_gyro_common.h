/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn fuzzing: what the two gyroscope-recording targets share
 * (fuzz_gyro_csv.c, fuzz_gyro_sto.c). The readers take a path, so each input
 * is written to a file in a private temporary directory first.
 *
 * The first input byte picks the read options (the rest is the file):
 *   bits 0-1  axis: detect, x, y, z          bit 2  flip
 *   bit 3     rate_hz 50 (else from time_s)  bits 4-5  min_duration_s 2, 0, 0.05, 0.5
 *   bits 6-7  max_gap_s 0.1, 0, 1, 0.02 (the .sto target uses bit 7 for the file name:
 *             angular velocities or linear accelerations, and bit 6 for 0.1 or 1 s) */
#ifndef GAITDYN_FUZZ_GYRO_COMMON_H
#define GAITDYN_FUZZ_GYRO_COMMON_H

#define _POSIX_C_SOURCE 200809L
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz_common.h"
#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_read.h"

static char gd_fuzz_dir[1024];
static char gd_fuzz_last[2048];

static void gd_fuzz_cleanup(void) {
  if (gd_fuzz_last[0]) remove(gd_fuzz_last);
  if (gd_fuzz_dir[0]) rmdir(gd_fuzz_dir);
}

/* write data to <private dir>/name; returns the path (aborts when it cannot) */
static const char* gd_fuzz_put(const char* name, const uint8_t* data, size_t size) {
  static char path[2048];
  if (!gd_fuzz_dir[0]) {
    const char* tmp = getenv("TMPDIR");
    snprintf(gd_fuzz_dir, sizeof gd_fuzz_dir, "%s/gd_fuzz_gyro_XXXXXX", tmp && tmp[0] ? tmp : "/tmp");
    GD_FUZZ_REQUIRE(mkdtemp(gd_fuzz_dir) != NULL);
    atexit(gd_fuzz_cleanup);
  }
  snprintf(path, sizeof path, "%s/%s", gd_fuzz_dir, name);
  if (gd_fuzz_last[0] && strcmp(gd_fuzz_last, path)) remove(gd_fuzz_last);
  snprintf(gd_fuzz_last, sizeof gd_fuzz_last, "%s", path);
  FILE* f = fopen(path, "wb");
  GD_FUZZ_REQUIRE(f != NULL);
  GD_FUZZ_REQUIRE(size == 0 || fwrite(data, 1, size, f) == size);
  GD_FUZZ_REQUIRE(fclose(f) == 0);
  return path;
}

/* the read options from the first byte; sto: bits 6-7 as described above */
static inline gdGaitReadOptions gd_fuzz_gyro_options(uint8_t b, int sto) {
  static const double min_dur[4] = {2.0, 0.0, 0.05, 0.5};
  static const double max_gap[4] = {0.1, 0.0, 1.0, 0.02};
  gdGaitReadOptions o = gd_gait_read_default_options;
  o.axis = (int)(b & 3) - 1;
  o.flip = (b >> 2) & 1;
  o.rate_hz = (b >> 3) & 1 ? 50.0 : 0.0;
  o.min_duration_s = min_dur[(b >> 4) & 3];
  o.max_gap_s = sto ? ((b >> 6) & 1 ? 1.0 : 0.1) : max_gap[(b >> 6) & 3];
  return o;
}

/* a failed read: a message naming the file, nothing left in the recording */
static inline void gd_fuzz_gyro_check_failure(const gdGaitRecording* rec, const char* path, const char* err) {
  if (!err[0] || !strstr(err, path)) fprintf(stderr, "message without the file: '%s'\n", err);
  GD_FUZZ_REQUIRE(err[0] != '\0');
  GD_FUZZ_REQUIRE(strstr(err, path) != NULL);
  static const gdGaitRecording zero;
  GD_FUZZ_REQUIRE(memcmp(rec, &zero, sizeof zero) == 0);
}

/* a recording read: its invariants (gait.h) */
static inline void gd_fuzz_gyro_check(const gdGaitRecording* rec, const gdGaitReadOptions* o) {
  const gdGaitInput* in = &rec->in;
  GD_FUZZ_REQUIRE(in->n > 0);
  GD_FUZZ_REQUIRE(isfinite(in->rate_hz) && in->rate_hz > 0);
  GD_FUZZ_REQUIRE(isfinite(in->t0));
  GD_FUZZ_REQUIRE(!(o->rate_hz > 0) || in->rate_hz == o->rate_hz);
  GD_FUZZ_REQUIRE((double)in->n >= o->min_duration_s * in->rate_hz);
  GD_FUZZ_REQUIRE(rec->rows >= 2);
  GD_FUZZ_REQUIRE(rec->resampled == 0 || rec->resampled == 1);
  GD_FUZZ_REQUIRE(rec->resampled || in->n == rec->rows);
  GD_FUZZ_REQUIRE(memchr(rec->note, '\0', sizeof rec->note) != NULL);
  /* axis: given for every sensor, or detected */
  GD_FUZZ_REQUIRE(in->axis_given == (o->axis >= 0));
  for (int k = 0; k < 3; k++)
    GD_FUZZ_REQUIRE(in->axis[k] == (o->axis == k ? (o->flip ? -1.0 : 1.0) : 0.0));
  int events = 0; /* shank or foot gyroscopes: the reader asks for one */
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      const double* a = in->gyro[s][g];
      GD_FUZZ_REQUIRE(a == rec->gyro[s][g]);
      int na = in->naxes[s][g];
      if (!a) {
        GD_FUZZ_REQUIRE(na == 0);
        continue;
      }
      GD_FUZZ_REQUIRE(na >= 1 && na <= 3);
      events += g != GD_THIGH;
      /* finite rates within the gyroscope range; a missing axis holds zeros */
      int zero_axes = 0;
      for (int k = 0; k < 3; k++) {
        int zero = 1;
        for (size_t i = 0; i < in->n; i++) {
          double v = a[3 * i + (size_t)k];
          GD_FUZZ_REQUIRE(isfinite(v) && fabs(v) <= GD_GAIT_MAX_RATE);
          zero &= v == 0.0;
        }
        zero_axes += zero;
      }
      GD_FUZZ_REQUIRE(zero_axes >= 3 - na);
    }
  GD_FUZZ_REQUIRE(events >= 1);
  /* accelerometers: finite specific forces within range on the same time base */
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      const double* a = rec->acc[s][g];
      int na = rec->acc_naxes[s][g];
      GD_FUZZ_REQUIRE(a ? na >= 1 && na <= 3 : na == 0);
      if (!a) continue;
      int zero_axes = 0;
      for (int k = 0; k < 3; k++) {
        int zero = 1;
        for (size_t i = 0; i < in->n; i++) {
          double v = a[3 * i + (size_t)k];
          GD_FUZZ_REQUIRE(isfinite(v) && fabs(v) <= GD_GAIT_MAX_ACC);
          zero &= v == 0.0;
        }
        zero_axes += zero;
      }
      GD_FUZZ_REQUIRE(zero_axes >= 3 - na);
    }
}

/* two readings of the same bytes are the same recording */
static inline void gd_fuzz_gyro_same(const gdGaitRecording* a, const gdGaitRecording* b) {
  GD_FUZZ_REQUIRE(a->in.n == b->in.n && a->rows == b->rows && a->resampled == b->resampled);
  GD_FUZZ_REQUIRE(a->in.t0 == b->in.t0 && a->in.rate_hz == b->in.rate_hz);
  GD_FUZZ_REQUIRE(a->in.axis_given == b->in.axis_given);
  GD_FUZZ_REQUIRE(memcmp(a->in.axis, b->in.axis, sizeof a->in.axis) == 0);
  GD_FUZZ_REQUIRE(memcmp(a->in.naxes, b->in.naxes, sizeof a->in.naxes) == 0);
  GD_FUZZ_REQUIRE(strcmp(a->note, b->note) == 0);
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      GD_FUZZ_REQUIRE(!a->gyro[s][g] == !b->gyro[s][g]);
      if (a->gyro[s][g])
        GD_FUZZ_REQUIRE(memcmp(a->gyro[s][g], b->gyro[s][g], 3 * a->in.n * sizeof(double)) == 0);
      GD_FUZZ_REQUIRE(!a->acc[s][g] == !b->acc[s][g] && a->acc_naxes[s][g] == b->acc_naxes[s][g]);
      if (a->acc[s][g])
        GD_FUZZ_REQUIRE(memcmp(a->acc[s][g], b->acc[s][g], 3 * a->in.n * sizeof(double)) == 0);
    }
}

/* the whole round for one file: read, check, read again through
 * gd_gait_read (by extension), compare, probe the header */
static inline void gd_fuzz_gyro_run(const char* path, const gdGaitReadOptions* o, int sto) {
  gdGaitRecording rec, again;
  char err[1024] = "", err2[1024] = "";
  memset(&rec, 0xA5, sizeof rec); /* overwritten whatever it held */
  gdStatus s = sto ? gd_gait_read_sto(&rec, path, o, err, sizeof err) : gd_gait_read_csv(&rec, path, o, err, sizeof err);
  memset(&again, 0x5A, sizeof again);
  gdStatus s2 = gd_gait_read(&again, path, o, err2, sizeof err2);
  GD_FUZZ_REQUIRE(s == s2);
#ifdef GD_FUZZ_VERBOSE /* -DGD_FUZZ_VERBOSE: what each input gave */
  fprintf(stderr, "%s: n %zu %s%s\n", gd_status_str(s), s == GD_OK ? rec.in.n : 0, err, s == GD_OK ? rec.note : "");
#endif
  if (s != GD_OK) {
    gd_fuzz_gyro_check_failure(&rec, path, err);
    gd_fuzz_gyro_check_failure(&again, path, err2);
    GD_FUZZ_REQUIRE(strcmp(err, err2) == 0);
    return;
  }
  gd_fuzz_gyro_check(&rec, o);
  gd_fuzz_gyro_same(&rec, &again);
  /* the probe gd_analyze routes by finds the gyroscope data the reader took */
  int found = -1;
  char perr[512] = "";
  gdStatus ps = sto ? gd_gait_sto_has_gyro(path, &found, perr, sizeof perr)
                    : gd_gait_csv_has_gyro(path, &found, perr, sizeof perr);
  if (ps != GD_OK || found != 1) fprintf(stderr, "header probe: status %d, found %d (%s)\n", (int)ps, found, perr);
  GD_FUZZ_REQUIRE(ps == GD_OK && found == 1);
  gd_gait_recording_free(&rec);
  gd_gait_recording_free(&again);
}

#endif
