/* Internal: the built solution object. */
#ifndef VBI_ANALYTIC_INTERNAL_H
#define VBI_ANALYTIC_INTERNAL_H

#include "series.h"
#include "vbi/analytic.h"

struct vbi_analytic {
  vbi_analytic_params p;
  vbi_analytic_info info;
  int N;
  vbi_roots_mode *modes;   /* N */
  vbi__series *bridge;      /* N: z_n(t) on 0 <= t <= T */
  vbi__series *bridge_after; /* N: z_n(t) for t > T (free vibration) */
  vbi__series vehicle;      /* y_v(t) on 0 <= t <= T */
  vbi__series vehicle_after; /* y_v(t) for t > T (rigid ground) */
};

/* Axle count and axle j of parameters, unchecked (params.c). */
size_t vbi__params_naxles(const vbi_analytic_params *p);
void vbi__params_axle(const vbi_analytic_params *p, size_t j, vbi_axle_info *a);

#endif
