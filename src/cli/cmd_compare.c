/* vbi compare: another solver's time history against the exact solution. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "model.h"
#include "out.h"
#include "signal.h"
#include "vbi/study.h"

static void help(void) {
  puts("Usage: vbi compare --input FILE --signal yv|vv|av|yb@P|vb@P|ab@P [options]\n"
       "\n"
       "Reads a time history computed elsewhere (finite elements, Newmark, modal\n"
       "codes, commercial software; CSV or whitespace separated, with or without a\n"
       "header, '#' comments), evaluates the exact solution at the same times, and\n"
       "prints metric,value,unit rows: max absolute error, max error relative to the\n"
       "exact signal's max, relative L2 error, peak values and times and their\n"
       "differences, and (for uniform sampling) the differences of the first bridge\n"
       "frequencies identified from both signals.\n"
       "\n"
       "  --input FILE         the other solver's output (required)\n"
       "  --signal S           what it holds: vehicle yv vv av (m, m/s, m/s^2), or\n"
       "                       the bridge at x = P L: yb@P vb@P ab@P (required)\n"
       "  --column NAME|N      its column                      [the signal's name]\n"
       "  --time-column NAME|N its time column, s, increasing  [t]\n"
       "  --after s            the record may extend this far past T (free vibration) [0]\n"
       "  --peaks K            bridge frequencies compared     [5]\n"
       "  --tol REL            exit 0 if the max relative error is <= REL, 1 if not\n"
       "                       (for another project's CI)");
  cli_model_help(stdout, CLI_MODEL_VEHICLE);
  puts("  -o FILE              write to FILE (atomically) instead of stdout");
}

/* "av" -> vehicle, 'a';  "yb@0.45" -> bridge at 0.45, 'y'. */
static int parse_signal(const char *cmd, const char *s, int *bridge, char *q, double *P) {
  if (!s) return cli_error(cmd, "--signal: required (yv, vv, av, yb@P, vb@P or ab@P)");
  if (strchr("yva", s[0]) && s[0] && s[1] == 'v' && !s[2]) {
    *bridge = 0;
    *q = s[0];
    return CLI_OK;
  }
  if (strchr("yva", s[0]) && s[0] && s[1] == 'b' && s[2] == '@' && !cli_strtod(s + 3, P) && *P >= 0 && *P <= 1) {
    *bridge = 1;
    *q = s[0];
    return CLI_OK;
  }
  return cli_error(cmd, "--signal: '%s' is not yv, vv, av, yb@P, vb@P or ab@P (P in [0, 1])", s);
}

static double pick(const vbi_state *st, char q) { return q == 'y' ? st->y : (q == 'v' ? st->v : st->a); }

static void row(FILE *f, const char *metric, double v, const char *unit) {
  char b[32];
  fprintf(f, "%s,%s,%s\n", metric, cli_cell_fmt(b, sizeof b, v), unit);
}

