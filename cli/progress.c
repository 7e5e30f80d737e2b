/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn CLI: the progress bar of long commands. */
#define _POSIX_C_SOURCE 200809L
#include "progress.h"

#include <stdio.h>
#include <unistd.h>

void gd_cli_progress_bar(void* user, double f, const char* stage) {
  (void)user;
  if (!(f >= 0.0)) f = 0.0;
  if (f > 1.0) f = 1.0;
  int w = 30, k = (int)(f * w + 0.5);
  fprintf(stderr, "\r[%.*s%*s] %3.0f%% %-48.48s", k, "##############################", w - k, "",
          100 * f, stage ? stage : "");
  if (f >= 1.0) fputc('\n', stderr);
  fflush(stderr);
}

int gd_cli_progress_wanted(int quiet) { return !quiet && isatty(2); }
