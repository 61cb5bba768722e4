/* vbi/analytic.h: the exact closed-form solution of the decoupled VBI model.
 *
 * A damped sprung mass (mv, kv, cv) crosses a damped Euler-Bernoulli beam
 * (L, EI, mbar, xi_b; support bc) at constant speed v, entering at x = 0 at
 * t = 0 and leaving at T = L / v.  Under the paper's assumption |y_v''| << g
 * the bridge modes z_n are forced by the gravity load alone and the vehicle
 * by the bridge motion under it (THEORY.md section 1).
 *
 * Every signal is Re sum_k c_k e^{s_k (t - tau_k)} with tau_k = T for growing
 * terms and 0 otherwise (so |c_k| is the term's largest value on [0, T]),
 * plus, near a resonance, a few confluent terms evaluated without
 * cancellation.  docs/formulation.md derives it.
 *
 * Use: fill vbi_analytic_params (vbi_analytic_params_default gives the paper
 * baseline), vbi_analytic_build once, then evaluate as often as needed (at
 * one time, or on a uniform grid: the fast path), then vbi_analytic_free.
 * A built solution is read-only: evaluating it from several threads at once
 * is safe.
 */
#ifndef VBI_ANALYTIC_H
#define VBI_ANALYTIC_H

#include <stddef.h>

#include "vbi/common.h"
#include "vbi/roots.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How the damper sees the bridge under the wheel. */
typedef enum {
  VBI_CONTACT_PARTIAL = 0, /* partial time derivative z_n' Phi_n(vt): paper */
  VBI_CONTACT_TOTAL = 1    /* total derivative d/dt y_b(vt, t) */
} vbi_contact;

typedef struct {
  vbi_bc bc;
  int modes;         /* N, 1..VBI_MODES_MAX */
  vbi_bridge bridge; /* L (m), EI (N m^2), mbar (kg/m), xi_b */
  double mv;         /* vehicle mass, kg */
  double fv;         /* vehicle frequency, Hz; 0 when kv is given */
  double kv;         /* vehicle stiffness, N/m; 0 when fv is given */
  double xi_v;       /* vehicle damping ratio in [0, 1); used when cv == 0 */
  double cv;         /* vehicle damping, N s/m; 0 when xi_v is given */
  double v;          /* speed, m/s */
  double g;          /* gravitational acceleration, m/s^2 */
  vbi_contact contact;
} vbi_analytic_params;

/* Derived quantities of a valid parameter set. */
typedef struct {
  double kv, cv;   /* N/m, N s/m */
  double omega_v;  /* rad/s */
  double fv;       /* Hz */
  double xi_v;
  double T;        /* crossing time L / v, s */
} vbi_analytic_info;

/* The paper baseline (THEORY.md section 4): ff, 10 modes, partial contact. */
void vbi_analytic_params_default(vbi_analytic_params *p);

/* VBI_SUCCESS, or VBI_EINVAL naming nothing: use vbi_analytic_params_why
 * for a sentence.  Checks: bridge as in vbi_roots_bridge_check; mv, v, g > 0;
 * exactly one of fv > 0 or kv > 0; not both xi_v and cv nonzero; xi_v in
 * [0, 1) (also when derived from cv); modes in 1..VBI_MODES_MAX. */
int vbi_analytic_params_check(const vbi_analytic_params *p);
/* The first reason p is invalid ("" when valid); static storage. */
const char *vbi_analytic_params_why(const vbi_analytic_params *p);
/* Derived kv, cv, omega_v, xi_v and T of valid parameters. */
int vbi_analytic_params_info(const vbi_analytic_params *p, vbi_analytic_info *info);

typedef struct vbi_analytic vbi_analytic;

/* Builds the solution; *out must be released with vbi_analytic_free. */
int vbi_analytic_build(const vbi_analytic_params *p, vbi_analytic **out);
void vbi_analytic_free(vbi_analytic *s);

int vbi_analytic_get_info(const vbi_analytic *s, vbi_analytic_info *info);
/* Mode n (1-based) of the bridge of s. */
int vbi_analytic_get_mode(const vbi_analytic *s, int n, vbi_roots_mode *mode);

/* Displacement (m), velocity (m/s), acceleration (m/s^2). */
typedef struct {
  double y, v, a;
} vbi_state;

/* Vehicle at time t >= 0.  For t > T the vehicle runs on rigid ground
 * (free vibration from its state at T). */
int vbi_analytic_vehicle_at(const vbi_analytic *s, double t, vbi_state *out);
/* Bridge at x in [0, L] and t >= 0 (free vibration after T). */
int vbi_analytic_bridge_at(const vbi_analytic *s, double x, double t,
                           vbi_state *out);

/* Caller arrays for a grid; any pointer may be NULL when not wanted. */
typedef struct {
  double *y, *v, *a;
} vbi_signal;

/* The fast path: samples t_k = k dt, k = 0..n-1 (dt > 0), of the vehicle
 * (veh, may be NULL) and of the bridge at npts points x[] (out[p] for point
 * p), evaluated by a recurrence re-anchored every block of samples. */
int vbi_analytic_grid(const vbi_analytic *s, double dt, size_t n,
                      vbi_signal *veh, size_t npts, const double *x,
                      vbi_signal *out);

/* The same by direct evaluation of every term at every sample (slower;
 * kept as the reference for the recurrence and for the benchmark). */
int vbi_analytic_grid_direct(const vbi_analytic *s, double dt, size_t n,
                             vbi_signal *veh, size_t npts, const double *x,
                             vbi_signal *out);

/* Categories of the terms of the vehicle response (the paper's five and
 * the non-periodic drift). */
typedef enum {
  VBI_TERM_VEHICLE = 0,       /* damped vehicle frequency */
  VBI_TERM_BRIDGE = 1,        /* damped bridge frequency omega_dn */
  VBI_TERM_BRIDGE_PLUS = 2,   /* omega_dn + a_n v */
  VBI_TERM_BRIDGE_MINUS = 3,  /* omega_dn - a_n v */
  VBI_TERM_DRIVING = 4,       /* a_n v */
  VBI_TERM_TWICE_DRIVING = 5, /* 2 a_n v */
  VBI_TERM_DRIFT = 6          /* non-periodic: e^{+-a_n v t}, e^{+-2a_n v t}, constant */
} vbi_term_category;

const char *vbi_term_category_name(vbi_term_category c);

typedef struct {
  int mode;                   /* bridge mode n, 0 for shared terms */
  vbi_term_category category;
  double freq_hz;             /* |Im s| / 2 pi */
  double growth;              /* Re s, 1/s (positive: grows) */
  double amp_y;               /* largest |displacement| of the term on [0, T], m */
  double amp_a;               /* largest |acceleration| of the term on [0, T], m/s^2 */
  int confluent;              /* 1 for a resonant (confluent) group */
} vbi_term;

/* The terms of the vehicle response on the bridge, sorted by frequency.
 * Writes up to cap terms; *count receives the total number. */
int vbi_analytic_vehicle_terms(const vbi_analytic *s, vbi_term *terms,
                               size_t cap, size_t *count);

#ifdef __cplusplus
}
#endif
#endif
