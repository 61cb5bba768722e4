/* vbi identify: bridge frequencies read from a bridge or vehicle signal. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "out.h"
#include "signal.h"

static void help(void) {
  puts("Usage: vbi identify --signal vehicle|bridge@P [options]\n"
       "\n"
       "Reads the first K bridge frequencies in the spectrum of a signal, as CSV:\n"
       "  mode,f_theory_hz,f_damped_hz,f_id_hz,err_pct,hump_left_hz,hump_right_hz,\n"
       "  trough_hz,split_hz,split_theory_hz,resolved\n"
       "f_theory: undamped f_n (the paper's tables), f_damped: f_dn; err_pct is\n"
       "against f_theory.  Vehicle signals show each bridge frequency as a camel-hump\n"
       "pair at f_dn -+ a_n v / 2pi: hump_left/right are its interpolated peaks,\n"
       "trough the lowest bin between them (the paper's reading), split their\n"
       "distance (theory: 2 a_n v / 2pi); resolved 0 marks a single peak.  Empty\n"
       "cells: not applicable or not found.  The theory comes from the model options.\n"
       "\n"
       "Identification:\n"
       "  --peaks K            number of modes                        [5]\n"
       "  --method peak|trough|midpoint  how f_id is read    [vehicle: midpoint, bridge: peak]\n"
       "  --interp none|parabolic|dtft   sub-bin interpolation of peaks  [parabolic]\n"
       "                       (parabolic: log-parabola through 3 bins of the padded\n"
       "                       spectrum; dtft: maximise the DTFT between bins, slower)\n"
       "  --blind              list every prominent peak instead (no theory needed):\n"
       "                       peak,f_hz,amplitude,prominence\n"
       "  --min-prominence R   blind: prominence >= R times the largest amplitude [0.01]\n"
       "The paper's own reading: --window rect --pad 1 --detrend none --method trough --interp none\n");
  cli_signal_help(stdout);
  cli_model_help(stdout, CLI_MODEL_VEHICLE);
  puts("  -o FILE              write to FILE (atomically) instead of stdout");
}

static void cell(FILE *f, double v) {
  if (isfinite(v)) fprintf(f, ",%.17g", v);
  else fputc(',', f);
}

int cmd_identify(int argc, char **argv) {
  const char *cmd = "identify", *outp = NULL, *method = NULL, *interp = "parabolic";
  int K = 5, blind = 0;
  double minprom = 0.01;
  cli_model m;
  cli_signal sg;
  cli_model_defaults(&m);
  cli_signal_defaults(&sg);
  cli_opt opts[CLI_MODEL_MAX_OPTS + CLI_SIGNAL_OPTS + 6];
  size_t no = cli_model_opts(&m, CLI_MODEL_VEHICLE, opts);
  no += cli_signal_opts(&sg, opts + no);
  opts[no++] = (cli_opt){"peaks", CLI_INT, &K, NULL};
  opts[no++] = (cli_opt){"method", CLI_STRING, &method, NULL};
  opts[no++] = (cli_opt){"interp", CLI_STRING, &interp, NULL};
  opts[no++] = (cli_opt){"blind", CLI_FLAG, &blind, NULL};
  opts[no++] = (cli_opt){"min-prominence", CLI_DOUBLE, &minprom, NULL};
  opts[no++] = (cli_opt){"o", CLI_STRING, &outp, NULL};
  int rc = cli_parse_model(cmd, argc, argv, opts, no, &m, CLI_MODEL_VEHICLE, help);
  if (rc) return rc == CLI_HELP ? CLI_OK : rc;
  if ((rc = cli_signal_check(cmd, &sg))) return rc;
  if (K < 1 || K > VBI_MODES_MAX) return cli_error(cmd, "--peaks: must be in 1..%d (got %d)", VBI_MODES_MAX, K);
  vbi_id_options io = {sg.kind, sg.kind == VBI_SIGNAL_VEHICLE ? VBI_ID_MIDPOINT : VBI_ID_PEAK,
                       VBI_INTERP_PARABOLIC};
  if (method) {
    if (strcmp(method, "peak") == 0) io.method = VBI_ID_PEAK;
    else if (strcmp(method, "trough") == 0) io.method = VBI_ID_TROUGH;
    else if (strcmp(method, "midpoint") == 0) io.method = VBI_ID_MIDPOINT;
    else return cli_error(cmd, "--method: must be peak, trough or midpoint (got '%s')", method);
  }
  if (strcmp(interp, "none") == 0) io.interp = VBI_INTERP_NONE;
  else if (strcmp(interp, "parabolic") == 0) io.interp = VBI_INTERP_PARABOLIC;
  else if (strcmp(interp, "dtft") == 0) io.interp = VBI_INTERP_DTFT;
  else
    return cli_error(cmd, "--interp: must be none, parabolic or dtft (got '%s')", interp);
  if (!(minprom >= 0 && minprom < 1))
    return cli_error(cmd, "--min-prominence: must be in [0, 1) (got %g)", minprom);

  double *x = NULL, dt;
  size_t n;
  if ((rc = cli_signal_get(cmd, &sg, &m, &x, &n, &dt))) return rc;
  vbi_fft_plan *plan = NULL;
  vbi_spectrum s = {0};
  vbi_roots_mode *md = malloc((size_t)K * sizeof *md);
  vbi_id_result *res = malloc((size_t)K * sizeof *res);
  vbi_blind_peak *bp = NULL;
  size_t nb = 0;
  int st = (!md || !res) ? VBI_ENOMEM : 0;
  if (!st) st = vbi_fft_plan_create(n, sg.pad, sg.win, sg.det, &plan);
  if (!st) st = vbi_fft_spectrum(plan, x, dt, &s);
  if (!st && blind) {
    st = vbi_fft_blind(&s, minprom, io.interp, NULL, 0, &nb);
    if (!st && !(bp = malloc((nb ? nb : 1) * sizeof *bp))) st = VBI_ENOMEM;
    if (!st) st = vbi_fft_blind(&s, minprom, io.interp, bp, nb, &nb);
  } else if (!st) {
    st = vbi_roots_bridge_modes(m.p.bc, &m.p.bridge, K, md);
    if (!st) st = vbi_fft_identify(&s, md, K, m.p.v, &io, res);
  }
  vbi_fft_plan_free(plan);
  free(x);
  free(md);
  cli_out o;
  if (st || cli_out_open(cmd, outp, &o)) {
    if (st) fprintf(stderr, "vbi %s: %s\n", cmd, st == VBI_EINVAL ? "the signal is not finite" : vbi_strerror(st));
    vbi_spectrum_free(&s);
    free(res);
    free(bp);
    return st == VBI_EINVAL ? CLI_USAGE : CLI_FAIL;
  }
  static const char *mnames[] = {"peak", "trough", "midpoint"};
  static const char *inames[] = {"none", "parabolic", "dtft"};
  fprintf(o.f, "# vbi %s identify%s\n", VBI_VERSION, blind ? " (blind)" : "");
  cli_signal_meta(o.f, &sg, n, dt);
  if (!sg.input || !blind) cli_model_meta(o.f, &m, CLI_MODEL_VEHICLE);
  fprintf(o.f, "# df_hz: %.17g\n# interp: %s\n", s.df, inames[io.interp]);
  if (blind) {
    fprintf(o.f, "# min_prominence: %.17g\n", minprom);
    fputs("peak,f_hz,amplitude,prominence\n", o.f);
    for (size_t k = 0; k < nb; k++)
      fprintf(o.f, "%zu,%.17g,%.17g,%.17g\n", k + 1, bp[k].f, bp[k].amplitude, bp[k].prominence);
  } else {
    fprintf(o.f, "# method: %s\n", mnames[io.method]);
    fputs("mode,f_theory_hz,f_damped_hz,f_id_hz,err_pct,hump_left_hz,hump_right_hz,trough_hz,"
          "split_hz,split_theory_hz,resolved\n", o.f);
    for (int k = 0; k < K; k++) {
      const vbi_id_result *r = &res[k];
      fprintf(o.f, "%d,%.17g,%.17g", r->mode, r->f_theory, r->f_damped);
      cell(o.f, r->found ? r->f_id : NAN);
      cell(o.f, r->found ? r->err_pct : NAN);
      cell(o.f, r->left);
      cell(o.f, r->right);
      cell(o.f, r->trough);
      cell(o.f, r->split);
      cell(o.f, sg.kind == VBI_SIGNAL_VEHICLE ? r->split_theory : NAN);
      fprintf(o.f, ",%d\n", r->resolved);
    }
  }
  vbi_spectrum_free(&s);
  free(res);
  free(bp);
  return cli_out_close(cmd, &o, 1);
}
