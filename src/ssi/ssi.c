/* SSI-COV and ST-SSI (vbi/ssi.h, docs/identification.md). */
#include "vbi/ssi.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include "../common/internal.h"

VBI__ENUM_DEFINE(vbi_ssi_kind, vbi_ssi_kind, "SSI reading", VBI_SSI_KIND_MAP)

void vbi_ssi_config_default(vbi_ssi_config *c) {
  if (!c) return;
  memset(c, 0, sizeof *c);
  c->order_min = 2;
  c->order_max = 40;
  c->tol_f = 0.01;
  c->tol_xi = 0.05;
  c->tol_mac = 0.02;
  c->xi_max = 0.2;
  c->count_min = 8;
}

/* The block rows: given, or enough to reach order_max with a row to
 * spare, and a twentieth of the record (the 2s lags then span a tenth of
 * it: a short lag window cannot tell close or slow modes from noise) up
 * to VBI_SSI_AUTO_ROWS rows in all, or two periods of f_min when that is
 * longer; within VBI_SSI_SIZE_MAX. */
#define VBI_SSI_AUTO_ROWS 240
/* singular values this many times the correlations' noise floor are signal */
#define SIGNIFICANT 4.0
static int lags_of(const vbi_ssi_config *c, size_t nch, size_t n, double dt) {
  if (c->lags > 0) return c->lags;
  double s = (double)(c->order_max / (int)nch) + 2, cap = (double)VBI_SSI_AUTO_ROWS / (double)nch;
  s = fmax(s, fmin(floor((double)n / 20), cap));
  if (c->f_min > 0) s = fmax(s, ceil(1.0 / (c->f_min * dt)));
  return (int)fmin(s, fmax((double)VBI_SSI_SIZE_MAX / (double)nch, (double)(c->order_max / (int)nch) + 2));
}

int vbi_ssi_why(const vbi_ssi_config *c, size_t nch, size_t n, double dt, char *why, size_t size) {
  if (why && size) why[0] = '\0';
  if (!c) return vbi__why(why, size, VBI_EINVAL, "config: none given");
  if (nch < 1 || nch > VBI_SSI_CHANNELS_MAX)
    return vbi__why(why, size, VBI_EINVAL, "channels: must be in 1..%d (got %zu)", VBI_SSI_CHANNELS_MAX, nch);
  if (!vbi__positive(dt)) return vbi__why(why, size, VBI_EINVAL, "dt: must be a finite number > 0 (got %g)", dt);
  if (c->order_min < 2 || c->order_min % 2)
    return vbi__why(why, size, VBI_EINVAL, "order_min: must be an even number >= 2 (got %d)", c->order_min);
  if (c->order_max < c->order_min || c->order_max % 2)
    return vbi__why(why, size, VBI_EINVAL, "order_max: must be an even number >= order_min %d (got %d)", c->order_min,
                    c->order_max);
  if (c->order_max > VBI_SSI_ORDER_MAX)
    return vbi__why(why, size, VBI_EINVAL, "order_max: must be at most %d (got %d)", VBI_SSI_ORDER_MAX, c->order_max);
  if (c->lags < 0 || c->lags == 1)
    return vbi__why(why, size, VBI_EINVAL, "lags: must be 0 (auto) or >= 2 (got %d)", c->lags);
  if (!(c->tol_f > 0 && c->tol_f < 1))
    return vbi__why(why, size, VBI_EINVAL, "tol_f: must be in (0, 1) (got %g)", c->tol_f);
  if (!(c->tol_xi > 0 && c->tol_xi < 1))
    return vbi__why(why, size, VBI_EINVAL, "tol_xi: must be in (0, 1) (got %g)", c->tol_xi);
  if (!(c->tol_mac > 0 && c->tol_mac < 1))
    return vbi__why(why, size, VBI_EINVAL, "tol_mac: must be in (0, 1) (got %g)", c->tol_mac);
  if (!(c->xi_max > 0 && c->xi_max <= 1))
    return vbi__why(why, size, VBI_EINVAL, "xi_max: must be in (0, 1] (got %g)", c->xi_max);
  double nyq = 0.5 / dt, fmax = c->f_max > 0 ? c->f_max : nyq;
  if (!isfinite(c->f_min) || c->f_min < 0 || !isfinite(c->f_max) || c->f_max < 0 || !(c->f_min < fmax))
    return vbi__why(why, size, VBI_EINVAL, "f_min: must be >= 0 and below f_max %g Hz (got %g)", fmax, c->f_min);
  if (c->count_min < 1) return vbi__why(why, size, VBI_EINVAL, "count_min: must be >= 1 (got %d)", c->count_min);
  long s = lags_of(c, nch, n, dt);
  if ((double)s * (double)nch > VBI_SSI_SIZE_MAX)
    return vbi__why(why, size, VBI_EINVAL, "lags: %ld block rows of %zu channels exceed the %d-row Toeplitz", s, nch,
                    VBI_SSI_SIZE_MAX);
  if ((long)c->order_max > (s - 1) * (long)nch)
    return vbi__why(why, size, VBI_EINVAL, "order_max: %d is beyond what %ld block rows of %zu channels give (%ld)",
                    c->order_max, s, nch, (s - 1) * (long)nch);
  if ((double)(2 * s) > 0.5 * (double)n)
    return vbi__why(why, size, VBI_EINVAL, "samples: %zu are too few for %ld lags (at least %ld)", n, 2 * s, 4 * s);
  return VBI_SUCCESS;
}

