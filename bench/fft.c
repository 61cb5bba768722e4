/* Report (not a test): bridge-frequency identification on the paper
 * baseline, first five modes, for ff (sensor 0.45 L), fs (0.5 L) and
 * cf (0.25 L): the paper's own reading against its Tables 2-4, and the
 * refined readings against the accuracy targets; then 35.76 m/s. */
#include <math.h>
#include <stdio.h>

#include <gsl/gsl_errno.h>

#include "vbi.h"

static double target(vbi_bc bc, int vehicle, int k) {
  if (!vehicle) return 0.02;
  if (bc == VBI_BC_CF) return k == 0 ? 0.5 : NAN;
  return k == 0 ? 0.05 : 0.01;
}

/* Both readings of one scenario. */
static int run2(const vbi_analytic_params *p, const vbi_study_config *cp, const vbi_study_config *cr,
                vbi_study_result *a, vbi_study_result *b) {
  vbi_study_batch_job ja = {vbi_study_job_run, a, 1, NULL, NULL}, jb = {vbi_study_job_run, b, 1, NULL, NULL};
  return vbi_study_batch(cp, p, 1, &ja, NULL) || vbi_study_batch(cr, p, 1, &jb, NULL);
}

int main(void) {
  gsl_set_error_handler_off();
  vbi_study_config cp, cr;
  vbi_study_config_paper(&cp);
  vbi_study_config_default(&cr);
  int all_met = 1;
  printf("identification report: paper baseline, modes 1-5\n");
  printf("  paper's reading = rect window, no padding, bins, trough; refined = Hann, pad 4,\n"
         "  linear detrend, parabolic interpolation, bridge peak / vehicle hump midpoint\n");
  static const vbi_bc bcs[3] = {VBI_BC_FF, VBI_BC_FS, VBI_BC_CF};
  for (int i = 0; i < 3; i++) {
    vbi_analytic_params p;
    vbi_analytic_params_default(&p);
    p.bc = bcs[i];
    vbi_paper_support pb;
    vbi_paper_support_get(p.bc, &pb);
    vbi_study_result a, b;
    if (run2(&p, &cp, &cr, &a, &b)) return 1;
    double bin = 1.0 / (a.samples * cp.dt);
    printf("\n%s (sensor %.2f L), bin %.4f Hz\n", vbi_bc_name(p.bc), vbi_paper_sensor(p.bc), bin);
    printf(
        "  mode  theory    | bridge: paper  ours(paper) bins | refined err%%  target | vehicle: paper  ours(paper) bins | refined err%%  target\n");
    for (int k = 0; k < 5; k++) {
      double tb = target(p.bc, 0, k), tv = target(p.bc, 1, k);
      double eb = fabs(b.bridge[k].err_pct), ev = fabs(b.vehicle[k].err_pct);
      int okb = eb <= tb, okv = isnan(tv) || ev <= tv;
      double db = fabs(a.bridge[k].f_id - pb.bridge[k]) / bin;
      double dv = fabs(a.vehicle[k].f_id - pb.vehicle[k]) / bin;
      all_met &= okb && okv && db <= 1 && dv <= 1;
      printf("  %d   %9.4f | %9.2f %9.3f %5.2f | %10.4f %6.2f %s | %9.2f %9.3f %5.2f | %10.4f ", k + 1,
             a.bridge[k].f_theory, pb.bridge[k], a.bridge[k].f_id, db, b.bridge[k].err_pct, tb, okb ? "ok" : "MISSED",
             pb.vehicle[k], a.vehicle[k].f_id, dv, b.vehicle[k].err_pct);
      if (isnan(tv)) printf("     -\n");
      else printf("%6.2f %s\n", tv, okv ? "ok" : "MISSED");
    }
  }
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  p.v = 35.76;
  vbi_study_result a, b;
  if (run2(&p, &cp, &cr, &a, &b)) return 1;
  printf("\nff at 35.76 m/s (record %.3f s, bin %.3f Hz): errors %% per mode\n", a.samples * cp.dt,
         1.0 / (a.samples * cp.dt));
  const char *row[4] = {"bridge, paper's reading", "vehicle, paper's reading", "bridge, refined", "vehicle, refined"};
  for (int r = 0; r < 4; r++) {
    const vbi_id_result *x = r == 0 ? a.bridge : r == 1 ? a.vehicle : r == 2 ? b.bridge : b.vehicle;
    printf("  %-26s", row[r]);
    for (int k = 0; k < 5; k++) printf(" %8.4f", x[k].err_pct);
    printf("\n");
  }
  printf("  (the paper: up to 0.38 %% bridge, 0.85 %% vehicle; mode 1's hump pair, %.2f Hz apart,\n"
         "   is not resolved by a %.2f s record, which limits its refined error)\n",
         b.vehicle[0].split_theory, a.samples * cp.dt);
  printf("\naccuracy targets: %s\n", all_met ? "all met" : "NOT all met");
  return 0;
}
