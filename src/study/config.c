/* Study configurations: the two readings, validation, the sensor. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "../common/internal.h"
#include "vbi/study.h"

VBI__ENUM_DEFINE(vbi_reading, vbi_reading, "reading", VBI_READING_MAP)
VBI__ENUM_DEFINE(vbi_solver, vbi_solver, "solver", VBI_SOLVER_MAP)

int vbi_study_config_reading(vbi_study_config *c, vbi_reading r) {
  if (!c) return VBI_EINVAL;
  switch (r) {
  case VBI_READING_REFINED:
    c->window = VBI_WINDOW_HANN;
    c->pad = 4;
    c->detrend = VBI_DETREND_LINEAR;
    c->interp = VBI_INTERP_PARABOLIC;
    c->bridge_method = VBI_ID_PEAK;
    c->vehicle_method = VBI_ID_MIDPOINT;
    return VBI_SUCCESS;
  case VBI_READING_PAPER:
    c->window = VBI_WINDOW_RECT;
    c->pad = 1;
    c->detrend = VBI_DETREND_NONE;
    c->interp = VBI_INTERP_NONE;
    c->bridge_method = VBI_ID_TROUGH;
    c->vehicle_method = VBI_ID_TROUGH;
    return VBI_SUCCESS;
  default: return VBI_EINVAL;
  }
}

void vbi_study_config_default(vbi_study_config *c) {
  if (!c) return;
  memset(c, 0, sizeof *c);
  c->dt = 1e-3;
  c->sensor = NAN;
  c->K = 5;
  vbi_study_config_reading(c, VBI_READING_REFINED);
}

void vbi_study_config_paper(vbi_study_config *c) {
  vbi_study_config_default(c);
  vbi_study_config_reading(c, VBI_READING_PAPER);
}

int vbi_study_config_why(const vbi_study_config *c, char *buf, size_t size) {
  if (buf && size) buf[0] = '\0';
  if (!c) return vbi__why(buf, size, VBI_EINVAL, "config: none given");
  if (!isfinite(c->dt) || !(c->dt >= DBL_MIN))
    return vbi__why(buf, size, VBI_EINVAL, "dt: must be a finite number > 0 (got %g)", c->dt);
  if (!isnan(c->sensor) && !(c->sensor >= 0 && c->sensor <= 1))
    return vbi__why(buf, size, VBI_EINVAL, "sensor: must be in [0, 1] (fraction of L; got %g)", c->sensor);
  if (c->K < 1 || c->K > VBI_STUDY_MAX_K)
    return vbi__why(buf, size, VBI_EINVAL, "K: must be in 1..%d (got %d)", VBI_STUDY_MAX_K, c->K);
  if (c->pad < 1 || c->pad > VBI_FFT_MAX_PAD)
    return vbi__why(buf, size, VBI_EINVAL, "pad: must be in 1..%d (got %d)", VBI_FFT_MAX_PAD, c->pad);
  static const struct {
    const char *name;
    const vbi_enum *(*e)(void);
    size_t off;
  } enums[5] = {
      {"window", vbi_fft_window_enum, offsetof(vbi_study_config, window)},
      {"detrend", vbi_fft_detrend_enum, offsetof(vbi_study_config, detrend)},
      {"interp", vbi_fft_interp_enum, offsetof(vbi_study_config, interp)},
      {"bridge_method", vbi_fft_method_enum, offsetof(vbi_study_config, bridge_method)},
      {"vehicle_method", vbi_fft_method_enum, offsetof(vbi_study_config, vehicle_method)},
  };
  for (int i = 0; i < 5; i++) {
    int v;
    memcpy(&v, (const char *)c + enums[i].off, sizeof v);
    if (!vbi__enum_valid(enums[i].e(), v))
      return vbi__why(buf, size, VBI_EINVAL, "%s: not a %s (%d)", enums[i].name, enums[i].e()->what, v);
  }
  return VBI_SUCCESS;
}

double vbi_study_sensor(const vbi_analytic_params *p, const vbi_study_config *c) {
  if (!p || !c) return NAN;
  return isnan(c->sensor) ? vbi_paper_sensor(p->bc) : c->sensor;
}

int vbi_study_paper_case(const vbi_paper_case *c, vbi_analytic_params *p) {
  if (!c || !p) return VBI_EINVAL;
  vbi_analytic_params_default(p);
  p->bc = c->bc;
  if (!isnan(c->fv)) vbi_analytic_params_set(p, VBI_FIELD_FV, c->fv);
  if (!isnan(c->v)) p->v = c->v;
  if (!isnan(c->mv_frac)) p->mv = c->mv_frac * p->bridge.mbar * p->bridge.L;
  if (!isnan(c->xi_v)) vbi_analytic_params_set(p, VBI_FIELD_XI_V, c->xi_v);
  if (!isnan(c->xi_b)) p->bridge.xi_b = c->xi_b;
  return VBI_SUCCESS;
}
