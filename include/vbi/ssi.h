/* vbi/ssi.h: covariance-driven stochastic subspace identification
 * (SSI-COV) of modal frequencies and damping ratios from one or more
 * channels, and its short-time form (ST-SSI) on sliding windows.
 *
 * With l channels y_k (mean removed) and s block rows (lags), the output
 * correlations R_i = sum_k y_{k+i} y_k^T / (n - i), i = 1..2s - 1, fill the
 * block Toeplitz matrix T (block (r, c) = R_{s + r - c}, s l x s l).  Its
 * SVD T = U S V^T gives, for each model order N, the observability matrix
 * O = U_N S_N^(1/2); the state matrix is A = O_up^+ O_down (O without its
 * last, and without its first, block row; least squares by SVD, GSL) and
 * C its first block row.  Each eigenvalue mu of A is a pole
 * lambda = ln(mu) / dt: f = |lambda| / 2 pi, xi = -Re(lambda) / |lambda|,
 * mode shape C psi.  A pole is stable when the previous order has one
 * within tol_f in frequency, tol_xi in damping and with MAC above
 * 1 - tol_mac (the closest such is its match); a chain of poles each
 * stable against the one before, through count_min orders in a row or
 * more, is an identified mode.  docs/identification.md derives and checks
 * it.
 */
#ifndef VBI_SSI_H
#define VBI_SSI_H

#include <stddef.h>

#include "vbi/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The two readings. */
#define VBI_SSI_KIND_MAP(X)                                            \
  X(VBI_SSI_COV, "ssi", "covariance-driven SSI over the whole record") \
  X(VBI_SSI_SHORT_TIME, "st-ssi", "SSI on sliding windows of the record (ST-SSI)")

typedef enum { VBI_SSI_KIND_MAP(VBI_ENUM_ID) } vbi_ssi_kind;
enum { VBI_SSI_KIND_COUNT = 0 VBI_SSI_KIND_MAP(VBI_ENUM_ONE) };
const vbi_enum *vbi_ssi_kind_enum(void);
int vbi_ssi_kind_parse(const char *name, vbi_ssi_kind *k);
const char *vbi_ssi_kind_name(vbi_ssi_kind k);

/* Most channels and block rows (the Toeplitz is at most 4096 square). */
#define VBI_SSI_CHANNELS_MAX 64
#define VBI_SSI_SIZE_MAX 4096
/* The highest model order: every even order up to order_max is an N x N
 * nonsymmetric eigenproblem, O(order_max^4) work in all (2 to 4 s at 200
 * on a 2026 core, 45 s at 400). */
#define VBI_SSI_ORDER_MAX 200

typedef struct {
  int order_min, order_max; /* model orders, even, 2 <= order_min <= order_max <= VBI_SSI_ORDER_MAX */
  int lags;            /* block rows s (>= 2; 0: the fewest that reach order_max, and at least 2 periods of f_min) */
  double tol_f;        /* stability: |f - f'| / f, e.g. 0.01 */
  double tol_xi;       /* |xi - xi'| / xi, e.g. 0.05 */
  double tol_mac;      /* 1 - MAC, e.g. 0.02 (one channel: MAC is 1) */
  double xi_max;       /* poles damped more are not physical modes (e.g. 0.2) */
  double f_min, f_max; /* Hz: poles outside are dropped (f_max 0: Nyquist) */
  int count_min;       /* a mode is a chain of stable poles through this many orders in a row (>= 1) */
} vbi_ssi_config;

/* orders 2..40, lags 0 (auto), tol_f 0.01, tol_xi 0.05, tol_mac 0.02,
 * xi_max 0.2, f 0 to Nyquist, count_min 8 (white noise gave no mode in 40
 * seeds at orders up to 40; lower it to catch modes that need high orders,
 * at the risk of noise lines). */
void vbi_ssi_config_default(vbi_ssi_config *c);

/* VBI_SUCCESS or VBI_EINVAL with the reason (naming "order_min",
 * "order_max", "lags", "tol_f", ..., "channels", "samples" or "dt") for
 * nch channels of n samples dt apart: orders even and ordered, order_max
 * at most VBI_SSI_ORDER_MAX and (s - 1) nch, 2s lags fewer than n / 2,
 * the Toeplitz within VBI_SSI_SIZE_MAX, tolerances in (0, 1),
 * 0 <= f_min < f_max. */
int vbi_ssi_why(const vbi_ssi_config *c, size_t nch, size_t n, double dt, char *why, size_t size);

typedef struct {
  int order;
  double f, xi; /* Hz, ratio */
  int stable;
} vbi_ssi_pole;

typedef struct {
  double f, xi;    /* the medians along its chain */
  int order_first; /* the chain's first order */
  int order_count; /* the orders it runs through */
} vbi_ssi_mode;

typedef struct {
  vbi_ssi_pole *poles; /* every physical pole, by order then frequency */
  size_t npoles;
  vbi_ssi_mode *modes; /* by frequency */
  size_t nmodes;
  int lags; /* the block rows used */
} vbi_ssi_result;

/* SSI-COV of y[c][k] (c < nch, k < n, dt s apart).  VBI_EINVAL (config
 * as vbi_ssi_why, NULL arrays, non-finite samples), VBI_ENOMEM,
 * VBI_ENOCONV when an SVD or eigensolve fails.  On failure *out is empty. */
int vbi_ssi_run(const double *const *y, size_t nch, size_t n, double dt, const vbi_ssi_config *c, vbi_ssi_result *out);
void vbi_ssi_result_free(vbi_ssi_result *r);

/* ST-SSI: vbi_ssi_run on windows of `window` s every `step` s from t = 0
 * while the window fits in the record; *out receives count results
 * (free each, then the array, with vbi_ssi_windows_free). */
typedef struct {
  double t0, t1; /* s */
  vbi_ssi_result r;
} vbi_ssi_window;

int vbi_ssi_windows(const double *const *y, size_t nch, size_t n, double dt, const vbi_ssi_config *c, double window,
                    double step, vbi_ssi_window **out, size_t *count);
void vbi_ssi_windows_free(vbi_ssi_window *w, size_t count);

#ifdef __cplusplus
}
#endif
#endif
