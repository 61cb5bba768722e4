/* The FE solver's vehicles: the car and the two-mass vehicle as matrices
 * assembled from their springs and dashpots, and the seed's KTX car. */
#include <math.h>
#include <string.h>

#include "../common/internal.h"
#include "vbi/fe.h"

void vbi_fe_car_ktx(vbi_fe_car *car) {
  if (!car) return;
  *car = (vbi_fe_car){54960, 1131.9e3, 2420, 2593, 2048, 2504e3, 32e3, 2536e3, 57e3, 18.7, 3.0};
}

/* A spring k and dashpot c whose stretch is sum g_i q_i: k g g^T, c g g^T. */
static void element(vbi_fe_vehicle *v, const double *g, double k, double c) {
  for (size_t i = 0; i < v->nq; i++)
    for (size_t j = 0; j < v->nq; j++) {
      v->k[i][j] += k * g[i] * g[j];
      v->c[i][j] += c * g[i] * g[j];
    }
}

int vbi_fe_car_vehicle(const vbi_fe_car *car, double g, vbi_fe_vehicle *out) {
  if (!car || !out) return VBI_EINVAL;
  const double pos[] = {car->Mv, car->Iv, car->ms, car->Is, car->mw, car->k1, car->k2, car->lv, car->lw, g};
  for (size_t i = 0; i < sizeof pos / sizeof pos[0]; i++)
    if (!vbi__positive(pos[i])) return VBI_EINVAL;
  if (!(car->c1 >= 0) || !(car->c2 >= 0) || !isfinite(car->c1) || !isfinite(car->c2)) return VBI_EINVAL;
  vbi_fe_vehicle v;
  memset(&v, 0, sizeof v);
  v.nq = 10;
  v.nw = 4;
  const double m[10] = {car->Mv, car->Iv, car->ms, car->Is, car->ms, car->Is, car->mw, car->mw, car->mw, car->mw};
  memcpy(v.m, m, sizeof m);
  /* a point a m ahead of a body's centre moves y + a theta */
  double a2 = car->lv / 2, b2 = car->lw / 2;
  for (int s = 0; s < 2; s++) { /* secondary: carbody at +-lv/2 over bogie s */
    double gv[10] = {0};
    gv[0] = 1;
    gv[1] = s ? -a2 : a2;
    gv[2 + 2 * s] = -1;
    element(&v, gv, car->k2, car->c2);
    for (int w = 0; w < 2; w++) { /* primary: bogie s at +-lw/2 over its wheel */
      double gw[10] = {0};
      gw[2 + 2 * s] = 1;
      gw[3 + 2 * s] = w ? -b2 : b2;
      gw[6 + 2 * s + w] = -1;
      element(&v, gw, car->k1, car->c1);
    }
  }
  /* wheels from the front: 0, lw, lv, lv + lw behind the first */
  const double off[4] = {0, car->lw, car->lv, car->lv + car->lw};
  double W = (car->Mv / 4 + car->ms / 2 + car->mw) * g;
  for (int w = 0; w < 4; w++) {
    v.wdof[w] = (size_t)(6 + w);
    v.offset[w] = off[w];
    v.load[w] = W;
  }
  *out = v;
  return VBI_SUCCESS;
}

int vbi_fe_two_mass_vehicle(double mb, double kb, double cb, double mw, double g, vbi_fe_vehicle *out) {
  if (!out || !vbi__positive(mb) || !vbi__positive(kb) || !(cb >= 0) || !isfinite(cb) || !(mw >= 0) || !isfinite(mw) ||
      !vbi__positive(g))
    return VBI_EINVAL;
  vbi_fe_vehicle v;
  memset(&v, 0, sizeof v);
  v.nq = 2;
  v.nw = 1;
  v.m[0] = mb;
  v.m[1] = mw;
  const double gs[2] = {1, -1};
  element(&v, gs, kb, cb);
  v.wdof[0] = 1;
  v.load[0] = (mb + mw) * g;
  *out = v;
  return VBI_SUCCESS;
}

double vbi_fe_hertz_coefficient(double R) {
  if (!vbi__positive(R)) return NAN;
  double G = 3.86e-8 * pow(R, -0.115);
  return 1 / (G * sqrt(G));
}
