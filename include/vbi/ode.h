/* vbi/ode.h: numerical integration of the VBI equations with GSL odeiv2.
 *
 * The same model as vbi/analytic.h, integrated by the adaptive rk8pd method:
 * the decoupled equations (an independent check of the closed form) or the
 * coupled ones (g replaced by g + y_v'' in the bridge load, no assumption).
 * The vehicle is integrated relative to the contact point, w = y_v - y_b(vt),
 * so its acceleration is not the difference of two large numbers.
 */
#ifndef VBI_ODE_H
#define VBI_ODE_H

#include <stddef.h>

#include "vbi/analytic.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  double tol;  /* relative (and scaled absolute) error per step, e.g. 1e-10 */
  int coupled; /* 0: decoupled (the paper's), 1: coupled */
  /* Optional modal coordinates at every sample (caller arrays of n * modes,
   * row k holding z_1..z_N at t_k; NULL when not wanted). */
  double *z, *zdot;
} vbi_ode_options;

/* Same outputs and sampling as vbi_analytic_grid: t_k = k dt, k < n; for
 * t > T the bridge vibrates freely and the vehicle runs on rigid ground. */
int vbi_ode_solve(const vbi_analytic_params *p, const vbi_ode_options *opt,
                  double dt, size_t n, vbi_signal *veh, size_t npts,
                  const double *x, vbi_signal *out);

#ifdef __cplusplus
}
#endif
#endif
