/* Internal to libvbi: what the readers of files share (src/io, the
 * scenario sets, profile specs and axle files). */
#ifndef VBI_IO_INTERNAL_H
#define VBI_IO_INTERNAL_H

#include "../common/internal.h"
#include "vbi/io.h"

/* Fills err (may be NULL) with the line and the formatted reason, and
 * returns status. */
int vbi__io_fail(vbi_io_error *err, size_t line, int status, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* A table reader's refusal of the file path as one reason into why,
 * "FILE:LINE: reason" ("FILE: reason" without a line); with name, a
 * refused cell of that column as "FILE:LINE: name: 'x' is not a number"
 * (the reader's "column 'name': " folded).  Returns status. */
int vbi__io_file_why(const char *path, int status, const vbi_io_error *e, const char *name, char *why, size_t size);

#endif
