/* Tests of src/roots against independent evidence: published root digits,
 * boundary conditions, GSL quadrature of the norms, GSL numerical
 * derivatives, and the paper's Table 1 frequencies. */
#include "vbi/roots.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_deriv.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "harness.h"

static const vbi_bc all_bc[4] = {VBI_BC_SS, VBI_BC_FF, VBI_BC_FS, VBI_BC_CF};

/* Reference digits from an independent high-precision computation. */
static void test_reference_digits(void) {
  static const struct {
    vbi_bc bc;
    double beta[3];
  } ref[3] = {
      {VBI_BC_FF, {4.730040744862704026, 7.8532046240958375565, 10.995607838001670907}},
      {VBI_BC_FS, {3.9266023120479187782, 7.0685827456287320886, 10.210176122813030545}},
      {VBI_BC_CF, {1.8751040687119611664, 4.6940911329741745764, 7.8547574382376125649}},
  };
  for (int i = 0; i < 3; i++)
    for (int n = 1; n <= 3; n++) {
      double b = 0;
      int st = vbi_roots_beta(ref[i].bc, n, &b);
      th_check(st == 0, "beta %s n=%d status %d", vbi_bc_name(ref[i].bc), n, st);
      th_close(b, ref[i].beta[n - 1], 1e-15, 0, "beta %s n=%d vs reference", vbi_bc_name(ref[i].bc), n);
    }
  /* ss: the double nearest n pi, checked against n pi in double-double
   * (pi = M_PI + PI_LO); fma makes b - n M_PI exact. */
  const double PI_LO = 1.2246467991473532e-16;
  int bad = 0;
  for (int n = 1; n <= 1000; n++) {
    double b = 0;
    vbi_roots_beta(VBI_BC_SS, n, &b);
    double off = fma(-(double)n, M_PI, b) - n * PI_LO;
    if (!(fabs(off) <= 0.5 * (nextafter(b, INFINITY) - b) * (1 + 1e-6))) bad++;
  }
  th_check(bad == 0, "ss: beta_n is the double nearest n pi, n<=1000 (%d off)", bad);
}

/* The root is the double nearest the true root: f changes sign across it
 * (or vanishes at it).  |f(beta)| <= 1e-14 wherever a double can achieve it:
 * |f'| <= sqrt 2 at the roots, and the nearest double lies up to half an ulp
 * from the root, so for beta >= 64 (ulp 1.4e-14) the bound becomes
 * |f| <= ulp(beta), i.e. at most 0.7 ulp of beta from the true root. */
static void test_charfn_at_roots(void) {
  for (int i = 0; i < 4; i++) {
    vbi_bc bc = all_bc[i];
    int bad_sign = 0, bad_size = 0, bad_asym = 0;
    for (int n = 1; n <= 1000; n++) {
      double b, f, fm, fp, g;
      if (vbi_roots_beta(bc, n, &b)) {
        bad_sign++;
        continue;
      }
      vbi_roots_charfn(bc, b, &f);
      vbi_roots_charfn(bc, nextafter(b, -INFINITY), &fm);
      vbi_roots_charfn(bc, nextafter(b, INFINITY), &fp);
      if (!(f == 0.0 || fm * fp <= 0.0)) bad_sign++;
      double bound = b < 64.0 ? 1e-14 : nextafter(b, INFINITY) - b;
      if (!(fabs(f) <= bound)) bad_size++;
      vbi_roots_asymptote(bc, n, &g);
      /* Roots tend to the asymptote like e^{-beta}: by beta > 40 equal. */
      if (b > 40.0 && fabs(b - g) > 1e-15 * g) bad_asym++;
    }
    th_check(bad_sign == 0, "%s: %d roots n<=1000 not bracketed by neighbours", vbi_bc_name(bc), bad_sign);
    th_check(bad_size == 0, "%s: %d roots n<=1000 with |f| above bound", vbi_bc_name(bc), bad_size);
    th_check(bad_asym == 0, "%s: %d large roots differ from asymptote", vbi_bc_name(bc), bad_asym);
  }
  /* Root n is the n-th positive root: roots increase, one per bracket, and
   * the first lies below the first asymptote + pi/4. */
  for (int i = 1; i < 4; i++) {
    double prev = 0;
    int ok = 1;
    for (int n = 1; n <= 50; n++) {
      double b;
      vbi_roots_beta(all_bc[i], n, &b);
      if (n > 1 && !(b > prev + 2.0)) ok = 0;
      prev = b;
    }
    th_check(ok, "%s roots strictly increasing with spacing ~pi", vbi_bc_name(all_bc[i]));
  }
  double b;
  th_check(vbi_roots_beta(VBI_BC_FF, 0, &b) == VBI_EINVAL, "n=0 refused");
  th_check(vbi_roots_beta((vbi_bc)7, 1, &b) == VBI_EINVAL, "bad bc refused");
}

