/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn: command-line entry point. Dispatches to cli/cmd_<name>.c.
 * With no arguments it runs the main job (`analyze`) on the built-in
 * synthetic walking trial. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "gaitdyn/gaitdyn.h"

typedef struct command {
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv);
} command;

static const command commands[] = {
#define GD_CMD(name, summary) {#name, summary, gd_cmd_##name},
#include "commands.h"
#undef GD_CMD
};

static void usage(FILE* f) {
  fprintf(f,
          "gaitdyn %s: lower-limb gait dynamics (two-link thigh/shank model)\n\n"
          "usage: gaitdyn [COMMAND] [OPTIONS]   (no command: `gaitdyn analyze` on the built-in trial)\n"
          "       gaitdyn COMMAND --help          options of one command\n\ncommands:\n",
          GD_VERSION_STRING);
  for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
    fprintf(f, "  %-10s %s\n", commands[i].name, commands[i].summary);
  fprintf(f,
          "\nunits: SI inside (rad, rad/s, m, kg, N·m); file columns carry their unit in the name\n"
          "(time_s, knee_flexion_deg, hip_torque_Nm). Conventions: docs/conventions.md.\n");
}

int main(int argc, char** argv) {
  /* no command: the main job on the built-in input */
  if (argc < 2) {
    char* args[] = {"analyze", NULL};
    return gd_cmd_analyze(1, args);
  }
  const char* name = argv[1];
  if (!strcmp(name, "--help") || !strcmp(name, "-h") || !strcmp(name, "help")) {
    usage(stdout);
    return GD_EXIT_OK;
  }
  if (!strcmp(name, "--version") || !strcmp(name, "version")) {
    printf("gaitdyn %s\n", GD_VERSION_STRING);
    return GD_EXIT_OK;
  }
  for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
    if (!strcmp(name, commands[i].name)) return commands[i].run(argc - 1, argv + 1);
  fprintf(stderr, "gaitdyn: unknown command '%s' (try gaitdyn --help)\n", name);
  return GD_EXIT_USAGE;
}
