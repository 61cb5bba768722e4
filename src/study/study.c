/* One scenario end to end (see vbi/study.h). */
#include "vbi/study.h"

#include <math.h>
#include <stdlib.h>

#include "vbi/ode.h"

void vbi_study_config_default(vbi_study_config *c) {
  if (!c) return;
  c->dt = 1e-3;
  c->sensor = NAN;
  c->K = 5;
  c->window = VBI_WINDOW_HANN;
  c->pad = 4;
  c->detrend = VBI_DETREND_LINEAR;
  c->interp = VBI_INTERP_PARABOLIC;
  c->bridge_method = VBI_ID_PEAK;
  c->vehicle_method = VBI_ID_MIDPOINT;
}

void vbi_study_config_paper(vbi_study_config *c) {
  vbi_study_config_default(c);
  if (!c) return;
  c->window = VBI_WINDOW_RECT;
  c->pad = 1;
  c->detrend = VBI_DETREND_NONE;
  c->interp = VBI_INTERP_NONE;
  c->bridge_method = VBI_ID_TROUGH;
  c->vehicle_method = VBI_ID_TROUGH;
}

double vbi_study_paper_sensor(vbi_bc bc) {
  switch (bc) {
  case VBI_BC_FS: return 0.5;
  case VBI_BC_CF: return 0.25;
  default: return 0.45; /* ff; and ss, which the paper does not treat:
                           mid-span would miss the even modes */
  }
}

static int check(const vbi_analytic_params *p, const vbi_study_config *c) {
  if (!p || !c || !(c->dt > 0) || !isfinite(c->dt) || c->K < 1 || c->K > VBI_STUDY_MAX_K)
    return VBI_EINVAL;
  if (!isnan(c->sensor) && !(c->sensor >= 0 && c->sensor <= 1)) return VBI_EINVAL;
  return vbi_analytic_params_check(p);
}

int vbi_study_samples(const vbi_analytic_params *p, const vbi_study_config *c, size_t *n) {
  int st = check(p, c);
  if (st) return st;
  if (!n) return VBI_EINVAL;
  double T = p->bridge.L / p->v;
  /* t_k = k dt < T */
  double est = ceil(T / c->dt);
  if (!(est < 1e9)) return VBI_ENOMEM;
  size_t k = est > 1 ? (size_t)est : 1;
  while (k > 1 && (double)(k - 1) * c->dt >= T) k--;
  while ((double)k * c->dt < T) k++;
  *n = k;
  return VBI_SUCCESS;
}

int vbi_study_plan(const vbi_analytic_params *p, const vbi_study_config *c, vbi_fft_plan **plan) {
  size_t n;
  int st = vbi_study_samples(p, c, &n);
  if (st) return st;
  return vbi_fft_plan_create(n, c->pad, c->window, c->detrend, plan);
}

/* Spectra, identification and the scalar results of a scenario from its
 * sampled signals (av: vehicle, ab, yb: bridge at the sensor). */
static int analyse(const vbi_analytic_params *p, const vbi_study_config *c,
                   const vbi_fft_plan *plan, size_t n, double x, const double *av,
                   const double *ab, const double *yb, vbi_study_result *r) {
  vbi_roots_mode *m = malloc((size_t)c->K * sizeof *m);
  vbi_spectrum sb = {0}, sv = {0};
  int st = m ? VBI_SUCCESS : VBI_ENOMEM;
  if (!st) st = vbi_roots_bridge_modes(p->bc, &p->bridge, c->K, m);
  if (!st) st = vbi_fft_spectrum(plan, ab, c->dt, &sb);
  if (!st) st = vbi_fft_spectrum(plan, av, c->dt, &sv);
  vbi_id_options ob = {VBI_SIGNAL_BRIDGE, c->bridge_method, c->interp};
  vbi_id_options ov = {VBI_SIGNAL_VEHICLE, c->vehicle_method, c->interp};
  if (!st) st = vbi_fft_identify(&sb, m, c->K, p->v, &ob, r->bridge);
  if (!st) st = vbi_fft_identify(&sv, m, c->K, p->v, &ov, r->vehicle);
  vbi_spectrum_free(&sb);
  vbi_spectrum_free(&sv);
  free(m);
  if (st) return st;
  r->K = c->K;
  r->samples = n;
  r->sensor_x = x;
  r->max_av = r->max_yb = 0;
  r->max_err_bridge_pct = r->max_err_vehicle_pct = 0;
  for (size_t k = 0; k < n; k++) {
    r->max_av = fmax(r->max_av, fabs(av[k]));
    r->max_yb = fmax(r->max_yb, fabs(yb[k]));
  }
  r->max_av_over_g = r->max_av / p->g;
  for (int k = 0; k < c->K; k++) {
    /* a mode not found counts as an infinite error */
    r->max_err_bridge_pct = fmax(r->max_err_bridge_pct, r->bridge[k].found ? fabs(r->bridge[k].err_pct) : INFINITY);
    r->max_err_vehicle_pct = fmax(r->max_err_vehicle_pct, r->vehicle[k].found ? fabs(r->vehicle[k].err_pct) : INFINITY);
  }
  double a1 = r->vehicle[0].amplitude, aK = r->vehicle[c->K - 1].amplitude;
  r->psd_drop_pct = (r->vehicle[0].found && r->vehicle[c->K - 1].found && a1 > 0)
                        ? 100.0 * (aK / a1) * (aK / a1) : NAN;
  return VBI_SUCCESS;
}

