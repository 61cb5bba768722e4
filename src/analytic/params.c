/* Parameters of the closed form: defaults (paper baseline), validation with
 * a reason naming the field, the derived vehicle quantities, and the
 * fields a study may vary. */
#include <math.h>
#include <string.h>

#include "../common/internal.h"
#include "vbi/analytic.h"

VBI__ENUM_DEFINE(vbi_contact, vbi_contact, "contact model", VBI_CONTACT_MAP)
VBI__ENUM_DEFINE(vbi_quantity, vbi_quantity, "quantity", VBI_QUANTITY_MAP)
VBI__ENUM_DEFINE(vbi_field, vbi_field, "parameter", VBI_FIELD_MAP)

void vbi_analytic_params_default(vbi_analytic_params *p) {
  if (!p) return;
  memset(p, 0, sizeof *p);
  p->bc = VBI_BC_FF;
  p->modes = 10;
  p->bridge.L = 30.48;
  p->bridge.EI = 5.0695e10;
  p->bridge.mbar = 1.8779e3;
  p->bridge.xi_b = 0.01;
  p->mv = 2.2680e4;
  p->fv = 300.0;
  p->kv = 0.0;
  p->xi_v = 0.20;
  p->cv = 0.0;
  p->v = 8.94;
  p->g = 9.8;
  p->contact = VBI_CONTACT_PARTIAL;
}

/* Unchecked: the formulas only (params_why calls it on checked inputs). */
static void info_of(const vbi_analytic_params *p, vbi_analytic_info *in) {
  if (p->fv > 0) {
    in->omega_v = 2.0 * M_PI * p->fv;
    in->kv = p->mv * in->omega_v * in->omega_v;
  } else {
    in->kv = p->kv;
    in->omega_v = sqrt(p->kv / p->mv);
  }
  in->fv = in->omega_v / (2.0 * M_PI);
  if (p->cv > 0) {
    in->cv = p->cv;
    in->xi_v = p->cv / (2.0 * p->mv * in->omega_v);
  } else {
    in->xi_v = p->xi_v;
    in->cv = 2.0 * p->mv * in->omega_v * p->xi_v;
  }
  in->T = p->bridge.L / p->v;
}

int vbi_analytic_params_why(const vbi_analytic_params *p, char *buf, size_t size) {
  if (buf && size) buf[0] = '\0';
  if (!p) return vbi__why(buf, size, VBI_EINVAL, "params: none given");
  int st = vbi_roots_bridge_why(p->bc, &p->bridge, p->modes, buf, size);
  if (st) return st;
  static const struct {
    const char *name;
    size_t off;
  } pos[3] = {{"mv", offsetof(vbi_analytic_params, mv)},
              {"v", offsetof(vbi_analytic_params, v)},
              {"g", offsetof(vbi_analytic_params, g)}};
  for (int i = 0; i < 3; i++) {
    double x = *(const double *)((const char *)p + pos[i].off);
    if (!vbi__positive(x))
      return vbi__why(buf, size, VBI_EINVAL, "%s: must be a finite number > 0 (got %g)", pos[i].name, x);
  }
  if (!isfinite(p->fv) || p->fv < 0)
    return vbi__why(buf, size, VBI_EINVAL, "fv: must be a finite number > 0 (got %g)", p->fv);
  if (!isfinite(p->kv) || p->kv < 0)
    return vbi__why(buf, size, VBI_EINVAL, "kv: must be a finite number > 0 (got %g)", p->kv);
  if (p->fv > 0 && p->kv > 0) return vbi__why(buf, size, VBI_EINVAL, "fv and kv: give one, not both");
  if (!(p->fv > 0) && !(p->kv > 0))
    return vbi__why(buf, size, VBI_EINVAL, "fv and kv: one of them must be > 0 (both are 0)");
  if (!isfinite(p->cv) || p->cv < 0)
    return vbi__why(buf, size, VBI_EINVAL, "cv: must be a finite number >= 0 (got %g)", p->cv);
  if (!isfinite(p->xi_v) || p->xi_v < 0 || p->xi_v >= 1)
    return vbi__why(buf, size, VBI_EINVAL, "xi_v: must be in [0, 1) (got %g)", p->xi_v);
  if (p->xi_v != 0 && p->cv != 0) return vbi__why(buf, size, VBI_EINVAL, "xi_v and cv: give one, not both");
  if (!vbi__enum_valid(vbi_contact_enum(), (int)p->contact))
    return vbi__why(buf, size, VBI_EINVAL, "contact: unknown contact model (%d)", (int)p->contact);
  vbi_analytic_info in;
  info_of(p, &in);
  if (!vbi__positive(in.omega_v) || !vbi__positive(in.kv))
    return vbi__why(buf, size, VBI_EINVAL, "%s: gives a vehicle stiffness or frequency out of range",
                    p->fv > 0 ? "fv" : "kv");
  if (!isfinite(in.cv) || !(in.xi_v < 1))
    return vbi__why(buf, size, VBI_EINVAL, "cv: gives a vehicle damping ratio %g, not in [0, 1)", in.xi_v);
  if (!vbi__positive(in.T))
    return vbi__why(buf, size, VBI_EINVAL, "bridge.L and v: give a crossing time L/v out of range (%g s)", in.T);
  return VBI_SUCCESS;
}

int vbi_analytic_params_check(const vbi_analytic_params *p) {
  return vbi_analytic_params_why(p, NULL, 0);
}

int vbi_analytic_params_info(const vbi_analytic_params *p, vbi_analytic_info *in) {
  if (!p || !in) return VBI_EINVAL;
  info_of(p, in);
  return VBI_SUCCESS;
}

const char *vbi_field_path(vbi_field f) {
  switch (f) {
  case VBI_FIELD_XI_B: return "bridge.xi_b";
  case VBI_FIELD_L: return "bridge.L";
  case VBI_FIELD_EI: return "bridge.EI";
  case VBI_FIELD_MBAR: return "bridge.mbar";
  default: return vbi_field_name(f);
  }
}

int vbi_analytic_params_set(vbi_analytic_params *p, vbi_field f, double x) {
  if (!p) return VBI_EINVAL;
  switch (f) {
  case VBI_FIELD_V: p->v = x; break;
  case VBI_FIELD_MV: p->mv = x; break;
  case VBI_FIELD_FV: p->fv = x; p->kv = 0; break;
  case VBI_FIELD_KV: p->kv = x; p->fv = 0; break;
  case VBI_FIELD_XI_V: p->xi_v = x; p->cv = 0; break;
  case VBI_FIELD_CV: p->cv = x; p->xi_v = 0; break;
  case VBI_FIELD_XI_B: p->bridge.xi_b = x; break;
  case VBI_FIELD_L: p->bridge.L = x; break;
  case VBI_FIELD_EI: p->bridge.EI = x; break;
  case VBI_FIELD_MBAR: p->bridge.mbar = x; break;
  case VBI_FIELD_MODES:
    if (!(x >= 1 && x <= VBI_MODES_MAX) || x != floor(x)) return VBI_EINVAL;
    p->modes = (int)x;
    break;
  default: return VBI_EINVAL;
  }
  return VBI_SUCCESS;
}
