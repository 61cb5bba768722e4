/* Tests of src/paper: the reference data are complete and consistent
 * (every support has a sensor; the studies and cases are well formed). */
#include <math.h>
#include <string.h>

#include "harness.h"
#include "vbi/paper.h"

int main(void) {
  int printed = 0;
  for (int b = 0; b < VBI_BC_COUNT; b++) {
    vbi_paper_support s;
    th_check(vbi_paper_support_get((vbi_bc)b, &s) == 0 && s.bc == (vbi_bc)b && s.sensor > 0 && s.sensor < 1 &&
                 vbi_paper_sensor((vbi_bc)b) == s.sensor,
             "%s: a sensor point", vbi_bc_name((vbi_bc)b));
    int full = s.printed;
    for (int k = 0; k < 5 && s.printed; k++) full &= s.f_table1[k] > 0 && s.bridge[k] > 0 && s.vehicle[k] > 0;
    printed += full;
    if (!s.printed)
      th_check(isnan(s.f_table1[0]) && isnan(s.max_av), "%s: not printed, no values", vbi_bc_name((vbi_bc)b));
  }
  th_check(printed == 3, "the paper prints ff, fs and cf");
  th_check(vbi_paper_sensor(VBI_BC_FF) == 0.45 && vbi_paper_sensor(VBI_BC_FS) == 0.5 &&
               vbi_paper_sensor(VBI_BC_CF) == 0.25 && isnan(vbi_paper_sensor((vbi_bc)9)),
           "the sensors of its section 3");
  vbi_paper_support s;
  th_check(vbi_paper_support_get((vbi_bc)9, &s) == VBI_EINVAL, "an invalid support refused");
  for (int t = 5; t <= 8; t++) {
    const vbi_paper_study *st = NULL;
    th_check(vbi_paper_study_get(t, &st) == 0 && st->rows >= 4 && st->rows <= 5 && strncmp(st->name, "table", 5) == 0,
             "table %d: a study", t);
  }
  const vbi_paper_study *st;
  th_check(vbi_paper_study_get(4, &st) == VBI_EINVAL && vbi_paper_study_get(9, &st) == VBI_EINVAL, "tables 5-8 only");
  const vbi_paper_case *c;
  size_t n;
  th_check(vbi_paper_decoupling_cases(&c, &n) == 0 && n == 9 && strcmp(c[0].name, "ff baseline") == 0,
           "nine decoupling cases");
  return th_summary("paper");
}
