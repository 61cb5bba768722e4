/* Natural frequencies and modal damping of a bridge. */
#include <float.h>
#include <math.h>

#include "../common/internal.h"
#include "vbi/roots.h"

int vbi_roots_bridge_check(const vbi_bridge *br) {
  if (!br) return VBI_EINVAL;
  if (!vbi__positive(br->L) || !vbi__positive(br->EI) || !vbi__positive(br->mbar))
    return VBI_EINVAL;
  if (!isfinite(br->xi_b) || br->xi_b < 0.0 || br->xi_b >= 1.0) return VBI_EINVAL;
  return VBI_SUCCESS;
}

int vbi_roots_bridge_why(vbi_bc bc, const vbi_bridge *br, int N, char *buf, size_t size) {
  if (buf && size) buf[0] = '\0';
  if (!br) return vbi__why(buf, size, VBI_EINVAL, "bridge: no parameters");
  if (!vbi__enum_valid(vbi_bc_enum(), (int)bc))
    return vbi__why(buf, size, VBI_EINVAL, "bc: unknown support (%d)", (int)bc);
  if (N < 1 || N > VBI_MODES_MAX)
    return vbi__why(buf, size, VBI_EINVAL, "modes: must be in 1..%d (got %d)", VBI_MODES_MAX, N);
  static const struct {
    const char *name;
    size_t off;
  } pos[3] = {{"L", offsetof(vbi_bridge, L)},
              {"EI", offsetof(vbi_bridge, EI)},
              {"mbar", offsetof(vbi_bridge, mbar)}};
  for (int i = 0; i < 3; i++) {
    double x = *(const double *)((const char *)br + pos[i].off);
    if (!vbi__positive(x))
      return vbi__why(buf, size, VBI_EINVAL, "bridge.%s: must be a finite number > 0 (got %g)",
                      pos[i].name, x);
  }
  if (!isfinite(br->xi_b) || br->xi_b < 0.0 || br->xi_b >= 1.0)
    return vbi__why(buf, size, VBI_EINVAL, "bridge.xi_b: must be in [0, 1) (got %g)", br->xi_b);
  /* omega_n = beta_n^2 sqrt(EI / mbar) / L^2 with beta_n within pi/4 of
   * its asymptote: bound every frequency without solving for the roots. */
  double lo, hi, scale = sqrt(br->EI / br->mbar) / br->L / br->L;
  vbi_roots_asymptote(bc, 1, &lo);
  vbi_roots_asymptote(bc, N, &hi);
  lo -= M_PI_4;
  hi += M_PI_4;
  double w1 = lo * lo * scale, wN = hi * hi * scale;
  if (!(w1 >= DBL_MIN * 1e10) || !(wN <= DBL_MAX / 1e10))
    return vbi__why(buf, size, VBI_EINVAL,
                    "bridge.L, bridge.EI, bridge.mbar: give frequencies out of range "
                    "(sqrt(EI/mbar)/L^2 = %g rad/s)", scale);
  return VBI_SUCCESS;
}

int vbi_roots_bridge_modes(vbi_bc bc, const vbi_bridge *br, int N, vbi_roots_mode *out) {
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
    if (!isfinite(m->omega) || !isfinite(m->a) || !(m->omega > 0)) return VBI_ERANGE;
    m->f = m->omega / (2.0 * M_PI);
    /* xi_n = xi_1 omega_1 / omega_n (constant damping per length) */
    m->xi = br->xi_b * (beta1 / b) * (beta1 / b);
    m->omega_d = m->omega * sqrt(1.0 - m->xi * m->xi);
    m->f_d = m->omega_d / (2.0 * M_PI);
  }
  return VBI_SUCCESS;
}
