/* Peak finding with scipy.signal.find_peaks semantics, and sub-bin
 * interpolation of spectral peaks. */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>

#include "../common/internal.h"
#include "internal.h"

void vbi_peak_filter_default(vbi_peak_filter *f) {
  if (!f) return;
  f->height = -INFINITY;
  f->prominence = 0;
  f->distance = 1;
}

/* scipy's _peak_prominences with no window length, for the np peaks in
 * increasing index order, in O(n): the left base of peak p is the lowest
 * sample between p and the nearest sample to its left higher than y[p]
 * (the closest to p among equal lows), the right base likewise.  Each
 * sweep keeps a stack of samples with strictly decreasing values, each
 * with the low of the stretch back to the sample below it. */
typedef struct {
  size_t idx, low_idx;
  double low;
} seg_t;

static int prominences(const double *y, size_t n, vbi_peak *pk, size_t np) {
  if (!np) return VBI_SUCCESS;
  seg_t *st = vbi__malloc(n * sizeof *st);
  if (!st) return VBI_ENOMEM;
  size_t top = 0, q = 0;
  for (size_t i = 0; i < n; i++) { /* left bases */
    seg_t cur = {i, i, y[i]};
    for (; top && y[st[top - 1].idx] <= y[i]; top--)
      if (st[top - 1].low < cur.low) cur.low = st[top - 1].low, cur.low_idx = st[top - 1].low_idx;
    if (q < np && pk[q].index == i) {
      pk[q].left_base = cur.low_idx;
      pk[q].prominence = cur.low; /* the left low, for now */
      q++;
    }
    st[top++] = cur;
  }
  top = 0;
  q = np;
  for (size_t i = n; i-- > 0;) { /* right bases */
    seg_t cur = {i, i, y[i]};
    for (; top && y[st[top - 1].idx] <= y[i]; top--)
      if (st[top - 1].low < cur.low) cur.low = st[top - 1].low, cur.low_idx = st[top - 1].low_idx;
    if (q > 0 && pk[q - 1].index == i) {
      q--;
      pk[q].right_base = cur.low_idx;
      pk[q].prominence = y[i] - fmax(pk[q].prominence, cur.low);
    }
    st[top++] = cur;
  }
  vbi__free(st);
  return VBI_SUCCESS;
}

typedef struct {
  double h;
  size_t pos;
} prio_t;

static int cmp_prio(const void *a, const void *b) {
  const prio_t *x = a, *y = b;
  if (x->h != y->h) return x->h < y->h ? -1 : 1;
  return x->pos < y->pos ? -1 : (x->pos > y->pos);
}

int vbi_fft_find_peaks(const double *y, size_t n, const vbi_peak_filter *f, vbi_peak *out, size_t cap, size_t *count) {
  if (!y || !count || (cap && !out)) return VBI_EINVAL;
  vbi_peak_filter def;
  vbi_peak_filter_default(&def);
  if (!f) f = &def;
  if (f->distance < 1 || isnan(f->height) || !(f->prominence >= 0)) return VBI_EINVAL;
  *count = 0;
  for (size_t i = 0; i < n; i++)
    if (!isfinite(y[i])) return VBI_ENOTFINITE;
  if (n < 3) return VBI_SUCCESS;
  vbi_peak *pk = vbi__malloc(n / 2 * sizeof *pk + sizeof *pk);
  if (!pk) return VBI_ENOMEM;
  size_t np = 0;
  /* local maxima; a plateau is one peak at its middle (rounded down) */
  for (size_t i = 1; i + 1 < n;) {
    if (y[i - 1] < y[i]) {
      size_t ahead = i + 1;
      while (ahead + 1 < n && y[ahead] == y[i]) ahead++;
      if (y[ahead] < y[i]) {
        pk[np++] = (vbi_peak){(i + ahead - 1) / 2, y[(i + ahead - 1) / 2], 0, 0, 0};
        i = ahead;
      }
    }
    i++;
  }
  size_t w = 0; /* height */
  for (size_t k = 0; k < np; k++)
    if (pk[k].height >= f->height) pk[w++] = pk[k];
  np = w;
  if (f->distance > 1 && np > 1) { /* highest first; neighbours too close go */
    prio_t *pr = vbi__malloc(np * sizeof *pr);
    unsigned char *keep = vbi__malloc(np);
    if (!pr || !keep) {
      vbi__free(pr);
      vbi__free(keep);
      vbi__free(pk);
      return VBI_ENOMEM;
    }
    for (size_t k = 0; k < np; k++) {
      pr[k] = (prio_t){pk[k].height, k};
      keep[k] = 1;
    }
    qsort(pr, np, sizeof *pr, cmp_prio); /* np > 1 here */
    for (size_t r = np; r-- > 0;) {
      size_t j = pr[r].pos;
      if (!keep[j]) continue;
      for (size_t k = j; k-- > 0 && pk[j].index - pk[k].index < f->distance;) keep[k] = 0;
      for (size_t k = j + 1; k < np && pk[k].index - pk[j].index < f->distance; k++) keep[k] = 0;
    }
    w = 0;
    for (size_t k = 0; k < np; k++)
      if (keep[k]) pk[w++] = pk[k];
    np = w;
    vbi__free(pr);
    vbi__free(keep);
  }
  if (prominences(y, n, pk, np)) {
    vbi__free(pk);
    return VBI_ENOMEM;
  }
  w = 0;
  for (size_t k = 0; k < np; k++)
    if (pk[k].prominence >= f->prominence) pk[w++] = pk[k];
  np = w;
  for (size_t k = 0; k < np && k < cap; k++) out[k] = pk[k];
  *count = np;
  vbi__free(pk);
  return VBI_SUCCESS;
}

