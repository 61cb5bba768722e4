/* vbi tables: the benchmark tables of the paper regenerated from the exact
 * solution, as CSV and Markdown (committed in tables/). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "commands.h"
#include "doc.h"
#include "opts.h"
#include "vbi/study.h"

static void help(void) {
  puts("Usage: vbi tables [-o DIR]\n"
       "\n"
       "Regenerates the paper's benchmark tables from the exact solution into DIR\n"
       "[tables], each as NAME.csv and NAME.md:\n"
       "  table1_modes                roots and frequencies, 10 modes, ss ff fs cf\n"
       "  table2_ff, table3_fs, table4_cf  frequencies identified from the bridge and\n"
       "                              the vehicle: the paper's values, its reading by\n"
       "                              this toolkit, and the refined reading\n"
       "  table5_vehicle_frequency, table6_speed, table7_mass, table8_damping\n"
       "                              the paper's section 4 parameter studies (ff)\n"
       "  table9_decoupling           the decoupled solution against the coupled one\n"
       "The reading: 'paper' = rect window, no padding, bins, hump trough;\n"
       "'refined' = Hann, 4x padding, linear detrend, parabolic interpolation,\n"
       "bridge peak and vehicle hump midpoint.");
}

#define HZ "%.6f"
#define PCT "%.5f"
#define SCI "%.6e"

static int table1(const char *cmd, const char *dir) {
  cli_doc d;
  cli_doc_init(&d, "table1_modes", "Table 1: roots and natural frequencies of the paper baseline",
               "bc,n,beta,sigma,omega_rad_s,f_hz,f_paper_hz");
  cli_doc_note(&d, "Bridge: L = 30.48 m, EI = 5.0695e10 N m^2, mbar = 1877.9 kg/m. beta = a_n L; sigma empty for ss; f_paper_hz as printed in the paper's Table 1.");
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  static const vbi_bc bcs[4] = {VBI_BC_SS, VBI_BC_FF, VBI_BC_FS, VBI_BC_CF};
  for (int i = 0; i < 4; i++) {
    vbi_roots_mode m[10];
    if (vbi_roots_bridge_modes(bcs[i], &p.bridge, 10, m)) return CLI_FAIL;
    vbi_study_paper_baseline pb;
    int have = vbi_study_paper(bcs[i], &pb) == 0;
    for (int k = 0; k < 10; k++) {
      char sg[32], fp[32];
      cli_cell(sg, sizeof sg, "%.17g", bcs[i] == VBI_BC_SS ? NAN : m[k].shape.sigma);
      cli_cell(fp, sizeof fp, "%.2f", have && k < 5 ? pb.f_table1[k] : NAN);
      cli_doc_row(&d, "%s,%d,%.17g,%s,%.17g,%.17g,%s", vbi_bc_name(bcs[i]), k + 1, m[k].shape.beta, sg,
                  m[k].omega, m[k].f, fp);
    }
  }
  int rc = cli_doc_write(cmd, &d, dir);
  cli_doc_free(&d);
  return rc;
}

static int run2(const vbi_analytic_params *p, vbi_study_result *paper, vbi_study_result *refined) {
  vbi_study_config cp, cr;
  vbi_study_config_paper(&cp);
  vbi_study_config_default(&cr);
  return vbi_study_run(p, &cp, NULL, paper) || vbi_study_run(p, &cr, NULL, refined);
}

static int table_bc(const char *cmd, const char *dir, int number, const char *name, vbi_bc bc) {
  vbi_study_paper_baseline pb;
  vbi_study_paper(bc, &pb);
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  p.bc = bc;
  vbi_study_result a, b;
  if (run2(&p, &a, &b)) return CLI_FAIL;
  char title[160];
  snprintf(title, sizeof title, "Table %d: frequencies identified on the %s bridge (paper baseline)",
           number, vbi_bc_describe(bc));
  cli_doc d;
  cli_doc_init(&d, name, title,
               "mode,f_theory_hz,f_damped_hz,bridge_paper_hz,bridge_paper_reading_hz,"
               "bridge_paper_reading_err_pct,bridge_refined_hz,bridge_refined_err_pct,"
               "vehicle_paper_hz,vehicle_paper_reading_hz,vehicle_paper_reading_err_pct,"
               "vehicle_refined_hz,vehicle_refined_err_pct,vehicle_split_hz,vehicle_split_theory_hz");
  cli_doc_note(&d, "Bridge acceleration at %.2f L and vehicle acceleration over 0 <= t < T = %.4f s (%zu samples of 1 ms). Errors against the undamped f_theory, as in the paper.",
               pb.sensor, a.samples * 1e-3, a.samples);
  cli_doc_note(&d, "*_paper_hz: printed in the paper; *_paper_reading: the paper's reading (rect window, no padding, bins, hump trough; one bin = %.4f Hz); *_refined: Hann, 4x padding, linear detrend, parabolic interpolation, bridge peak, vehicle hump midpoint.",
               1.0 / (a.samples * 1e-3));
  cli_doc_note(&d, "vehicle_split: distance of the camel-hump pair (empty where not resolved); theory 2 a_n v / 2 pi.");
  for (int k = 0; k < 5; k++) {
    char sp[32];
    cli_cell(sp, sizeof sp, HZ, b.vehicle[k].split);
    cli_doc_row(&d, "%d," HZ "," HZ ",%.2f," HZ "," PCT "," HZ "," PCT ",%.2f," HZ "," PCT "," HZ "," PCT ",%s," HZ,
                k + 1, a.bridge[k].f_theory, a.bridge[k].f_damped, pb.bridge[k], a.bridge[k].f_id,
                a.bridge[k].err_pct, b.bridge[k].f_id, b.bridge[k].err_pct, pb.vehicle[k], a.vehicle[k].f_id,
                a.vehicle[k].err_pct, b.vehicle[k].f_id, b.vehicle[k].err_pct, sp, b.vehicle[k].split_theory);
  }
  int rc = cli_doc_write(cmd, &d, dir);
  cli_doc_free(&d);
  return rc;
}

/* One parameter study: values, and what the paper printed for some. */
typedef struct {
  const char *name, *title, *cols; /* cols: the parameter columns */
  int n;
  double value[5], value2[5];      /* value2: second column (mv kg, xi_b) */
  double paper_av[5], paper_eb[5], paper_ev[5], paper_psd[5]; /* NaN: not printed */
  char which;                      /* f, v, m, x */
} study_def;

