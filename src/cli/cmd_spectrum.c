/* vbi spectrum: amplitude spectrum and PSD of a response or a file. */
#include <stdio.h>
#include <stdlib.h>

#include "commands.h"
#include "out.h"
#include "signal.h"

static void help(void) {
  puts("Usage: vbi spectrum --signal vehicle|bridge@P [options]\n"
       "\n"
       "One-sided spectrum of a signal, as CSV: f_hz,amplitude,psd\n"
       "amplitude: a sinusoid of amplitude A reads A (unit of the signal);\n"
       "psd: unit^2/Hz, with sum(psd) df = sum (w x)^2 / sum w^2 (Parseval).\n"
       "The signal is the exact response over the crossing (0 <= t < T), or --input.\n");
  cli_signal_help(stdout);
  cli_model_help(stdout, CLI_MODEL_VEHICLE);
  puts("  -o FILE              write to FILE (atomically) instead of stdout");
}

int cmd_spectrum(int argc, char **argv) {
  const char *cmd = "spectrum", *outp = NULL;
  cli_model m;
  cli_signal sg;
  cli_model_defaults(&m);
  cli_signal_defaults(&sg);
  cli_opt opts[CLI_MODEL_MAX_OPTS + CLI_SIGNAL_OPTS + 1];
  size_t no = cli_model_opts(&m, CLI_MODEL_VEHICLE, opts);
  no += cli_signal_opts(&sg, opts + no);
  opts[no++] = (cli_opt){"o", CLI_STRING, &outp, NULL};
  int rc = cli_parse_model(cmd, argc, argv, opts, no, &m, CLI_MODEL_VEHICLE, help);
  if (rc) return rc == CLI_HELP ? CLI_OK : rc;
  if ((rc = cli_signal_check(cmd, &sg))) return rc;
  double *x = NULL, dt;
  size_t n;
  if ((rc = cli_signal_get(cmd, &sg, &m, &x, &n, &dt))) return rc;
  vbi_fft_plan *plan = NULL;
  vbi_spectrum s = {0};
  int st = vbi_fft_plan_create(n, sg.pad, sg.win, sg.det, &plan);
  if (!st) st = vbi_fft_spectrum(plan, x, dt, &s);
  vbi_fft_plan_free(plan);
  free(x);
  if (st) {
    fprintf(stderr, "vbi %s: %s\n", cmd, st == VBI_EINVAL ? "the signal is not finite" : vbi_strerror(st));
    return st == VBI_EINVAL ? CLI_USAGE : CLI_FAIL;
  }
  cli_out o;
  if (cli_out_open(cmd, outp, &o)) {
    vbi_spectrum_free(&s);
    return CLI_FAIL;
  }
  fprintf(o.f, "# vbi %s spectrum\n", VBI_VERSION);
  cli_signal_meta(o.f, &sg, n, dt);
  if (!sg.input) cli_model_meta(o.f, &m, CLI_MODEL_VEHICLE);
  fprintf(o.f, "# df_hz: %.17g\n# nfft: %zu\n", s.df, s.nfft);
  fputs("f_hz,amplitude,psd\n", o.f);
  for (size_t k = 0; k < s.bins; k++)
    fprintf(o.f, "%.17g,%.17g,%.17g\n", (double)k * s.df, s.amp[k], s.psd[k]);
  vbi_spectrum_free(&s);
  return cli_out_close(cmd, &o, 1);
}