/* sigma and P against the textbook form at small n, where the naive
 * evaluation is still accurate. */
static void test_sigma_naive(void) {
  for (int i = 1; i < 4; i++)
    for (int n = 1; n <= 4; n++) {
      vbi_roots_shape sh;
      vbi_roots_shape_init(all_bc[i], n, &sh);
      double b = sh.beta, s;
      if (all_bc[i] == VBI_BC_CF) s = (cos(b) + cosh(b)) / (sin(b) + sinh(b));
      else s = (cos(b) - cosh(b)) / (sin(b) - sinh(b));
      th_close(sh.sigma, s, 1e-13, 0, "%s n=%d sigma vs naive", vbi_bc_name(all_bc[i]), n);
      /* Naive 1 - s carries an absolute error of a few 1e-16, which the
       * factor e^{b}/2 of P magnifies. */
      th_close(sh.one_minus_sigma, 1.0 - s, 0, 1e-15, "%s n=%d 1-sigma vs naive", vbi_bc_name(all_bc[i]), n);
      th_close(sh.P, 0.5 * (1.0 - s) * exp(b), 0, 1e-15 * exp(b), "%s n=%d P vs naive", vbi_bc_name(all_bc[i]), n);
      for (double u = 0; u <= 1.0; u += 0.125) {
        double L = 30.48, x = u * L, a = b / L, d[4];
        vbi_roots_phi(&sh, L, x, d);
        double naive = cos(a * x) - cosh(a * x) - s * (sin(a * x) - sinh(a * x));
        /* the naive form loses eps cosh(a x) to cancellation */
        th_close(d[0], naive, 0, 4e-16 * cosh(a * x) + 1e-15, "%s n=%d Phi(%.3f L) vs naive", vbi_bc_name(all_bc[i]), n,
                 u);
      }
    }
}

static double max_abs_phi(const vbi_roots_shape *sh, double L) {
  double m = 0;
  int K = 40 * sh->n + 400;
  for (int k = 0; k <= K; k++) {
    double v;
    vbi_roots_phi_deriv(sh, L, L * k / K, 0, &v);
    if (fabs(v) > m) m = fabs(v);
  }
  return m;
}

/* Which derivative orders vanish at x=0 and x=L. */
static void bc_orders(vbi_bc bc, int left[2], int right[2]) {
  switch (bc) {
  case VBI_BC_SS:
    left[0] = 0;
    left[1] = 2;
    right[0] = 0;
    right[1] = 2;
    break;
  case VBI_BC_FF:
    left[0] = 0;
    left[1] = 1;
    right[0] = 0;
    right[1] = 1;
    break;
  case VBI_BC_FS:
    left[0] = 0;
    left[1] = 1;
    right[0] = 0;
    right[1] = 2;
    break;
  default:
    left[0] = 0;
    left[1] = 1;
    right[0] = 2;
    right[1] = 3;
    break;
  }
}

static void test_boundary_conditions(void) {
  const double L = 30.48;
  for (int i = 0; i < 4; i++) {
    int left[2], right[2], bad = 0;
    double worst = 0;
    bc_orders(all_bc[i], left, right);
    for (int n = 1; n <= 200; n++) {
      vbi_roots_shape sh;
      vbi_roots_shape_init(all_bc[i], n, &sh);
      double a = sh.beta / L, mx = max_abs_phi(&sh, L);
      for (int j = 0; j < 2; j++) {
        double v0, vL;
        vbi_roots_phi_deriv(&sh, L, 0.0, left[j], &v0);
        vbi_roots_phi_deriv(&sh, L, L, right[j], &vL);
        double r0 = fabs(v0) / (pow(a, left[j]) * mx);
        double rL = fabs(vL) / (pow(a, right[j]) * mx);
        if (!(r0 <= 1e-10) || !(rL <= 1e-10)) bad++;
        if (r0 > worst) worst = r0;
        if (rL > worst) worst = rL;
      }
    }
    th_check(bad == 0, "%s: boundary conditions n<=200 (worst %.3g)", vbi_bc_name(all_bc[i]), worst);
  }
}

typedef struct {
  const vbi_roots_shape *m, *n;
  double L;
} pair_t;

