/* vbi tables: the benchmark tables of the paper regenerated from the exact
 * solution, as CSV and Markdown (committed in tables/).  Every scenario
 * runs first (in parallel, through the library's batches); then the whole
 * set is written, or none of it. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "../cmd.h"
#include "../doc.h"
#include "vbi/study.h"

typedef struct {
  const char *dir;
} args_t;

static const cli_option options[] = {
    CLI_OPT_GROUP("Output"),
    CLI_OPT_STRING(args_t, dir, "o", "DIR", "the folder written (made when missing)"),
    CLI_OPT_END,
};

static void init(void *a) { ((args_t *)a)->dir = "tables"; }

#define HZ "%.6f"
#define PCT "%.5f"
#define SCI "%.6e"

static void table1(cli_doc *d) {
  cli_doc_init(d, "table1_modes", "Table 1: roots and natural frequencies of the paper baseline",
               "bc,n,beta,sigma,omega_rad_s,f_hz,f_paper_hz");
  cli_doc_note(
      d,
      "Bridge: L = 30.48 m, EI = 5.0695e10 N m^2, mbar = 1877.9 kg/m. beta = a_n L; sigma empty for ss; f_paper_hz as printed in the paper's Table 1.");
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  for (int b = 0; b < VBI_BC_COUNT; b++) {
    vbi_roots_mode m[10];
    vbi_paper_support ps;
    vbi_paper_support_get((vbi_bc)b, &ps);
    if (vbi_roots_bridge_modes((vbi_bc)b, &p.bridge, 10, m)) {
      d->oom = 1; /* cannot happen for the baseline; refuse to write a partial table */
      return;
    }
    for (int k = 0; k < 10; k++) {
      char sg[32], fp[32];
      cli_cell(sg, sizeof sg, "%.17g", b == VBI_BC_SS ? NAN : m[k].shape.sigma);
      cli_cell(fp, sizeof fp, "%.2f", k < 5 ? ps.f_table1[k] : NAN);
      cli_doc_row(d, "%s,%d,%.17g,%s,%.17g,%.17g,%s", vbi_bc_name((vbi_bc)b), k + 1, m[k].shape.beta, sg, m[k].omega,
                  m[k].f, fp);
    }
  }
}

static void table_bc(cli_doc *d, int number, vbi_bc bc, const vbi_study_result *a, const vbi_study_result *b) {
  vbi_paper_support pb;
  vbi_paper_support_get(bc, &pb);
  char name[32], title[160];
  cli_snprintf(name, sizeof name, "table%d_%s", number, vbi_bc_name(bc));
  cli_snprintf(title, sizeof title, "Table %d: frequencies identified on the %s bridge (paper baseline)", number,
               vbi_bc_describe(bc));
  cli_doc_init(d, name, title,
               "mode,f_theory_hz,f_damped_hz,bridge_paper_hz,bridge_paper_reading_hz,"
               "bridge_paper_reading_err_pct,bridge_refined_hz,bridge_refined_err_pct,"
               "vehicle_paper_hz,vehicle_paper_reading_hz,vehicle_paper_reading_err_pct,"
               "vehicle_refined_hz,vehicle_refined_err_pct,vehicle_split_hz,vehicle_split_theory_hz");
  cli_doc_note(
      d,
      "Bridge acceleration at %.2f L and vehicle acceleration over 0 <= t < T = %.4f s (%zu samples of 1 ms). Errors against the undamped f_theory, as in the paper.",
      pb.sensor, a->samples * 1e-3, a->samples);
  cli_doc_note(
      d,
      "*_paper_hz: printed in the paper; *_paper_reading: the paper's reading (rect window, no padding, bins, hump trough; one bin = %.4f Hz); *_refined: Hann, 4x padding, linear detrend, parabolic interpolation, bridge peak, vehicle hump midpoint.",
      1.0 / (a->samples * 1e-3));
  cli_doc_note(d, "vehicle_split: distance of the camel-hump pair (empty where not resolved); theory 2 a_n v / 2 pi.");
  for (int k = 0; k < 5; k++) {
    char sp[32];
    cli_cell(sp, sizeof sp, HZ, b->vehicle[k].split);
    cli_doc_row(d, "%d," HZ "," HZ ",%.2f," HZ "," PCT "," HZ "," PCT ",%.2f," HZ "," PCT "," HZ "," PCT ",%s," HZ,
                k + 1, a->bridge[k].f_theory, a->bridge[k].f_damped, pb.bridge[k], a->bridge[k].f_id,
                a->bridge[k].err_pct, b->bridge[k].f_id, b->bridge[k].err_pct, pb.vehicle[k], a->vehicle[k].f_id,
                a->vehicle[k].err_pct, b->vehicle[k].f_id, b->vehicle[k].err_pct, sp, b->vehicle[k].split_theory);
  }
}

