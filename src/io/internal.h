/* Internal to libvbi: what the readers of files share (src/io and the
 * scenario sets). */
#ifndef VBI_IO_INTERNAL_H
#define VBI_IO_INTERNAL_H

#include "../common/internal.h"
#include "vbi/io.h"

/* Fills err (may be NULL) with the line and the formatted reason, and
 * returns status. */
int vbi__io_fail(vbi_io_error *err, size_t line, int status, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

#endif
