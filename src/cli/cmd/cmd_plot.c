/* vbi plot: PNG or SVG plots of responses, spectra and sweeps (gnuplot). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../opt_envelope.h"
#include "../options.h"
#include "../plot.h"
#include "../signal.h"
#include "../opt_ssi.h"
#include "../sweep.h"
#include "../opt_tmd.h"
#include "../opt_fe.h"
#include "vbi/train.h"

/* A number for a datablock; gnuplot skips NaN. */
static void num(FILE *g, double v, int last) {
  if (isfinite(v)) cli_fprintf(g, "%.9g", v);
  else fputs("NaN", g);
  fputc(last ? '\n' : ' ', g);
}

/* Gives a finite-checked sensor as a fraction of L (NaN: the paper's). */
static int sensor_of(const cli_command *c, const cli_model *m, double at, double *P) {
  vbi_study_config cfg;
  vbi_study_config_default(&cfg);
  cfg.sensor = at;
  char why[300];
  if (vbi_study_config_why(&cfg, why, sizeof why)) return cli_why(c, why);
  *P = vbi_study_sensor(&m->p, &cfg);
  return CLI_OK;
}

/* ---- plot response ---- */

typedef struct {
  cli_model m;
  double at, after, dt;
  cli_size size;
  const char *out;
  size_t n;
} resp_t;

#define PLOT_OPTIONS(T)                         \
  CLI_OPT_GROUP("Plot"), CLI_OPT_SIZE(T, size), \
      CLI_OPT_STRING(T, out, "o", "FILE", "the image: FILE.png or FILE.svg (required)", .def = "")

static const cli_option resp_options[] = {
    PLOT_OPTIONS(resp_t),
    CLI_OPT_SENSOR(resp_t, at),
    CLI_OPT_AFTER(resp_t, after, "free vibration after the crossing"),
    CLI_OPT_DT(resp_t, dt, "time step"),
    CLI_OPT_INCLUDE(resp_t, m, cli_model_options),
    CLI_OPT_END,
};

static void resp_init(void *va) {
  resp_t *a = va;
  cli_model_init(&a->m);
  a->at = NAN;
  a->dt = 1e-3;
  a->size = (cli_size){1200, 800};
}

/* Plots hold at most this many samples (the data go through a pipe). */
#define PLOT_SAMPLES 2000000

static int resp_check(const cli_command *c, void *va) {
  resp_t *a = va;
  int rc = cli_model_check(c, &a->m, 1);
  if (!rc) rc = cli_model_single(c, &a->m);
  if (!rc) rc = sensor_of(c, &a->m, a->at, &a->at);
  if (rc) return rc;
  char why[400];
  double T = a->m.p.bridge.L / a->m.p.v;
  if (vbi_study_record_why(T + a->after, a->dt, 1, PLOT_SAMPLES * sizeof(double), &a->n, why, sizeof why)) {
    const char *rest = strstr(why, ": ");
    return cli_error(c->name, "--dt, --after%s (a plot takes at most %d samples)", rest ? rest : why, PLOT_SAMPLES);
  }
  return CLI_OK;
}

static int resp_run(const cli_command *c, void *va) {
  resp_t *a = va;
  size_t n = a->n;
  double *b = malloc(4 * n * sizeof *b), x = a->at * a->m.p.bridge.L;
  if (!b) return cli_fail(c->name, "out of memory");
  vbi_signal veh = {b, NULL, b + n}, br = {b + 2 * n, NULL, b + 3 * n};
  int st = vbi_study_response(&a->m.p, VBI_SOLVER_EXACT, NULL, a->dt, n, &veh, 1, &x, &br);
  cli_plot pl;
  int rc = st ? cli_status(c->name, st, "the exact response") : cli_plot_begin(c, a->out, a->size, &pl);
  if (rc) {
    free(b);
    return rc;
  }
  vbi_analytic_info in;
  vbi_analytic_params_info(&a->m.p, &in);
  FILE *g = pl.gp;
  fputs("$d << EOD\n", g);
  for (size_t k = 0; k < n; k++)
    cli_fprintf(g, "%.9g %.9g %.9g %.9g %.9g\n", (double)k * a->dt, b[2 * n + k] * 1e3, b[3 * n + k], b[k] * 1e3,
                b[n + k]);
  fputs("EOD\n", g);
  cli_fprintf(g, "set multiplot layout 2,2 title \"%s bridge, v = %g m/s, f_v = %.4g Hz, %d modes (exact)\"\n",
              vbi_bc_describe(a->m.p.bc), a->m.p.v, in.fv, a->m.p.modes);
  cli_fprintf(g, "set xlabel 't (s)'\nset arrow 1 from %.9g, graph 0 to %.9g, graph 1 nohead dt 3 lc rgb 'gray'\n",
              in.T, in.T);
  cli_fprintf(g, "set ylabel 'y_b (mm)'\nplot $d u 1:2 w l lw 1.5 lc rgb '#1f77b4' title 'bridge at %g L'\n", a->at);
  cli_fprintf(g, "set ylabel 'a_b (m/s^2)'\nplot $d u 1:3 w l lc rgb '#1f77b4' title 'bridge at %g L'\n", a->at);
  fputs("set ylabel 'y_v (mm)'\nplot $d u 1:4 w l lw 1.5 lc rgb '#d62728' title 'vehicle'\n", g);
  fputs("set ylabel 'a_v (m/s^2)'\nplot $d u 1:5 w l lc rgb '#d62728' title 'vehicle'\nunset multiplot\n", g);
  free(b);
  return cli_plot_end(c, &pl, a->out);
}

/* ---- plot spectrum ---- */

typedef struct {
  cli_model m;
  vbi_study_config cfg;
  double fmax;
  cli_size size;
  const char *out;
} spec_t;

static const cli_option spec_options[] = {
    PLOT_OPTIONS(spec_t),
    CLI_OPT_SENSOR(spec_t, cfg.sensor),
    CLI_OPT_DOUBLE(spec_t, fmax, "fmax", "Hz", "upper end of the frequency axis", CLI_ABOVE(0), .def = "1.1 f_dK + 2"),
    CLI_OPT_PEAKS(spec_t, cfg.K, "modes marked"),
    CLI_OPT_INCLUDE(spec_t, cfg, cli_spectrum_options),
    CLI_OPT_INCLUDE(spec_t, m, cli_model_options),
    CLI_OPT_END,
};