/* The leading columns of a parameter study's rows (presentation only). */
static void study_lead(int table, const vbi_paper_case *c, const vbi_analytic_params *p, char *buf, size_t size) {
  switch (table) {
  case 5: cli_snprintf(buf, size, "%g", c->fv); break;
  case 6: cli_snprintf(buf, size, "%g", c->v); break;
  case 7: cli_snprintf(buf, size, "%g,%.6g", 100 * c->mv_frac, p->mv); break;
  default: cli_snprintf(buf, size, "%g,%g", c->xi_v, c->xi_b); break;
  }
}

static void table_study(cli_doc *d, int table, const vbi_paper_study *s, const vbi_analytic_params *ps,
                        const vbi_study_result *a, const vbi_study_result *b) {
  static const char *const cols[4] = {"fv_hz", "v_m_s", "mv_pct_of_bridge,mv_kg", "xi_v,xi_b"};
  char header[512];
  cli_snprintf(header, sizeof header,
               "%s,max_av_m_s2,max_av_pct_g,paper_max_av_m_s2,max_yb_m,"
               "bridge_paper_reading_max_err_pct,vehicle_paper_reading_max_err_pct,"
               "paper_bridge_max_err_pct,paper_vehicle_max_err_pct,"
               "bridge_refined_max_err_pct,vehicle_refined_max_err_pct,"
               "psd_drop_paper_reading_pct,psd_drop_refined_pct,paper_psd_drop_pct,decoupling_av_over_g",
               cols[table - 5]);
  cli_doc_init(d, s->name, s->title, header);
  cli_doc_note(
      d,
      "Fixed-fixed bridge of the paper baseline; other parameters at their baseline values. Records 0 <= t < T, 1 ms steps; max_yb at the 0.45 L sensor.");
  cli_doc_note(
      d,
      "Errors: largest |error| over modes 1-5, against the undamped frequencies; paper_*: as printed in the paper (empty: not printed).");
  cli_doc_note(
      d,
      "psd_drop: 100 (A_5 / A_1)^2 of the vehicle spectrum's peaks at modes 5 and 1; the paper does not define its PSD ratio, so its printed numbers are for comparison of trends.");
  cli_doc_note(d, "decoupling_av_over_g: max|a_v| / g, the paper's assumption |a_v| << g.");
  for (int i = 0; i < s->rows; i++) {
    char lead[64], c[4][32];
    study_lead(table, &s->row[i], &ps[i], lead, sizeof lead);
    cli_doc_row(d, "%s," SCI ",%.6f,%s," SCI "," PCT "," PCT ",%s,%s," PCT "," PCT ",%.4f,%.4f,%s," SCI, lead,
                a[i].max_av, 100 * a[i].max_av_over_g, cli_cell(c[0], 32, "%.3e", s->max_av[i]), a[i].max_yb,
                a[i].max_err_bridge_pct, a[i].max_err_vehicle_pct, cli_cell(c[1], 32, "%.2f", s->bridge_err[i]),
                cli_cell(c[2], 32, "%.2f", s->vehicle_err[i]), b[i].max_err_bridge_pct, b[i].max_err_vehicle_pct,
                a[i].psd_drop_pct, b[i].psd_drop_pct, cli_cell(c[3], 32, "%.1f", s->psd_drop[i]), a[i].max_av_over_g);
  }
}

