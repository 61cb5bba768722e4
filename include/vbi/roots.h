/* vbi/roots.h: the Euler-Bernoulli beam eigenproblem for four supports.
 *
 * Mode n (n >= 1) of a beam of length L has the root beta_n = a_n L of its
 * characteristic equation and the shape
 *
 *   ss:         Phi(x) = sin(a x)                          A_n = L/2
 *   ff, fs, cf: Phi(x) = cos a x - cosh a x - sigma (sin a x - sinh a x)
 *                      = cos a x - sigma sin a x - P e^{a(x-L)} - Q e^{-a x}
 *                                                          A_n = L
 *
 * with A_n = integral_0^L Phi_n^2 dx.  The split form (second line) is the
 * one evaluated: cosh and sigma sinh reach e^{beta}/2 and cancel, while P and
 * Q are O(1).  Everything here is stable up to VBI_MODES_MAX modes and beyond.
 *
 * Frequencies of a bridge: omega_n = beta_n^2 sqrt(EI / (mbar L^4)) rad/s.
 * Modal damping follows one of three laws (vbi_damping):
 *   mass      xi_n = xi_b omega_1 / omega_n (damping proportional to mass,
 *             constant per length: the paper's);
 *   constant  xi_n = xi_b for every mode (railway practice, EN 1991-2);
 *   rayleigh  C = alpha M + beta K, xi_n = alpha / (2 omega_n) + beta omega_n / 2,
 *             with alpha, beta fitted to two target ratios xi1, xi2 at two
 *             frequencies f1 != f2 (both alpha and beta >= 0).
 * Every xi_n must be below 1 (underdamped modes).
 */
#ifndef VBI_ROOTS_H
#define VBI_ROOTS_H

#include "vbi/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Dimensionless data of one mode; independent of L. */
typedef struct {
  vbi_bc bc;
  int n;                  /* mode number, 1-based */
  double beta;            /* root beta_n = a_n L */
  double sigma;           /* sigma_n (0 for ss) */
  double one_minus_sigma; /* 1 - sigma_n, formed without cancellation */
  double P;               /* (1 - sigma) e^{beta} / 2 (0 for ss) */
  double Q;               /* (1 + sigma) / 2 (0 for ss) */
  double norm;            /* A_n / L: 1/2 for ss, 1 otherwise */
} vbi_roots_shape;

#define VBI_DAMPING_MAP(X)                                                             \
  X(VBI_DAMPING_MASS, "mass", "xi_n = xi_b omega_1 / omega_n (the paper's)")           \
  X(VBI_DAMPING_CONSTANT, "constant", "xi_n = xi_b for every mode (railway practice)") \
  X(VBI_DAMPING_RAYLEIGH, "rayleigh", "alpha M + beta K fitted to two ratios at two frequencies")

typedef enum { VBI_DAMPING_MAP(VBI_ENUM_ID) } vbi_damping;
enum { VBI_DAMPING_COUNT = 0 VBI_DAMPING_MAP(VBI_ENUM_ONE) };
const vbi_enum *vbi_damping_enum(void);
int vbi_damping_parse(const char *name, vbi_damping *d);
const char *vbi_damping_name(vbi_damping d);

/* Bridge properties (SI units). */
typedef struct {
  double L;                /* span, m */
  double EI;               /* flexural rigidity, N m^2 */
  double mbar;             /* mass per length, kg/m */
  double xi_b;             /* damping ratio of mode 1 (mass) or of every mode (constant), in [0, 1) */
  vbi_damping damping;     /* the law; 0 (mass) when left out */
  double f1, xi1, f2, xi2; /* rayleigh: the target ratios xi1 at f1 Hz, xi2 at f2 Hz */
} vbi_bridge;

/* The Rayleigh coefficients (alpha 1/s, beta s) of a bridge's targets. */
int vbi_roots_rayleigh(const vbi_bridge *bridge, double *alpha, double *beta);

