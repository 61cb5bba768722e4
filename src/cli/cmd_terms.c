/* vbi terms: the analytical frequency content of the vehicle response. */
#include <stdio.h>
#include <stdlib.h>

#include "commands.h"
#include "model.h"
#include "out.h"

static void help(void) {
  puts("Usage: vbi terms [options]\n"
       "\n"
       "Every term of the exact vehicle response on the bridge, as CSV:\n"
       "  mode,category,freq_hz,growth_1_s,amp_y_m,amp_a_m_s2,confluent\n"
       "A term is Re[c e^{s t}]: freq_hz = |Im s|/2pi, growth_1_s = Re s, amp_y_m and\n"
       "amp_a_m_s2 its largest displacement and acceleration on 0 <= t <= T.\n"
       "category: vehicle, bridge (omega_dn), bridge+driving, bridge-driving\n"
       "(omega_dn +- a_n v, the camel-hump pair), driving (a_n v), twice_driving\n"
       "(2 a_n v), drift (non-periodic).  mode 0: shared by all modes.  confluent 1:\n"
       "a resonant group evaluated as one term.\n");
  cli_model_help(stdout, CLI_MODEL_VEHICLE);
  puts("  -o FILE              write to FILE (atomically) instead of stdout");
}

int cmd_terms(int argc, char **argv) {
  const char *cmd = "terms", *outp = NULL;
  cli_model m;
  cli_model_defaults(&m);
  cli_opt opts[CLI_MODEL_MAX_OPTS + 1];
  size_t no = cli_model_opts(&m, CLI_MODEL_VEHICLE, opts);
  opts[no++] = (cli_opt){"o", CLI_STRING, &outp, NULL};
  int rc = cli_parse_model(cmd, argc, argv, opts, no, &m, CLI_MODEL_VEHICLE, help);
  if (rc) return rc == CLI_HELP ? CLI_OK : rc;
  vbi_analytic *s = NULL;
  vbi_term *t = NULL;
  size_t n = 0;
  double amax = 0;
  int st = vbi_analytic_build(&m.p, &s);
  if (!st) st = vbi_analytic_vehicle_terms(s, NULL, 0, &n);
  if (!st && !(t = malloc((n ? n : 1) * sizeof *t))) st = VBI_ENOMEM;
  if (!st) st = vbi_analytic_vehicle_terms(s, t, n, &n);
  if (!st) st = cli_max_vehicle_accel(s, 1e-3, &amax);
  if (st) {
    fprintf(stderr, "vbi %s: %s\n", cmd, vbi_strerror(st));
    vbi_analytic_free(s);
    free(t);
    return CLI_FAIL;
  }
  cli_out o;
  if (cli_out_open(cmd, outp, &o)) {
    vbi_analytic_free(s);
    free(t);
    return CLI_FAIL;
  }
  fprintf(o.f, "# vbi %s terms: frequency content of the vehicle response\n", VBI_VERSION);
  cli_model_meta(o.f, &m, CLI_MODEL_VEHICLE);
  fprintf(o.f, "# terms: %zu\n# decoupling_max_abs_av_over_g: %.17g (dt 0.001 s)\n", n, amax / m.p.g);
  fputs("mode,category,freq_hz,growth_1_s,amp_y_m,amp_a_m_s2,confluent\n", o.f);
  for (size_t k = 0; k < n; k++)
    fprintf(o.f, "%d,%s,%.17g,%.17g,%.17g,%.17g,%d\n", t[k].mode,
            vbi_term_category_name(t[k].category), t[k].freq_hz, t[k].growth, t[k].amp_y,
            t[k].amp_a, t[k].confluent);
  vbi_analytic_free(s);
  free(t);
  return cli_out_close(cmd, &o, 1);
}
