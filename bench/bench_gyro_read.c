/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark of reading a long gyroscope CSV: GD_BENCH_HOURS (default 24) h
 * at 100 Hz, 4 sensors x 3 axes (both thighs and shanks, arbitrarily
 * mounted, 10-min walking bouts with 2-min standing between them, bias and
 * noise; time_s with 5 decimals, rates in deg/s with 4, as instruments
 * write them; 24 h = 8.64 M rows, about 1 GB), written to TMPDIR and removed
 * at the end; GD_BENCH_CSV=path: that file, written there when missing and kept. Each reading runs in a
 * child process, so its peak RSS (wait4's ru_maxrss) is its own: `wc -l` on
 * the same file (the baseline: one pass over the bytes), gd_gait_read_csv
 * with the table reader (gd_csv_read, the reader before the one-pass one) and
 * with the one-pass reader (src/gyro/gait_csv_fast.c); 3 rounds, wall and
 * CPU time (the child's user + system, from getrusage, up to the end of the
 * reading: the hashing after it is not counted), MB/s and the ratio to `wc -l`
 * of the same round (the machine may be shared: CPU time and ratios are
 * steadier). The two readers' recordings are hashed bit for bit (every
 * sample, n, rate, t0). Then the analysis, 3 rounds: the one-pass reader and
 * gd_gait_analyze (the recording in memory), and the file-source analysis
 * (gd_gait_read_analyze_csv's stream, src/gyro/gait_stream.c: four readings
 * of the file, only the sagittal rates kept) with its blocks parsed by the
 * calling thread alone (threads 1: the baseline) and by one thread per CPU
 * (the default; src/gyro/gait_csv_blocks.c), and their ratio; each with its
 * reading, its analysis, and the whole (wall, CPU), peak RSS, and the hash of
 * its result (events, strides, temporal parameters, net rotations, sagittal
 * rates, sensors) — the three must be equal; the file source's reading is
 * its whole less the analysis time of today's path. GD_BENCH_ANALYSIS_ONLY=1: only the
 * analysis rounds. Figures: docs/benchmarks.md §10. */
#define _GNU_SOURCE /* wait4 */
#include <fcntl.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench_walk.h"
#include "gaitdyn/gyro/gait.h"
#include "gaitdyn/gyro/gait_read.h"
#include "gaitdyn/gyro/virtual_imu.h"
#include "gyro/gait_read_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define RATE 100.0

/* v rounded to `dec` decimals as text (fixed point, no locale, fast) */
static char* put_fixed(char* p, double v, int dec) {
  static const double scale[6] = {1, 10, 100, 1000, 10000, 100000};
  long long m = llround(v * scale[dec]);
  if (m < 0) *p++ = '-', m = -m;
  char d[24];
  int k = 0;
  do d[k++] = (char)('0' + m % 10), m /= 10;
  while (m || k <= dec);
  while (k > dec) *p++ = d[--k];
  *p++ = '.';
  while (k > 0) *p++ = d[--k];
  return p;
}

static int write_csv(const char* path, size_t n) {
  FILE* f = fopen(path, "wb");
  if (!f) return 0;
  static const char* const sensor[4] = {"left_thigh", "left_shank", "right_thigh", "right_shank"};
  fputs("time_s", f);
  for (int s = 0; s < 4; s++)
    for (int a = 0; a < 3; a++) fprintf(f, ",%s_gyr_%c_dps", sensor[s], 'x' + a);
  fputc('\n', f);
  double R[4][9];
  for (int k = 0; k < 4; k++) {
    double v[3] = {0.5 + k / 2, -1.0 + k % 2, 0.7 * (k / 2 - k % 2) + 0.3};
    gd_virtual_imu_rotation(R[k], v);
  }
  char line[512];
  for (size_t i = 0; i < n; i++) {
    double t = (double)i / RATE, th, sh;
    int walk;
    char* p = put_fixed(line, t, 5);
    for (int s = 0; s < 2; s++) {
      rates(t, s ? 0.5 : 0.0, &th, &sh, &walk);
      double oop = walk ? 0.3 * sin(2 * M_PI * t / STRIDE + s) : 0;
      double seg[2][3] = {{oop, 0.5 * oop, th}, {0.5 * oop, oop, sh}};
      for (int g = 0; g < 2; g++) {
        const double* r = R[2 * s + g];
        for (int k = 0; k < 3; k++) {
          double w = r[3 * k] * seg[g][0] + r[3 * k + 1] * seg[g][1] + r[3 * k + 2] * seg[g][2] + 0.03 +
                     0.012 * noise();
          *p++ = ',';
          p = put_fixed(p, w * 180.0 / M_PI, 4);
        }
      }
    }
    *p++ = '\n';
    fwrite(line, 1, (size_t)(p - line), f);
  }
  return fclose(f) == 0;
}

