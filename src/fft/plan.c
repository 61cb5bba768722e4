/* Plans and spectra (see vbi/fft.h for the scaling). */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <fftw3.h>

#include "vbi/fft.h"

struct vbi_fft_plan {
  size_t n, nfft;
  vbi_window window;
  vbi_detrend detrend;
  double *w; /* n window weights */
  double wsum, w2sum;
  fftw_plan plan;
};

int vbi_fft_window_parse(const char *s, vbi_window *w) {
  if (!s || !w) return VBI_EINVAL;
  if (strcmp(s, "rect") == 0) *w = VBI_WINDOW_RECT;
  else if (strcmp(s, "hann") == 0) *w = VBI_WINDOW_HANN;
  else return VBI_EINVAL;
  return VBI_SUCCESS;
}

int vbi_fft_detrend_parse(const char *s, vbi_detrend *d) {
  if (!s || !d) return VBI_EINVAL;
  if (strcmp(s, "none") == 0) *d = VBI_DETREND_NONE;
  else if (strcmp(s, "mean") == 0) *d = VBI_DETREND_MEAN;
  else if (strcmp(s, "linear") == 0) *d = VBI_DETREND_LINEAR;
  else return VBI_EINVAL;
  return VBI_SUCCESS;
}

const char *vbi_fft_window_name(vbi_window w) {
  return w == VBI_WINDOW_HANN ? "hann" : (w == VBI_WINDOW_RECT ? "rect" : "?");
}

const char *vbi_fft_detrend_name(vbi_detrend d) {
  static const char *const names[] = {"none", "mean", "linear"};
  return ((int)d >= 0 && (int)d <= 2) ? names[d] : "?";
}

int vbi_fft_plan_create(size_t n, int pad, vbi_window window, vbi_detrend detrend,
                        vbi_fft_plan **out) {
  if (!out) return VBI_EINVAL;
  *out = NULL;
  if (n < VBI_FFT_MIN_SAMPLES || pad < 1 || pad > VBI_FFT_MAX_PAD) return VBI_EINVAL;
  if (window != VBI_WINDOW_RECT && window != VBI_WINDOW_HANN) return VBI_EINVAL;
  if ((int)detrend < 0 || (int)detrend > 2) return VBI_EINVAL;
  if (n > ((size_t)1 << 40) / (size_t)pad) return VBI_ENOMEM;
  vbi_fft_plan *p = calloc(1, sizeof *p);
  if (!p) return VBI_ENOMEM;
  p->n = n;
  p->nfft = n * (size_t)pad;
  p->window = window;
  p->detrend = detrend;
  p->w = malloc(n * sizeof *p->w);
  double *in = fftw_malloc(p->nfft * sizeof *in);
  fftw_complex *o = fftw_malloc((p->nfft / 2 + 1) * sizeof *o);
  if (!p->w || !in || !o) {
    fftw_free(in);
    fftw_free(o);
    vbi_fft_plan_free(p);
    return VBI_ENOMEM;
  }
  /* Periodic (DFT-even) Hann, as scipy.signal.get_window('hann', n). */
  for (size_t k = 0; k < n; k++) {
    p->w[k] = window == VBI_WINDOW_HANN ? 0.5 - 0.5 * cos(2.0 * M_PI * (double)k / (double)n) : 1.0;
    p->wsum += p->w[k];
    p->w2sum += p->w[k] * p->w[k];
  }
  /* The planner is not thread-safe; execution with new arrays is. */
  p->plan = fftw_plan_dft_r2c_1d((int)p->nfft, in, o, FFTW_ESTIMATE);
  fftw_free(in);
  fftw_free(o);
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
  free(p->w);
  free(p);
}

size_t vbi_fft_plan_bins(const vbi_fft_plan *p) { return p ? p->nfft / 2 + 1 : 0; }
size_t vbi_fft_plan_nfft(const vbi_fft_plan *p) { return p ? p->nfft : 0; }
size_t vbi_fft_plan_samples(const vbi_fft_plan *p) { return p ? p->n : 0; }

void vbi_spectrum_free(vbi_spectrum *s) {
  if (!s) return;
  free(s->y);
  free(s->amp);
  free(s->psd);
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

int vbi_fft_spectrum(const vbi_fft_plan *p, const double *x, double dt, vbi_spectrum *s) {
  if (!p || !x || !s || !(dt > 0) || !isfinite(dt)) return VBI_EINVAL;
  memset(s, 0, sizeof *s);
  size_t n = p->n, nfft = p->nfft, bins = nfft / 2 + 1;
  for (size_t k = 0; k < n; k++)
    if (!isfinite(x[k])) return VBI_EINVAL;
  double *in = fftw_malloc(nfft * sizeof *in);
  fftw_complex *o = fftw_malloc(bins * sizeof *o);
  s->y = malloc(n * sizeof *s->y);
  s->amp = malloc(bins * sizeof *s->amp);
  s->psd = malloc(bins * sizeof *s->psd);
  if (!in || !o || !s->y || !s->amp || !s->psd) {
    fftw_free(in);
    fftw_free(o);
    vbi_spectrum_free(s);
    return VBI_ENOMEM;
  }
  double a, b;
  trend(x, n, p->detrend, &a, &b);
  for (size_t k = 0; k < n; k++) in[k] = s->y[k] = p->w[k] * (x[k] - a - b * (double)k);
  memset(in + n, 0, (nfft - n) * sizeof *in);
  fftw_execute_dft_r2c(p->plan, in, o);
  for (size_t m = 0; m < bins; m++) {
    double c = (m == 0 || 2 * m == nfft) ? 1.0 : 2.0;
    double mag2 = creal(o[m]) * creal(o[m]) + cimag(o[m]) * cimag(o[m]); /* C99 complex: complex.h precedes fftw3.h */
    s->amp[m] = c * sqrt(mag2) / p->wsum;
    s->psd[m] = c * mag2 * dt / p->w2sum;
  }
  fftw_free(in);
  fftw_free(o);
  s->n = n;
  s->nfft = nfft;
  s->bins = bins;
  s->dt = dt;
  s->df = 1.0 / ((double)nfft * dt);
  s->wsum = p->wsum;
  s->w2sum = p->w2sum;
  return VBI_SUCCESS;
}

int vbi_fft_amplitude_at(const vbi_spectrum *s, double f, double *amp) {
  if (!s || !amp || !s->y || !isfinite(f) || f < 0 || f > 0.5 / s->dt * (1 + 1e-12))
    return VBI_EINVAL;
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
