/* Plans and spectra (see vbi/fft.h for the scaling). */
#include <complex.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <fftw3.h>

#include "../common/internal.h"
#include "internal.h"

struct vbi_fft_plan {
  size_t n, nfft;
  vbi_window window;
  vbi_detrend detrend;
  double *w; /* n window weights */
  double wsum, w2sum;
  fftw_plan plan;
};

VBI__ENUM_DEFINE(vbi_window, vbi_fft_window, "window", VBI_WINDOW_MAP)
VBI__ENUM_DEFINE(vbi_detrend, vbi_fft_detrend, "detrending", VBI_DETREND_MAP)

/* Plans and spectra hold n conditioned samples and window weights, nfft
 * inputs, bins outputs, amplitude and PSD; FFTW's planner takes about as
 * much again for its twiddles and buffers. */
size_t vbi_fft_bytes(size_t n, int pad) {
  if (pad < 1 || n > VBI_SAMPLES_MAX) return 0;
  size_t nfft = vbi__mul(n, (size_t)pad), bins = nfft / 2 + 1;
  if (!nfft) return 0;
  return 2 * n * sizeof(double) + nfft * sizeof(double) + bins * (sizeof(fftw_complex) + 2 * sizeof(double));
}

int vbi_fft_plan_create(size_t n, int pad, vbi_window window, vbi_detrend detrend, vbi_fft_plan **out) {
  if (!out) return VBI_EINVAL;
  *out = NULL;
  if (n < VBI_FFT_MIN_SAMPLES || pad < 1 || pad > VBI_FFT_MAX_PAD) return VBI_EINVAL;
  if (!vbi__enum_valid(vbi_fft_window_enum(), (int)window)) return VBI_EINVAL;
  if (!vbi__enum_valid(vbi_fft_detrend_enum(), (int)detrend)) return VBI_EINVAL;
  if (n > VBI_SAMPLES_MAX / (size_t)pad) return VBI_ENOMEM;
  /* FFTW aborts when its planner cannot allocate: reserve about what it
   * will take (twiddles and buffers, a few complex arrays of nfft / 2)
   * before planning, and refuse cleanly if that much is not there. */
  size_t reserve = vbi__mul(n * (size_t)pad, 2 * sizeof(fftw_complex));
  void *probe = reserve ? vbi__malloc(reserve) : NULL;
  if (!probe) return VBI_ENOMEM;
  vbi__free(probe);
  vbi_fft_plan *p = vbi__calloc(1, sizeof *p);
  if (!p) return VBI_ENOMEM;
  p->n = n;
  p->nfft = n * (size_t)pad;
  p->window = window;
  p->detrend = detrend;
  p->w = vbi__malloc(n * sizeof *p->w);
  double *in = vbi__aligned_malloc(p->nfft * sizeof *in);
  fftw_complex *o = vbi__aligned_malloc((p->nfft / 2 + 1) * sizeof *o);
  if (!p->w || !in || !o) {
    vbi__aligned_free(in);
    vbi__aligned_free(o);
    vbi_fft_plan_free(p);
    return VBI_ENOMEM;
  }
  /* Periodic (DFT-even) Hann, as scipy.signal.get_window('hann', n). */
  for (size_t k = 0; k < n; k++) {
    p->w[k] = window == VBI_WINDOW_HANN ? 0.5 - 0.5 * cos(2.0 * M_PI * (double)k / (double)n) : 1.0;
    p->wsum += p->w[k];
    p->w2sum += p->w[k] * p->w[k];
  }
  /* The planner is not thread-safe; execution with new arrays is.  The
   * guru64 interface takes sizes beyond INT_MAX. */
  fftw_iodim64 dim = {(ptrdiff_t)p->nfft, 1, 1};
  p->plan = fftw_plan_guru64_dft_r2c(1, &dim, 0, NULL, in, o, FFTW_ESTIMATE);
  vbi__aligned_free(in);
  vbi__aligned_free(o);
  if (!p->plan) {
    vbi_fft_plan_free(p);
    return VBI_ENOMEM;
  }
  *out = p;
  return VBI_SUCCESS;
}

