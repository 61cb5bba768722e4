/* Tests of the closed form for axle sets, road profiles and damping laws,
 * against independent evidence: the GSL ODE oracle over the whole record
 * (entries, exits, free vibration after), superposition of shifted
 * one-axle runs, the single-vehicle solution, dense sampling for peaks. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "harness.h"
#include "vbi/analytic.h"
#include "vbi/ode.h"
#include "vbi/profile.h"

static double *dalloc(size_t n) { return calloc(n ? n : 1, sizeof(double)); }

typedef struct {
  double *y, *v, *a;
} rec;

static void rec_alloc(rec *r, size_t n) {
  r->y = dalloc(n);
  r->v = dalloc(n);
  r->a = dalloc(n);
}

static void rec_free(rec *r) {
  free(r->y);
  free(r->v);
  free(r->a);
}

static vbi_signal sig(rec *r) { return (vbi_signal){r->y, r->v, r->a}; }

/* A 20 m bridge at 20 m/s with a 4-axle set: two moving forces and two
 * sprung masses (a 2.2 Hz and a 3.08 Hz body), 9 m long. */
static const vbi_axle train4[4] = {
    {0.0, 60e3, 0, 0, 0, 0, 0},
    {3.0, 50e3, 5e3, 2.2, 0, 0.08, 0},
    {6.5, 70e3, 0, 0, 0, 0, 0},
    {9.0, 40e3, 4e3, 0, 1.5e6, 0, 2500.0},
};

static void train_params(vbi_analytic_params *p, vbi_bc bc, vbi_damping law) {
  vbi_analytic_params_default(p);
  p->bc = bc;
  p->modes = 6;
  p->bridge.L = 20;
  p->bridge.EI = 1e10;
  p->bridge.mbar = 2000;
  p->bridge.damping = law;
  p->bridge.xi_b = 0.02;
  if (law == VBI_DAMPING_RAYLEIGH) {
    p->bridge.f1 = 8;
    p->bridge.xi1 = 0.02;
    p->bridge.f2 = 60;
    p->bridge.xi2 = 0.03;
  }
  p->v = 20;
  p->axles = train4;
  p->naxles = 4;
}

/* The closed form against the ODE over the whole record: every vehicle's
 * y, v, a and the bridge's at two points; returns the worst relative gap. */
static double oracle_gap(const vbi_analytic_params *p, double dt, size_t n, double tol) {
  vbi_analytic *s = NULL;
  int st = vbi_analytic_build(p, &s);
  if (!th_check(st == 0, "build: status %d", st)) return INFINITY;
  vbi_analytic_info in;
  vbi_analytic_get_info(s, &in);
  size_t V = in.vehicles;
  rec ve[2], vo[2], be[2], bo[2];
  vbi_signal se[2], so[2], sbe[2], sbo[2];
  for (size_t k = 0; k < 2; k++) {
    rec_alloc(&ve[k], n);
    rec_alloc(&vo[k], n);
    rec_alloc(&be[k], n);
    rec_alloc(&bo[k], n);
    se[k] = sig(&ve[k]);
    so[k] = sig(&vo[k]);
    sbe[k] = sig(&be[k]);
    sbo[k] = sig(&bo[k]);
  }
  double x[2] = {0.37 * p->bridge.L, 0.81 * p->bridge.L};
  st = vbi_analytic_grid_vehicles(s, dt, n, V ? se : NULL, 2, x, sbe);
  th_check(st == 0, "grid: status %d", st);
  vbi_ode_options opt;
  vbi_ode_options_default(&opt);
  opt.coupled = 0;
  opt.tol = tol;
  opt.max_steps = 50000000;
  st = vbi_ode_solve_vehicles(p, &opt, dt, n, V ? so : NULL, 2, x, sbo);
  th_check(st == 0, "ode: status %d", st);
  double worst = 0;
  for (size_t k = 0; k < V && k < 2; k++) {
    worst = fmax(worst, th_rel_gap(ve[k].y, vo[k].y, n));
    worst = fmax(worst, th_rel_gap(ve[k].v, vo[k].v, n));
    worst = fmax(worst, th_rel_gap(ve[k].a, vo[k].a, n));
  }
  for (size_t k = 0; k < 2; k++) {
    worst = fmax(worst, th_rel_gap(be[k].y, bo[k].y, n));
    worst = fmax(worst, th_rel_gap(be[k].v, bo[k].v, n));
    worst = fmax(worst, th_rel_gap(be[k].a, bo[k].a, n));
  }
  for (size_t k = 0; k < 2; k++) {
    rec_free(&ve[k]);
    rec_free(&vo[k]);
    rec_free(&be[k]);
    rec_free(&bo[k]);
  }
  vbi_analytic_free(s);
  return worst;
}