#define U NAN
static const study_def studies[4] = {
    {"table5_vehicle_frequency", "Table 5: vehicle frequency study (ff)", "fv_hz", 4, {5, 50, 150, 300}, {0},
     {1.355e-3, U, U, 1.656e-3}, {0.15, U, U, 0.15}, {0.15, U, U, 0.15}, {0.8, U, U, 12.7}, 'f'},
    {"table6_speed", "Table 6: vehicle speed study (ff)", "v_m_s", 4, {8.94, 17.88, 26.82, 35.76}, {0},
     {1.656e-3, U, U, 4.043e-2}, {0.15, U, U, 0.38}, {0.15, U, U, 0.85}, {12.7, U, U, 3.1}, 'v'},
    {"table7_mass", "Table 7: vehicle mass study (ff)", "mv_pct_of_bridge,mv_kg", 4, {1, 10, 50, 100}, {0},
     {U, U, U, 4.179e-3}, {U, U, U, 0.15}, {U, U, U, 0.44}, {12.7, U, U, 12.7}, 'm'},
    {"table8_damping", "Table 8: vehicle damping study (ff), and the undamped case", "xi_v,xi_b", 5,
     {0.01, 0.05, 0.1, 0.5, 0}, {0.01, 0.01, 0.01, 0.01, 0},
     {1.841e-3, U, U, 1.569e-3, 3.436e-3}, {U, U, U, 0.15, U}, {U, U, U, 0.44, U}, {22.9, U, U, 7.3, U}, 'x'},
};
#undef U

