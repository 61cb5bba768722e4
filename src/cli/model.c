/* The model options (see model.h). */
#include "model.h"

#include <string.h>

#include "vbi/roots.h"

#define M cli_model
const cli_option cli_bridge_options[] = {
    CLI_OPT_GROUP("Model options (defaults: the paper baseline, docs/formulation.md)", .flags = CLI_G_SHARED),
    CLI_OPT_ENUM(M, p.bc, "bc", vbi_bc_enum, "supports", .field = "bc"),
    CLI_OPT_INT(M, p.modes, "modes", "N", "number of bridge modes, 1..1000", .field = "modes",
                .seen = CLI_SEEN(M, seen[VBI_FIELD_MODES])),
    CLI_OPT_DOUBLE(M, p.bridge.L, "L", "m", "span", .field = "bridge.L", .seen = CLI_SEEN(M, seen[VBI_FIELD_L])),
    CLI_OPT_DOUBLE(M, p.bridge.EI, "EI", "N*m^2", "flexural rigidity", .field = "bridge.EI",
                   .seen = CLI_SEEN(M, seen[VBI_FIELD_EI])),
    CLI_OPT_DOUBLE(M, p.bridge.mbar, "mbar", "kg/m", "mass per length", .field = "bridge.mbar",
                   .seen = CLI_SEEN(M, seen[VBI_FIELD_MBAR])),
    CLI_OPT_DOUBLE(M, p.bridge.xi_b, "xi-b", "ratio",
                   "damping ratio of mode 1, [0, 1); xi_n = xi_b omega_1 / omega_n", .field = "bridge.xi_b",
                   .seen = CLI_SEEN(M, seen[VBI_FIELD_XI_B])),
    CLI_OPT_END,
};

static const cli_option vehicle_options[] = {
    CLI_OPT_DOUBLE(M, p.mv, "mv", "kg", "vehicle mass", .field = "mv", .seen = CLI_SEEN(M, seen[VBI_FIELD_MV])),
    CLI_OPT_DOUBLE(M, p.fv, "fv", "Hz", "vehicle frequency (or give --kv)", .field = "fv",
                   .seen = CLI_SEEN(M, seen[VBI_FIELD_FV])),
    CLI_OPT_DOUBLE(M, p.kv, "kv", "N/m", "vehicle stiffness, instead of --fv", .field = "kv",
                   .seen = CLI_SEEN(M, seen[VBI_FIELD_KV]), .def = ""),
    CLI_OPT_DOUBLE(M, p.xi_v, "xi-v", "ratio", "vehicle damping ratio, [0, 1) (or give --cv)", .field = "xi_v",
                   .seen = CLI_SEEN(M, seen[VBI_FIELD_XI_V])),
    CLI_OPT_DOUBLE(M, p.cv, "cv", "N*s/m", "vehicle damping coefficient, instead of --xi-v", .field = "cv",
                   .seen = CLI_SEEN(M, seen[VBI_FIELD_CV]), .def = ""),
    CLI_OPT_DOUBLE(M, p.v, "v", "m/s", "speed", .field = "v", .seen = CLI_SEEN(M, seen[VBI_FIELD_V])),
    CLI_OPT_DOUBLE(M, p.g, "g", "m/s^2", "gravitational acceleration", .field = "g"),
    CLI_OPT_ENUM(M, p.contact, "contact-velocity", vbi_contact_enum,
                 "the velocity the damper sees under the wheel: partial dz/dt (the paper's) or the "
                 "total derivative d/dt y_b(vt, t)",
                 .field = "contact"),
    CLI_OPT_END,
};

const cli_option cli_model_options[] = {
    CLI_OPT_ALSO(cli_bridge_options),
    CLI_OPT_ALSO(vehicle_options),
    CLI_OPT_END,
};
#undef M

void cli_model_init(cli_model *m) {
  memset(m, 0, sizeof *m);
  vbi_analytic_params_default(&m->p);
}

int cli_model_check(const cli_command *c, cli_model *m, int vehicle) {
  vbi_analytic_params *p = &m->p;
  char why[600];
  if (!vehicle) {
    if (vbi_roots_bridge_why(p->bc, &p->bridge, p->modes, why, sizeof why)) return cli_why(c, why);
    return CLI_OK;
  }
  /* a given kv replaces the default fv, a given cv the default xi_v; when
   * both of a pair are given the library refuses them */
  if (m->seen[VBI_FIELD_KV] && !m->seen[VBI_FIELD_FV]) p->fv = 0;
  if (m->seen[VBI_FIELD_CV] && !m->seen[VBI_FIELD_XI_V]) p->xi_v = 0;
  if (vbi_analytic_params_why(p, why, sizeof why)) return cli_why(c, why);
  return CLI_OK;
}

void cli_model_meta(FILE *f, const cli_model *m, int vehicle) {
  const vbi_analytic_params *p = &m->p;
  fprintf(f, "# bc: %s (%s)\n# modes: %d\n", vbi_bc_name(p->bc), vbi_bc_describe(p->bc), p->modes);
  fprintf(f, "# L_m: %.17g\n# EI_N_m2: %.17g\n# mbar_kg_m: %.17g\n# xi_b: %.17g\n", p->bridge.L,
          p->bridge.EI, p->bridge.mbar, p->bridge.xi_b);
  if (!vehicle) return;
  vbi_analytic_info in;
  vbi_analytic_params_info(p, &in);
  fprintf(f, "# mv_kg: %.17g\n# fv_hz: %.17g\n# kv_N_m: %.17g\n# xi_v: %.17g\n# cv_N_s_m: %.17g\n",
          p->mv, in.fv, in.kv, in.xi_v, in.cv);
  fprintf(f, "# v_m_s: %.17g\n# g_m_s2: %.17g\n# contact_velocity: %s\n", p->v, p->g,
          vbi_contact_name(p->contact));
  fprintf(f, "# omega_v_rad_s: %.17g\n# T_s: %.17g\n", in.omega_v, in.T);
}
