/* vbi modes: the mode table of a bridge. */
#include <stdio.h>
#include <stdlib.h>

#include "commands.h"
#include "model.h"
#include "out.h"

static void help(void) {
  puts("Usage: vbi modes [options]\n"
       "\n"
       "Roots, sigma, frequencies and damping of the first N modes, as CSV:\n"
       "  n,beta,sigma,omega_rad_s,f_hz,xi\n"
       "beta = a_n L (dimensionless, %.17g), sigma empty for ss, xi = xi_b omega_1/omega_n.\n"
       "Lines starting with # carry the parameters.\n");
  cli_model_help(stdout, CLI_MODEL_BRIDGE);
  puts("  -o FILE              write to FILE (atomically) instead of stdout");
}

int cmd_modes(int argc, char **argv) {
  const char *cmd = "modes", *outp = NULL;
  cli_model m;
  cli_model_defaults(&m);
  cli_opt opts[CLI_MODEL_MAX_OPTS + 1];
  size_t n = cli_model_opts(&m, CLI_MODEL_BRIDGE, opts);
  opts[n++] = (cli_opt){"o", CLI_STRING, &outp, NULL};
  int rc = cli_parse_model(cmd, argc, argv, opts, n, &m, CLI_MODEL_BRIDGE, help);
  if (rc) return rc == CLI_HELP ? CLI_OK : rc;
  int N = m.p.modes;
  vbi_roots_mode *md = malloc((size_t)N * sizeof *md);
  if (!md) return cli_error(cmd, "out of memory");
  int st = vbi_roots_bridge_modes(m.p.bc, &m.p.bridge, N, md);
  if (st) {
    free(md);
    fprintf(stderr, "vbi %s: %s\n", cmd, vbi_strerror(st));
    return CLI_FAIL;
  }
  cli_out o;
  if (cli_out_open(cmd, outp, &o)) {
    free(md);
    return CLI_FAIL;
  }
  fprintf(o.f, "# vbi %s modes\n", VBI_VERSION);
  cli_model_meta(o.f, &m, CLI_MODEL_BRIDGE);
  fputs("n,beta,sigma,omega_rad_s,f_hz,xi\n", o.f);
  for (int k = 0; k < N; k++) {
    fprintf(o.f, "%d,%.17g,", k + 1, md[k].shape.beta);
    if (m.p.bc != VBI_BC_SS) fprintf(o.f, "%.17g", md[k].shape.sigma);
    fprintf(o.f, ",%.17g,%.17g,%.17g\n", md[k].omega, md[k].f, md[k].xi);
  }
  free(md);
  return cli_out_close(cmd, &o, 1);
}