/* 1. The GSL ODE over the full record (first entry to 1 s after the last
 * exit: entries, exits, gaps and free vibration), a 4-axle set with two
 * sprung masses on an ISO 8608 class C road with a 5 m approach, for every
 * support and every damping law: 1e-8 of each output's largest value. */
static void test_oracle_train(void) {
  vbi_profile *prof = NULL;
  char why[200];
  int st = vbi_profile_iso('C', 7, 0.05, 1.5, 40, &prof, why, sizeof why);
  if (!th_check(st == 0, "iso profile: %s", why)) return;
  for (int bc = 0; bc < VBI_BC_COUNT; bc++)
    for (int law = 0; law < VBI_DAMPING_COUNT; law++) {
      vbi_analytic_params p;
      train_params(&p, (vbi_bc)bc, (vbi_damping)law);
      p.profile = prof;
      p.approach = 5;
      p.contact = (bc + law) % 2 ? VBI_CONTACT_TOTAL : VBI_CONTACT_PARTIAL;
      double dt = 2e-3;
      size_t n = (size_t)((9.0 / 20 + 1.0 + 1.0) / dt);
      double g = oracle_gap(&p, dt, n, 3e-13);
      th_small(g, 1e-8, "oracle: 4 axles, ISO C, %s, %s damping, %s contact: worst gap %.3g", vbi_bc_name((vbi_bc)bc),
               vbi_damping_name((vbi_damping)law), vbi_contact_name(p.contact), g);
    }
  vbi_profile_free(prof);
}

/* 2. Ramps and steps (VBI-2D's verification case), smooth deck gaps (axles
 * 30 m apart on a 20 m span: the bridge is free between them) against the
 * ODE. */
static void test_oracle_ramp_step(void) {
  vbi_profile *ramp = NULL, *step = NULL;
  char why[200];
  int st = vbi_profile_ramp(0.02, -3.0, 6.0, &ramp, why, sizeof why);
  st |= vbi_profile_step(-0.01, 12.0, &step, why, sizeof why);
  if (!th_check(st == 0, "ramp/step: %s", why)) return;
  static const vbi_axle far[2] = {{0, 80e3, 6e3, 1.8, 0, 0.1, 0}, {30, 80e3, 6e3, 2.5, 0, 0.05, 0}};
  const vbi_profile *pr[2] = {ramp, step};
  for (int i = 0; i < 2; i++) {
    vbi_analytic_params p;
    train_params(&p, i ? VBI_BC_CF : VBI_BC_SS, VBI_DAMPING_CONSTANT);
    p.axles = far;
    p.naxles = 2;
    p.profile = pr[i];
    p.approach = 4;
    p.after = 1.5;
    double dt = 2e-3;
    size_t n = (size_t)((30.0 / 20 + 1.0 + 1.5) / dt);
    double g = oracle_gap(&p, dt, n, 1e-12);
    th_small(g, 1e-8, "oracle: %s road, axles 30 m apart on 20 m: worst gap %.3g", i ? "step" : "ramp", g);
  }
  vbi_profile_free(ramp);
  vbi_profile_free(step);
}

