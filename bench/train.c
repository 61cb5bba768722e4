/* Benchmark (a report, not a test): a 50-axle train of moving forces over
 * 400 m on the baseline ff bridge at 300 km/h, 10 modes, dt 1 ms, record to
 * 1 s after the last exit, bridge at 3 points.  Side by side in one run:
 * against one axle over the same record length (target: under 3x), and
 * against the GSL ODE of the same problem (target: >= 200x). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "bench.h"
#include "vbi.h"

#define AXLES 50

/* build + grid of the bridge at 3 points; the build's free is outside the
 * timed region like the caller's own arrays */
static double run_closed(const vbi_analytic_params *p, size_t n, double *buf, const double *x) {
  vbi_signal br[3];
  for (int k = 0; k < 3; k++) br[k] = (vbi_signal){buf + 3 * k * n, buf + (3 * k + 1) * n, buf + (3 * k + 2) * n};
  double t0 = bench_now();
  vbi_analytic *s;
  if (vbi_analytic_build(p, &s) || vbi_analytic_grid(s, 1e-3, n, NULL, 3, x, br)) {
    fprintf(stderr, "closed form failed\n");
    exit(1);
  }
  double t = bench_now() - t0;
  vbi_analytic_free(s);
  return t;
}

int main(void) {
  gsl_set_error_handler_off();
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  p.v = 300 / 3.6;
  static vbi_axle train[AXLES], one[1];
  for (int j = 0; j < AXLES; j++) train[j] = (vbi_axle){400.0 * j / (AXLES - 1), 170e3, 0, 0, 0, 0, 0};
  one[0] = train[0];
  p.axles = train;
  p.naxles = AXLES;
  vbi_analytic_info in;
  if (vbi_analytic_params_info(&p, &in)) return 1;
  size_t n = (size_t)floor((in.t_exit + 1.0) / 1e-3) + 1;
  double x[3] = {0.25 * p.bridge.L, 0.45 * p.bridge.L, 0.5 * p.bridge.L};
  double *A = calloc(9 * n, sizeof *A), *B = calloc(9 * n, sizeof *B), *C = calloc(9 * n, sizeof *C);
  if (!A || !B || !C) return 1;
  vbi_analytic_params q = p;
  q.axles = one;
  q.naxles = 1;
  enum { R = 31 };
  double tt[R], t1[R];
  for (int r = 0; r < R; r++) { /* interleaved: both see the same machine */
    tt[r] = run_closed(&p, n, A, x);
    t1[r] = run_closed(&q, n, B, x);
  }
  double ct = bench_median(tt, R), c1 = bench_median(t1, R);
  vbi_ode_options o;
  vbi_ode_options_default(&o);
  o.coupled = 0;
  o.tol = 1e-10;
  vbi_signal br[3];
  for (int k = 0; k < 3; k++) br[k] = (vbi_signal){C + 3 * k * n, C + (3 * k + 1) * n, C + (3 * k + 2) * n};
  double t0 = bench_now();
  int st = vbi_ode_solve_vehicles(&p, &o, 1e-3, n, NULL, 3, x, br);
  double ode = bench_now() - t0;
  if (st) {
    fprintf(stderr, "ODE failed: %s\n", vbi_strerror(st));
    return 1;
  }
  double err = 0, m = 0;
  for (size_t i = 0; i < n; i++) {
    err = fmax(err, fabs(A[3 * n + i] - C[3 * n + i]));
    m = fmax(m, fabs(C[3 * n + i]));
  }
  printf("train benchmark: %d moving forces over 400 m, ff baseline, 10 modes, 300 km/h, %zu samples\n"
         "  (to 1 s after the last exit), bridge at 3 points\n",
         AXLES, n);
  printf("  closed form, %d axles, build + grid:     %8.3f ms\n", AXLES, ct * 1e3);
  printf("  closed form, 1 axle, same record:        %8.3f ms\n", c1 * 1e3);
  printf("  ratio %d axles / 1 axle:                 %8.2fx     (target < 3x: %s)\n", AXLES, ct / c1,
         ct / c1 < 3 ? "met" : "NOT met");
  printf("  GSL odeiv2 rk8pd at tol 1e-10:           %8.3f ms\n", ode * 1e3);
  printf("  ratio ODE / closed form:                 %8.0fx     (target >= 200x: %s)\n", ode / ct,
         ode / ct >= 200 ? "met" : "NOT met");
  printf("  (ODE at 1e-10 differs from the closed form by %.2g of max |yb@0.25|)\n", err / m);
  free(A);
  free(B);
  free(C);
  return 0;
}
