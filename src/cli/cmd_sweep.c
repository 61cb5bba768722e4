/* vbi sweep: parameter studies, one CSV row per scenario, run in parallel
 * (OpenMP) with results in input order, identical to a serial run. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "commands.h"
#include "model.h"
#include "out.h"
#include "vbi/study.h"

#define MAX_SCENARIOS 1000000

static const char *const params[] = {"v", "mv", "fv", "xi_v", "xi_b", "L", "modes"};
#define NPARAMS (sizeof params / sizeof params[0])

static void help(void) {
  puts("Usage: vbi sweep --param v|mv|fv|xi_v|xi_b|L|modes --values A:B:STEP|a,b,c [options]\n"
       "\n"
       "Runs one scenario per value (every other parameter from the model options) and\n"
       "prints one CSV row each:\n"
       "  <param>,max_av_m_s2,max_av_pct_g,max_yb_m,bridge_max_err_pct,vehicle_max_err_pct,\n"
       "  psd_drop_pct,decoupling_av_over_g,f_id_1_hz,err_1_pct,...,f_id_K_hz,err_K_pct\n"
       "max_yb at the bridge sensor; the errors are the largest |error| over the K modes\n"
       "read from the bridge (at the sensor) and from the vehicle; f_id/err per mode are\n"
       "from --signal.  Scenarios run in parallel (OpenMP; OMP_NUM_THREADS), rows in input\n"
       "order.  Every value is checked before any work starts.\n"
       "\n"
       "Sweep:\n"
       "  --param NAME         the parameter swept (xi_v, xi_b: ratios; modes: integer)\n"
       "  --values LIST        A:B:STEP (A to B inclusive) or a,b,c\n"
       "  --signal vehicle|bridge@P  per-mode columns from the vehicle [vehicle] or the\n"
       "                       bridge at P L (P also sets the sensor)\n"
       "  --peaks K            modes read, 1..10                      [5]\n"
       "  --reading refined|paper  Hann x4 padding interpolated, or the paper's\n"
       "                       rect/no padding/bins/trough            [refined]\n"
       "  --dt s               time step                              [0.001]\n"
       "  --progress           a progress bar on stderr even when it is not a terminal\n");
  cli_model_help(stdout, CLI_MODEL_VEHICLE);
  puts("  -o FILE              write to FILE (atomically) instead of stdout");
}

/* A:B:STEP or a,b,c into a malloc'd list. */
static int parse_values(const char *cmd, const char *s, double **out, size_t *n) {
  const char *c1 = strchr(s, ':');
  if (!c1) {
    int rc = cli_parse_list(s, out, n);
    if (rc == 3) return cli_error(cmd, "out of memory");
    if (rc) return cli_error(cmd, "--values: '%s' is not A:B:STEP or a comma-separated list of numbers", s);
    return CLI_OK;
  }
  char a[64], b[64];
  const char *c2 = strchr(c1 + 1, ':');
  double A, B, S;
  if (!c2 || (size_t)(c1 - s) >= sizeof a || (size_t)(c2 - c1 - 1) >= sizeof b)
    return cli_error(cmd, "--values: '%s' is not A:B:STEP", s);
  memcpy(a, s, (size_t)(c1 - s));
  a[c1 - s] = '\0';
  memcpy(b, c1 + 1, (size_t)(c2 - c1 - 1));
  b[c2 - c1 - 1] = '\0';
  if (cli_strtod(a, &A) || cli_strtod(b, &B) || cli_strtod(c2 + 1, &S))
    return cli_error(cmd, "--values: '%s': A, B and STEP must be finite numbers", s);
  if (!(S > 0)) return cli_error(cmd, "--values: '%s': STEP must be > 0", s);
  if (!(B >= A)) return cli_error(cmd, "--values: '%s': B must be >= A", s);
  double cnt = floor((B - A) / S + 1e-9) + 1;
  if (!(cnt <= MAX_SCENARIOS))
    return cli_error(cmd, "--values: '%s' gives %.0f scenarios (at most %d)", s, cnt, MAX_SCENARIOS);
  double *v = malloc((size_t)cnt * sizeof *v);
  if (!v) return cli_error(cmd, "out of memory");
  for (size_t k = 0; k < (size_t)cnt; k++) v[k] = A + (double)k * S;
  *out = v;
  *n = (size_t)cnt;
  return CLI_OK;
}

static int apply(vbi_analytic_params *p, const char *param, double v) {
  if (!strcmp(param, "v")) p->v = v;
  else if (!strcmp(param, "mv")) p->mv = v;
  else if (!strcmp(param, "fv")) { p->fv = v; p->kv = 0; }
  else if (!strcmp(param, "xi_v")) { p->xi_v = v; p->cv = 0; }
  else if (!strcmp(param, "xi_b")) p->bridge.xi_b = v;
  else if (!strcmp(param, "L")) p->bridge.L = v;
  else {
    if (v != floor(v) || !(v >= 1 && v <= VBI_MODES_MAX)) return 1;
    p->modes = (int)v;
  }
  return 0;
}

