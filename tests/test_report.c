/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The HTML report: figures made from a results directory, embedded in one
 * page with the tables; malformed or empty directories are errors that leave
 * no page behind. */
#include <math.h>
#include <sys/stat.h>

#include "gaitdyn/app/report.h"
#include "test.h"

/* write text to dir/name */
static void put(const char* dir, const char* name, const char* text) {
  char p[4096];
  snprintf(p, sizeof p, "%s/%s", dir, name);
  FILE* f = fopen(p, "w");
  if (f) {
    fputs(text, f);
    fclose(f);
  }
}

/* count occurrences of needle in the file at path */
static int count_in(const char* path, const char* needle) {
  FILE* f = fopen(path, "rb");
  if (!f) return -1;
  static char buf[1 << 23];
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  fclose(f);
  buf[n] = 0;
  int k = 0;
  for (char* s = buf; (s = strstr(s, needle)); s++) k++;
  return k;
}

int main(void) {
  char dir[2048], html[4096], err[512];
  snprintf(dir, sizeof dir, "%s/report_results", GD_TEST_TMPDIR);
  mkdir(dir, 0777);

  /* a cycle with two quantities for both sides */
  char cyc[1 << 16];
  size_t o = (size_t)snprintf(cyc, sizeof cyc, "# model: test\ngait_cycle_pct,left_knee_flexion_mean_deg,left_knee_flexion_sd_deg,"
                              "right_knee_flexion_mean_deg,right_knee_flexion_sd_deg,left_knee_torque_mean_Nm,left_knee_torque_sd_Nm\n");
  for (int i = 0; i <= 100; i++)
    o += (size_t)snprintf(cyc + o, sizeof cyc - o, "%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n", i, 30 + 30 * sin(i / 16.0), 3.0,
                          31 + 29 * sin(i / 16.0), 2.5, 20 * cos(i / 16.0), 4.0);
  put(dir, "cycle.csv", cyc);
  put(dir, "events.csv", "time_s,side,event\n0.10,left,HS\n0.70,left,TO\n0.90,left,MS\n1.10,left,HS\n0.60,right,HS\n1.20,right,TO\n");
  put(dir, "strides.csv", "side,hs_s,to_s,next_hs_s,stride_time_s,stance_s,swing_s,stride_length_m,velocity_m_s\nleft,0.1,0.7,1.1,1.0,0.6,0.4,1.3,1.3\n");
  put(dir, "actuator.csv", "speed_m_s,knee_peak_torque_Nm,knee_rms_torque_Nm,knee_peak_positive_power_W\n0.8,30,12,20\n1.2,40,15,35\n1.6,55,20,60\n");
  put(dir, "summary.json", "{\"input\":\"synthetic\",\"model\":{\"source\":\"winter2009\",\"mass_kg\":75},\"strides\":2}");

  snprintf(html, sizeof html, "%s/report.html", dir);
  remove(html);
  int nfig = 0;
  GD_CHECK_MSG(gd_report_html(dir, html, NULL, &nfig, err, sizeof err) == GD_OK, "%s", err);
  /* knee flexion, knee torque, events, actuator torque, actuator power */
  GD_CHECK_EQ_INT(nfig, 5);
  GD_CHECK_EQ_INT(count_in(html, "data:image/png;base64,"), 5);
  GD_CHECK(count_in(html, "winter2009") == 2); /* key results and the full summary */
  GD_CHECK(count_in(html, "<h2>Key results</h2>") == 1);
  GD_CHECK(count_in(html, "<h2>Strides</h2>") == 1);
  GD_CHECK(count_in(html, "<h2>Actuator demand</h2>") == 1);
  GD_CHECK(count_in(html, "src=\"http") == 0); /* self-contained */
  char fig[4096];
  snprintf(fig, sizeof fig, "%s/figures/cycle_knee_flexion.png", dir);
  GD_CHECK(count_in(fig, "PNG") >= 1);

  /* svg figures on request, still PNG in the page */
  gdReportOptions opt = gd_report_default_options;
  opt.figure_ext = "svg";
  GD_CHECK_MSG(gd_report_html(dir, html, &opt, &nfig, err, sizeof err) == GD_OK, "%s", err);
  snprintf(fig, sizeof fig, "%s/figures/events.svg", dir);
  GD_CHECK(count_in(fig, "<svg") == 1);
  opt.figure_ext = "gif";
  GD_CHECK(gd_report_html(dir, html, &opt, &nfig, err, sizeof err) == GD_ERR_ARG);

  /* a ragged cycle.csv: an error naming the file, and no page */
  put(dir, "cycle.csv", "gait_cycle_pct,left_knee_flexion_mean_deg\n0,1\n1,2,3\n");
  remove(html);
  GD_CHECK(gd_report_html(dir, html, NULL, &nfig, err, sizeof err) == GD_ERR_FORMAT);
  GD_CHECK(strstr(err, "cycle.csv") != NULL);
  GD_CHECK(count_in(html, "x") < 0);

  /* an empty directory and a missing one */
  char empty[4096];
  snprintf(empty, sizeof empty, "%s/report_empty", GD_TEST_TMPDIR);
  mkdir(empty, 0777);
  GD_CHECK(gd_report_html(empty, html, NULL, &nfig, err, sizeof err) == GD_ERR_NODATA);
  GD_CHECK(gd_report_html("/nonexistent/results", html, NULL, &nfig, err, sizeof err) == GD_ERR_IO);
  GD_CHECK(count_in(html, "x") < 0);
  return gd_test_result();
}
