/* Benchmark (a report): what printing a record costs, against its budget
 * in issue 17's numpy comparison.  The baseline response's 3410 samples x
 * 14 columns (vehicle + 3 points) formatted with vbi_format_shortest, the
 * shortest round-trip decimal every CSV of the CLI prints: time per
 * number, and for the whole record. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "vbi.h"
#include "bench.h"

int main(void) {
  gsl_set_error_handler_off();
  enum { N = 3410, C = 12 };
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  static double buf[C][N];
  vbi_signal veh = {buf[0], buf[1], buf[2]}, br[3];
  for (int q = 0; q < 3; q++) br[q] = (vbi_signal){buf[3 + 3 * q], buf[4 + 3 * q], buf[5 + 3 * q]};
  double x[3] = {0.25 * p.bridge.L, 0.45 * p.bridge.L, 0.5 * p.bridge.L};
  vbi_analytic *s;
  if (vbi_analytic_build(&p, &s) || vbi_analytic_grid(s, 1e-3, N, &veh, 3, x, br)) return 1;
  vbi_analytic_free(s);
  char out[40];
  size_t bytes = 0;
  double t[9];
  for (int r = 0; r < 9; r++) {
    double t0 = bench_now();
    bytes = 0;
    for (int k = 0; k < N; k++) {
      double row[2] = {k * 1e-3, p.v * k * 1e-3};
      for (int c = 0; c < 2 + C; c++) {
        if (vbi_format_shortest(c < 2 ? row[c] : buf[c - 2][k], out, sizeof out)) return 1;
        bytes += strlen(out) + 1;
      }
    }
    t[r] = bench_now() - t0;
  }
  double tm = bench_median(t, 9);
  printf("format benchmark: the baseline response's %d x %d numbers as shortest decimals (vbi_format_shortest)\n"
         "  %.2f ms for the record (%.0f ns a number, %zu bytes)\n",
         N, 2 + C, tm * 1e3, tm / (N * (2 + C)) * 1e9, bytes);
  return 0;
}