static double phi_product(double x, void *p) {
  const pair_t *q = p;
  double u, w;
  vbi_roots_phi_deriv(q->m, q->L, x, 0, &u);
  vbi_roots_phi_deriv(q->n, q->L, x, 0, &w);
  return u * w;
}

static void test_orthogonality(void) {
  const double L = 30.48;
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(2000);
  for (int i = 0; i < 4; i++) {
    vbi_roots_shape sh[20];
    for (int n = 0; n < 20; n++) vbi_roots_shape_init(all_bc[i], n + 1, &sh[n]);
    int bad = 0;
    double worst = 0;
    for (int m = 0; m < 20; m++)
      for (int n = m; n < 20; n++) {
        pair_t p = {&sh[m], &sh[n], L};
        gsl_function F = {phi_product, &p};
        double r, err;
        int st = gsl_integration_qag(&F, 0, L, 1e-13 * L, 1e-13, 2000, GSL_INTEG_GAUSS61, ws, &r, &err);
        double An = sh[n].norm * L, expect = (m == n) ? An : 0.0;
        double rel = fabs(r - expect) / An;
        if (st || !(rel <= 1e-10)) bad++;
        if (rel > worst) worst = rel;
      }
    th_check(bad == 0, "%s: integral Phi_m Phi_n = A_n delta_mn, m,n<=20 (worst %.3g)", vbi_bc_name(all_bc[i]), worst);
  }
  gsl_integration_workspace_free(ws);
}

typedef struct {
  const vbi_roots_shape *sh;
  double L;
  int k;
} dparam_t;

static double phi_k(double x, void *p) {
  const dparam_t *q = p;
  double v;
  vbi_roots_phi_deriv(q->sh, q->L, x, q->k, &v);
  return v;
}

/* Each evaluated derivative against a GSL numerical derivative of the one
 * below it; the fourth from differentiating the third must equal a^4 Phi. */
static void test_derivatives(void) {
  const double L = 30.48;
  for (int i = 0; i < 4; i++)
    for (int n = 1; n <= 12; n++) {
      vbi_roots_shape sh;
      vbi_roots_shape_init(all_bc[i], n, &sh);
      double a = sh.beta / L, mx = max_abs_phi(&sh, L);
      int bad = 0;
      double worst = 0;
      for (int j = 1; j < 10; j++) {
        double x = L * j / 10.0 + 0.01;
        for (int k = 1; k <= 4; k++) {
          dparam_t p = {&sh, L, k - 1};
          gsl_function F = {phi_k, &p};
          double num, err, ana;
          gsl_deriv_central(&F, x, 0.05 / a, &num, &err);
          if (k < 4) vbi_roots_phi_deriv(&sh, L, x, k, &ana);
          else vbi_roots_phi_deriv(&sh, L, x, 0, &ana), ana *= pow(a, 4);
          double rel = fabs(num - ana) / (pow(a, k) * mx);
          if (!(rel <= 1e-8)) bad++;
          if (rel > worst) worst = rel;
        }
      }
      th_check(bad == 0, "%s n=%d: derivatives vs numerical, Phi''''=a^4 Phi (worst %.3g)", vbi_bc_name(all_bc[i]), n,
               worst);
    }
}

/* The paper's Table 1 (docs/formulation.md, section 0), to its printed rounding. */
static void test_table1(void) {
  const vbi_bridge br = {.L = 30.48, .EI = 5.0695e10, .mbar = 1.8779e3, .xi_b = 0.01};
  static const struct {
    vbi_bc bc;
    double f[5];
  } t1[3] = {
      {VBI_BC_FF, {19.91, 54.89, 107.62, 177.89, 265.74}},
      {VBI_BC_FS, {13.72, 44.47, 92.79, 158.68, 242.13}},
      {VBI_BC_CF, {3.13, 19.61, 54.92, 107.61, 177.89}},
  };
  for (int i = 0; i < 3; i++) {
    vbi_roots_mode m[5];
    int st = vbi_roots_bridge_modes(t1[i].bc, &br, 5, m);
    th_check(st == 0, "bridge modes %s", vbi_bc_name(t1[i].bc));
    for (int n = 0; n < 5; n++) {
      th_close(m[n].f, t1[i].f[n], 0, 0.005 + 1e-12, "Table 1 %s f_%d (Hz)", vbi_bc_name(t1[i].bc), n + 1);
      th_close(m[n].xi * m[n].omega, m[0].xi * m[0].omega, 1e-14, 0, "%s xi_n omega_n constant (n=%d)",
               vbi_bc_name(t1[i].bc), n + 1);
    }
    th_close(m[0].xi, 0.01, 1e-15, 0, "xi_1 = xi_b");
  }
  vbi_roots_mode m[1];
  vbi_bridge bad = br;
  bad.L = -1;
  th_check(vbi_roots_bridge_modes(VBI_BC_FF, &bad, 1, m) == VBI_EINVAL, "L<0 refused");
  bad = br;
  bad.xi_b = 1.0;
  th_check(vbi_roots_bridge_modes(VBI_BC_FF, &bad, 1, m) == VBI_EINVAL, "xi_b=1 refused");
  bad = br;
  bad.EI = NAN;
  th_check(vbi_roots_bridge_modes(VBI_BC_FF, &bad, 1, m) == VBI_EINVAL, "EI=NaN refused");
}

