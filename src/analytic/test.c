/* Tests of the closed form against evidence it did not produce: the same
 * equations integrated by GSL odeiv2 (rk8pd), textbook static deflections,
 * the textbook moving-force solution, and modal convergence. */
#include "vbi/analytic.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "harness.h"
#include "vbi/ode.h"

static const vbi_bc all_bc[4] = {VBI_BC_SS, VBI_BC_FF, VBI_BC_FS, VBI_BC_CF};

/* The oracle's rounding floor is ~5e-9 of a signal's max at this tolerance
 * (it converges onto the closed form as tol shrinks: 1e-12 -> 1e-7,
 * 1e-13 -> 1e-8, 3e-15 -> 5e-9). */
#define ORACLE_TOL 3e-15
#define AGREE 1e-8

/* 12 arrays: vehicle y v a, then y v a at two bridge points. */
typedef struct {
  double *d[9];
  vbi_signal veh, br[2];
} record_t;

static void rec_alloc(record_t *r, size_t n) {
  for (int i = 0; i < 9; i++) r->d[i] = calloc(n, sizeof(double));
  r->veh = (vbi_signal){r->d[0], r->d[1], r->d[2]};
  r->br[0] = (vbi_signal){r->d[3], r->d[4], r->d[5]};
  r->br[1] = (vbi_signal){r->d[6], r->d[7], r->d[8]};
}

static void rec_free(record_t *r) {
  for (int i = 0; i < 9; i++) free(r->d[i]);
}

/* Closed form vs ODE oracle for vehicle (y, a) and two bridge points (y, a),
 * over n samples of dt. */
static void against_oracle(const char *label, const vbi_analytic_params *p, double dt, size_t n,
                           const double xfrac[2]) {
  record_t A, B;
  rec_alloc(&A, n);
  rec_alloc(&B, n);
  double x[2] = {xfrac[0] * p->bridge.L, xfrac[1] * p->bridge.L};
  vbi_analytic *s = NULL;
  int st = vbi_analytic_build(p, &s);
  th_check(st == 0, "%s: build status %d", label, st);
  if (st) goto out;
  st = vbi_analytic_grid(s, dt, n, &A.veh, 2, x, A.br);
  th_check(st == 0, "%s: grid status %d", label, st);
  vbi_ode_options o = {.tol = ORACLE_TOL, .coupled = 0, .z = NULL, .zdot = NULL};
  st = vbi_ode_solve(p, &o, dt, n, &B.veh, 2, x, B.br);
  th_check(st == 0, "%s: ode status %d", label, st);
  static const char *names[9] = {"yv", "vv", "av", "yb@1", "vb@1", "ab@1", "yb@2", "vb@2", "ab@2"};
  static const int which[6] = {0, 2, 3, 5, 6, 8};
  for (int w = 0; w < 6; w++) {
    int i = which[w];
    double m = th_max_abs(B.d[i], n);
    th_small(th_max_diff(A.d[i], B.d[i], n) / m, AGREE, "%s: %s closed form vs ODE (rel. to max %.3g)", label, names[i],
             m);
  }
out:
  vbi_analytic_free(s);
  rec_free(&A);
  rec_free(&B);
}

static void test_oracle_baseline(void) {
  for (int i = 0; i < 4; i++)
    for (int damped = 1; damped >= 0; damped--) {
      vbi_analytic_params p;
      vbi_analytic_params_default(&p);
      p.bc = all_bc[i];
      if (!damped) p.bridge.xi_b = p.xi_v = 0;
      char label[64];
      snprintf(label, sizeof label, "%s %s N=10", vbi_bc_name(p.bc), damped ? "damped" : "undamped");
      const double xf[2] = {0.45, 0.25};
      /* the full crossing plus 0.2 s of free vibration after it */
      against_oracle(label, &p, 1e-3, 3610, xf);
    }
  /* N = 30: the stiffest modes make the oracle slow; 0.6 s of record. */
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  p.modes = 30;
  const double xf[2] = {0.45, 0.5};
  against_oracle("ff damped N=30", &p, 1e-3, 600, xf);
  p.bc = VBI_BC_CF;
  p.contact = VBI_CONTACT_TOTAL;
  p.modes = 10;
  against_oracle("cf damped total-derivative contact", &p, 1e-3, 3500, xf);
}

