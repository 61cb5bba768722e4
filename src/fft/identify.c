/* Reading bridge frequencies from a spectrum.
 *
 * Around each theoretical damped frequency f_dn the search window spans
 * the hump pair f_dn -+ a_n v / 2 pi plus a few bins, but never more than
 * 45% of the way to a neighbouring mode.  A bridge signal shows one peak
 * there; a vehicle signal two "camel humps" with a trough between them,
 * resolved when the two strongest peaks of the window lie on either side
 * of f_dn.  The paper reads the trough; the midpoint of the two
 * interpolated humps is the refined estimate.
 */
#include <math.h>
#include <stdlib.h>

#include "../common/internal.h"
#include "internal.h"

static size_t bin_floor(const vbi_spectrum *s, double f) {
  if (f <= 0) return 0;
  double b = floor(f / s->df);
  return b >= (double)(s->bins - 1) ? s->bins - 1 : (size_t)b;
}

/* The two largest strict local maxima of amp in bins [lo, hi]. */
static void two_largest(const vbi_spectrum *s, size_t lo, size_t hi, long *p1, long *p2) {
  *p1 = *p2 = -1;
  if (lo < 1) lo = 1;
  if (hi + 1 >= s->bins) hi = s->bins - 2;
  for (size_t b = lo; b <= hi; b++) {
    if (!(s->amp[b] > s->amp[b - 1] && s->amp[b] >= s->amp[b + 1])) continue;
    if (*p1 < 0 || s->amp[b] > s->amp[*p1]) {
      *p2 = *p1;
      *p1 = (long)b;
    } else if (*p2 < 0 || s->amp[b] > s->amp[*p2]) {
      *p2 = (long)b;
    }
  }
}

VBI__ENUM_DEFINE(vbi_id_method, vbi_fft_method, "identification method", VBI_ID_METHOD_MAP)
VBI__ENUM_DEFINE(vbi_signal_kind, vbi_signal_kind, "signal", VBI_SIGNAL_KIND_MAP)

int vbi_fft_identify(const vbi_spectrum *s, const vbi_roots_mode *modes, int K, double v, const vbi_id_options *o,
                     vbi_id_result *out) {
  if (!vbi__spectrum_ok(s) || !modes || !o || !out || K < 1 || !(v >= 0) || !isfinite(v)) return VBI_EINVAL;
  if (!vbi__enum_valid(vbi_fft_method_enum(), (int)o->method) ||
      !vbi__enum_valid(vbi_fft_interp_enum(), (int)o->interp) || !vbi__enum_valid(vbi_signal_kind_enum(), (int)o->kind))
    return VBI_EINVAL;
  double nyq = 0.5 / s->dt;
  for (int k = 0; k < K; k++) {
    vbi_id_result *r = &out[k];
    double fd = modes[k].f_d, delta = modes[k].a * v / (2 * M_PI);
    *r = (vbi_id_result){k + 1, modes[k].f, fd, 2 * delta, NAN, NAN, NAN, NAN, NAN, NAN, NAN, 0, 0};
    double gap = INFINITY;
    if (k > 0) gap = fmin(gap, fd - modes[k - 1].f_d);
    gap = fmin(gap, (k + 1 < K ? modes[k + 1].f_d : modes[k].f_d * 1.5) - fd);
    double hw = (o->kind != VBI_SIGNAL_BRIDGE ? delta : 0) + 3 * s->df; /* a moving sensor: humps */
    hw = fmin(fmax(hw, 4 * s->df), 0.45 * gap);
    if (fd + hw >= nyq || fd - hw <= 0) continue;
    long p1, p2;
    two_largest(s, bin_floor(s, fd - hw) + 1, bin_floor(s, fd + hw), &p1, &p2);
    if (p1 < 0) continue;
    double f1, a1;
    int st = vbi_fft_interpolate(s, (size_t)p1, o->interp, &f1, &a1);
    if (st) return st;
    r->found = 1;
    r->amplitude = a1;
    double fpeak = f1;
    if (o->kind != VBI_SIGNAL_BRIDGE && p2 >= 0) {
      double f2, a2;
      if ((st = vbi_fft_interpolate(s, (size_t)p2, o->interp, &f2, &a2))) return st;
      if ((f1 - fd) * (f2 - fd) < 0) {
        long bl = p1 < p2 ? p1 : p2, br = p1 < p2 ? p2 : p1;
        r->resolved = 1;
        r->left = fmin(f1, f2);
        r->right = fmax(f1, f2);
        r->split = r->right - r->left;
        long bt = bl;
        for (long b = bl; b <= br; b++)
          if (s->amp[b] < s->amp[bt]) bt = b;
        r->trough = (double)bt * s->df;
      }
    }
    switch (o->method) {
    case VBI_ID_TROUGH: r->f_id = r->resolved ? r->trough : fpeak; break;
    case VBI_ID_MIDPOINT: r->f_id = r->resolved ? 0.5 * (r->left + r->right) : fpeak; break;
    default: r->f_id = fpeak; break;
    }
    r->err_pct = 100.0 * (r->f_id - r->f_theory) / r->f_theory;
  }
  return VBI_SUCCESS;
}

static int cmp_blind(const void *a, const void *b) {
  const vbi_blind_peak *x = a, *y = b;
  return (x->prominence < y->prominence) - (x->prominence > y->prominence);
}

int vbi_fft_blind(const vbi_spectrum *s, double rel, vbi_interp interp, vbi_blind_peak *out, size_t cap,
                  size_t *count) {
  if (!vbi__spectrum_ok(s) || !count || (cap && !out) || !(rel >= 0) || !isfinite(rel) ||
      !vbi__enum_valid(vbi_fft_interp_enum(), (int)interp))
    return VBI_EINVAL;
  double mx = 0;
  for (size_t b = 0; b < s->bins; b++) mx = s->amp[b] > mx ? s->amp[b] : mx; /* finite: no fmax call */
  vbi_peak_filter f;
  vbi_peak_filter_default(&f);
  f.prominence = rel * mx;
  size_t np = 0;
  int st = vbi_fft_find_peaks(s->amp, s->bins, &f, NULL, 0, &np);
  if (st) return st;
  vbi_peak *pk = vbi__malloc((np ? np : 1) * sizeof *pk);
  vbi_blind_peak *bp = vbi__malloc((np ? np : 1) * sizeof *bp);
  if (!pk || !bp) {
    vbi__free(pk);
    vbi__free(bp);
    return VBI_ENOMEM;
  }
  st = vbi_fft_find_peaks(s->amp, s->bins, &f, pk, np, &np);
  for (size_t k = 0; !st && k < np; k++) {
    bp[k].bin = pk[k].index;
    bp[k].prominence = pk[k].prominence;
    st = vbi_fft_interpolate(s, pk[k].index, interp, &bp[k].f, &bp[k].amplitude);
  }
  if (st) {
    vbi__free(pk);
    vbi__free(bp);
    return st;
  }
  if (np > 1) qsort(bp, np, sizeof *bp, cmp_blind);
  for (size_t k = 0; k < np && k < cap; k++) out[k] = bp[k];
  *count = np;
  vbi__free(pk);
  vbi__free(bp);
  return VBI_SUCCESS;
}
