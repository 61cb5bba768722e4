/* Axle files (see vbi/train.h): the one reader of the format that the
 * CLI's --axles and --train FILE, scenario plans and Python take. */
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/internal.h"
#include "../io/internal.h"
#include "vbi/io.h"
#include "vbi/train.h"

/* The columns of an axle file and the vbi_axle fields they fill (the
 * library's messages name the fields). */
static const struct {
  const char *name, *field;
  size_t off;
} axle_col[] = {
    {"offset_m", "offset", offsetof(vbi_axle, offset)},
    {"load_N", "load", offsetof(vbi_axle, load)},
    {"mv_kg", "mv", offsetof(vbi_axle, mv)},
    {"fv_hz", "fv", offsetof(vbi_axle, fv)},
    {"kv_N_m", "kv", offsetof(vbi_axle, kv)},
    {"xi_v", "xi_v", offsetof(vbi_axle, xi_v)},
    {"cv_N_s_m", "cv", offsetof(vbi_axle, cv)},
};
enum { AXLE_COLS = sizeof axle_col / sizeof axle_col[0], AXLE_REQUIRED = 2 };

void vbi_train_axles_free(vbi_axle *axles, size_t *lines) {
  vbi__free(axles);
  vbi__free(lines);
}

int vbi_train_axles_read(const char *path, vbi_axle **axles, size_t **lines, size_t *n, char *why, size_t size) {
  if (why && size) why[0] = '\0';
  if (!path || !axles || !n) return VBI_EINVAL;
  *axles = NULL;
  if (lines) *lines = NULL;
  *n = 0;
  vbi_table t;
  vbi_io_error e;
  int st = vbi_io_table_read(path, &t, &e);
  if (st) return vbi__io_file_why(path, st, &e, NULL, why, size);
  const char *names[AXLE_COLS];
  for (size_t i = 0; i < AXLE_COLS; i++) names[i] = axle_col[i].name;
  size_t col[AXLE_COLS];
  if ((st = vbi_io_table_columns(&t, names, AXLE_COLS, AXLE_REQUIRED, col, &e)))
    st = vbi__io_file_why(path, st, &e, NULL, why, size);
  if (!st && t.nrow == 0)
    st = vbi__why(why, size, VBI_EFORMAT, "%s: no axles (one row per axle after the header)", path);
  if (!st && t.nrow > VBI_AXLES_MAX)
    st = vbi__why(why, size, VBI_EFORMAT, "%s: %zu axles, at most %d", path, t.nrow, VBI_AXLES_MAX);
  for (size_t i = 0; !st && i < AXLE_COLS; i++) {
    size_t c;
    if (col[i] == t.ncol) continue;
    st = i < AXLE_REQUIRED ? vbi_io_table_column(&t, names[i], &c, &e)
                           : vbi_io_table_column_optional(&t, names[i], &c, &e);
    if (st) st = vbi__io_file_why(path, st, &e, names[i], why, size);
  }
  vbi_axle *v = NULL;
  size_t *ln = NULL;
  if (!st) {
    v = vbi__calloc(t.nrow, sizeof *v);
    ln = vbi__malloc(t.nrow * sizeof *ln);
    if (!v || !ln) st = vbi__why(why, size, VBI_ENOMEM, "%s: out of memory (%zu axles)", path, t.nrow);
  }
  for (size_t j = 0; !st && j < t.nrow; j++) {
    vbi_axle *x = &v[j];
    for (size_t i = 0; i < AXLE_COLS; i++) {
      double c = col[i] == t.ncol ? 0 : t.data[j * t.ncol + col[i]];
      if (isnan(c)) c = 0; /* an empty optional cell */
      memcpy((char *)x + axle_col[i].off, &c, sizeof c);
    }
    ln[j] = t.line[j];
    /* a moving force: vehicle data would be silently unused */
    for (size_t i = 3; x->mv == 0 && i < AXLE_COLS && !st; i++) {
      double c;
      memcpy(&c, (const char *)x + axle_col[i].off, sizeof c);
      if (c != 0)
        st = vbi__why(why, size, VBI_EFORMAT, "%s:%zu: %s: given for a moving force (mv_kg empty or 0)", path,
                      t.line[j], names[i]);
    }
  }
  if (st) {
    vbi_train_axles_free(v, ln);
  } else {
    *axles = v;
    *n = t.nrow;
    if (lines) *lines = ln;
    else vbi__free(ln);
  }
  vbi_io_table_free(&t);
  return st;
}

int vbi_train_axles_why(const char *path, const size_t *lines, size_t n, const char *msg, char *out, size_t size) {
  const char *colon = msg ? strstr(msg, ": ") : NULL;
  if (!path || !lines || !colon || strncmp(msg, "axles[", 6)) return 0;
  char *end;
  errno = 0;
  unsigned long j = strtoul(msg + 6, &end, 10);
  if (errno || *end != ']' || j >= n) return 0;
  char fields[300] = "";
  size_t k = 0;
  const char *p = msg, *pending = "";
  while (p < colon) {
    char pre[48];
    int w = snprintf(pre, sizeof pre, "axles[%lu].", j);
    if (w < 0 || strncmp(p, pre, (size_t)w)) return 0; /* another axle, or not a field list */
    p += w;
    const char *e = colon, *an = strstr(p, " and "), *cm = strstr(p, ", ");
    if (an && an < e) e = an;
    if (cm && cm < e) e = cm;
    const char *name = NULL;
    for (size_t i = 0; i < AXLE_COLS && !name; i++)
      if (strlen(axle_col[i].field) == (size_t)(e - p) && !strncmp(axle_col[i].field, p, (size_t)(e - p)))
        name = axle_col[i].name;
    if (!name) return 0;
    if (k < sizeof fields) {
      int m = snprintf(fields + k, sizeof fields - k, "%s%s", pending, name);
      if (m > 0) k += (size_t)m;
    }
    pending = e == an ? " and " : ", ";
    p = e == colon ? colon : e + strlen(pending);
  }
  snprintf(out, size, "%s:%zu: %s%s", path, lines[j], fields, colon);
  return 1;
}
