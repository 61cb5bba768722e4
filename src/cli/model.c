#include "model.h"

#include <math.h>
#include <string.h>

void cli_model_defaults(cli_model *m) {
  memset(m, 0, sizeof *m);
  vbi_analytic_params_default(&m->p);
  m->bc_name = "ff";
  m->contact = "partial";
}

size_t cli_model_opts(cli_model *m, int what, cli_opt *o) {
  size_t n = 0;
  vbi_analytic_params *p = &m->p;
  o[n++] = (cli_opt){"bc", CLI_STRING, &m->bc_name, NULL};
  o[n++] = (cli_opt){"modes", CLI_INT, &p->modes, NULL};
  o[n++] = (cli_opt){"L", CLI_DOUBLE, &p->bridge.L, NULL};
  o[n++] = (cli_opt){"EI", CLI_DOUBLE, &p->bridge.EI, NULL};
  o[n++] = (cli_opt){"mbar", CLI_DOUBLE, &p->bridge.mbar, NULL};
  o[n++] = (cli_opt){"xi-b", CLI_DOUBLE, &p->bridge.xi_b, NULL};
  if (what & CLI_MODEL_VEHICLE) {
    o[n++] = (cli_opt){"mv", CLI_DOUBLE, &p->mv, NULL};
    o[n++] = (cli_opt){"fv", CLI_DOUBLE, &p->fv, &m->seen_fv};
    o[n++] = (cli_opt){"kv", CLI_DOUBLE, &p->kv, &m->seen_kv};
    o[n++] = (cli_opt){"xi-v", CLI_DOUBLE, &p->xi_v, &m->seen_xi_v};
    o[n++] = (cli_opt){"cv", CLI_DOUBLE, &p->cv, &m->seen_cv};
    o[n++] = (cli_opt){"v", CLI_DOUBLE, &p->v, NULL};
    o[n++] = (cli_opt){"g", CLI_DOUBLE, &p->g, NULL};
    o[n++] = (cli_opt){"contact-velocity", CLI_STRING, &m->contact, NULL};
  }
  return n;
}

static int positive(const char *cmd, const char *name, double x) {
  if (!(x > 0)) return cli_error(cmd, "--%s: must be > 0 (got %g)", name, x);
  return CLI_OK;
}

static int ratio(const char *cmd, const char *name, double x) {
  if (!(x >= 0 && x < 1)) return cli_error(cmd, "--%s: must be in [0, 1) (got %g)", name, x);
  return CLI_OK;
}

int cli_model_check(const char *cmd, cli_model *m, int what) {
  vbi_analytic_params *p = &m->p;
  if (vbi_bc_parse(m->bc_name, &p->bc))
    return cli_error(cmd, "--bc: unknown support '%s' (use ss, ff, fs or cf)", m->bc_name);
  if (p->modes < 1 || p->modes > VBI_MODES_MAX)
    return cli_error(cmd, "--modes: must be in 1..%d (got %d)", VBI_MODES_MAX, p->modes);
  if (positive(cmd, "L", p->bridge.L) || positive(cmd, "EI", p->bridge.EI) ||
      positive(cmd, "mbar", p->bridge.mbar) || ratio(cmd, "xi-b", p->bridge.xi_b))
    return CLI_USAGE;
  if (!(what & CLI_MODEL_VEHICLE)) return CLI_OK;
  if (m->seen_fv && m->seen_kv) return cli_error(cmd, "--fv and --kv: give one, not both");
  if (m->seen_xi_v && m->seen_cv) return cli_error(cmd, "--xi-v and --cv: give one, not both");
  if (m->seen_kv) p->fv = 0; /* kv replaces the default frequency */
  if (m->seen_cv) p->xi_v = 0;
  if (positive(cmd, "mv", p->mv) || positive(cmd, "v", p->v) || positive(cmd, "g", p->g))
    return CLI_USAGE;
  if (m->seen_kv ? positive(cmd, "kv", p->kv) : positive(cmd, "fv", p->fv)) return CLI_USAGE;
  if (m->seen_cv) {
    if (!(p->cv >= 0)) return cli_error(cmd, "--cv: must be >= 0 (got %g)", p->cv);
  } else if (ratio(cmd, "xi-v", p->xi_v)) {
    return CLI_USAGE;
  }
  if (strcmp(m->contact, "partial") == 0) p->contact = VBI_CONTACT_PARTIAL;
  else if (strcmp(m->contact, "total") == 0) p->contact = VBI_CONTACT_TOTAL;
  else return cli_error(cmd, "--contact-velocity: must be partial or total (got '%s')", m->contact);
  const char *why = vbi_analytic_params_why(p);
  if (*why) return cli_error(cmd, "--%s", why);
  return CLI_OK;
}

