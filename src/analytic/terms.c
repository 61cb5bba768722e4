/* The frequency content of the vehicle response: one row per term. */
#include <math.h>
#include <stdlib.h>

#include "internal.h"

VBI__ENUM_DEFINE(vbi_term_category, vbi_term_category, "term category", VBI_TERM_MAP)

static vbi_term_category categorize(const vbi_analytic *S, vbi__tag tag, int mode,
                                    double complex s) {
  if (tag.veh) return VBI_TERM_VEHICLE;
  if (tag.pole) {
    if (tag.ni == 0) return VBI_TERM_BRIDGE;
    double wd = mode >= 1 ? S->modes[mode - 1].omega_d : 0;
    return fabs(cimag(s)) > wd ? VBI_TERM_BRIDGE_PLUS : VBI_TERM_BRIDGE_MINUS;
  }
  int ni = abs(tag.ni);
  if (ni == 2) return VBI_TERM_TWICE_DRIVING;
  if (ni == 1) return VBI_TERM_DRIVING;
  return VBI_TERM_DRIFT;
}

static int cmp_term(const void *pa, const void *pb) {
  const vbi_term *a = pa, *b = pb;
  if (a->freq_hz != b->freq_hz) return a->freq_hz < b->freq_hz ? -1 : 1;
  if (a->growth != b->growth) return a->growth < b->growth ? -1 : 1;
  return a->mode - b->mode;
}

int vbi_analytic_vehicle_terms(const vbi_analytic *S, vbi_term *terms, size_t cap,
                               size_t *count) {
  if (!S || !count || (cap && !terms)) return VBI_EINVAL;
  const vbi__series *v = &S->vehicle;
  size_t total = v->nx + v->nc;
  vbi_term *all = vbi__malloc((total ? total : 1) * sizeof *all);
  if (!all) return VBI_ENOMEM;
  for (size_t j = 0; j < v->nx; j++) {
    const vbi__xterm *x = &v->x[j];
    all[j] = (vbi_term){x->mode, categorize(S, x->tag, x->mode, x->s),
                        fabs(cimag(x->s)) / (2 * M_PI), creal(x->s), cabs(x->c),
                        cabs(x->c * x->s * x->s), 0};
  }
  for (size_t j = 0; j < v->nc; j++) {
    const vbi__cterm *c = &v->c[j];
    double ay = 0, aa = 0, T = S->info.T;
    for (int k = 0; k <= 512; k++) { /* no closed form for the peak: sample */
      double t = T * k / 512.0;
      ay = fmax(ay, fabs(vbi__cterm_eval(c, t, 0)));
      aa = fmax(aa, fabs(vbi__cterm_eval(c, t, 2)));
    }
    all[v->nx + j] = (vbi_term){c->mode, categorize(S, c->tag, c->mode, c->mu),
                                fabs(cimag(c->mu)) / (2 * M_PI), creal(c->mu), ay, aa, 1};
  }
  qsort(all, total, sizeof *all, cmp_term);
  for (size_t j = 0; j < total && j < cap; j++) terms[j] = all[j];
  *count = total;
  vbi__free(all);
  return VBI_SUCCESS;
}
