/* Sums of exponentials: storage, merging and evaluation.
 *
 * Grid evaluation (the fast path): on t_k = k dt, e^{s (t_k - tau)} is the
 * block anchor e^{s (t_b - tau)} times the power (e^{s dt})^(k-b).  The
 * powers are computed once per call for a block of B samples, so every
 * output sample costs two multiply-adds per term, in loops over contiguous
 * samples that the compiler vectorises.  Re-anchoring every block bounds the
 * rounding growth of the powers to ~B ulps and lets terms that have decayed
 * below e^-600 of their peak drop out before they underflow.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "series.h"
#include "vbi/common.h"

#define BLOCK_MAX 256

/* The block kernel is built twice, for AVX2 with FMA (four doubles a
 * register, a multiply-add one instruction) and for the x86-64 baseline
 * (SSE2), and the machine's is taken at each grid.  VBI_NO_CLONES builds
 * the baseline alone (the sanitizer build: CI then tests both). */
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(VBI_NO_CLONES)
#define VBI__V3 1
#else
#define VBI__V3 0
#endif
/* e^E, by exp alone when E is real (no sincos) */
static double complex expc(double complex E) { return cimag(E) == 0 ? exp(creal(E)) : cexp(E); }

#define LOG_DROP (-600.0)
#define LOG_DENORMAL (-700.0)

void vbi__series_free(vbi__series *s) {
  if (!s) return;
  vbi__free(s->x);
  vbi__free(s->c);
  memset(s, 0, sizeof *s);
}

int vbi__series_push(vbi__series *s, const vbi__xterm *x) {
  if (s->nx == s->capx) {
    size_t cap = s->capx ? 2 * s->capx : 16;
    vbi__xterm *nx = vbi__realloc(s->x, cap * sizeof *nx);
    if (!nx) return VBI_ENOMEM;
    s->x = nx;
    s->capx = cap;
  }
  s->x[s->nx++] = *x;
  return VBI_SUCCESS;
}

int vbi__series_reserve(vbi__series *s, size_t n) {
  if (s->capx - s->nx >= n) return VBI_SUCCESS;
  size_t cap = s->nx + n;
  vbi__xterm *nx = vbi__realloc(s->x, cap * sizeof *nx);
  if (!nx) return VBI_ENOMEM;
  s->x = nx;
  s->capx = cap;
  return VBI_SUCCESS;
}

int vbi__series_shrink(vbi__series *s) {
  if (s->nx == s->capx) return VBI_SUCCESS;
  if (s->nx == 0) {
    vbi__free(s->x);
    s->x = NULL;
    s->capx = 0;
    return VBI_SUCCESS;
  }
  vbi__xterm *nx = vbi__realloc(s->x, s->nx * sizeof *nx);
  if (!nx) return VBI_ENOMEM;
  s->x = nx;
  s->capx = s->nx;
  return VBI_SUCCESS;
}

int vbi__series_push_c(vbi__series *s, const vbi__cterm *c) {
  if (s->nc == s->capc) {
    size_t cap = s->capc ? 2 * s->capc : 8;
    vbi__cterm *nc = vbi__realloc(s->c, cap * sizeof *nc);
    if (!nc) return VBI_ENOMEM;
    s->c = nc;
    s->capc = cap;
  }
  s->c[s->nc++] = *c;
  return VBI_SUCCESS;
}

static int cmp_xterm(const void *pa, const void *pb) {
  const vbi__xterm *a = pa, *b = pb;
  double d[3] = {creal(a->s) - creal(b->s), cimag(a->s) - cimag(b->s), a->tau - b->tau};
  for (int i = 0; i < 3; i++) {
    if (d[i] < 0) return -1;
    if (d[i] > 0) return 1;
  }
  return 0;
}

/* A stable sort of the terms in cmp_xterm's order: indices merge-sorted
 * with the comparison inlined, then the terms moved once.  Any stable sort
 * gives the one order (and so the same sums after it); glibc's qsort, a
 * merge sort through a function pointer, was a thirteenth of a sweep's
 * scenario. */