static double wall_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* FNV-1a over bytes */
static uint64_t fnv(uint64_t h, const void* p, size_t n) {
  const unsigned char* b = p;
  for (size_t i = 0; i < n; i++) h = (h ^ b[i]) * 1099511628211ULL;
  return h;
}

static uint64_t hash_recording(const gdGaitRecording* r) {
  uint64_t h = 1469598103934665603ULL;
  h = fnv(h, &r->in.n, sizeof r->in.n);
  h = fnv(h, &r->in.rate_hz, sizeof r->in.rate_hz);
  h = fnv(h, &r->in.t0, sizeof r->in.t0);
  h = fnv(h, r->note, strlen(r->note));
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      h = fnv(h, &r->in.naxes[s][g], sizeof(int));
      if (r->gyro[s][g]) h = fnv(h, r->gyro[s][g], 3 * r->in.n * sizeof(double));
      if (r->acc[s][g]) h = fnv(h, r->acc[s][g], 3 * r->in.n * sizeof(double));
    }
  return h;
}

/* every field of a result that the CLI writes or derives from, bit for bit */
static uint64_t hash_result(const gdGaitResult* r) {
  uint64_t h = 1469598103934665603ULL;
  h = fnv(h, &r->nev, sizeof r->nev);
  h = fnv(h, &r->nst, sizeof r->nst);
  for (size_t i = 0; i < r->nev; i++) {
    const gdEvent* e = &r->ev[i];
    h = fnv(h, &e->time, sizeof e->time), h = fnv(h, &e->index, sizeof e->index);
    h = fnv(h, &e->type, sizeof e->type), h = fnv(h, &e->side, sizeof e->side);
  }
  for (size_t i = 0; i < r->nst; i++) {
    const gdStride* x = &r->st[i];
    const gdTemporal* p = &r->tp[i];
    long ix[4] = {x->hs, x->to, x->ms, x->next_hs};
    double v[13] = {x->hs_time, x->to_time, x->ms_time, x->next_hs_time, r->net_rot[i], p->stride_time, p->stance,
                    p->swing, p->stance_pct, p->cadence, p->step_time, p->double_support, p->double_support_pct};
    int f[3] = {x->side, x->bout, (int)x->flags};
    h = fnv(h, ix, sizeof ix), h = fnv(h, v, sizeof v), h = fnv(h, f, sizeof f);
  }
  for (int s = 0; s < 2; s++)
    for (int g = 0; g < GD_NSEG; g++) {
      const gdGaitSensor* G = &r->sensor[s][g];
      h = fnv(h, G->axis.axis, sizeof G->axis.axis), h = fnv(h, G->bias, sizeof G->bias);
      h = fnv(h, &G->n_still, sizeof G->n_still), h = fnv(h, &G->sign_score, sizeof G->sign_score);
      if (r->w[s][g]) h = fnv(h, r->w[s][g], r->n * sizeof(double));
    }
  size_t c[3] = {(size_t)r->nbout, r->n_turn, r->n_terminal};
  return fnv(h, c, sizeof c);
}

static double cpu_s(void) {
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return (double)u.ru_utime.tv_sec + 1e-6 * (double)u.ru_utime.tv_usec + (double)u.ru_stime.tv_sec +
         1e-6 * (double)u.ru_stime.tv_usec;
}

/* what a child reports */
typedef struct job {
  double wall;      /* s, the whole (reading, and analysis if any) */
  double cpu;       /* s, user + system of the child, the same span */
  double wall_read, cpu_read; /* s, the reading alone (today's path: before gd_gait_analyze) */
  long rss_kb;      /* peak RSS of the child */
  int status;       /* gdStatus or exit status */
  uint64_t hash;    /* recording */
  size_t nev, nst;  /* analysis */
} job;