static void progress(size_t done, size_t total) {
  int w = 40, fill = (int)(w * done / (total ? total : 1));
  fprintf(stderr, "\r[%.*s%*s] %zu/%zu", fill, "========================================", w - fill, "", done, total);
  if (done == total) fputc('\n', stderr);
}

void cli_sweep_free(cli_sweep *w) {
  if (w->plans)
    for (size_t i = 0; i < w->n; i++) {
      int shared = 0;
      for (size_t j = 0; j < i; j++) shared |= w->plans[j] == w->plans[i];
      if (!shared) vbi_fft_plan_free(w->plans[i]);
    }
  free(w->plans);
  free(w->ps);
  free(w->res);
  free(w->val);
  memset(w, 0, sizeof *w);
}

int cli_sweep_run(const char *cmd, int argc, char **argv, cli_sweep *w, const char **outp_ret,
                  cli_opt *extra, size_t nextra, void (*usage)(void)) {
  const char *outp = NULL, *param = NULL, *values = NULL, *signal = "vehicle", *reading = "refined";
  memset(w, 0, sizeof *w);
  int K = 5, force_progress = 0;
  double dt = 1e-3;
  cli_model m;
  cli_model_defaults(&m);
  cli_opt opts[CLI_MODEL_MAX_OPTS + 9 + 8];
  size_t no = cli_model_opts(&m, CLI_MODEL_VEHICLE, opts);
  for (size_t e = 0; e < nextra && e < 8; e++) opts[no++] = extra[e];
  opts[no++] = (cli_opt){"param", CLI_STRING, &param, NULL};
  opts[no++] = (cli_opt){"values", CLI_STRING, &values, NULL};
  opts[no++] = (cli_opt){"signal", CLI_STRING, &signal, NULL};
  opts[no++] = (cli_opt){"peaks", CLI_INT, &K, NULL};
  opts[no++] = (cli_opt){"reading", CLI_STRING, &reading, NULL};
  opts[no++] = (cli_opt){"dt", CLI_DOUBLE, &dt, NULL};
  opts[no++] = (cli_opt){"progress", CLI_FLAG, &force_progress, NULL};
  opts[no++] = (cli_opt){"o", CLI_STRING, &outp, NULL};
  int rc = cli_parse(cmd, argc, argv, opts, no);
  if (rc == CLI_HELP) {
    usage();
    return CLI_HELP;
  }
  if (rc || (rc = cli_model_check(cmd, &m, CLI_MODEL_VEHICLE))) return rc;
  if (!param) return cli_error(cmd, "--param: required (v, mv, fv, xi_v, xi_b, L or modes)");
  size_t pi = 0;
  while (pi < NPARAMS && strcmp(param, params[pi])) pi++;
  if (pi == NPARAMS) return cli_error(cmd, "--param: unknown parameter '%s' (v, mv, fv, xi_v, xi_b, L or modes)", param);
  if (!values) return cli_error(cmd, "--values: required (A:B:STEP or a,b,c)");
  if (K < 1 || K > VBI_STUDY_MAX_K) return cli_error(cmd, "--peaks: must be in 1..%d (got %d)", VBI_STUDY_MAX_K, K);
  vbi_study_config cfg;
  if (!strcmp(reading, "refined")) vbi_study_config_default(&cfg);
  else if (!strcmp(reading, "paper")) vbi_study_config_paper(&cfg);
  else return cli_error(cmd, "--reading: must be refined or paper (got '%s')", reading);
  cfg.K = K;
  if (!(dt > 0)) return cli_error(cmd, "--dt: must be > 0 (got %g)", dt);
  cfg.dt = dt;
  int use_bridge = 0;
  if (!strncmp(signal, "bridge@", 7)) {
    double P;
    if (cli_strtod(signal + 7, &P) || !(P >= 0 && P <= 1))
      return cli_error(cmd, "--signal: '%s': P must be a number in [0, 1]", signal);
    cfg.sensor = P;
    use_bridge = 1;
  } else if (strcmp(signal, "vehicle")) {
    return cli_error(cmd, "--signal: '%s' is not vehicle or bridge@P", signal);
  }
  double *val = NULL;
  size_t n = 0;
  if ((rc = parse_values(cmd, values, &val, &n))) return rc;

  /* Every scenario is checked before any work starts. */
  vbi_analytic_params *ps = w->ps = malloc(n * sizeof *ps);
  vbi_study_result *res = w->res = malloc(n * sizeof *res);
  vbi_fft_plan **plans = w->plans = calloc(n, sizeof *plans);
  int *status = calloc(n, sizeof *status);
  w->val = val;
  w->n = n;
  w->m = m;
  w->param = param;
  w->signal = signal;
  w->reading = reading;
  w->K = K;
  w->dt = dt;
  w->use_bridge = use_bridge;
  *outp_ret = NULL;
  if (!ps || !res || !plans || !status) {
    rc = cli_error(cmd, "--values: %zu scenarios do not fit in memory", n);
    goto done;
  }
  for (size_t i = 0; i < n; i++) {
    ps[i] = m.p;
    const char *why = apply(&ps[i], param, val[i]) ? "modes: must be an integer in 1..1000"
                                                    : vbi_analytic_params_why(&ps[i]);
    size_t ns;
    /* each scenario holds a few records of ns doubles: keep them sane */
    if (!*why && (vbi_study_samples(&ps[i], &cfg, &ns) || ns > 20000000))
      why = "dt: too many samples per scenario for memory";
    if (*why) {
      rc = cli_error(cmd, "--values: %s = %g (item %zu): --%s", param, val[i], i + 1, why);
      goto done;
    }
  }
  /* Plans: one per record length, made serially (FFTW's planner is not
   * thread-safe); scenarios share them. */
  for (size_t i = 0; i < n; i++) {
    size_t ni;
    vbi_study_samples(&ps[i], &cfg, &ni);
    for (size_t j = 0; j < i && !plans[i]; j++) {
      size_t nj;
      vbi_study_samples(&ps[j], &cfg, &nj);
      if (nj == ni) plans[i] = plans[j];
    }
    if (!plans[i] && vbi_study_plan(&ps[i], &cfg, &plans[i])) {
      rc = cli_error(cmd, "out of memory planning the FFT");
      goto done;
    }
  }
  int bar = (force_progress || isatty(2)) && n >= 50;
  size_t done_count = 0;
#pragma omp parallel for schedule(dynamic, 1)
  for (size_t i = 0; i < n; i++) {
    status[i] = vbi_study_run(&ps[i], &cfg, plans[i], &res[i]);
    if (bar) {
      size_t d;
#pragma omp atomic capture
      d = ++done_count;
#ifdef _OPENMP
      if (omp_get_thread_num() == 0 || d == n)
#endif
      {
#pragma omp critical(vbi_progress)
        progress(d, n);
      }
    }
  }
  for (size_t i = 0; i < n; i++)
    if (status[i]) {
      fprintf(stderr, "vbi %s: %s = %g: %s\n", cmd, param, val[i], vbi_strerror(status[i]));
      rc = CLI_FAIL;
      goto done;
    }
  *outp_ret = outp;
done:
  free(status);
  if (rc) cli_sweep_free(w);
  return rc;
}

