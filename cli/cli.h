/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn CLI: shared declarations of the subcommands and their helpers.
 * The CLI is a thin client: it includes only the public headers. */
#ifndef GAITDYN_CLI_H
#define GAITDYN_CLI_H

#define GD_CMD(name, summary) int gd_cmd_##name(int argc, char** argv);
#include "commands.h"
#undef GD_CMD

/* exit codes: 0 success, 1 failure in the input or the computation, 2 usage */
#define GD_EXIT_OK 0
#define GD_EXIT_FAIL 1
#define GD_EXIT_USAGE 2

#endif