void vbi_fft_plan_free(vbi_fft_plan *p) {
  if (!p) return;
  if (p->plan) fftw_destroy_plan(p->plan);
  vbi__free(p->w);
  vbi__free(p);
}

vbi_window vbi_fft_plan_window(const vbi_fft_plan *p) { return p ? p->window : VBI_WINDOW_RECT; }
vbi_detrend vbi_fft_plan_detrend(const vbi_fft_plan *p) { return p ? p->detrend : VBI_DETREND_NONE; }
int vbi_fft_plan_pad(const vbi_fft_plan *p) { return p ? (int)(p->nfft / p->n) : 0; }
size_t vbi_fft_plan_bins(const vbi_fft_plan *p) { return p ? p->nfft / 2 + 1 : 0; }
size_t vbi_fft_plan_nfft(const vbi_fft_plan *p) { return p ? p->nfft : 0; }
size_t vbi_fft_plan_samples(const vbi_fft_plan *p) { return p ? p->n : 0; }

void vbi_spectrum_free(vbi_spectrum *s) {
  if (!s) return;
  vbi__free(s->y);
  vbi__free(s->amp);
  vbi__free(s->psd);
  memset(s, 0, sizeof *s);
}

/* Least-squares line a + b k through x (or the mean, b = 0). */
static void trend(const double *x, size_t n, vbi_detrend d, double *a, double *b) {
  *a = *b = 0;
  if (d == VBI_DETREND_NONE) return;
  double sx = 0;
  for (size_t k = 0; k < n; k++) sx += x[k];
  double mean = sx / (double)n;
  if (d == VBI_DETREND_MEAN) {
    *a = mean;
    return;
  }
  double kc = 0.5 * (double)(n - 1), skk = 0, skx = 0;
  for (size_t k = 0; k < n; k++) {
    double u = (double)k - kc;
    skk += u * u;
    skx += u * (x[k] - mean);
  }
  *b = skx / skk;
  *a = mean - *b * kc;
}

/* amp = ka |X|, psd = kp |X|^2 over bins [m0, m1): whether all are
 * finite.  One branch-free loop that vectorises (a division, a sqrt and
 * two isfinite a bin were a sixth of a sweep's scenario).  The check is on
 * the bits: both values are >= +0 or NaN, and such a double is finite iff
 * neither its sign bit nor the carry of its exponent field plus one is
 * set (compares kept the SSE2 build's loop scalar). */
static int spectrum_bins(const fftw_complex *o, size_t m0, size_t m1, double ka, double kp, double *restrict amp,
                         double *restrict psd) {
  const double *d = (const double *)o; /* re, im pairs (FFTW's layout): as complex, GCC would not vectorise */
  uint64_t bad = 0;
  for (size_t m = m0; m < m1; m++) {
    double re = d[2 * m], im = d[2 * m + 1], mag2 = re * re + im * im, a = ka * sqrt(mag2), q = kp * mag2;
    amp[m] = a;
    psd[m] = q;
    uint64_t ba, bq;
    memcpy(&ba, &a, sizeof ba);
    memcpy(&bq, &q, sizeof bq);
    bad |= ba | (ba + 0x0010000000000000u) | bq | (bq + 0x0010000000000000u);
  }
  return !(bad >> 63);
}

/* in = y = w (x - a - b k): restrict, so that it vectorises (as one loop
 * writing through two pointers that might alias x it stayed scalar) */
static void condition(const double *restrict x, const double *restrict w, double a, double b, size_t n,
                      double *restrict in, double *restrict y) {
  for (size_t k = 0; k < n; k++) in[k] = y[k] = w[k] * (x[k] - a - b * (double)k);
}

