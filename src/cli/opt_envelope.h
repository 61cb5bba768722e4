/* A train's envelope over speeds, shared by vbi envelope and vbi plot
 * envelope: the options, their checks (speeds, points, EN 1990 A2's mode
 * rule), the metadata lines and the parallel run. */
#ifndef VBI_CLI_ENVELOPE_H
#define VBI_CLI_ENVELOPE_H

#include <stdio.h>

#include "model.h"
#include "vbi/rail.h"
#include "vbi/study.h"

/* s of free vibration after the last exit: --after's default, and the
 * record of vbi sweep --envelope */
#define CLI_ENVELOPE_AFTER 1.0

typedef struct {
  cli_model m;
  const char *speeds, *unit;
  cli_list at;
  int span, cap;
  double after, dt;
  double at_default[1];
  /* set by cli_envelope_check */
  double *v, *given; /* the speeds, m/s, and as given in --unit */
  size_t nv;
  int kmh, rule_modes;
  int seen_unit; /* --unit given */
  double f_lim;
} cli_envelope;

/* The model options and the envelope's (no -o). */
extern const cli_option cli_envelope_options[];

void cli_envelope_init(cli_envelope *e);
int cli_envelope_check(const cli_command *c, cli_envelope *e);
/* The speeds' rows of the model's axles (rows: e->nv of them). */
int cli_envelope_run(const cli_command *c, const cli_envelope *e, vbi_study_envelope_row *rows);
/* "# key: value" lines: the mode rule, the record, the points, the critical
 * speeds and, for an HSLM train (hslm 1..10, 0: none), its resonance speeds. */
void cli_envelope_meta(FILE *f, const cli_envelope *e, int hslm);
/* --unit: kmh or ms (its scale to m/s into *scale), and given only with
 * --speeds.  CLI_OK or CLI_USAGE after the message. */
int cli_envelope_unit(const cli_command *c, cli_envelope *a, double *scale);
/* The speed in km/h of row i, as given when --unit kmh. */
double cli_envelope_kmh(const cli_envelope *e, size_t i);
void cli_envelope_free(cli_envelope *e);

#endif