/* One mode of a given bridge. */
typedef struct {
  vbi_roots_shape shape;
  double a;       /* wavenumber a_n = beta_n / L, 1/m */
  double A;       /* A_n = integral Phi_n^2 dx, m */
  double omega;   /* undamped circular frequency, rad/s */
  double f;       /* undamped frequency, Hz */
  double xi;      /* modal damping ratio xi_n */
  double omega_d; /* damped circular frequency omega sqrt(1 - xi^2), rad/s */
  double f_d;     /* damped frequency, Hz */
} vbi_roots_mode;

/* The bounded characteristic function of bc at beta (zero at every root):
 *   ss: sin b;  ff: cos b - 1/cosh b;  fs: sin b - cos b tanh b;
 *   cf: cos b + 1/cosh b.
 * Bounded by 2 in magnitude for every real b. */
int vbi_roots_charfn(vbi_bc bc, double beta, double *f);

/* Its derivative with respect to beta (for Newton polishing). */
int vbi_roots_charfn_deriv(vbi_bc bc, double beta, double *df);

/* The asymptotic root: n pi (ss, exact), (2n+1) pi/2 (ff), (4n+1) pi/4 (fs),
 * (2n-1) pi/2 (cf).  The true roots approach it exponentially fast. */
int vbi_roots_asymptote(vbi_bc bc, int n, double *beta);

/* Root n >= 1: bracketed with GSL Brent on the bounded function, then
 * polished by Newton.  VBI_EINVAL for n < 1, an invalid bc or beta NULL;
 * VBI_ENOMEM when GSL cannot allocate its solver. */
int vbi_roots_beta(vbi_bc bc, int n, double *beta);

/* Root, sigma, 1 - sigma, P, Q and norm of mode n. */
int vbi_roots_shape_init(vbi_bc bc, int n, vbi_roots_shape *shape);

/* Mode shape and its x-derivatives at x (m) on a beam of length L (m):
 * d[k] = d^k Phi / dx^k for k = 0..3 (units 1/m^k).  x may be anywhere in
 * [0, L]; outside it the analytic continuation is returned, and
 * VBI_ERANGE where that is not a finite double (nothing is written). */
int vbi_roots_phi(const vbi_roots_shape *shape, double L, double x, double d[4]);

/* Any single derivative order k >= 0 of Phi at x; VBI_ERANGE (nothing
 * written) when the value is not a finite double (a^k or the continuation
 * overflows). */
int vbi_roots_phi_deriv(const vbi_roots_shape *shape, double L, double x, int k, double *value);

/* Checks a bridge: L, EI, mbar > 0 and finite, a damping law from its
 * table, xi_b in [0, 1) (mass, constant) or valid Rayleigh targets. */
int vbi_roots_bridge_check(const vbi_bridge *bridge);

/* The same checks for N modes of support bc, plus bc valid, N in
 * 1..VBI_MODES_MAX and every frequency omega_1..omega_N a normal finite
 * double.  VBI_SUCCESS with buf set to "", or VBI_EINVAL with the first
 * reason in buf (NULL or size 0: no text), naming the field: "bc",
 * "modes", "bridge.L", "bridge.EI", "bridge.mbar", "bridge.xi_b",
 * "bridge.damping", "bridge.rayleigh" (the targets, or an xi_n >= 1 they
 * give at mode 1 or N). */
int vbi_roots_bridge_why(vbi_bc bc, const vbi_bridge *bridge, int N, char *buf, size_t size);

/* 1 when x (m) is a support of a span L with supports bc (x = 0 for every
 * bc, x = L but for the cantilever's free tip): every mode shape is 0
 * there.  0 otherwise, and for an invalid bc. */
int vbi_roots_support_at(vbi_bc bc, double L, double x);

/* Modes 1..N (N <= VBI_MODES_MAX) of a bridge into out[0..N-1]; VBI_ERANGE
 * when a frequency is not finite. */
int vbi_roots_bridge_modes(vbi_bc bc, const vbi_bridge *bridge, int N, vbi_roots_mode *out);

#ifdef __cplusplus
}
#endif
#endif
