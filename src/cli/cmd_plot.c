/* vbi plot: PNG or SVG plots drawn by gnuplot through a pipe.
 *
 * The data go inline as gnuplot datablocks (no temporary data or script
 * files); gnuplot writes a temporary image next to FILE, renamed over FILE
 * only when gnuplot succeeds.  VBI_GNUPLOT names another gnuplot program. */
#include <errno.h>
#include <signal.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "commands.h"
#include "model.h"
#include "out.h"
#include "signal.h"
#include "vbi/study.h"

static void help(void) {
  puts("Usage: vbi plot response|spectrum|sweep [options] -o FILE.png|FILE.svg\n"
       "\n"
       "  response   bridge displacement and acceleration at --at P (default: the\n"
       "             paper's sensor), vehicle displacement and acceleration (the\n"
       "             paper's Figs. 5-6); --after s adds the free vibration\n"
       "  spectrum   amplitude spectra of the bridge at the sensor and of the vehicle,\n"
       "             with the theoretical frequencies f_dn (dashed), the hump pairs\n"
       "             f_dn -+ a_n v/2pi (dotted) and the estimates (points), as the\n"
       "             paper's Figs. 7, 13, 15; --fmax Hz limits the axis\n"
       "  sweep      max|a_v|/g and the identification errors against the swept\n"
       "             parameter; takes the options of vbi sweep\n"
       "Common: --size W,H (pixels) [1200,800], -o FILE (required; .png or .svg).\n"
       "Model options as in vbi response; spectrum also takes --window, --pad,\n"
       "--detrend (see vbi spectrum --help).  Needs gnuplot (scripts/deps installs it).");
}

/* gnuplot on PATH, or $VBI_GNUPLOT. */
static const char *find_gnuplot(char *buf, size_t size) {
  const char *env = getenv("VBI_GNUPLOT");
  const char *name = (env && *env) ? env : "gnuplot";
  if (strchr(name, '/')) return access(name, X_OK) == 0 ? name : NULL;
  const char *path = getenv("PATH");
  if (!path) return NULL;
  for (const char *p = path; *p;) {
    const char *c = strchr(p, ':');
    size_t len = c ? (size_t)(c - p) : strlen(p);
    snprintf(buf, size, "%.*s/%s", (int)len, p, name);
    if (len && access(buf, X_OK) == 0) return buf;
    if (!c) break;
    p = c + 1;
  }
  return NULL;
}

/* 'text' with quotes doubled, as gnuplot reads single-quoted strings. */
static void gp_quote(FILE *f, const char *s) {
  fputc('\'', f);
  for (; *s; s++) {
    if (*s == '\'') fputc('\'', f);
    fputc(*s, f);
  }
  fputc('\'', f);
}

typedef struct {
  FILE *gp;
  char *tmp;
  const char *path;
} plot_t;

static int plot_open(const char *cmd, const char *path, int w, int h, plot_t *pl) {
  const char *ext = strrchr(path, '.');
  int svg = ext && !strcmp(ext, ".svg");
  if (!ext || (!svg && strcmp(ext, ".png")))
    return cli_error(cmd, "-o %s: the file must end in .png or .svg", path);
  char gpbuf[4096];
  const char *gp = find_gnuplot(gpbuf, sizeof gpbuf);
  if (!gp) {
    fprintf(stderr, "vbi %s: gnuplot not found (install gnuplot-nox, or run scripts/deps)\n", cmd);
    return CLI_FAIL;
  }
  size_t n = strlen(path) + 16;
  pl->tmp = malloc(n);
  if (!pl->tmp) return CLI_FAIL;
  snprintf(pl->tmp, n, "%s.tmpXXXXXX", path);
  int fd = mkstemp(pl->tmp);
  if (fd < 0) {
    fprintf(stderr, "vbi %s: -o %s: cannot write: %s\n", cmd, path, strerror(errno));
    free(pl->tmp);
    return CLI_FAIL;
  }
  cli_out_permissions(fd);
  close(fd);
  if (strchr(gp, '\'')) {
    unlink(pl->tmp);
    free(pl->tmp);
    return cli_error(cmd, "VBI_GNUPLOT: a program path with a quote is not supported");
  }
  char *shell = malloc(strlen(gp) + 32);
  if (!shell) {
    unlink(pl->tmp);
    free(pl->tmp);
    return CLI_FAIL;
  }
  sprintf(shell, "'%s'", gp); /* gp comes from PATH search or the user's env */
  fflush(stdout);
  /* A gnuplot that dies early must not kill us with SIGPIPE: the writes
   * then fail quietly and pclose reports its status. */
  signal(SIGPIPE, SIG_IGN);
  pl->gp = popen(shell, "w");
  free(shell);
  if (!pl->gp) {
    fprintf(stderr, "vbi %s: cannot start gnuplot: %s\n", cmd, strerror(errno));
    unlink(pl->tmp);
    free(pl->tmp);
    return CLI_FAIL;
  }
  pl->path = path;
  if (svg) fprintf(pl->gp, "set terminal svg size %d,%d dynamic enhanced font 'Sans,11'\n", w, h);
  else fprintf(pl->gp, "set terminal pngcairo size %d,%d enhanced font 'Sans,10'\n", w, h);
  fputs("set output ", pl->gp);
  gp_quote(pl->gp, pl->tmp);
  fputs("\nset grid\nset key top right opaque box\n", pl->gp);
  return CLI_OK;
}

