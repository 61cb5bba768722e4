/* vbi response and vbi coupled: time histories of the vehicle and of
 * bridge points, exact (closed form) or coupled (integrated). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../model.h"
#include "../nd.h"
#include "../noise.h"
#include "../options.h"
#include "../out.h"
#include "../progress.h"

typedef struct {
  cli_model m;
  double dt, after, tol;
  int max_steps, progress;
  const char *vehicle; /* vbi coupled --vehicle sprung|mass */
  int rolling;
  const char *wheel; /* vbi coupled --wheel MW,KW,CW */
  vbi_ode_wheel w;
  cli_list at;
  double at_default[1];
  const char *out;
  int dimensionless;
  int contact; /* vbi response --contact */
  cli_noise noise;
  size_t n; /* samples, set by check */
} args_t;

#define RECORD_OPTIONS                                                                                 \
  CLI_OPT_GROUP("Sampling and output"), CLI_OPT_DT(args_t, dt, "time step"),                           \
      CLI_OPT_LIST(args_t, at, "at", "P1,P2,...", "bridge points as fractions of L", CLI_RANGE(0, 1)), \
      CLI_OPT_AFTER(args_t, after, "free vibration after the vehicle leaves"),                         \
      CLI_OPT_DIMENSIONLESS(args_t, dimensionless), CLI_OPT_INCLUDE(args_t, noise, cli_noise_options), \
      CLI_OPT_OUTPUT(args_t, out)

static const cli_option response_options[] = {
    CLI_OPT_INCLUDE(args_t, m, cli_model_options),
    CLI_OPT_INCLUDE(args_t, m, cli_tmd_options),
    RECORD_OPTIONS,
    CLI_OPT_FLAG(args_t, contact, "contact",
                 "the contact point under each wheel: exact (yc, vc, ac: deck under it plus road, total time "
                 "derivatives) and back-calculated from the vehicle's yv, vv, av by its equation of motion "
                 "(yc_est, vc_est, ac_est), with their gaps in the metadata"),
    CLI_OPT_END,
};

static const cli_option coupled_options[] = {
    CLI_OPT_INCLUDE(args_t, m, cli_model_options),
    CLI_OPT_INCLUDE(args_t, m, cli_tmd_options),
    RECORD_OPTIONS,
    CLI_OPT_GROUP("Integrator"),
    CLI_OPT_STRING(args_t, vehicle, "vehicle", "sprung|mass",
                   "each vehicle a sprung mass (the model's), or a rolling mass (its mv riding the deck rigidly, "
                   "its inertia on the bridge: Biggs' moving mass; the exact moving-force bridge response is then "
                   "given beside it as yb_force@P, vb_force@P, ab_force@P)"),
    CLI_OPT_STRING(args_t, wheel, "wheel", "MW,KW,CW",
                   "two-mass vehicles: every body (the vehicle's mv, kv or fv, cv or xi-v) rides a wheel of MW kg "
                   "on a tyre of KW N/m and CW N*s/m (seed 002 eq. 60-61); its weight MW g joins the axle's load",
                   .def = ""),
    CLI_OPT_TOL(args_t, tol, "error tolerance of each step"),
    CLI_OPT_MAX_STEPS(args_t, max_steps),
    CLI_OPT_FLAG(args_t, progress, "progress", "a progress bar on stderr even when it is not a terminal"),
    CLI_OPT_END,
};

static void init(void *va) {
  args_t *a = va;
  cli_model_init(&a->m);
  a->dt = 1e-3;
  a->tol = 1e-10;
  a->max_steps = 0; /* the library's default for the mode count */
  a->vehicle = "sprung";
  a->at_default[0] = 0.5;
  a->at = (cli_list){a->at_default, 1, 0};
  cli_noise_init(&a->noise);
}

/* An axle set or a profile: per-vehicle contact force and road columns. */
static int extended(const args_t *a) { return a->m.p.axles != NULL || a->m.p.profile != NULL; }

/* Columns after t, x: y, v, a (+ fc, r) per vehicle, y, v, a per point
 * (twice with rolling masses: the moving force's beside them), then z,
 * stroke, its rate and the force per damper, then the contact points,
 * exact and estimated, per vehicle. */
static size_t ncols(const args_t *a, const vbi_analytic_info *in) {
  return (extended(a) ? 5 : 3) * in->vehicles + (a->rolling ? 6 : 3) * a->at.n + 4 * in->tmds +
         (a->contact ? 6 * in->vehicles : 0);
}

