/* The signal a spectrum is taken of: computed from the model (the exact
 * response over the crossing, 0 <= t < T) or read from a file. */
#ifndef VBI_CLI_SIGNAL_H
#define VBI_CLI_SIGNAL_H

#include <stdio.h>

#include "model.h"
#include "vbi/fft.h"

typedef struct {
  const char *signal;   /* "vehicle" or "bridge@P" */
  const char *quantity; /* "a", "v" or "y" */
  const char *input, *column, *time_column;
  double dt;
  int seen_dt;
  /* spectral conditioning */
  const char *window, *detrend;
  int pad;
  vbi_window win;
  vbi_detrend det;
  /* results */
  vbi_signal_kind kind;
  double P;             /* bridge point, fraction of L */
  char column_used[64];
} cli_signal;

#define CLI_SIGNAL_OPTS 9
void cli_signal_defaults(cli_signal *s);
size_t cli_signal_opts(cli_signal *s, cli_opt *o);
void cli_signal_help(FILE *f);
/* Parses --signal; CLI_USAGE after printing the error. */
int cli_signal_check(const char *cmd, cli_signal *s);
/* Samples into a malloc'd *x; *dt the step. */
int cli_signal_get(const char *cmd, cli_signal *s, const cli_model *m, double **x, size_t *n,
                   double *dt);
/* Reads time and value columns of a file (see table.h): at least 16
 * samples, strictly increasing time, and uniform steps when asked.  Prints
 * the error with the file and line; returns CLI_USAGE on bad input. */
int cli_read_series(const char *cmd, const char *path, const char *tcol, const char *col,
                    int uniform, double **t, double **x, size_t **lines, size_t *n, char *used,
                    size_t used_size);

void cli_signal_meta(FILE *f, const cli_signal *s, size_t n, double dt);

#endif
