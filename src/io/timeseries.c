/* Time series: a time and a value column of a table, checked. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../common/internal.h"
#include "vbi/io.h"

void vbi_io_series_free(vbi_io_series *s) {
  if (!s) return;
  vbi__free(s->t);
  vbi__free(s->x);
  vbi__free(s->line);
  memset(s, 0, sizeof *s);
}

int vbi_io_series_uniform(const vbi_io_series *s, double *dt) {
  if (!s || s->n < 2 || !s->t) return 0;
  double step = (s->t[s->n - 1] - s->t[0]) / (double)(s->n - 1);
  if (dt) *dt = step;
  for (size_t k = 1; k < s->n; k++)
    if (!(fabs((s->t[k] - s->t[k - 1]) - step) <= VBI_IO_STEP_TOL * step)) return 0;
  return 1;
}

static int fail(vbi_io_error *err, size_t line, int status, const char *fmt, double a, double b) {
  if (err) {
    snprintf(err->msg, sizeof err->msg, fmt, a, b);
    err->line = line;
  }
  return status;
}

int vbi_io_series_read(const char *path, const char *tcol, const char *col, size_t min_samples, int uniform,
                       vbi_io_series *s, vbi_io_error *err) {
  if (err) memset(err, 0, sizeof *err);
  if (!s) return VBI_EINVAL;
  memset(s, 0, sizeof *s);
  if (!path || !tcol || !col) return VBI_EINVAL;
  vbi_table tb;
  int st = vbi_io_table_read(path, &tb, err);
  if (st) return st;
  size_t ct = 0, cx = 0, N = tb.nrow, C = tb.ncol;
  if ((st = vbi_io_table_column(&tb, tcol, &ct, err)) || (st = vbi_io_table_column(&tb, col, &cx, err))) {
    vbi_io_table_free(&tb);
    return st;
  }
  if (N < min_samples || N < 2) {
    st = fail(err, 0, VBI_EFORMAT, "%.0f samples, at least %.0f needed", (double)N,
              (double)(min_samples > 2 ? min_samples : 2));
    vbi_io_table_free(&tb);
    return st;
  }
  double t0 = tb.data[ct], step = (tb.data[(N - 1) * C + ct] - t0) / (double)(N - 1);
  for (size_t k = 1; k < N; k++) {
    double tk = tb.data[k * C + ct], tp = tb.data[(k - 1) * C + ct];
    if (!(tk > tp))
      st = fail(err, tb.line[k], VBI_EFORMAT, "time does not increase (step %.9g s, mean step %.9g s)", tk - tp, step);
    else if (uniform && !(fabs((tk - tp) - step) <= VBI_IO_STEP_TOL * step))
      st = fail(err, tb.line[k], VBI_EFORMAT, "non-uniform time step (step %.9g s, mean step %.9g s)", tk - tp, step);
    if (st) {
      vbi_io_table_free(&tb);
      return st;
    }
  }
  s->t = vbi__malloc(N * sizeof *s->t);
  s->x = vbi__malloc(N * sizeof *s->x);
  s->line = vbi__malloc(N * sizeof *s->line);
  if (!s->t || !s->x || !s->line) {
    vbi_io_series_free(s);
    vbi_io_table_free(&tb);
    return fail(err, 0, VBI_ENOMEM, "out of memory", 0, 0);
  }
  for (size_t k = 0; k < N; k++) {
    s->t[k] = tb.data[k * C + ct];
    s->x[k] = tb.data[k * C + cx];
    s->line[k] = tb.line[k];
  }
  s->n = N;
  snprintf(s->column, sizeof s->column, "%s", tb.names[cx]);
  vbi_io_table_free(&tb);
  return VBI_SUCCESS;
}
