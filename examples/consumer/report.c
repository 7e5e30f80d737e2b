/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The installed report library loads and answers: gd_report_html on a
 * folder that is not a results directory gives GD_ERR_IO with a message, and
 * gd_analyze without a model GD_ERR_ARG. Exit 0 when both hold. */
#include <gaitdyn/app/analyze.h>
#include <gaitdyn/app/report.h>
#include <stdio.h>

int main(void) {
  char err[512] = "";
  gdStatus s = gd_report_html("/nonexistent-results", "/nonexistent-results/r.html", NULL, NULL, err, sizeof err);
  gdStatus a = gd_analyze(NULL, NULL, 0, "x", NULL, NULL, NULL, 0);
  printf("gaitdyn-report: %s (%s); analyze without a model: %s\n", gd_status_str(s), err, gd_status_str(a));
  return s == GD_ERR_IO && err[0] && a == GD_ERR_ARG ? 0 : 1;
}
