/* Tests of the contact point under a wheel: its height against the deck
 * and the road evaluated apart, its velocity and acceleration against
 * numerical derivatives of the height (GSL), and, with total contact,
 * the vehicle's own equation of motion m y'' + c (y' - u') + k (y - u) = 0
 * (the vehicle's response is solved from its forcing, not from u). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_deriv.h>
#include <gsl/gsl_errno.h>

#include "harness.h"
#include "vbi/analytic.h"
#include "vbi/profile.h"

/* Two vehicles and a moving force over a 25 m deck. */
static const vbi_axle set3[3] = {
    {0.0, 49e3, 5e3, 2.4, 0, 0.1, 0},
    {4.0, 30e3, 0, 0, 0, 0, 0},
    {9.0, 98e3, 1e4, 0, 9.87e6, 0, 2.51e5},
};

static vbi_profile *road(void) {
  double n[3] = {0.05, 0.21, 0.47}, amp[3] = {4e-3, 1e-3, 3e-4}, ph[3] = {0.3, 1.1, 2.0};
  vbi_profile *p = NULL;
  return vbi_profile_harmonics(n, amp, ph, 3, &p, NULL, 0) ? NULL : p;
}

static void model(vbi_analytic_params *p, vbi_bc bc, vbi_profile *r) {
  vbi_analytic_params_default(p);
  p->bc = bc;
  p->modes = 6;
  p->bridge.L = 25;
  p->bridge.EI = 2e10;
  p->bridge.mbar = 4000;
  p->bridge.xi_b = 0.02;
  p->v = 15;
  p->axles = set3;
  p->naxles = 3;
  p->profile = r;
  p->approach = 12;
  p->after = 1;
  p->contact = VBI_CONTACT_TOTAL;
}

typedef struct {
  const vbi_analytic *s;
  size_t k;
  int order; /* 0: height, 1: velocity */
} fn_arg;

static double height(double t, void *arg) {
  fn_arg *a = arg;
  vbi_state u;
  if (vbi_analytic_contact_at(a->s, a->k, t, &u)) return NAN;
  return a->order ? u.v : u.y;
}

/* Whether t is within 2 ms of an axle's entry or exit (the loads on the
 * deck change there: accelerations jump on every support but ss). */
static int near_breakpoint(const vbi_analytic *s, double t) {
  vbi_analytic_info in;
  vbi_analytic_get_info(s, &in);
  for (size_t j = 0; j < in.axles; j++) {
    vbi_axle_info ax;
    vbi_analytic_get_axle(s, j, &ax);
    if (fabs(t - ax.t_entry) < 2e-3 || fabs(t - ax.t_entry - in.T) < 2e-3) return 1;
  }
  return 0;
}

static void test_derivatives(vbi_bc bc) {
  vbi_profile *r = road();
  vbi_analytic_params p;
  model(&p, bc, r);
  vbi_analytic *s = NULL;
  int st = vbi_analytic_build(&p, &s);
  th_check(st == 0, "%s: build (%d)", vbi_bc_name(bc), st);
  if (st) {
    vbi_profile_free(r);
    return;
  }
  double gy = 0, gv = 0, ga = 0, uy = 0, uv = 0, ua = 0;
  for (size_t k = 0; k < 2; k++) {
    vbi_axle_info ax;
    vbi_analytic_get_axle(s, k ? 2 : 0, &ax);
    for (int i = 1; i < 200; i++) {
      /* inside the crossing, away from entries and exits */
      double t = ax.t_entry + (p.bridge.L / p.v) * i / 200.0, x = p.v * (t - ax.t_entry);
      if (near_breakpoint(s, t)) continue;
      vbi_state u, b;
      double rr[3];
      if (vbi_analytic_contact_at(s, k, t, &u) || vbi_analytic_bridge_at(s, x, t, &b) || vbi_profile_eval(r, x, rr)) {
        th_check(0, "%s: evaluation at t %g", vbi_bc_name(bc), t);
        break;
      }
      fn_arg a0 = {s, k, 0}, a1 = {s, k, 1};
      gsl_function F0 = {height, &a0}, F1 = {height, &a1};
      double d1, d2, e1, e2;
      gsl_deriv_central(&F0, t, 1e-4, &d1, &e1);
      gsl_deriv_central(&F1, t, 1e-4, &d2, &e2);
      gy = fmax(gy, fabs(u.y - (b.y + rr[0])));
      gv = fmax(gv, fabs(u.v - d1));
      ga = fmax(ga, fabs(u.a - d2));
      uy = fmax(uy, fabs(u.y));
      uv = fmax(uv, fabs(u.v));
      ua = fmax(ua, fabs(u.a));
    }
  }
  th_check(gy <= 1e-15 * uy, "%s: u = deck under the wheel + road: %.3g of %.3g", vbi_bc_name(bc), gy, uy);
  th_check(gv <= 1e-7 * uv, "%s: u' = d/dt u (GSL central difference): %.3g of %.3g", vbi_bc_name(bc), gv, uv);
  th_check(ga <= 1e-7 * ua, "%s: u'' = d/dt u' (GSL central difference): %.3g of %.3g", vbi_bc_name(bc), ga, ua);
  vbi_analytic_free(s);
  vbi_profile_free(r);
}

