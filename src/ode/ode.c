/* GSL odeiv2 integration of the VBI equations (see vbi/ode.h).
 *
 * State on the bridge: z_n, z_n' (n = 1..N), w = y_v - u, w', where
 * u(t) = sum Phi_n(vt) z_n is the bridge under the wheel.  With
 *   a_v = -2 xi_v w_v (w' + [partial] sum v Phi_n'(vt) z_n) - w_v^2 w,
 *   z_n'' = -2 xi_n w_n z_n' - w_n^2 z_n - mv (g + [coupled] a_v) Phi_n(vt) / (mbar A_n),
 *   w'' = a_v - u'',  u'' = sum v^2 Phi_n'' z_n + 2 v Phi_n' z_n' + Phi_n z_n''.
 * After T: z_n free, and the vehicle in plain coordinates on rigid ground.
 */
#include "vbi/ode.h"

#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "../common/internal.h"

typedef struct {
  const vbi_analytic_params *p;
  vbi_analytic_info info;
  const vbi_roots_mode *m;
  int N, coupled, after;
  double *phi; /* scratch: 3 N (Phi, Phi', Phi'' at vt) */
} sys_t;

void vbi_ode_options_default(vbi_ode_options *o) {
  if (!o) return;
  memset(o, 0, sizeof *o);
  o->tol = 1e-10;
  o->coupled = 1;
}

/* Mode shapes at the contact point x = v t. */
static int contact_shapes(const sys_t *S, double t) {
  double x = S->p->v * t;
  for (int n = 0; n < S->N; n++) {
    double d[4];
    int st = vbi_roots_phi(&S->m[n].shape, S->p->bridge.L, x, d);
    if (st) return st;
    S->phi[3 * n] = d[0];
    S->phi[3 * n + 1] = d[1];
    S->phi[3 * n + 2] = d[2];
  }
  return VBI_SUCCESS;
}

/* The bridge under the wheel, u, and its total rate du/dt. */
static void contact_state(const sys_t *S, const double *y, double *u, double *ud) {
  double v = S->p->v;
  *u = *ud = 0;
  for (int n = 0; n < S->N; n++) {
    *u += S->phi[3 * n] * y[2 * n];
    *ud += v * S->phi[3 * n + 1] * y[2 * n] + S->phi[3 * n] * y[2 * n + 1];
  }
}

/* Vehicle acceleration on the bridge from the state. */
static double vehicle_accel(const sys_t *S, const double *y) {
  double wv = S->info.omega_v, xv = S->info.xi_v, v = S->p->v;
  const double *w = y + 2 * S->N;
  double rel = w[1];
  if (S->p->contact == VBI_CONTACT_PARTIAL)
    for (int n = 0; n < S->N; n++) rel += v * S->phi[3 * n + 1] * y[2 * n];
  return -2.0 * xv * wv * rel - wv * wv * w[0];
}

static int rhs(double t, const double *y, double *f, void *params) {
  sys_t *S = params;
  int N = S->N;
  double wv = S->info.omega_v, xv = S->info.xi_v, v = S->p->v;
  if (S->after) {
    for (int n = 0; n < N; n++) {
      const vbi_roots_mode *m = &S->m[n];
      f[2 * n] = y[2 * n + 1];
      f[2 * n + 1] = -2 * m->xi * m->omega * y[2 * n + 1] - m->omega * m->omega * y[2 * n];
    }
    f[2 * N] = y[2 * N + 1];
    f[2 * N + 1] = -2 * xv * wv * y[2 * N + 1] - wv * wv * y[2 * N];
    return GSL_SUCCESS;
  }
  if (contact_shapes(S, t)) return GSL_EBADFUNC;
  double av = vehicle_accel(S, y);
  double load = -S->p->mv * (S->p->g + (S->coupled ? av : 0.0));
  double upp = 0;
  for (int n = 0; n < N; n++) {
    const vbi_roots_mode *m = &S->m[n];
    double z = y[2 * n], zd = y[2 * n + 1];
    double zdd = -2 * m->xi * m->omega * zd - m->omega * m->omega * z +
                 load * S->phi[3 * n] / (S->p->bridge.mbar * m->A);
    f[2 * n] = zd;
    f[2 * n + 1] = zdd;
    upp += v * v * S->phi[3 * n + 2] * z + 2 * v * S->phi[3 * n + 1] * zd + S->phi[3 * n] * zdd;
  }
  f[2 * N] = y[2 * N + 1];
  f[2 * N + 1] = av - upp;
  return GSL_SUCCESS;
}