static int sort_xterms(vbi__xterm *x, size_t n) {
  if (n < 2) return VBI_SUCCESS; /* (and x may be NULL) */
  enum { STACK = 256, RUN = 8 };
  size_t si[2 * STACK];
  vbi__xterm st[STACK];
  size_t *a = si;
  vbi__xterm *t = st;
  void *heap = NULL;
  if (n > STACK) {
    size_t bytes = vbi__mul(n, sizeof *t + 2 * sizeof *a);
    if (!bytes || !(heap = vbi__malloc(bytes))) return VBI_ENOMEM;
    t = heap;
    a = (size_t *)(t + n);
  }
  size_t *b = a + n;
  for (size_t i = 0; i < n; i++) a[i] = i;
  for (size_t lo = 0; lo < n; lo += RUN) { /* runs by insertion */
    size_t hi = lo + RUN < n ? lo + RUN : n;
    for (size_t i = lo + 1; i < hi; i++) {
      size_t v = a[i], j = i;
      for (; j > lo && cmp_xterm(&x[a[j - 1]], &x[v]) > 0; j--) a[j] = a[j - 1];
      a[j] = v;
    }
  }
  for (size_t w = RUN; w < n; w *= 2) { /* merged pairwise, the left first on ties */
    for (size_t lo = 0; lo < n; lo += 2 * w) {
      size_t mid = lo + w < n ? lo + w : n, hi = lo + 2 * w < n ? lo + 2 * w : n, i = lo, j = mid, k = lo;
      while (i < mid && j < hi) b[k++] = cmp_xterm(&x[a[j]], &x[a[i]]) < 0 ? a[j++] : a[i++];
      while (i < mid) b[k++] = a[i++];
      while (j < hi) b[k++] = a[j++];
    }
    size_t *swap = a;
    a = b;
    b = swap;
  }
  for (size_t i = 0; i < n; i++) t[i] = x[a[i]];
  memcpy(x, t, n * sizeof *x);
  vbi__free(heap);
  return VBI_SUCCESS;
}

int vbi__series_merge(vbi__series *s) {
  for (size_t i = 0; i < s->nx; i++) {
    vbi__xterm *x = &s->x[i];
    if (cimag(x->s) < 0) {
      x->s = conj(x->s);
      x->c = conj(x->c);
      x->tag.ni = (signed char)-x->tag.ni;
    }
  }
  int status = sort_xterms(s->x, s->nx);
  if (status) return status;
  size_t w = 0;
  for (size_t i = 0; i < s->nx;) {
    vbi__xterm acc = s->x[i];
    size_t j = i + 1;
    for (; j < s->nx && cmp_xterm(&s->x[j], &acc) == 0; j++) {
      acc.c += s->x[j].c;
      if (s->x[j].mode != acc.mode) acc.mode = 0;
    }
    if (cimag(acc.s) == 0) acc.c = creal(acc.c); /* Re[c e^{st}], s real */
    if (acc.c != 0) s->x[w++] = acc;
    i = j;
  }
  s->nx = w;
  return VBI_SUCCESS;
}

double complex vbi__pole(double omega, double xi) { return -xi * omega + I * omega * sqrt(1.0 - xi * xi); }

void vbi__series_eval3(const vbi__series *s, double t, double out[3]) {
  out[0] = out[1] = out[2] = 0.0;
  for (size_t j = 0; j < s->nx; j++) {
    const vbi__xterm *x = &s->x[j];
    double complex E = x->s * (t - x->tau);
    if (creal(E) < LOG_DENORMAL) continue;
    double complex e = x->c * cexp(E);
    out[0] += creal(e);
    out[1] += creal(e * x->s);
    out[2] += creal(e * x->s * x->s);
  }
  for (size_t j = 0; j < s->nc; j++) {
    double v[3];
    vbi__cterm_eval3(&s->c[j], t, v);
    for (int k = 0; k < 3; k++) out[k] += v[k];
  }
}