static void spec_init(void *va) {
  spec_t *a = va;
  cli_model_init(&a->m);
  vbi_study_config_default(&a->cfg);
  a->fmax = NAN;
  a->size = (cli_size){1200, 800};
}

static int spec_check(const cli_command *c, void *va) {
  spec_t *a = va;
  return cli_scenario_check(c, &a->m, &a->cfg);
}

static int spec_run(const cli_command *c, void *va) {
  spec_t *a = va;
  int K = a->cfg.K;
  size_t n;
  vbi_study *s;
  int rc = cli_scenario_study(c, &a->m, &a->cfg, &n, &s);
  if (rc) return rc;
  vbi_study_result r;
  vbi_study_spectra spc;
  int st = vbi_study_run(s, &a->m.p, &r, &spc);
  vbi_study_free(s);
  if (st) return cli_status(c->name, st, "the spectra");
  const vbi_spectrum *sp[2] = {&spc.bridge, &spc.vehicle};
  cli_plot pl;
  if ((rc = cli_plot_begin(c, a->out, a->size, &pl))) {
    vbi_spectrum_free(&spc.bridge);
    vbi_spectrum_free(&spc.vehicle);
    return rc;
  }
  double fmax = isnan(a->fmax) ? 1.1 * r.vehicle[K - 1].f_damped + 2 : a->fmax;
  double P = vbi_study_sensor(&a->m.p, &a->cfg);
  FILE *g = pl.gp;
  for (int q = 0; q < 2; q++) {
    cli_fprintf(g, "$s%d << EOD\n", q);
    for (size_t k = 0; k < sp[q]->bins && (double)k * sp[q]->df <= fmax; k++)
      cli_fprintf(g, "%.9g %.9g\n", (double)k * sp[q]->df, sp[q]->amp[k] > 0 ? sp[q]->amp[k] : 1e-300);
    fputs("EOD\n", g);
    const vbi_id_result *id = q ? r.vehicle : r.bridge;
    cli_fprintf(g, "$e%d << EOD\n", q);
    for (int k = 0; k < K; k++)
      if (id[k].found) cli_fprintf(g, "%.9g %.9g\n", id[k].f_id, id[k].amplitude);
    fputs("EOD\n$h << EOD\n", g);
    for (int k = 0; q && k < K; k++)
      if (r.vehicle[k].resolved) {
        double hl = 0, hr = 0;
        vbi_fft_amplitude_at(sp[1], r.vehicle[k].left, &hl);
        vbi_fft_amplitude_at(sp[1], r.vehicle[k].right, &hr);
        cli_fprintf(g, "%.9g %.9g\n%.9g %.9g\n", r.vehicle[k].left, hl, r.vehicle[k].right, hr);
      }
    fputs("EOD\n", g);
  }
  cli_fprintf(
      g, "set multiplot layout 2,1 title \"%s bridge, v = %g m/s: spectra of the accelerations (%s window, pad %d)\"\n",
      vbi_bc_describe(a->m.p.bc), a->m.p.v, vbi_fft_window_name(a->cfg.window), a->cfg.pad);
  cli_fprintf(g, "set logscale y\nset format y '10^{%%L}'\nset xrange [0:%.9g]\nset xlabel 'f (Hz)'\n", fmax);
  for (int q = 0; q < 2; q++) {
    fputs("unset arrow\n", g);
    for (int k = 0; k < K; k++) {
      double fd = r.vehicle[k].f_damped, d = r.vehicle[k].split_theory / 2;
      cli_fprintf(g, "set arrow from %.9g, graph 0 to %.9g, graph 1 nohead dt 2 lc rgb 'gray40'\n", fd, fd);
      if (q)
        cli_fprintf(g,
                    "set arrow from %.9g, graph 0 to %.9g, graph 1 nohead dt 3 lc rgb 'gray70'\n"
                    "set arrow from %.9g, graph 0 to %.9g, graph 1 nohead dt 3 lc rgb 'gray70'\n",
                    fd - d, fd - d, fd + d, fd + d);
    }
    if (!q) cli_fprintf(g, "set title 'bridge at %g L; dashed: theoretical f_{dn}'\n", P);
    else fputs("set title 'vehicle; dotted: f_{dn} -+ a_n v / 2{/Symbol p}'\n", g);
    cli_fprintf(g,
                "set ylabel '|A| (m/s^2)'\nplot $s%d u 1:2 w l lc rgb '%s' title '%s', "
                "$e%d u 1:2 w p pt 7 ps 1.2 lc rgb 'black' title 'estimate'%s\n",
                q, q ? "#d62728" : "#1f77b4", q ? "vehicle" : "bridge", q,
                q ? ", $h u 1:2 w p pt 9 ps 1.2 lc rgb '#2ca02c' title 'camel humps'" : "");
  }
  fputs("unset multiplot\n", g);
  vbi_spectrum_free(&spc.bridge);
  vbi_spectrum_free(&spc.vehicle);
  return cli_plot_end(c, &pl, a->out);
}

/* ---- plot sweep ---- */

typedef struct {
  cli_sweep w;
  cli_size size;
  const char *out;
} sweep_t;

static const cli_option sweep_options[] = {
    PLOT_OPTIONS(sweep_t),
    CLI_OPT_INCLUDE(sweep_t, w, cli_sweep_options),
    CLI_OPT_END,
};

static void sweep_init(void *va) {
  sweep_t *a = va;
  cli_sweep_init(&a->w);
  a->size = (cli_size){1200, 800};
}

static int sweep_check(const cli_command *c, void *va) {
  sweep_t *a = va;
  if (a->w.scenarios) return cli_error(c->name, "--scenarios: not taken by the plot (it draws against one --param)");
  return cli_sweep_check(c, &a->w);
}

static void sweep_cleanup(void *va) { cli_sweep_free(&((sweep_t *)va)->w); }

/* One panel of series (datablock columns), plotting only those with a
 * finite point; a panel with none says so instead of failing. */
