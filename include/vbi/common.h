/* vbi/common.h: status codes, version and shared types of libvbi.
 *
 * Every libvbi function that can fail returns one of these codes (0 is
 * success) and writes its results through pointers; none calls exit or
 * abort.  vbi_strerror gives a short English reason for a code.
 */
#ifndef VBI_COMMON_H
#define VBI_COMMON_H

#ifdef __cplusplus
extern "C" {
#endif

#define VBI_VERSION "0.1.0"

enum {
  VBI_SUCCESS = 0,
  VBI_EINVAL = 1,   /* an argument is out of its domain */
  VBI_ENOMEM = 2,   /* allocation failed or the request is too large */
  VBI_ENOCONV = 3,  /* an iterative method did not converge */
  VBI_ERANGE = 4,   /* a result would overflow or is not finite */
  VBI_EIO = 5,      /* reading or writing a file failed */
  VBI_EFORMAT = 6,  /* malformed input data */
  VBI_ENOTFOUND = 7 /* a requested item (peak, column) is not there */
};

/* Short description of a status code; never NULL. */
const char *vbi_strerror(int status);

/* Support conditions (x = 0 / x = L). */
typedef enum {
  VBI_BC_SS = 0, /* pinned / pinned */
  VBI_BC_FF = 1, /* fixed / fixed */
  VBI_BC_FS = 2, /* fixed / pinned */
  VBI_BC_CF = 3  /* fixed / free (cantilever) */
} vbi_bc;

#define VBI_BC_COUNT 4

/* Parse "ss", "ff", "fs" or "cf"; VBI_EINVAL for anything else. */
int vbi_bc_parse(const char *name, vbi_bc *bc);
/* "ss", "ff", "fs", "cf"; "?" for an invalid value. */
const char *vbi_bc_name(vbi_bc bc);
/* Human-readable support description, e.g. "fixed-fixed". */
const char *vbi_bc_describe(vbi_bc bc);

/* Largest number of modes any part of the toolkit accepts. */
#define VBI_MODES_MAX 1000

#ifdef __cplusplus
}
#endif
#endif
