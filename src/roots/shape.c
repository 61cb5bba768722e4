/* Mode shapes in the split form, without cancellation.
 *
 * With e = e^{-beta}, multiplying numerator and denominator of sigma and of
 * 1 - sigma by 2e keeps every quantity O(1) for any beta:
 *   ff, fs: den = 2 e sin b - 1 + e^2         (= 2e (sin b - sinh b))
 *           sigma = (2 e cos b - 1 - e^2) / den
 *           P = (sin b - cos b + e) / den,  1 - sigma = 2 e P
 *   cf:     den = 2 e sin b + 1 - e^2         (= 2e (sin b + sinh b))
 *           sigma = (2 e cos b + 1 + e^2) / den
 *           P = (sin b - cos b - e) / den,  1 - sigma = 2 e P
 */
#include "vbi/roots.h"

#include <math.h>

int vbi_roots_shape_init(vbi_bc bc, int n, vbi_roots_shape *sh) {
  if (!sh) return VBI_EINVAL;
  double b;
  int status = vbi_roots_beta(bc, n, &b);
  if (status) return status;
  sh->bc = bc;
  sh->n = n;
  sh->beta = b;
  if (bc == VBI_BC_SS) {
    sh->sigma = 0.0;
    sh->one_minus_sigma = 1.0;
    sh->P = 0.0;
    sh->Q = 0.0;
    sh->norm = 0.5;
    return VBI_SUCCESS;
  }
  double e = exp(-b), s = sin(b), c = cos(b);
  double den, num_sigma, num_P;
  if (bc == VBI_BC_CF) {
    den = 2.0 * e * s + 1.0 - e * e;
    num_sigma = 2.0 * e * c + 1.0 + e * e;
    num_P = s - c - e;
  } else {
    den = 2.0 * e * s - 1.0 + e * e;
    num_sigma = 2.0 * e * c - 1.0 - e * e;
    num_P = s - c + e;
  }
  sh->sigma = num_sigma / den;
  sh->P = num_P / den;
  sh->one_minus_sigma = 2.0 * e * sh->P;
  sh->Q = 0.5 * (1.0 + sh->sigma);
  sh->norm = 1.0;
  return VBI_SUCCESS;
}

/* cos and sin of theta + k pi/2 without adding k pi/2 to theta. */
static void quarter_turn(double theta, int k, double *ck, double *sk) {
  double c = cos(theta), s = sin(theta);
  switch (k & 3) {
  case 0:
    *ck = c;
    *sk = s;
    break;
  case 1:
    *ck = -s;
    *sk = c;
    break;
  case 2:
    *ck = -c;
    *sk = -s;
    break;
  default:
    *ck = s;
    *sk = -c;
    break;
  }
}

int vbi_roots_phi_deriv(const vbi_roots_shape *sh, double L, double x, int k, double *value) {
  if (!sh || !value || k < 0 || !(L > 0.0) || !isfinite(L) || !isfinite(x)) return VBI_EINVAL;
  double a = sh->beta / L, ck, sk;
  quarter_turn(a * x, k, &ck, &sk);
  double ak = pow(a, (double)k), v;
  if (sh->bc == VBI_BC_SS) {
    v = sk;
  } else {
    double sign = (k & 1) ? -1.0 : 1.0;
    v = ck - sh->sigma * sk - sh->P * exp(a * (x - L)) - sign * sh->Q * exp(-a * x);
  }
  v *= ak;
  if (!isfinite(v)) return VBI_ERANGE;
  *value = v;
  return VBI_SUCCESS;
}

int vbi_roots_phi(const vbi_roots_shape *sh, double L, double x, double d[4]) {
  if (!d) return VBI_EINVAL;
  double v[4];
  for (int k = 0; k < 4; k++) {
    int status = vbi_roots_phi_deriv(sh, L, x, k, &v[k]);
    if (status) return status;
  }
  for (int k = 0; k < 4; k++) d[k] = v[k];
  return VBI_SUCCESS;
}