static int plot_close(const char *cmd, plot_t *pl) {
  fputs("unset multiplot\nset output\n", pl->gp);
  int st = pclose(pl->gp), rc = CLI_OK;
  FILE *chk = fopen(pl->tmp, "rb");
  long size = 0;
  if (chk) {
    fseek(chk, 0, SEEK_END);
    size = ftell(chk);
    fclose(chk);
  }
  if (st == -1 || !WIFEXITED(st) || WEXITSTATUS(st) != 0 || size <= 0) {
    fprintf(stderr, "vbi %s: gnuplot failed (status %d); no plot written\n", cmd,
            st != -1 && WIFEXITED(st) ? WEXITSTATUS(st) : -1);
    rc = CLI_FAIL;
  } else if (rename(pl->tmp, pl->path) != 0) {
    fprintf(stderr, "vbi %s: -o %s: %s\n", cmd, pl->path, strerror(errno));
    rc = CLI_FAIL;
  }
  if (rc) unlink(pl->tmp);
  free(pl->tmp);
  return rc;
}

static int parse_size(const char *cmd, const char *s, int *w, int *h) {
  char tail;
  if (sscanf(s, "%d,%d%c", w, h, &tail) != 2 || *w < 100 || *h < 100 || *w > 10000 || *h > 10000)
    return cli_error(cmd, "--size: '%s' is not W,H in pixels (100..10000)", s);
  return CLI_OK;
}