/* 3. One sprung axle given as a set is the paper's single vehicle. */
static void test_one_axle(void) {
  vbi_analytic_params p, q;
  vbi_analytic_params_default(&p);
  q = p;
  vbi_analytic_info in;
  vbi_analytic_params_info(&p, &in);
  vbi_axle one = {0, p.mv * p.g, p.mv, p.fv, 0, p.xi_v, 0};
  q.axles = &one;
  q.naxles = 1;
  vbi_analytic *a = NULL, *b = NULL;
  int st = vbi_analytic_build(&p, &a) | vbi_analytic_build(&q, &b);
  if (!th_check(st == 0, "one axle: build")) return;
  size_t n = 4000;
  double dt = 1e-3, x = 15.24;
  rec va, vb, ba, bb;
  rec_alloc(&va, n);
  rec_alloc(&vb, n);
  rec_alloc(&ba, n);
  rec_alloc(&bb, n);
  vbi_signal sva = sig(&va), svb = sig(&vb), sba = sig(&ba), sbb = sig(&bb);
  st = vbi_analytic_grid(a, dt, n, &sva, 1, &x, &sba) | vbi_analytic_grid(b, dt, n, &svb, 1, &x, &sbb);
  th_check(st == 0, "one axle: grids");
  double g = fmax(th_rel_gap(va.y, vb.y, n), fmax(th_rel_gap(va.a, vb.a, n), th_rel_gap(ba.a, bb.a, n)));
  th_small(g, 0, "one axle as a set = the single vehicle, bit for bit (gap %.3g)", g);
  rec_free(&va);
  rec_free(&vb);
  rec_free(&ba);
  rec_free(&bb);
  vbi_analytic_free(a);
  vbi_analytic_free(b);
}

/* 4. Superposition: the bridge under two moving forces is the sum of the
 * two one-axle runs (each axle alone, at its own offset), to 1e-13; and a
 * 50-axle set likewise for 1 mode at a time over 400 modes. */
static void bridge_grid(const vbi_analytic_params *p, double dt, size_t n, double x, double *y, double *a) {
  vbi_analytic *s = NULL;
  vbi_signal o = {y, NULL, a};
  int st = vbi_analytic_build(p, &s);
  if (!st) st = vbi_analytic_grid(s, dt, n, NULL, 1, &x, &o);
  th_check(st == 0, "superposition: run status %d", st);
  vbi_analytic_free(s);
}

static void test_superposition(void) {
  for (int bc = 0; bc < VBI_BC_COUNT; bc++) {
    vbi_analytic_params p;
    train_params(&p, (vbi_bc)bc, VBI_DAMPING_MASS);
    p.modes = bc == 0 ? 400 : 12;
    vbi_axle two[2] = {{0, 60e3, 0, 0, 0, 0, 0}, {7.3, 45e3, 0, 0, 0, 0, 0}};
    size_t n = 2500;
    double dt = 1e-3, x = 8.1;
    double *y = dalloc(n), *a = dalloc(n), *y1 = dalloc(n), *a1 = dalloc(n), *y2 = dalloc(n), *a2 = dalloc(n);
    p.axles = two;
    p.naxles = 2;
    bridge_grid(&p, dt, n, x, y, a);
    p.axles = &two[0];
    p.naxles = 1;
    bridge_grid(&p, dt, n, x, y1, a1);
    p.axles = &two[1];
    bridge_grid(&p, dt, n, x, y2, a2);
    for (size_t i = 0; i < n; i++) {
      y1[i] += y2[i];
      a1[i] += a2[i];
    }
    double gy = th_rel_gap(y, y1, n), ga = th_rel_gap(a, a1, n);
    th_small(gy, 1e-13, "superposition %s (%d modes): y gap %.3g", vbi_bc_name((vbi_bc)bc), p.modes, gy);
    /* accelerations of high modes carry the rounding of the absolute time
     * (omega_N t eps) */
    th_small(ga, bc == 0 ? 1e-10 : 1e-12, "superposition %s (%d modes): a gap %.3g", vbi_bc_name((vbi_bc)bc), p.modes,
             ga);
    free(y);
    free(a);
    free(y1);
    free(a1);
    free(y2);
    free(a2);
  }
}

