#include "signal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "table.h"

/* Steps of an input time column may differ from the mean step by this
 * fraction (room for printed rounding, not for jitter). */
#define STEP_TOL 1e-3

void cli_signal_defaults(cli_signal *s) {
  memset(s, 0, sizeof *s);
  s->quantity = "a";
  s->time_column = "t";
  s->dt = 1e-3;
  s->window = "hann";
  s->detrend = "linear";
  s->pad = 4;
}

size_t cli_signal_opts(cli_signal *s, cli_opt *o) {
  size_t n = 0;
  o[n++] = (cli_opt){"signal", CLI_STRING, &s->signal, NULL};
  o[n++] = (cli_opt){"quantity", CLI_STRING, &s->quantity, NULL};
  o[n++] = (cli_opt){"dt", CLI_DOUBLE, &s->dt, &s->seen_dt};
  o[n++] = (cli_opt){"window", CLI_STRING, &s->window, NULL};
  o[n++] = (cli_opt){"pad", CLI_INT, &s->pad, NULL};
  o[n++] = (cli_opt){"detrend", CLI_STRING, &s->detrend, NULL};
  o[n++] = (cli_opt){"input", CLI_STRING, &s->input, NULL};
  o[n++] = (cli_opt){"column", CLI_STRING, &s->column, NULL};
  o[n++] = (cli_opt){"time-column", CLI_STRING, &s->time_column, NULL};
  return n;
}

void cli_signal_help(FILE *f) {
  fputs("Signal:\n"
        "  --signal vehicle|bridge@P  the vehicle, or the bridge at x = P L (required)\n"
        "  --quantity a|v|y     acceleration, velocity or displacement  [a]\n"
        "  --dt s               time step of the computed response      [0.001]\n"
        "  --input FILE         read the signal from FILE instead (CSV or whitespace\n"
        "                       separated, '#' comments, header optional)\n"
        "  --column NAME|N      its column [av, vv, yv or ab@P, ... as vbi response writes]\n"
        "  --time-column NAME|N its time column (uniform, increasing, s)  [t]\n"
        "Spectrum:\n"
        "  --window rect|hann   window (rect is the paper's)            [hann]\n"
        "  --pad K              zero padding to K times the length, 1..64  [4]\n"
        "  --detrend none|mean|linear  trend removed before the window   [linear]\n",
        f);
}

int cli_signal_check(const char *cmd, cli_signal *s) {
  if (!s->signal) return cli_error(cmd, "--signal: required (vehicle or bridge@P)");
  if (strcmp(s->signal, "vehicle") == 0) {
    s->kind = VBI_SIGNAL_VEHICLE;
  } else if (strncmp(s->signal, "bridge@", 7) == 0) {
    s->kind = VBI_SIGNAL_BRIDGE;
    if (cli_strtod(s->signal + 7, &s->P) || !(s->P >= 0 && s->P <= 1))
      return cli_error(cmd, "--signal: '%s': P must be a number in [0, 1] (fraction of L)", s->signal);
  } else {
    return cli_error(cmd, "--signal: '%s' is not vehicle or bridge@P", s->signal);
  }
  if (strcmp(s->quantity, "a") && strcmp(s->quantity, "v") && strcmp(s->quantity, "y"))
    return cli_error(cmd, "--quantity: must be a, v or y (got '%s')", s->quantity);
  if (s->input && s->seen_dt)
    return cli_error(cmd, "--dt: not used with --input (the time column sets the step)");
  if (!s->input && !(s->dt > 0)) return cli_error(cmd, "--dt: must be > 0 (got %g)", s->dt);
  if (vbi_fft_window_parse(s->window, &s->win))
    return cli_error(cmd, "--window: must be rect or hann (got '%s')", s->window);
  if (vbi_fft_detrend_parse(s->detrend, &s->det))
    return cli_error(cmd, "--detrend: must be none, mean or linear (got '%s')", s->detrend);
  if (s->pad < 1 || s->pad > VBI_FFT_MAX_PAD)
    return cli_error(cmd, "--pad: must be in 1..%d (got %d)", VBI_FFT_MAX_PAD, s->pad);
  if (!s->input && (s->column || strcmp(s->time_column, "t")))
    return cli_error(cmd, "--column/--time-column: only with --input");
  return CLI_OK;
}

