/* Benchmark (a report, not a test): the closed form on the paper baseline
 * (10 modes, 3410 samples, vehicle plus 3 bridge points, build and
 * evaluate) against the GSL odeiv2 integrator at 1e-10, and the grid
 * recurrence against direct exp per sample, measured side by side. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "bench.h"
#include "vbi.h"

typedef struct {
  double buf[12][3410];
  vbi_signal veh, br[3];
  double x[3];
} io_t;

static void io_init(io_t *io, double L) {
  io->veh = (vbi_signal){io->buf[0], io->buf[1], io->buf[2]};
  for (int p = 0; p < 3; p++) io->br[p] = (vbi_signal){io->buf[3 + 3 * p], io->buf[4 + 3 * p], io->buf[5 + 3 * p]};
  io->x[0] = 0.25 * L;
  io->x[1] = 0.45 * L;
  io->x[2] = 0.5 * L;
}

typedef int (*grid_fn)(const vbi_analytic *, double, size_t, vbi_signal *, size_t, const double *, vbi_signal *);

static double run_closed(const vbi_analytic_params *p, io_t *io, grid_fn g) {
  double t0 = bench_now();
  vbi_analytic *s;
  if (vbi_analytic_build(p, &s) || g(s, 1e-3, 3410, &io->veh, 3, io->x, io->br)) {
    fprintf(stderr, "closed form failed\n");
    exit(1);
  }
  vbi_analytic_free(s);
  return bench_now() - t0;
}

int main(void) {
  gsl_set_error_handler_off();
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  static io_t A, B;
  io_init(&A, p.bridge.L);
  io_init(&B, p.bridge.L);

  enum { R = 101 };
  double tc[R], td[R];
  for (int r = 0; r < R; r++) { /* interleaved, so both see the same machine */
    tc[r] = run_closed(&p, &A, vbi_analytic_grid);
    td[r] = run_closed(&p, &B, vbi_analytic_grid_direct);
  }
  double c = bench_median(tc, R), d = bench_median(td, R);

  double to[3];
  vbi_ode_options o = {.tol = 1e-10, .coupled = 0, .z = NULL, .zdot = NULL};
  for (int r = 0; r < 3; r++) {
    double t0 = bench_now();
    if (vbi_ode_solve(&p, &o, 1e-3, 3410, &B.veh, 3, B.x, B.br)) return 1;
    to[r] = bench_now() - t0;
    tc[r] = run_closed(&p, &A, vbi_analytic_grid);
  }
  double ode = bench_median(to, 3), c2 = bench_median(tc, 3);
  double err = 0, m = 0;
  for (int k = 0; k < 3410; k++) {
    m = fmax(m, fabs(B.buf[5 + 3][k]));
    err = fmax(err, fabs(A.buf[5 + 3][k] - B.buf[5 + 3][k]));
  }

  printf("analytic benchmark: paper baseline (ff, 10 modes), 3410 samples, vehicle + 3 bridge points\n");
  printf("  closed form, build + grid (recurrence):  %8.3f ms   (target < 1 ms: %s)\n", c * 1e3,
         c < 1e-3 ? "met" : "NOT met");
  printf("  closed form, build + direct exp:         %8.3f ms   recurrence speed-up %.1fx\n", d * 1e3, d / c);
  printf("  GSL odeiv2 rk8pd at tol 1e-10:           %8.3f ms\n", ode * 1e3);
  printf("  ratio ODE / closed form:                 %8.0fx     (target >= 500x: %s)\n", ode / c2,
         ode / c2 >= 500 ? "met" : "NOT met");
  printf("  (ODE at 1e-10 differs from the closed form by %.2g of max |ab@0.45|)\n", err / m);
  return 0;
}