static int plot_response(int argc, char **argv) {
  const char *cmd = "plot response", *outp = NULL, *size = "1200,800";
  double P = NAN, after = 0, dt = 1e-3;
  int w, h;
  cli_model m;
  cli_model_defaults(&m);
  cli_opt opts[CLI_MODEL_MAX_OPTS + 5];
  size_t no = cli_model_opts(&m, CLI_MODEL_VEHICLE, opts);
  opts[no++] = (cli_opt){"at", CLI_DOUBLE, &P, NULL};
  opts[no++] = (cli_opt){"after", CLI_DOUBLE, &after, NULL};
  opts[no++] = (cli_opt){"dt", CLI_DOUBLE, &dt, NULL};
  opts[no++] = (cli_opt){"size", CLI_STRING, &size, NULL};
  opts[no++] = (cli_opt){"o", CLI_STRING, &outp, NULL};
  int rc = cli_parse_model(cmd, argc, argv, opts, no, &m, CLI_MODEL_VEHICLE, help);
  if (rc) return rc == CLI_HELP ? CLI_OK : rc;
  if ((rc = parse_size(cmd, size, &w, &h))) return rc;
  if (!outp) return cli_error(cmd, "-o FILE.png|FILE.svg: required");
  if (isnan(P)) P = vbi_study_paper_sensor(m.p.bc);
  if (!(P >= 0 && P <= 1)) return cli_error(cmd, "--at: must be in [0, 1] (got %g)", P);
  if (!(after >= 0)) return cli_error(cmd, "--after: must be >= 0 (got %g)", after);
  if (!(dt > 0)) return cli_error(cmd, "--dt: must be > 0 (got %g)", dt);
  vbi_analytic_info in;
  vbi_analytic_params_info(&m.p, &in);
  size_t n;
  if (cli_sample_count(in.T + after, dt, 2000000, &n))
    return cli_error(cmd, "--dt: too many samples to plot (at most 2000000)");
  double *b = malloc(4 * n * sizeof *b), x = P * m.p.bridge.L;
  if (!b) return cli_error(cmd, "out of memory");
  vbi_signal veh = {b, NULL, b + n}, br = {b + 2 * n, NULL, b + 3 * n};
  vbi_analytic *s = NULL;
  int st = vbi_analytic_build(&m.p, &s);
  if (!st) st = vbi_analytic_grid(s, dt, n, &veh, 1, &x, &br);
  vbi_analytic_free(s);
  if (st) {
    free(b);
    fprintf(stderr, "vbi %s: %s\n", cmd, vbi_strerror(st));
    return CLI_FAIL;
  }
  plot_t pl;
  if ((rc = plot_open(cmd, outp, w, h, &pl))) {
    free(b);
    return rc;
  }
  FILE *g = pl.gp;
  fputs("$d << EOD\n", g);
  for (size_t k = 0; k < n; k++)
    fprintf(g, "%.9g %.9g %.9g %.9g %.9g\n", k * dt, b[2 * n + k] * 1e3, b[3 * n + k], b[k] * 1e3, b[n + k]);
  fputs("EOD\n", g);
  fprintf(g, "set multiplot layout 2,2 title \"%s bridge, v = %g m/s, f_v = %.4g Hz, %d modes (exact)\"\n",
          vbi_bc_describe(m.p.bc), m.p.v, in.fv, m.p.modes);
  fprintf(g, "set xlabel 't (s)'\nset arrow 1 from %.9g, graph 0 to %.9g, graph 1 nohead dt 3 lc rgb 'gray'\n", in.T, in.T);
  fprintf(g, "set ylabel 'y_b (mm)'\nplot $d u 1:2 w l lw 1.5 lc rgb '#1f77b4' title 'bridge at %g L'\n", P);
  fprintf(g, "set ylabel 'a_b (m/s^2)'\nplot $d u 1:3 w l lc rgb '#1f77b4' title 'bridge at %g L'\n", P);
  fputs("set ylabel 'y_v (mm)'\nplot $d u 1:4 w l lw 1.5 lc rgb '#d62728' title 'vehicle'\n", g);
  fputs("set ylabel 'a_v (m/s^2)'\nplot $d u 1:5 w l lc rgb '#d62728' title 'vehicle'\n", g);
  free(b);
  return plot_close(cmd, &pl);
}