/* Random parameter sets (fixed seed): every support and contact model,
 * speeds 1-101 m/s, vehicles 1-501 Hz, damping up to 0.9 / 0.3. */
static void test_random_cases(void) {
  unsigned seed = 20261213;
  for (int c = 0; c < 16; c++) {
    vbi_analytic_params p;
    vbi_analytic_params_default(&p);
#define RND() ((seed = seed * 1103515245u + 12345u), ((seed >> 8) & 0xffffff) / 16777216.0)
    p.bc = all_bc[(int)(4 * RND())];
    p.modes = 1 + (int)(5 * RND());
    p.v = 1 + 100 * RND();
    p.fv = 1 + 500 * RND();
    p.xi_v = 0.9 * RND();
    p.bridge.xi_b = 0.3 * RND();
    p.contact = RND() < 0.5 ? VBI_CONTACT_PARTIAL : VBI_CONTACT_TOTAL;
#undef RND
    vbi_analytic_info in;
    vbi_analytic_params_info(&p, &in);
    double dt = fmin(1e-3, in.T / 2000);
    char label[96];
    snprintf(label, sizeof label, "random %d (%s, N %d, v %.1f, fv %.0f, xi_v %.2f, xi_b %.2f)", c, vbi_bc_name(p.bc),
             p.modes, p.v, p.fv, p.xi_v, p.bridge.xi_b);
    const double xf[2] = {0.37, 0.81};
    against_oracle(label, &p, dt, (size_t)(in.T / dt) + 100, xf);
  }
}

static int count_confluent(const vbi_analytic *s) {
  size_t n = 0;
  vbi_analytic_vehicle_terms(s, NULL, 0, &n);
  vbi_term *t = malloc(n * sizeof *t);
  vbi_analytic_vehicle_terms(s, t, n, &n);
  int c = 0;
  for (size_t i = 0; i < n; i++) c += t[i].confluent;
  free(t);
  return c;
}

/* Resonances: the closed form must stay exact where the partial fractions
 * would divide by (nearly) zero. */
static void test_resonance(void) {
  const double xf[2] = {0.5, 0.3};
  for (int i = 0; i < 2; i++) {
    /* undamped bridge at the critical speed a_1 v = omega_1 */
    vbi_analytic_params p;
    vbi_analytic_params_default(&p);
    p.bc = i ? VBI_BC_FF : VBI_BC_SS;
    p.bridge.xi_b = 0;
    p.modes = 3;
    vbi_roots_mode m;
    vbi_roots_bridge_modes(p.bc, &p.bridge, 1, &m);
    p.v = m.omega / m.a;
    vbi_analytic *s;
    vbi_analytic_build(&p, &s);
    vbi_analytic_info info;
    vbi_analytic_get_info(s, &info);
    th_check(count_confluent(s) > 0, "%s critical speed: confluent terms used", vbi_bc_name(p.bc));
    vbi_analytic_free(s);
    char label[64];
    snprintf(label, sizeof label, "%s undamped at critical speed", vbi_bc_name(p.bc));
    size_t n = (size_t)(info.T / 1e-5) + 200;
    against_oracle(label, &p, 1e-5, n, xf);
    /* and just off it: partial fractions nearly cancel there */
    p.v *= 1.0 + 1e-7;
    snprintf(label, sizeof label, "%s undamped 1e-7 off critical speed", vbi_bc_name(p.bc));
    against_oracle(label, &p, 1e-5, n, xf);
  }
  /* a vehicle pole equal to a bridge+driving exponent: r_v = r_1 + i a_1 v */
  {
    vbi_analytic_params p;
    vbi_analytic_params_default(&p);
    p.modes = 4;
    vbi_roots_mode m;
    vbi_roots_bridge_modes(p.bc, &p.bridge, 1, &m);
    double sr = m.xi * m.omega, si = m.omega_d + m.a * p.v;
    double wv = hypot(sr, si);
    p.fv = wv / (2 * M_PI);
    p.xi_v = sr / wv;
    vbi_analytic *s;
    vbi_analytic_build(&p, &s);
    th_check(count_confluent(s) > 0, "vehicle pole = r_1 + i a v: confluent terms used");
    vbi_analytic_free(s);
    against_oracle("ff vehicle pole at bridge+driving", &p, 1e-3, 3410, xf);
  }
  /* undamped vehicle tuned to twice the driving frequency of mode 1 */
  {
    vbi_analytic_params p;
    vbi_analytic_params_default(&p);
    p.modes = 4;
    p.xi_v = 0;
    vbi_roots_mode m;
    vbi_roots_bridge_modes(p.bc, &p.bridge, 1, &m);
    p.fv = 2 * m.a * p.v / (2 * M_PI);
    vbi_analytic *s;
    vbi_analytic_build(&p, &s);
    th_check(count_confluent(s) > 0, "vehicle at 2 a v: confluent terms used");
    vbi_analytic_free(s);
    against_oracle("ff undamped vehicle at 2 a_1 v", &p, 1e-3, 3410, xf);
  }
}

