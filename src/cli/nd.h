/* --dimensionless: outputs divided by the bridge's references
 * (vbi/groups.h), shared by vbi response, coupled, peaks and envelope. */
#ifndef VBI_CLI_ND_H
#define VBI_CLI_ND_H

#include <stdio.h>

#include "cmd.h"
#include "vbi/groups.h"

#define CLI_OPT_DIMENSIONLESS(T, m)                                                                          \
  CLI_OPT_FLAG(T, m, "dimensionless",                                                                        \
               "outputs over the bridge's references (vbi groups): tau = omega_B t, positions and "          \
               "displacements / L_B, velocities / (L_B omega_B), accelerations / (L_B omega_B^2), forces / " \
               "(k_B L_B); columns named with _nd")

/* The divisors of each kind of output (all 1 when off). */
typedef struct {
  int on;
  double t, x, v, a, f; /* time, length, velocity, acceleration, force */
  double speed;         /* a vehicle's speed: v / (omega_B L_B) */
  vbi_groups_ref ref;
  double static_over_L; /* the largest static deflection at ref.x_peak under the loads, over L_B */
} cli_nd;

/* Fills nd for valid parameters p; CLI_OK, or CLI_FAIL after the message. */
int cli_nd_make(const cli_command *c, const vbi_analytic_params *p, int on, cli_nd *nd);
/* The divisor of a displacement, velocity or acceleration. */
double cli_nd_of(const cli_nd *nd, vbi_quantity q);
/* "# ..." lines of the references (nothing when off). */
void cli_nd_meta(FILE *f, const cli_nd *nd);
/* A column name made dimensionless: _nd before an '@' ("yb@0.5" ->
 * "yb_nd@0.5"), else at the end ("t" -> "t_nd"); unchanged when off. */
void cli_nd_name(const cli_nd *nd, const char *name, char *buf, size_t size);

#endif
