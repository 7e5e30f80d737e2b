/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn CLI: the progress bar of long commands (stderr, terminals only). */
#ifndef GAITDYN_CLI_PROGRESS_H
#define GAITDYN_CLI_PROGRESS_H

/* A gdProgressFn (types.h) that draws "[####    ]  42% stage" on stderr,
 * ending the line at fraction 1. user is unused. */
void gd_cli_progress_bar(void* user, double fraction, const char* stage);

/* 1 when a bar should be drawn: not quiet and stderr is a terminal. */
int gd_cli_progress_wanted(int quiet);

#endif