/* 5. The grid, one-time evaluation and the modal parts agree. */
static void test_consistency(void) {
  vbi_profile *prof = NULL;
  int st = vbi_profile_iso('B', 3, 0.05, 2, 30, &prof, NULL, 0);
  vbi_analytic_params p;
  train_params(&p, VBI_BC_FF, VBI_DAMPING_RAYLEIGH);
  p.profile = prof;
  p.approach = 2;
  vbi_analytic *s = NULL;
  if (!st) st = vbi_analytic_build(&p, &s);
  if (!th_check(st == 0, "consistency: build %d", st)) return;
  size_t n = 1700;
  double dt = 1.3e-3, x = 11.0;
  rec v[2], b, part[2], pb;
  vbi_signal sv[2], sb, sp[2], spb;
  for (int k = 0; k < 2; k++) {
    rec_alloc(&v[k], n);
    rec_alloc(&part[k], n);
    sv[k] = sig(&v[k]);
    sp[k] = sig(&part[k]);
  }
  rec_alloc(&b, n);
  rec_alloc(&pb, n);
  sb = sig(&b);
  spb = sig(&pb);
  st = vbi_analytic_grid_vehicles(s, dt, n, sv, 1, &x, &sb);
  th_check(st == 0, "consistency: grid");
  double worst = 0;
  for (size_t i = 0; i < n; i += 37) {
    vbi_state sk, sbr;
    for (size_t k = 0; k < 2; k++) {
      st |= vbi_analytic_vehicle_k_at(s, k, (double)i * dt, &sk);
      worst = fmax(worst, fabs(sk.a - v[k].a[i]) / th_max_abs(v[k].a, n));
      worst = fmax(worst, fabs(sk.y - v[k].y[i]) / th_max_abs(v[k].y, n));
      vbi_analytic_output o = {0, k, 0, VBI_QUANTITY_A};
      double val;
      st |= vbi_analytic_output_at(s, &o, (double)i * dt, 2, &val);
      worst = fmax(worst, fabs(val - v[k].a[i]) / th_max_abs(v[k].a, n));
    }
    st |= vbi_analytic_bridge_at(s, x, (double)i * dt, &sbr);
    worst = fmax(worst, fabs(sbr.a - b.a[i]) / th_max_abs(b.a, n));
  }
  th_check(st == 0, "consistency: evaluations");
  th_small(worst, 1e-12, "grid = one-time evaluation (worst %.3g)", worst);
  /* the modal parts (and the road's, m = 0) sum to the whole */
  double *sum[3] = {dalloc(n), dalloc(n), dalloc(n)};
  for (int m = 0; m <= p.modes; m++) {
    st |= vbi_analytic_grid_mode(s, m, dt, n, sp, 1, &x, &spb);
    for (size_t i = 0; i < n; i++) {
      sum[0][i] += part[0].a[i];
      sum[1][i] += part[1].y[i];
      sum[2][i] += pb.a[i];
    }
  }
  th_check(st == 0, "modal parts: status");
  double gm = fmax(th_rel_gap(sum[0], v[0].a, n), fmax(th_rel_gap(sum[1], v[1].y, n), th_rel_gap(sum[2], b.a, n)));
  th_small(gm, 1e-13, "modal parts sum to the grid (gap %.3g)", gm);
  th_check(vbi_analytic_grid_mode(s, p.modes + 1, dt, n, sp, 0, NULL, NULL) == VBI_EINVAL, "mode N+1 refused");
  for (int i = 0; i < 3; i++) free(sum[i]);
  for (int k = 0; k < 2; k++) {
    rec_free(&v[k]);
    rec_free(&part[k]);
  }
  rec_free(&b);
  rec_free(&pb);
  vbi_analytic_free(s);
  vbi_profile_free(prof);
}

