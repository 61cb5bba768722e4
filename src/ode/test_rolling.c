/* Tests of the rolling (moving) mass of vbi_ode_options.rolling (Biggs):
 * a vanishing mass gives the moving force (the exact closed form); a sprung
 * mass whose spring stiffens converges to it, its gap falling about as
 * (f_bridge / f_spring)^2 (a factor 50 from 300 to 3000 Hz); several masses on the span at once (the k x k
 * system); and the refusals. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>

#include "harness.h"
#include "vbi/ode.h"
#include "vbi/study.h"

/* yb at midspan over the crossing, from the ODE (rolling or coupled sprung) */
static int deck(const vbi_analytic_params *p, int rolling, double dt, size_t n, double *y) {
  vbi_ode_options o;
  vbi_ode_options_default(&o);
  o.rolling = rolling;
  o.tol = 1e-11;
  double x = 0.5 * p->bridge.L;
  vbi_signal b = {y, NULL, NULL};
  return vbi_ode_solve(p, &o, dt, n, NULL, 1, &x, &b);
}

int main(void) {
  gsl_set_error_handler_off();
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  p.bc = VBI_BC_SS;
  p.modes = 5;
  p.v = 20;
  double dt = 1e-3;
  size_t n = (size_t)(p.bridge.L / p.v / dt) + 1;
  double *a = calloc(n, sizeof *a), *b = calloc(n, sizeof *b), *c = calloc(n, sizeof *c);

  /* a vanishing mass: the moving force, exact */
  vbi_axle tiny = {0, 222264, 1e-3, 300, 0, 0.2, 0};
  vbi_analytic_params q = p;
  q.axles = &tiny;
  q.naxles = 1;
  double x = 0.5 * p.bridge.L;
  vbi_signal bs = {b, NULL, NULL};
  int st = deck(&q, 1, dt, n, a);
  int se = vbi_study_response_vehicles(&q, VBI_SOLVER_EXACT, NULL, dt, n, NULL, 1, &x, &bs);
  th_small(st || se ? 1 : th_rel_gap(a, b, n), 1e-7, "a 1 g rolling mass = the exact moving force (gap %.2g)",
           th_rel_gap(a, b, n));

  /* the paper's 22.68 t: a stiffening spring converges to the rolling mass */
  vbi_axle heavy = {0, 222264, 22680, 300, 0, 0.2, 0};
  q.axles = &heavy;
  st = deck(&q, 1, dt, n, a);
  int s1 = deck(&q, 0, dt, n, b);
  double g300 = th_rel_gap(b, a, n);
  heavy.fv = 3000;
  int s2 = deck(&q, 0, dt, n, c);
  double g3000 = th_rel_gap(c, a, n);
  th_check(!st && !s1 && !s2 && g300 < 1e-3 && g3000 < 2e-5 && g300 / g3000 > 30,
           "sprung 300 Hz and 3000 Hz -> rolling: gaps %.2g and %.2g (falling with the stiffness)", g300, g3000);
  /* and the mass's inertia matters: 5 % from the moving force here */
  se = vbi_study_response_vehicles(&q, VBI_SOLVER_EXACT, NULL, dt, n, NULL, 1, &x, &bs);
  th_check(!se && th_rel_gap(a, b, n) > 0.04, "the rolling mass differs from the moving force (%.3g)",
           th_rel_gap(a, b, n));

  /* three masses on the span at once against their stiff sprung twins */
  vbi_axle three[3] = {
      {0, 100e3, 10e3, 3000, 0, 0.1, 0}, {4, 80e3, 8e3, 3000, 0, 0.1, 0}, {9, 120e3, 12e3, 3000, 0, 0.1, 0}};
  q.axles = three;
  q.naxles = 3;
  vbi_analytic_info in;
  vbi_analytic_params_info(&q, &in);
  size_t n3 = (size_t)(in.t_exit / dt) + 1;
  double *a3 = calloc(n3, sizeof *a3), *b3 = calloc(n3, sizeof *b3);
  st = deck(&q, 1, dt, n3, a3);
  s1 = deck(&q, 0, dt, n3, b3);
  th_check(!st && !s1 && th_rel_gap(b3, a3, n3) < 2e-5, "three rolling masses = three 3000 Hz sprung masses (gap %.2g)",
           th_rel_gap(b3, a3, n3));

  /* refusals: inertia without coupling; a ramp (an impulse at each corner) */
  vbi_ode_options o;
  vbi_ode_options_default(&o);
  o.rolling = 1;
  o.coupled = 0;
  vbi_signal out = {a, NULL, NULL};
  th_check(vbi_ode_solve(&p, &o, dt, n, NULL, 1, &x, &out) == VBI_EINVAL, "rolling needs the coupled model");
  vbi_profile *ramp = NULL;
  vbi_profile_ramp(0.01, 5, 10, &ramp, NULL, 0);
  q = p;
  q.profile = ramp;
  o.coupled = 1;
  th_check(ramp && vbi_ode_solve(&q, &o, dt, n, NULL, 1, &x, &out) == VBI_EINVAL, "rolling over a ramp refused");
  vbi_profile_free(ramp);
  free(a);
  free(b);
  free(c);
  free(a3);
  free(b3);
  return th_summary("ode-rolling");
}
