/* vbi/study.h: the pipelines of the toolkit, from a parameter set or a
 * recorded signal to results: records, spectra, identified frequencies,
 * scalar statistics, the paper's scenario study, the decoupling report,
 * and batches of scenarios run in parallel.
 *
 * A study (vbi_study) is the configuration of a reading (window, padding,
 * detrending, interpolation, methods, K modes) bound to an FFT plan for
 * one record length: as in FFTW the plan is the configuration, so the two
 * cannot disagree.  Making one plans (FFTW's planner is not thread-safe:
 * make studies before parallel work); using one (run, spectrum, identify,
 * decoupling) is safe from several threads at once.
 *
 * Records sample t_k = k dt.  A scenario's record is the crossing,
 * 0 <= t_k < T = L / v (the paper's), at the configuration's dt.
 */
#ifndef VBI_STUDY_H
#define VBI_STUDY_H

#include "vbi/analytic.h"
#include "vbi/fft.h"
#include "vbi/io.h"
#include "vbi/ode.h"
#include "vbi/paper.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Most modes read by a study (the length of the result arrays). */
#define VBI_STUDY_MAX_K 10
/* Working memory one run may take when a configuration gives 0. */
#define VBI_STUDY_MAX_BYTES_DEFAULT ((size_t)1 << 30)

/* The two readings of the paper's studies. */
#define VBI_READING_MAP(X)                                                                   \
  X(VBI_READING_REFINED, "refined",                                                          \
    "Hann window, 4x padding, linear detrend, parabolic interpolation, bridge peak, vehicle hump midpoint") \
  X(VBI_READING_PAPER, "paper", "rectangular window, no padding, no detrend, bins, hump trough")

typedef enum { VBI_READING_MAP(VBI_ENUM_ID) } vbi_reading;
enum { VBI_READING_COUNT = 0 VBI_READING_MAP(VBI_ENUM_ONE) };
const vbi_enum *vbi_reading_enum(void);
int vbi_reading_parse(const char *s, vbi_reading *r);
const char *vbi_reading_name(vbi_reading r);

/* Which solver gives a record. */
#define VBI_SOLVER_MAP(X)                                                          \
  X(VBI_SOLVER_EXACT, "exact", "the closed form of the decoupled model")           \
  X(VBI_SOLVER_COUPLED, "coupled", "the coupled equations integrated by GSL odeiv2 rk8pd")

typedef enum { VBI_SOLVER_MAP(VBI_ENUM_ID) } vbi_solver;
enum { VBI_SOLVER_COUNT = 0 VBI_SOLVER_MAP(VBI_ENUM_ONE) };
const vbi_enum *vbi_solver_enum(void);
int vbi_solver_parse(const char *s, vbi_solver *v);
const char *vbi_solver_name(vbi_solver v);

typedef struct {
  double dt;            /* sampling step of computed records, s */
  double sensor;        /* bridge sensor point, fraction of L; NaN: the
                           paper's (vbi_paper_sensor) */
  int K;                /* modes read, 1..VBI_STUDY_MAX_K */
  vbi_window window;
  int pad;              /* zero padding factor, 1..VBI_FFT_MAX_PAD */
  vbi_detrend detrend;
  vbi_interp interp;
  vbi_id_method bridge_method, vehicle_method;
  size_t max_bytes;     /* working memory of one run; 0: VBI_STUDY_MAX_BYTES_DEFAULT */
} vbi_study_config;

/* The refined reading: dt 1e-3, K 5, the paper's sensor, Hann, pad 4,
 * linear detrend, parabolic interpolation, bridge peak, vehicle hump
 * midpoint. */
void vbi_study_config_default(vbi_study_config *c);
/* The paper's reading: rectangular window, no padding, no detrend, bins
 * read without interpolation, trough of the humps. */
void vbi_study_config_paper(vbi_study_config *c);
/* Sets the reading fields (window..vehicle_method) of c, keeping the rest. */
int vbi_study_config_reading(vbi_study_config *c, vbi_reading r);
/* VBI_SUCCESS, or VBI_EINVAL with the first reason in buf, naming the
 * field: "dt", "sensor", "K", "window", "pad", "detrend", "interp",
 * "bridge_method", "vehicle_method". */