static int plot_spectrum(int argc, char **argv) {
  const char *cmd = "plot spectrum", *outp = NULL, *size = "1200,800";
  double P = NAN, fmax = NAN;
  int w, h, K = 5;
  cli_model m;
  cli_signal sg;
  cli_model_defaults(&m);
  cli_signal_defaults(&sg);
  cli_opt opts[CLI_MODEL_MAX_OPTS + 8];
  size_t no = cli_model_opts(&m, CLI_MODEL_VEHICLE, opts);
  opts[no++] = (cli_opt){"at", CLI_DOUBLE, &P, NULL};
  opts[no++] = (cli_opt){"fmax", CLI_DOUBLE, &fmax, NULL};
  opts[no++] = (cli_opt){"peaks", CLI_INT, &K, NULL};
  opts[no++] = (cli_opt){"window", CLI_STRING, &sg.window, NULL};
  opts[no++] = (cli_opt){"pad", CLI_INT, &sg.pad, NULL};
  opts[no++] = (cli_opt){"detrend", CLI_STRING, &sg.detrend, NULL};
  opts[no++] = (cli_opt){"size", CLI_STRING, &size, NULL};
  opts[no++] = (cli_opt){"o", CLI_STRING, &outp, NULL};
  int rc = cli_parse_model(cmd, argc, argv, opts, no, &m, CLI_MODEL_VEHICLE, help);
  if (rc) return rc == CLI_HELP ? CLI_OK : rc;
  if ((rc = parse_size(cmd, size, &w, &h))) return rc;
  if (!outp) return cli_error(cmd, "-o FILE.png|FILE.svg: required");
  sg.signal = "vehicle";
  if ((rc = cli_signal_check(cmd, &sg))) return rc;
  if (K < 1 || K > VBI_STUDY_MAX_K) return cli_error(cmd, "--peaks: must be in 1..%d (got %d)", VBI_STUDY_MAX_K, K);
  vbi_study_config c;
  vbi_study_config_default(&c);
  c.window = sg.win;
  c.pad = sg.pad;
  c.detrend = sg.det;
  c.K = K;
  if (!isnan(P)) {
    if (!(P >= 0 && P <= 1)) return cli_error(cmd, "--at: must be in [0, 1] (got %g)", P);
    c.sensor = P;
  } else {
    P = vbi_study_paper_sensor(m.p.bc);
  }
  vbi_study_result r;
  vbi_fft_plan *plan = NULL;
  size_t n;
  int st = vbi_study_plan(&m.p, &c, &plan);
  if (!st) st = vbi_study_run(&m.p, &c, plan, &r);
  if (!st) st = vbi_study_samples(&m.p, &c, &n);
  /* the spectra themselves, for the curves */
  double *buf = NULL;
  vbi_spectrum sp[2] = {{0}, {0}};
  if (!st && !(buf = malloc(2 * n * sizeof *buf))) st = VBI_ENOMEM;
  if (!st) {
    vbi_analytic *s = NULL;
    double x = P * m.p.bridge.L;
    vbi_signal veh = {NULL, NULL, buf}, br = {NULL, NULL, buf + n};
    st = vbi_analytic_build(&m.p, &s);
    if (!st) st = vbi_analytic_grid(s, c.dt, n, &veh, 1, &x, &br);
    vbi_analytic_free(s);
    if (!st) st = vbi_fft_spectrum(plan, buf + n, c.dt, &sp[0]);
    if (!st) st = vbi_fft_spectrum(plan, buf, c.dt, &sp[1]);
  }
  vbi_fft_plan_free(plan);
  free(buf);
  plot_t pl;
  if (st || (rc = plot_open(cmd, outp, w, h, &pl))) {
    if (st) fprintf(stderr, "vbi %s: %s\n", cmd, vbi_strerror(st));
    vbi_spectrum_free(&sp[0]);
    vbi_spectrum_free(&sp[1]);
    return st ? CLI_FAIL : rc;
  }
  if (isnan(fmax)) fmax = 1.1 * r.vehicle[K - 1].f_damped + 2;
  FILE *g = pl.gp;
  for (int s = 0; s < 2; s++) {
    fprintf(g, "$s%d << EOD\n", s);
    for (size_t k = 0; k < sp[s].bins && k * sp[s].df <= fmax; k++)
      fprintf(g, "%.9g %.9g\n", k * sp[s].df, sp[s].amp[k] > 0 ? sp[s].amp[k] : 1e-300);
    fputs("EOD\n", g);
    const vbi_id_result *id = s ? r.vehicle : r.bridge;
    fprintf(g, "$e%d << EOD\n", s);
    for (int k = 0; k < K; k++)
      if (id[k].found) fprintf(g, "%.9g %.9g\n", id[k].f_id, id[k].amplitude);
    fputs("EOD\n$h << EOD\n", g);
    for (int k = 0; s && k < K; k++)
      if (r.vehicle[k].resolved) {
        double a;
        vbi_fft_amplitude_at(&sp[1], r.vehicle[k].left, &a);
        fprintf(g, "%.9g %.9g\n", r.vehicle[k].left, a);
        vbi_fft_amplitude_at(&sp[1], r.vehicle[k].right, &a);
        fprintf(g, "%.9g %.9g\n", r.vehicle[k].right, a);
      }
    fputs("EOD\n", g);
  }
  fprintf(g, "set multiplot layout 2,1 title \"%s bridge, v = %g m/s: spectra of the accelerations (%s window, pad %d)\"\n",
          vbi_bc_describe(m.p.bc), m.p.v, vbi_fft_window_name(c.window), c.pad);
  fprintf(g, "set logscale y\nset format y '10^{%%L}'\nset xrange [0:%.9g]\nset xlabel 'f (Hz)'\n", fmax);
  for (int s = 0; s < 2; s++) {
    fputs("unset arrow\n", g);
    for (int k = 0; k < K; k++) {
      double fd = r.vehicle[k].f_damped, d = r.vehicle[k].split_theory / 2;
      fprintf(g, "set arrow from %.9g, graph 0 to %.9g, graph 1 nohead dt 2 lc rgb 'gray40'\n", fd, fd);
      if (s)
        fprintf(g, "set arrow from %.9g, graph 0 to %.9g, graph 1 nohead dt 3 lc rgb 'gray70'\n"
                   "set arrow from %.9g, graph 0 to %.9g, graph 1 nohead dt 3 lc rgb 'gray70'\n",
                fd - d, fd - d, fd + d, fd + d);
    }
    if (!s) fprintf(g, "set title 'bridge at %g L; dashed: theoretical f_{dn}'\n", P);
    else fputs("set title 'vehicle; dotted: f_{dn} -+ a_n v / 2{/Symbol p}'\n", g);
    fprintf(g, "set ylabel '|A| (m/s^2)'\nplot $s%d u 1:2 w l lc rgb '%s' title '%s', "
               "$e%d u 1:2 w p pt 7 ps 1.2 lc rgb 'black' title 'estimate'%s\n",
            s, s ? "#d62728" : "#1f77b4", s ? "vehicle" : "bridge", s,
            s ? ", $h u 1:2 w p pt 9 ps 1.2 lc rgb '#2ca02c' title 'camel humps'" : "");
  }
  vbi_spectrum_free(&sp[0]);
  vbi_spectrum_free(&sp[1]);
  return plot_close(cmd, &pl);
}