/* The plan to use: the caller's (checked against the record) or a new one. */
static int use_plan(const vbi_study_config *c, size_t n, const vbi_fft_plan **plan,
                    vbi_fft_plan **own) {
  *own = NULL;
  if (!*plan) {
    int st = vbi_fft_plan_create(n, c->pad, c->window, c->detrend, own);
    if (st) return st;
    *plan = *own;
  }
  if (vbi_fft_plan_samples(*plan) != n || vbi_fft_plan_nfft(*plan) != n * (size_t)c->pad) {
    vbi_fft_plan_free(*own);
    *own = NULL;
    return VBI_EINVAL;
  }
  return VBI_SUCCESS;
}

double vbi_study_sensor(const vbi_analytic_params *p, const vbi_study_config *c) {
  return isnan(c->sensor) ? vbi_study_paper_sensor(p->bc) : c->sensor;
}

int vbi_study_run(const vbi_analytic_params *p, const vbi_study_config *c,
                  const vbi_fft_plan *plan, vbi_study_result *r) {
  size_t n;
  int st = vbi_study_samples(p, c, &n);
  if (st) return st;
  if (!r) return VBI_EINVAL;
  vbi_fft_plan *own;
  if ((st = use_plan(c, n, &plan, &own))) return st;
  double *buf = malloc(3 * n * sizeof *buf), x = vbi_study_sensor(p, c) * p->bridge.L;
  vbi_analytic *s = NULL;
  if (!buf) st = VBI_ENOMEM;
  double *av = buf, *ab = buf + n, *yb = buf + 2 * n;
  vbi_signal veh = {NULL, NULL, av}, br = {yb, NULL, ab};
  if (!st) st = vbi_analytic_build(p, &s);
  if (!st) st = vbi_analytic_grid(s, c->dt, n, &veh, 1, &x, &br);
  if (!st) st = analyse(p, c, plan, n, x, av, ab, yb, r);
  vbi_analytic_free(s);
  vbi_fft_plan_free(own);
  free(buf);
  return st;
}

static double rel_diff(const double *a, const double *b, size_t n) {
  double m = 0, d = 0;
  for (size_t k = 0; k < n; k++) {
    m = fmax(m, fabs(a[k]));
    d = fmax(d, fabs(a[k] - b[k]));
  }
  return m > 0 ? d / m : d;
}

int vbi_study_decoupling(const vbi_analytic_params *p, const vbi_study_config *c,
                         const vbi_fft_plan *plan, double tol, vbi_study_decoupling_report *rep) {
  size_t n;
  int st = vbi_study_samples(p, c, &n);
  if (st) return st;
  if (!rep || !(tol > 0)) return VBI_EINVAL;
  vbi_fft_plan *own;
  if ((st = use_plan(c, n, &plan, &own))) return st;
  double *e = malloc(8 * n * sizeof *e), x = vbi_study_sensor(p, c) * p->bridge.L;
  vbi_analytic *s = NULL;
  if (!e) st = VBI_ENOMEM;
  /* exact (decoupled) in e[0..3n), coupled in e[4n..): yv av yb ab */
  vbi_signal ev = {e, NULL, e + n}, eb = {e + 2 * n, NULL, e + 3 * n};
  vbi_signal cv = {e + 4 * n, NULL, e + 5 * n}, cb = {e + 6 * n, NULL, e + 7 * n};
  vbi_ode_options o = {tol, 1, NULL, NULL};
  if (!st) st = vbi_analytic_build(p, &s);
  if (!st) st = vbi_analytic_grid(s, c->dt, n, &ev, 1, &x, &eb);
  if (!st) st = vbi_ode_solve(p, &o, c->dt, n, &cv, 1, &x, &cb);
  if (!st) st = analyse(p, c, plan, n, x, e + n, e + 3 * n, e + 2 * n, &rep->decoupled);
  if (!st) st = analyse(p, c, plan, n, x, e + 5 * n, e + 7 * n, e + 6 * n, &rep->coupled);
  if (!st) {
    rep->d_yv = rel_diff(e, e + 4 * n, n);
    rep->d_av = rel_diff(e + n, e + 5 * n, n);
    rep->d_yb = rel_diff(e + 2 * n, e + 6 * n, n);
    rep->d_ab = rel_diff(e + 3 * n, e + 7 * n, n);
    rep->df_bridge_pct = rep->df_vehicle_pct = NAN;
    rep->lost_bridge = rep->lost_vehicle = 0;
    for (int k = 0; k < c->K; k++)
      for (int w = 0; w < 2; w++) {
        const vbi_id_result *a = w ? &rep->decoupled.vehicle[k] : &rep->decoupled.bridge[k];
        const vbi_id_result *b = w ? &rep->coupled.vehicle[k] : &rep->coupled.bridge[k];
        double *df = w ? &rep->df_vehicle_pct : &rep->df_bridge_pct;
        if (a->found && !b->found) ++*(w ? &rep->lost_vehicle : &rep->lost_bridge);
        if (a->found && b->found) {
          double d = fabs(100 * (b->f_id - a->f_id) / a->f_id);
          *df = isnan(*df) ? d : fmax(*df, d);
        }
      }
  }
  vbi_analytic_free(s);
  vbi_fft_plan_free(own);
  free(e);
  return st;
}