int vbi_study_config_why(const vbi_study_config *c, char *buf, size_t size);

/* ---- the study object ---- */

typedef struct vbi_study vbi_study;

/* A study for records of n samples (n >= VBI_FFT_MIN_SAMPLES).
 * VBI_EINVAL for an invalid configuration or n; VBI_ENOMEM when the
 * plan cannot be made or one run would need more than the configuration's
 * max_bytes (vbi_study_bytes).  Not thread-safe (FFTW's planner). */
int vbi_study_create(const vbi_study_config *c, size_t n, vbi_study **out);
void vbi_study_free(vbi_study *s);
const vbi_study_config *vbi_study_get_config(const vbi_study *s);
size_t vbi_study_get_samples(const vbi_study *s);
/* Working memory of one scenario run with a configuration and n samples:
 * three signals and two spectra. */
size_t vbi_study_bytes(const vbi_study_config *c, size_t n);

/* Samples of a scenario's record (0 <= t_k < T at c->dt).  VBI_EINVAL for
 * invalid parameters or configuration; VBI_ENOMEM past VBI_SAMPLES_MAX. */
int vbi_study_samples(const vbi_analytic_params *p, const vbi_study_config *c, size_t *n);
/* Whether a scenario can be run: p and c valid, a vehicle among the
 * axles (its record is the study's), a record of at least
 * VBI_FFT_MIN_SAMPLES samples, and one run within c's max_bytes.  The
 * reason names the fields (vbi/common.h); n may be NULL. */
int vbi_study_scenario_why(const vbi_analytic_params *p, const vbi_study_config *c, size_t *n,
                           char *buf, size_t size);

/* The samples of any record of span seconds at dt (t_k < span; at least
 * one), holding `arrays` arrays of n doubles within max_bytes (0: the
 * default): VBI_SUCCESS with *n, or VBI_EINVAL / VBI_ENOMEM with a reason
 * naming "dt, bridge.L, v" (what sets the count). */
int vbi_study_record_why(double span, double dt, size_t arrays, size_t max_bytes, size_t *n,
                         char *buf, size_t size);
/* The sensor point (fraction of L) a configuration uses for p. */
double vbi_study_sensor(const vbi_analytic_params *p, const vbi_study_config *c);

/* ---- any signal: spectrum and identification ---- */

/* The spectrum of x (the study's n samples at step dt), conditioned as
 * configured.  Statuses of vbi_fft_spectrum. */
int vbi_study_spectrum(const vbi_study *s, const double *x, double dt, vbi_spectrum *out);

/* The first K modes of p's bridge read from x, a signal of the given kind
 * (exact, coupled, measured, another solver's), with the configured
 * method for that kind.  Only p's bc, bridge, modes count and v are used.
 * out: K results; spectrum: the spectrum taken, or NULL. */
int vbi_study_identify(const vbi_study *s, const vbi_analytic_params *p, vbi_signal_kind kind,
                       const double *x, double dt, vbi_id_result *out, vbi_spectrum *spectrum);

/* Every prominent peak of x's spectrum (see vbi_fft_blind), strongest
 * first: up to cap into out, *count the number found. */
int vbi_study_blind(const vbi_study *s, const double *x, double dt, double min_rel_prominence,
                    vbi_blind_peak *out, size_t cap, size_t *count);

/* ---- records ---- */

/* A signal of a scenario: a vehicle, the bridge at x = P L, or the
 * contact point under a vehicle's wheel (exact, or back-calculated from
 * the vehicle's response: vbi_study_contact_estimate), and a quantity.
 * Named as vbi response's columns: "yv", "av2", "ab@0.45", "ac", "ac_est". */
typedef struct {
  vbi_signal_kind kind;
  double P;            /* fraction of L (bridge) */
  vbi_quantity quantity;
  size_t vehicle;      /* which vehicle, 0-based ("av" and "av1" are 0, "av2" is 1) */
  int estimate;        /* contact: back-calculated from the vehicle's y, y', y'' */
} vbi_study_signal;