/* Textbook deflection under a point load P at a (b = L - a), positive down. */
static double static_deflection(vbi_bc bc, double P, double a, double L, double EI) {
  double b = L - a;
  switch (bc) {
  case VBI_BC_SS: return P * a * a * b * b / (3 * EI * L);
  case VBI_BC_FF: return P * pow(a, 3) * pow(b, 3) / (3 * EI * pow(L, 3));
  case VBI_BC_FS: return P * pow(a, 3) * b * b * (3 * L + b) / (12 * EI * pow(L, 3));
  default: return P * pow(a, 3) / (3 * EI);
  }
}

static void test_static_limit(void) {
  for (int i = 0; i < 4; i++) {
    vbi_analytic_params p;
    vbi_analytic_params_default(&p);
    p.bc = all_bc[i];
    p.modes = 60;
    p.v = 0.05; /* T = 610 s: transients have long decayed */
    vbi_analytic *s;
    int st = vbi_analytic_build(&p, &s);
    th_check(st == 0, "%s static: build", vbi_bc_name(p.bc));
    if (st) continue;
    vbi_analytic_info info;
    vbi_analytic_get_info(s, &info);
    double P = p.mv * p.g;
    for (double u = 0.3; u < 0.95; u += 0.2) {
      double t = u * info.T, x = p.v * t;
      vbi_state b;
      vbi_analytic_bridge_at(s, x, t, &b);
      double ref = -static_deflection(p.bc, P, x, p.bridge.L, p.bridge.EI);
      th_close(b.y, ref, 1e-4, 0, "%s: slow crossing = static deflection at %.1f L", vbi_bc_name(p.bc), u);
    }
    vbi_analytic_free(s);

    /* modal sum of static flexibilities, N = 1000 */
    vbi_roots_mode *m = malloc(1000 * sizeof *m);
    vbi_roots_bridge_modes(p.bc, &p.bridge, 1000, m);
    for (double u = 0.25; u < 1.0; u += 0.25) {
      double a = u * p.bridge.L, sum = 0;
      for (int n = 999; n >= 0; n--) {
        double phi;
        vbi_roots_phi_deriv(&m[n].shape, p.bridge.L, a, 0, &phi);
        sum += phi * phi / (p.bridge.mbar * m[n].A * m[n].omega * m[n].omega);
      }
      th_close(P * sum, static_deflection(p.bc, P, a, p.bridge.L, p.bridge.EI), 1e-8, 0,
               "%s: modal static flexibility sum (N=1000) at %.2f L", vbi_bc_name(p.bc), u);
    }
    free(m);
  }
}

/* ss, one mode, undamped: the textbook moving constant force
 *   y = -(2 P L^3 / (pi^4 EI)) [sin Wt - alpha sin w t] / (1 - alpha^2) sin(pi x / L),
 *   W = pi v / L, alpha = W / w. */
static void test_moving_force_ss(void) {
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  p.bc = VBI_BC_SS;
  p.modes = 1;
  p.bridge.xi_b = 0;
  p.v = 40.0;
  vbi_analytic *s;
  vbi_analytic_build(&p, &s);
  double L = p.bridge.L, EI = p.bridge.EI, P = p.mv * p.g;
  double w = M_PI * M_PI * sqrt(EI / p.bridge.mbar) / (L * L), W = M_PI * p.v / L, al = W / w;
  double amp = 2 * P * pow(L, 3) / (pow(M_PI, 4) * EI) / (1 - al * al);
  double worst = 0;
  for (int k = 0; k <= 200; k++) {
    double t = (L / p.v) * k / 200.0, x = 0.37 * L;
    vbi_state b;
    vbi_analytic_bridge_at(s, x, t, &b);
    double ref = -amp * (sin(W * t) - al * sin(w * t)) * sin(M_PI * x / L);
    worst = fmax(worst, fabs(b.y - ref) / amp);
  }
  th_small(worst, 1e-12, "ss single mode vs textbook moving force (rel. to amplitude)");
  vbi_analytic_free(s);
}