enum { RUN_WC, RUN_TABLE, RUN_FAST, RUN_ANALYZE, RUN_STREAM, RUN_STREAM1 };

/* in the child: the work, its result through the pipe */
static void child(int what, const char* path, int fd) {
  job j = {0};
  if (what == RUN_WC) {
    int devnull = open("/dev/null", O_WRONLY);
    if (devnull >= 0) dup2(devnull, 1);
    execlp("wc", "wc", "-l", path, (char*)NULL);
    _exit(127);
  }
  gdGaitRecording rec;
  gdGaitResult r;
  char err[512] = "";
  double t0 = wall_s(), c0 = cpu_s();
  if (what == RUN_STREAM || what == RUN_STREAM1) {
    int an = 0;
    gdGaitReadOptions o = gd_gait_read_default_options;
    o.threads = what == RUN_STREAM1 ? 1 : 0;
    j.status = gdi_gait_read_analyze_mode(&r, &rec, path, NULL, &o, NULL, GDI_GAIT_ANALYZE_STREAM, &an, err,
                                          sizeof err);
  } else {
    j.status = gdi_gait_read_csv_mode(&rec, path, NULL, NULL,
                                      what == RUN_TABLE ? GDI_GAIT_READ_TABLE : GDI_GAIT_READ_FAST, err, sizeof err);
  }
  j.wall_read = wall_s() - t0, j.cpu_read = cpu_s() - c0;
  if (j.status == GD_OK && what == RUN_ANALYZE) j.status = gd_gait_analyze(&r, &rec.in, NULL);
  j.wall = wall_s() - t0, j.cpu = cpu_s() - c0;
  if (j.status != GD_OK) fprintf(stderr, "bench_gyro_read: %s (%s)\n", err, gd_status_str(j.status));
  else if (what == RUN_TABLE || what == RUN_FAST) j.hash = hash_recording(&rec);
  else {
    j.hash = hash_result(&r);
    j.nev = r.nev, j.nst = r.nst;
    gd_gait_free(&r);
  }
  gd_gait_recording_free(&rec);
  if (write(fd, &j, sizeof j) != (ssize_t)sizeof j) _exit(2);
  _exit(0);
}

static job run(int what, const char* path) {
  job j = {0};
  int p[2];
  if (pipe(p) != 0) return j;
  double t0 = wall_s();
  pid_t pid = fork();
  if (pid == 0) {
    close(p[0]);
    child(what, path, p[1]);
  }
  close(p[1]);
  if (what != RUN_WC && read(p[0], &j, sizeof j) != (ssize_t)sizeof j) j.status = -1;
  close(p[0]);
  int ws = 0;
  struct rusage u;
  wait4(pid, &ws, 0, &u);
  if (what == RUN_WC) j.wall = wall_s() - t0, j.status = WIFEXITED(ws) ? WEXITSTATUS(ws) : -1;
  j.rss_kb = u.ru_maxrss;
  if (what == RUN_WC)
    j.cpu = (double)u.ru_utime.tv_sec + 1e-6 * (double)u.ru_utime.tv_usec + (double)u.ru_stime.tv_sec +
            1e-6 * (double)u.ru_stime.tv_usec;
  return j;
}