static void panel(FILE *g, const cli_sweep *w, const int *col, const char *const *style, int ns) {
  int first = 1;
  for (int s = 0; s < ns; s++) {
    int any = 0;
    for (size_t i = 0; i < w->n && !any; i++) {
      const vbi_study_result *r = &w->res[i];
      double v = col[s] == 2 ? 100 * r->max_av_over_g : (col[s] == 3 ? r->max_err_bridge_pct : r->max_err_vehicle_pct);
      any = isfinite(v);
    }
    if (!any) continue;
    cli_fprintf(g, "%s$d u 1:%d %s", first ? "plot " : ", ", col[s], style[s]);
    first = 0;
  }
  if (first)
    fputs("set label 1 'no mode identified' at graph 0.5, graph 0.5 center\nset yrange [0:1]\nplot NaN notitle\n"
          "unset label 1\nset autoscale y",
          g);
  fputc('\n', g);
}

static int sweep_run(const cli_command *c, void *va) {
  sweep_t *a = va;
  cli_sweep *w = &a->w;
  int rc = cli_sweep_run(c, w);
  cli_plot pl;
  if (!rc) rc = cli_plot_begin(c, a->out, a->size, &pl);
  if (rc) return rc;
  FILE *g = pl.gp;
  const char *param = vbi_field_name((vbi_field)w->param);
  fputs("$d << EOD\n", g);
  for (size_t i = 0; i < w->n; i++) {
    num(g, w->val[i], 0);
    num(g, 100 * w->res[i].max_av_over_g, 0);
    num(g, w->res[i].max_err_bridge_pct, 0);
    num(g, w->res[i].max_err_vehicle_pct, 1);
  }
  fputs("EOD\n", g);
  cli_fprintf(g, "set multiplot layout 2,1 title \"sweep of %s (%s bridge, %s reading)\"\nset xlabel '%s'\n", param,
              vbi_bc_describe(w->m.p.bc), vbi_reading_name(w->reading), param);
  static const int c1[1] = {2}, c2[2] = {3, 4};
  static const char *const s1[1] = {"w lp pt 7 lc rgb '#d62728' title 'decoupling check'"};
  static const char *const s2[2] = {"w lp pt 5 lc rgb '#1f77b4' title 'from the bridge'",
                                    "w lp pt 7 lc rgb '#d62728' title 'from the vehicle'"};
  fputs("set ylabel 'max|a_v| / g (%)'\n", g);
  panel(g, w, c1, s1, 1);
  fputs("set ylabel 'largest |error| (%)'\n", g);
  panel(g, w, c2, s2, 2);
  fputs("unset multiplot\n", g);
  return cli_plot_end(c, &pl, a->out);
}

/* ---- plot envelope ---- */

typedef struct {
  cli_envelope e;
  cli_size size;
  const char *out;
} env_t;

static const cli_option env_options[] = {
    PLOT_OPTIONS(env_t),
    CLI_OPT_INCLUDE(env_t, e, cli_envelope_options),
    CLI_OPT_END,
};

static void env_init(void *va) {
  env_t *a = va;
  cli_envelope_init(&a->e);
  a->size = (cli_size){1200, 1200};
}

static int env_check(const cli_command *c, void *va) { return cli_envelope_check(c, &((env_t *)va)->e); }
static void env_cleanup(void *va) { cli_envelope_free(&((env_t *)va)->e); }

#define ENV_SETS VBI_TRAIN_HSLM_COUNT
#define ENV_SPAN 40 /* intervals of the envelope over the span */

static int env_run(const cli_command *c, void *va) {
  env_t *a = va;
  const cli_envelope *e = &a->e;
  /* the model's axle set, or HSLM-A1..A10 when none is given */
  int nsets = e->m.axles.v ? 1 : ENV_SETS;
  static vbi_axle hslm[ENV_SETS][VBI_TRAIN_HSLM_AXLES_MAX];
  size_t nh[ENV_SETS];
  char label[ENV_SETS][64];
  vbi_study_envelope_row *rows = malloc((size_t)nsets * e->nv * sizeof *rows);
  if (!rows) return cli_fail(c->name, "out of memory (%zu speeds)", e->nv);
  int rc = CLI_OK, worst_set = 0;
  size_t worst_i = 0;
  for (int k = 0; k < nsets && !rc; k++) {
    cli_envelope one = *e;
    if (nsets > 1) {
      vbi_train_hslm(k + 1, hslm[k], VBI_TRAIN_HSLM_AXLES_MAX, &nh[k]);
      one.m.p.axles = hslm[k];
      one.m.p.naxles = nh[k];
      cli_snprintf(label[k], sizeof label[k], "HSLM-A%d", k + 1);
    } else {
      cli_snprintf(label[k], sizeof label[k], "%s%.40s",
                   e->m.axles.train && strcmp(e->m.axles.train, "unit") ? "HSLM-" : "",
                   e->m.axles.train ? e->m.axles.train : "the axle set");
    }
    rc = cli_envelope_run(c, &one, rows + (size_t)k * e->nv);
    for (size_t i = 0; !rc && i < e->nv; i++)
      if (rows[(size_t)k * e->nv + i].max_ab > rows[(size_t)worst_set * e->nv + worst_i].max_ab)
        worst_set = k, worst_i = i;
  }
  /* the envelope over the span of the worst train and speed */
  double ys[ENV_SPAN + 1], as[ENV_SPAN + 1];
  if (!rc) {
    vbi_analytic_params q = e->m.p;
    if (nsets > 1) q.axles = hslm[worst_set], q.naxles = nh[worst_set];
    q.v = e->v[worst_i];
    /* supports hold the deck still (no DAF there): NaN, which gnuplot skips; cf's tip moves */
    for (int i = 0; i <= ENV_SPAN && !rc; i++) {
      double P = (double)i / ENV_SPAN;
      ys[i] = as[i] = NAN;
      if (i == 0 || (i == ENV_SPAN && e->m.p.bc != VBI_BC_CF)) continue;
      vbi_study_envelope_row r;
      int st = vbi_study_envelope(&q, &P, 1, e->after, e->dt, &r);
      if (st) rc = cli_status(c->name, st, "the envelope over the span");
      else ys[i] = r.max_yb, as[i] = r.max_ab;
    }
  }
  cli_plot pl;
  if (!rc) rc = cli_plot_begin(c, a->out, a->size, &pl);
  if (rc) {
    free(rows);
    return rc;
  }
  FILE *g = pl.gp;
  fputs("$d << EOD\n", g);
  for (size_t i = 0; i < e->nv; i++) {
    num(g, cli_envelope_kmh(e, i), 0);
    for (int k = 0; k < nsets; k++) {
      num(g, rows[(size_t)k * e->nv + i].max_ab, 0);
      num(g, rows[(size_t)k * e->nv + i].daf, k + 1 == nsets);
    }
  }
  fputs("EOD\n$s << EOD\n", g);
  for (int i = 0; i <= ENV_SPAN; i++) {
    num(g, (double)i / ENV_SPAN, 0);
    num(g, 1e3 * ys[i], 0);
    num(g, as[i], 1);
  }
  fputs("EOD\n", g);
  cli_fprintf(
      g, "set multiplot layout 3,1 title \"%s, L %g m, %d modes\"\nset key outside right\nset xlabel 'speed (km/h)'\n",
      vbi_bc_describe(e->m.p.bc), e->m.p.bridge.L, e->m.p.modes);
  /* ten distinguishable colours (gnuplot's default cycle has eight) */
  static const char *const colour[ENV_SETS] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                               "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  cli_fprintf(g, "set xrange [%.9g:%.9g]\n", cli_envelope_kmh(e, 0), cli_envelope_kmh(e, e->nv - 1));
  fputs("set ylabel 'peak deck acceleration (m/s^2)'\nplot ", g);
  for (int k = 0; k < nsets; k++)
    cli_fprintf(g, "$d u 1:%d w l lw 1.5 lc rgb '%s' title '%s', ", 2 + 2 * k, colour[k], label[k]);
  fputs("3.5 w l dt 2 lc rgb 'black' title 'ballasted 3.5', 5 w l dt 3 lc rgb 'black' title 'direct fastening 5'\n", g);
  fputs("set ylabel 'DAF (displacement)'\nplot ", g);
  for (int k = 0; k < nsets; k++)
    cli_fprintf(g, "%s$d u 1:%d w l lw 1.5 lc rgb '%s' title '%s'", k ? ", " : "", 3 + 2 * k, colour[k], label[k]);
  cli_fprintf(
      g,
      "\nset autoscale x\nset xlabel 'x / L'\nset ylabel 'max |y_b| (mm)'\nset y2label 'max |a_b| (m/s^2)'\nset y2tics\n"
      "set title '%s at %.6g km/h: the envelope over the span'\n"
      "plot $s u 1:2 w lp pt 7 title 'displacement', $s u 1:3 axes x1y2 w lp pt 5 title 'acceleration'\n",
      label[worst_set], cli_envelope_kmh(e, worst_i));
  fputs("unset multiplot\n", g);
  free(rows);
  return cli_plot_end(c, &pl, a->out);
}