/* With total contact the vehicle rides u and u': its equation of motion
 * holds with the vehicle's state and the contact point's, over the whole
 * record (the approach, the deck, the road after it). */
static void test_vehicle_equation(vbi_bc bc) {
  vbi_profile *r = road();
  vbi_analytic_params p;
  model(&p, bc, r);
  vbi_analytic *s = NULL;
  vbi_analytic_info in;
  int st = vbi_analytic_build(&p, &s);
  if (!st) st = vbi_analytic_get_info(s, &in);
  th_check(st == 0, "%s: build (%d)", vbi_bc_name(bc), st);
  if (st) {
    vbi_profile_free(r);
    return;
  }
  double worst = 0, scale = 0;
  for (size_t k = 0; k < 2; k++) {
    vbi_axle_info ax;
    vbi_analytic_get_axle(s, k ? 2 : 0, &ax);
    for (int i = 0; i <= 600; i++) {
      double t = in.t_exit * 1.1 * i / 600.0;
      vbi_state y, u;
      if (vbi_analytic_vehicle_k_at(s, k, t, &y) || vbi_analytic_contact_at(s, k, t, &u)) {
        th_check(0, "%s: evaluation at t %g", vbi_bc_name(bc), t);
        break;
      }
      double res = ax.mv * y.a + ax.cv * (y.v - u.v) + ax.kv * (y.y - u.y);
      worst = fmax(worst, fabs(res));
      scale = fmax(scale, fmax(fabs(ax.mv * y.a), ax.kv * fabs(y.y - u.y)));
    }
  }
  th_check(worst <= 1e-11 * scale, "%s: m y'' + c (y' - u') + k (y - u) = %.3g of %.3g", vbi_bc_name(bc), worst, scale);
  vbi_analytic_free(s);
  vbi_profile_free(r);
}

static void test_refusals(void) {
  vbi_analytic_params p;
  model(&p, VBI_BC_SS, NULL);
  vbi_analytic *s = NULL;
  vbi_state u;
  double y[4];
  vbi_signal sig = {y, NULL, NULL};
  th_check(vbi_analytic_build(&p, &s) == 0, "build");
  th_check(vbi_analytic_contact_at(s, 2, 1.0, &u) == VBI_EINVAL, "vehicle past the last refused");
  th_check(vbi_analytic_contact_at(s, 0, -1.0, &u) == VBI_EINVAL, "negative time refused");
  th_check(vbi_analytic_contact_at(s, 0, NAN, &u) == VBI_EINVAL, "NaN time refused");
  th_check(vbi_analytic_contact_at(NULL, 0, 1.0, &u) == VBI_EINVAL, "no solution refused");
  th_check(vbi_analytic_contact_at(s, 0, 1.0, NULL) == VBI_EINVAL, "no output refused");
  th_check(vbi_analytic_grid_contact(s, 0, 0.0, 4, &sig) == VBI_EINVAL, "zero step refused");
  th_check(vbi_analytic_grid_contact(s, 0, 1e-3, 4, &sig) == 0 && y[0] == 0,
           "smooth road, at rest at the entry: u(0) = 0 (%g)", y[0]);
  vbi_analytic_free(s);
}

int main(void) {
  gsl_set_error_handler_off();
  const vbi_bc bcs[4] = {VBI_BC_SS, VBI_BC_FF, VBI_BC_FS, VBI_BC_CF};
  for (int i = 0; i < 4; i++) {
    test_derivatives(bcs[i]);
    test_vehicle_equation(bcs[i]);
  }
  test_refusals();
  return th_summary("analytic-contact");
}