int main(void) {
  const char* hs = getenv("GD_BENCH_HOURS");
  double hours = hs && atof(hs) > 0 ? atof(hs) : 24.0;
  size_t n = (size_t)(hours * 3600.0 * RATE);
  const char* given = getenv("GD_BENCH_CSV");
  const char* dir = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
  char path[4096];
  struct stat sb;
  if (given) snprintf(path, sizeof path, "%s", given);
  else snprintf(path, sizeof path, "%s/gaitdyn_bench_gyro_read_%ld.csv", dir, (long)getpid());
  if (!given || stat(path, &sb) != 0) {
    double t0 = wall_s();
    if (!write_csv(path, n)) {
      fprintf(stderr, "bench_gyro_read: cannot write %s\n", path);
      return 1;
    }
    printf("bench_gyro_read: wrote %s in %.1f s\n", path, wall_s() - t0);
  }
  if (stat(path, &sb) != 0) {
    fprintf(stderr, "bench_gyro_read: no file %s\n", path);
    return 1;
  }
  double mb = (double)sb.st_size / 1e6;
  printf("bench_gyro_read: %s, %.1f MB (%.1f h at 100 Hz, 4 sensors x 3 axes when generated); each reader in a "
         "child process\n",
         path, mb, hours);
  static const char* const name[3] = {"wc -l (baseline)", "table reader (gd_csv_read)", "one-pass reader"};
  int bad = 0;
  uint64_t hash[3] = {0, 0, 0};
  int readers = !getenv("GD_BENCH_ANALYSIS_ONLY"); /* =1: only the analysis rounds */
  for (int round = 0; round < 3 && readers; round++) {
    job j[3];
    for (int w = 0; w < 3; w++) j[w] = run(w, path);
    printf("round %d:\n", round + 1);
    fflush(stdout);
    for (int w = 0; w < 3; w++) {
      printf("  %-27s wall %6.2f s %5.0f MB/s %6.2fx wc | CPU %6.2f s %5.0f MB/s %6.2fx wc | peak RSS %5ld MB%s\n",
             name[w], j[w].wall, mb / j[w].wall, j[w].wall / j[0].wall, j[w].cpu, mb / j[w].cpu, j[w].cpu / j[0].cpu,
             j[w].rss_kb / 1024, j[w].status ? "  FAILED" : "");
      bad |= j[w].status != 0;
      hash[w] = j[w].hash;
    }
    printf("  one-pass / table: %.2fx less wall time, %.2fx less CPU, %.2fx less memory; recordings %s\n",
           j[1].wall / j[2].wall, j[1].cpu / j[2].cpu,
           (double)j[1].rss_kb / (double)j[2].rss_kb, hash[1] == hash[2] ? "bit-identical" : "DIFFER");
    bad |= hash[1] != hash[2];
  }
  /* the analysis: today's path (the recording in memory) and the file source */
  static const char* const aname[3] = {"one-pass reader + analyze", "file source, 1 thread",
                                       "file source, threads"};
  uint64_t ah[3] = {0, 0, 0};
  for (int round = 0; round < 3; round++) {
    job wc = run(RUN_WC, path), a[3] = {run(RUN_ANALYZE, path), run(RUN_STREAM1, path), run(RUN_STREAM, path)};
    printf("analysis round %d (wc -l wall %.2f s, CPU %.2f s):\n", round + 1, wc.wall, wc.cpu);
    double rw1 = 0.0;
    for (int w = 0; w < 3; w++) {
      double rw = w ? a[w].wall - (a[0].wall - a[0].wall_read) : a[w].wall_read; /* reading: less today's analysis */
      double rc = w ? a[w].cpu - (a[0].cpu - a[0].cpu_read) : a[w].cpu_read;
      printf("  %-27s whole: wall %6.2f s, CPU %6.2f s | reading: wall %6.2f s %5.0f MB/s %5.2fx wc, CPU %6.2f s "
             "%5.0f MB/s %5.2fx wc | peak RSS %5ld MB | %zu events, %zu strides%s\n",
             aname[w], a[w].wall, a[w].cpu, rw, mb / rw, rw / wc.wall, rc, mb / rc, rc / wc.cpu, a[w].rss_kb / 1024,
             a[w].nev, a[w].nst, a[w].status ? "  FAILED" : "");
      bad |= a[w].status != 0;
      ah[w] = a[w].hash;
      if (w == 1) rw1 = rw;
      if (w == 2) printf("  threads / 1 thread: reading %.2fx faster (wall)\n", rw1 / rw);
    }
    printf("  results %s (hash %016llx / %016llx / %016llx)\n",
           ah[0] == ah[1] && ah[0] == ah[2] ? "bit-identical" : "DIFFER", (unsigned long long)ah[0],
           (unsigned long long)ah[1], (unsigned long long)ah[2]);
    bad |= ah[0] != ah[1] || ah[0] != ah[2];
  }
  if (!given) remove(path);
  return bad;
}
