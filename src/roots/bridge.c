/* Natural frequencies and modal damping of a bridge. */
#include "vbi/roots.h"

#include <math.h>

static int positive_finite(double x) { return isfinite(x) && x > 0.0; }

int vbi_roots_bridge_check(const vbi_bridge *br) {
  if (!br) return VBI_EINVAL;
  if (!positive_finite(br->L) || !positive_finite(br->EI) ||
      !positive_finite(br->mbar))
    return VBI_EINVAL;
  if (!isfinite(br->xi_b) || br->xi_b < 0.0 || br->xi_b >= 1.0)
    return VBI_EINVAL;
  return VBI_SUCCESS;
}

int vbi_roots_bridge_modes(vbi_bc bc, const vbi_bridge *br, int N,
                           vbi_roots_mode *out) {
  int status = vbi_roots_bridge_check(br);
  if (status) return status;
  if (!out || N < 1) return VBI_EINVAL;
  /* omega_n = beta_n^2 sqrt(EI / mbar) / L^2 */
  double scale = sqrt(br->EI / br->mbar) / (br->L * br->L);
  double beta1 = 0.0;
  for (int n = 1; n <= N; n++) {
    vbi_roots_mode *m = &out[n - 1];
    status = vbi_roots_shape_init(bc, n, &m->shape);
    if (status) return status;
    double b = m->shape.beta;
    if (n == 1) beta1 = b;
    m->a = b / br->L;
    m->A = m->shape.norm * br->L;
    m->omega = b * b * scale;
    if (!isfinite(m->omega)) return VBI_ERANGE;
    m->f = m->omega / (2.0 * M_PI);
    /* xi_n = xi_1 omega_1 / omega_n (constant damping per length) */
    m->xi = br->xi_b * (beta1 / b) * (beta1 / b);
    m->omega_d = m->omega * sqrt(1.0 - m->xi * m->xi);
    m->f_d = m->omega_d / (2.0 * M_PI);
  }
  return VBI_SUCCESS;
}