void vbi__series_eval4_add(const vbi__series *s, double t, double w, double out[4]) {
  for (size_t j = 0; j < s->nx; j++) {
    const vbi__xterm *x = &s->x[j];
    double complex E = x->s * (t - x->tau);
    if (creal(E) < LOG_DENORMAL) continue;
    double complex e = w * x->c * cexp(E);
    for (int k = 0; k < 4; k++, e *= x->s) out[k] += creal(e);
  }
  for (size_t j = 0; j < s->nc; j++) {
    double v[4];
    vbi__cterm_eval4(&s->c[j], t, v);
    for (int k = 0; k < 4; k++) out[k] += w * v[k];
  }
}

double vbi__series_bound(const vbi__series *s, double t0, double t1, int k) {
  if (s->nc) return INFINITY; /* confluent terms: no cheap bound */
  double b = 0;
  for (size_t j = 0; j < s->nx; j++) {
    const vbi__xterm *x = &s->x[j];
    double r = creal(x->s), w = cimag(x->s), e = fmax(r * (t0 - x->tau), r * (t1 - x->tau)); /* the larger end */
    double s2 = r * r + w * w, sk = k % 2 ? sqrt(s2) : 1.0; /* |s|^k by products: this runs per candidate */
    for (int i = 0; i < k / 2; i++) sk *= s2;
    b += sqrt(creal(x->c) * creal(x->c) + cimag(x->c) * cimag(x->c)) * sk * exp(e);
  }
  return b;
}

static double *slot(const vbi__grid_out *o, int k) { return k == 0 ? o->y : (k == 1 ? o->v : o->a); }

/* Confluent terms are few (resonances only): direct evaluation. */
static void grid_cterms(const vbi__series *ser, double dt, size_t k0, size_t k1, const vbi__grid_out *outs,
                        size_t nouts) {
  for (size_t c = 0; c < ser->nc; c++)
    for (size_t i = k0; i < k1; i++) {
      double val[3];
      vbi__cterm_eval3(&ser->c[c], (double)i * dt, val);
      for (size_t o = 0; o < nouts; o++)
        for (int k = 0; k < 3; k++) {
          double *dst = slot(&outs[o], k);
          if (dst) dst[i] += outs[o].weight * val[k];
        }
    }
}

int vbi__series_grid_direct(const vbi__series *ser, double dt, size_t k0, size_t k1, const vbi__grid_out *outs,
                            size_t nouts) {
  for (size_t i = k0; i < k1; i++) {
    double val[3];
    vbi__series_eval3(ser, (double)i * dt, val);
    for (size_t o = 0; o < nouts; o++)
      for (int k = 0; k < 3; k++) {
        double *dst = slot(&outs[o], k);
        if (dst) dst[i] += outs[o].weight * val[k];
      }
  }
  return VBI_SUCCESS;
}

/* The block length for exponents with largest |Re s| dt = maxr: powers
 * stay within e^{+-100}, no overflow, no denormals. */
static size_t block_of(double maxr) {
  size_t B = maxr > 0 ? (size_t)fmin(BLOCK_MAX, floor(100.0 / maxr)) : BLOCK_MAX;
  return B < 1 ? 1 : B;
}

#define POWER_LANES 8
typedef void (*powers_fn)(double complex, double, size_t, double *restrict, double *restrict);
static powers_fn powers_kernel(void);

/* Exponents found by value in an open-addressing table of their indices,
 * where a linear search would be quadratic: a sampled road's 500 000
 * harmonics are as many exponents in one series (1e11 comparisons).  Keys
 * compare with ==, as the searches did (-0 is +0, a NaN never matches). */
#define INDEX_MIN_WORK 4096 /* below this many comparisons the search is cheaper */
typedef struct {
  size_t mask;
  size_t *at; /* 1 + the index into s, 0: empty */
  const double complex *s;
} s_index;

static uint64_t mix64(uint64_t h) { /* splitmix64's finaliser */
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9u;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebu;
  return h ^ (h >> 31);
}

