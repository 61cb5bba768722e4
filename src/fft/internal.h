/* Internal to src/fft. */
#ifndef VBI_FFT_INTERNAL_H
#define VBI_FFT_INTERNAL_H

#include "vbi/fft.h"

/* A spectrum filled by vbi_fft_spectrum (not empty, not freed). */
int vbi__spectrum_ok(const vbi_spectrum *s);

#endif
