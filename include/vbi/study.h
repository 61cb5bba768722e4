/* vbi/study.h: one VBI scenario end to end, as the paper's studies use it.
 *
 * For a parameter set: the exact response over the crossing (0 <= t < T,
 * step dt), the spectra of the bridge acceleration at a sensor point and of
 * the vehicle acceleration, the first K bridge frequencies read from each,
 * max|a_v| and the decoupling ratio max|a_v|/g, the largest bridge
 * deflection at the sensor, and the attenuation of the vehicle's PSD peak
 * from mode 1 to mode K (the paper's "PSD drops to 12.7 %").
 *
 * Planning is separate from execution: vbi_study_plan makes the FFTW plan
 * for a scenario's record length; vbi_study_run executes with it and may be
 * called from several threads at once with the same plan.
 */
#ifndef VBI_STUDY_H
#define VBI_STUDY_H

#include "vbi/analytic.h"
#include "vbi/fft.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VBI_STUDY_MAX_K 10

typedef struct {
  double dt;            /* sampling step, s */
  double sensor;        /* bridge sensor point, fraction of L; NaN: the
                           paper's (ff 0.45, fs 0.5, cf 0.25; ss 0.45) */
  int K;                /* modes read, 1..VBI_STUDY_MAX_K */
  vbi_window window;
  int pad;
  vbi_detrend detrend;
  vbi_interp interp;
  vbi_id_method bridge_method, vehicle_method;
} vbi_study_config;

/* The refined reading: dt 1e-3, K 5, Hann, pad 4, linear detrend,
 * parabolic interpolation, bridge peak, vehicle hump midpoint. */
void vbi_study_config_default(vbi_study_config *c);
/* The paper's reading: rectangular window, no padding, no detrend, bins
 * read without interpolation, trough of the humps. */
void vbi_study_config_paper(vbi_study_config *c);
/* The paper's sensor point for a support (fraction of L): ff 0.45, fs 0.5,
 * cf 0.25; for ss, which the paper does not treat, 0.45 (mid-span is a
 * node of every even mode). */
double vbi_study_paper_sensor(vbi_bc bc);

typedef struct {
  int K;
  size_t samples;
  double sensor_x;         /* m */
  vbi_id_result bridge[VBI_STUDY_MAX_K], vehicle[VBI_STUDY_MAX_K];
  double max_err_bridge_pct, max_err_vehicle_pct; /* largest |err| over the K modes */
  double max_av;           /* max |a_v| over the crossing, m/s^2 */
  double max_av_over_g;    /* the decoupling check */
  double max_yb;           /* max |y_b| at the sensor, m */
  double psd_drop_pct;     /* 100 (A_K / A_1)^2 of the vehicle peaks */
} vbi_study_result;

/* Samples of a scenario's record. */
int vbi_study_samples(const vbi_analytic_params *p, const vbi_study_config *c, size_t *n);
/* The plan for that record (not thread-safe: FFTW's planner). */
int vbi_study_plan(const vbi_analytic_params *p, const vbi_study_config *c, vbi_fft_plan **plan);
/* Runs the scenario; plan from vbi_study_plan for the same record length,
 * or NULL to make (and free) one here, which is then not thread-safe. */
int vbi_study_run(const vbi_analytic_params *p, const vbi_study_config *c,
                  const vbi_fft_plan *plan, vbi_study_result *r);

/* The sensor point (fraction of L) a configuration uses for p. */
double vbi_study_sensor(const vbi_analytic_params *p, const vbi_study_config *c);

/* How far the paper's decoupling assumption (|a_v| << g) can be trusted:
 * the decoupled closed form against the coupled equations integrated by
 * vbi_ode_solve at tolerance tol, over the same record. */
typedef struct {
  double d_yv, d_av, d_yb, d_ab;  /* max |coupled - decoupled| / max |decoupled| */
  double df_bridge_pct, df_vehicle_pct; /* largest |shift| of a frequency identified in
                                           both, % (NaN when none is) */
  int lost_bridge, lost_vehicle;  /* modes found in the decoupled signal but not
                                     in the coupled one (smeared by the moving mass) */
  vbi_study_result decoupled, coupled;
} vbi_study_decoupling_report;

/* plan: as for vbi_study_run (NULL makes one here, which is then not
 * thread-safe). */
int vbi_study_decoupling(const vbi_analytic_params *p, const vbi_study_config *c,
                         const vbi_fft_plan *plan, double tol, vbi_study_decoupling_report *rep);

/* The paper's printed values for a support (ff, fs, cf; VBI_ENOTFOUND for
 * ss, which the paper does not treat): Table 1 frequencies, Tables 2-4
 * identified frequencies from the bridge and the vehicle, and the max|a_v|
 * of its section 3. */
typedef struct {
  vbi_bc bc;
  double sensor;     /* fraction of L */
  double f_table1[5], bridge[5], vehicle[5]; /* Hz */
  double max_av;     /* m/s^2 */
} vbi_study_paper_baseline;

int vbi_study_paper(vbi_bc bc, vbi_study_paper_baseline *out);

#ifdef __cplusplus
}
#endif
#endif