static size_t s_hash(double complex x) {
  double p[2] = {creal(x) + 0.0, cimag(x) + 0.0}; /* -0 + 0 is +0 */
  uint64_t a, b;
  memcpy(&a, &p[0], sizeof a);
  memcpy(&b, &p[1], sizeof b);
  return (size_t)mix64(a ^ mix64(b));
}

/* Room for n keys of s at most half full; 0, or VBI_ENOMEM. */
static int s_index_make(size_t n, const double complex *s, s_index *ix) {
  size_t cap = 16;
  while (cap < 2 * n) {
    if (cap > SIZE_MAX / 4) return VBI_ENOMEM;
    cap *= 2;
  }
  ix->at = vbi__calloc(cap, sizeof *ix->at);
  ix->mask = cap - 1;
  ix->s = s;
  return ix->at ? VBI_SUCCESS : VBI_ENOMEM;
}

/* The index of x in s, or SIZE_MAX; *slot: where it goes when absent. */
static size_t s_index_find(const s_index *ix, double complex x, size_t *slot) {
  size_t h = s_hash(x) & ix->mask;
  while (ix->at[h] && ix->s[ix->at[h] - 1] != x) h = (h + 1) & ix->mask;
  if (slot) *slot = h;
  return ix->at[h] ? ix->at[h] - 1 : SIZE_MAX;
}

void vbi__powers_free(vbi__powers *pw) {
  if (!pw) return;
  vbi__free(pw->s); /* and the steps */
  vbi__free(pw->pr);
  vbi__free(pw->pi);
  vbi__free(pw);
}

int vbi__powers_make(const vbi__series *ser, size_t nser, double dt, size_t max_exponents, size_t max_len,
                     vbi__powers **out) {
  *out = NULL;
  vbi__powers *pw = vbi__calloc(1, sizeof *pw);
  if (!pw) return VBI_ENOMEM;
  /* the exponents, then their steps: a field more (this struct from 40 to
   * 48 bytes) moved glibc's heap so that it trimmed and re-faulted it after
   * every 50-axle run, 25 page faults a run and 15 % of its time */
  pw->s = vbi__malloc(vbi__mul(2 * sizeof *pw->s, max_exponents));
  if (!pw->s) {
    vbi__powers_free(pw);
    return VBI_ENOMEM;
  }
  double maxr = 0;
  size_t terms = 0;
  for (size_t i = 0; i < nser; i++) terms += ser[i].nx;
  s_index ix = {0, NULL, NULL};
  if ((double)terms * (double)(terms < max_exponents ? terms : max_exponents) > INDEX_MIN_WORK &&
      s_index_make(terms < max_exponents ? terms : max_exponents, pw->s, &ix)) {
    vbi__powers_free(pw);
    return VBI_ENOMEM;
  }
  for (size_t i = 0; i < nser; i++)
    for (size_t j = 0; j < ser[i].nx; j++) {
      double complex x = ser[i].x[j].s;
      size_t q = 0, slot = 0;
      if (ix.at) q = s_index_find(&ix, x, &slot) == SIZE_MAX ? pw->n : 0;
      else
        while (q < pw->n && pw->s[q] != x) q++;
      if (q < pw->n) continue;
      if (pw->n == max_exponents) {
        vbi__free(ix.at);
        vbi__powers_free(pw);
        return VBI_SUCCESS;
      }
      if (ix.at) ix.at[slot] = pw->n + 1;
      pw->s[pw->n++] = x;
      maxr = fmax(maxr, fabs(creal(x)) * dt);
    }
  vbi__free(ix.at);
  pw->B = block_of(maxr);
  if (max_len >= 1 && max_len < pw->B) pw->B = max_len; /* no piece is longer: no block either */
  pw->pr = vbi__malloc((pw->n ? pw->n : 1) * pw->B * sizeof *pw->pr);
  pw->pi = vbi__malloc((pw->n ? pw->n : 1) * pw->B * sizeof *pw->pi);
  if (!pw->pr || !pw->pi) {
    vbi__powers_free(pw);
    return VBI_ENOMEM;
  }
  powers_fn fill = powers_kernel();
  for (size_t q = 0; q < pw->n; q++) {
    fill(pw->s[q], dt, pw->B, pw->pr + q * pw->B, pw->pi + q * pw->B);
    if (max_len == 0 || max_len > pw->B) { /* only where a piece spans blocks (a train's short ones do not) */
      double complex sB = pw->s[q] * ((double)pw->B * dt);
      pw->s[pw->n + q] = expc(sB);
    }
  }
  *out = pw;
  return VBI_SUCCESS;
}

