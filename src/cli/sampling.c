/* Sampling helpers shared by the response-type subcommands. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "commands.h"

void cli_shortest(double x, char *buf, size_t size) {
  for (int prec = 1; prec <= 17; prec++) {
    snprintf(buf, size, "%.*g", prec, x);
    if (strtod(buf, NULL) == x) return;
  }
}

int cli_sample_count(double tend, double dt, size_t max, size_t *n) {
  double est = ceil(tend / dt);
  if (!(est <= (double)max)) return 1;
  size_t k = est > 1 ? (size_t)est : 1;
  while (k > 1 && (double)(k - 1) * dt >= tend) k--;
  while ((double)k * dt < tend) k++;
  if (k > max) return 1;
  *n = k;
  return 0;
}

int cli_max_vehicle_accel(const vbi_analytic *s, double dt, double *max) {
  vbi_analytic_info in;
  vbi_analytic_get_info(s, &in);
  size_t n = (size_t)floor(in.T / dt) + 1;
  double *a = malloc(n * sizeof *a);
  if (!a) return VBI_ENOMEM;
  vbi_signal veh = {NULL, NULL, a};
  int st = vbi_analytic_grid(s, dt, n, &veh, 0, NULL, NULL);
  double m = 0;
  for (size_t k = 0; !st && k < n; k++) m = fmax(m, fabs(a[k]));
  free(a);
  *max = m;
  return st;
}

const char *cli_cell_fmt(char *buf, size_t size, double v) {
  if (isfinite(v)) snprintf(buf, size, "%.17g", v);
  else buf[0] = '\0';
  return buf;
}