int vbi_fft_spectrum(const vbi_fft_plan *p, const double *x, double dt, vbi_spectrum *s) {
  if (s) memset(s, 0, sizeof *s);
  if (!p || !x || !s || !(dt > 0) || !isfinite(dt)) return VBI_EINVAL;
  size_t n = p->n, nfft = p->nfft, bins = nfft / 2 + 1;
  double df = 1.0 / ((double)nfft * dt);
  if (!isfinite(df)) return VBI_ERANGE;
  if (!vbi__all_finite(x, n)) return VBI_ENOTFINITE;
  double *in = vbi__aligned_malloc(nfft * sizeof *in);
  fftw_complex *o = vbi__aligned_malloc(bins * sizeof *o);
  s->y = vbi__malloc(n * sizeof *s->y);
  s->amp = vbi__malloc(bins * sizeof *s->amp);
  s->psd = vbi__malloc(bins * sizeof *s->psd);
  if (!in || !o || !s->y || !s->amp || !s->psd) {
    vbi__aligned_free(in);
    vbi__aligned_free(o);
    vbi_spectrum_free(s);
    return VBI_ENOMEM;
  }
  double a, b;
  trend(x, n, p->detrend, &a, &b);
  condition(x, p->w, a, b, n, in, s->y);
  memset(in + n, 0, (nfft - n) * sizeof *in);
  fftw_execute_dft_r2c(p->plan, in, o);
  /* c = 2 but at 0 and at the Nyquist bin, if there is one */
  size_t nyq = 2 * (bins - 1) == nfft ? bins - 1 : bins;
  /* (dt / w2sum first: 2 dt overflows for dt near DBL_MAX) */
  int finite = spectrum_bins(o, 1, nyq, 2.0 / p->wsum, 2.0 * (dt / p->w2sum), s->amp, s->psd);
  finite &= spectrum_bins(o, 0, 1, 1.0 / p->wsum, dt / p->w2sum, s->amp, s->psd);
  if (nyq < bins) finite &= spectrum_bins(o, nyq, bins, 1.0 / p->wsum, dt / p->w2sum, s->amp, s->psd);
  vbi__aligned_free(in);
  vbi__aligned_free(o);
  finite &= vbi__all_finite(s->y, n);
  if (!finite) { /* |x| near the top of the double range */
    vbi_spectrum_free(s);
    return VBI_ERANGE;
  }
  s->n = n;
  s->nfft = nfft;
  s->bins = bins;
  s->dt = dt;
  s->df = df;
  s->wsum = p->wsum;
  s->w2sum = p->w2sum;
  return VBI_SUCCESS;
}

int vbi__spectrum_ok(const vbi_spectrum *s) {
  return s && s->y && s->amp && s->psd && s->n >= VBI_FFT_MIN_SAMPLES && s->nfft >= s->n &&
         s->bins == s->nfft / 2 + 1 && vbi__positive(s->dt) && vbi__positive(s->df) && vbi__positive(s->wsum);
}

int vbi_fft_amplitude_at(const vbi_spectrum *s, double f, double *amp) {
  if (!vbi__spectrum_ok(s) || !amp || !isfinite(f) || f < 0 || f > 0.5 / s->dt * (1 + 1e-12)) return VBI_EINVAL;
  /* Phasor recurrence, re-anchored every 256 samples against drift. */
  double th = -2.0 * M_PI * f * s->dt;
  double complex rot = cexp(I * th), sum = 0, e = 1;
  for (size_t k = 0; k < s->n; k++) {
    if ((k & 255) == 0) e = cexp(I * th * (double)k);
    sum += s->y[k] * e;
    e *= rot;
  }
  double nyq = 0.5 / s->dt, c = (f == 0 || fabs(f - nyq) < 1e-12 * nyq) ? 1.0 : 2.0;
  *amp = c * cabs(sum) / s->wsum;
  return VBI_SUCCESS;
}
