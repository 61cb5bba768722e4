/* vbi response: time histories of the vehicle and of bridge points. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "model.h"
#include "out.h"
#include "vbi/ode.h"

/* Refuse records needing more than this many samples (memory guard: each
 * sample takes 8 bytes per column). */
#define MAX_SAMPLES ((size_t)50000000)

static void help_coupled(void) {
  puts("Usage: vbi coupled [options]\n"
       "\n"
       "The coupled equations (no |a_v| << g assumption: the bridge carries\n"
       "mv (g + a_v)) integrated by GSL odeiv2 rk8pd, adaptive, with the same\n"
       "options and CSV columns as vbi response:\n"
       "  t,x,yv,vv,av,yb@P,vb@P,ab@P,...\n"
       "  --tol REL            error tolerance of each step         [1e-10]\n"
       "See vbi response --help for the other options, and vbi decoupling for a\n"
       "report of how far the coupled solution is from the exact decoupled one.");
}

static void help(void) {
  puts("Usage: vbi response [options]\n"
       "\n"
       "Exact closed-form response (decoupled model), as CSV:\n"
       "  t,x,yv,vv,av,yb@P,vb@P,ab@P,...\n"
       "t time (s), x = v t vehicle position (m), yv vv av vehicle displacement (m),\n"
       "velocity (m/s), acceleration (m/s^2); yb vb ab the bridge at x = P L for each\n"
       "point P.  Displacements are positive up, from the static position.\n"
       "Samples t = k dt for 0 <= t < T (T = L/v), then --after seconds of free\n"
       "vibration (bridge free, vehicle on rigid ground).  # lines carry every\n"
       "parameter, omega_v, T and the decoupling check max|a_v|/g.\n");
  cli_model_help(stdout, CLI_MODEL_VEHICLE);
  puts("Sampling and output:\n"
       "  --dt s               time step                           [0.001]\n"
       "  --at P1,P2,...       bridge points as fractions of L in [0, 1]  [0.5]\n"
       "  --after s            free vibration after the vehicle leaves    [0]\n"
       "  -o FILE              write to FILE (atomically) instead of stdout");
}

