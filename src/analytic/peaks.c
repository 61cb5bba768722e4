/* Exact extrema of an output (docs/formulation.md, section 15).
 *
 * Samples dt apart, with every breakpoint of the output's pieces (where
 * accelerations jump) added, cut the record into segments on which the
 * output is one smooth sum of exponentials.  Where the output's derivative
 * changes sign across a segment, GSL's Brent solver finds the root; its
 * value, every sample and both sides of every breakpoint are the
 * candidates, so the result is never below the largest sample.
 */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "internal.h"

#define MAX_SCAN 10000000.0 /* samples a search may scan */
#define ROOT_TOL 1e-13      /* s */
#define ROOT_ITER 200

typedef struct {
  const vbi_analytic *s;
  const vbi_analytic_output *o;
  int k;     /* the derivative order searched */
  double tp; /* a time inside the segment: its pieces */
  int status;
} fn_t;

static double deriv(double t, void *data) {
  fn_t *f = data;
  double v[4];
  int st = vbi__output_eval(f->s, f->o, t, f->tp, v);
  if (st && !f->status) f->status = st;
  return st ? 0.0 : v[f->k];
}

static void consider(vbi_peaks *pk, double t, double val) {
  if (val > pk->max) {
    pk->max = val;
    pk->t_max = t;
  }
  if (val < pk->min) {
    pk->min = val;
    pk->t_min = t;
  }
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : (x > y);
}

/* The breakpoints of the output's tracks inside (t0, t1), sorted. */
static int breakpoints(const vbi_analytic *s, const vbi_analytic_output *o, double t0, double t1, double **out,
                       size_t *nout) {
  const vbi__track *tr[2] = {NULL, NULL};
  if (o->bridge) tr[0] = &s->bridge[0];
  else {
    tr[0] = &s->vmode[o->vehicle * (size_t)s->N];
    tr[1] = &s->road[o->vehicle];
  }
  size_t cap = tr[0]->n + (tr[1] ? tr[1]->n : 0), n = 0;
  double *b = vbi__malloc((cap ? cap : 1) * sizeof *b);
  if (!b) return VBI_ENOMEM;
  for (int i = 0; i < 2; i++)
    for (size_t p = 1; tr[i] && p < tr[i]->n; p++)
      if (tr[i]->start[p] > t0 && tr[i]->start[p] < t1) b[n++] = tr[i]->start[p];
  qsort(b, n, sizeof *b, cmp_double);
  *out = b;
  *nout = n;
  return VBI_SUCCESS;
}

int vbi_analytic_peaks(const vbi_analytic *s, const vbi_analytic_output *o, double t0, double t1, double dt,
                       vbi_peaks *out) {
  if (vbi__output_check(s, o) || !out || !isfinite(t0) || !isfinite(t1) || !(t0 >= 0) || !(t1 > t0) ||
      !(dt > 0) || !isfinite(dt) || (t1 - t0) / dt > MAX_SCAN)
    return VBI_EINVAL;
  int q = o->quantity == VBI_QUANTITY_Y ? 0 : (o->quantity == VBI_QUANTITY_V ? 1 : 2);
  double *bp = NULL;
  size_t nbp = 0;
  int status = breakpoints(s, o, t0, t1, &bp, &nbp);
  if (status) return status;
  gsl_root_fsolver *sv = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!sv) {
    vbi__free(bp);
    return VBI_ENOMEM;
  }
  vbi_peaks pk = {-INFINITY, t0, INFINITY, t0};
  size_t ns = (size_t)ceil((t1 - t0) / dt), ib = 0;
  double a = t0, va[4];
  status = vbi__output_eval(s, o, a, a, va); /* t0 itself: the piece that ends there */
  if (!status) consider(&pk, a, va[q]);
  if (!status && t0 == 0) status = vbi__output_eval(s, o, a, nextafter(a, INFINITY), va);
  for (size_t i = 1; !status && i <= ns + nbp; i++) {
    /* the next segment end: a sample or a breakpoint */
    double ts = i - ib <= ns ? fmin(t0 + (double)(i - ib) * dt, t1) : t1;
    int isbp = ib < nbp && bp[ib] <= ts;
    double b = isbp ? bp[ib] : ts;
    if (isbp) ib++;
    if (!(b > a)) continue;
    double tp = 0.5 * (a + b), vb[4];
    if ((status = vbi__output_eval(s, o, b, tp, vb))) break;
    consider(&pk, b, vb[q]);
    /* va holds the output at a, from this segment's side */
    if ((status = vbi__output_eval(s, o, a, tp, va))) break;
    consider(&pk, a, va[q]);
    double da = va[q + 1], db = vb[q + 1];
    if ((da > 0 && db < 0) || (da < 0 && db > 0)) {
      fn_t f = {s, o, q + 1, tp, VBI_SUCCESS};
      gsl_function F = {deriv, &f};
      if (gsl_root_fsolver_set(sv, &F, a, b) != GSL_SUCCESS) status = VBI_ENOCONV;
      int it = 0, gs = GSL_CONTINUE;
      while (!status && gs == GSL_CONTINUE && it++ < ROOT_ITER) {
        if (gsl_root_fsolver_iterate(sv) != GSL_SUCCESS) break;
        gs = gsl_root_test_interval(gsl_root_fsolver_x_lower(sv), gsl_root_fsolver_x_upper(sv), ROOT_TOL, 0);
      }
      if (!status && f.status) status = f.status;
      if (!status && gs != GSL_SUCCESS) status = VBI_ENOCONV;
      if (!status) {
        double tr = gsl_root_fsolver_root(sv), vr[4];
        if ((status = vbi__output_eval(s, o, tr, tp, vr))) break;
        consider(&pk, tr, vr[q]);
      }
    }
    a = b;
  }
  gsl_root_fsolver_free(sv);
  vbi__free(bp);
  if (status) return status;
  *out = pk;
  return VBI_SUCCESS;
}
