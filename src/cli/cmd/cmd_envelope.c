/* vbi envelope: a train's deck extrema, static maximum and DAF over a
 * range of speeds, with the Eurocode's acceleration limits. */
#include <stdlib.h>

#include "../opt_envelope.h"
#include "../nd.h"
#include "../out.h"
#include "vbi/train.h"

typedef struct {
  cli_envelope e;
  int dimensionless;
  const char *out;
} args_t;

static const cli_option options[] = {
    CLI_OPT_INCLUDE(args_t, e, cli_envelope_options),
    CLI_OPT_DIMENSIONLESS(args_t, dimensionless),
    CLI_OPT_OUTPUT(args_t, out),
    CLI_OPT_END,
};

static void init(void *va) { cli_envelope_init(&((args_t *)va)->e); }
static int check(const cli_command *c, void *va) { return cli_envelope_check(c, &((args_t *)va)->e); }
static void cleanup(void *va) { cli_envelope_free(&((args_t *)va)->e); }

static int run(const cli_command *c, void *va) {
  args_t *a = va;
  const cli_envelope *e = &a->e;
  vbi_study_envelope_row *rows = malloc(e->nv * sizeof *rows);
  int rc = rows ? cli_envelope_run(c, e, rows) : cli_fail(c->name, "out of memory (%zu speeds)", e->nv);
  cli_nd nd;
  if (!rc) rc = cli_nd_make(c, &e->m.p, a->dimensionless, &nd);
  cli_out o;
  if (!rc) rc = cli_out_open(c->name, a->out, &o);
  if (!rc) {
    int k = 0;
    if (!e->m.axles.train || vbi_train_hslm_parse(e->m.axles.train, &k)) k = 0;
    cli_fprintf(o.f, "# vbi %s envelope: exact extrema per speed (closed form, peaks by GSL Brent)\n", VBI_VERSION);
    cli_model_meta(o.f, &e->m, 1);
    cli_envelope_meta(o.f, e, k);
    cli_nd_meta(o.f, &nd);
    if (nd.on)
      fputs("speed_nd,max_yb_nd,max_ab_nd,static_yb_nd,daf,t_yb_nd,x_yb_nd,t_ab_nd,x_ab_nd,x_static_nd,exceeds_3_5,"
            "exceeds_5_0\n",
            o.f);
    else
      fputs("speed_m_s,speed_km_h,max_yb_m,max_ab_m_s2,static_yb_m,daf,t_yb_s,x_yb_m,t_ab_s,x_ab_m,x_static_m,"
            "exceeds_3_5,exceeds_5_0\n",
            o.f);
    for (size_t i = 0; i < e->nv; i++) {
      const vbi_study_envelope_row *r = &rows[i];
      /* one speed column when dimensionless (S_v), m/s and km/h otherwise;
       * the divisors are 1 then */
      if (nd.on) cli_fprintf(o.f, "%.17g", r->v / nd.speed);
      else cli_fprintf(o.f, "%.17g,%.17g", r->v, cli_envelope_kmh(e, i));
      cli_fprintf(o.f, ",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d\n", r->max_yb / nd.x,
                  r->max_ab / nd.a, r->static_yb / nd.x, r->daf, r->t_yb / nd.t, r->x_yb / nd.x, r->t_ab / nd.t,
                  r->x_ab / nd.x, r->x_static / nd.x, r->max_ab > 3.5, r->max_ab > 5.0);
    }
    rc = cli_out_close(c->name, &o, 1);
  }
  free(rows);
  return rc;
}

const cli_command cli_cmd_envelope = {
    CLI_ABOUT("envelope", "--train T --speeds A:B:STEP [options]",
              "deck extrema, static maximum and DAF of a train over a range of speeds"),
    .description = "For each speed, the exact extrema of the deck under the model's axles (--train, --axles or the\n"
                   "vehicle), as CSV:\n"
                   "  speed_m_s,speed_km_h,max_yb_m,max_ab_m_s2,static_yb_m,daf,t_yb_s,x_yb_m,t_ab_s,x_ab_m,\n"
                   "  x_static_m,exceeds_3_5,exceeds_5_0\n"
                   "max_yb, max_ab: the largest |displacement| and |acceleration| at the --at points (or over the\n"
                   "span) from the first entry to the last exit plus --after, with their time and place;\n"
                   "static_yb: the largest static |displacement| under the same loads at the same points (the\n"
                   "exact influence line), and daf = max_yb / static_yb; exceeds_3_5, exceeds_5_0: the peak\n"
                   "acceleration is above EN 1990 A2's limits for ballasted track (3.5 m/s^2) and direct\n"
                   "fastening (5 m/s^2).  Without --modes the mode count follows EN 1990 A2 (every mode up to\n"
                   "max(30 Hz, 1.5 f1, f3)).  # lines carry the model, the single-load critical speeds and,\n"
                   "for HSLM trains, the resonance speeds f_n D / i.  --dimensionless: the columns over the\n"
                   "bridge's references (vbi groups), speed_nd = S_v = v / (omega_B L_B), then max_yb_nd, ...,\n"
                   "x_static_nd (daf and the limit flags unchanged; set --modes, as the mode rule is in Hz).",
    CLI_HANDLERS(args_t, options, init, check, run),
    .cleanup = cleanup,
};