int cmd_sweep(int argc, char **argv) {
  const char *cmd = "sweep", *outp;
  cli_sweep w;
  int rc = cli_sweep_run(cmd, argc, argv, &w, &outp, NULL, 0, help);
  if (rc == CLI_HELP) return CLI_OK;
  if (rc) return rc;
  const char *param = w.param, *signal = w.signal, *reading = w.reading;
  int K = w.K, use_bridge = w.use_bridge;
  double dt = w.dt, *val = w.val;
  size_t n = w.n;
  const vbi_study_result *res = w.res;
  cli_model m = w.m;
  cli_out o;
  if (cli_out_open(cmd, outp, &o)) {
    cli_sweep_free(&w);
    return CLI_FAIL;
  }
  fprintf(o.f, "# vbi %s sweep of %s over %zu values\n", VBI_VERSION, param, n);
  cli_model_meta(o.f, &m, CLI_MODEL_VEHICLE);
  fprintf(o.f, "# reading: %s\n# signal: %s\n# dt_s: %.17g\n# sensor: %s\n", reading, signal, dt,
          use_bridge ? signal + 7 : "paper's (ff 0.45, fs 0.5, cf 0.25; ss 0.45 of L)");
  fprintf(o.f, "%s,max_av_m_s2,max_av_pct_g,max_yb_m,bridge_max_err_pct,vehicle_max_err_pct,psd_drop_pct,decoupling_av_over_g", param);
  for (int k = 1; k <= K; k++) fprintf(o.f, ",f_id_%d_hz,err_%d_pct", k, k);
  fputc('\n', o.f);
  for (size_t i = 0; i < n; i++) {
    const vbi_study_result *r = &res[i];
    char c[3][32];
    fprintf(o.f, "%.17g,%.17g,%.17g,%.17g,%s,%s,%s,%.17g", val[i], r->max_av, 100 * r->max_av_over_g,
            r->max_yb, cli_cell_fmt(c[0], 32, r->max_err_bridge_pct), cli_cell_fmt(c[1], 32, r->max_err_vehicle_pct),
            cli_cell_fmt(c[2], 32, r->psd_drop_pct), r->max_av_over_g);
    const vbi_id_result *id = use_bridge ? r->bridge : r->vehicle;
    for (int k = 0; k < K; k++) {
      char a[32], b[32];
      fprintf(o.f, ",%s,%s", cli_cell_fmt(a, 32, id[k].found ? id[k].f_id : NAN),
              cli_cell_fmt(b, 32, id[k].found ? id[k].err_pct : NAN));
    }
    fputc('\n', o.f);
  }
  rc = cli_out_close(cmd, &o, 1);
  cli_sweep_free(&w);
  return rc;
}