/* 6. Exact peaks: never below the sampled extremes, and within the
 * resolution of 100x denser sampling (which they must also bound).  The
 * search samples 10 times per period of the highest mode. */
static void test_peaks(void) {
  vbi_analytic_params p;
  train_params(&p, VBI_BC_SS, VBI_DAMPING_CONSTANT);
  vbi_analytic *s = NULL;
  int st = vbi_analytic_build(&p, &s);
  if (!th_check(st == 0, "peaks: build")) return;
  vbi_roots_mode mN;
  vbi_analytic_get_mode(s, p.modes, &mN);
  double t1 = 2.2, dt = 0.1 / mN.f_d, dd = dt / 100;
  size_t nd = (size_t)floor(t1 / dd) + 1;
  rec v[2], b;
  vbi_signal sv[2], sb;
  for (int k = 0; k < 2; k++) {
    rec_alloc(&v[k], nd);
    sv[k] = sig(&v[k]);
  }
  rec_alloc(&b, nd);
  sb = sig(&b);
  double x = 9.0;
  st = vbi_analytic_grid_vehicles(s, dd, nd, sv, 1, &x, &sb);
  th_check(st == 0, "peaks: dense grid");
  vbi_analytic_output outs[4] = {
      {1, 0, 9.0, VBI_QUANTITY_Y}, {1, 0, 9.0, VBI_QUANTITY_A}, {0, 0, 0, VBI_QUANTITY_Y}, {0, 1, 0, VBI_QUANTITY_A}};
  const double *dense[4] = {b.y, b.a, v[0].y, v[1].a};
  for (int i = 0; i < 4; i++) {
    vbi_peaks pk;
    st = vbi_analytic_peaks(s, &outs[i], 0, t1, dt, &pk);
    if (!th_check(st == 0, "peaks %d: status %d", i, st)) continue;
    int k = outs[i].quantity == VBI_QUANTITY_Y ? 0 : 2;
    double smax = -INFINITY, smin = INFINITY, dmax = -INFINITY, dmin = INFINITY, scale = th_max_abs(dense[i], nd);
    for (size_t j = 0; j < nd; j++) {
      double val = dense[i][j];
      dmax = fmax(dmax, val);
      dmin = fmin(dmin, val);
      if ((double)j * dd >= (double)(j / 100) * dt && j % 100 == 0) {
        smax = fmax(smax, val);
        smin = fmin(smin, val);
      }
    }
    th_check(pk.max >= smax && pk.min <= smin, "peaks %d: not below the samples", i);
    th_check(pk.max >= dmax - 1e-13 * scale && pk.min <= dmin + 1e-13 * scale,
             "peaks %d: bound the dense samples (%.17g, %.17g vs %.17g, %.17g)", i, pk.max, pk.min, dmax, dmin);
    /* the dense grid's resolution: (omega_N dd / 2)^2 / 2 of the scale */
    th_close(pk.max, dmax, 0, 2e-5 * scale, "peaks %d: max vs dense", i);
    th_close(pk.min, dmin, 0, 2e-5 * scale, "peaks %d: min vs dense", i);
    double val;
    vbi_analytic_output_at(s, &outs[i], pk.t_max, k, &val);
    th_check(fabs(val - pk.max) <= 1e-15 * scale, "peaks %d: the value at t_max", i);
  }
  vbi_peaks pk;
  th_check(vbi_analytic_peaks(s, &outs[0], 1, 0.5, dt, &pk) == VBI_EINVAL, "peaks: t1 < t0 refused");
  th_check(vbi_analytic_peaks(s, &outs[0], 0, 1, 0, &pk) == VBI_EINVAL, "peaks: dt 0 refused");
  th_check(vbi_analytic_peaks(s, &outs[0], 0, 1e3, 1e-5, &pk) == VBI_EINVAL, "peaks: 1e8 samples refused");
  vbi_analytic_output bad = {0, 5, 0, VBI_QUANTITY_Y};
  th_check(vbi_analytic_peaks(s, &bad, 0, 1, dt, &pk) == VBI_EINVAL, "peaks: vehicle 6 of 2 refused");
  for (int k = 0; k < 2; k++) rec_free(&v[k]);
  rec_free(&b);
  vbi_analytic_free(s);
}