int cmd_compare(int argc, char **argv) {
  const char *cmd = "compare", *outp = NULL, *input = NULL, *signal = NULL, *column = NULL, *tcol = "t";
  double after = 0, tol = NAN;
  int K = 5, seen_tol = 0;
  cli_model m;
  cli_model_defaults(&m);
  cli_opt opts[CLI_MODEL_MAX_OPTS + 8];
  size_t no = cli_model_opts(&m, CLI_MODEL_VEHICLE, opts);
  opts[no++] = (cli_opt){"input", CLI_STRING, &input, NULL};
  opts[no++] = (cli_opt){"signal", CLI_STRING, &signal, NULL};
  opts[no++] = (cli_opt){"column", CLI_STRING, &column, NULL};
  opts[no++] = (cli_opt){"time-column", CLI_STRING, &tcol, NULL};
  opts[no++] = (cli_opt){"after", CLI_DOUBLE, &after, NULL};
  opts[no++] = (cli_opt){"peaks", CLI_INT, &K, NULL};
  opts[no++] = (cli_opt){"tol", CLI_DOUBLE, &tol, &seen_tol};
  opts[no++] = (cli_opt){"o", CLI_STRING, &outp, NULL};
  int rc = cli_parse_model(cmd, argc, argv, opts, no, &m, CLI_MODEL_VEHICLE, help);
  if (rc) return rc == CLI_HELP ? CLI_OK : rc;
  int bridge = 0;
  char q = 0;
  double P = 0;
  if ((rc = parse_signal(cmd, signal, &bridge, &q, &P))) return rc;
  if (!input) return cli_error(cmd, "--input: required (the other solver's time history)");
  if (!(after >= 0)) return cli_error(cmd, "--after: must be >= 0 (got %g)", after);
  if (K < 1 || K > VBI_STUDY_MAX_K) return cli_error(cmd, "--peaks: must be in 1..%d (got %d)", VBI_STUDY_MAX_K, K);
  if (seen_tol && !(tol >= 0)) return cli_error(cmd, "--tol: must be >= 0 (got %g)", tol);

  double *t = NULL, *x = NULL, *e = NULL;
  size_t *lines = NULL, n;
  char used[64];
  if ((rc = cli_read_series(cmd, input, tcol, column ? column : signal, 0, &t, &x, &lines, &n, used,
                            sizeof used)))
    return rc;
  vbi_analytic_info in;
  vbi_analytic_params_info(&m.p, &in);
  double tend = in.T + after, slack = 1e-9 * tend;
  for (size_t k = 0; k < n; k++)
    if (!(t[k] >= -slack && t[k] <= tend + slack)) {
      rc = cli_error(cmd, "%s:%zu: time %.9g s is outside the modelled record [0, %.9g] s%s", input,
                     lines[k], t[k], tend, after > 0 ? "" : " (use --after for free vibration)");
      goto done;
    }
  vbi_analytic *s = NULL;
  e = malloc(n * sizeof *e);
  int st = e ? vbi_analytic_build(&m.p, &s) : VBI_ENOMEM;
  for (size_t k = 0; !st && k < n; k++) {
    vbi_state v;
    double tk = fmin(fmax(t[k], 0.0), tend);
    st = bridge ? vbi_analytic_bridge_at(s, P * m.p.bridge.L, tk, &v) : vbi_analytic_vehicle_at(s, tk, &v);
    e[k] = pick(&v, q);
  }
  vbi_analytic_free(s);
  if (st) {
    fprintf(stderr, "vbi %s: %s\n", cmd, vbi_strerror(st));
    rc = CLI_FAIL;
    goto done;
  }
  double emax = 0, dmax = 0, s2 = 0, e2 = 0;
  size_t pe = 0, px = 0;
  for (size_t k = 0; k < n; k++) {
    double d = fabs(x[k] - e[k]);
    dmax = fmax(dmax, d);
    s2 += d * d;
    e2 += e[k] * e[k];
    if (fabs(e[k]) > fabs(e[pe])) pe = k;
    if (fabs(x[k]) > fabs(x[px])) px = k;
    emax = fmax(emax, fabs(e[k]));
  }
  double rel = emax > 0 ? dmax / emax : (dmax > 0 ? INFINITY : 0);
  double l2 = e2 > 0 ? sqrt(s2 / e2) : (s2 > 0 ? INFINITY : 0);

  /* Frequencies, when the times are uniform enough for an FFT. */
  double step = (t[n - 1] - t[0]) / (double)(n - 1);
  int uniform = 1;
  for (size_t k = 1; k < n; k++) uniform &= fabs((t[k] - t[k - 1]) - step) <= 1e-3 * step;
  vbi_id_result fe[VBI_STUDY_MAX_K], fx[VBI_STUDY_MAX_K];
  if (uniform) {
    vbi_study_config c;
    vbi_study_config_default(&c);
    vbi_fft_plan *plan = NULL;
    vbi_spectrum se = {0}, sx = {0};
    vbi_roots_mode md[VBI_STUDY_MAX_K];
    vbi_id_options io = {bridge ? VBI_SIGNAL_BRIDGE : VBI_SIGNAL_VEHICLE,
                         bridge ? c.bridge_method : c.vehicle_method, c.interp};
    st = vbi_fft_plan_create(n, c.pad, c.window, c.detrend, &plan);
    if (!st) st = vbi_fft_spectrum(plan, e, step, &se);
    if (!st) st = vbi_fft_spectrum(plan, x, step, &sx);
    if (!st) st = vbi_roots_bridge_modes(m.p.bc, &m.p.bridge, K, md);
    if (!st) st = vbi_fft_identify(&se, md, K, m.p.v, &io, fe);
    if (!st) st = vbi_fft_identify(&sx, md, K, m.p.v, &io, fx);
    vbi_fft_plan_free(plan);
    vbi_spectrum_free(&se);
    vbi_spectrum_free(&sx);
    if (st == VBI_EINVAL) {
      rc = cli_error(cmd, "%s: column '%s' holds values that are not finite", input, used);
      goto done;
    }
    if (st) uniform = 0;
  }
  cli_out o;
  if (cli_out_open(cmd, outp, &o)) {
    rc = CLI_FAIL;
    goto done;
  }
  const char *unit = q == 'y' ? "m" : (q == 'v' ? "m/s" : "m/s^2");
  fprintf(o.f, "# vbi %s compare: %s column '%s' against the exact %s\n", VBI_VERSION, input, used, signal);
  cli_model_meta(o.f, &m, CLI_MODEL_VEHICLE);
  fprintf(o.f, "# samples: %zu\n# sampling: %s\n", n, uniform ? "uniform" : "non-uniform (no frequency comparison)");
  fputs("metric,value,unit\n", o.f);
  row(o.f, "samples", (double)n, "");
  row(o.f, "max_abs_error", dmax, unit);
  row(o.f, "max_rel_error", rel, "");
  row(o.f, "rel_l2_error", l2, "");
  row(o.f, "peak_exact", e[pe], unit);
  row(o.f, "peak_input", x[px], unit);
  row(o.f, "peak_diff", x[px] - e[pe], unit);
  row(o.f, "peak_time_exact", t[pe], "s");
  row(o.f, "peak_time_input", t[px], "s");
  row(o.f, "peak_time_diff", t[px] - t[pe], "s");
  for (int k = 0; uniform && k < K; k++) {
    char name[48];
    int ok = fe[k].found && fx[k].found;
    snprintf(name, sizeof name, "f_exact_%d", k + 1);
    row(o.f, name, fe[k].found ? fe[k].f_id : NAN, "Hz");
    snprintf(name, sizeof name, "f_input_%d", k + 1);
    row(o.f, name, fx[k].found ? fx[k].f_id : NAN, "Hz");
    snprintf(name, sizeof name, "f_diff_%d", k + 1);
    row(o.f, name, ok ? 100 * (fx[k].f_id - fe[k].f_id) / fe[k].f_id : NAN, "%");
  }
  if (seen_tol) fprintf(o.f, "tol,%.17g,\nwithin_tol,%d,\n", tol, rel <= tol);
  rc = cli_out_close(cmd, &o, 1);
  if (!rc && seen_tol && !(rel <= tol)) {
    fprintf(stderr, "vbi %s: max relative error %.3g exceeds --tol %.3g\n", cmd, rel, tol);
    rc = CLI_FAIL;
  }
done:
  free(t);
  free(x);
  free(e);
  free(lines);
  return rc;
}