/* ---- plot tmd ---- */

typedef struct {
  cli_tmd t;
  cli_size size;
  const char *out;
} tmd_t;

static const cli_option tmd_options[] = {
    PLOT_OPTIONS(tmd_t),
    CLI_OPT_INCLUDE(tmd_t, t, cli_tmd_design_options),
    CLI_OPT_END,
};

static void tmd_init(void *va) {
  tmd_t *a = va;
  cli_tmd_init(&a->t);
  a->size = (cli_size){1200, 1000};
}

static int tmd_check(const cli_command *c, void *va) {
  tmd_t *a = va;
  if (!a->t.e.speeds) return cli_error(c->name, "--speeds: required (the reduction is drawn against speed)");
  if (a->t.reduction) return cli_error(c->name, "--reduction: not here (vbi tmd writes the table)");
  return cli_tmd_check(c, &a->t);
}
static void tmd_cleanup(void *va) { cli_tmd_free(&((tmd_t *)va)->t); }

#define TMD_FRF 600 /* samples of the receptance over 0.5..1.5 f_n */

static int tmd_run(const cli_command *c, void *va) {
  tmd_t *a = va;
  cli_tmd *t = &a->t;
  int rc = cli_tmd_run(c, t);
  if (rc) return rc;
  const cli_envelope *e = &t->e;
  const vbi_tmd_design *d = &t->d;
  /* the mode as a unit oscillator, and each damper's 2-DOF receptance on it */
  const vbi_tmd *dv[2] = {&d->tmd, t->optimise ? &t->opt.best : NULL};
  double frf[3][TMD_FRF];
  for (int k = 0; k < 3; k++) {
    const vbi_tmd *x = k ? dv[k - 1] : NULL;
    for (int i = 0; i < TMD_FRF; i++) {
      double r = 0.5 + (double)i / (TMD_FRF - 1), m = 0, kt = 0, ct = 0;
      if (x) {
        double mu = x->m / d->modal_mass, ft = x->f / d->f_n; /* M = k = 1, w_n = 1 */
        m = mu, kt = mu * ft * ft, ct = 2 * x->xi * mu * ft;
      }
      frf[k][i] = NAN;
      if (k == 2 && !x) continue;
      if (vbi_tmd_receptance(1, 1, 2 * d->xi_n, m, kt, ct, r, &frf[k][i])) frf[k][i] = NAN;
    }
  }
  cli_plot pl;
  if ((rc = cli_plot_begin(c, a->out, a->size, &pl))) return rc;
  FILE *g = pl.gp;
  fputs("$d << EOD\n", g);
  for (size_t i = 0; i < e->nv; i++) {
    num(g, cli_envelope_kmh(e, i), 0);
    for (int k = 0; k < 4; k++) num(g, t->per[k * e->nv + i], k == 3);
  }
  fputs("EOD\n$f << EOD\n", g);
  for (int i = 0; i < TMD_FRF; i++) {
    num(g, 0.5 + (double)i / (TMD_FRF - 1), 0);
    for (int k = 0; k < 3; k++) num(g, frf[k][i], k == 2);
  }
  fputs("EOD\n", g);
  int acc = t->objective == VBI_QUANTITY_A;
  cli_fprintf(
      g, "set multiplot layout 2,1 title \"%s, L %g m: a damper of %.3g kg (mu %.3g) for mode %d at x = %.3g L\"\n",
      vbi_bc_describe(e->m.p.bc), e->m.p.bridge.L, d->tmd.m, d->mu, d->mode, d->x / e->m.p.bridge.L);
  cli_fprintf(g, "set key outside right\nset xlabel 'speed (km/h)'\nset ylabel 'peak deck %s (%s)'\n",
              acc ? "acceleration" : "displacement", acc ? "m/s^2" : "mm");
  double sc = acc ? 1 : 1e3;
  cli_fprintf(g,
              "plot $d u 1:($2*%g) w l lw 2 lc rgb 'black' title 'no damper', "
              "$d u 1:($3*%g) w l lw 1.5 lc rgb '#1f77b4' title '%s'",
              sc, sc, vbi_tmd_rule_name((vbi_tmd_rule)t->rule));
  if (t->optimise) cli_fprintf(g, ", $d u 1:($4*%g) w l lw 1.5 lc rgb '#d62728' title 'optimised'", sc);
  if (t->mtmd) cli_fprintf(g, ", $d u 1:($5*%g) w l lw 1.5 dt 4 lc rgb '#2ca02c' title 'MTMD x %d'", sc, t->mtmd);
  if (acc)
    fputs(", 3.5 w l dt 2 lc rgb 'gray' title 'ballasted 3.5', 5 w l dt 3 lc rgb 'gray' title 'direct fastening 5'", g);
  fputs("\nset xlabel 'f / f_n'\nset ylabel '|X/F| k (mode as an oscillator)'\nset logscale y\n", g);
  fputs("plot $f u 1:2 w l lw 2 lc rgb 'black' title 'no damper', $f u 1:3 w l lw 1.5 lc rgb '#1f77b4' title 'tuned'",
        g);
  if (t->optimise) fputs(", $f u 1:4 w l lw 1.5 lc rgb '#d62728' title 'optimised'", g);
  fputs("\nunset multiplot\n", g);
  return cli_plot_end(c, &pl, a->out);
}

