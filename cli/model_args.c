/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gaitdyn CLI: parsing of the shared [model] options, see model_args.h. */
#include "model_args.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cli.h"
#include "gaitdyn/core/anthro.h"
#include "gaitdyn/core/preset.h"
#include "gaitdyn/io/model_json.h"

const char gd_cli_model_help[] =
    "model (default: Winter 2009, 75 kg, 1.75 m, male):\n"
    "  --model FILE.json        model file: thigh/shank mass_kg, length_m, com_from_proximal_m,\n"
    "                           inertia_about_com_kgm2, or anthropometry; damper; prosthesis\n"
    "  --preset NAME            paper (eq. 3.6 constants) | winter75\n"
    "  --mass KG --height M     segment parameters from body mass (kg) and height (m)\n"
    "  --sex m|f                sex for de Leva (default m)\n"
    "  --anthro winter|deleva   Winter 2009 Table 4.1 (default) or de Leva 1996 Table 4\n"
    "  --thigh-length M         measured hip-knee length (m), replaces the table value\n"
    "  --shank-length M         measured knee-ankle length (m), replaces the table value\n"
    "  prosthesis (replaces the shank + foot of the model above):\n"
    "  --prosthesis-mass KG --prosthesis-length M --prosthesis-com M (from the knee axis)\n"
    "  --prosthesis-inertia KGM2 (about its com)  [--foot-mass KG]\n"
    "  [--foot-com-below-ankle M] [--foot-inertia KGM2 (about its com)]\n";

/* what the options asked for */
typedef struct opts {
  const char* file;
  const char* preset;
  int anthro;                /* some anthropometric option given */
  int has_mass, has_height;
  gdAnthroInput in;
  int prosthesis;            /* some prosthesis option given */
  int has_pm, has_pl, has_pc, has_pi;
  gdProsthesis p;
} opts;

/* the option names that take a value */
static const char* const names[] = {
    "--model", "--preset", "--mass", "--height", "--sex", "--anthro", "--thigh-length",
    "--shank-length", "--prosthesis-mass", "--prosthesis-length", "--prosthesis-com",
    "--prosthesis-inertia", "--foot-mass", "--foot-com-below-ankle", "--foot-inertia", NULL};

/* one option with its value into o */
static int take(opts* o, const char* cmd, const char* opt, const char* v) {
  if (!strcmp(opt, "--model")) {
    o->file = v;
    return 0;
  }
  if (!strcmp(opt, "--preset")) {
    o->preset = v;
    return 0;
  }
  if (!strcmp(opt, "--sex")) {
    o->anthro = 1;
    if (!strcmp(v, "m") || !strcmp(v, "male")) o->in.sex = GD_SEX_MALE;
    else if (!strcmp(v, "f") || !strcmp(v, "female")) o->in.sex = GD_SEX_FEMALE;
    else {
      fprintf(stderr, "gaitdyn %s: --sex: '%s' is not m or f\n", cmd, v);
      return GD_EXIT_USAGE;
    }
    return 0;
  }
  if (!strcmp(opt, "--anthro")) {
    o->anthro = 1;
    if (!strcmp(v, "winter")) o->in.table = GD_ANTHRO_WINTER2009;
    else if (!strcmp(v, "deleva")) o->in.table = GD_ANTHRO_DELEVA1996;
    else {
      fprintf(stderr, "gaitdyn %s: --anthro: '%s' is not winter or deleva\n", cmd, v);
      return GD_EXIT_USAGE;
    }
    return 0;
  }
  /* numbers */
  struct {
    const char* name;
    const char* unit;
    double* dst;
    int* flag;
    int* has;
    int zero_ok;
  } num[] = {
      {"--mass", "kg", &o->in.body_mass, &o->anthro, &o->has_mass, 0},
      {"--height", "m", &o->in.height, &o->anthro, &o->has_height, 0},
      {"--thigh-length", "m", &o->in.thigh_length, &o->anthro, NULL, 0},
      {"--shank-length", "m", &o->in.shank_length, &o->anthro, NULL, 0},
      {"--prosthesis-mass", "kg", &o->p.shank.mass, &o->prosthesis, &o->has_pm, 0},
      {"--prosthesis-length", "m", &o->p.shank.length, &o->prosthesis, &o->has_pl, 0},
      {"--prosthesis-com", "m", &o->p.shank.com, &o->prosthesis, &o->has_pc, 1},
      {"--prosthesis-inertia", "kg·m²", &o->p.shank.inertia, &o->prosthesis, &o->has_pi, 0},
      {"--foot-mass", "kg", &o->p.foot_mass, &o->prosthesis, NULL, 1},
      {"--foot-com-below-ankle", "m", &o->p.foot_com_below_ankle, &o->prosthesis, NULL, 1},
      {"--foot-inertia", "kg·m²", &o->p.foot_inertia, &o->prosthesis, NULL, 1},
  };
  for (size_t i = 0; i < sizeof num / sizeof num[0]; i++) {
    if (strcmp(opt, num[i].name)) continue;
    /* a finite number > 0 (>= 0 when zero_ok) */
    if (!gd_args_real(v, 0, INFINITY, num[i].zero_ok ? GD_ARGS_CLOSED : GD_ARGS_OPEN_LO, num[i].dst))
      return gd_args_usage("gaitdyn %s: %s: '%s' is not a %s number (%s)\n", cmd, opt, v,
                           num[i].zero_ok ? "non-negative" : "positive", num[i].unit);
    *num[i].flag = 1;
    if (num[i].has) *num[i].has = 1;
    return 0;
  }
  return GD_EXIT_USAGE; /* not reached: names[] lists the options above */
}

