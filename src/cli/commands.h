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

/* Shortest decimal form of x that reads back as x, e.g. "0.45". */
void cli_shortest(double x, char *buf, size_t size);

/* Number of samples t_k = k dt with t_k < tend (at least 1).  Fails (returns
 * nonzero) when the count exceeds max. */
int cli_sample_count(double tend, double dt, size_t max, size_t *n);

/* Largest |a_v| over the crossing (0 <= t <= T) sampled at dt. */
int cli_max_vehicle_accel(const vbi_analytic *s, double dt, double *max);

#endif