static void table9(cli_doc *d, const vbi_paper_case *cases, size_t n, const vbi_analytic_params *p,
                   const vbi_study_decoupling_report *r) {
  cli_doc_init(d, "table9_decoupling", "Table 9: the decoupled exact solution against the coupled equations",
               "case,bc,fv_hz,v_m_s,mv_kg,xi_v,xi_b,d_yv,d_av,d_yb,d_ab,df_bridge_pct,df_vehicle_pct,"
               "lost_bridge,lost_vehicle,decoupling_av_over_g");
  cli_doc_note(
      d,
      "Coupled: g replaced by g + a_v in the bridge load, integrated by GSL odeiv2 rk8pd at tolerance 1e-10; records 0 <= t < T, 1 ms steps; bridge at the paper's sensor.");
  cli_doc_note(
      d,
      "d_*: max |coupled - decoupled| / max |decoupled| (vehicle y, a; bridge y, a); df_*: largest shift of the first five frequencies identified (refined reading) in both; lost_*: modes found in the decoupled signal but smeared beyond identification in the coupled one.");
  cli_doc_note(
      d,
      "Displacements agree to max|a_v|/g or so, as the paper's assumption says; accelerations and frequencies do not: the coupled bridge carries the vehicle's inertia, which moves its frequencies while the vehicle crosses (40%% of the bridge mass in the baseline).");
  for (size_t i = 0; i < n; i++) {
    char a[32], b[32];
    cli_doc_row(d, "%s,%s,%g,%g,%.6g,%g,%g,%.4e,%.4e,%.4e,%.4e,%s,%s,%d,%d,%.4e", cases[i].name, vbi_bc_name(p[i].bc),
                p[i].fv, p[i].v, p[i].mv, p[i].xi_v, p[i].bridge.xi_b, r[i].d_yv, r[i].d_av, r[i].d_yb, r[i].d_ab,
                cli_cell(a, 32, "%.4f", r[i].df_bridge_pct), cli_cell(b, 32, "%.4f", r[i].df_vehicle_pct),
                r[i].lost_bridge, r[i].lost_vehicle, r[i].decoupled.max_av_over_g);
  }
}

enum { NBC = 3, NSTUDY = 4, MAXROWS = NBC + NSTUDY * 5, NDOCS = 1 + NBC + NSTUDY + 1 };

/* Every scenario of Tables 2-8, under the paper's and the refined reading. */
typedef struct {
  vbi_analytic_params p[MAXROWS];
  vbi_study_result paper[MAXROWS], refined[MAXROWS];
  size_t n;
} runs_t;

static int run_all(const char *cmd, runs_t *r, const vbi_paper_study *st[NSTUDY]) {
  static const vbi_bc bcs[NBC] = {VBI_BC_FF, VBI_BC_FS, VBI_BC_CF};
  r->n = 0;
  for (int i = 0; i < NBC; i++) {
    vbi_analytic_params_default(&r->p[r->n]);
    r->p[r->n++].bc = bcs[i];
  }
  for (int t = 0; t < NSTUDY; t++)
    for (int i = 0; i < st[t]->rows; i++) vbi_study_paper_case(&st[t]->row[i], &r->p[r->n++]);
  vbi_study_config cp, cr;
  vbi_study_config_paper(&cp);
  vbi_study_config_default(&cr);
  vbi_study_batch_job jp = {vbi_study_job_run, r->paper, 1, NULL, NULL};
  vbi_study_batch_job jr = {vbi_study_job_run, r->refined, 1, NULL, NULL};
  int s = vbi_study_batch(&cp, r->p, r->n, &jp, NULL);
  if (!s) s = vbi_study_batch(&cr, r->p, r->n, &jr, NULL);
  return s ? cli_status(cmd, s, "the paper's scenarios") : CLI_OK;
}

