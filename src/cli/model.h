/* Model options shared by the subcommands: support, modes, bridge and
 * vehicle parameters, with the paper baseline (THEORY.md section 4) as
 * defaults, and their validation with messages naming the option. */
#ifndef VBI_CLI_MODEL_H
#define VBI_CLI_MODEL_H

#include <stdio.h>

#include "opts.h"
#include "vbi/analytic.h"

typedef struct {
  const char *bc_name;
  vbi_analytic_params p;
  const char *contact; /* "partial" or "total" */
  int seen_fv, seen_kv, seen_xi_v, seen_cv;
} cli_model;

enum { CLI_MODEL_BRIDGE = 1, CLI_MODEL_VEHICLE = 2 };
#define CLI_MODEL_MAX_OPTS 16

void cli_model_defaults(cli_model *m);
/* Appends the model's options to opts; returns how many were added. */
size_t cli_model_opts(cli_model *m, int what, cli_opt *opts);
/* Validates and fills the derived fields; prints the error and returns
 * CLI_USAGE on bad input. */
int cli_model_check(const char *cmd, cli_model *m, int what);
/* cli_parse, then: --help prints help() and gives CLI_HELP; otherwise the
 * model is checked.  Callers: if (rc) return rc == CLI_HELP ? CLI_OK : rc; */
int cli_parse_model(const char *cmd, int argc, char **argv, const cli_opt *opts, size_t nopts,
                    cli_model *m, int what, void (*help)(void));
/* Help lines for the model options. */
void cli_model_help(FILE *f, int what);
/* "# key: value" metadata lines for every parameter. */
void cli_model_meta(FILE *f, const cli_model *m, int what);

#endif
