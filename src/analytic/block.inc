/* The grid's block kernel and the powers it reads: a template that
 * series.c includes once per instruction set.  BLK(name) names this
 * build's functions, BLK_W is its vector width in doubles and BLK_ATTR its
 * target attribute; the scalar helpers (axpy3, set3, spread, ..) are inlined into
 * it and vectorised for its target. */

/* m^k, m = e^{s dt}, k < B: the first POWER_LANES one after another, then
 * each from the one POWER_LANES before (p_{k+8} = p_k m^8): eight
 * independent chains that vectorise, where one chain waited on every
 * multiply (and the rounding grows with k / 8, not k). */
BLK_ATTR static void BLK(fill_powers)(double complex s, double dt, size_t B, double *restrict pr, double *restrict pi) {
  double complex m = cexp(s * dt), p = 1;
  size_t k = 0;
  for (; k < B && k < POWER_LANES; k++) {
    pr[k] = creal(p);
    pi[k] = cimag(p);
    p *= m;
  }
  const double Mr = creal(p), Mi = cimag(p); /* m^8 */
  for (; k < B; k++) {
    double a = pr[k - POWER_LANES], b = pi[k - POWER_LANES];
    pr[k] = a * Mr - b * Mi;
    pi[k] = a * Mi + b * Mr;
  }
}

/* BLK_W doubles, one register of the target; CHUNK / BLK_W per sum */
typedef double BLK(vd) __attribute__((vector_size(8 * BLK_W)));
#define NV (CHUNK / BLK_W)

/* unaligned, by memcpy */
static inline __attribute__((always_inline)) BLK_ATTR void BLK(addv)(double *p, double w, const BLK(vd) * z) {
  BLK(vd) x;
  memcpy(&x, p, sizeof x);
  x += w * *z;
  memcpy(p, &x, sizeof x);
}

/* Several terms over CHUNK samples: z, z', z'' summed in registers, term
 * after term, then w z added to every output.  (A scratch of the block's
 * z, written and read back for every term, made the loop bound by its
 * stores and spills: 2.4 cycles a term-sample.) */
static inline __attribute__((always_inline)) BLK_ATTR void
BLK(chunk)(const live_term *lt, size_t nt, size_t at, size_t k0, const vbi__grid_out *outs, size_t nouts) {
  BLK(vd) y[NV] = {{0}}, v[NV] = {{0}}, a[NV] = {{0}};
  for (size_t j = 0; j < nt; j++) {
    const live_term *t = &lt[j];
    const double *pr = t->pr + k0;
    for (int l = 0; l < NV; l++) {
      BLK(vd) p;
      memcpy(&p, pr + BLK_W * l, sizeof p);
      y[l] += t->A[0] * p;
      v[l] += t->A[2] * p;
      a[l] += t->A[4] * p;
    }
    if (t->pi)
      for (int l = 0; l < NV; l++) {
        BLK(vd) q;
        memcpy(&q, t->pi + k0 + BLK_W * l, sizeof q);
        y[l] -= t->A[1] * q;
        v[l] -= t->A[3] * q;
        a[l] -= t->A[5] * q;
      }
  }
  for (size_t o = 0; o < nouts; o++) {
    const vbi__grid_out *g = &outs[o];
    double w = g->weight;
    for (int l = 0; l < NV; l++) {
      if (g->y) BLK(addv)(g->y + at + BLK_W * l, w, &y[l]);
      if (g->v) BLK(addv)(g->v + at + BLK_W * l, w, &v[l]);
      if (g->a) BLK(addv)(g->a + at + BLK_W * l, w, &a[l]);
    }
  }
}

/* the block's last n < CHUNK samples, the same sums */
static inline __attribute__((always_inline)) BLK_ATTR void
BLK(tail)(const live_term *lt, size_t nt, size_t at, size_t k0, size_t n, const vbi__grid_out *outs, size_t nouts) {
  double zy[CHUNK], zv[CHUNK], za[CHUNK];
  for (size_t j = 0; j < nt; j++) {
    const live_term *t = &lt[j];
    if (j == 0) {
      if (t->pi) set3(zy, zv, za, t->A, t->pr + k0, t->pi + k0, n);
      else set3r(zy, zv, za, t->A, t->pr + k0, n);
    } else if (t->pi) axpy3(zy, zv, za, t->A, t->pr + k0, t->pi + k0, n);
    else axpy3r(zy, zv, za, t->A, t->pr + k0, n);
  }
  spread(outs, nouts, at, zy, zv, za, n);
}

/* One block of nb samples from kb: one term (free vibration) straight
 * into each output; several, CHUNK samples at a time (BLK(chunk)). */
BLK_ATTR static void BLK(fused_block)(const live_term *lt, size_t nt, size_t nb, size_t kb, const vbi__grid_out *outs,
                                      size_t nouts) {
  if (nt == 1) {
    for (size_t o = 0; o < nouts; o++) {
      const vbi__grid_out *g = &outs[o];
      double A[6];
      for (int i = 0; i < 6; i++) A[i] = g->weight * lt->A[i];
      if (g->y && g->v && g->a) {
        if (lt->pi) axpy3(g->y + kb, g->v + kb, g->a + kb, A, lt->pr, lt->pi, nb);
        else axpy3r(g->y + kb, g->v + kb, g->a + kb, A, lt->pr, nb);
        continue;
      }
      for (int i = 0; i < 3; i++) {
        double *dst = slot(g, i);
        if (dst && lt->pi) axpy1(dst + kb, A + 2 * i, lt->pr, lt->pi, nb);
        else if (dst) axpy1r(dst + kb, A + 2 * i, lt->pr, nb);
      }
    }
    return;
  }
  size_t k = 0;
  for (; k + CHUNK <= nb; k += CHUNK) BLK(chunk)(lt, nt, kb + k, k, outs, nouts);
  if (k < nb) BLK(tail)(lt, nt, kb + k, k, nb - k, outs, nouts);
}

#undef NV