static int run_table9(const char *cmd, const vbi_paper_case **cases, size_t *n, vbi_analytic_params **p,
                      vbi_study_decoupling_report **rep) {
  vbi_paper_decoupling_cases(cases, n);
  *p = calloc(*n, sizeof **p);
  *rep = calloc(*n, sizeof **rep);
  if (!*p || !*rep) return cli_fail(cmd, "out of memory");
  for (size_t i = 0; i < *n; i++) vbi_study_paper_case(&(*cases)[i], &(*p)[i]);
  vbi_study_config c;
  vbi_study_config_default(&c);
  vbi_study_decoupling_jobs jobs = {1e-10, 0, *rep};
  vbi_study_batch_job job = {vbi_study_job_decoupling, &jobs, 3, NULL, NULL};
  int s = vbi_study_batch(&c, *p, *n, &job, NULL);
  return s ? cli_status(cmd, s, "table 9") : CLI_OK;
}

static void readings(FILE *f) { cli_enum_list(f, vbi_reading_enum()); }

static int run(const cli_command *c, void *va) {
  args_t *a = va;
  const vbi_paper_study *st[NSTUDY];
  for (int t = 0; t < NSTUDY; t++) vbi_paper_study_get(5 + t, &st[t]);
  runs_t *r = calloc(1, sizeof *r);
  const vbi_paper_case *cases = NULL;
  vbi_analytic_params *p9 = NULL;
  vbi_study_decoupling_report *r9 = NULL;
  size_t n9 = 0;
  cli_doc docs[NDOCS];
  size_t nd = 0;
  int rc = r ? run_all(c->name, r, st) : cli_fail(c->name, "out of memory");
  if (!rc) rc = run_table9(c->name, &cases, &n9, &p9, &r9);
  if (!rc) {
    table1(&docs[nd++]);
    for (int i = 0; i < NBC; i++) table_bc(&docs[nd++], 2 + i, r->p[i].bc, &r->paper[i], &r->refined[i]);
    for (int t = 0, k = NBC; t < NSTUDY; k += st[t]->rows, t++)
      table_study(&docs[nd++], 5 + t, st[t], &r->p[k], &r->paper[k], &r->refined[k]);
    table9(&docs[nd++], cases, n9, p9, r9);
    if (mkdir(a->dir, 0777) != 0 && errno != EEXIST) rc = cli_fail(c->name, "-o %s: %s", a->dir, strerror(errno));
    if (!rc) rc = cli_docs_write(c->name, docs, nd, a->dir);
  }
  for (size_t i = 0; i < nd; i++) cli_doc_free(&docs[i]);
  free(r);
  free(p9);
  free(r9);
  return rc;
}

const cli_command cli_cmd_tables = {
    CLI_ABOUT("tables", "[-o DIR]", "regenerate the paper's benchmark tables (CSV and Markdown)"),
    .description = "Regenerates the paper's benchmark tables from the exact solution into DIR,\n"
                   "each as NAME.csv and NAME.md, all or none:\n"
                   "  table1_modes                roots and frequencies, 10 modes, ss ff fs cf\n"
                   "  table2_ff, table3_fs, table4_cf  frequencies identified from the bridge and\n"
                   "                              the vehicle: the paper's values, its reading by\n"
                   "                              this toolkit, and the refined reading\n"
                   "  table5_vehicle_frequency, table6_speed, table7_mass, table8_damping\n"
                   "                              the paper's section 4 parameter studies (ff)\n"
                   "  table9_decoupling           the decoupled solution against the coupled one\n"
                   "The readings:",
    .more = readings,
    CLI_HANDLERS(args_t, options, init, NULL, run),
};