/* ---- plot stabilization ---- */

typedef struct {
  cli_reading r;
  cli_ssi ssi;
  double fmax;
  cli_size size;
  const char *out;
} stab_t;

static const cli_option stab_options[] = {
    PLOT_OPTIONS(stab_t),
    CLI_OPT_DOUBLE(stab_t, fmax, "fmax", "Hz", "upper end of the frequency axis", CLI_ABOVE(0),
                   .def = "1.2 f_d5 (or Nyquist)"),
    CLI_OPT_INCLUDE(stab_t, r.s, cli_signal_options),
    CLI_OPT_INCLUDE(stab_t, ssi, cli_ssi_options),
    CLI_OPT_INCLUDE(stab_t, r.m, cli_model_options),
    CLI_OPT_END,
};

static void stab_init(void *va) {
  stab_t *a = va;
  cli_reading_init(&a->r);
  cli_ssi_init(&a->ssi);
  a->fmax = NAN;
  a->size = (cli_size){1200, 800};
}

static int stab_check(const cli_command *c, void *va) {
  stab_t *a = va;
  if (a->ssi.poles) return cli_error(c->name, "--poles: not here (vbi identify --method ssi writes them)");
  return cli_reading_check(c, &a->r);
}

static int stab_run(const cli_command *c, void *va) {
  stab_t *a = va;
  double *x, dt;
  size_t n;
  int rc = cli_signal_get(c, &a->r.s, &a->r.m, &a->r.cfg, &x, &n, &dt, NULL);
  if (rc) return rc;
  rc = cli_ssi_check(c, &a->ssi, VBI_SSI_COV, n, dt);
  vbi_ssi_window *w = NULL;
  size_t nw = 0;
  if (!rc) rc = cli_ssi_run(c, &a->ssi, VBI_SSI_COV, x, n, dt, &w, &nw);
  free(x);
  if (rc) return rc;
  enum { SHOWN = 5 };
  vbi_roots_mode md[SHOWN];
  int nm = a->r.m.p.modes < SHOWN ? a->r.m.p.modes : SHOWN, theory = !a->r.s.input;
  if (theory && vbi_roots_bridge_modes(a->r.m.p.bc, &a->r.m.p.bridge, nm, md)) theory = 0;
  double fmax = !isnan(a->fmax) ? a->fmax : (theory ? 1.2 * md[nm - 1].f_d : 0.5 / dt);
  cli_plot pl;
  if ((rc = cli_plot_begin(c, a->out, a->size, &pl))) {
    vbi_ssi_windows_free(w, nw);
    return rc;
  }
  FILE *g = pl.gp;
  const vbi_ssi_result *r = &w[0].r;
  for (int q = 0; q < 2; q++) { /* $u: unstable poles, $s: stable ones */
    cli_fprintf(g, "$%c << EOD\n", q ? 's' : 'u');
    for (size_t k = 0; k < r->npoles; k++)
      if (r->poles[k].stable == q && r->poles[k].f <= fmax)
        cli_fprintf(g, "%.9g %d\n", r->poles[k].f, r->poles[k].order);
    fputs("EOD\n", g);
  }
  fputs("$m << EOD\n", g);
  for (size_t k = 0; k < r->nmodes; k++) cli_fprintf(g, "%.9g\n", r->modes[k].f);
  fputs("EOD\n", g);
  cli_fprintf(g, "set title \"stabilization diagram: %s, SSI-COV, %zu samples, %d block rows\"\n", a->r.s.signal, n,
              r->lags);
  cli_fprintf(g, "set xlabel 'frequency (Hz)'\nset ylabel 'model order'\nset xrange [0:%.9g]\nset yrange [0:%d]\n",
              fmax, a->ssi.cfg.order_max + 2);
  fputs("set key outside right\n", g);
  for (int k = 0; theory && k < nm; k++)
    cli_fprintf(g, "set arrow from %.9g, graph 0 to %.9g, graph 1 nohead dt 2 lc rgb 'gray40'\n", md[k].f_d, md[k].f_d);
  cli_fprintf(g,
              "plot $m u 1:(0):(0):(%d) w vectors nohead lc rgb '#1f77b4' lw 1.5 title 'identified mode', "
              "$u u 1:2 w p pt 6 ps 0.6 lc rgb '#9a9a9a' title 'pole', "
              "$s u 1:2 w p pt 7 ps 0.8 lc rgb '#d62728' title 'stable pole'",
              a->ssi.cfg.order_max + 2);
  if (theory) fputs(", NaN w l dt 2 lc rgb 'gray40' title 'theory f_dn'", g);
  fputc('\n', g);
  vbi_ssi_windows_free(w, nw);
  return cli_plot_end(c, &pl, a->out);
}

/* ---- plot fe ---- */

typedef struct {
  cli_model m;
  double at, dt;
  int elements, decoupled, convergence;
  cli_list spans;
  const char *car;
  vbi_fe_car carp; /* --car, parsed by fe_check */
  vbi_fe_vehicle veh;
  cli_size size;
  const char *out;
  size_t n;
} fe_t;