void cli_model_help(FILE *f, int what) {
  fputs("Model options (defaults: the paper baseline, THEORY.md section 4):\n"
        "  --bc ss|ff|fs|cf     supports: pinned-pinned, fixed-fixed, fixed-pinned,\n"
        "                       fixed-free (cantilever)            [ff]\n"
        "  --modes N            number of bridge modes, 1..1000     [10]\n"
        "  --L m                span                                [30.48]\n"
        "  --EI N*m^2           flexural rigidity                   [5.0695e10]\n"
        "  --mbar kg/m          mass per length                     [1877.9]\n"
        "  --xi-b ratio         damping ratio of mode 1, [0, 1)     [0.01]\n",
        f);
  if (!(what & CLI_MODEL_VEHICLE)) return;
  fputs("  --mv kg              vehicle mass                        [22680]\n"
        "  --fv Hz | --kv N/m   vehicle frequency or stiffness      [fv 300]\n"
        "  --xi-v ratio | --cv N*s/m  vehicle damping ratio or coefficient [xi-v 0.2]\n"
        "  --v m/s              speed                               [8.94]\n"
        "  --g m/s^2            gravitational acceleration          [9.8]\n"
        "  --contact-velocity partial|total  damper velocity under the wheel:\n"
        "                       partial dz/dt (the paper's) or total d/dt y_b(vt,t) [partial]\n",
        f);
}

void cli_model_meta(FILE *f, const cli_model *m, int what) {
  const vbi_analytic_params *p = &m->p;
  fprintf(f, "# bc: %s (%s)\n# modes: %d\n", vbi_bc_name(p->bc), vbi_bc_describe(p->bc), p->modes);
  fprintf(f, "# L_m: %.17g\n# EI_N_m2: %.17g\n# mbar_kg_m: %.17g\n# xi_b: %.17g\n", p->bridge.L,
          p->bridge.EI, p->bridge.mbar, p->bridge.xi_b);
  if (!(what & CLI_MODEL_VEHICLE)) return;
  vbi_analytic_info in;
  vbi_analytic_params_info(p, &in);
  fprintf(f, "# mv_kg: %.17g\n# fv_hz: %.17g\n# kv_N_m: %.17g\n# xi_v: %.17g\n# cv_N_s_m: %.17g\n",
          p->mv, in.fv, in.kv, in.xi_v, in.cv);
  fprintf(f, "# v_m_s: %.17g\n# g_m_s2: %.17g\n# contact_velocity: %s\n", p->v, p->g,
          p->contact == VBI_CONTACT_TOTAL ? "total" : "partial");
  fprintf(f, "# omega_v_rad_s: %.17g\n# T_s: %.17g\n", in.omega_v, in.T);
}

int cli_parse_model(const char *cmd, int argc, char **argv, const cli_opt *opts, size_t nopts,
                    cli_model *m, int what, void (*help)(void)) {
  int rc = cli_parse(cmd, argc, argv, opts, nopts);
  if (rc == CLI_HELP) {
    help();
    return CLI_HELP;
  }
  return rc ? rc : cli_model_check(cmd, m, what);
}
