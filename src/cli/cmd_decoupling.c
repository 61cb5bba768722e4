/* vbi decoupling: how far the paper's decoupling assumption can be trusted
 * for a case: the exact decoupled solution against the coupled one. */
#include <math.h>
#include <stdio.h>

#include "commands.h"
#include "model.h"
#include "out.h"
#include "vbi/study.h"

static void help(void) {
  puts("Usage: vbi decoupling [options]\n"
       "\n"
       "Compares the exact decoupled solution with the coupled one (vbi coupled)\n"
       "over the crossing and prints one CSV row:\n"
       "  d_yv,d_av,d_yb,d_ab,df_bridge_pct,df_vehicle_pct,lost_bridge,lost_vehicle,\n"
       "  max_av_decoupled_m_s2,max_av_coupled_m_s2,decoupling_av_over_g\n"
       "d_*: max |coupled - decoupled| / max |decoupled| of the vehicle and of the\n"
       "bridge at the sensor (displacement, acceleration); df_*: the largest shift of\n"
       "the first K frequencies identified from the bridge and the vehicle (refined\n"
       "reading), over the modes found in both; lost_*: modes the coupled signal\n"
       "smears beyond identification.\n"
       "  --at P               bridge sensor, fraction of L    [the paper's: ff 0.45, fs 0.5, cf 0.25]\n"
       "  --peaks K            modes compared                  [5]\n"
       "  --tol REL            ODE tolerance                   [1e-10]\n"
       "  --dt s               time step                       [0.001]");
  cli_model_help(stdout, CLI_MODEL_VEHICLE);
  puts("  -o FILE              write to FILE (atomically) instead of stdout");
}

int cmd_decoupling(int argc, char **argv) {
  const char *cmd = "decoupling", *outp = NULL;
  double P = NAN, tol = 1e-10, dt = 1e-3;
  int K = 5;
  cli_model m;
  cli_model_defaults(&m);
  cli_opt opts[CLI_MODEL_MAX_OPTS + 5];
  size_t no = cli_model_opts(&m, CLI_MODEL_VEHICLE, opts);
  opts[no++] = (cli_opt){"at", CLI_DOUBLE, &P, NULL};
  opts[no++] = (cli_opt){"peaks", CLI_INT, &K, NULL};
  opts[no++] = (cli_opt){"tol", CLI_DOUBLE, &tol, NULL};
  opts[no++] = (cli_opt){"dt", CLI_DOUBLE, &dt, NULL};
  opts[no++] = (cli_opt){"o", CLI_STRING, &outp, NULL};
  int rc = cli_parse_model(cmd, argc, argv, opts, no, &m, CLI_MODEL_VEHICLE, help);
  if (rc) return rc == CLI_HELP ? CLI_OK : rc;
  if (!isnan(P) && !(P >= 0 && P <= 1)) return cli_error(cmd, "--at: must be in [0, 1] (got %g)", P);
  if (K < 1 || K > VBI_STUDY_MAX_K) return cli_error(cmd, "--peaks: must be in 1..%d (got %d)", VBI_STUDY_MAX_K, K);
  if (!(tol > 0 && tol < 1)) return cli_error(cmd, "--tol: must be in (0, 1) (got %g)", tol);
  if (!(dt > 0)) return cli_error(cmd, "--dt: must be > 0 (got %g)", dt);
  vbi_study_config c;
  vbi_study_config_default(&c);
  c.sensor = P;
  c.K = K;
  c.dt = dt;
  size_t n;
  if (vbi_study_samples(&m.p, &c, &n) || n < VBI_FFT_MIN_SAMPLES)
    return cli_error(cmd, "--dt: %g s does not give 16 to 1e9 samples over the crossing", dt);
  vbi_study_decoupling_report r;
  int st = vbi_study_decoupling(&m.p, &c, NULL, tol, &r);
  if (st) {
    fprintf(stderr, "vbi %s: %s\n", cmd, vbi_strerror(st));
    return CLI_FAIL;
  }
  cli_out o;
  if (cli_out_open(cmd, outp, &o)) return CLI_FAIL;
  fprintf(o.f, "# vbi %s decoupling report: exact decoupled vs coupled (rk8pd, tol %.3g)\n", VBI_VERSION, tol);
  cli_model_meta(o.f, &m, CLI_MODEL_VEHICLE);
  fprintf(o.f, "# sensor: %.17g\n# samples: %zu\n# dt_s: %.17g\n", vbi_study_sensor(&m.p, &c), n, dt);
  fputs("d_yv,d_av,d_yb,d_ab,df_bridge_pct,df_vehicle_pct,lost_bridge,lost_vehicle,"
        "max_av_decoupled_m_s2,max_av_coupled_m_s2,decoupling_av_over_g\n", o.f);
  char a[32], b[32];
  fprintf(o.f, "%.17g,%.17g,%.17g,%.17g,%s,%s,%d,%d,%.17g,%.17g,%.17g\n", r.d_yv, r.d_av, r.d_yb, r.d_ab,
          cli_cell_fmt(a, 32, r.df_bridge_pct), cli_cell_fmt(b, 32, r.df_vehicle_pct), r.lost_bridge,
          r.lost_vehicle, r.decoupled.max_av, r.coupled.max_av, r.decoupled.max_av_over_g);
  return cli_out_close(cmd, &o, 1);
}
