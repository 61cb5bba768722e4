/* A small test harness: one call per check, failures printed with the
 * observed and expected values at %.17g, and a summary line
 * "<suite>: N passed, N failed" that tests/run sums up. */
#ifndef VBI_TEST_HARNESS_H
#define VBI_TEST_HARNESS_H

#include <stdarg.h>
#include <stddef.h>

/* Records one check; prints the formatted label when it fails. */
int th_check(int ok, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* |observed - expected| <= atol + rtol |expected|, both finite. */
int th_close(double observed, double expected, double rtol, double atol, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

/* |observed| <= bound and finite. */
int th_small(double observed, double bound, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* max |a_i| and max |a_i - b_i| over n values (the gaps the tests bound). */
double th_max_abs(const double *a, size_t n);
double th_max_diff(const double *a, const double *b, size_t n);
/* max |a_i - b_i| over max |b_i|: a's gap relative to the reference b (the
 * absolute gap when b is all zero). */
double th_rel_gap(const double *a, const double *b, size_t n);

/* A scratch file's path for this process: $TMPDIR/vbi-PID-NAME (TMPDIR:
 * tests/run gives every suite a fresh one; /tmp when unset). */
void th_scratch(char *path, size_t size, const char *name);
/* The same path, with a file of text written there. */
void th_scratch_file(char *path, size_t size, const char *name, const char *text);

/* Prints the summary and returns the process exit code (0 if all passed). */
int th_summary(const char *suite);

#endif