/* Parses "vehicle", "contact", "contact-est" (each with an optional
 * vehicle number K >= 1: "vehicle2", "contact-est5") or "bridge@P"
 * (quantity untouched), or the column names "yv", "vv", "av", "yc",
 * "vc", "ac" (each with an optional K, and for the contact an optional
 * "_est": "ac2_est"), "yb@P", "vb@P", "ab@P" (quantity set;
 * *has_quantity = 1).  has_quantity may be NULL.  P must be a number in
 * [0, 1]; without "@P" ("bridge", "ab") P is NaN: the caller's default
 * sensor. */
int vbi_study_signal_parse(const char *s, vbi_study_signal *sig, int *has_quantity);
/* The column name ("ab@0.45", the shortest form of P); buf >= 48 bytes. */
int vbi_study_signal_name(const vbi_study_signal *sig, char *buf, size_t size);

/* The record of n samples at dt of the vehicle (veh) and of bridge points
 * x[] (out[]), from the closed form or the coupled integrator (ode: its
 * options, NULL for the defaults; used by VBI_SOLVER_COUPLED only).
 * Statuses of vbi_analytic_grid and vbi_ode_solve. */
int vbi_study_response(const vbi_analytic_params *p, vbi_solver solver, const vbi_ode_options *ode,
                       double dt, size_t n, vbi_signal *veh, size_t npts, const double *x,
                       vbi_signal *out);

/* p with after raised so that a solution built from it covers t_end (a
 * solution on a rough road evaluates its vehicles up to the last exit
 * plus after). */
int vbi_study_params_for(const vbi_analytic_params *p, double t_end, vbi_analytic_params *q);

/* The same for every vehicle: veh is NULL or an array of one signal per
 * vehicle (info.vehicles of them; NULL pointers inside are skipped). */
int vbi_study_response_vehicles(const vbi_analytic_params *p, vbi_solver solver, const vbi_ode_options *ode,
                                double dt, size_t n, vbi_signal *veh, size_t npts, const double *x,
                                vbi_signal *out);

/* The same with the histories of the model's tuned mass dampers: z and
 * stroke NULL or arrays of ntmds signals (z_t and s_t = z_t - y_b(x_t);
 * NULL pointers inside are skipped), from the same solution or the same
 * integration. */
int vbi_study_response_tmds(const vbi_analytic_params *p, vbi_solver solver, const vbi_ode_options *ode, double dt,
                            size_t n, vbi_signal *veh, size_t npts, const double *x, vbi_signal *out, vbi_signal *z,
                            vbi_signal *stroke);

/* The signal-to-noise ratios vbi_study_add_noise takes, dB: +-300 dB is a
 * noise 10^15 times smaller or larger than the signal; past it the noise
 * level leaves the double range for ordinary signals. */
#define VBI_NOISE_SNR_DB_MAX 300.0

/* Adds white Gaussian noise to x[0..n-1] at snr_db = 10 log10(mean x^2 /
 * sigma^2) dB, from GSL's mt19937 seeded with seed (the same seed, the
 * same noise).  VBI_EINVAL for snr_db not in [-VBI_NOISE_SNR_DB_MAX,
 * VBI_NOISE_SNR_DB_MAX], a non-finite sample, a noise level that is not
 * finite, or an all-zero signal (no level to measure against);
 * VBI_ENOMEM. */
int vbi_study_add_noise(double *x, size_t n, double snr_db, unsigned long seed);

/* Two traverses at speeds v1 and v2 over the same road (seed 003 section
 * 2.3): vehicle 1's contact excitation at the same place in both,
 *   P(x) = (y + 2 xi_v y' / w_v + y'' / w_v^2) / L = (u + 2 xi_v u' / w_v) / L
 * (u: the contact point's height, from the vehicle's equation of motion),
 * and the residual dP = P_1 - P_2 at the dimensionless positions x_frac[i]
 * of the vehicle on the span (in [0, 1]), each run evaluated exactly at the
 * time it is there.  The road's part that is left, alpha r'(x) with
 * alpha = 2 xi_v (v1 - v2) / (w_v L) (eq. 10), into road[i] (may be NULL);
 * alpha into *alpha.  VBI_EINVAL for invalid parameters (at either
 * speed), no sprung vehicle, v1 == v2, or a position outside [0, 1]. */
