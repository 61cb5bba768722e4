/* Benchmark (a report): scenarios per second of a sweep on the baseline-size
 * model (10 modes, 3410 samples) with identification from the bridge and the
 * vehicle, through the library's batch runner, on one thread and on all,
 * side by side; target >= 2000/s on 2 cores.  Also checks the parallel
 * results equal the serial ones. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <omp.h>

#include <gsl/gsl_errno.h>

#include "vbi.h"

static double run(int threads, int n, const vbi_analytic_params *ps, const vbi_study_config *c,
                  vbi_study_result *res) {
  omp_set_num_threads(threads);
  vbi_study_batch_job job = {vbi_study_job_run, res, 1, NULL, NULL};
  double t0 = omp_get_wtime();
  if (vbi_study_batch(c, ps, (size_t)n, &job, NULL)) {
    fprintf(stderr, "batch failed\n");
    exit(1);
  }
  return omp_get_wtime() - t0;
}

int main(void) {
  gsl_set_error_handler_off();
  enum { N = 2000 };
  vbi_study_config c;
  vbi_study_config_default(&c);
  vbi_analytic_params *ps = malloc(N * sizeof *ps);
  vbi_study_result *r1 = malloc(N * sizeof *r1), *r2 = malloc(N * sizeof *r2);
  for (int i = 0; i < N; i++) { /* a mass sweep: one record length, one plan */
    vbi_analytic_params_default(&ps[i]);
    ps[i].mv = 1000.0 + 25.0 * i;
  }
  int th = omp_get_max_threads();
  run(th, 50, ps, &c, r2); /* warm-up */
  double t1 = run(1, N, ps, &c, r1), tn = run(th, N, ps, &c, r2);
  int same = 1;
  for (int i = 0; i < N; i++)
    for (int k = 0; k < 5; k++)
      same &= r1[i].vehicle[k].f_id == r2[i].vehicle[k].f_id && r1[i].max_av == r2[i].max_av;
  printf("sweep benchmark: %d scenarios (ff baseline size: 10 modes, 3410 samples,\n"
         "  exact response, two spectra, 5 modes read from the bridge and the vehicle)\n", N);
  printf("  1 thread:   %8.0f scenarios/s\n", N / t1);
  printf("  %d threads:  %8.0f scenarios/s   speed-up %.2fx   (target >= 2000/s on 2 cores: %s)\n", th,
         N / tn, t1 / tn, N / tn >= 2000 ? "met" : "NOT met");
  printf("  parallel results identical to serial: %s\n", same ? "yes" : "NO");
  free(ps);
  free(r1);
  free(r2);
  return same ? 0 : 1;
}
