/* libFuzzer target: the scenario grammar (plans: ranges, lists, draws,
 * files of values; and scenario tables).  Any bytes must be read or
 * refused with a reason, never crash, leak or hang; a set read must give
 * its columns and its first and last scenarios. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "vbi/scenario.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  vbi_scenarios *s = NULL;
  vbi_io_error e;
  if (vbi_scenarios_parse((const char *)data, size, &s, &e) != VBI_SUCCESS) {
    if (s || e.msg[0] == '\0') abort(); /* a refusal leaves nothing and says why */
    return 0;
  }
  size_t nc = vbi_scenarios_columns(s), n = vbi_scenarios_count(s);
  vbi_scenario_column col;
  for (size_t j = 0; j < nc; j++)
    if (vbi_scenarios_column(s, j, &col) || !col.name) abort();
  if (vbi_scenarios_column(s, nc, &col) == VBI_SUCCESS) abort();
  double *v = malloc((nc ? nc : 1) * sizeof *v);
  if (!v) abort();
  vbi_analytic_params base, p;
  vbi_analytic_params_default(&base);
  size_t pick[3] = {0, n / 2, n ? n - 1 : 0};
  for (int k = 0; k < 3 && n; k++) {
    vbi_scenarios_get(s, pick[k], &base, v, &p);
    (void)vbi_scenarios_seed(s, pick[k]);
    (void)vbi_scenarios_line(s, pick[k]);
  }
  if (vbi_scenarios_get(s, n, &base, v, &p) == VBI_SUCCESS) abort(); /* past the count */
  free(v);
  vbi_scenarios_free(s);
  return 0;
}