/* y[k] += Re(A0 p_k), v[k] += Re(A1 p_k), a[k] += Re(A2 p_k), p_k = pr[k] + i pi[k]:
 * one pass over contiguous samples, vectorised (this file is built with -O3). */
static inline __attribute__((always_inline)) void axpy3(double *restrict y, double *restrict v, double *restrict a,
                                                        const double *restrict A, const double *restrict pr,
                                                        const double *restrict pi, size_t n) {
  const double yr = A[0], yi = A[1], vr = A[2], vi = A[3], ar = A[4], ai = A[5];
  for (size_t k = 0; k < n; k++) {
    double p = pr[k], q = pi[k];
    y[k] += yr * p - yi * q;
    v[k] += vr * p - vi * q;
    a[k] += ar * p - ai * q;
  }
}

/* Real exponents: Re[A p] with p real is Re(A) p, one multiply-add. */
static inline __attribute__((always_inline)) void axpy3r(double *restrict y, double *restrict v, double *restrict a,
                                                         const double *restrict A, const double *restrict pr,
                                                         size_t n) {
  const double yr = A[0], vr = A[2], ar = A[4];
  for (size_t k = 0; k < n; k++) {
    double p = pr[k];
    y[k] += yr * p;
    v[k] += vr * p;
    a[k] += ar * p;
  }
}

/* dst[k] += Re(A p_k) for one output. */
static inline __attribute__((always_inline)) void
axpy1(double *restrict dst, const double *restrict A, const double *restrict pr, const double *restrict pi, size_t n) {
  const double ar = A[0], ai = A[1];
  for (size_t k = 0; k < n; k++) dst[k] += ar * pr[k] - ai * pi[k];
}

static inline __attribute__((always_inline)) void axpy1r(double *restrict dst, const double *restrict A,
                                                         const double *restrict pr, size_t n) {
  const double ar = A[0];
  for (size_t k = 0; k < n; k++) dst[k] += ar * pr[k];
}

/* axpy3 with = for the first term of a block: the scratch needs no clearing
 * pass (measured: clearing it costs the 50-axle bench 10 %). */
static inline __attribute__((always_inline)) void set3(double *restrict y, double *restrict v, double *restrict a,
                                                       const double *restrict A, const double *restrict pr,
                                                       const double *restrict pi, size_t n) {
  const double yr = A[0], yi = A[1], vr = A[2], vi = A[3], ar = A[4], ai = A[5];
  for (size_t k = 0; k < n; k++) {
    double p = pr[k], q = pi[k];
    y[k] = yr * p - yi * q;
    v[k] = vr * p - vi * q;
    a[k] = ar * p - ai * q;
  }
}

static inline __attribute__((always_inline)) void set3r(double *restrict y, double *restrict v, double *restrict a,
                                                        const double *restrict A, const double *restrict pr, size_t n) {
  const double yr = A[0], vr = A[2], ar = A[4];
  for (size_t k = 0; k < n; k++) {
    double p = pr[k];
    y[k] = yr * p;
    v[k] = vr * p;
    a[k] = ar * p;
  }
}

static inline __attribute__((always_inline)) void spread3(double *restrict y, double *restrict v, double *restrict a,
                                                          double w, const double *restrict zy,
                                                          const double *restrict zv, const double *restrict za,
                                                          size_t n) {
  for (size_t k = 0; k < n; k++) {
    y[k] += w * zy[k];
    v[k] += w * zv[k];
    a[k] += w * za[k];
  }
}

