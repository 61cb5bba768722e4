/* The model options shared by the commands that evaluate the model: the
 * bridge (support, modes, span, rigidity, mass, damping) and the vehicle
 * (mass, frequency or stiffness, damping ratio or coefficient, speed,
 * gravity, contact), with the paper baseline as defaults.  They are
 * checked by the library (vbi_analytic_params_why), whose messages name
 * the fields these options fill. */
#ifndef VBI_CLI_MODEL_H
#define VBI_CLI_MODEL_H

#include <stdio.h>

#include "cmd.h"
#include "vbi/analytic.h"

typedef struct {
  vbi_analytic_params p;
  int seen[VBI_FIELD_COUNT]; /* which study fields were given (vbi_field) */
} cli_model;

extern const cli_option cli_bridge_options[];  /* bc, modes, L, EI, mbar, xi-b */
extern const cli_option cli_model_options[];   /* the bridge's and the vehicle's */

/* The model options, then -o, closing a command's table. */
#define CLI_OPT_MODEL_AND_OUTPUT(T, m, out) CLI_OPT_WITH_OUTPUT(T, m, cli_model_options, out)

void cli_model_init(cli_model *m);
/* Settles the alternatives (kv replaces the default fv, cv the default
 * xi_v) and checks the bridge (vehicle = 0) or the whole model; CLI_OK or
 * CLI_USAGE after the message. */
int cli_model_check(const cli_command *c, cli_model *m, int vehicle);
/* "# key: value" lines of every parameter. */
void cli_model_meta(FILE *f, const cli_model *m, int vehicle);

#endif