static void test_mode_1000(void) {
  const double L = 30.48;
  for (int i = 0; i < 4; i++) {
    vbi_roots_shape sh;
    int st = vbi_roots_shape_init(all_bc[i], 1000, &sh);
    th_check(st == 0, "%s n=1000 status", vbi_bc_name(all_bc[i]));
    th_check(isfinite(sh.sigma) && isfinite(sh.P) && isfinite(sh.Q) && isfinite(sh.one_minus_sigma),
             "%s n=1000 coefficients finite", vbi_bc_name(all_bc[i]));
    int finite = 1;
    for (int j = 0; j <= 1000; j++) {
      double d[4];
      vbi_roots_phi(&sh, L, L * j / 1000.0, d);
      for (int k = 0; k < 4; k++)
        if (!isfinite(d[k])) finite = 0;
      if (fabs(d[0]) > 2.5) finite = 0;
    }
    th_check(finite, "%s n=1000 Phi and derivatives finite and bounded", vbi_bc_name(all_bc[i]));
    double g;
    vbi_roots_asymptote(all_bc[i], 1000, &g);
    th_close(sh.beta, g, 1e-15, 0, "%s n=1000 root equals asymptote", vbi_bc_name(all_bc[i]));
    if (all_bc[i] != VBI_BC_SS) th_close(sh.sigma, 1.0, 1e-15, 0, "%s n=1000 sigma -> 1", vbi_bc_name(all_bc[i]));
  }
}

/* Bad arguments get a status, never a crash or a non-finite success. */
static void test_refusals(void) {
  th_check(vbi_roots_beta(VBI_BC_FF, 1, NULL) == VBI_EINVAL, "beta into NULL refused");
  vbi_roots_shape sh;
  vbi_roots_shape_init(VBI_BC_FF, 3, &sh);
  double v = 42, d[4] = {1, 2, 3, 4};
  th_check(vbi_roots_phi_deriv(&sh, 1.0, 0.5, 2147483647, &v) == VBI_ERANGE && v == 42,
           "derivative order INT_MAX with a > 1 (a^k overflows): ERANGE, nothing written");
  th_check(vbi_roots_phi_deriv(&sh, 30.48, 1.0, 2147483647, &v) == 0 && v == 0,
           "... with a < 1 it underflows to 0, a finite answer");
  v = 42;
  th_check(vbi_roots_phi_deriv(&sh, 30.48, 30.48e6, 0, &v) == VBI_ERANGE && v == 42,
           "x = 1e6 L (the continuation overflows): ERANGE");
  th_check(vbi_roots_phi(&sh, 30.48, 30.48e6, d) == VBI_ERANGE && d[0] == 1 && d[3] == 4, "phi: nothing half written");
  char why[200];
  vbi_bridge br = {.L = 30.48, .EI = 5.0695e10, .mbar = 1.8779e3, .xi_b = 0.01};
  th_check(vbi_roots_bridge_why(VBI_BC_FF, &br, 10, why, sizeof why) == 0 && why[0] == 0,
           "the baseline bridge is valid");
  br.xi_b = 1;
  th_check(vbi_roots_bridge_why(VBI_BC_FF, &br, 10, why, sizeof why) == VBI_EINVAL &&
               strncmp(why, "bridge.xi_b: ", 13) == 0,
           "the reason names the field (%s)", why);
  br.xi_b = 0.01;
  br.L = 1e-300;
  th_check(vbi_roots_bridge_why(VBI_BC_FF, &br, 10, why, sizeof why) == VBI_EINVAL && strstr(why, "bridge.L") &&
               strstr(why, "out of range"),
           "frequencies out of range are refused before any work (%s)", why);
  br.L = 30.48;
  vbi_roots_mode big[1];
  th_check(vbi_roots_bridge_modes(VBI_BC_FF, &br, VBI_MODES_MAX + 1, big) == VBI_EINVAL,
           "more than VBI_MODES_MAX modes refused, as vbi_roots_bridge_why does");
  th_check(vbi_roots_bridge_why((vbi_bc)9, &br, 10, why, sizeof why) == VBI_EINVAL && strncmp(why, "bc: ", 4) == 0 &&
               vbi_roots_bridge_why(VBI_BC_FF, &br, 1001, why, sizeof why) == VBI_EINVAL &&
               strncmp(why, "modes: ", 7) == 0,
           "bc and modes named");
}

