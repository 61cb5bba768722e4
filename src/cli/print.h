/* printf for every output of the CLI (print.c): the C library's, except
 * that %.17g prints the shortest decimal that reads back as the same
 * double ("0.1", not "0.10000000000000001"; vbi_format_shortest). */
#ifndef VBI_CLI_PRINT_H
#define VBI_CLI_PRINT_H

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

int cli_fprintf(FILE *f, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
int cli_printf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
int cli_snprintf(char *buf, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
int cli_vsnprintf(char *buf, size_t size, const char *fmt, va_list ap) __attribute__((format(printf, 3, 0)));
int cli_vfprintf(FILE *f, const char *fmt, va_list ap) __attribute__((format(printf, 2, 0)));
/* The n doubles x[0], x[stride], .. as %.17g, each after a comma (not the
 * first when first is set), no newline: 0, or -1 when writing fails. */
int cli_print_doubles(FILE *f, const double *x, size_t n, size_t stride, int first);

#endif
