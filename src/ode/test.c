/* Tests of src/ode beyond the decoupled oracle runs of src/analytic: the
 * coupled solution tends to the decoupled one as mv -> 0 (difference ~ mv),
 * converges as the tolerance tightens, and keeps the energy balance of the
 * undamped coupled system. */
#include "vbi/ode.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>

#include "../../tests/harness.h"

static double rel_diff(const double *a, const double *b, size_t n) {
  double m = 0, d = 0;
  for (size_t k = 0; k < n; k++) {
    m = fmax(m, fabs(b[k]));
    d = fmax(d, fabs(a[k] - b[k]));
  }
  return d / m;
}

/* max |coupled - decoupled| / max |decoupled| of yv and ab at 0.45 L */
static void gap(const vbi_analytic_params *p, double tol, size_t n, double out[2]) {
  double *b = calloc(8 * n, sizeof *b), x = 0.45 * p->bridge.L;
  vbi_signal v1 = {b, NULL, b + n}, b1 = {NULL, NULL, b + 2 * n};
  vbi_signal v2 = {b + 3 * n, NULL, b + 4 * n}, b2 = {NULL, NULL, b + 5 * n};
  vbi_ode_options o = {.tol = tol, .coupled = 1, .z = NULL, .zdot = NULL};
  th_check(vbi_ode_solve(p, &o, 1e-3, n, &v1, 1, &x, &b1) == 0, "coupled solve");
  o.coupled = 0;
  th_check(vbi_ode_solve(p, &o, 1e-3, n, &v2, 1, &x, &b2) == 0, "decoupled solve");
  out[0] = rel_diff(b, b + 3 * n, n);
  out[1] = rel_diff(b + 2 * n, b + 5 * n, n);
  free(b);
}

static void test_light_vehicle(void) {
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  double g1[2], g2[2], g3[2], mref = p.bridge.mbar * p.bridge.L;
  p.mv = 1e-6 * mref;
  gap(&p, 1e-12, 1500, g1);
  p.mv = 1e-5 * mref;
  gap(&p, 1e-12, 1500, g2);
  p.mv = 1e-4 * mref;
  gap(&p, 1e-12, 1500, g3);
  for (int i = 0; i < 2; i++) {
    const char *w = i ? "ab" : "yv";
    th_close(g2[i] / g1[i], 10.0, 0.1, 0, "%s: coupling gap grows 10x from mv = 1e-6 to 1e-5 mbar L", w);
    th_close(g3[i] / g2[i], 10.0, 0.1, 0, "%s: and 10x again to 1e-4 mbar L", w);
  }
  th_small(g1[0], 1e-8, "yv: coupled = decoupled within 1e-8 at mv = 1e-6 mbar L");
}

static void test_tolerance(void) {
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  p.modes = 6;
  size_t n = 2000;
  double *r = calloc(3 * 2 * n, sizeof *r), x = 0.45 * p.bridge.L;
  double tols[3] = {1e-7, 1e-9, 1e-13};
  for (int i = 0; i < 3; i++) {
    vbi_signal v = {NULL, NULL, r + (2 * i) * n}, b = {NULL, NULL, r + (2 * i + 1) * n};
    vbi_ode_options o = {.tol = tols[i], .coupled = 1, .z = NULL, .zdot = NULL};
    vbi_ode_solve(&p, &o, 1e-3, n, &v, 1, &x, &b);
  }
  for (int w = 0; w < 2; w++) {
    double e7 = rel_diff(r + w * n, r + (4 + w) * n, n), e9 = rel_diff(r + (2 + w) * n, r + (4 + w) * n, n);
    th_check(e9 < e7 / 10, "%s: coupled converges as tol tightens (1e-7: %.2g, 1e-9: %.2g vs 1e-13)",
             w ? "ab" : "av", e7, e9);
    th_small(e9, 1e-4, "%s: tol 1e-9 within 1e-4 of tol 1e-13", w ? "ab" : "av");
  }
  vbi_ode_options bad = {.tol = 0, .coupled = 1, .z = NULL, .zdot = NULL};
  vbi_signal v = {NULL, NULL, r};
  th_check(vbi_ode_solve(&p, &bad, 1e-3, 10, &v, 0, NULL, NULL) == VBI_EINVAL, "tol 0 refused");
  free(r);
}

/* Undamped coupled system, y_v from its static position, partial contact:
 *   E = sum mbar A_n (z_n'^2 + w_n^2 z_n^2)/2 + mv y_v'^2/2 + kv (y_v - u)^2/2
 *   dE/dt = -mv g u_p - kv (y_v - u) v sum Phi_n'(vt) z_n,
 * u = sum Phi_n(vt) z_n, u_p = sum Phi_n(vt) z_n'.  The power is integrated
 * by Simpson's rule on a fine grid. */
