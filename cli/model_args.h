/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn CLI: the shared [model] options of every command that needs a leg
 * model.
 *
 *   --model FILE.json                      JSON model file (include/gaitdyn/core/model.h)
 *   --preset NAME                          paper | winter75
 *   --mass KG --height M                   anthropometry (Winter 2009 or de Leva 1996)
 *     [--sex m|f] [--anthro winter|deleva] [--thigh-length M] [--shank-length M]
 *   prosthesis (replaces the shank of whichever model above):
 *     --prosthesis-mass KG --prosthesis-length M --prosthesis-com M --prosthesis-inertia KGM2
 *     [--foot-mass KG] [--foot-com-below-ankle M] [--foot-inertia KGM2]
 *
 * No model option: Winter 2009 for a 75 kg, 1.75 m male (gd_anthro_default_input).
 * The anthropometric flags without --mass/--height modify that default subject.
 * Options accept "--opt VALUE" and "--opt=VALUE". */
#ifndef GAITDYN_CLI_MODEL_ARGS_H
#define GAITDYN_CLI_MODEL_ARGS_H

#include <stddef.h>

#include "gaitdyn/core/model.h"

/* Help text of the options above, to print inside a command's --help. */
extern const char gd_cli_model_help[];

/* Take the model options out of argv (argv[0] is the command name; the
 * remaining arguments are compacted in place and *argc updated, argv[*argc]
 * set to NULL) and build the finalized model m. cmd names the command in
 * messages ("gaitdyn <cmd>: ..."), printed to stderr. Returns 0 on success,
 * 1 (GD_EXIT_FAIL) when the model cannot be built (bad file, bad value),
 * 2 (GD_EXIT_USAGE) for a usage error (unknown value, conflicting or
 * incomplete options, missing argument). */
int gd_cli_model_parse(int* argc, char** argv, const char* cmd, gdModel* m);

/* One line describing m for output metadata, e.g.
 * "winter2009 (winter2009 75 kg 1.75 m male)": source then name. */
void gd_cli_model_describe(char* buf, size_t size, const gdModel* m);

#endif