static int table_study(const char *cmd, const char *dir, const study_def *s) {
  char header[512];
  snprintf(header, sizeof header,
           "%s,max_av_m_s2,max_av_pct_g,paper_max_av_m_s2,max_yb_m,"
           "bridge_paper_reading_max_err_pct,vehicle_paper_reading_max_err_pct,"
           "paper_bridge_max_err_pct,paper_vehicle_max_err_pct,"
           "bridge_refined_max_err_pct,vehicle_refined_max_err_pct,"
           "psd_drop_paper_reading_pct,psd_drop_refined_pct,paper_psd_drop_pct,decoupling_av_over_g",
           s->cols);
  cli_doc d;
  cli_doc_init(&d, s->name, s->title, header);
  cli_doc_note(&d, "Fixed-fixed bridge of the paper baseline; other parameters at their baseline values. Records 0 <= t < T, 1 ms steps; max_yb at the 0.45 L sensor.");
  cli_doc_note(&d, "Errors: largest |error| over modes 1-5, against the undamped frequencies; paper_*: as printed in the paper (empty: not printed).");
  cli_doc_note(&d, "psd_drop: 100 (A_5 / A_1)^2 of the vehicle spectrum's peaks at modes 5 and 1; the paper does not define its PSD ratio, so its printed numbers are for comparison of trends.");
  cli_doc_note(&d, "decoupling_av_over_g: max|a_v| / g, the paper's assumption |a_v| << g.");
  for (int i = 0; i < s->n; i++) {
    vbi_analytic_params p;
    vbi_analytic_params_default(&p);
    char lead[64];
    double v = s->value[i];
    switch (s->which) {
    case 'f': p.fv = v; snprintf(lead, sizeof lead, "%g", v); break;
    case 'v': p.v = v; snprintf(lead, sizeof lead, "%g", v); break;
    case 'm':
      p.mv = v / 100.0 * p.bridge.mbar * p.bridge.L;
      snprintf(lead, sizeof lead, "%g,%.6g", v, p.mv);
      break;
    default:
      p.xi_v = v;
      p.bridge.xi_b = s->value2[i];
      snprintf(lead, sizeof lead, "%g,%g", v, s->value2[i]);
      break;
    }
    vbi_study_result a, b;
    if (run2(&p, &a, &b)) return CLI_FAIL;
    char c[6][32];
    cli_doc_row(&d, "%s," SCI ",%.6f,%s," SCI "," PCT "," PCT ",%s,%s," PCT "," PCT ",%.4f,%.4f,%s," SCI, lead,
                a.max_av, 100 * a.max_av_over_g, cli_cell(c[0], 32, "%.3e", s->paper_av[i]), a.max_yb,
                a.max_err_bridge_pct, a.max_err_vehicle_pct, cli_cell(c[1], 32, "%.2f", s->paper_eb[i]),
                cli_cell(c[2], 32, "%.2f", s->paper_ev[i]), b.max_err_bridge_pct, b.max_err_vehicle_pct,
                a.psd_drop_pct, b.psd_drop_pct, cli_cell(c[3], 32, "%.1f", s->paper_psd[i]),
                a.max_av_over_g);
  }
  int rc = cli_doc_write(cmd, &d, dir);
  cli_doc_free(&d);
  return rc;
}