static inline __attribute__((always_inline)) void spread1(double *restrict y, double w, const double *restrict z,
                                                          size_t n) {
  for (size_t k = 0; k < n; k++) y[k] += w * z[k];
}

/* w z, w z', w z'' added to every output */
static inline __attribute__((always_inline)) void spread(const vbi__grid_out *outs, size_t nouts, size_t at,
                                                         const double *zy, const double *zv, const double *za,
                                                         size_t n) {
  for (size_t o = 0; o < nouts; o++) {
    const vbi__grid_out *g = &outs[o];
    if (g->y && g->v && g->a) spread3(g->y + at, g->v + at, g->a + at, g->weight, zy, zv, za, n);
    else {
      if (g->y) spread1(g->y + at, g->weight, zy, n);
      if (g->v) spread1(g->v + at, g->weight, zv, n);
      if (g->a) spread1(g->a + at, g->weight, za, n);
    }
  }
}

/* A term live in one block: its powers (pi NULL for a real exponent) and
 * the coefficients of z, z', z'' (re, im), the block anchor folded in. */
typedef struct {
  const double *pr, *pi;
  double A[6];
} live_term;

/* A term's anchor a at the block before block next. */
typedef struct {
  double complex a;
  size_t next;
} anchor;
#define REANCHOR 16

/* The block kernel and the powers, once per instruction set (block.inc). */
#define CHUNK 8
#define BLK_CAT2(x, s) x##_##s
#define BLK_CAT(x, s) BLK_CAT2(x, s)
#define BLK(x) BLK_CAT(x, BLK_SUFFIX)

#define BLK_SUFFIX base
#define BLK_W 2
#define BLK_ATTR
#include "block.inc"
#undef BLK_SUFFIX
#undef BLK_W
#undef BLK_ATTR

#if VBI__V3
#define BLK_SUFFIX v3
#define BLK_W 4
#define BLK_ATTR __attribute__((target("avx2,fma")))
#include "block.inc"
#undef BLK_SUFFIX
#undef BLK_W
#undef BLK_ATTR
#endif

typedef void (*block_fn)(const live_term *, size_t, size_t, size_t, const vbi__grid_out *, size_t);

/* whether the machine runs the AVX2 + FMA build (the CPU's features, read
 * by the compiler's runtime) */
static int have_v3(void) {
#if VBI__V3
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return 0;
#endif
}

#if !VBI__V3 /* the dispatch below names both builds */
#define fused_block_v3 fused_block_base
#define fill_powers_v3 fill_powers_base
#endif

static block_fn block_kernel(void) { return have_v3() ? fused_block_v3 : fused_block_base; }
static powers_fn powers_kernel(void) { return have_v3() ? fill_powers_v3 : fill_powers_base; }

