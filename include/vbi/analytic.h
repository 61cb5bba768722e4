/* vbi/analytic.h: the exact closed-form solution of the decoupled VBI model.
 *
 * A damped sprung mass (mv, kv, cv) crosses a damped Euler-Bernoulli beam
 * (L, EI, mbar, xi_b; support bc) at constant speed v, entering at x = 0 at
 * t = 0 and leaving at T = L / v.  Under the paper's assumption |y_v''| << g
 * the bridge modes z_n are forced by the gravity load alone and the vehicle
 * by the bridge motion under it (docs/formulation.md derives the model).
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
#define VBI_CONTACT_MAP(X)                                                            \
  X(VBI_CONTACT_PARTIAL, "partial", "partial time derivative dz/dt under the wheel (the paper's)") \
  X(VBI_CONTACT_TOTAL, "total", "total derivative d/dt y_b(vt, t)")

typedef enum { VBI_CONTACT_MAP(VBI_ENUM_ID) } vbi_contact;
enum { VBI_CONTACT_COUNT = 0 VBI_CONTACT_MAP(VBI_ENUM_ONE) };
const vbi_enum *vbi_contact_enum(void);
int vbi_contact_parse(const char *name, vbi_contact *c);
const char *vbi_contact_name(vbi_contact c); /* "?" if invalid */

/* A displacement, velocity or acceleration. */
#define VBI_QUANTITY_MAP(X)                                    \
  X(VBI_QUANTITY_Y, "y", "displacement (m)")                   \
  X(VBI_QUANTITY_V, "v", "velocity (m/s)")                     \
  X(VBI_QUANTITY_A, "a", "acceleration (m/s^2)")

typedef enum { VBI_QUANTITY_MAP(VBI_ENUM_ID) } vbi_quantity;
enum { VBI_QUANTITY_COUNT = 0 VBI_QUANTITY_MAP(VBI_ENUM_ONE) };
const vbi_enum *vbi_quantity_enum(void);
int vbi_quantity_parse(const char *name, vbi_quantity *q);
const char *vbi_quantity_name(vbi_quantity q);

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

/* The paper baseline (docs/formulation.md, section 0): ff, 10 modes,
 * partial contact. */
void vbi_analytic_params_default(vbi_analytic_params *p);

/* VBI_SUCCESS or VBI_EINVAL.  Checks: bc, modes and bridge as in
 * vbi_roots_bridge_why; mv, v, g > 0; exactly one of fv > 0 or kv > 0; not
 * both xi_v and cv nonzero; xi_v in [0, 1) (also when derived from cv);
 * contact valid; every derived quantity (kv, cv, omega_v, T) a finite
 * number > 0 (>= 0 for cv). */
int vbi_analytic_params_check(const vbi_analytic_params *p);
/* The same, with the first reason written to buf (see vbi/common.h: it
 * starts with the field, "bridge.xi_b: must be in [0, 1) (got 1)"; "" when
 * valid).  buf may be NULL. */
int vbi_analytic_params_why(const vbi_analytic_params *p, char *buf, size_t size);
/* Derived kv, cv, omega_v, xi_v and T of valid parameters. */
int vbi_analytic_params_info(const vbi_analytic_params *p, vbi_analytic_info *info);

/* The parameters a study may vary one at a time (vbi sweep, scenario
 * files), with the name users give them and the C field they set. */
#define VBI_FIELD_MAP(X)                                              \
  X(VBI_FIELD_V, "v", "speed (m/s)")                                  \
  X(VBI_FIELD_MV, "mv", "vehicle mass (kg)")                          \
  X(VBI_FIELD_FV, "fv", "vehicle frequency (Hz; clears kv)")          \
  X(VBI_FIELD_KV, "kv", "vehicle stiffness (N/m; clears fv)")         \
  X(VBI_FIELD_XI_V, "xi_v", "vehicle damping ratio (clears cv)")      \
  X(VBI_FIELD_CV, "cv", "vehicle damping (N s/m; clears xi_v)")       \
  X(VBI_FIELD_XI_B, "xi_b", "bridge damping ratio of mode 1")         \
  X(VBI_FIELD_L, "L", "span (m)")                                     \
  X(VBI_FIELD_EI, "EI", "flexural rigidity (N m^2)")                  \
  X(VBI_FIELD_MBAR, "mbar", "bridge mass per length (kg/m)")          \
  X(VBI_FIELD_MODES, "modes", "number of bridge modes (an integer)")

typedef enum { VBI_FIELD_MAP(VBI_ENUM_ID) } vbi_field;
enum { VBI_FIELD_COUNT = 0 VBI_FIELD_MAP(VBI_ENUM_ONE) };
const vbi_enum *vbi_field_enum(void);
int vbi_field_parse(const char *name, vbi_field *f);
const char *vbi_field_name(vbi_field f);
/* The C field f sets, as the *_why messages name it ("bridge.xi_b"). */
const char *vbi_field_path(vbi_field f);

/* Sets field f of p to value (and clears its alternative: kv for fv, fv
 * for kv, cv for xi_v, xi_v for cv).  VBI_EINVAL for an invalid f, or a
 * modes value that is not an integer in 1..VBI_MODES_MAX; nothing else is
 * checked here (vbi_analytic_params_why does). */
int vbi_analytic_params_set(vbi_analytic_params *p, vbi_field f, double value);

typedef struct vbi_analytic vbi_analytic;

/* Builds the solution; *out must be released with vbi_analytic_free.
 * VBI_EINVAL for invalid parameters (*out = NULL), VBI_ENOMEM, VBI_ERANGE
 * when a coefficient of the closed form overflows. */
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
 * (free vibration from its state at T).  VBI_ERANGE if not finite. */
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
 * p), evaluated by a recurrence re-anchored every block of samples.
 * VBI_EINVAL for a bad dt or point, VBI_ENOMEM, VBI_ERANGE when a sample
 * is not finite (the arrays then hold partial results). */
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
#define VBI_TERM_MAP(X)                                                                   \
  X(VBI_TERM_VEHICLE, "vehicle", "damped vehicle frequency")                              \
  X(VBI_TERM_BRIDGE, "bridge", "damped bridge frequency omega_dn")                        \
  X(VBI_TERM_BRIDGE_PLUS, "bridge+driving", "omega_dn + a_n v")                           \
  X(VBI_TERM_BRIDGE_MINUS, "bridge-driving", "omega_dn - a_n v")                          \
  X(VBI_TERM_DRIVING, "driving", "a_n v")                                                 \
  X(VBI_TERM_TWICE_DRIVING, "twice_driving", "2 a_n v")                                   \
  X(VBI_TERM_DRIFT, "drift", "non-periodic: e^{+-a_n v t}, e^{+-2 a_n v t}, constant")

typedef enum { VBI_TERM_MAP(VBI_ENUM_ID) } vbi_term_category;
enum { VBI_TERM_COUNT = 0 VBI_TERM_MAP(VBI_ENUM_ONE) };
const vbi_enum *vbi_term_category_enum(void);
int vbi_term_category_parse(const char *name, vbi_term_category *c);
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