int vbi_study_residual(const vbi_analytic_params *p, double v1, double v2, const double *x_frac, size_t n,
                       double *dP, double *road, double *alpha);
/* The same for vehicle k (0-based) of the model (vehicle 1 above). */
int vbi_study_residual_of(const vbi_analytic_params *p, size_t k, double v1, double v2, const double *x_frac,
                          size_t n, double *dP, double *road, double *alpha);

/* One signal of the exact record into x[0..n-1] (t = k dt). */
int vbi_study_signal_record(const vbi_analytic_params *p, const vbi_study_signal *sig, double dt,
                            size_t n, double *x);
/* The same at t = (k0 + k) dt, k < n. */
int vbi_study_signal_record_at(const vbi_analytic_params *p, const vbi_study_signal *sig, double dt, size_t k0,
                               size_t n, double *x);
/* The samples t = (k0 + k) dt, k < n, of a signal's crossing: from its
 * vehicle's entry for 0 L/v (a vehicle or a contact point), or from the
 * first entry to the last exit (the bridge); k0 dt is the first sample
 * at or after the start.  One vehicle: 0 <= t < T. */
int vbi_study_signal_window(const vbi_analytic_params *p, const vbi_study_signal *sig, double dt, size_t *k0,
                            size_t *n);

/* The contact point of vehicle k on t = i dt, i < n (y, v, a may be
 * NULL): exact (vbi_analytic_contact_at), or, with estimate, back-
 * calculated by vbi_study_contact_estimate from the vehicle's exact
 * y, y', y'' as a user does it from measurements.  The estimate starts
 * where the vehicle starts at rest (t_start, or t = 0 if that is earlier:
 * then from u(0) = y(0), an error that decays as e^{-t/tau}, tau = c/k;
 * where the road starts, u' jumps: a first-order error that decays
 * alike); before its start the vehicle rests on the flat road, u = y. */
int vbi_study_contact_record(const vbi_analytic_params *p, size_t k, int estimate, double dt, size_t n, double *y,
                             double *v, double *a);

/* The contact point's height u, velocity u' and acceleration u'' (into u's
 * arrays; NULL ones skipped) back-calculated from a vehicle's measured
 * displacement y, velocity yd and acceleration ydd on t = i dt, i < n
 * (n >= 6), by its equation of motion (a sprung mass omega_v = sqrt(k/m),
 * xi_v = c / (2 sqrt(k m))):
 *   u + tau u' = q = y + tau y' + y'' / omega_v^2,   tau = 2 xi_v / omega_v,
 * integrated exactly over a cubic through four samples of q from u(0) =
 * u0; u' = (q - u) / tau and u'' = (q' - u') / tau with q' by five-point
 * differences while dt <= tau, else (a lightly damped vehicle, whose 1/tau
 * would magnify u's error) u' and u'' by five- and six-point differences
 * of u (u = q when xi_v = 0).  Fourth order in dt where the contact point
 * is smooth; where u' or u'' jump (the road's start, a wheel entering a
 * moving deck) a local error of first order that the filter forgets as
 * e^{-t/tau}.  VBI_EINVAL for bad arguments, VBI_ENOTFINITE for a sample
 * that is not finite, VBI_ENOMEM. */
int vbi_study_contact_estimate(const double *y, const double *yd, const double *ydd, size_t n, double dt,
                               double omega_v, double xi_v, double u0, vbi_signal *u);

/* The record of a model: from t = 0 to the last exit plus after (s). */
int vbi_study_record_end(const vbi_analytic_params *p, double after, double *t_end);

/* A search step for exact peaks: a tenth of the period of the fastest
 * frequency in the model (the highest damped mode plus its driving
 * frequency a_N v, the stiffest vehicle), s. */