static const cli_option fe_options[] = {
    PLOT_OPTIONS(fe_t),
    CLI_OPT_DOUBLE(fe_t, at, "at", "P", "deck point, a fraction of L in [0, 1]", CLI_RANGE(0, 1)),
    CLI_OPT_DT(fe_t, dt, "the FE's time step (Newmark's)"),
    CLI_OPT_INT(fe_t, elements, "elements", "N", "Hermite beam elements, 1..200000", CLI_RANGE(1, 200000)),
    CLI_OPT_FLAG(fe_t, decoupled, "decoupled", "the FE deck takes the static axle loads (the exact engine's model)"),
    CLI_OPT_FLAG(fe_t, convergence, "convergence",
                 "instead: the decoupled FE's errors against the exact closed form, log-log, against dt (8N elements) "
                 "and against the element size (dt/16), as vbi fe --convergence"),
    CLI_OPT_STRING(fe_t, car, "car", "ktx|MV,IV,MS,IS,MW,K1,C1,K2,C2,LV,LW",
                   "instead: seed 004's car over the deck (Figs. 7-9): the deck at the spans' middles, the carbody's "
                   "bounce and pitch (FE only: there is no exact answer to draw)"),
    CLI_OPT_LIST(fe_t, spans, "spans", "L1,L2,...", "--car: a continuous deck of equal spans (m)", CLI_ABOVE(0),
                 .def = "one span of --L"),
    CLI_OPT_INCLUDE(fe_t, m, cli_model_options),
    CLI_OPT_END,
};

static void fe_init(void *va) {
  fe_t *a = va;
  cli_model_init(&a->m);
  a->at = 0.5;
  a->dt = 1e-3;
  a->elements = 10;
  a->size = (cli_size){1200, 800};
}

static int fe_check(const cli_command *c, void *va) {
  fe_t *a = va;
  int rc;
  if (a->spans.n && !a->car) return cli_error(c->name, "--spans: only with --car");
  if (a->car && a->convergence) return cli_error(c->name, "--convergence: not with --car (no exact answer for a car)");
  if ((rc = cli_fe_spans(c, &a->spans, &a->m))) return rc;
  rc = cli_model_check(c, &a->m, 1); /* after the span's length is known */
  if (!rc) rc = cli_model_single(c, &a->m);
  if (rc) return rc;
  {
    vbi_fe_options o; /* the finest mesh the plot runs */
    vbi_fe_options_default(&o);
    o.elements = a->elements * (a->convergence ? 16 : 1);
    o.spans = a->spans.n ? a->spans.v : NULL;
    o.nspans = a->spans.n;
    char why[400];
    if ((double)a->elements * (a->convergence ? 16 : 1) > VBI_FE_ELEMENTS_MAX)
      return cli_error(c->name, "--elements: at most %d in all", VBI_FE_ELEMENTS_MAX);
    if (vbi_fe_why(&a->m.p, &o, why, sizeof why)) {
      if (!strncmp(why, "elements", 8)) return cli_error(c->name, "--elements: %s", strchr(why, ':') + 2);
      if (!strncmp(why, "tmds", 4)) return cli_error(c->name, "--tmd: %s", strchr(why, ':') + 2);
      return cli_why(c, why);
    }
  }
  char why[400];
  double span = a->m.p.bridge.L / a->m.p.v;
  if (a->car) {
    if ((rc = cli_fe_car(c, a->car, a->m.p.g, &a->carp, &a->veh))) return rc;
    span = (a->m.p.bridge.L * (double)(a->spans.n ? a->spans.n : 1) + a->carp.lv + a->carp.lw) / a->m.p.v;
  }
  if (vbi_study_record_why(span, a->dt, 8, PLOT_SAMPLES * sizeof(double), &a->n, why, sizeof why)) {
    const char *rest = strstr(why, ": ");
    return cli_error(c->name, "--dt%s (a plot takes at most %d samples)", rest ? rest : why, PLOT_SAMPLES);
  }
  return CLI_OK;
}

/* The FE's options from the plot's --elements and --decoupled. */
static vbi_fe_options fe_options_of(const fe_t *a) {
  vbi_fe_options o;
  vbi_fe_options_default(&o);
  o.elements = a->elements;
  o.coupled = !a->decoupled;
  return o;
}

/* After a solve (status st, of what): the plot begun, or the error; the
 * buffer b freed when there is no plot. */
static int fe_plot_begin(const cli_command *c, const fe_t *a, int st, const char *what, double *b, cli_plot *pl) {
  int rc = st ? cli_status(c->name, st, what) : cli_plot_begin(c, a->out, a->size, pl);
  if (rc) free(b);
  return rc;
}

/* Seed 004's Figs. 7-9: a car over the deck, FE only. */
static int fe_car_run(const cli_command *c, fe_t *a) {
  size_t n = a->n, ns = a->spans.n ? a->spans.n : 1;
  double off = 0, x[VBI_FE_SPANS_MAX];
  for (size_t i = 0; i < ns; i++) x[i] = (i + 0.5) * a->m.p.bridge.L;
  double *b = malloc((ns + 4) * n * sizeof *b);
  if (!b) return cli_fail(c->name, "out of memory");
  vbi_signal br[VBI_FE_SPANS_MAX], dofs[10];
  memset(dofs, 0, sizeof dofs);
  for (size_t i = 0; i < ns; i++) br[i] = (vbi_signal){b + i * n, NULL, NULL};
  dofs[0] = (vbi_signal){b + ns * n, NULL, b + (ns + 1) * n};
  dofs[1] = (vbi_signal){b + (ns + 2) * n, NULL, b + (ns + 3) * n};
  vbi_fe_options o = fe_options_of(a);
  o.spans = a->spans.n ? a->spans.v : NULL;
  o.nspans = a->spans.n;
  o.vehicles = &a->veh;
  o.offsets = &off;
  o.nvehicles = 1;
  o.dofs = dofs;
  int st = vbi_fe_solve(&a->m.p, &o, a->dt, n, NULL, ns, x, br, NULL, NULL);
  cli_plot pl;
  int rc = fe_plot_begin(c, a, st, "the finite-element solution", b, &pl);
  if (rc) return rc;
  FILE *g = pl.gp;
  fputs("$d << EOD\n", g);
  for (size_t k = 0; k < n; k++) {
    cli_fprintf(g, "%.9g", (double)k * a->dt);
    for (size_t i = 0; i < ns + 4; i++) cli_fprintf(g, " %.9g", b[i * n + k] * (i < ns + 1 || i == ns + 2 ? 1e3 : 1));
    fputc('\n', g);
  }
  fputs("EOD\n", g);
  cli_fprintf(
      g,
      "set multiplot layout 2,2 title \"seed 004's car at %g m/s over %zu span%s of %g m: %d elements a span, dt %g "
      "s (FE, %s)\"\n",
      a->m.p.v, ns, ns == 1 ? "" : "s", a->m.p.bridge.L, a->elements, a->dt, a->decoupled ? "decoupled" : "coupled");
  fputs("set xlabel 't (s)'\nset key bottom right\nset ylabel 'deck deflection (mm)'\nplot ", g);
  for (size_t i = 0; i < ns; i++)
    cli_fprintf(g, "%s$d u 1:%zu w l lw 1.5 title 'middle of span %zu'", i ? ", " : "", i + 2, i + 1);
  fputc('\n', g);
  cli_fprintf(g, "set ylabel 'carbody bounce (mm)'\nplot $d u 1:%zu w l lw 1.5 lc rgb '#d62728' notitle\n", ns + 2);
  cli_fprintf(g, "set ylabel 'carbody bounce acceleration (m/s^2)'\nplot $d u 1:%zu w l lc rgb '#d62728' notitle\n",
              ns + 3);
  cli_fprintf(
      g, "set ylabel 'carbody pitch (mrad)'\nplot $d u 1:%zu w l lw 1.5 lc rgb '#2ca02c' notitle\nunset multiplot\n",
      ns + 4);
  free(b);
  return cli_plot_end(c, &pl, a->out);
}

