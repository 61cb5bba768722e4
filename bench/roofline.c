/* Benchmark (a report): the engine (build + grid of the vehicle and 3 deck
 * points, 3410 samples) against a roofline measured in the same run, at
 * the baseline's 10 modes and at 100 and 1000; and how the cost grows with
 * modes and with samples (the fitted exponents of time ~ modes^p and
 * samples^q; target: linear, 1).
 *
 * The roofline is the time of as many complex multiply-adds c += a b as
 * the grid has term-samples (every exponential of every piece of every
 * track, times the samples of its piece), over contiguous split arrays in
 * L1 at the machine's full SIMD width (AVX2 + FMA, 4 doubles).  A grid
 * term-sample is more than that: one complex rotation and the
 * displacement, velocity and acceleration it adds to.  So a ratio near 2
 * means that the kernel runs at the machine's arithmetic speed. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>

#include "bench.h"
#include "vbi.h"
#include "../src/analytic/internal.h"
#include "../src/analytic/series.h"

#define NS 3410
#define LANES 512 /* the roofline's arrays: 3 x 2 x 512 doubles, in L1 */

/* Term-samples of a built solution's grid over n samples of dt. */
static double term_samples(const vbi_analytic *s, double dt, size_t n) {
  double w = 0;
  size_t ntr = (size_t)s->N * (1 + s->V) + s->V;
  for (size_t i = 0; i < ntr; i++) {
    const vbi__track *tr = i < (size_t)s->N ? &s->bridge[i]
                                            : (i < (size_t)s->N * (1 + s->V) ? &s->vmode[i - (size_t)s->N]
                                                                             : &s->road[i - (size_t)s->N * (1 + s->V)]);
    for (size_t p = 0; p < tr->n; p++) {
      double a = tr->start[p], b = p + 1 < tr->n ? tr->start[p + 1] : (double)n * dt;
      double k = floor(fmin(b, (double)n * dt) / dt) - ceil(fmax(a, 0) / dt);
      if (k > 0) w += (double)(tr->ser[p].nx + tr->ser[p].nc) * k;
    }
  }
  return w;
}

/* reps passes of c += a b over LANES complex numbers, at AVX2 + FMA */
__attribute__((target("avx2,fma"), noinline)) static void cmadd(double *restrict cr, double *restrict ci,
                                                                const double *restrict ar, const double *restrict ai,
                                                                const double *restrict br, const double *restrict bi,
                                                                long reps) {
  for (long r = 0; r < reps; r++) {
#pragma GCC ivdep
    for (int k = 0; k < LANES; k++) {
      cr[k] = fma(ar[k], br[k], fma(-ai[k], bi[k], cr[k]));
      ci[k] = fma(ar[k], bi[k], fma(ai[k], br[k], ci[k]));
    }
  }
}

static double roofline(double w) {
  static double v[6][LANES];
  for (int k = 0; k < LANES; k++)
    for (int j = 0; j < 6; j++) v[j][k] = j < 2 ? 0 : 1e-3 * (k + j);
  long reps = (long)ceil(w / LANES);
  double t[7];
  for (int r = 0; r < 7; r++) {
    double t0 = bench_now();
    cmadd(v[0], v[1], v[2], v[3], v[4], v[5], reps);
    t[r] = bench_now() - t0;
  }
  if (!isfinite(v[0][7])) printf("(roofline: %g)\n", v[0][7]); /* keeps the sums live */
  return bench_median(t, 7);
}

typedef struct {
  double engine, grid, grid_w; /* s: build + grid, the grid alone; term-samples */
} run_t;

/* modes, and n samples of 1 ms over which the vehicle crosses (its speed
 * set so: the same terms at every sample, however long the record). */
static run_t engine(int modes, size_t n, int reps) {
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  p.modes = modes;
  p.v = p.bridge.L / ((double)n * 1e-3);
  double *buf = malloc(12 * n * sizeof *buf), x[3] = {0.25 * p.bridge.L, 0.45 * p.bridge.L, 0.5 * p.bridge.L};
  vbi_signal veh = {buf, buf + n, buf + 2 * n}, br[3];
  for (int k = 0; k < 3; k++) br[k] = (vbi_signal){buf + (3 + 3 * k) * n, buf + (4 + 3 * k) * n, buf + (5 + 3 * k) * n};
  double t[21] = {0}, g[21] = {0};
  run_t out = {0, 0, 0};
  for (int r = 0; r < reps && r < 21; r++) {
    double t0 = bench_now(), t1;
    vbi_analytic *s;
    int st = vbi_analytic_build(&p, &s);
    t1 = bench_now();
    if (st || vbi_analytic_grid(s, 1e-3, n, &veh, 3, x, br)) {
      fprintf(stderr, "roofline benchmark: the engine failed at %d modes, %zu samples\n", modes, n);
      exit(1);
    }
    t[r] = bench_now() - t0;
    g[r] = bench_now() - t1;
    if (r == 0) out.grid_w = term_samples(s, 1e-3, n);
    vbi_analytic_free(s);
  }
  free(buf);
  out.engine = bench_median(t, reps < 21 ? reps : 21);
  out.grid = bench_median(g, reps < 21 ? reps : 21);
  return out;
}

/* The slope of log t against log x. */
static double exponent(const double *x, const double *t, int n) {
  double lx[8], lt[8], c0, c1, cov00, cov01, cov11, ss;
  for (int i = 0; i < n; i++) lx[i] = log(x[i]), lt[i] = log(t[i]);
  gsl_fit_linear(lx, 1, lt, 1, (size_t)n, &c0, &c1, &cov00, &cov01, &cov11, &ss);
  return c1;
}

int main(void) {
  gsl_set_error_handler_off();
  printf("roofline benchmark: engine (build + grid, vehicle + 3 points, %d samples) against as many complex\n"
         "  multiply-adds at full SIMD width (AVX2 + FMA) in the same run (target: within 2x)\n",
         NS);
  static const int M[3] = {10, 100, 1000}, R[3] = {21, 7, 3};
  for (int i = 0; i < 3; i++) {
    run_t e = engine(M[i], NS, R[i]);
    double roof = roofline(e.grid_w);
    printf("  %4d modes: engine %9.3f ms (grid %8.3f), %9.0f term-samples, roofline %8.3f ms, ratio %4.1fx (%s)\n",
           M[i], e.engine * 1e3, e.grid * 1e3, e.grid_w, roof * 1e3, e.engine / roof,
           e.engine / roof <= 2 ? "met" : "NOT met");
  }
  printf("  (a term-sample is a complex rotation and three real parts, y v a: about twice the roofline's one\n"
         "   multiply-add; the 2x target asks the kernel to run at the machine's peak)\n");
  /* growth: modes at 3410 samples, samples at 10 modes */
  double xm[5] = {10, 30, 100, 300, 1000}, tm[5], xs[4] = {1e3, 1e4, 1e5, 1e6}, ts[4];
  for (int i = 0; i < 5; i++) tm[i] = engine((int)xm[i], NS, i < 3 ? 7 : 3).engine;
  for (int i = 0; i < 4; i++) ts[i] = engine(10, (size_t)xs[i], i < 3 ? 7 : 3).grid;
  printf("  growth: build + grid ~ modes^%.2f (10..1000 modes, %d samples); the grid ~ samples^%.2f (1e3..1e6,\n"
         "          10 modes, the speed set so that the crossing fills the record; the build does not depend on\n"
         "          the samples) (target: linear, 1)\n",
         exponent(xm, tm, 5), NS, exponent(xs, ts, 4));
  return 0;
}
