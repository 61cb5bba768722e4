/* A progress bar on stderr: drawn when stderr is a terminal (or when
 * asked), at most ten times a second, with the rate and the time left. */
#ifndef VBI_CLI_PROGRESS_H
#define VBI_CLI_PROGRESS_H

#include <stddef.h>

typedef struct {
  int on, drawn;
  double t0, last;
  const char *unit; /* "" for counts, "s" for simulated seconds */
} cli_bar;

void cli_bar_init(cli_bar *b, int force, const char *unit);
void cli_bar_draw(cli_bar *b, double done, double total);
/* Ends the line if anything was drawn. */
void cli_bar_end(cli_bar *b);

#endif
