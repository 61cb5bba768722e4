/* A complete libvbi program: the exact response of the paper baseline, the
 * decoupling check, and the first five bridge frequencies read from the
 * vehicle's acceleration.
 *
 *   cc example.c $(pkg-config --cflags --libs vbi) -o example && ./example
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <vbi.h>

int main(void) {
  gsl_set_error_handler_off(); /* libvbi checks every GSL status itself */

  /* 1. Parameters: the paper baseline, on a fixed-simply supported bridge. */
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  p.bc = VBI_BC_FS;

  /* 2. Build the solution once (it validates p), evaluate it many times. */
  char why[256];
  vbi_analytic *s;
  int st = vbi_analytic_params_why(&p, why, sizeof why);
  if (st || (st = vbi_analytic_build(&p, &s))) {
    fprintf(stderr, "build: %s: %s\n", vbi_strerror(st), why);
    return 1;
  }
  vbi_analytic_info info;
  vbi_analytic_get_info(s, &info);

  /* 3. The fast path: a uniform grid t_k = k dt over the crossing. */
  const double dt = 1e-3;
  size_t n;
  vbi_sample_count(info.T, dt, VBI_SAMPLES_BEFORE, &n); /* t_k = k dt < T */
  double *av = malloc(n * sizeof *av), *yb = malloc(n * sizeof *yb), x = 0.5 * p.bridge.L;
  vbi_signal vehicle = {NULL, NULL, av}; /* accelerations only */
  vbi_signal bridge = {yb, NULL, NULL};  /* displacement at mid-span */
  if (!av || !yb || (st = vbi_analytic_grid(s, dt, n, &vehicle, 1, &x, &bridge))) {
    fprintf(stderr, "grid: %s\n", vbi_strerror(st));
    return 1;
  }
  double amax = 0, ymax = 0;
  for (size_t k = 0; k < n; k++) {
    amax = fmax(amax, fabs(av[k]));
    ymax = fmax(ymax, fabs(yb[k]));
  }
  printf("T = %.4f s, %zu samples; max|y_b(L/2)| = %.4e m; max|a_v|/g = %.4e\n", info.T, n, ymax, amax / p.g);

  /* 4. Plan the FFT once for this length, execute it on the signal. */
  vbi_fft_plan *plan;
  vbi_spectrum spec;
  if ((st = vbi_fft_plan_create(n, 4, VBI_WINDOW_HANN, VBI_DETREND_LINEAR, &plan)) ||
      (st = vbi_fft_spectrum(plan, av, dt, &spec))) {
    fprintf(stderr, "fft: %s\n", vbi_strerror(st));
    return 1;
  }

  /* 5. Read the first five bridge frequencies from the vehicle. */
  vbi_roots_mode modes[5];
  vbi_id_result id[5];
  vbi_id_options o = {VBI_SIGNAL_VEHICLE, VBI_ID_MIDPOINT, VBI_INTERP_PARABOLIC};
  for (int k = 0; k < 5; k++) vbi_analytic_get_mode(s, k + 1, &modes[k]);
  vbi_fft_identify(&spec, modes, 5, p.v, &o, id);
  for (int k = 0; k < 5; k++)
    printf("mode %d: theory %9.4f Hz  from the vehicle %9.4f Hz  error %+.4f %%%s\n", k + 1, id[k].f_theory, id[k].f_id,
           id[k].err_pct, id[k].resolved ? "  (camel humps)" : "");

  vbi_spectrum_free(&spec);
  vbi_fft_plan_free(plan);
  vbi_analytic_free(s);
  free(av);
  free(yb);
  return 0;
}
