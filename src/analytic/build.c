/* Construction of the closed form (docs/formulation.md).
 *
 * Mode shape under the load, x = v t, as exponentials in t:
 *   ss:  sin(a v t) = [e^{i a v t} - e^{-i a v t}] / 2i
 *   else cos - sigma sin - P e^{a v (t - T)} - Q e^{-a v t}
 *      = (1+i sigma)/2 e^{i a v t} + (1-i sigma)/2 e^{-i a v t} - P e^{..} - Q e^{..}
 * Bridge: z_n'' + 2 xi w z_n' + w^2 z_n = F_n Phi_n(vt), F_n = -mv g/(mbar A_n),
 *   so z_n = sum_j F_n phi_j e^{-kappa_j tau_j} e[kappa_j, r1, r2](t).
 * Vehicle: y'' + 2 xi_v w_v y' + w_v^2 y = sum_n (w_v^2 z_n + 2 xi_v w_v z_n') Phi_n(vt)
 *   (+ 2 xi_v w_v v Phi_n'(vt) z_n for the total derivative), and every
 *   product of a bridge dd term with a shape piece is again a dd term.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

typedef struct {
  double complex phi, kappa; /* coefficient, exponent (1/s) */
  double tau;                /* origin, s */
  vbi__tag tag;
} piece;

static int shape_pieces(const vbi_roots_mode *m, double v, double T, piece *pc) {
  double av = m->a * v;
  const vbi__tag ti = {1, 0, 0, 0}, tmi = {-1, 0, 0, 0}, tr = {0, 1, 0, 0}, tmr = {0, -1, 0, 0};
  if (m->shape.bc == VBI_BC_SS) {
    pc[0] = (piece){-0.5 * I, I * av, 0.0, ti};
    pc[1] = (piece){0.5 * I, -I * av, 0.0, tmi};
    return 2;
  }
  double sg = m->shape.sigma;
  pc[0] = (piece){0.5 * (1.0 + I * sg), I * av, 0.0, ti};
  pc[1] = (piece){0.5 * (1.0 - I * sg), -I * av, 0.0, tmi};
  pc[2] = (piece){-m->shape.P, av, T, tr};
  pc[3] = (piece){-m->shape.Q, -av, 0.0, tmr};
  return 4;
}

static vbi__tag tag_add(vbi__tag a, vbi__tag b) {
  vbi__tag t = {(signed char)(a.ni + b.ni), (signed char)(a.nr + b.nr),
               (unsigned char)(a.pole | b.pole), (unsigned char)(a.veh | b.veh)};
  return t;
}

/* Free vibration from (y, y') at T with poles r, conj r: Re[2A e^{r(t-T)}]. */
static int free_series(double y, double yd, double complex r, double T, int mode,
                       vbi__tag tag, vbi__series *s) {
  double complex r2 = conj(r), A = (yd - r2 * y) / (r - r2);
  vbi__xterm x = {2.0 * A, r, T, mode, tag};
  return vbi__series_push(s, &x);
}