int vbi_study_peak_step(const vbi_analytic_params *p, double *dt);
/* Whether a peak search of p's outputs up to t_end (s) at step dt (0:
 * vbi_study_peak_step's) stays within VBI_ANALYTIC_PEAKS_MAX_SCAN samples:
 * VBI_SUCCESS, or VBI_EINVAL with the reason in buf naming the fields
 * ("modes, dt: ..."; the step of many modes is what makes it long), before
 * any work.  VBI_EINVAL also for invalid p, t_end or dt; VBI_ENOMEM. */
int vbi_study_scan_why(const vbi_analytic_params *p, double t_end, double dt, char *buf, size_t size);

/* The exact extrema of nsig signals over [t0, t1] (vbi_analytic_peaks,
 * from one solution): the bridge at sig[i].P (NaN is refused) or vehicle
 * sig[i].vehicle; dt as vbi_study_peak_step when 0.  out: nsig results. */
int vbi_study_peaks(const vbi_analytic_params *p, const vbi_study_signal *sig, size_t nsig, double t0, double t1,
                    double dt, vbi_peaks *out);

/* How many modes an output needs. */
typedef struct {
  vbi_study_signal signal;
  int modes_peak;    /* fewest N from which max |x| stays within tol of the reference's */
  int modes_history; /* fewest N from which max_t |x_N - x_ref| <= tol max |x_ref| */
  double peak_ref;   /* the reference's max |x| */
} vbi_study_convergence;

/* The convergence of yb@P, ab@P and every vehicle's yv, av (in that
 * order; 2 + 2 vehicles outputs, written up to cap, *count the number)
 * on samples k dt of [0, t_end], against the closed form with
 * modes_ref modes (p->modes is ignored): the N-mode answer is the sum of
 * the first N modal parts of the same solution (vbi_analytic_grid_mode).
 * VBI_EINVAL for bad arguments. */
int vbi_study_converge(const vbi_analytic_params *p, int modes_ref, double tol, double P, double dt, double t_end,
                       vbi_study_convergence *out, size_t cap, size_t *count);

/* max |x_k| over the samples on the bridge (k dt <= T) and over the whole
 * record (either output may be NULL); VBI_ENOTFINITE for NaN or infinity. */
int vbi_study_max_abs(const double *x, size_t n, double dt, double T, double *on_bridge,
                      double *all);
/* The same over the samples with t0 <= k dt <= t1 (a vehicle's time on the bridge). */
int vbi_study_max_abs_between(const double *x, size_t n, double dt, double t0, double t1, double *within,
                              double *all);

/* Vehicle k's wheel on t = i dt, i < n: the contact force it would exert,
 * P + m a_v (N, from its acceleration a; what the decoupling leaves out
 * of the bridge load), into fc, and the road under it, r(x) with
 * x = v (t - t_entry) held at -approach before the approach, into r
 * (0 without a profile).  fc or r may be NULL.  VBI_ERANGE when a contact
 * force leaves the double range. */
int vbi_study_wheel(const vbi_analytic_params *p, size_t k, double dt, size_t n, const double *a, double *fc,
                    double *r);

/* max |a_v| of the exact vehicle over the crossing (samples 0 <= k dt <= T):
 * the decoupling check max|a_v| / g is *max / p->g. */
int vbi_study_crossing_max_av(const vbi_analytic_params *p, double dt, double *max);

/* ---- another solver's record against the exact one ---- */

typedef struct {
  size_t samples;
  double max_abs_error;          /* max |x - exact| */
  double max_rel_error;          /* that over max |exact| */
  double rel_l2_error;           /* ||x - exact|| / ||exact|| */
  double peak_exact, peak_input; /* the values of largest magnitude */
  double peak_time_exact, peak_time_input; /* their times, s */
  int uniform;                   /* steps within VBI_IO_STEP_TOL of the mean */
  int K;                         /* modes compared when uniform */
  vbi_id_result exact[VBI_STUDY_MAX_K], input[VBI_STUDY_MAX_K];
  size_t bad_index;              /* the first time outside the record, on VBI_EINVAL */
} vbi_study_comparison;