static void test_linearity_and_convergence(void) {
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  size_t n = 3410;
  record_t A, B;
  rec_alloc(&A, n);
  rec_alloc(&B, n);
  double x[2] = {0.45 * p.bridge.L, 0.8 * p.bridge.L};
  vbi_analytic *s1, *s2;
  vbi_analytic_build(&p, &s1);
  p.mv *= 2.5;
  vbi_analytic_build(&p, &s2);
  vbi_analytic_grid(s1, 1e-3, n, &A.veh, 2, x, A.br);
  vbi_analytic_grid(s2, 1e-3, n, &B.veh, 2, x, B.br);
  /* Exact up to rounding: accelerations are sums whose terms are ~1e3
   * times the result (the vehicle's homogeneous terms), so 1e-11 there. */
  for (int i = 0; i < 9; i++) {
    for (size_t k = 0; k < n; k++) A.d[i][k] *= 2.5;
    th_small(th_max_diff(A.d[i], B.d[i], n) / th_max_abs(B.d[i], n), (i % 3 == 2) ? 1e-11 : 1e-13,
             "response scales exactly with mv (signal %d)", i);
  }
  vbi_analytic_free(s1);
  vbi_analytic_free(s2);

  /* N = 100, 200 vs N = 400: displacements converge like the static
   * flexibility tail under the load, sum_{n>N} beta_n^-4 ~ N^-3 (about
   * 2e-7 of the max at N = 200), so doubling N cuts the gap ~8x. */
  vbi_analytic *s3;
  record_t C;
  rec_alloc(&C, n);
  vbi_analytic_params_default(&p);
  p.modes = 100;
  vbi_analytic_build(&p, &s3);
  p.modes = 200;
  vbi_analytic_build(&p, &s1);
  p.modes = 400;
  vbi_analytic_build(&p, &s2);
  vbi_analytic_grid(s3, 1e-3, n, &C.veh, 2, x, C.br);
  vbi_analytic_grid(s1, 1e-3, n, &A.veh, 2, x, A.br);
  vbi_analytic_grid(s2, 1e-3, n, &B.veh, 2, x, B.br);
  for (int i = 0; i <= 3; i += 3) {
    double d200 = th_max_diff(A.d[i], B.d[i], n) / th_max_abs(B.d[i], n);
    double d100 = th_max_diff(C.d[i], B.d[i], n) / th_max_abs(B.d[i], n);
    th_small(d200, 1e-6, "%s: N=200 vs N=400 (rel. to max)", i ? "yb" : "yv");
    th_check(d200 < d100 / 4, "%s: N=200 gap %.3g < 1/4 of N=100 gap %.3g (N^-3 convergence)", i ? "yb" : "yv", d200,
             d100);
  }
  vbi_analytic_free(s1);
  vbi_analytic_free(s2);
  vbi_analytic_free(s3);
  rec_free(&C);

  /* N = 1000, every bc: builds and evaluates to finite values */
  for (int i = 0; i < 4; i++) {
    vbi_analytic_params_default(&p);
    p.bc = all_bc[i];
    p.modes = 1000;
    int st = vbi_analytic_build(&p, &s1);
    th_check(st == 0, "%s N=1000 build (status %d)", vbi_bc_name(p.bc), st);
    if (st) continue;
    st = vbi_analytic_grid(s1, 1e-3, n, &A.veh, 2, x, A.br);
    int finite = (st == 0);
    for (int j = 0; j < 9; j++)
      for (size_t k = 0; k < n; k++) finite &= isfinite(A.d[j][k]);
    th_check(finite, "%s N=1000 grid finite (status %d)", vbi_bc_name(p.bc), st);
    vbi_analytic_free(s1);
  }
  rec_free(&A);
  rec_free(&B);
}