int vbi__series_grid_pw(const vbi__series *ser, double dt, size_t k0, size_t k1, const vbi__grid_out *outs,
                        size_t nouts, const vbi__powers *pw) {
  size_t nx = ser->nx;
  if (k1 <= k0) return VBI_SUCCESS;
  if (nx > 0) {
    vbi__powers *own = NULL;
    if (!pw) {
      int st = vbi__powers_make(ser, 1, dt, nx, k1 - k0, &own);
      if (st) return st;
      if (!own) return VBI_ENOMEM; /* cannot happen: nx exponents at most */
      pw = own;
    }
    /* a piece's few terms on the stack; a road's many harmonics on the
     * heap; their anchors kept only where a piece spans blocks (a train's
     * many short pieces need none) */
    enum { STACK_TERMS = 32 };
    live_term lt_stack[STACK_TERMS], *lt = lt_stack;
    size_t q_stack[STACK_TERMS], *q_of = q_stack; /* each term's powers, found once */
    int spans = k1 - k0 > pw->B;                  /* then the powers have their steps */
    anchor an_stack[STACK_TERMS], *an = spans ? an_stack : NULL;
    if (nx > STACK_TERMS) {
      lt = vbi__malloc(nx * sizeof *lt);
      q_of = vbi__malloc(nx * sizeof *q_of);
      if (spans) an = vbi__malloc(nx * sizeof *an);
      if (!lt || !q_of || (spans && !an)) {
        if (lt != lt_stack) vbi__free(lt);
        if (q_of != q_stack) vbi__free(q_of);
        if (an != an_stack) vbi__free(an);
        vbi__powers_free(own);
        return VBI_ENOMEM;
      }
    }
    size_t B = pw->B;
    block_fn block = block_kernel();
    int status = VBI_SUCCESS;
    s_index ix = {0, NULL, NULL};
    if ((double)nx * (double)pw->n > INDEX_MIN_WORK) {
      status = s_index_make(pw->n, pw->s, &ix);
      for (size_t q = 0; !status && q < pw->n; q++) {
        size_t slot;
        if (s_index_find(&ix, pw->s[q], &slot) == SIZE_MAX) ix.at[slot] = q + 1; /* the first of equals */
      }
    }
    for (size_t j = 0; !status && j < nx; j++) {
      size_t q = 0;
      if (ix.at) {
        q = s_index_find(&ix, ser->x[j].s, NULL);
        if (q == SIZE_MAX) q = pw->n;
      } else {
        while (q < pw->n && pw->s[q] != ser->x[j].s) q++;
      }
      if (q == pw->n) {
        status = VBI_EINVAL;
        break;
      }
      q_of[j] = q;
      if (an) an[j].next = SIZE_MAX;
    }
    vbi__free(ix.at);
    for (size_t kb = k0, blk = 0; !status && kb < k1; kb += B, blk++) {
      size_t nb = (k1 - kb < B) ? k1 - kb : B, nt = 0;
      double tb = (double)kb * dt;
      for (size_t j = 0; j < nx; j++) {
        const vbi__xterm *x = &ser->x[j];
        double complex E = x->s * (tb - x->tau);
        double re = creal(E), G = creal(x->s) * (double)nb * dt;
        /* (comparisons: fmax and fmin were library calls, per term and block) */
        if (re + (G > 0 ? G : 0) < LOG_DROP || re + (G < 0 ? G : 0) < LOG_DENORMAL) continue;
        /* The anchor e^{s (t_b - tau)}: the last block's times e^{s B dt},
         * and every REANCHOR blocks (or when the term comes alive) from
         * the exponential itself (a twelfth of a sweep's scenario was in
         * cexp).  The step's rounding accumulates over at most REANCHOR
         * blocks: under the ~B ulps of the powers, and about the rounding
         * of s (t_b - tau) itself, which the direct anchor has too. */
        double complex a;
        if (an && an[j].next == blk && blk % REANCHOR != 0) a = an[j].a * pw->s[pw->n + q_of[j]];
        else a = expc(E);
        if (an) {
          an[j].a = a;
          an[j].next = blk + 1;
        }
        live_term *t = &lt[nt++];
        t->pr = pw->pr + q_of[j] * B;
        t->pi = cimag(x->s) == 0 ? NULL : pw->pi + q_of[j] * B;
        double complex c = x->c * a;
        for (int k = 0; k < 3; k++, c *= x->s) {
          t->A[2 * k] = creal(c);
          t->A[2 * k + 1] = cimag(c);
        }
      }
      if (nt) block(lt, nt, nb, kb, outs, nouts);
    }
    if (lt != lt_stack) vbi__free(lt);
    if (q_of != q_stack) vbi__free(q_of);
    if (an != an_stack) vbi__free(an);
    vbi__powers_free(own);
    if (status) return status;
  }
  grid_cterms(ser, dt, k0, k1, outs, nouts);
  return VBI_SUCCESS;
}

int vbi__series_grid(const vbi__series *ser, double dt, size_t k0, size_t k1, const vbi__grid_out *outs, size_t nouts) {
  return vbi__series_grid_pw(ser, dt, k0, k1, outs, nouts, NULL);
}