/* The convergence of the decoupled FE, log-log. */
static int fe_conv_run(const cli_command *c, fe_t *a) {
  double err[2][4][4], h[2][4];
  const int mult[4] = {1, 2, 4, 8};
  for (int r = 0; r < 2; r++)
    for (int i = 0; i < 4; i++) {
      vbi_fe_options o;
      vbi_fe_options_default(&o);
      o.elements = r ? a->elements * mult[i] : a->elements * 16;
      double dt = r ? a->dt / 32 : a->dt / mult[i];
      h[r][i] = r ? a->m.p.bridge.L / o.elements : dt;
      int st = vbi_fe_errors(&a->m.p, &o, dt, a->at, err[r][i]);
      if (st) return cli_status(c->name, st, "the convergence study");
    }
  cli_plot pl;
  int rc = cli_plot_begin(c, a->out, a->size, &pl);
  if (rc) return rc;
  FILE *g = pl.gp;
  for (int r = 0; r < 2; r++) {
    cli_fprintf(g, "$%c << EOD\n", r ? 'h' : 't');
    for (int i = 0; i < 4; i++)
      cli_fprintf(g, "%.9g %.9g %.9g %.9g %.9g\n", h[r][i], err[r][i][0], err[r][i][1], err[r][i][2], err[r][i][3]);
    fputs("EOD\n", g);
  }
  cli_fprintf(g,
              "set multiplot layout 1,2 title \"%s bridge, v = %g m/s: the decoupled FE against the exact closed form "
              "(%d modes)\"\n",
              vbi_bc_describe(a->m.p.bc), a->m.p.v, a->m.p.modes);
  fputs("set logscale xy\nset format y '10^{%L}'\nset ylabel 'max |FE - exact| / max |exact|'\nset key bottom right\n",
        g);
  const char *st[4] = {"y_b", "a_b", "y_v", "a_v"}, *col[4] = {"#1f77b4", "#9467bd", "#d62728", "#ff7f0e"};
  for (int r = 0; r < 2; r++) {
    cli_fprintf(g, "set xlabel '%s'\nplot ", r ? "element size h (m), dt/32" : "dt (s), 16 N elements");
    for (int q = 0; q < 4; q++)
      cli_fprintf(g, "$%c u 1:%d w lp pt 7 lw 1.5 lc rgb '%s' title '%s', ", r ? 'h' : 't', q + 2, col[q], st[q]);
    /* slopes 2 (dt) and 3 (h) through the vehicle's last point */
    cli_fprintf(g, "%.9g * (x / %.9g)**%d w l dt 2 lc rgb 'gray' title 'order %d'\n", err[r][3][2], h[r][3], r ? 3 : 2,
                r ? 3 : 2);
  }
  fputs("unset multiplot\n", g);
  return cli_plot_end(c, &pl, a->out);
}

static int fe_run(const cli_command *c, void *va) {
  fe_t *a = va;
  if (a->car) return fe_car_run(c, a);
  if (a->convergence) return fe_conv_run(c, a);
  size_t n = a->n;
  double *b = malloc(8 * n * sizeof *b), x = a->at * a->m.p.bridge.L;
  if (!b) return cli_fail(c->name, "out of memory");
  vbi_signal ev = {b, NULL, b + n}, eb = {b + 2 * n, NULL, b + 3 * n}, fv = {b + 4 * n, NULL, b + 5 * n},
             fb = {b + 6 * n, NULL, b + 7 * n};
  vbi_fe_options o = fe_options_of(a);
  int st = vbi_study_response(&a->m.p, VBI_SOLVER_EXACT, NULL, a->dt, n, &ev, 1, &x, &eb);
  if (!st) st = vbi_fe_solve(&a->m.p, &o, a->dt, n, &fv, 1, &x, &fb, NULL, NULL);
  cli_plot pl;
  int rc = fe_plot_begin(c, a, st, "the responses", b, &pl);
  if (rc) return rc;
  FILE *g = pl.gp;
  fputs("$d << EOD\n", g);
  for (size_t k = 0; k < n; k++)
    cli_fprintf(g, "%.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", (double)k * a->dt, b[2 * n + k] * 1e3,
                b[6 * n + k] * 1e3, b[3 * n + k], b[7 * n + k], b[k] * 1e3, b[4 * n + k] * 1e3, b[n + k], b[5 * n + k]);
  fputs("EOD\n", g);
  cli_fprintf(g,
              "set multiplot layout 2,2 title \"%s bridge, v = %g m/s: %d elements, dt %g s (%s) against the exact "
              "closed form (%d modes)\"\n",
              vbi_bc_describe(a->m.p.bc), a->m.p.v, a->elements, a->dt, a->decoupled ? "decoupled" : "coupled",
              a->m.p.modes);
  fputs("set xlabel 't (s)'\nset key bottom right\n", g);
  const char *ex = "w l lw 2 lc rgb '#1f77b4' title 'exact'", *fe = "w p pt 7 ps 0.4 lc rgb '#d62728' title 'FE'";
  cli_fprintf(g, "set ylabel 'y_b at %g L (mm)'\nplot $d u 1:2 %s, $d u 1:3 %s\n", a->at, ex, fe);
  cli_fprintf(g, "set ylabel 'a_b at %g L (m/s^2)'\nplot $d u 1:4 %s, $d u 1:5 %s\n", a->at, ex, fe);
  cli_fprintf(g, "set ylabel 'y_v (mm)'\nplot $d u 1:6 %s, $d u 1:7 %s\n", ex, fe);
  cli_fprintf(g, "set ylabel 'a_v (m/s^2)'\nplot $d u 1:8 %s, $d u 1:9 %s\nunset multiplot\n", ex, fe);
  free(b);
  return cli_plot_end(c, &pl, a->out);
}