/* How far the decoupled solution can be trusted, for the paper's cases. */
static int table9(const char *cmd, const char *dir) {
  static const struct {
    const char *name;
    vbi_bc bc;
    double fv, v, mvfrac, xi_v, xi_b;
  } cases[] = {
      {"ff baseline", VBI_BC_FF, 300, 8.94, 0, 0.2, 0.01},
      {"fs baseline", VBI_BC_FS, 300, 8.94, 0, 0.2, 0.01},
      {"cf baseline", VBI_BC_CF, 300, 8.94, 0, 0.2, 0.01},
      {"ff undamped", VBI_BC_FF, 300, 8.94, 0, 0, 0},
      {"ff fv 5 Hz", VBI_BC_FF, 5, 8.94, 0, 0.2, 0.01},
      {"ff v 35.76 m/s", VBI_BC_FF, 300, 35.76, 0, 0.2, 0.01},
      {"ff mv 1%", VBI_BC_FF, 300, 8.94, 0.01, 0.2, 0.01},
      {"ff mv 100%", VBI_BC_FF, 300, 8.94, 1.0, 0.2, 0.01},
      {"ff xi_v 0.5", VBI_BC_FF, 300, 8.94, 0, 0.5, 0.01},
  };
  cli_doc d;
  cli_doc_init(&d, "table9_decoupling", "Table 9: the decoupled exact solution against the coupled equations",
               "case,bc,fv_hz,v_m_s,mv_kg,xi_v,xi_b,d_yv,d_av,d_yb,d_ab,df_bridge_pct,df_vehicle_pct,"
               "lost_bridge,lost_vehicle,decoupling_av_over_g");
  cli_doc_note(&d, "Coupled: g replaced by g + a_v in the bridge load, integrated by GSL odeiv2 rk8pd at tolerance 1e-10; records 0 <= t < T, 1 ms steps; bridge at the paper's sensor.");
  cli_doc_note(&d, "d_*: max |coupled - decoupled| / max |decoupled| (vehicle y, a; bridge y, a); df_*: largest shift of the first five frequencies identified (refined reading) in both; lost_*: modes found in the decoupled signal but smeared beyond identification in the coupled one.");
  cli_doc_note(&d, "Displacements agree to max|a_v|/g or so, as the paper's assumption says; accelerations and frequencies do not: the coupled bridge carries the vehicle's inertia, which moves its frequencies while the vehicle crosses (40%% of the bridge mass in the baseline).");
  enum { NC = sizeof cases / sizeof cases[0] };
  vbi_analytic_params p[NC];
  vbi_study_decoupling_report r[NC];
  vbi_fft_plan *plan[NC];
  int st[NC];
  vbi_study_config c;
  vbi_study_config_default(&c);
  for (int i = 0; i < NC; i++) {
    vbi_analytic_params_default(&p[i]);
    p[i].bc = cases[i].bc;
    p[i].fv = cases[i].fv;
    p[i].v = cases[i].v;
    if (cases[i].mvfrac > 0) p[i].mv = cases[i].mvfrac * p[i].bridge.mbar * p[i].bridge.L;
    p[i].xi_v = cases[i].xi_v;
    p[i].bridge.xi_b = cases[i].xi_b;
    /* plans first, serially: FFTW's planner is not thread-safe */
    st[i] = vbi_study_plan(&p[i], &c, &plan[i]);
    if (st[i]) plan[i] = NULL;
  }
  /* independent ODE runs: in parallel, rows written in order below */
#pragma omp parallel for schedule(dynamic, 1)
  for (int i = 0; i < NC; i++)
    if (!st[i]) st[i] = vbi_study_decoupling(&p[i], &c, plan[i], 1e-10, &r[i]);
  for (int i = 0; i < NC; i++) vbi_fft_plan_free(plan[i]);
  for (int i = 0; i < NC; i++) {
    if (st[i]) {
      cli_doc_free(&d);
      fprintf(stderr, "vbi %s: table 9, %s: %s\n", cmd, cases[i].name, vbi_strerror(st[i]));
      return CLI_FAIL;
    }
    char a[32], b[32];
    cli_doc_row(&d, "%s,%s,%g,%g,%.6g,%g,%g,%.4e,%.4e,%.4e,%.4e,%s,%s,%d,%d,%.4e", cases[i].name,
                vbi_bc_name(p[i].bc), p[i].fv, p[i].v, p[i].mv, p[i].xi_v, p[i].bridge.xi_b, r[i].d_yv,
                r[i].d_av, r[i].d_yb, r[i].d_ab, cli_cell(a, 32, "%.4f", r[i].df_bridge_pct),
                cli_cell(b, 32, "%.4f", r[i].df_vehicle_pct), r[i].lost_bridge, r[i].lost_vehicle,
                r[i].decoupled.max_av_over_g);
  }
  int rc = cli_doc_write(cmd, &d, dir);
  cli_doc_free(&d);
  return rc;
}

int cmd_tables(int argc, char **argv) {
  const char *cmd = "tables", *dir = "tables";
  cli_opt opts[] = {{"o", CLI_STRING, &dir, NULL}};
  int rc = cli_parse(cmd, argc, argv, opts, 1);
  if (rc == CLI_HELP) {
    help();
    return CLI_OK;
  }
  if (rc) return rc;
  if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
    fprintf(stderr, "vbi %s: -o %s: %s\n", cmd, dir, strerror(errno));
    return CLI_FAIL;
  }
  if ((rc = table1(cmd, dir))) return rc;
  if ((rc = table_bc(cmd, dir, 2, "table2_ff", VBI_BC_FF))) return rc;
  if ((rc = table_bc(cmd, dir, 3, "table3_fs", VBI_BC_FS))) return rc;
  if ((rc = table_bc(cmd, dir, 4, "table4_cf", VBI_BC_CF))) return rc;
  for (int i = 0; i < 4; i++)
    if ((rc = table_study(cmd, dir, &studies[i]))) return rc;
  return table9(cmd, dir);
}
