/* The vbi subcommands (one file each) and helpers they share. */
#ifndef VBI_CLI_COMMANDS_H
#define VBI_CLI_COMMANDS_H

#include <stddef.h>

#include "vbi/analytic.h"

int cmd_modes(int argc, char **argv);
int cmd_response(int argc, char **argv);
int cmd_terms(int argc, char **argv);
int cmd_spectrum(int argc, char **argv);
int cmd_identify(int argc, char **argv);
int cmd_tables(int argc, char **argv);
int cmd_coupled(int argc, char **argv);
int cmd_decoupling(int argc, char **argv);
int cmd_compare(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_plot(int argc, char **argv);

/* A computed sweep (vbi sweep and vbi plot sweep share it). */
#include "model.h"
#include "vbi/study.h"
typedef struct {
  const char *param, *signal, *reading;
  cli_model m;
  double *val, dt;
  size_t n;
  int K, use_bridge;
  vbi_analytic_params *ps;
  vbi_study_result *res;
  vbi_fft_plan **plans;
} cli_sweep;

/* Parses the sweep options (plus extra ones) and runs every scenario.
 * CLI_HELP after calling usage; *outp gets the -o value. */
int cli_sweep_run(const char *cmd, int argc, char **argv, cli_sweep *w, const char **outp,
                  cli_opt *extra, size_t nextra, void (*usage)(void));
void cli_sweep_free(cli_sweep *w);

/* Shortest decimal form of x that reads back as x, e.g. "0.45". */
void cli_shortest(double x, char *buf, size_t size);

/* Number of samples t_k = k dt with t_k < tend (at least 1).  Fails (returns
 * nonzero) when the count exceeds max. */
int cli_sample_count(double tend, double dt, size_t max, size_t *n);

/* %.17g of v, or an empty string when v is not finite. */
const char *cli_cell_fmt(char *buf, size_t size, double v);

/* Largest |a_v| over the crossing (0 <= t <= T) sampled at dt. */
int cli_max_vehicle_accel(const vbi_analytic *s, double dt, double *max);

#endif