static void vehicle_label(char *buf, size_t size, const char *what, size_t k, size_t V) {
  if (V == 1) cli_snprintf(buf, size, "%s", what);
  else cli_snprintf(buf, size, "%s%zu", what, k + 1);
}

static int check(const cli_command *c, void *va) {
  args_t *a = va;
  if (strcmp(a->vehicle, "sprung") && strcmp(a->vehicle, "mass"))
    return cli_error(c->name, "--vehicle: '%.40s' is not sprung or mass", a->vehicle);
  a->rolling = !strcmp(a->vehicle, "mass");
  if (a->wheel) {
    double w[3] = {0, 0, 0};
    int ok = cli_numbers(a->wheel, 3, w);
    a->w = (vbi_ode_wheel){w[0], w[1], w[2]};
    if (!ok || !(a->w.mw > 0) || !(a->w.kw > 0) || !(a->w.cw >= 0) || !isfinite(a->w.mw) || !isfinite(a->w.kw) ||
        !isfinite(a->w.cw))
      return cli_error(c->name, "--wheel: '%.60s' is not MW,KW,CW (kg > 0, N/m > 0, N*s/m >= 0)", a->wheel);
    if (a->rolling) return cli_error(c->name, "--wheel: not with --vehicle mass (a rolling mass has no tyre)");
  }
  int rc = cli_model_check(c, &a->m, 1);
  if (!rc) rc = cli_noise_check(c, &a->noise);
  if (rc) return rc;
  if (a->rolling && a->m.p.profile) {
    vbi_profile_info pi;
    if (!vbi_profile_get_info(a->m.p.profile, &pi) && pi.h != 0)
      return cli_error(c->name,
                       "--vehicle mass: not over a ramp or a step (a rigid mass takes an impulse at each corner)");
  }
  vbi_analytic_info in;
  vbi_analytic_params_info(&a->m.p, &in);
  if (a->rolling && in.vehicles == 0)
    return cli_error(c->name, "--vehicle mass: the axle set has no masses (give an axle an mv_kg)");
  if (a->contact && in.vehicles == 0)
    return cli_error(c->name, "--contact: the axle set has no vehicles (give an axle an mv_kg)");
  if ((rc = cli_points_distinct(c->name, "--at", &a->at))) return rc;
  char why[400];
  if (vbi_study_record_why(in.t_exit + a->after, a->dt, ncols(a, &in), 0, &a->n, why, sizeof why)) {
    /* the record runs to the last exit plus --after */
    const char *rest = strstr(why, ": ");
    return cli_error(c->name, "--dt, --after, --at%s", rest ? rest : why);
  }
  if (a->contact && a->n < 6)
    return cli_error(c->name, "--contact: --dt %g s gives %zu samples, the estimate needs 6", a->dt, a->n);
  return CLI_OK;
}

static void progress(double t, double t_end, void *data) { cli_bar_draw(data, t, t_end); }