static const cli_command plot_response = {
    CLI_ABOUT("plot response", "[options] -o FILE.png|FILE.svg",
              "bridge and vehicle displacement and acceleration (the paper's Figs. 5-6)"),
    .description = "Bridge displacement and acceleration at --at P (default: the paper's sensor),\n"
                   "vehicle displacement and acceleration; --after s adds the free vibration.",
    CLI_HANDLERS(resp_t, resp_options, resp_init, resp_check, resp_run),
};

static const cli_command plot_spectrum = {
    CLI_ABOUT("plot spectrum", "[options] -o FILE.png|FILE.svg",
              "spectra of bridge and vehicle, theory and estimates (Figs. 7, 13, 15)"),
    .description = "Amplitude spectra of the bridge at the sensor and of the vehicle, with the\n"
                   "theoretical frequencies f_dn (dashed), the hump pairs f_dn -+ a_n v/2pi\n"
                   "(dotted) and the estimates (points), as the paper's Figs. 7, 13, 15.",
    CLI_HANDLERS(spec_t, spec_options, spec_init, spec_check, spec_run),
};

static const cli_command plot_sweep = {
    CLI_ABOUT("plot sweep", "--param NAME --values LIST [options] -o FILE.png|FILE.svg",
              "max|a_v|/g and the identification errors against a swept parameter"),
    .description = "max|a_v|/g and the identification errors against the swept parameter; takes\n"
                   "the options of vbi sweep.",
    CLI_HANDLERS(sweep_t, sweep_options, sweep_init, sweep_check, sweep_run),
    .cleanup = sweep_cleanup,
};

static const cli_command plot_envelope = {
    CLI_ABOUT("plot envelope", "--speeds A:B:STEP [options] -o FILE.png|FILE.svg",
              "peak deck acceleration and DAF against speed for HSLM-A1..A10, the envelope over the span"),
    .description = "The peak deck acceleration against speed with EN 1990 A2's limits (3.5 and 5 m/s^2),\n"
                   "the DAF against speed, for HSLM-A1..A10 (or the --train / --axles set given), and\n"
                   "the envelope over the span of the train and speed with the largest acceleration;\n"
                   "takes the options of vbi envelope.",
    CLI_HANDLERS(env_t, env_options, env_init, env_check, env_run),
    .cleanup = env_cleanup,
};

static const cli_command plot_tmd = {
    CLI_ABOUT("plot tmd", "--train T --speeds A:B:STEP [options] -o FILE.png|FILE.svg",
              "a damper's reduction of the peak deck response against speed, and the mode's receptance"),
    .description = "The largest deck acceleration (or displacement, --objective y) against speed without a\n"
                   "damper, with the rule's damper, optimised (--optimise) and split (--mtmd), and the\n"
                   "mode's receptance as a 2-DOF system with each damper; takes the options of vbi tmd.",
    CLI_HANDLERS(tmd_t, tmd_options, tmd_init, tmd_check, tmd_run),
    .cleanup = tmd_cleanup,
};

static const cli_command plot_stabilization = {
    CLI_ABOUT("plot stabilization", "--signal vehicle|bridge[@P] [options] -o FILE.png|FILE.svg",
              "the SSI stabilization diagram of a signal: poles by order, stable ones marked, f_dn dashed"),
    .description = "Every pole of the covariance-driven SSI of the signal by model order (grey), the stable\n"
                   "ones (red), the identified modes (blue lines) and, for the model's own signal, the\n"
                   "theoretical damped bridge frequencies f_dn (dashed), as the seed's Figs. 3-5; takes the\n"
                   "signal and SSI options of vbi identify.",
    CLI_HANDLERS(stab_t, stab_options, stab_init, stab_check, stab_run),
};

static const cli_command plot_fe = {
    CLI_ABOUT("plot fe", "[options] -o FILE.png|FILE.svg",
              "the finite-element solution against the exact one (seed 004's Figs. 5-6)"),
    .description = "The deck's deflection and acceleration at --at P and the vehicle's, from vbi fe (points:\n"
                   "--elements, --dt, coupled unless --decoupled) and from the exact closed form (lines), as\n"
                   "seed 004's Figs. 5-6 (its case: 10 elements, dt 1 ms).  --convergence draws the decoupled\n"
                   "FE's errors against dt and the element size instead; --car a car over --spans (its Figs.\n"
                   "7-9: the deck, the carbody's bounce and pitch).",
    CLI_HANDLERS(fe_t, fe_options, fe_init, fe_check, fe_run),
};

static const cli_command *const plots[] = {&plot_response, &plot_spectrum,      &plot_sweep, &plot_envelope,
                                           &plot_tmd,      &plot_stabilization, &plot_fe,    NULL};

const cli_command cli_cmd_plot = {
    CLI_ABOUT("plot", "response|spectrum|sweep|envelope|tmd|stabilization|fe [options] -o FILE.png|FILE.svg",
              "PNG/SVG plots of responses, spectra, sweeps, railway envelopes and dampers (gnuplot)"),
    .description = "Plots drawn by gnuplot (scripts/deps installs it): the data go to gnuplot\n"
                   "through a pipe and the image comes back the same way, written like any -o\n"
                   "file.  VBI_GNUPLOT names another gnuplot, VBI_GNUPLOT_TIMEOUT its time limit\n"
                   "in seconds [60].",
    .sub = plots,
};