/* Writes sample k from the state at t_k (f: scratch of 2N + 2; phix: the
 * mode shapes at the output points, npts x N). */
static int record(sys_t *S, const double *y, double t, size_t k, double *f, vbi_signal *veh,
                  size_t npts, const double *phix, vbi_signal *out) {
  int N = S->N;
  if (rhs(t, y, f, S) != GSL_SUCCESS) return VBI_ERANGE;
  if (veh) {
    double yv, vv, a;
    if (S->after) {
      yv = y[2 * N];
      vv = y[2 * N + 1];
      a = f[2 * N + 1];
    } else {
      double u, ud;
      contact_state(S, y, &u, &ud);
      yv = y[2 * N] + u;
      vv = y[2 * N + 1] + ud;
      a = vehicle_accel(S, y);
    }
    if (!isfinite(yv) || !isfinite(vv) || !isfinite(a)) return VBI_ERANGE;
    if (veh->y) veh->y[k] = yv;
    if (veh->v) veh->v[k] = vv;
    if (veh->a) veh->a[k] = a;
  }
  for (size_t p = 0; p < npts; p++) {
    double yb = 0, vb = 0, ab = 0;
    for (int n = 0; n < N; n++) {
      double phi = phix[p * (size_t)N + n];
      yb += phi * y[2 * n];
      vb += phi * y[2 * n + 1];
      ab += phi * f[2 * n + 1];
    }
    if (!isfinite(yb) || !isfinite(vb) || !isfinite(ab)) return VBI_ERANGE;
    if (out[p].y) out[p].y[k] = yb;
    if (out[p].v) out[p].v[k] = vb;
    if (out[p].a) out[p].a[k] = ab;
  }
  return VBI_SUCCESS;
}

static int gsl_status(int s) {
  switch (s) {
  case GSL_SUCCESS: return VBI_SUCCESS;
  case GSL_EMAXITER: return VBI_EMAXITER;
  case GSL_ENOMEM: return VBI_ENOMEM;
  case GSL_EBADFUNC: return VBI_ERANGE;
  default: return VBI_ENOCONV;
  }
}

/* driver_apply within what is left of the step budget. */
static int advance(gsl_odeiv2_driver *d, double *t, double t1, double *y, size_t *left) {
  if (*left == 0) return VBI_EMAXITER;
  gsl_odeiv2_driver_set_nmax(d, *left);
  int s = gsl_odeiv2_driver_apply(d, t, t1, y);
  *left = d->n >= *left ? 0 : *left - d->n;
  return gsl_status(s);
}

static void zero(double *a, size_t n) {
  if (a) memset(a, 0, n * sizeof *a);
}

