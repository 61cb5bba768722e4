/* Public evaluation: at one time, and on a uniform grid. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

int vbi_analytic_get_info(const vbi_analytic *s, vbi_analytic_info *info) {
  if (!s || !info) return VBI_EINVAL;
  *info = s->info;
  return VBI_SUCCESS;
}

int vbi_analytic_get_mode(const vbi_analytic *s, int n, vbi_roots_mode *mode) {
  if (!s || !mode || n < 1 || n > s->N) return VBI_EINVAL;
  *mode = s->modes[n - 1];
  return VBI_SUCCESS;
}

static void eval3(const vbi__series *ser, double t, double w, vbi_state *acc) {
  double v[3];
  vbi__series_eval3(ser, t, v);
  acc->y += w * v[0];
  acc->v += w * v[1];
  acc->a += w * v[2];
}

static int check_state(const vbi_state *st) {
  return (isfinite(st->y) && isfinite(st->v) && isfinite(st->a)) ? VBI_SUCCESS : VBI_ERANGE;
}

int vbi_analytic_vehicle_at(const vbi_analytic *s, double t, vbi_state *out) {
  if (!s || !out || !isfinite(t) || t < 0) return VBI_EINVAL;
  vbi_state st = {0, 0, 0};
  eval3(t <= s->info.T ? &s->vehicle : &s->vehicle_after, t, 1.0, &st);
  *out = st;
  return check_state(out);
}

int vbi_analytic_bridge_at(const vbi_analytic *s, double x, double t, vbi_state *out) {
  if (!s || !out || !isfinite(t) || t < 0 || !isfinite(x) || x < 0 || x > s->p.bridge.L)
    return VBI_EINVAL;
  vbi_state st = {0, 0, 0};
  for (int n = 0; n < s->N; n++) {
    double phi;
    int status = vbi_roots_phi_deriv(&s->modes[n].shape, s->p.bridge.L, x, 0, &phi);
    if (status) return status;
    eval3(t <= s->info.T ? &s->bridge[n] : &s->bridge_after[n], t, phi, &st);
  }
  *out = st;
  return check_state(out);
}

typedef int (*kernel_fn)(const vbi__series *, double, size_t, size_t,
                         const vbi__grid_out *, size_t);

static void zero(double *a, size_t n) {
  if (a) memset(a, 0, n * sizeof *a);
}

static int finite_all(const double *a, size_t n) {
  if (!a) return 1;
  for (size_t i = 0; i < n; i++)
    if (!isfinite(a[i])) return 0;
  return 1;
}

static int grid(const vbi_analytic *s, double dt, size_t n, vbi_signal *veh,
                size_t npts, const double *x, vbi_signal *out, kernel_fn kern) {
  if (!s || !(dt > 0) || !isfinite(dt) || (npts && (!x || !out))) return VBI_EINVAL;
  for (size_t p = 0; p < npts; p++)
    if (!isfinite(x[p]) || x[p] < 0 || x[p] > s->p.bridge.L) return VBI_EINVAL;
  if (n > VBI_SAMPLES_MAX) return VBI_ENOMEM;
  /* Samples k < kT lie on the bridge (t_k <= T). */
  size_t kT;
  int status = vbi_sample_count(s->info.T, dt, VBI_SAMPLES_THROUGH, &kT);
  if (status == VBI_ENOMEM) kT = n;
  else if (status) return status;
  if (kT > n) kT = n;
  status = VBI_SUCCESS;
  if (veh) {
    zero(veh->y, n);
    zero(veh->v, n);
    zero(veh->a, n);
    vbi__grid_out o = {&s->vehicle, 1.0, veh->y, veh->v, veh->a};
    status = kern(&s->vehicle, dt, 0, kT, &o, 1);
    o.ser = &s->vehicle_after;
    if (!status) status = kern(&s->vehicle_after, dt, kT, n, &o, 1);
  }
  vbi__grid_out *outs = npts ? vbi__malloc(npts * sizeof *outs) : NULL;
  if (npts && !outs) return VBI_ENOMEM;
  for (size_t p = 0; p < npts; p++) {
    zero(out[p].y, n);
    zero(out[p].v, n);
    zero(out[p].a, n);
  }
  for (int m = 0; !status && npts && m < s->N; m++) {
    for (size_t p = 0; p < npts && !status; p++) {
      double phi = 0;
      status = vbi_roots_phi_deriv(&s->modes[m].shape, s->p.bridge.L, x[p], 0, &phi);
      outs[p] = (vbi__grid_out){&s->bridge[m], phi, out[p].y, out[p].v, out[p].a};
    }
    if (status) break;
    status = kern(&s->bridge[m], dt, 0, kT, outs, npts);
    for (size_t p = 0; p < npts; p++) outs[p].ser = &s->bridge_after[m];
    if (!status) status = kern(&s->bridge_after[m], dt, kT, n, outs, npts);
  }
  vbi__free(outs);
  if (status) return status;
  if (veh && !(finite_all(veh->y, n) && finite_all(veh->v, n) && finite_all(veh->a, n)))
    return VBI_ERANGE;
  for (size_t p = 0; p < npts; p++)
    if (!(finite_all(out[p].y, n) && finite_all(out[p].v, n) && finite_all(out[p].a, n)))
      return VBI_ERANGE;
  return VBI_SUCCESS;
}

int vbi_analytic_grid(const vbi_analytic *s, double dt, size_t n, vbi_signal *veh,
                      size_t npts, const double *x, vbi_signal *out) {
  return grid(s, dt, n, veh, npts, x, out, vbi__series_grid);
}

int vbi_analytic_grid_direct(const vbi_analytic *s, double dt, size_t n,
                             vbi_signal *veh, size_t npts, const double *x,
                             vbi_signal *out) {
  return grid(s, dt, n, veh, npts, x, out, vbi__series_grid_direct);
}