static int run(const cli_command *c, void *va) {
  args_t *a = va;
  int coupled = c->options == coupled_options, ext = extended(a);
  const vbi_analytic_params *p = &a->m.p;
  vbi_analytic_info in;
  vbi_analytic_params_info(p, &in);
  size_t n = a->n, np = a->at.n, V = in.vehicles, ncol = ncols(a, &in);
  double *buf = malloc((n * ncol > 0 ? n * ncol : 1) * sizeof *buf), *x = malloc((np ? np : 1) * sizeof *x);
  vbi_signal *br = malloc((np ? np : 1) * sizeof *br), *veh = malloc((V ? V : 1) * sizeof *veh);
  vbi_axle_info *ax = malloc((V ? V : 1) * sizeof *ax);
  size_t *aj = malloc((V ? V : 1) * sizeof *aj);
  unsigned char *zero = NULL; /* --noise-snr-db: the all-zero columns */
  int rc = CLI_OK;
  if (!buf || !x || !br || !veh || !ax || !aj) {
    rc = cli_fail(c->name, "--dt: %zu samples do not fit in memory", n);
    goto done;
  }
  for (size_t k = 0; k < V; k++) {
    veh[k] = (vbi_signal){buf + 3 * k * n, buf + (3 * k + 1) * n, buf + (3 * k + 2) * n};
    aj[k] = 0;
    vbi_analytic_params_vehicle_axle(p, k, &aj[k]);
    vbi_analytic_params_axle(p, aj[k], &ax[k]);
  }
  size_t b0 = (ext ? 5 : 3) * V; /* the bridge's first column */
  for (size_t i = 0; i < np; i++) {
    x[i] = a->at.v[i] * p->bridge.L;
    br[i] = (vbi_signal){buf + (b0 + 3 * i) * n, buf + (b0 + 3 * i + 1) * n, buf + (b0 + 3 * i + 2) * n};
  }
  cli_bar bar;
  cli_bar_init(&bar, a->progress, "s");
  if (!coupled) bar.on = 0; /* the closed form takes milliseconds */
  vbi_ode_options oo;
  vbi_ode_options_default(&oo);
  oo.tol = a->tol;
  oo.max_steps = (size_t)a->max_steps;
  oo.progress = progress;
  oo.progress_data = &bar;
  oo.rolling = a->rolling;
  vbi_ode_wheel *wheels = NULL;
  if (a->wheel && V) {
    if (!(wheels = malloc(V * sizeof *wheels))) {
      rc = cli_fail(c->name, "out of memory");
      goto done;
    }
    for (size_t k = 0; k < V; k++) wheels[k] = a->w;
    oo.wheels = wheels;
  }
  size_t NT = in.tmds, t0c = b0 + (a->rolling ? 6 : 3) * np; /* the dampers' first column */
  vbi_signal *zt = calloc(NT ? NT : 1, sizeof *zt), *stk = calloc(NT ? NT : 1, sizeof *stk);
  if (!zt || !stk) {
    free(zt);
    free(stk);
    free(wheels);
    rc = cli_fail(c->name, "out of memory");
    goto done;
  }
  for (size_t j = 0; j < NT; j++) {
    zt[j] = (vbi_signal){buf + (t0c + j) * n, NULL, NULL};
    stk[j] = (vbi_signal){buf + (t0c + NT + j) * n, buf + (t0c + 2 * NT + j) * n, NULL};
  }
  int st = vbi_study_response_tmds(p, coupled ? VBI_SOLVER_COUPLED : VBI_SOLVER_EXACT, &oo, a->dt, n, V ? veh : NULL,
                                   np, x, br, NT ? zt : NULL, NT ? stk : NULL);
  for (size_t j = 0; !st && j < NT; j++) { /* the force each damper exerts on the deck, k s + c s' */
    vbi_tmd_info ti;
    vbi_analytic_params_tmd(p, j, &ti);
    double *ft = buf + (t0c + 3 * NT + j) * n;
    for (size_t k = 0; k < n; k++) ft[k] = ti.k * stk[j].y[k] + ti.c * stk[j].v[k];
  }
  free(zt);
  free(stk);
  free(wheels);
  cli_bar_end(&bar);
  if (st == VBI_EMAXITER) {
    rc = cli_ode_step_limit(c->name, a->max_steps, p);
    goto done;
  }
  if (st) {
    rc = cli_status(c->name, st, coupled ? "the coupled integration" : "the exact response");
    goto done;
  }
  /* the moving forces' exact bridge response beside the rolling masses' */
  for (size_t i = 0; a->rolling && i < np; i++)
    br[i] = (vbi_signal){br[i].y + 3 * np * n, br[i].v + 3 * np * n, br[i].a + 3 * np * n};
  if (a->rolling && (st = vbi_study_response_vehicles(p, VBI_SOLVER_EXACT, NULL, a->dt, n, NULL, np, x, br))) {
    rc = cli_status(c->name, st, "the moving-force response");
    goto done;
  }
  /* contact forces P + m a_v and the road under each wheel */
  for (size_t k = 0; ext && k < V; k++) {
    if ((st = vbi_study_wheel(p, k, a->dt, n, veh[k].a, buf + (3 * V + k) * n, buf + (4 * V + k) * n))) {
      rc = cli_status(c->name, st, "the road profile");
      goto done;
    }
  }
  size_t c0 = t0c + 4 * NT; /* the contact points' first column */
  for (size_t k = 0; a->contact && k < V; k++) {
    double *e = buf + (c0 + 6 * k) * n;
    if ((st = vbi_study_contact_record(p, k, 0, a->dt, n, e, e + n, e + 2 * n)) ||
        (st = vbi_study_contact_record(p, k, 1, a->dt, n, e + 3 * n, e + 4 * n, e + 5 * n))) {
      rc = cli_status(c->name, st, "the contact point");
      goto done;
    }
  }
  /* columns that are exactly zero (the road on a smooth one, a support)
   * have no level to set noise by: they stay exact, and the metadata say so */
  size_t zero_cols = 0;
  zero = a->noise.seen ? calloc(ncol ? ncol : 1, 1) : NULL;
  if (a->noise.seen && !zero) {
    rc = cli_fail(c->name, "out of memory");
    goto done;
  }
  for (size_t col = 0; zero && col < ncol; col++) {
    size_t k = 0;
    while (k < n && buf[col * n + k] == 0) k++;
    zero_cols += zero[col] = k == n;
  }
  /* every column finite before anything is written: the library checks
   * its own outputs, and the columns made here (damper forces) too */
  for (size_t i = 0; i < n * ncol; i++)
    if (!isfinite(buf[i])) {
      rc = cli_status(c->name, VBI_ERANGE, coupled ? "the coupled integration" : "the exact response");
      goto done;
    }
  cli_nd nd;
  if ((rc = cli_nd_make(c, p, a->dimensionless, &nd))) goto done;
  cli_out o;
  if (cli_out_open(c->name, a->out, &o)) {
    rc = CLI_FAIL;
    goto done;
  }
  if (coupled) {
    cli_fprintf(o.f, "# vbi %s coupled: coupled model%s, GSL odeiv2 rk8pd, tol %.3g\n", VBI_VERSION,
                a->rolling ? " with rolling masses (yb_force@P: the exact moving-force response)"
                           : (a->wheel ? " with two-mass vehicles (yv, vv, av: the body)" : ""),
                a->tol);
    if (a->wheel)
      cli_fprintf(o.f, "# wheel_mw_kg: %.17g\n# wheel_kw_N_m: %.17g\n# wheel_cw_N_s_m: %.17g\n", a->w.mw, a->w.kw,
                  a->w.cw);
  } else {
    cli_fprintf(o.f, "# vbi %s response: exact closed form, decoupled model\n", VBI_VERSION);
  }
  cli_model_meta(o.f, &a->m, 1);
  cli_fprintf(o.f, "# dt_s: %.17g\n# samples: %zu\n# after_s: %.17g\n", a->dt, n, a->after);
  cli_noise_meta(o.f, &a->noise, 2);
  cli_nd_meta(o.f, &nd);
  if (!ext) {
    double amax, amax_all;
    vbi_study_max_abs(veh[0].a, n, a->dt, in.T, &amax, &amax_all);
    cli_fprintf(o.f, "# max_abs_av_on_bridge_m_s2: %.17g\n# decoupling_max_abs_av_over_g: %.17g\n", amax, amax / p->g);
    if (a->after > 0) cli_fprintf(o.f, "# max_abs_av_record_m_s2: %.17g\n", amax_all);
  } else {
    cli_fprintf(o.f, "# t_exit_s: %.17g\n", in.t_exit);
    for (size_t k = 0; k < V; k++) {
      double on = 0, all = 0;
      vbi_study_max_abs_between(veh[k].a, n, a->dt, ax[k].t_entry, ax[k].t_entry + in.T, &on, &all);
      cli_fprintf(o.f,
                  "# vehicle_%zu: axle %zu, offset_m %.17g, max_abs_av_on_bridge_m_s2 %.17g, "
                  "max_abs_av_record_m_s2 %.17g, decoupling_max_abs_av_over_g %.17g\n",
                  k + 1, aj[k] + 1, ax[k].offset, on, all, on / p->g);
    }
  }
  for (size_t k = 0; a->contact && k < V; k++) {
    /* over the vehicle's crossing, where the deck is in it */
    size_t i0 = (size_t)ceil(ax[k].t_entry / a->dt - 1e-9), i1 = (size_t)ceil((ax[k].t_entry + in.T) / a->dt - 1e-9);
    if (i1 > n) i1 = n;
    double g[3] = {0, 0, 0};
    for (int q = 0; q < 3 && i1 > i0; q++) {
      const double *ex = buf + (c0 + 6 * k + (size_t)q) * n, *es = ex + 3 * n;
      double big = 0, gap = 0;
      for (size_t i = i0; i < i1; i++) {
        big = fmax(big, fabs(ex[i]));
        gap = fmax(gap, fabs(es[i] - ex[i]));
      }
      g[q] = big > 0 ? gap / big : gap;
    }
    cli_fprintf(o.f,
                "# contact_%zu: estimate vs exact over the crossing, max gap / max |exact|: yc %.3g, vc %.3g, ac %.3g "
                "(tau = c/k %.17g s; fourth order in dt where the contact point is smooth%s)\n",
                k + 1, g[0], g[1], g[2], ax[k].cv / ax[k].kv,
                p->contact == VBI_CONTACT_PARTIAL
                    ? "; partial contact: the vehicle does not feel v Phi' z, the "
                      "estimate assumes it does: --contact-velocity total removes that gap"
                    : "");
  }
  if (zero_cols)
    cli_fprintf(o.f, "# noise_left_out: %zu all-zero columns stay exact (no level to set noise by)\n", zero_cols);
  /* measurement noise on every column but t and x, each its own stream,
   * after the metadata (they describe the exact record) */
  for (size_t col = 0; a->noise.seen && col < ncol; col++) {
    char what[48];
    cli_snprintf(what, sizeof what, "column %zu", col + 3);
    if (zero[col]) continue;
    if ((rc = cli_noise_apply(c, &a->noise, buf + col * n, n, col + 2, what))) {
      cli_out_close(c->name, &o, 0);
      goto done;
    }
  }
  if (nd.on) { /* after the metadata, which stays in SI units */
    /* each column over its reference: vehicles' y v a, contact forces,
     * roads, then the bridge's y v a (twice with rolling masses) */
    for (size_t col = 0; col < ncol; col++) {
      double by;
      if (col < 3 * V) by = cli_nd_of(&nd, (vbi_quantity)(col % 3));
      else if (col < b0) by = col < 4 * V ? nd.f : nd.x;
      else if (col < t0c) by = cli_nd_of(&nd, (vbi_quantity)((col - b0) % 3));
      else if (col < t0c + 2 * NT) by = cli_nd_of(&nd, VBI_QUANTITY_Y);
      else if (col < c0) by = col < t0c + 3 * NT ? cli_nd_of(&nd, VBI_QUANTITY_V) : nd.f;
      else by = cli_nd_of(&nd, (vbi_quantity)((col - c0) % 3));
      for (size_t k = 0; k < n; k++) buf[col * n + k] /= by;
    }
  }
  char lab[64], name[80];
  cli_nd_name(&nd, "t", name, sizeof name);
  fputs(name, o.f);
  cli_nd_name(&nd, "x", name, sizeof name);
  cli_fprintf(o.f, ",%s", name);
  static const char *vq[5] = {"yv", "vv", "av", "fc", "r"};
  for (size_t k = 0; k < V; k++)
    for (int q = 0; q < 3; q++) {
      vehicle_label(lab, sizeof lab, vq[q], k, V);
      cli_nd_name(&nd, lab, name, sizeof name);
      cli_fprintf(o.f, ",%s", name);
    }
  /* fc1..fck, then r1..rk: numbered even for one vehicle (the interface) */
  for (int q = 3; ext && q < 5; q++)
    for (size_t k = 0; k < V; k++) {
      cli_snprintf(lab, sizeof lab, "%s%zu", vq[q], k + 1);
      cli_nd_name(&nd, lab, name, sizeof name);
      cli_fprintf(o.f, ",%s", name);
    }
  for (size_t i = 0; i < np; i++) {
    vbi_study_signal s = {VBI_SIGNAL_BRIDGE, a->at.v[i], VBI_QUANTITY_Y, 0, 0};
    for (int q = 0; q < 3; q++) {
      s.quantity = (vbi_quantity)q;
      vbi_study_signal_name(&s, lab, sizeof lab);
      cli_nd_name(&nd, lab, name, sizeof name);
      cli_fprintf(o.f, ",%s", name);
    }
  }
  for (size_t i = 0; a->rolling && i < np; i++) {
    vbi_study_signal s = {VBI_SIGNAL_BRIDGE, a->at.v[i], VBI_QUANTITY_Y, 0, 0};
    for (int q = 0; q < 3; q++) {
      s.quantity = (vbi_quantity)q;
      vbi_study_signal_name(&s, lab, sizeof lab);
      char *at = strchr(lab, '@');
      cli_snprintf(name, sizeof name, "%.*s_force%s", (int)(at - lab), lab, at);
      cli_nd_name(&nd, name, lab, sizeof lab);
      cli_fprintf(o.f, ",%s", lab);
    }
  }
  static const char *tq[4] = {"zt", "st", "sdt", "ft"};
  for (int q = 0; q < 4; q++)
    for (size_t j = 0; j < NT; j++) {
      cli_snprintf(lab, sizeof lab, "%s%zu", tq[q], j + 1);
      cli_nd_name(&nd, lab, name, sizeof name);
      cli_fprintf(o.f, ",%s", name);
    }
  static const char *cq[3] = {"yc", "vc", "ac"};
  for (size_t k = 0; a->contact && k < V; k++)
    for (int q = 0; q < 6; q++) {
      char num[24] = "";
      if (V > 1) cli_snprintf(num, sizeof num, "%zu", k + 1);
      cli_snprintf(lab, sizeof lab, "%s%s%s", cq[q % 3], num, q < 3 ? "" : "_est");
      cli_nd_name(&nd, lab, name, sizeof name);
      cli_fprintf(o.f, ",%s", name);
    }
  fputc('\n', o.f);
  double d0 = p->axles ? p->axles[0].offset : 0.0;
  for (size_t k = 0; k < n; k++) {
    double t = (double)k * a->dt;
    double tx[2] = {t / nd.t, (p->v * t - d0 + 0.0) / nd.x};
    cli_print_doubles(o.f, tx, 2, 1, 1);
    cli_print_doubles(o.f, buf + k, ncol, n, 0);
    fputc('\n', o.f);
  }
  rc = cli_out_close(c->name, &o, 1);
done:
  free(zero);
  free(buf);
  free(x);
  free(br);
  free(veh);
  free(ax);
  free(aj);
  return rc;
}

