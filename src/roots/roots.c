/* Characteristic roots of the four beam supports.
 *
 * Each characteristic equation is solved in a bounded form (|f| <= 2 for all
 * real beta): the raw forms contain cosh beta and overflow past beta ~ 710.
 * Root n is bracketed in [guess - pi/4, guess + pi/4] around the asymptote,
 * found with GSL Brent, polished by Newton and finally the double with the
 * smallest |f| among the result and its two neighbours is kept, so the
 * returned root is the double nearest the true root up to evaluation error.
 */
#include "vbi/roots.h"

#include <float.h>
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

int vbi_roots_charfn(vbi_bc bc, double b, double *f) {
  if (!f || !isfinite(b)) return VBI_EINVAL;
  switch (bc) {
  case VBI_BC_SS: *f = sin(b); break;
  case VBI_BC_FF: *f = cos(b) - 1.0 / cosh(b); break;
  case VBI_BC_FS: *f = sin(b) - cos(b) * tanh(b); break;
  case VBI_BC_CF: *f = cos(b) + 1.0 / cosh(b); break;
  default: return VBI_EINVAL;
  }
  return VBI_SUCCESS;
}

int vbi_roots_charfn_deriv(vbi_bc bc, double b, double *df) {
  if (!df || !isfinite(b)) return VBI_EINVAL;
  double sech = 1.0 / cosh(b);
  switch (bc) {
  case VBI_BC_SS: *df = cos(b); break;
  case VBI_BC_FF: *df = -sin(b) + tanh(b) * sech; break;
  case VBI_BC_FS: *df = cos(b) + sin(b) * tanh(b) - cos(b) * sech * sech; break;
  case VBI_BC_CF: *df = -sin(b) - tanh(b) * sech; break;
  default: return VBI_EINVAL;
  }
  return VBI_SUCCESS;
}

int vbi_roots_asymptote(vbi_bc bc, int n, double *beta) {
  if (!beta || n < 1) return VBI_EINVAL;
  switch (bc) {
  case VBI_BC_SS: *beta = n * M_PI; break;
  case VBI_BC_FF: *beta = (2.0 * n + 1.0) * M_PI_2; break;
  case VBI_BC_FS: *beta = (4.0 * n + 1.0) * M_PI_4; break;
  case VBI_BC_CF: *beta = (2.0 * n - 1.0) * M_PI_2; break;
  default: return VBI_EINVAL;
  }
  return VBI_SUCCESS;
}

static double charfn_gsl(double b, void *params) {
  double f = 0.0;
  vbi_roots_charfn(*(const vbi_bc *)params, b, &f);
  return f;
}

static double absf(vbi_bc bc, double b) {
  double f = 0.0;
  vbi_roots_charfn(bc, b, &f);
  return fabs(f);
}

int vbi_roots_beta(vbi_bc bc, int n, double *beta) {
  if (!beta) return VBI_EINVAL;
  double guess;
  int status = vbi_roots_asymptote(bc, n, &guess);
  if (status) return status;
  double b;
  if (bc == VBI_BC_SS) { /* n pi is exact; only the rounding of n*M_PI is left */
    b = guess;
    goto nearest;
  }
  double lo = guess - M_PI_4, hi = guess + M_PI_4;
  double flo = charfn_gsl(lo, &bc), fhi = charfn_gsl(hi, &bc);
  if (!(flo * fhi < 0.0)) return VBI_ENOCONV; /* cannot happen for n >= 1 */

  gsl_function F = {charfn_gsl, &bc};
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s) return VBI_ENOMEM;
  if (gsl_root_fsolver_set(s, &F, lo, hi) != GSL_SUCCESS) {
    gsl_root_fsolver_free(s);
    return VBI_ENOCONV;
  }
  int it = 0, gs = GSL_CONTINUE;
  while (gs == GSL_CONTINUE && it++ < 200) {
    if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS) break;
    gs = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0.0, 2.0 * DBL_EPSILON);
  }
  b = gsl_root_fsolver_root(s);
  lo = gsl_root_fsolver_x_lower(s);
  hi = gsl_root_fsolver_x_upper(s);
  gsl_root_fsolver_free(s);
  if (gs != GSL_SUCCESS) return VBI_ENOCONV;

  /* Newton polish; |f'| ~ 1 near every root, so each step is safe. */
  for (int k = 0; k < 4; k++) {
    double f, df;
    vbi_roots_charfn(bc, b, &f);
    vbi_roots_charfn_deriv(bc, b, &df);
    if (f == 0.0 || df == 0.0) break;
    double nb = b - f / df;
    if (!(nb >= lo - 1e-8 && nb <= hi + 1e-8) || nb == b) break;
    b = nb;
  }
nearest:
  /* Keep the best of b and its neighbours. */
  for (int k = 0; k < 4; k++) {
    double bm = nextafter(b, -INFINITY), bp = nextafter(b, INFINITY);
    double fb = absf(bc, b), fm = absf(bc, bm), fp = absf(bc, bp);
    if (fm < fb && fm <= fp) b = bm;
    else if (fp < fb) b = bp;
    else break;
  }
  *beta = b;
  return VBI_SUCCESS;
}
