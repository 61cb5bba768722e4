/* The allocator of libvbi (see internal.h).  Nothing else lives in this
 * file, so that a test can supply these symbols instead. */
#include <stdlib.h>

#include <fftw3.h>

#include "internal.h"

void *vbi__malloc(size_t size) { return malloc(size ? size : 1); }
void *vbi__calloc(size_t count, size_t size) { return calloc(count ? count : 1, size ? size : 1); }
void *vbi__realloc(void *p, size_t size) { return realloc(p, size ? size : 1); }
void vbi__free(void *p) { free(p); }
void *vbi__aligned_malloc(size_t size) { return fftw_malloc(size ? size : 1); }
void vbi__aligned_free(void *p) { fftw_free(p); }
