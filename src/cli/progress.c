/* The progress bar (see progress.h). */
#include "print.h"
#include "progress.h"

#include <stdio.h>
#include <time.h>
#include <unistd.h>

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

void cli_bar_init(cli_bar *b, int force, const char *unit) {
  b->on = force || isatty(2);
  b->drawn = 0;
  b->t0 = b->last = now();
  b->unit = unit ? unit : "";
}

void cli_bar_draw(cli_bar *b, double done, double total) {
  if (!b->on) return;
  double t = now();
  int final = done >= total;
  if (!final && t - b->last < 0.1) return;
  b->last = t;
  const int w = 40;
  int fill = total > 0 ? (int)(w * (done / total)) : w;
  if (fill > w) fill = w;
  double el = t - b->t0, rate = el > 0 ? done / el : 0, left = rate > 0 ? (total - done) / rate : 0;
  if (*b->unit)
    cli_fprintf(stderr, "\r[%.*s%*s] %.3g/%.3g %s, %.0f s left ", fill,
                "========================================", w - fill, "", done, total, b->unit, left);
  else
    cli_fprintf(stderr, "\r[%.*s%*s] %.0f/%.0f, %.0f/s, %.0f s left ", fill,
                "========================================", w - fill, "", done, total, rate, left);
  b->drawn = 1;
}

void cli_bar_end(cli_bar *b) {
  if (b->on && b->drawn) fputc('\n', stderr);
  b->drawn = 0;
}
