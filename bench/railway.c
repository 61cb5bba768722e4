/* Benchmark (a report, not a test): the full HSLM-A1..A10 envelope at
 * 100..420 km/h step 1 km/h (3210 runs) on a 20 m simply supported deck
 * (f1 5 Hz, 2 % damping, modes up to EN 1990 A2's limit), peaks of deck
 * displacement and acceleration at midspan, on 2 threads (target: under
 * 5 s); and in the same run the modal Newmark integration practitioners
 * use (average acceleration, dt 1 ms, the same modes and runs, 2 threads;
 * target ratio >= 20x). */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>

#include "vbi.h"
#include "bench.h"

#define SPEEDS 321

typedef struct {
  double ymax, amax;
} newmark_out;

/* Modal Newmark (beta 1/4, gamma 1/2) of N modes under the moving forces,
 * mode shapes sin(n pi x / L): the deck at midspan. */
static newmark_out newmark(const vbi_analytic_params *p, const vbi_roots_mode *m, int N, double t_end, double dt) {
  double q[8] = {0}, qd[8] = {0}, qa[8] = {0}, L = p->bridge.L, M = p->bridge.mbar * L / 2;
  double keff[8], phm[8];
  for (int n = 0; n < N; n++) {
    double w = m[n].omega, c = 2 * m[n].xi * w;
    keff[n] = w * w + 2 * c / dt + 4 / (dt * dt);
    phm[n] = sin((n + 1) * M_PI * 0.5);
  }
  newmark_out r = {0, 0};
  size_t steps = (size_t)(t_end / dt);
  for (size_t k = 1; k <= steps; k++) {
    double t = (double)k * dt, F[8] = {0};
    for (size_t j = 0; j < p->naxles; j++) {
      double x = p->v * t - p->axles[j].offset;
      if (x < 0 || x > L) continue;
      for (int n = 0; n < N; n++) F[n] -= p->axles[j].load * sin((n + 1) * M_PI * x / L);
    }
    double y = 0, a = 0;
    for (int n = 0; n < N; n++) {
      double w = m[n].omega, c = 2 * m[n].xi * w;
      double rhs = F[n] / M + (4 / (dt * dt) * q[n] + 4 / dt * qd[n] + qa[n]) + c * (2 / dt * q[n] + qd[n]);
      double qn = rhs / keff[n];
      double qan = 4 / (dt * dt) * (qn - q[n]) - 4 / dt * qd[n] - qa[n];
      qd[n] += 0.5 * dt * (qa[n] + qan);
      q[n] = qn;
      qa[n] = qan;
      y += phm[n] * q[n];
      a += phm[n] * qa[n];
    }
    r.ymax = fmax(r.ymax, fabs(y));
    r.amax = fmax(r.amax, fabs(a));
  }
  return r;
}

int main(void) {
  gsl_set_error_handler_off();
  omp_set_num_threads(2);
  vbi_analytic_params p;
  int modes;
  double flim;
  if (bench_railway_deck(&p, &modes, &flim)) return 1;
  vbi_roots_mode m[8];
  if (modes > 8 || vbi_roots_bridge_modes(p.bc, &p.bridge, modes, m)) return 1;
  double v[SPEEDS], P = 0.5;
  for (int i = 0; i < SPEEDS; i++) v[i] = (100.0 + i) / 3.6;
  static vbi_axle ax[10][VBI_TRAIN_HSLM_AXLES_MAX];
  size_t na[10];
  static vbi_study_envelope_row rows[10][SPEEDS];
  double t0 = bench_now();
  for (int k = 0; k < 10; k++) {
    vbi_train_hslm(k + 1, ax[k], VBI_TRAIN_HSLM_AXLES_MAX, &na[k]);
    vbi_analytic_params q = p;
    q.axles = ax[k];
    q.naxles = na[k];
    int st = vbi_study_envelope_speeds(&q, v, SPEEDS, &P, 1, 1.0, 0, rows[k], NULL);
    if (st) {
      fprintf(stderr, "envelope failed: %s\n", vbi_strerror(st));
      return 1;
    }
  }
  double exact = bench_now() - t0;
  static newmark_out nm[10][SPEEDS];
  t0 = bench_now();
#pragma omp parallel for schedule(dynamic, 1)
  for (int r = 0; r < 10 * SPEEDS; r++) {
    int k = r / SPEEDS, i = r % SPEEDS;
    vbi_analytic_params q = p;
    q.axles = ax[k];
    q.naxles = na[k];
    q.v = v[i];
    double t_end = (ax[k][na[k] - 1].offset + p.bridge.L) / v[i] + 1.0;
    nm[k][i] = newmark(&q, m, modes, t_end, 1e-3);
  }
  double nmt = bench_now() - t0;
  /* what 20x leaves the peaks: the builds alone, on the same 2 threads */
  t0 = bench_now();
  int bad = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(| : bad)
  for (int r = 0; r < 10 * SPEEDS; r++) {
    vbi_analytic_params q = p;
    q.axles = ax[r / SPEEDS];
    q.naxles = na[r / SPEEDS];
    q.v = v[r % SPEEDS];
    vbi_analytic *s = NULL;
    bad |= vbi_analytic_build(&q, &s) != 0;
    vbi_analytic_free(s);
  }
  double builds = bench_now() - t0;
  if (bad) return 1;
  double worst_a = 0, best = 0;
  int bk = 0, bi = 0;
  for (int k = 0; k < 10; k++)
    for (int i = 0; i < SPEEDS; i++) {
      worst_a = fmax(worst_a, fabs(nm[k][i].amax - rows[k][i].max_ab) / rows[k][i].max_ab);
      if (rows[k][i].max_ab > best) best = rows[k][i].max_ab, bk = k, bi = i;
    }
  printf("railway benchmark: HSLM-A1..A10 at 100..420 km/h step 1 (%d runs), 20 m ss deck, f1 5 Hz, 2 %%,\n"
         "  %d modes (EN 1990 A2: up to %.0f Hz), peaks of y and a at midspan, 2 threads\n",
         10 * SPEEDS, modes, flim);
  printf("  exact envelope (closed form + exact peaks):   %8.3f s     (target < 5 s: %s)\n", exact,
         exact < 5 ? "met" : "NOT met");
  printf("  modal Newmark, dt 1 ms (sampled peaks):        %8.3f s\n", nmt);
  printf("  ratio Newmark / exact:                         %8.1fx    (target >= 20x: %s)\n", nmt / exact,
         nmt / exact >= 20 ? "met" : "NOT met");
  printf("  (20x asks the exact envelope in %.3f s; the %d closed forms alone take %.3f s, leaving %.1f us of\n"
         "   a thread for each run's two exact peak searches, where they take %.0f us)\n",
         nmt / 20, 10 * SPEEDS, builds, fmax(nmt / 20 - builds, 0) * 2 / (10 * SPEEDS) * 1e6,
         fmax(exact - builds, 0) * 2 / (10 * SPEEDS) * 1e6);
  printf("  (Newmark's peak accelerations differ from the exact ones by up to %.2g; the largest is\n"
         "   %.3f m/s^2, HSLM-A%d at %d km/h)\n",
         worst_a, best, bk + 1, 100 + bi);
  return 0;
}