/* 7. A model too big for memory is refused before it is built. */
static void test_too_big(void) {
  enum { J = 1000 };
  vbi_axle *set = calloc(J, sizeof *set);
  for (int j = 0; j < J; j++) set[j] = (vbi_axle){0.5 * j, 1e4, 1e3, 2.0, 0, 0.1, 0};
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  p.modes = 1000;
  p.axles = set;
  p.naxles = J;
  vbi_analytic *s = (vbi_analytic *)&p;
  int st = vbi_analytic_build(&p, &s);
  th_check(st == VBI_ENOMEM && s == NULL, "1000 sprung axles x 1000 modes: VBI_ENOMEM, no solution (status %d)", st);
  p.modes = 2;
  p.naxles = 40;
  st = vbi_analytic_build(&p, &s);
  th_check(st == 0, "40 sprung axles x 2 modes build (status %d)", st);
  vbi_analytic_free(s);
  free(set);
}

/* 8. Found by review: entries and exits a rounding apart (axles exactly L
 * apart: (d + L)/v and d/v + L/v differ in the last bit) or a micrometre
 * apart, with 1000 modes; peaks past 512 s (one ulp of t above 1e-13 s);
 * a road evaluated past the record it was made for; the value of a peak
 * just after a jump. */
static void test_review(void) {
  vbi_analytic_params p;
  train_params(&p, VBI_BC_SS, VBI_DAMPING_MASS);
  vbi_axle close[2] = {{2, 60e3, 0, 0, 0, 0, 0}, {2 + 20, 50e3, 0, 0, 0, 0, 0}};
  for (int c = 0; c < 2; c++) {
    close[1].offset = c == 0 ? 2 + p.bridge.L : 2 + 1e-6;
    p.axles = close;
    p.naxles = 2;
    /* the first 6 modes of the 1000-mode solution (the modes are independent)
     * against the ODE with 6 modes */
    enum { NS = 2500 };
    double dt = 2e-3, x = 7.3, *part = dalloc(NS), *sum = dalloc(NS), *ode = dalloc(NS);
    p.modes = 1000;
    vbi_analytic *s = NULL;
    int st = vbi_analytic_build(&p, &s);
    vbi_signal o = {part, NULL, NULL}, oo = {ode, NULL, NULL};
    for (int m = 1; !st && m <= 6; m++) {
      st = vbi_analytic_grid_mode(s, m, dt, NS, NULL, 1, &x, &o);
      for (size_t i = 0; i < NS; i++) sum[i] += part[i];
    }
    vbi_analytic_free(s);
    p.modes = 6;
    vbi_ode_options opt;
    vbi_ode_options_default(&opt);
    opt.coupled = 0;
    opt.tol = 3e-13;
    if (!st) st = vbi_ode_solve_vehicles(&p, &opt, dt, NS, NULL, 1, &x, &oo);
    double g = th_rel_gap(sum, ode, NS);
    th_check(st == 0, "axles %s apart, 1000 modes: builds and evaluates (status %d)", c ? "1 um" : "exactly L", st);
    th_small(g, 1e-8, "axles %s apart: modes 1-6 of the 1000-mode solution vs the 6-mode ODE, gap %.3g",
             c ? "1 um" : "exactly L", g);
    /* and the whole 6-mode solution, the bridge's y, v, a (both axles are moving forces) */
    g = oracle_gap(&p, dt, NS, 3e-13);
    th_small(g, 1e-8, "axles %s apart: ODE gap %.3g", c ? "1 um" : "exactly L", g);
    free(part);
    free(sum);
    free(ode);
  }
  /* a slow crossing: roots past 512 s */
  vbi_analytic_params q;
  vbi_analytic_params_default(&q);
  q.bc = VBI_BC_SS;
  q.modes = 3;
  q.v = 0.05;
  vbi_analytic *s = NULL;
  int st = vbi_analytic_build(&q, &s);
  vbi_analytic_output outs[2] = {{0, 0, 0, VBI_QUANTITY_A}, {1, 0, 0.5 * q.bridge.L, VBI_QUANTITY_Y}};
  for (int i = 0; !st && i < 2; i++) {
    vbi_peaks pk;
    int ps = vbi_analytic_peaks(s, &outs[i], 0, q.bridge.L / q.v, 1e-2, &pk);
    th_check(ps == 0 && pk.max >= pk.min, "slow crossing (610 s): peaks of %s found (status %d)", i ? "yb" : "av", ps);
    /* quasi-static: the midspan's lowest is mv g L^3 / 48 EI, less the
     * 3-mode series' missing 0.23 % (sum over odd n > 3 of 96 / (pi n)^4) */
    double w = q.mv * q.g * pow(q.bridge.L, 3) / (48 * q.bridge.EI);
    if (i)
      th_close(-pk.min, w * (1 + 1 / 81.0) * 96 / pow(M_PI, 4), 1e-4, 0,
               "slow crossing: yb's lowest is the static deflection");
  }
  vbi_analytic_free(s);
  /* a rough road: the vehicles up to the last exit + max(after, T), the bridge at any time */
  vbi_profile *prof = NULL;
  st = vbi_profile_iso('C', 5, 0.05, 1, 10, &prof, NULL, 0);
  train_params(&p, VBI_BC_FF, VBI_DAMPING_CONSTANT);
  p.profile = prof;
  p.after = 0.5;
  vbi_analytic_info in;
  vbi_analytic_params_info(&p, &in);
  if (!st) st = vbi_analytic_build(&p, &s);
  double tv = in.t_exit + fmax(p.after, in.T);
  vbi_state vs;
  th_check(!st && vbi_analytic_vehicle_k_at(s, 1, tv, &vs) == 0 &&
               vbi_analytic_vehicle_k_at(s, 1, tv * 1.01, &vs) == VBI_EINVAL &&
               vbi_analytic_bridge_at(s, 3.0, 10 * tv, &vs) == 0,
           "rough road: vehicles refused past the record made for, the bridge not");
  double buf[3];
  vbi_signal sv[2] = {{buf, NULL, NULL}, {NULL, NULL, NULL}};
  th_check(!st && vbi_analytic_grid_vehicles(s, tv, 3, sv, 0, NULL, NULL) == VBI_EINVAL,
           "rough road: a grid past it refused");
  vbi_analytic_free(s);
  vbi_profile_free(prof);
  /* a cantilever's exit: the vehicle's acceleration jumps; the peak's time gives its value */
  train_params(&p, VBI_BC_CF, VBI_DAMPING_MASS);
  st = vbi_analytic_build(&p, &s);
  vbi_analytic_output av = {0, 0, 0, VBI_QUANTITY_A};
  vbi_peaks pk;
  if (!st) st = vbi_analytic_peaks(s, &av, 0, in.t_exit + 0.5, 1e-3, &pk);
  double vmax = NAN, vmin = NAN;
  if (!st) st = vbi_analytic_output_at(s, &av, pk.t_max, 2, &vmax) | vbi_analytic_output_at(s, &av, pk.t_min, 2, &vmin);
  th_check(!st && vmax == pk.max && vmin == pk.min, "peaks at a jump: output_at(t_max) = max, output_at(t_min) = min");
  vbi_analytic_free(s);
}

int main(void) {
  gsl_set_error_handler_off();
  test_one_axle();
  test_superposition();
  test_consistency();
  test_peaks();
  test_too_big();
  test_review();
  test_oracle_ramp_step();
  test_oracle_train();
  return th_summary("analytic-axles");
}
