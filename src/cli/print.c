/* printf for the CLI's outputs (see cmd.h): the C library's, except that
 * %.17g prints the shortest decimal that reads back as the same double
 * (vbi_format_shortest: std::to_chars), so "0.1" and not
 * "0.10000000000000001"; the formats keep their compile-time checks. */
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "print.h"
#include "vbi/common.h"

/* Appends len bytes of s at *at of buf (size), counting what does not fit. */
static void put(char *buf, size_t size, size_t *at, const char *s, size_t len) {
  if (*at < size) {
    size_t room = size - *at - 1 < len ? size - *at - 1 : len;
    memcpy(buf + *at, s, room);
  }
  *at += len;
}

int cli_vsnprintf(char *buf, size_t size, const char *fmt, va_list ap) {
  size_t at = 0;
  char one[512], spec[48];
  for (const char *p = fmt; *p;) {
    const char *pct = strchr(p, '%');
    if (!pct) {
      put(buf, size, &at, p, strlen(p));
      break;
    }
    put(buf, size, &at, p, (size_t)(pct - p));
    /* one conversion: flags, width, precision, length, conversion */
    const char *q = pct + 1;
    q += strspn(q, "-+ #0");
    int star_w = *q == '*', star_p = 0;
    if (star_w) q++;
    else q += strspn(q, "0123456789");
    if (*q == '.') {
      q++;
      star_p = *q == '*';
      if (star_p) q++;
      else q += strspn(q, "0123456789");
    }
    const char *len = q;
    q += strspn(q, "hljztL");
    char conv = *q;
    if (!conv) break;
    q++;
    size_t n = (size_t)(q - pct);
    if (n >= sizeof spec) return -1;
    memcpy(spec, pct, n);
    spec[n] = '\0';
    int w = star_w ? va_arg(ap, int) : 0, pr = star_p ? va_arg(ap, int) : 0, k = 0;
    size_t nl = (size_t)(q - 1 - len);
    char *out = one; /* a conversion longer than one[] is made again in a buffer of its size */
    size_t cap = sizeof one;
#define ONE(x)                                                  \
  do {                                                          \
    for (int pass = 0; pass < 2; pass++) {                      \
      k = star_w && star_p ? snprintf(out, cap, spec, w, pr, x) \
          : star_w         ? snprintf(out, cap, spec, w, x)     \
          : star_p         ? snprintf(out, cap, spec, pr, x)    \
                           : snprintf(out, cap, spec, x);               \
      if (k < 0 || (size_t)k < cap || pass) break;              \
      if (!(out = malloc((size_t)k + 1))) return -1;            \
      cap = (size_t)k + 1;                                      \
    }                                                           \
  } while (0)
    switch (conv) {
    case '%': k = 1, one[0] = '%', one[1] = '\0'; break;
    case 'd':
    case 'i':
      if (nl == 2 && len[0] == 'l') ONE(va_arg(ap, long long));
      else if (nl == 1 && len[0] == 'l') ONE(va_arg(ap, long));
      else if (nl == 1 && (len[0] == 'z' || len[0] == 't')) ONE(va_arg(ap, ptrdiff_t));
      else if (nl == 1 && len[0] == 'j') ONE(va_arg(ap, intmax_t));
      else ONE(va_arg(ap, int));
      break;
    case 'u':
    case 'x':
    case 'X':
    case 'o':
      if (nl == 2 && len[0] == 'l') ONE(va_arg(ap, unsigned long long));
      else if (nl == 1 && len[0] == 'l') ONE(va_arg(ap, unsigned long));
      else if (nl == 1 && (len[0] == 'z' || len[0] == 't')) ONE(va_arg(ap, size_t));
      else if (nl == 1 && len[0] == 'j') ONE(va_arg(ap, uintmax_t));
      else ONE(va_arg(ap, unsigned));
      break;
    case 'c': ONE(va_arg(ap, int)); break;
    case 's': {
      const char *s = va_arg(ap, const char *);
      ONE(s);
      break;
    }
    case 'p': ONE(va_arg(ap, void *)); break;
    case 'f':
    case 'F':
    case 'e':
    case 'E':
    case 'g':
    case 'G':
    case 'a':
    case 'A':
      if (nl == 1 && len[0] == 'L') ONE(va_arg(ap, long double));
      else {
        double x = va_arg(ap, double);
        if (!strcmp(spec, "%.17g")) k = vbi_format_shortest(x, one, sizeof one) ? -1 : (int)strlen(one);
        else ONE(x);
      }
      break;
    default: return -1; /* %n and unknown conversions are not used */
    }
#undef ONE
    if (k >= 0) put(buf, size, &at, out, (size_t)k);
    if (out != one) free(out);
    if (k < 0) return -1;
    p = q;
  }
  if (size) buf[at < size ? at : size - 1] = '\0';
  return at > INT32_MAX ? -1 : (int)at;
}

int cli_snprintf(char *buf, size_t size, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int n = cli_vsnprintf(buf, size, fmt, ap);
  va_end(ap);
  return n;
}

int cli_vfprintf(FILE *f, const char *fmt, va_list ap) {
  char local[1024];
  va_list again;
  va_copy(again, ap);
  int n = cli_vsnprintf(local, sizeof local, fmt, ap);
  char *big = NULL;
  if (n >= (int)sizeof local) {
    big = malloc((size_t)n + 1);
    if (!big) n = -1;
    else cli_vsnprintf(big, (size_t)n + 1, fmt, again);
  }
  va_end(again);
  if (n > 0 && fwrite(big ? big : local, 1, (size_t)n, f) != (size_t)n) n = -1;
  free(big);
  return n;
}

int cli_fprintf(FILE *f, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int n = cli_vfprintf(f, fmt, ap);
  va_end(ap);
  return n;
}

int cli_printf(const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int n = cli_vfprintf(stdout, fmt, ap);
  va_end(ap);
  return n;
}

int cli_print_doubles(FILE *f, const double *x, size_t n, size_t stride, int first) {
  /* a CSV row's numbers: formatted into one buffer and written in few
   * fwrites (a cli_fprintf per number spent as long parsing its format
   * and writing as formatting) */
  char buf[4096];
  size_t at = 0;
  for (size_t i = 0; i < n; i++) {
    if (at > sizeof buf - 40) {
      if (fwrite(buf, 1, at, f) != at) return -1;
      at = 0;
    }
    if (!(first && i == 0)) buf[at++] = ',';
    if (vbi_format_shortest(x[i * stride], buf + at, sizeof buf - at)) return -1;
    at += strlen(buf + at);
  }
  return at && fwrite(buf, 1, at, f) != at ? -1 : 0;
}