static int build_mode(vbi_analytic *S, int n) {
  const vbi_roots_mode *m = &S->modes[n - 1];
  const vbi_analytic_params *p = &S->p;
  double T = S->info.T, wv = S->info.omega_v, xv = S->info.xi_v;
  double complex r1 = -m->xi * m->omega + I * m->omega_d, r2 = conj(r1);
  double complex rv1 = vbi__pole(wv, xv), rv2 = conj(rv1);
  const vbi__tag tpole = {0, 0, 1, 0}, tveh = {0, 0, 0, 1};
  piece pc[4];
  int np = shape_pieces(m, p->v, T, pc);
  double F = -p->mv * p->g / (p->bridge.mbar * m->A);
  int status;

  for (int j = 0; j < np; j++) {
    vbi__dd b = {F * pc[j].phi, -pc[j].kappa * pc[j].tau, 3,
                {pc[j].kappa, r1, r2}, {pc[j].tag, tpole, tpole}};
    if ((status = vbi__dd_expand(&b, T, n, &S->bridge[n - 1]))) return status;
    for (int i = 0; i < np; i++) {
      double complex c = b.c * pc[i].phi, ell = b.ell - pc[i].kappa * pc[i].tau;
      double complex damp = 2.0 * xv * wv;
      double complex kt = (p->contact == VBI_CONTACT_TOTAL) ? pc[i].kappa : 0.0;
      vbi__dd va, vb;
      va.nn = 5;
      vb.nn = 4;
      for (int q = 0; q < 3; q++) {
        va.node[q] = b.node[q] + pc[i].kappa;
        va.tag[q] = tag_add(b.tag[q], pc[i].tag);
      }
      va.node[3] = rv1;
      va.node[4] = rv2;
      va.tag[3] = va.tag[4] = tveh;
      /* w_v^2 z_n + 2 xi_v w_v (z_n' [+ v Phi'/Phi z_n]) with
       * D e[k, r1, r2] = r2 e[k, r1, r2] + e[k, r1]. */
      va.c = c * (wv * wv + damp * (r2 + kt));
      va.ell = ell;
      vb.c = c * damp;
      vb.ell = ell;
      vb.node[0] = va.node[0];
      vb.node[1] = va.node[1];
      vb.node[2] = rv1;
      vb.node[3] = rv2;
      vb.tag[0] = va.tag[0];
      vb.tag[1] = va.tag[1];
      vb.tag[2] = vb.tag[3] = tveh;
      if ((status = vbi__dd_expand(&va, T, n, &S->vehicle))) return status;
      if ((status = vbi__dd_expand(&vb, T, n, &S->vehicle))) return status;
    }
  }
  if ((status = vbi__series_merge(&S->bridge[n - 1]))) return status;
  double z = vbi__series_eval(&S->bridge[n - 1], T, 0);
  double zd = vbi__series_eval(&S->bridge[n - 1], T, 1);
  return free_series(z, zd, r1, T, n, tpole, &S->bridge_after[n - 1]);
}

int vbi_analytic_build(const vbi_analytic_params *p, vbi_analytic **out) {
  if (!out) return VBI_EINVAL;
  *out = NULL;
  int status = vbi_analytic_params_check(p);
  if (status) return status;
  vbi_analytic *S = vbi__calloc(1, sizeof *S);
  if (!S) return VBI_ENOMEM;
  S->p = *p;
  vbi_analytic_params_info(p, &S->info);
  S->N = p->modes;
  S->modes = vbi__calloc((size_t)S->N, sizeof *S->modes);
  S->bridge = vbi__calloc((size_t)S->N, sizeof *S->bridge);
  S->bridge_after = vbi__calloc((size_t)S->N, sizeof *S->bridge_after);
  if (!S->modes || !S->bridge || !S->bridge_after) {
    vbi_analytic_free(S);
    return VBI_ENOMEM;
  }
  status = vbi_roots_bridge_modes(p->bc, &p->bridge, S->N, S->modes);
  for (int n = 1; !status && n <= S->N; n++) status = build_mode(S, n);
  if (!status) status = vbi__series_merge(&S->vehicle);
  if (!status) {
    double T = S->info.T;
    double complex rv1 = vbi__pole(S->info.omega_v, S->info.xi_v);
    const vbi__tag tveh = {0, 0, 0, 1};
    double y = vbi__series_eval(&S->vehicle, T, 0), yd = vbi__series_eval(&S->vehicle, T, 1);
    if (!isfinite(y) || !isfinite(yd)) status = VBI_ERANGE;
    else status = free_series(y, yd, rv1, T, 0, tveh, &S->vehicle_after);
  }
  if (status) {
    vbi_analytic_free(S);
    return status;
  }
  *out = S;
  return VBI_SUCCESS;
}

void vbi_analytic_free(vbi_analytic *S) {
  if (!S) return;
  for (int n = 0; n < S->N; n++) {
    if (S->bridge) vbi__series_free(&S->bridge[n]);
    if (S->bridge_after) vbi__series_free(&S->bridge_after[n]);
  }
  vbi__series_free(&S->vehicle);
  vbi__series_free(&S->vehicle_after);
  vbi__free(S->bridge);
  vbi__free(S->bridge_after);
  vbi__free(S->modes);
  vbi__free(S);
}