const cli_command cli_cmd_response = {
    CLI_ABOUT("response", "[options]", "exact vehicle and bridge time histories"),
    .description = "Exact closed-form response (decoupled model), as CSV:\n"
                   "  t,x,yv,vv,av,yb@P,vb@P,ab@P,...\n"
                   "t time (s), x = v t vehicle position (m), yv vv av vehicle displacement (m),\n"
                   "velocity (m/s), acceleration (m/s^2); yb vb ab the bridge at x = P L for each\n"
                   "point P.  Displacements are positive up, from the static position.\n"
                   "Samples t = k dt for 0 <= t < T (T = L/v), then --after seconds of free\n"
                   "vibration (bridge free, vehicle on rigid ground).  # lines carry every\n"
                   "parameter, omega_v, T and the decoupling check max|a_v|/g.\n"
                   "With --axles or --profile: x is the first axle's position, the record runs\n"
                   "to the last exit plus --after, and each vehicle k (sprung axle) has\n"
                   "yvk,vvk,avk (yv,vv,av when there is one); then fc1..fck, the contact forces\n"
                   "P + m a_v (N, what the decoupling leaves out of the bridge load), and r1..rk,\n"
                   "the road under each wheel (m).  A set of moving forces alone has no vehicle\n"
                   "columns.  With --tmd, each damper j adds ztj (its displacement, m), then\n"
                   "stj (its stroke z - y_b(x_t), m), sdtj (the stroke's rate, m/s) and ftj (the\n"
                   "force it exerts on the deck, k s + c s', N; up), in groups zt1..ztk,st1..,\n"
                   "sdt1..,ft1..  --contact adds, per vehicle, its wheel's contact point: yc,vc,ac\n"
                   "exact (the deck under it plus the road, total time derivatives) and\n"
                   "yc_est,vc_est,ac_est back-calculated from yv,vv,av by the vehicle's equation\n"
                   "of motion, as from measurements (numbered yc1.. with several vehicles); the\n"
                   "metadata give their gaps.  --dimensionless divides every column by the\n"
                   "bridge's reference (vbi groups) and names it with _nd: t_nd,x_nd,yv_nd,...",
    CLI_HANDLERS(args_t, response_options, init, check, run),
};

const cli_command cli_cmd_coupled = {
    CLI_ABOUT("coupled", "[options]", "the coupled equations integrated numerically (GSL odeiv2)"),
    .description = "The coupled equations (no |a_v| << g assumption: the bridge carries\n"
                   "mv (g + a_v)) integrated by GSL odeiv2 rk8pd, adaptive, with the options and\n"
                   "CSV columns of vbi response:\n"
                   "  t,x,yv,vv,av,yb@P,vb@P,ab@P,...\n"
                   "Stiff sets (many modes, a light bridge, a heavy or stiff vehicle) take many\n"
                   "steps: past --max-steps the run stops with a message (at once when the\n"
                   "stiffness alone shows the record cannot fit); a progress bar shows on a\n"
                   "terminal.  vbi decoupling reports how far the coupled solution is from the\n"
                   "exact decoupled one.",
    CLI_HANDLERS(args_t, coupled_options, init, check, run),
};