/* Outputs past the double range are refused, not written as inf: here by
 * the build's bound on the terms (no public parameters get past it to the
 * grid's own check of every sample, which stays as a guard). */
static void test_grid_overflow(void) {
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  enum { n = 3410 };
  static double buf[9 * n];
  vbi_signal veh = {buf, buf + n, buf + 2 * n},
             br[2] = {{buf + 3 * n, buf + 4 * n, buf + 5 * n}, {buf + 6 * n, buf + 7 * n, buf + 8 * n}};
  double x[2] = {0.45 * p.bridge.L, 0.5 * p.bridge.L};
  for (int big = 0; big < 2; big++) {
    p.g = big ? 1.7e308 : 1e300;
    vbi_analytic *s = NULL;
    int st = vbi_analytic_build(&p, &s);
    if (!st) st = vbi_analytic_grid(s, 1e-3, n, &veh, 2, x, br);
    int finite = 1;
    for (size_t k = 0; k < 9 * (size_t)n; k++) finite &= isfinite(buf[k]) != 0;
    if (big) th_check(st == VBI_ERANGE, "g = 1.7e308: VBI_ERANGE, no inf written (status %d)", st);
    else th_check(st == 0 && finite, "g = 1e300: every output finite (status %d)", st);
    vbi_analytic_free(s);
  }
}

/* The fast grid path equals direct evaluation and the single-time calls. */
static void test_grid_paths(void) {
  for (int i = 0; i < 4; i++) {
    vbi_analytic_params p;
    vbi_analytic_params_default(&p);
    p.bc = all_bc[i];
    size_t n = 3900;
    record_t A, B;
    rec_alloc(&A, n);
    rec_alloc(&B, n);
    double x[2] = {0.45 * p.bridge.L, p.bridge.L};
    vbi_analytic *s;
    vbi_analytic_build(&p, &s);
    vbi_analytic_grid(s, 1e-3, n, &A.veh, 2, x, A.br);
    vbi_analytic_grid_direct(s, 1e-3, n, &B.veh, 2, x, B.br);
    double worst = 0;
    for (int j = 0; j < 9; j++) {
      double m = th_max_abs(B.d[j], n);
      if (m > 0) worst = fmax(worst, th_max_diff(A.d[j], B.d[j], n) / m);
    }
    th_small(worst, 1e-12, "%s: recurrence grid vs direct", vbi_bc_name(p.bc));
    int ok = 1;
    for (size_t k = 0; k < n; k += 97) {
      vbi_state v, b;
      vbi_analytic_vehicle_at(s, k * 1e-3, &v);
      vbi_analytic_bridge_at(s, x[0], k * 1e-3, &b);
      ok &= fabs(v.y - B.d[0][k]) <= 1e-12 * th_max_abs(B.d[0], n);
      ok &= fabs(v.a - B.d[2][k]) <= 1e-12 * th_max_abs(B.d[2], n);
      ok &= fabs(b.a - B.d[5][k]) <= 1e-12 * th_max_abs(B.d[5], n);
    }
    th_check(ok, "%s: single-time evaluation equals the grid", vbi_bc_name(p.bc));
    /* continuity of displacement and velocity at exit */
    vbi_analytic_info info;
    vbi_analytic_get_info(s, &info);
    vbi_state v0, v1, b0, b1;
    vbi_analytic_vehicle_at(s, info.T, &v0);
    vbi_analytic_vehicle_at(s, nextafter(info.T, 10), &v1);
    vbi_analytic_bridge_at(s, x[0], info.T, &b0);
    vbi_analytic_bridge_at(s, x[0], nextafter(info.T, 10), &b1);
    /* One ulp after T the state has moved by (rate) x ulp: for cf the
     * vehicle's base drops to rigid ground and its acceleration jumps to
     * ~1e5 m/s^2.  Tolerances are relative to the record's scale. */
    double e = nextafter(info.T, 10) - info.T;
    double sy = th_max_abs(B.d[0], n), sv = th_max_abs(B.d[1], n);
    double by = th_max_abs(B.d[3], n), bv = th_max_abs(B.d[4], n);
    th_close(v1.y, v0.y + v0.v * e, 0, 1e-12 * sy, "%s: vehicle y continuous at exit", vbi_bc_name(p.bc));
    th_close(v1.v, v0.v + v1.a * e, 0, 1e-12 * sv, "%s: vehicle v continuous at exit", vbi_bc_name(p.bc));
    th_close(b1.y, b0.y + b0.v * e, 0, 1e-12 * by, "%s: bridge y continuous at exit", vbi_bc_name(p.bc));
    th_close(b1.v, b0.v + b1.a * e, 0, 1e-12 * bv, "%s: bridge v continuous at exit", vbi_bc_name(p.bc));
    vbi_analytic_free(s);
    rec_free(&A);
    rec_free(&B);
  }
}