static double neg_amp(double f, void *params) {
  double a = 0;
  vbi_fft_amplitude_at(params, f, &a);
  return -a;
}

static int parabolic(const vbi_spectrum *s, size_t b, double *f, double *amp) {
  if (b == 0 || b + 1 >= s->bins || !(s->amp[b - 1] > 0) || !(s->amp[b + 1] > 0)) {
    *f = (double)b * s->df;
    *amp = s->amp[b];
    return VBI_SUCCESS;
  }
  double al = log(s->amp[b - 1]), be = log(s->amp[b]), ga = log(s->amp[b + 1]);
  double den = al - 2 * be + ga;
  double d = den < 0 ? 0.5 * (al - ga) / den : 0;
  if (d > 0.5) d = 0.5;
  if (d < -0.5) d = -0.5;
  *f = ((double)b + d) * s->df;
  *amp = exp(be - 0.25 * (al - ga) * d);
  return VBI_SUCCESS;
}

VBI__ENUM_DEFINE(vbi_interp, vbi_fft_interp, "interpolation", VBI_INTERP_MAP)

int vbi_fft_interpolate(const vbi_spectrum *s, size_t b, vbi_interp method, double *f, double *amp) {
  if (!vbi__spectrum_ok(s) || !f || !amp || b >= s->bins || !vbi__enum_valid(vbi_fft_interp_enum(), (int)method))
    return VBI_EINVAL;
  if (method == VBI_INTERP_NONE) {
    *f = (double)b * s->df;
    *amp = s->amp[b];
    return VBI_SUCCESS;
  }
  if (method == VBI_INTERP_PARABOLIC || b == 0 || b + 1 >= s->bins ||
      !(s->amp[b] > s->amp[b - 1] && s->amp[b] > s->amp[b + 1]))
    return parabolic(s, b, f, amp);
  /* The bin is a strict maximum of DTFT samples: Brent between neighbours. */
  gsl_function F = {neg_amp, (void *)s};
  gsl_min_fminimizer *m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
  if (!m) return VBI_ENOMEM;
  double lo = (double)(b - 1) * s->df, hi = (double)(b + 1) * s->df, x = (double)b * s->df;
  int st = gsl_min_fminimizer_set_with_values(m, &F, x, -s->amp[b], lo, -s->amp[b - 1], hi, -s->amp[b + 1]);
  for (int it = 0; st == GSL_SUCCESS && it < 100; it++) {
    if ((st = gsl_min_fminimizer_iterate(m)) != GSL_SUCCESS) break;
    lo = gsl_min_fminimizer_x_lower(m);
    hi = gsl_min_fminimizer_x_upper(m);
    if (gsl_min_test_interval(lo, hi, 1e-9 * s->df, 0) == GSL_SUCCESS) break;
  }
  if (st == GSL_SUCCESS) {
    *f = gsl_min_fminimizer_x_minimum(m);
    *amp = -gsl_min_fminimizer_f_minimum(m);
  }
  gsl_min_fminimizer_free(m);
  return st == GSL_SUCCESS ? VBI_SUCCESS : parabolic(s, b, f, amp);
}