static int response_main(const char *cmd, int argc, char **argv, int coupled) {
  const char *outp = NULL, *at = "0.5";
  double dt = 1e-3, after = 0, tol = 1e-10;
  cli_model m;
  cli_model_defaults(&m);
  cli_opt opts[CLI_MODEL_MAX_OPTS + 5];
  size_t no = cli_model_opts(&m, CLI_MODEL_VEHICLE, opts);
  opts[no++] = (cli_opt){"dt", CLI_DOUBLE, &dt, NULL};
  opts[no++] = (cli_opt){"at", CLI_STRING, &at, NULL};
  opts[no++] = (cli_opt){"after", CLI_DOUBLE, &after, NULL};
  opts[no++] = (cli_opt){"o", CLI_STRING, &outp, NULL};
  if (coupled) opts[no++] = (cli_opt){"tol", CLI_DOUBLE, &tol, NULL};
  int rc = cli_parse(cmd, argc, argv, opts, no);
  if (rc == CLI_HELP) {
    coupled ? help_coupled() : help();
    return CLI_OK;
  }
  if (rc || (rc = cli_model_check(cmd, &m, CLI_MODEL_VEHICLE))) return rc;
  if (!(tol > 0 && tol < 1)) return cli_error(cmd, "--tol: must be in (0, 1) (got %g)", tol);
  if (!(dt > 0)) return cli_error(cmd, "--dt: must be > 0 (got %g)", dt);
  if (!(after >= 0)) return cli_error(cmd, "--after: must be >= 0 (got %g)", after);
  double *P = NULL;
  size_t np = 0;
  int lr = cli_parse_list(at, &P, &np);
  if (lr == 3) return cli_error(cmd, "out of memory");
  if (lr) return cli_error(cmd, "--at: '%s' is not a comma-separated list of numbers", at);
  for (size_t i = 0; i < np; i++)
    if (!(P[i] >= 0 && P[i] <= 1)) {
      double bad = P[i];
      free(P);
      return cli_error(cmd, "--at: point %g is outside [0, 1] (fractions of L)", bad);
    }
  vbi_analytic_info in;
  vbi_analytic_params_info(&m.p, &in);
  size_t n, ncol = 3 + 3 * np;
  if (cli_sample_count(in.T + after, dt, MAX_SAMPLES / ncol, &n)) {
    free(P);
    return cli_error(cmd, "--dt: %g s gives too many samples over %g s for memory (limit %zu)",
                     dt, in.T + after, MAX_SAMPLES / ncol);
  }
  double *buf = malloc(n * ncol * sizeof *buf), *x = malloc((np ? np : 1) * sizeof *x);
  vbi_signal *br = malloc((np ? np : 1) * sizeof *br);
  vbi_analytic *s = NULL;
  if (!buf || !x || !br) {
    rc = cli_error(cmd, "--dt: %zu samples do not fit in memory", n);
    goto done;
  }
  vbi_signal veh = {buf, buf + n, buf + 2 * n};
  for (size_t i = 0; i < np; i++) {
    x[i] = P[i] * m.p.bridge.L;
    br[i] = (vbi_signal){buf + (3 + 3 * i) * n, buf + (4 + 3 * i) * n, buf + (5 + 3 * i) * n};
  }
  int st;
  if (coupled) {
    vbi_ode_options oo = {tol, 1, NULL, NULL};
    st = vbi_ode_solve(&m.p, &oo, dt, n, &veh, np, x, br);
  } else {
    st = vbi_analytic_build(&m.p, &s);
    if (!st) st = vbi_analytic_grid(s, dt, n, &veh, np, x, br);
  }
  if (st) {
    fprintf(stderr, "vbi %s: %s\n", cmd, vbi_strerror(st));
    rc = CLI_FAIL;
    goto done;
  }
  double amax = 0, amax_all = 0;
  for (size_t k = 0; k < n; k++) {
    if ((double)k * dt <= in.T) amax = fmax(amax, fabs(veh.a[k]));
    amax_all = fmax(amax_all, fabs(veh.a[k]));
  }
  cli_out o;
  if (cli_out_open(cmd, outp, &o)) {
    rc = CLI_FAIL;
    goto done;
  }
  if (coupled)
    fprintf(o.f, "# vbi %s coupled: coupled model, GSL odeiv2 rk8pd, tol %.3g\n", VBI_VERSION, tol);
  else
    fprintf(o.f, "# vbi %s response: exact closed form, decoupled model\n", VBI_VERSION);
  cli_model_meta(o.f, &m, CLI_MODEL_VEHICLE);
  fprintf(o.f, "# dt_s: %.17g\n# samples: %zu\n# after_s: %.17g\n", dt, n, after);
  fprintf(o.f, "# max_abs_av_on_bridge_m_s2: %.17g\n# decoupling_max_abs_av_over_g: %.17g\n", amax,
          amax / m.p.g);
  if (after > 0) fprintf(o.f, "# max_abs_av_record_m_s2: %.17g\n", amax_all);
  fputs("t,x,yv,vv,av", o.f);
  for (size_t i = 0; i < np; i++) {
    char lab[32];
    cli_shortest(P[i], lab, sizeof lab);
    fprintf(o.f, ",yb@%s,vb@%s,ab@%s", lab, lab, lab);
  }
  fputc('\n', o.f);
  for (size_t k = 0; k < n; k++) {
    double t = (double)k * dt;
    fprintf(o.f, "%.17g,%.17g", t, m.p.v * t);
    for (size_t c = 0; c < ncol; c++) fprintf(o.f, ",%.17g", buf[c * n + k]);
    fputc('\n', o.f);
  }
  rc = cli_out_close(cmd, &o, 1);
done:
  vbi_analytic_free(s);
  free(buf);
  free(x);
  free(br);
  free(P);
  return rc;
}

int cmd_response(int argc, char **argv) { return response_main("response", argc, argv, 0); }
int cmd_coupled(int argc, char **argv) { return response_main("coupled", argc, argv, 1); }
