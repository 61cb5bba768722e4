/* Tests of src/study: the paper's printed decoupling values, its
 * qualitative findings, and plan reuse (planning apart from execution). */
#include "vbi/study.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "../../tests/harness.h"

static vbi_study_result run(vbi_analytic_params *p, const vbi_study_config *c) {
  vbi_study_result r;
  memset(&r, 0, sizeof r);
  int st = vbi_study_run(p, c, NULL, &r);
  th_check(st == 0, "study run status %d", st);
  return r;
}

/* max|a_v| printed in the paper's sections 3-4 (4 significant digits; its
 * sampling of the peak may differ from ours by a fraction of a step). */
static void test_paper_max_av(void) {
  static const struct {
    const char *what;
    vbi_bc bc;
    double fv, v, mvfrac, xi_v, xi_b, av;
  } cases[] = {
      {"ff baseline", VBI_BC_FF, 300, 8.94, 0, 0.2, 0.01, 1.656e-3},
      {"ff undamped", VBI_BC_FF, 300, 8.94, 0, 0, 0, 3.436e-3},
      {"fs baseline", VBI_BC_FS, 300, 8.94, 0, 0.2, 0.01, 4.948e-3},
      {"cf baseline", VBI_BC_CF, 300, 8.94, 0, 0.2, 0.01, 2.803e-2},
      {"ff fv = 5 Hz", VBI_BC_FF, 5, 8.94, 0, 0.2, 0.01, 1.355e-3},
      {"ff v = 35.76 m/s", VBI_BC_FF, 300, 35.76, 0, 0.2, 0.01, 4.043e-2},
      {"ff mv = 100% mbar L", VBI_BC_FF, 300, 8.94, 1.0, 0.2, 0.01, 4.179e-3},
      {"ff xi_v = 0.01", VBI_BC_FF, 300, 8.94, 0, 0.01, 0.01, 1.841e-3},
      {"ff xi_v = 0.5", VBI_BC_FF, 300, 8.94, 0, 0.5, 0.01, 1.569e-3},
  };
  vbi_study_config c;
  vbi_study_config_default(&c);
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    vbi_analytic_params p;
    vbi_analytic_params_default(&p);
    p.bc = cases[i].bc;
    p.fv = cases[i].fv;
    p.v = cases[i].v;
    if (cases[i].mvfrac > 0) p.mv = cases[i].mvfrac * p.bridge.mbar * p.bridge.L;
    p.xi_v = cases[i].xi_v;
    p.bridge.xi_b = cases[i].xi_b;
    vbi_study_result r = run(&p, &c);
    th_close(r.max_av, cases[i].av, 5e-3, 0, "%s: max|a_v| vs the paper's %.4g m/s^2", cases[i].what,
             cases[i].av);
    th_close(r.max_av_over_g, r.max_av / 9.8, 1e-15, 0, "%s: decoupling ratio", cases[i].what);
  }
}

/* The paper's findings (section 4), as orderings. */
static void test_trends(void) {
  vbi_study_config c;
  vbi_study_config_default(&c);
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  vbi_study_result base = run(&p, &c);
  p.fv = 5;
  vbi_study_result lowf = run(&p, &c);
  th_check(lowf.psd_drop_pct < base.psd_drop_pct / 10,
           "a 5 Hz vehicle attenuates mode 5 far more than a 300 Hz one (%.3g%% vs %.3g%%)",
           lowf.psd_drop_pct, base.psd_drop_pct);
  vbi_analytic_params_default(&p);
  p.v = 35.76;
  vbi_study_result fast = run(&p, &c);
  th_check(fast.psd_drop_pct < base.psd_drop_pct, "higher speed attenuates more");
  th_check(fast.max_av > 10 * base.max_av, "higher speed shakes the vehicle more");
  vbi_analytic_params_default(&p);
  p.xi_v = 0.01;
  vbi_study_result xl = run(&p, &c);
  p.xi_v = 0.5;
  vbi_study_result xh = run(&p, &c);
  th_check(xh.psd_drop_pct < xl.psd_drop_pct && xh.max_av < xl.max_av,
           "more vehicle damping: more attenuation, smaller max|a_v|");
  vbi_analytic_params_default(&p);
  p.mv *= 2.5;
  vbi_study_result heavy = run(&p, &c);
  th_close(heavy.max_av, 2.5 * base.max_av, 1e-10, 0, "max|a_v| linear in mv");
  th_close(heavy.psd_drop_pct, base.psd_drop_pct, 1e-9, 0, "no attenuation effect of mv");
  for (int k = 0; k < 5; k++)
    th_close(heavy.vehicle[k].f_id, base.vehicle[k].f_id, 1e-12, 0, "mv does not move mode %d", k + 1);
}

static void test_plans(void) {
  vbi_study_config c;
  vbi_study_config_default(&c);
  vbi_analytic_params p;
  vbi_analytic_params_default(&p);
  vbi_fft_plan *plan;
  th_check(vbi_study_plan(&p, &c, &plan) == 0, "plan");
  vbi_study_result a, b;
  vbi_study_run(&p, &c, NULL, &a);
  vbi_study_run(&p, &c, plan, &b);
  int same = a.max_av == b.max_av && a.psd_drop_pct == b.psd_drop_pct;
  for (int k = 0; k < 5; k++)
    same &= a.vehicle[k].f_id == b.vehicle[k].f_id && a.bridge[k].f_id == b.bridge[k].f_id &&
            a.vehicle[k].amplitude == b.vehicle[k].amplitude;
  th_check(same, "a reused plan gives identical results");
  size_t n;
  vbi_study_samples(&p, &c, &n);
  th_check(n == 3410 && a.samples == 3410, "3410 samples for 0 <= t < T");
  p.v = 10;
  th_check(vbi_study_run(&p, &c, plan, &b) == VBI_EINVAL, "a plan of another length is refused");
  vbi_fft_plan_free(plan);
  c.K = 0;
  th_check(vbi_study_run(&p, &c, NULL, &b) == VBI_EINVAL, "K = 0 refused");
  vbi_study_config_default(&c);
  c.sensor = 1.5;
  th_check(vbi_study_run(&p, &c, NULL, &b) == VBI_EINVAL, "sensor outside [0, 1] refused");
}

int main(void) {
  gsl_set_error_handler_off();
  test_paper_max_av();
  test_trends();
  test_plans();
  return th_summary("study");
}