int vbi_ode_solve(const vbi_analytic_params *p, const vbi_ode_options *opt, double dt, size_t n,
                  vbi_signal *veh, size_t npts, const double *x, vbi_signal *out) {
  if (!p || !opt || !(dt > 0) || !isfinite(dt) || (npts && (!x || !out))) return VBI_EINVAL;
  if (!(opt->tol >= VBI_ODE_TOL_MIN && opt->tol <= VBI_ODE_TOL_MAX)) return VBI_EINVAL;
  if (opt->coupled != 0 && opt->coupled != 1) return VBI_EINVAL;
  int status = vbi_analytic_params_check(p);
  if (status) return status;
  for (size_t q = 0; q < npts; q++)
    if (!isfinite(x[q]) || x[q] < 0 || x[q] > p->bridge.L) return VBI_EINVAL;
  if (n > VBI_SAMPLES_MAX) return VBI_ENOMEM;
  if (veh) {
    zero(veh->y, n);
    zero(veh->v, n);
    zero(veh->a, n);
  }
  for (size_t q = 0; q < npts; q++) {
    zero(out[q].y, n);
    zero(out[q].v, n);
    zero(out[q].a, n);
  }
  sys_t S;
  memset(&S, 0, sizeof S);
  S.p = p;
  S.N = p->modes;
  S.coupled = opt->coupled != 0;
  vbi_analytic_params_info(p, &S.info);
  int N = S.N, dim = 2 * N + 2;
  vbi_roots_mode *m = vbi__malloc((size_t)N * sizeof *m);
  double *y = vbi__calloc((size_t)dim, sizeof *y), *scale = vbi__malloc((size_t)dim * sizeof *scale);
  double *f = vbi__malloc((size_t)dim * sizeof *f);
  double *phix = vbi__malloc((npts ? npts : 1) * (size_t)N * sizeof *phix);
  S.phi = vbi__malloc(3 * (size_t)N * sizeof *S.phi);
  gsl_odeiv2_driver *d = NULL;
  size_t budget = 0, left = 0;
  if (!m || !y || !scale || !f || !phix || !S.phi) {
    status = VBI_ENOMEM;
    goto done;
  }
  if ((status = vbi_roots_bridge_modes(p->bc, &p->bridge, N, m))) goto done;
  S.m = m;
  for (size_t q = 0; q < npts && !status; q++)
    for (int k = 0; k < N && !status; k++)
      status = vbi_roots_phi_deriv(&m[k].shape, p->bridge.L, x[q], 0, &phix[q * (size_t)N + k]);
  if (status) goto done;
  /* Absolute error scales: static modal deflection, and for w the part of
   * it the suspension passes on as relative motion. */
  double wv = S.info.omega_v;
  for (int k = 0; k < N; k++) {
    double zs = p->mv * p->g / (p->bridge.mbar * m[k].A * m[k].omega * m[k].omega);
    scale[2 * k] = zs;
    scale[2 * k + 1] = zs * m[k].omega;
  }
  double ws = scale[0] * fmin(1.0, pow(m[0].omega / wv, 2));
  scale[2 * N] = ws;
  scale[2 * N + 1] = ws * wv;
  for (int k = 0; k < dim; k++)
    if (!vbi__positive(scale[k])) {
      status = VBI_ERANGE;
      goto done;
    }

  gsl_odeiv2_system sys = {rhs, NULL, (size_t)dim, &S};
  d = gsl_odeiv2_driver_alloc_scaled_new(&sys, gsl_odeiv2_step_rk8pd, fmin(dt, 1e-4), opt->tol,
                                         opt->tol, 1.0, 0.0, scale);
  if (!d) {
    status = VBI_ENOMEM;
    goto done;
  }
  budget = left = opt->max_steps ? opt->max_steps : VBI_ODE_MAX_STEPS_DEFAULT(N);
  double t = 0, T = S.info.T, tend = (double)(n ? n - 1 : 0) * dt;
  for (size_t k = 0; k < n && !status; k++) {
    double tk = (double)k * dt;
    if (!S.after && tk > T) {
      /* Leave the bridge: integrate to T, then switch the vehicle to plain
       * coordinates y_v = w + u, y_v' = w' + u'. */
      if ((status = advance(d, &t, T, y, &left))) break;
      if (contact_shapes(&S, T)) {
        status = VBI_ERANGE;
        break;
      }
      double u, ud;
      contact_state(&S, y, &u, &ud);
      y[2 * N] += u;
      y[2 * N + 1] += ud;
      S.after = 1;
      scale[2 * N] = scale[0];
      scale[2 * N + 1] = scale[0] * wv;
      gsl_odeiv2_driver_reset(d);
    }
    if (tk > t && (status = advance(d, &t, tk, y, &left))) break;
    if ((status = record(&S, y, tk, k, f, veh, npts, phix, out))) break;
    for (int q = 0; q < N; q++) {
      if (opt->z) opt->z[k * (size_t)N + q] = y[2 * q];
      if (opt->zdot) opt->zdot[k * (size_t)N + q] = y[2 * q + 1];
    }
    if (opt->progress) opt->progress(tk, tend, opt->progress_data);
  }
done:
  if (opt->steps) *opt->steps = budget - left;
  if (d) gsl_odeiv2_driver_free(d);
  vbi__free(m);
  vbi__free(y);
  vbi__free(scale);
  vbi__free(f);
  vbi__free(phix);
  vbi__free(S.phi);
  return status;
}
