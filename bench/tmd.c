/* Benchmark (a report, not a test): HSLM-A1 at 100..420 km/h step 1 km/h
 * (321 runs) over the 20 m simply supported deck of the railway
 * benchmark (f1 5 Hz, 2 %, modes up to EN 1990 A2's limit) with a tuned
 * mass damper at midspan (Den Hartog, mu 0.02): the exact envelope (the
 * closed form through the system's complex modes, exact peaks at
 * midspan) against the same dampers and modes integrated by GSL odeiv2
 * (rk8pd, tol 1e-8, sampled every 1 ms), both on 2 threads (target ratio
 * >= 50x). */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>

#include "vbi.h"
#include "bench.h"

#define SPEEDS 321

int main(void) {
  gsl_set_error_handler_off();
  omp_set_num_threads(2);
  vbi_analytic_params p;
  int modes;
  double flim;
  if (bench_railway_deck(&p, &modes, &flim)) return 1;
  static vbi_axle ax[VBI_TRAIN_HSLM_AXLES_MAX];
  size_t na = 0;
  vbi_train_hslm(1, ax, VBI_TRAIN_HSLM_AXLES_MAX, &na);
  p.axles = ax;
  p.naxles = na;
  vbi_tmd_design d;
  if (vbi_tmd_tune(&p, 1, 0.02, 0.5 * p.bridge.L, VBI_TMD_RULE_DENHARTOG, &d, NULL, 0)) return 1;
  p.tmds = &d.tmd;
  p.ntmds = 1;
  double v[SPEEDS], P = 0.5;
  for (int i = 0; i < SPEEDS; i++) v[i] = (100.0 + i) / 3.6;
  static vbi_study_envelope_row rows[SPEEDS];
  double t0 = bench_now();
  int st = vbi_study_envelope_speeds(&p, v, SPEEDS, &P, 1, 1.0, 0, rows, NULL);
  double exact = bench_now() - t0;
  if (st) {
    fprintf(stderr, "envelope failed: %s\n", vbi_strerror(st));
    return 1;
  }
  static double amax[SPEEDS];
  int fails = 0;
  t0 = bench_now();
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : fails)
  for (int i = 0; i < SPEEDS; i++) {
    vbi_analytic_params q = p;
    q.v = v[i];
    double dt = 1e-3, x = 0.5 * q.bridge.L, t_end = (ax[na - 1].offset + q.bridge.L) / v[i] + 1.0;
    size_t n = (size_t)(t_end / dt) + 1;
    double *a = malloc(n * sizeof *a);
    vbi_signal out = {NULL, NULL, a};
    vbi_ode_options o;
    vbi_ode_options_default(&o);
    o.coupled = 0;
    o.tol = 1e-8;
    if (!a || vbi_ode_solve_vehicles(&q, &o, dt, n, NULL, 1, &x, &out)) fails++;
    double m = 0;
    for (size_t k = 0; a && k < n; k++) m = fmax(m, fabs(a[k]));
    amax[i] = m;
    free(a);
  }
  double ode = bench_now() - t0;
  double worst = 0, bare_best = 0;
  for (int i = 0; i < SPEEDS; i++) worst = fmax(worst, fabs(amax[i] - rows[i].max_ab) / rows[i].max_ab);
  /* the same envelope without the damper, for the reduction it buys */
  vbi_analytic_params q = p;
  q.tmds = NULL;
  q.ntmds = 0;
  static vbi_study_envelope_row bare[SPEEDS];
  t0 = bench_now();
  st = vbi_study_envelope_speeds(&q, v, SPEEDS, &P, 1, 1.0, 0, bare, NULL);
  double tbare = bench_now() - t0;
  double tmd_best = 0;
  for (int i = 0; !st && i < SPEEDS; i++) {
    bare_best = fmax(bare_best, bare[i].max_ab);
    tmd_best = fmax(tmd_best, rows[i].max_ab);
  }
  printf("tmd benchmark: HSLM-A1 at 100..420 km/h step 1 (%d runs), 20 m ss deck, f1 5 Hz, 2 %%, %d modes,\n"
         "  a Den Hartog damper (mu 0.02, %.0f kg) at midspan, peak deck acceleration at midspan, 2 threads\n",
         SPEEDS, modes, d.tmd.m);
  printf("  exact envelope with the damper (complex modes + exact peaks): %8.3f s\n", exact);
  printf("  the same by GSL odeiv2 rk8pd, tol 1e-8, sampled every 1 ms:   %8.3f s%s\n", ode,
         fails ? " (some runs FAILED)" : "");
  printf("  ratio ODE / exact:                                            %8.1fx    (target >= 50x: %s)\n", ode / exact,
         ode / exact >= 50 ? "met" : "NOT met");
  printf("  (the ODE's sampled peaks differ from the exact ones by up to %.2g of them)\n", worst);
  printf("  exact envelope without the damper: %.3f s; the damper takes the largest peak from %.3f to %.3f m/s^2\n",
         tbare, bare_best, tmd_best);
  return fails != 0;
}
