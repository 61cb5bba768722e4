/* Parameters of the closed form: defaults (paper baseline), validation with
 * a reason, and the derived vehicle quantities. */
#include "vbi/analytic.h"

#include <math.h>

void vbi_analytic_params_default(vbi_analytic_params *p) {
  if (!p) return;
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

static int pos(double x) { return isfinite(x) && x > 0.0; }

const char *vbi_analytic_params_why(const vbi_analytic_params *p) {
  if (!p) return "no parameters";
  if ((int)p->bc < 0 || (int)p->bc >= VBI_BC_COUNT) return "bc: unknown support";
  if (p->modes < 1 || p->modes > VBI_MODES_MAX) return "modes: must be in 1..1000";
  if (!pos(p->bridge.L)) return "L: must be a finite number > 0";
  if (!pos(p->bridge.EI)) return "EI: must be a finite number > 0";
  if (!pos(p->bridge.mbar)) return "mbar: must be a finite number > 0";
  if (!isfinite(p->bridge.xi_b) || p->bridge.xi_b < 0 || p->bridge.xi_b >= 1)
    return "xi-b: must be in [0, 1)";
  if (!pos(p->mv)) return "mv: must be a finite number > 0";
  if (!pos(p->v)) return "v: must be a finite number > 0";
  if (!pos(p->g)) return "g: must be a finite number > 0";
  if (!isfinite(p->fv) || !isfinite(p->kv) || p->fv < 0 || p->kv < 0)
    return "fv/kv: must be finite and > 0";
  if (p->fv > 0 && p->kv > 0) return "fv/kv: give fv or kv, not both";
  if (!(p->fv > 0) && !(p->kv > 0)) return "fv/kv: one of fv or kv must be > 0";
  if (!isfinite(p->xi_v) || !isfinite(p->cv) || p->cv < 0)
    return "xi-v/cv: must be finite and >= 0";
  if (p->xi_v != 0 && p->cv != 0) return "xi-v/cv: give xi-v or cv, not both";
  if (p->xi_v < 0 || p->xi_v >= 1) return "xi-v: must be in [0, 1)";
  if (p->contact != VBI_CONTACT_PARTIAL && p->contact != VBI_CONTACT_TOTAL)
    return "contact: must be partial or total";
  vbi_analytic_info info;
  vbi_analytic_params_info(p, &info);
  if (!(info.xi_v < 1)) return "cv: gives a vehicle damping ratio >= 1";
  if (!pos(info.omega_v)) return "fv/kv: vehicle frequency not finite";
  if (!pos(info.T)) return "L/v: crossing time not finite";
  return "";
}

int vbi_analytic_params_check(const vbi_analytic_params *p) {
  return *vbi_analytic_params_why(p) ? VBI_EINVAL : VBI_SUCCESS;
}

int vbi_analytic_params_info(const vbi_analytic_params *p, vbi_analytic_info *in) {
  if (!p || !in) return VBI_EINVAL;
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
  return VBI_SUCCESS;
}