/* Compares samples x at strictly increasing times t (n >= 2) with the
 * exact signal sig of p at the same times, on the record: 0 <= t <= the
 * last exit plus after (T + after for one vehicle).  When
 * the times are uniform, also the first K bridge frequencies read from
 * both (the refined reading).  VBI_EINVAL (bad_index set, or SIZE_MAX for
 * a bad argument) when a time lies outside the record or does not
 * increase; VBI_ENOTFINITE for a sample that is not finite; other
 * statuses of the closed form. */
int vbi_study_compare(const vbi_analytic_params *p, const vbi_study_signal *sig, const double *t,
                      const double *x, size_t n, double after, int K, vbi_study_comparison *out);

/* ---- the paper's scenario study ---- */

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

/* The spectra a run takes (bridge at the sensor, vehicle); release both
 * with vbi_spectrum_free. */
typedef struct {
  vbi_spectrum bridge, vehicle;
} vbi_study_spectra;

/* For a parameter set whose record has the study's length: the exact
 * response over the crossing, the spectra of the bridge acceleration at
 * the sensor and of the vehicle acceleration, the first K frequencies
 * read from each, max|a_v|, the largest bridge deflection at the sensor,
 * and the attenuation of the vehicle's peaks from mode 1 to K.
 * spectra: filled when not NULL.  VBI_EINVAL for invalid parameters or a
 * record of another length. */
int vbi_study_run(const vbi_study *s, const vbi_analytic_params *p, vbi_study_result *r,
                  vbi_study_spectra *spectra);
/* vbi_study_run, handing out as well the record it analysed: the vehicle's
 * acceleration av and the deck's displacement yb and acceleration ab at
 * the sensor, vbi_study_get_samples(s) samples each (any may be NULL; on
 * failure their contents are unspecified). */
int vbi_study_run_record(const vbi_study *s, const vbi_analytic_params *p, vbi_study_result *r,
                         vbi_study_spectra *spectra, double *av, double *yb, double *ab);

/* How far the paper's decoupling assumption (|a_v| << g) can be trusted:
 * the decoupled closed form against the coupled equations integrated at
 * tolerance tol (vbi_ode_solve; step limit max_steps, 0 for the default),
 * over the same record. */
typedef struct {
  double d_yv, d_av, d_yb, d_ab;  /* max |coupled - decoupled| / max |decoupled| */
  double df_bridge_pct, df_vehicle_pct; /* largest |shift| of a frequency identified in
                                           both, % (NaN when none is) */
  int lost_bridge, lost_vehicle;  /* modes found in the decoupled signal but not
                                     in the coupled one (smeared by the moving mass) */
  vbi_study_result decoupled, coupled;
} vbi_study_decoupling_report;

int vbi_study_decoupling(const vbi_study *s, const vbi_analytic_params *p, double tol,
                         size_t max_steps, vbi_study_decoupling_report *rep);

/* The parameters of one of the paper's cases (the baseline with the
 * case's changes). */
int vbi_study_paper_case(const vbi_paper_case *c, vbi_analytic_params *p);

/* ---- railway envelopes ---- */

/* One speed of an envelope (vbi_study_envelope). */
typedef struct {
  double v;                   /* speed, m/s */
  double max_yb, t_yb, x_yb;  /* the largest |deck displacement| (m), its time (s) and place (m) */
  double max_ab, t_ab, x_ab;  /* the largest |deck acceleration| (m/s^2), its time and place */
  double static_yb, x_static; /* the largest static |displacement| under the same loads (m), its place */
  double daf;                 /* max_yb / static_yb */
} vbi_study_envelope_row;

/* The envelope of p's crossing at its speed p->v over the record from the
 * first entry to the last exit plus after (s): the extrema of the deck at
 * the npts points P[i] L (P in [0, 1]), or over the whole span (npts = 0:
 * every 1/40 of the span, then a golden-section search in x about the
 * best point), each exact in time (vbi_analytic_peaks, search step dt, 0
 * for vbi_study_peak_step); the exact static maximum under the same static
 * loads (vbi_train_static_max; the single vehicle's is m g) at the same
 * points or over the span; and their ratio. */
int vbi_study_envelope(const vbi_analytic_params *p, const double *P, size_t npts, double after, double dt,
                       vbi_study_envelope_row *out);

