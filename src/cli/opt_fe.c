/* The --car and --spans options of vbi fe and vbi plot fe (see fe.h). */
#include "opt_fe.h"

#include <string.h>

#include "options.h"

int cli_fe_car(const cli_command *c, const char *spec, double g, vbi_fe_car *car, vbi_fe_vehicle *v) {
  double x[11];
  if (!strcmp(spec, "ktx")) vbi_fe_car_ktx(car);
  else if (cli_numbers(spec, 11, x))
    *car = (vbi_fe_car){x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9], x[10]};
  else return cli_error(c->name, "--car: '%.60s' is not ktx or 11 numbers MV,IV,MS,IS,MW,K1,C1,K2,C2,LV,LW", spec);
  if (vbi_fe_car_vehicle(car, g, v))
    return cli_error(c->name, "--car: masses, inertias, springs and lengths must be > 0, dashpots >= 0");
  return CLI_OK;
}

int cli_fe_spans(const cli_command *c, const cli_list *spans, cli_model *m) {
  if (!spans->n) return CLI_OK;
  if (spans->n > VBI_FE_SPANS_MAX) return cli_error(c->name, "--spans: at most %d", VBI_FE_SPANS_MAX);
  if (m->seen[VBI_FIELD_L]) return cli_error(c->name, "--L: not with --spans (they give the lengths)");
  for (size_t i = 1; i < spans->n; i++)
    if (spans->v[i] != spans->v[0])
      return cli_error(c->name, "--spans: equal lengths (span %zu is %g m, span 1 %g m)", i + 1, spans->v[i],
                       spans->v[0]);
  m->p.bridge.L = spans->v[0];
  return CLI_OK;
}
