/* vbi tmd and vbi plot tmd: a damper tuned for a bridge mode by a rule,
 * and, over a train's speeds, its reduction of the peak deck response,
 * optimised against it, and split into a multiple TMD. */
#ifndef VBI_CLI_TMD_H
#define VBI_CLI_TMD_H

#include "opt_envelope.h"
#include "vbi/tmd.h"

typedef struct {
  cli_envelope e; /* the model, its own dampers (--tmd), the train and the speeds (optional here) */
  int mode;
  double mu, x; /* x: a fraction of L */
  int rule;     /* vbi_tmd_rule */
  int optimise, optimise_x, max_evals;
  int objective; /* vbi_quantity: a or y */
  int mtmd;
  double band;
  int seen_band, seen_evals;
  const char *reduction;
  /* set by cli_tmd_check / cli_tmd_run */
  int speeds; /* --speeds given */
  vbi_tmd_design d;
  vbi_tmd_optimise_result opt;
  vbi_tmd mt[VBI_TMDS_MAX];
  double *per; /* nv x 4: none, formula, optimised, mtmd */
  double peak[4];
} cli_tmd;

extern const cli_option cli_tmd_design_options[];

void cli_tmd_init(cli_tmd *t);
int cli_tmd_check(const cli_command *c, cli_tmd *t);
/* The design, and over the speeds (when given) the peaks of every variant. */
int cli_tmd_run(const cli_command *c, cli_tmd *t);
void cli_tmd_free(cli_tmd *t);
/* "--tmd M,F,XI,X" of a damper on a span L, into buf. */
void cli_tmd_option(const vbi_tmd *d, double L, char *buf, size_t size);

#endif