int cli_read_series(const char *cmd, const char *path, const char *tcol, const char *col,
                    int uniform, double **t, double **x, size_t **lines, size_t *n, char *used,
                    size_t used_size) {
  cli_table tb;
  if (cli_table_read(cmd, path, &tb)) return CLI_USAGE;
  size_t ct, cx;
  if (cli_table_column(cmd, &tb, tcol, &ct) || cli_table_column(cmd, &tb, col, &cx)) {
    cli_table_free(&tb);
    return CLI_USAGE;
  }
  if (used) snprintf(used, used_size, "%s", tb.names[cx]);
  size_t N = tb.nrow, C = tb.ncol;
  if (N < VBI_FFT_MIN_SAMPLES) {
    cli_error(cmd, "%s: %zu samples, at least %d needed", path, N, VBI_FFT_MIN_SAMPLES);
    cli_table_free(&tb);
    return CLI_USAGE;
  }
  double t0 = tb.data[ct], step = (tb.data[(N - 1) * C + ct] - t0) / (double)(N - 1);
  for (size_t k = 1; k < N; k++) {
    double tk = tb.data[k * C + ct], tp = tb.data[(k - 1) * C + ct];
    const char *why = NULL;
    if (!(tk > tp)) why = "time does not increase";
    else if (uniform && fabs((tk - tp) - step) > STEP_TOL * step) why = "non-uniform time step";
    if (why) {
      cli_error(cmd, "%s:%zu: %s (step %.9g s, mean step %.9g s)", path, tb.line[k], why, tk - tp, step);
      cli_table_free(&tb);
      return CLI_USAGE;
    }
  }
  double *tv = malloc(N * sizeof *tv), *xv = malloc(N * sizeof *xv);
  size_t *lv = lines ? malloc(N * sizeof *lv) : NULL;
  if (!tv || !xv || (lines && !lv)) {
    free(tv);
    free(xv);
    free(lv);
    cli_table_free(&tb);
    return cli_error(cmd, "out of memory");
  }
  for (size_t k = 0; k < N; k++) {
    tv[k] = tb.data[k * C + ct];
    xv[k] = tb.data[k * C + cx];
    if (lv) lv[k] = tb.line[k];
  }
  cli_table_free(&tb);
  *t = tv;
  *x = xv;
  if (lines) *lines = lv;
  *n = N;
  return CLI_OK;
}

static int from_file(const char *cmd, cli_signal *s, double **x, size_t *n, double *dt) {
  char def[64];
  if (s->kind == VBI_SIGNAL_VEHICLE) {
    snprintf(def, sizeof def, "%sv", s->quantity);
  } else {
    char p[32];
    cli_shortest(s->P, p, sizeof p);
    snprintf(def, sizeof def, "%sb@%s", s->quantity, p);
  }
  double *t;
  int rc = cli_read_series(cmd, s->input, s->time_column, s->column ? s->column : def, 1, &t, x, NULL,
                           n, s->column_used, sizeof s->column_used);
  if (rc) return rc;
  *dt = (t[*n - 1] - t[0]) / (double)(*n - 1);
  free(t);
  return CLI_OK;
}

int cli_signal_get(const char *cmd, cli_signal *s, const cli_model *m, double **x, size_t *n,
                   double *dt) {
  if (s->input) return from_file(cmd, s, x, n, dt);
  vbi_analytic_info in;
  vbi_analytic_params_info(&m->p, &in);
  size_t N;
  if (cli_sample_count(in.T, s->dt, 50000000, &N))
    return cli_error(cmd, "--dt: %g s gives too many samples over T = %g s", s->dt, in.T);
  if (N < VBI_FFT_MIN_SAMPLES)
    return cli_error(cmd, "--dt: %g s gives %zu samples over T = %g s, at least %d needed", s->dt,
                     N, in.T, VBI_FFT_MIN_SAMPLES);
  double *v = malloc(N * sizeof *v);
  if (!v) return cli_error(cmd, "--dt: %zu samples do not fit in memory", N);
  vbi_signal sig = {NULL, NULL, NULL};
  if (*s->quantity == 'y') sig.y = v;
  else if (*s->quantity == 'v') sig.v = v;
  else sig.a = v;
  vbi_analytic *a = NULL;
  double xp = s->P * m->p.bridge.L;
  int st = vbi_analytic_build(&m->p, &a);
  if (!st) {
    if (s->kind == VBI_SIGNAL_VEHICLE) st = vbi_analytic_grid(a, s->dt, N, &sig, 0, NULL, NULL);
    else st = vbi_analytic_grid(a, s->dt, N, NULL, 1, &xp, &sig);
  }
  vbi_analytic_free(a);
  if (st) {
    free(v);
    fprintf(stderr, "vbi %s: %s\n", cmd, vbi_strerror(st));
    return CLI_FAIL;
  }
  snprintf(s->column_used, sizeof s->column_used, "%s", s->signal);
  *x = v;
  *n = N;
  *dt = s->dt;
  return CLI_OK;
}

void cli_signal_meta(FILE *f, const cli_signal *s, size_t n, double dt) {
  if (s->input)
    fprintf(f, "# input: %s\n# column: %s\n# time_column: %s\n", s->input, s->column_used, s->time_column);
  else
    fprintf(f, "# signal: %s (closed form, 0 <= t < T)\n", s->signal);
  fprintf(f, "# quantity: %s\n# samples: %zu\n# dt_s: %.17g\n", s->quantity, n, dt);
  fprintf(f, "# window: %s\n# pad: %d\n# detrend: %s\n", vbi_fft_window_name(s->win), s->pad,
          vbi_fft_detrend_name(s->det));
}