void vbi_ssi_result_free(vbi_ssi_result *r) {
  if (!r) return;
  vbi__free(r->poles);
  vbi__free(r->modes);
  memset(r, 0, sizeof *r);
}

/* A pole with its mode shape (nch complex values, in shape). */
typedef struct {
  int order;
  double f, xi;
  double complex *shape;
  long match; /* the pole of the previous order it is stable against (its closest in f), -1: none (not stable) */
  int chain;  /* orders in a row it is stable through: 1 + its match's */
  int used;   /* 1: a later pole of a chain matches it */
} pole_t;

static double mac(const double complex *a, const double complex *b, size_t l) {
  double complex ab = 0;
  double aa = 0, bb = 0;
  for (size_t i = 0; i < l; i++) {
    ab += a[i] * conj(b[i]);
    aa += creal(a[i] * conj(a[i]));
    bb += creal(b[i] * conj(b[i]));
  }
  return aa > 0 && bb > 0 ? creal(ab * conj(ab)) / (aa * bb) : 0.0;
}

static int cmp_pole(const void *pa, const void *pb) {
  const pole_t *a = pa, *b = pb;
  if (a->order != b->order) return a->order - b->order;
  return (a->f > b->f) - (a->f < b->f);
}

/* The median of v[0..n-1] (reordered), n >= 1. */
static double median(double *v, size_t n) {
  qsort(v, n, sizeof *v, vbi__cmp_double);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static int cmp_mode_f(const void *pa, const void *pb) {
  const vbi_ssi_mode *a = pa, *b = pb;
  return (a->f > b->f) - (a->f < b->f);
}

/* The poles of order N: with O = U_N S_N^(1/2), A = O_up^+ O_down is
 * similar (by S_N^(1/2)) to B = G_N^-1 H_N, G = U_up^T U_up, H = U_up^T
 * U_down (their leading N x N blocks, computed once for the largest
 * order; G is I less the last block row's Gram matrix: well conditioned,
 * Cholesky), and C psi_A = U_first psi_B.  Appended to *poles (room for N
 * more), their shapes to shapes (N l more). */
static int order_poles(const gsl_matrix *U, const gsl_matrix *G, const gsl_matrix *H, size_t l, int N, double dt,
                       const vbi_ssi_config *c, pole_t *poles, size_t *np, double complex *shapes) {
  size_t n = (size_t)N;
  gsl_matrix *Gn = gsl_matrix_alloc(n, n), *B = gsl_matrix_alloc(n, n);
  gsl_vector *col = gsl_vector_alloc(n);
  gsl_vector_complex *mu = gsl_vector_complex_alloc(n);
  gsl_matrix_complex *psi = gsl_matrix_complex_alloc(n, n);
  gsl_eigen_nonsymmv_workspace *ws = gsl_eigen_nonsymmv_alloc(n);
  int st = (Gn && B && col && mu && psi && ws) ? VBI_SUCCESS : VBI_ENOMEM;
  if (!st) {
    gsl_matrix_const_view g = gsl_matrix_const_submatrix(G, 0, 0, n, n);
    gsl_matrix_memcpy(Gn, &g.matrix);
    if (gsl_linalg_cholesky_decomp1(Gn)) st = VBI_ENOCONV;
  }
  for (size_t q = 0; !st && q < n; q++) {
    for (size_t i = 0; i < n; i++) gsl_vector_set(col, i, gsl_matrix_get(H, i, q));
    if (gsl_linalg_cholesky_svx(Gn, col)) st = VBI_ENOCONV;
    for (size_t i = 0; !st && i < n; i++) gsl_matrix_set(B, i, q, gsl_vector_get(col, i));
  }
  if (!st && gsl_eigen_nonsymmv(B, mu, psi, ws)) st = VBI_ENOCONV;
  double nyq = 0.5 / dt, fmax = c->f_max > 0 ? fmin(c->f_max, nyq) : nyq;
  for (size_t k = 0; !st && k < n; k++) {
    gsl_complex m = gsl_vector_complex_get(mu, k);
    double complex z = GSL_REAL(m) + I * GSL_IMAG(m);
    if (!(cimag(z) > 0) || !(cabs(z) > 0)) continue; /* one of each pair; real poles are not modes */
    double complex lam = clog(z) / dt;
    double a = cabs(lam), f = a / (2 * M_PI), xi = -creal(lam) / a;
    if (!(xi > 0 && xi < c->xi_max) || !(f >= c->f_min && f <= fmax) || !isfinite(f)) continue;
    pole_t *p = &poles[*np];
    p->order = N;
    p->f = f;
    p->xi = xi;
    p->shape = shapes + *np * l;
    for (size_t r = 0; r < l; r++) {
      double complex v = 0;
      for (size_t j = 0; j < n; j++) {
        gsl_complex q = gsl_matrix_complex_get(psi, j, k);
        v += gsl_matrix_get(U, r, j) * (GSL_REAL(q) + I * GSL_IMAG(q));
      }
      p->shape[r] = v;
    }
    (*np)++;
  }
  gsl_matrix_free(Gn);
  gsl_matrix_free(B);
  gsl_vector_free(col);
  gsl_vector_complex_free(mu);
  gsl_matrix_complex_free(psi);
  gsl_eigen_nonsymmv_free(ws);
  return st;
}

int vbi_ssi_run(const double *const *y, size_t nch, size_t n, double dt, const vbi_ssi_config *c, vbi_ssi_result *out) {
  if (!out) return VBI_EINVAL;
  memset(out, 0, sizeof *out);
  if (!y || vbi_ssi_why(c, nch, n, dt, NULL, 0)) return VBI_EINVAL;
  for (size_t a = 0; a < nch; a++) {
    if (!y[a]) return VBI_EINVAL;
    for (size_t k = 0; k < n; k++)
      if (!isfinite(y[a][k])) return VBI_EINVAL;
  }
  size_t l = nch, s = (size_t)lags_of(c, nch, n, dt), sl = s * l, lagsn = 2 * s;
  int norders = (c->order_max - c->order_min) / 2 + 1;
  size_t cap = 0;
  for (int N = c->order_min; N <= c->order_max; N += 2) cap += (size_t)N / 2;
  double *mean = vbi__calloc(l, sizeof *mean), *R = vbi__calloc(lagsn * l * l, sizeof *R);
  pole_t *poles = vbi__malloc((cap ? cap : 1) * sizeof *poles);
  double complex *shapes = vbi__malloc((cap ? cap : 1) * l * sizeof *shapes);
  gsl_matrix *T = gsl_matrix_alloc(sl, sl), *V = gsl_matrix_alloc(sl, sl);
  gsl_vector *S = gsl_vector_alloc(sl), *work = gsl_vector_alloc(sl);
  int st = (mean && R && poles && shapes && T && V && S && work) ? VBI_SUCCESS : VBI_ENOMEM;
  /* correlations of the centred channels, lags 1..2s - 1 */
  for (size_t a = 0; !st && a < l; a++) {
    for (size_t k = 0; k < n; k++) mean[a] += y[a][k];
    mean[a] /= (double)n;
  }
  /* every lag over the same j = n - 2s + 1 products (Peeters & De Roeck):
   * for a free decay sum c mu^k the correlations are then exactly
   * sum C mu^i, the same poles, where 1/(n - i) would bend the decay */
  size_t jn = n - lagsn + 1;
  for (size_t i = 1; !st && i < lagsn; i++)
    for (size_t a = 0; a < l; a++)
      for (size_t b = 0; b < l; b++) {
        double acc = 0;
        for (size_t k = 0; k < jn; k++) acc += (y[a][k + i] - mean[a]) * (y[b][k] - mean[b]);
        R[(i * l + a) * l + b] = acc / (double)jn;
      }
  /* The estimation noise of the correlations: white noise of variance r0
   * gives lags of standard deviation r0 / sqrt(j), and an s l square of
   * them singular values up to about 2 sqrt(s l) r0 / sqrt(j) (a few times
   * more for a Toeplitz's repeated entries).  When no singular value of T
   * is SIGNIFICANT times that, there is no signal to identify: no mode. */
  double r0 = 0;
  for (size_t a = 0; !st && a < l; a++) {
    double acc = 0;
    for (size_t k = 0; k < jn; k++) acc += (y[a][k] - mean[a]) * (y[a][k] - mean[a]);
    r0 += acc / (double)jn / (double)l;
  }
  double floor_sv = SIGNIFICANT * 2.0 * sqrt((double)sl) * r0 / sqrt((double)jn);
  for (size_t r = 0; !st && r < s; r++)
    for (size_t q = 0; q < s; q++) {
      size_t lag = s + r - q;
      for (size_t a = 0; a < l; a++)
        for (size_t b = 0; b < l; b++) gsl_matrix_set(T, r * l + a, q * l + b, R[(lag * l + a) * l + b]);
    }
  if (!st && gsl_linalg_SV_decomp(T, V, S, work)) st = VBI_ENOCONV; /* T becomes U */
  size_t nsig = 0;
  while (!st && nsig < sl && gsl_vector_get(S, nsig) > floor_sv) nsig++;
  size_t np = 0, nx = (size_t)c->order_max;
  size_t *first = vbi__malloc((size_t)norders * sizeof *first);
  gsl_matrix *G = gsl_matrix_calloc(nx, nx), *H = gsl_matrix_calloc(nx, nx);
  if (!st && (!first || !G || !H)) st = VBI_ENOMEM;
  for (size_t a = 0; !st && a < nx; a++) /* U_up^T U_up and U_up^T U_down */
    for (size_t b = 0; b < nx; b++) {
      double g = 0, h = 0;
      for (size_t i = 0; i + l < sl; i++) {
        g += gsl_matrix_get(T, i, a) * gsl_matrix_get(T, i, b);
        h += gsl_matrix_get(T, i, a) * gsl_matrix_get(T, i + l, b);
      }
      gsl_matrix_set(G, a, b, g);
      gsl_matrix_set(H, a, b, h);
    }
  for (int N = c->order_min, o = 0; !st && N <= c->order_max; N += 2, o++) {
    first[o] = np;
    st = order_poles(T, G, H, l, N, dt, c, poles, &np, shapes);
  }
  gsl_matrix_free(G);
  gsl_matrix_free(H);
  /* stable: a pole of the previous order close in f, xi and shape (the
   * closest in f of those is its match, and the chain runs through it) */
  for (size_t i = 0; !st && i < np; i++) poles[i].match = -1, poles[i].chain = 1, poles[i].used = 0;
  for (int o = 1; !st && o < norders; o++) {
    size_t lo = first[o - 1], mid = first[o], hi = o + 1 < norders ? first[o + 1] : np;
    for (size_t i = mid; i < hi; i++) {
      pole_t *p = &poles[i];
      double best = INFINITY;
      for (size_t j = lo; j < mid; j++) {
        pole_t *q = &poles[j];
        double df = fabs(p->f - q->f);
        if (df <= c->tol_f * p->f && fabs(p->xi - q->xi) <= c->tol_xi * p->xi &&
            1 - mac(p->shape, q->shape, l) <= c->tol_mac && df < best) {
          best = df;
          p->match = (long)j;
        }
      }
      if (p->match >= 0) p->chain = poles[p->match].chain + 1;
    }
  }
  /* modes: chains of stable poles through count_min orders in a row or
   * more, each reported once at its end (the pole no longer chain
   * continues), chains ending within tol_f of a longer one dropped */
  for (size_t i = 0; !st && i < np; i++)
    if (poles[i].match >= 0 && poles[i].chain >= c->count_min) poles[poles[i].match].used = 1;
  pole_t **sp = NULL;
  size_t ns = 0;
  for (size_t i = 0; !st && i < np; i++) ns += poles[i].chain >= c->count_min && !poles[i].used;
  double *fv = NULL, *xv = NULL;
  if (!st) {
    fv = vbi__malloc((size_t)norders * sizeof *fv);
    xv = vbi__malloc((size_t)norders * sizeof *xv);
    sp = vbi__malloc((ns ? ns : 1) * sizeof *sp);
    out->poles = vbi__malloc((np ? np : 1) * sizeof *out->poles);
    out->modes = vbi__malloc((ns ? ns : 1) * sizeof *out->modes);
    if (!sp || !out->poles || !out->modes || !fv || !xv) st = VBI_ENOMEM;
  }
  if (!st) {
    size_t k = 0;
    for (size_t i = 0; i < np; i++)
      if (poles[i].chain >= c->count_min && !poles[i].used) sp[k++] = &poles[i];
    size_t nm = 0;
    for (size_t e = 0; e < ns; e++) { /* each chain end: the medians along its chain */
      int len = 0, omin = sp[e]->order;
      for (const pole_t *q = sp[e]; q && len < sp[e]->chain; q = q->match >= 0 ? &poles[q->match] : NULL) {
        fv[len] = q->f;
        xv[len] = q->xi;
        omin = q->order;
        len++;
      }
      vbi_ssi_mode m = {median(fv, (size_t)len), median(xv, (size_t)len), omin, len};
      size_t d = 0;
      while (d < nm && fabs(out->modes[d].f - m.f) > c->tol_f * m.f) d++;
      if (d == nm) out->modes[nm++] = m;
      else if (m.order_count > out->modes[d].order_count) out->modes[d] = m;
    }
    if (nsig == 0) nm = 0; /* nothing above the noise of the correlations: no mode */
    qsort(out->modes, nm, sizeof *out->modes, cmp_mode_f);
    out->nmodes = nm;
    qsort(poles, np, sizeof *poles, cmp_pole); /* matches are indices: sorted only now */
    for (size_t i = 0; i < np; i++)
      out->poles[i] = (vbi_ssi_pole){poles[i].order, poles[i].f, poles[i].xi, poles[i].match >= 0};
    out->npoles = np;
    out->lags = (int)s;
  }
  vbi__free(sp);
  vbi__free(fv);
  vbi__free(xv);
  vbi__free(first);
  vbi__free(mean);
  vbi__free(R);
  vbi__free(poles);
  vbi__free(shapes);
  gsl_matrix_free(T);
  gsl_matrix_free(V);
  gsl_vector_free(S);
  gsl_vector_free(work);
  if (st) vbi_ssi_result_free(out);
  return st;
}

void vbi_ssi_windows_free(vbi_ssi_window *w, size_t count) {
  for (size_t i = 0; w && i < count; i++) vbi_ssi_result_free(&w[i].r);
  vbi__free(w);
}

int vbi_ssi_windows(const double *const *y, size_t nch, size_t n, double dt, const vbi_ssi_config *c, double window,
                    double step, vbi_ssi_window **out, size_t *count) {
  if (!out || !count) return VBI_EINVAL;
  *out = NULL;
  *count = 0;
  if (!y || nch < 1 || nch > VBI_SSI_CHANNELS_MAX || !vbi__positive(dt) || !vbi__positive(window) ||
      !vbi__positive(step))
    return VBI_EINVAL;
  size_t wn = (size_t)floor(window / dt + 0.5), sn = (size_t)floor(step / dt + 0.5);
  if (wn < 2 || wn > n || sn < 1) return VBI_EINVAL;
  if (vbi_ssi_why(c, nch, wn, dt, NULL, 0)) return VBI_EINVAL;
  size_t nw = (n - wn) / sn + 1;
  vbi_ssi_window *w = vbi__calloc(nw, sizeof *w);
  const double **yy = vbi__malloc(nch * sizeof *yy);
  int st = (w && yy) ? VBI_SUCCESS : VBI_ENOMEM;
  for (size_t i = 0; !st && i < nw; i++) {
    for (size_t a = 0; a < nch; a++) yy[a] = y[a] + i * sn;
    w[i].t0 = (double)(i * sn) * dt;
    w[i].t1 = (double)(i * sn + wn - 1) * dt;
    st = vbi_ssi_run(yy, nch, wn, dt, c, &w[i].r);
  }
  vbi__free(yy);
  if (st) {
    vbi_ssi_windows_free(w, nw);
    return st;
  }
  *out = w;
  *count = nw;
  return VBI_SUCCESS;
}