/* The three damping laws: constant gives xi to every mode; Rayleigh meets
 * its two targets (solved here by Cramer's rule on the 2x2 system) and
 * follows alpha/(2w) + beta w/2 in between; refusals name the law. */
static void test_damping(void) {
  vbi_bridge br = {.L = 30.48, .EI = 5.0695e10, .mbar = 1.8779e3, .xi_b = 0.02, .damping = VBI_DAMPING_CONSTANT};
  vbi_roots_mode m[10];
  th_check(vbi_roots_bridge_modes(VBI_BC_FF, &br, 10, m) == 0, "constant damping");
  int same = 1;
  for (int n = 0; n < 10; n++) same &= m[n].xi == 0.02;
  th_check(same, "constant: xi_n = 0.02 for every mode");
  br.damping = VBI_DAMPING_RAYLEIGH;
  br.f1 = 19.914357653902275; /* ff mode 1 */
  br.xi1 = 0.02;
  br.f2 = 177.89395;
  br.xi2 = 0.03;
  double a, b;
  th_check(vbi_roots_rayleigh(&br, &a, &b) == 0 && a > 0 && b > 0, "rayleigh coefficients (alpha %g, beta %g)", a, b);
  double w1 = 2 * M_PI * br.f1, w2 = 2 * M_PI * br.f2;
  /* Cramer on [1/(2 w1), w1/2; 1/(2 w2), w2/2] [a; b] = [xi1; xi2] */
  double det = (1 / (2 * w1)) * (w2 / 2) - (w1 / 2) * (1 / (2 * w2));
  double ac = (br.xi1 * w2 / 2 - w1 / 2 * br.xi2) / det, bc = (1 / (2 * w1) * br.xi2 - br.xi1 / (2 * w2)) / det;
  th_close(a, ac, 1e-12, 0, "alpha by Cramer's rule");
  th_close(b, bc, 1e-12, 0, "beta by Cramer's rule");
  th_check(vbi_roots_bridge_modes(VBI_BC_FF, &br, 10, m) == 0, "rayleigh damping");
  th_close(m[0].xi, 0.02, 1e-9, 0, "rayleigh: mode 1 at its target f1");
  int bad = 0;
  for (int n = 0; n < 10; n++) bad += fabs(m[n].xi - (a / (2 * m[n].omega) + b * m[n].omega / 2)) > 1e-15;
  th_check(bad == 0, "rayleigh: xi_n = alpha/(2 w_n) + beta w_n/2");
  char why[300];
  br.xi2 = 0.001; /* falls faster than 1/w: beta < 0 */
  th_check(vbi_roots_bridge_why(VBI_BC_FF, &br, 10, why, sizeof why) == VBI_EINVAL && strstr(why, "bridge.rayleigh") &&
               strstr(why, "negative beta"),
           "targets giving beta < 0 refused (%s)", why);
  br.xi2 = 0.03;
  br.f2 = br.f1;
  th_check(vbi_roots_bridge_why(VBI_BC_FF, &br, 10, why, sizeof why) == VBI_EINVAL && strstr(why, "f1 != f2"),
           "equal frequencies refused (%s)", why);
  br.f2 = 177.89395;
  th_check(vbi_roots_bridge_why(VBI_BC_FF, &br, 1000, why, sizeof why) == VBI_EINVAL &&
               strstr(why, ">= 1 at mode 1000"),
           "a mode Rayleigh overdamps is refused, with its number (%s)", why);
  br.damping = (vbi_damping)7;
  th_check(vbi_roots_bridge_why(VBI_BC_FF, &br, 10, why, sizeof why) == VBI_EINVAL && strstr(why, "bridge.damping"),
           "an unknown law refused");
}

int main(void) {
  gsl_set_error_handler_off();
  test_refusals();
  test_damping();
  test_reference_digits();
  test_charfn_at_roots();
  test_sigma_naive();
  test_boundary_conditions();
  test_orthogonality();
  test_derivatives();
  test_table1();
  test_mode_1000();
  return th_summary("roots");
}