/* Frequency content: every category of the paper appears, each at the
 * frequency its physics gives (from src/roots, not from the series).  At
 * 40 modes the merge sorts over 256 terms (its heap path). */
static void test_terms(int modes) {
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  p.modes = modes;
  vbi_analytic *s;
  vbi_analytic_build(&p, &s);
  size_t n = 0;
  vbi_analytic_vehicle_terms(s, NULL, 0, &n);
  vbi_term *t = malloc(n * sizeof *t);
  vbi_analytic_vehicle_terms(s, t, n, &n);
  int seen[7] = {0}, bad = 0;
  vbi_analytic_info info;
  vbi_analytic_get_info(s, &info);
  for (size_t i = 0; i < n; i++) {
    seen[t[i].category]++;
    double f = t[i].freq_hz, expect = -1;
    if (t[i].category == VBI_TERM_VEHICLE) {
      expect = info.fv * sqrt(1 - info.xi_v * info.xi_v);
    } else if (t[i].mode >= 1) {
      vbi_roots_mode m;
      vbi_analytic_get_mode(s, t[i].mode, &m);
      double dv = m.a * p.v / (2 * M_PI);
      switch (t[i].category) {
      case VBI_TERM_BRIDGE: expect = m.f_d; break;
      case VBI_TERM_BRIDGE_PLUS: expect = m.f_d + dv; break;
      case VBI_TERM_BRIDGE_MINUS: expect = fabs(m.f_d - dv); break;
      case VBI_TERM_DRIVING: expect = dv; break;
      case VBI_TERM_TWICE_DRIVING: expect = 2 * dv; break;
      default: expect = 0; break;
      }
    } else {
      expect = 0; /* merged across modes: only the constant */
    }
    if (!(fabs(f - expect) <= 1e-9 * (1 + expect))) bad++;
    if (!(t[i].amp_y >= 0) || !isfinite(t[i].amp_a)) bad++;
  }
  th_check(bad == 0, "%d modes: every term at the frequency of its category (%d bad of %zu)", modes, bad, n);
  for (int c = 0; c < 7; c++)
    th_check(seen[c] > 0, "%d modes: category %s present", modes, vbi_term_category_name((vbi_term_category)c));
  th_check(seen[VBI_TERM_VEHICLE] == 1, "%d modes: one vehicle term", modes);
  th_check(seen[VBI_TERM_BRIDGE] == 2 * p.modes, "%d modes: two bridge terms (growth -xi w +- a v) per mode", modes);
  th_check(seen[VBI_TERM_BRIDGE_PLUS] == p.modes && seen[VBI_TERM_BRIDGE_MINUS] == p.modes,
           "%d modes: one bridge+-driving pair per mode", modes);
  free(t);
  vbi_analytic_free(s);
}