/* build the model from the collected options */
static int build(const opts* o, const char* cmd, gdModel* m) {
  char err[512] = "";
  const int kinds = (o->file != NULL) + (o->preset != NULL) + (o->anthro != 0);
  if (kinds > 1) {
    fprintf(stderr,
            "gaitdyn %s: give one of --model, --preset or --mass/--height (and their options)\n",
            cmd);
    return GD_EXIT_USAGE;
  }
  if (o->has_mass != o->has_height) {
    fprintf(stderr, "gaitdyn %s: --mass and --height go together (body mass kg, height m)\n", cmd);
    return GD_EXIT_USAGE;
  }
  /* base model */
  gdStatus s;
  if (o->file) {
    s = gd_model_load_json(m, o->file, err, sizeof err);
  } else if (o->preset) {
    s = gd_model_preset(m, o->preset, err, sizeof err);
    if (s == GD_ERR_ARG) {
      fprintf(stderr, "gaitdyn %s: --preset: %s\n", cmd, err);
      return GD_EXIT_USAGE;
    }
  } else {
    s = gd_anthro_model(m, &o->in, err, sizeof err);
  }
  if (s != GD_OK) {
    fprintf(stderr, "gaitdyn %s: %s%s%s\n", cmd, o->file || o->preset ? "" : "model: ", err,
            err[0] ? "" : gd_status_str(s));
    return GD_EXIT_FAIL;
  }
  /* prosthetic shank */
  if (o->prosthesis) {
    if (!o->has_pm || !o->has_pl || !o->has_pc || !o->has_pi) {
      fprintf(stderr,
              "gaitdyn %s: a prosthesis needs --prosthesis-mass, --prosthesis-length, "
              "--prosthesis-com and --prosthesis-inertia\n",
              cmd);
      return GD_EXIT_USAGE;
    }
    s = gd_model_prosthesis(m, &o->p, err, sizeof err);
    if (s != GD_OK) {
      fprintf(stderr, "gaitdyn %s: %s\n", cmd, err);
      return GD_EXIT_FAIL;
    }
  }
  return 0;
}

int gd_cli_model_parse(int* argc, char** argv, const char* cmd, gdModel* m) {
  opts o;
  memset(&o, 0, sizeof o);
  o.in = gd_anthro_default_input;
  int out = 1;
  for (int i = 1; i < *argc; i++) {
    const char* a = argv[i];
    /* "--" ends the options: keep it and everything after it */
    if (!strcmp(a, "--")) {
      for (; i < *argc; i++) argv[out++] = argv[i];
      break;
    }
    /* --opt=value or --opt value */
    const char* eq = strchr(a, '=');
    size_t len = eq ? (size_t)(eq - a) : strlen(a);
    const char* const* n = names;
    for (; *n; n++)
      if (strlen(*n) == len && !strncmp(a, *n, len)) break;
    if (!*n) {
      argv[out++] = argv[i];
      continue;
    }
    const char* v = eq ? eq + 1 : NULL;
    if (!v) {
      if (i + 1 >= *argc) {
        fprintf(stderr, "gaitdyn %s: %s needs a value\n", cmd, *n);
        return GD_EXIT_USAGE;
      }
      v = argv[++i];
    }
    int rc = take(&o, cmd, *n, v);
    if (rc) return rc;
  }
  *argc = out;
  argv[out] = NULL;
  return build(&o, cmd, m);
}

void gd_cli_model_describe(char* buf, size_t size, const gdModel* m) {
  snprintf(buf, size, "%s (%s)", m->source, m->name[0] ? m->name : "unnamed");
}