/* vbi_study_envelope at each speed v[i] (m/s) into rows[i], in parallel
 * (OpenMP); status[i] (may be NULL) gets each speed's status.  Returns
 * the first failure in speed order, or VBI_SUCCESS. */
int vbi_study_envelope_speeds(const vbi_analytic_params *p, const double *v, size_t nv, const double *P, size_t npts,
                              double after, double dt, vbi_study_envelope_row *rows, int *status);

/* The classic dynamic amplification of one moving force (seed 002 section
 * 6) at the speed parameter alpha = v / (2 f_1 L). */
typedef struct {
  double alpha, v;        /* -, m/s */
  double static_yb;       /* the static maximum at the point of a unit force, m/N */
  double daf_span;        /* max |y| while the force is on the span / static */
  double daf_free;        /* max |y| over one fundamental period after it leaves / static */
  double daf;             /* the larger of the two */
  double daf_one_mode;    /* the same (both phases) with mode 1 alone */
} vbi_study_daf_row;

/* The DAF at x = P L (0 < P < 1) of p's bridge (its bc, modes, damping)
 * under a moving force at alpha; the point's static maximum is exact
 * (vbi_train_static_max), the dynamic ones exact in time. */
int vbi_study_daf(const vbi_analytic_params *p, double P, double alpha, vbi_study_daf_row *out);
/* Whether vbi_study_daf can run: VBI_SUCCESS, or VBI_EINVAL with the
 * reason in buf naming the fields (P, alpha, p's, and "modes" when the
 * peak search of that many modes is past VBI_ANALYTIC_PEAKS_MAX_SCAN). */
int vbi_study_daf_why(const vbi_analytic_params *p, double P, double alpha, char *buf, size_t size);

/* The modes EN 1990 A2 asks a dynamic analysis to include: those up to
 * f_lim = max(30 Hz, 1.5 f_1, f_3), counted among the first cap (>= 3);
 * VBI_ERANGE when all cap modes are below f_lim (a larger cap is needed). */
int vbi_study_frequency_rule(const vbi_analytic_params *p, int cap, int *modes, double *f_lim);

/* ---- batches ---- */

/* One scenario of a batch: called from several threads at once, with the
 * study for its record length and its index; returns a status. */
typedef int (*vbi_study_job)(const vbi_study *s, const vbi_analytic_params *p, size_t index,
                             void *data);

typedef struct {
  vbi_study_job job;
  void *data;     /* passed to job */
  double weight;  /* memory of one job in units of vbi_study_bytes (1 for a run), in (0, 1e6] */
  /* Called after each finished scenario with the count done; calls are
   * serialised.  NULL for none. */
  void (*progress)(size_t done, size_t total, void *data);
  void *progress_data;
} vbi_study_batch_job;

/* Runs job on every scenario ps[0..n-1] in parallel (OpenMP; no more
 * threads at once than the configuration's max_bytes allows), with one
 * study per distinct record length, made first.  status[i] receives each
 * scenario's status (may be NULL), the batch's own when it stops before
 * any (an invalid configuration, out of memory).  Returns VBI_SUCCESS when every one
 * succeeded, else the first failure's status in index order. */
int vbi_study_batch(const vbi_study_config *c, const vbi_analytic_params *ps, size_t n,
                    const vbi_study_batch_job *job, int *status);

/* Ready-made jobs: vbi_study_run into ((vbi_study_result *)data)[index],
 * and vbi_study_decoupling into the reports of a vbi_study_decoupling_jobs. */
int vbi_study_job_run(const vbi_study *s, const vbi_analytic_params *p, size_t index, void *data);
typedef struct {
  double tol;
  size_t max_steps;
  vbi_study_decoupling_report *reports;
} vbi_study_decoupling_jobs;
int vbi_study_job_decoupling(const vbi_study *s, const vbi_analytic_params *p, size_t index,
                             void *data);

/* sizeof of a public struct by its name ("vbi_analytic_params"), 0 for
 * an unknown one: for bindings that mirror the structs (python/vbi). */
size_t vbi_study_abi_sizeof(const char *type);

#ifdef __cplusplus
}
#endif
#endif