static void test_params(void) {
  vbi_analytic_params p, q;
  vbi_analytic_params_default(&p);
  th_check(vbi_analytic_params_check(&p) == 0, "baseline valid");
  vbi_analytic_info in;
  vbi_analytic_params_info(&p, &in);
  th_close(in.kv, 8.0582e10, 1e-4, 0, "baseline kv matches the paper's 8.0582e10 N/m");
  th_close(in.T, 30.48 / 8.94, 1e-15, 0, "T = L / v");
#define BAD(field, value, what)                                                              \
  q = p;                                                                                     \
  q.field = value;                                                                           \
  th_check(vbi_analytic_params_check(&q) == VBI_EINVAL, "refused: " what);                   \
  {                                                                                          \
    vbi_analytic *s = (vbi_analytic *)&q;                                                    \
    th_check(vbi_analytic_build(&q, &s) == VBI_EINVAL && s == NULL, "build refused: " what); \
  }
  BAD(bridge.L, 0, "L = 0");
  BAD(bridge.EI, -1, "EI < 0");
  BAD(bridge.mbar, INFINITY, "mbar infinite");
  BAD(bridge.xi_b, 1.0, "xi_b = 1");
  BAD(mv, NAN, "mv NaN");
  BAD(v, 0, "v = 0");
  BAD(xi_v, -0.1, "xi_v < 0");
  BAD(kv, 1e6, "both fv and kv");
  BAD(cv, 1e3, "both xi_v and cv");
  BAD(modes, 1001, "modes > 1000");
  BAD(modes, 0, "modes = 0");
  BAD(fv, 0, "neither fv nor kv");
  q = p;
  q.xi_v = 0;
  q.cv = 1e12;
  th_check(vbi_analytic_params_check(&q) == VBI_EINVAL, "refused: cv giving xi_v >= 1");
  q = p;
  q.fv = 0;
  q.kv = 8.0582e10;
  q.xi_v = 0;
  q.cv = 2 * q.mv * sqrt(q.kv / q.mv) * 0.2;
  vbi_analytic_params_info(&q, &in);
  th_close(in.xi_v, 0.2, 1e-14, 0, "xi_v derived from cv");
  th_close(in.fv, 300, 1e-4, 0, "fv derived from kv");
  /* every refusal names its C field */
  static const struct {
    const char *field;
    int which;
    double value;
  } named[] = {{"bridge.L: ", 0, -1},           {"bridge.xi_b: ", 1, 1}, {"mv: ", 2, 0},          {"v: ", 3, NAN},
               {"fv and kv: give one", 4, 1e9}, {"xi_v: ", 5, 1.5},      {"fv: gives", 6, 1e300}, {"modes: ", 7, 0}};
  for (size_t i = 0; i < sizeof named / sizeof named[0]; i++) {
    q = p;
    switch (named[i].which) {
    case 0: q.bridge.L = named[i].value; break;
    case 1: q.bridge.xi_b = named[i].value; break;
    case 2: q.mv = named[i].value; break;
    case 3: q.v = named[i].value; break;
    case 4: q.kv = named[i].value; break;
    case 5: q.xi_v = named[i].value; break;
    case 6: q.fv = named[i].value; break;
    default: q.modes = (int)named[i].value; break;
    }
    char why[200] = "x";
    int st = vbi_analytic_params_why(&q, why, sizeof why);
    th_check(st == VBI_EINVAL && strncmp(why, named[i].field, strlen(named[i].field)) == 0,
             "the refusal names '%s' (%s)", named[i].field, why);
  }
  char why[200] = "x";
  th_check(vbi_analytic_params_why(&p, why, sizeof why) == 0 && why[0] == 0, "valid: an empty reason");
  /* the fields a study varies */
  q = p;
  th_check(vbi_analytic_params_set(&q, VBI_FIELD_KV, 1e9) == 0 && q.kv == 1e9 && q.fv == 0, "setting kv clears fv");
  th_check(vbi_analytic_params_set(&q, VBI_FIELD_CV, 10) == 0 && q.cv == 10 && q.xi_v == 0, "setting cv clears xi_v");
  th_check(vbi_analytic_params_set(&q, VBI_FIELD_MODES, 2.5) == VBI_EINVAL && q.modes == p.modes &&
               vbi_analytic_params_set(&q, VBI_FIELD_MODES, 7) == 0 && q.modes == 7,
           "modes must be an integer");
  th_check(vbi_analytic_params_set(&q, (vbi_field)99, 1) == VBI_EINVAL, "an unknown field");
  th_check(strcmp(vbi_field_path(VBI_FIELD_XI_B), "bridge.xi_b") == 0 &&
               strcmp(vbi_field_name(VBI_FIELD_XI_B), "xi_b") == 0,
           "a field's name and its path");
}

int main(void) {
  gsl_set_error_handler_off();
  test_params();
  test_terms(10);
  test_terms(40);
  test_grid_paths();
  test_grid_overflow();
  test_moving_force_ss();
  test_static_limit();
  test_linearity_and_convergence();
  test_resonance();
  test_random_cases();
  test_oracle_baseline();
  return th_summary("analytic");
}