static void test_energy(void) {
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  p.modes = 3;
  p.fv = 20;
  p.xi_v = 0;
  p.bridge.xi_b = 0;
  const int N = 3;
  const double dt = 2e-5;
  const size_t n = 50001; /* 1 s, an even number of intervals */
  double *yv = malloc(n * sizeof *yv), *vv = malloc(n * sizeof *vv);
  double *z = malloc(n * N * sizeof *z), *zd = malloc(n * N * sizeof *zd), *P = malloc(n * sizeof *P),
         *E = malloc(n * sizeof *E);
  vbi_signal veh = {yv, vv, NULL};
  vbi_ode_options o = {.tol = 1e-13, .coupled = 1, .z = z, .zdot = zd};
  th_check(vbi_ode_solve(&p, &o, dt, n, &veh, 0, NULL, NULL) == 0, "energy run");
  vbi_analytic_info in;
  vbi_analytic_params_info(&p, &in);
  vbi_roots_mode m[3];
  vbi_roots_bridge_modes(p.bc, &p.bridge, N, m);
  for (size_t k = 0; k < n; k++) {
    double t = k * dt, x = p.v * t, u = 0, up = 0, slope = 0, Eb = 0;
    for (int q = 0; q < N; q++) {
      double d[4];
      vbi_roots_phi(&m[q].shape, p.bridge.L, x, d);
      u += d[0] * z[k * N + q];
      up += d[0] * zd[k * N + q];
      slope += d[1] * z[k * N + q];
      Eb += 0.5 * p.bridge.mbar * m[q].A *
            (zd[k * N + q] * zd[k * N + q] + m[q].omega * m[q].omega * z[k * N + q] * z[k * N + q]);
    }
    E[k] = Eb + 0.5 * p.mv * vv[k] * vv[k] + 0.5 * in.kv * (yv[k] - u) * (yv[k] - u);
    P[k] = -p.mv * p.g * up - in.kv * (yv[k] - u) * p.v * slope;
  }
  double worst = 0, scale = 0, W = 0;
  for (size_t k = 2; k < n; k += 2) {
    W += dt / 3 * (P[k - 2] + 4 * P[k - 1] + P[k]);
    scale = fmax(scale, fabs(E[k] - E[0]));
    worst = fmax(worst, fabs(E[k] - E[0] - W));
  }
  th_check(scale > 0, "the load does work on the system (E changes by %.3g J)", scale);
  th_small(worst / scale, 1e-10, "undamped coupled: E(t) - E(0) = work of the load (rel. %.2g)",
           worst / scale);
  free(yv);
  free(vv);
  free(z);
  free(zd);
  free(P);
  free(E);
}

static void count_progress(double t, double t_end, void *data) {
  int *c = data;
  c[0]++;
  if (!(t >= 0 && t <= t_end)) c[1]++;
}

/* Tolerances outside the documented range, the step limit, the progress
 * callback. */
static void test_limits(void) {
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  p.modes = 3;
  double a[200];
  vbi_signal v = {NULL, NULL, a};
  vbi_ode_options o;
  vbi_ode_options_default(&o);
  static const double bad[] = {0, 1e-16, 1e-20, 0.1, 10, INFINITY, NAN};
  int refused = 0;
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    o.tol = bad[i];
    refused += vbi_ode_solve(&p, &o, 1e-3, 200, &v, 0, NULL, NULL) == VBI_EINVAL;
  }
  th_check(refused == 7, "tolerances outside [1e-15, 1e-2] refused (%d of 7)", refused);
  vbi_ode_options_default(&o);
  o.coupled = 7;
  th_check(vbi_ode_solve(&p, &o, 1e-3, 200, &v, 0, NULL, NULL) == VBI_EINVAL, "coupled = 7 refused");
  vbi_ode_options_default(&o);
  size_t steps = 0;
  o.steps = &steps;
  o.max_steps = 50;
  th_check(vbi_ode_solve(&p, &o, 1e-3, 200, &v, 0, NULL, NULL) == VBI_EMAXITER && steps == 50,
           "50 steps are not enough: EMAXITER, after 50 (%zu)", steps);
  int calls[2] = {0, 0};
  vbi_ode_options_default(&o);
  o.progress = count_progress;
  o.progress_data = calls;
  th_check(vbi_ode_solve(&p, &o, 1e-3, 200, &v, 0, NULL, NULL) == 0 && calls[0] == 200 && calls[1] == 0,
           "progress after each of the 200 samples (%d calls)", calls[0]);
}

int main(void) {
  gsl_set_error_handler_off();
  test_limits();
  test_light_vehicle();
  test_tolerance();
  test_energy();
  return th_summary("ode");
}