static int plot_sweep(int argc, char **argv) {
  const char *cmd = "plot sweep", *outp = NULL, *size = "1200,800";
  int w, h;
  cli_opt extra[] = {{"size", CLI_STRING, &size, NULL}};
  cli_sweep sw;
  int rc = cli_sweep_run(cmd, argc, argv, &sw, &outp, extra, 1, help);
  if (rc == CLI_HELP) return CLI_OK;
  if (rc) return rc;
  plot_t pl;
  if (!outp) rc = cli_error(cmd, "-o FILE.png|FILE.svg: required");
  if (!rc) rc = parse_size(cmd, size, &w, &h);
  if (!rc) rc = plot_open(cmd, outp, w, h, &pl);
  if (rc) {
    cli_sweep_free(&sw);
    return rc;
  }
  FILE *g = pl.gp;
  fputs("$d << EOD\n", g);
  for (size_t i = 0; i < sw.n; i++)
    fprintf(g, "%.9g %.9g %.9g %.9g\n", sw.val[i], 100 * sw.res[i].max_av_over_g,
            sw.res[i].max_err_bridge_pct, sw.res[i].max_err_vehicle_pct);
  fputs("EOD\n", g);
  fprintf(g, "set multiplot layout 2,1 title \"sweep of %s (%s bridge, %s reading)\"\nset xlabel '%s'\n",
          sw.param, vbi_bc_describe(sw.m.p.bc), sw.reading, sw.param);
  fputs("set ylabel 'max|a_v| / g (%)'\nplot $d u 1:2 w lp pt 7 lc rgb '#d62728' title 'decoupling check'\n", g);
  fputs("set ylabel 'largest |error| (%)'\nplot $d u 1:3 w lp pt 5 lc rgb '#1f77b4' title 'from the bridge', "
        "$d u 1:4 w lp pt 7 lc rgb '#d62728' title 'from the vehicle'\n", g);
  cli_sweep_free(&sw);
  return plot_close(cmd, &pl);
}

int cmd_plot(int argc, char **argv) {
  if (argc < 1 || !strcmp(argv[0], "--help") || !strcmp(argv[0], "-h")) {
    if (argc < 1) {
      cli_error("plot", "what to plot: response, spectrum or sweep (see vbi plot --help)");
      return CLI_USAGE;
    }
    help();
    return CLI_OK;
  }
  if (!strcmp(argv[0], "response")) return plot_response(argc - 1, argv + 1);
  if (!strcmp(argv[0], "spectrum")) return plot_spectrum(argc - 1, argv + 1);
  if (!strcmp(argv[0], "sweep")) return plot_sweep(argc - 1, argv + 1);
  return cli_error("plot", "unknown plot '%s' (response, spectrum or sweep)", argv[0]);
}
