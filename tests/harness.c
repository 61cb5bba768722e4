/* Test harness state is per test process; tests are single-threaded. */
#include "harness.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

static int n_pass, n_fail;

static void report(const char *fmt, va_list ap) {
  fputs("FAIL: ", stdout);
  vprintf(fmt, ap);
  fputc('\n', stdout);
}

int th_check(int ok, const char *fmt, ...) {
  if (ok) {
    n_pass++;
    return 1;
  }
  n_fail++;
  va_list ap;
  va_start(ap, fmt);
  report(fmt, ap);
  va_end(ap);
  return 0;
}

int th_close(double obs, double exp, double rtol, double atol, const char *fmt, ...) {
  double err = fabs(obs - exp);
  int ok = isfinite(obs) && isfinite(exp) && err <= atol + rtol * fabs(exp);
  if (ok) {
    n_pass++;
    return 1;
  }
  n_fail++;
  va_list ap;
  va_start(ap, fmt);
  report(fmt, ap);
  va_end(ap);
  printf("      observed %.17g\n      expected %.17g\n      |diff| %.3g "
         "(allowed %.3g)\n",
         obs, exp, err, atol + rtol * fabs(exp));
  return 0;
}

int th_small(double obs, double bound, const char *fmt, ...) {
  int ok = isfinite(obs) && fabs(obs) <= bound;
  if (ok) {
    n_pass++;
    return 1;
  }
  n_fail++;
  va_list ap;
  va_start(ap, fmt);
  report(fmt, ap);
  va_end(ap);
  printf("      observed %.17g\n      bound    %.17g\n", obs, bound);
  return 0;
}

void th_scratch(char *path, size_t size, const char *name) {
  const char *dir = getenv("TMPDIR");
  snprintf(path, size, "%s/vbi-%d-%s", dir && *dir ? dir : "/tmp", (int)getpid(), name);
}

void th_scratch_file(char *path, size_t size, const char *name, const char *text) {
  th_scratch(path, size, name);
  FILE *f = fopen(path, "w");
  if (f) {
    fputs(text, f);
    fclose(f);
  }
}

int th_summary(const char *suite) {
  printf("%s: %d passed, %d failed\n", suite, n_pass, n_fail);
  return n_fail ? 1 : 0;
}

double th_max_abs(const double *a, size_t n) {
  double m = 0;
  for (size_t i = 0; i < n; i++) m = fmax(m, fabs(a[i]));
  return m;
}

double th_max_diff(const double *a, const double *b, size_t n) {
  double m = 0;
  for (size_t i = 0; i < n; i++) m = fmax(m, fabs(a[i] - b[i]));
  return m;
}

double th_rel_gap(const double *a, const double *b, size_t n) {
  double m = th_max_abs(b, n), d = th_max_diff(a, b, n);
  return m > 0 ? d / m : d; /* a zero reference: the absolute gap */
}
