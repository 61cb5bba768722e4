/* Texts of the shared options that come from library data. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "options.h"

void cli_paper_sensors(char *buf, size_t size) {
  size_t k = (size_t)cli_snprintf(buf, size, "the paper's:");
  const vbi_enum *e = vbi_bc_enum();
  for (int i = 0; i < e->count && k < size; i++)
    k += (size_t)cli_snprintf(buf + k, size - k, "%s %s %g", i ? "," : "", e->items[i].name,
                              vbi_paper_sensor((vbi_bc)i));
}

int cli_numbers(const char *s, size_t n, double *v) {
  const char *p = s;
  for (size_t i = 0; i < n; i++) {
    size_t len = strcspn(p, ",");
    char item[128];
    int last = p[len] == '\0';
    if (len == 0 || len >= sizeof item || last != (i + 1 == n)) return 0;
    memcpy(item, p, len);
    item[len] = '\0';
    if (vbi_parse_double(item, &v[i])) return 0;
    p += len + 1;
  }
  return 1;
}

int cli_points_distinct(const char *cmd, const char *opt, cli_list *l) {
  for (size_t i = 0; i < l->n; i++) {
    l->v[i] += 0.0; /* -0 is the point 0 */
    for (size_t j = 0; j < i; j++)
      if (l->v[j] == l->v[i]) return cli_error(cmd, "%s: the point %g is given twice", opt, l->v[i]);
  }
  return CLI_OK;
}

/* a,b,c: a list of numbers (no ':' in s). */
static int range_list(const char *cmd, const char *opt, const char *s, int positive, size_t max, double **v,
                      size_t *n) {
  size_t cap = 1;
  for (const char *p = s; *p; p++) cap += *p == ',';
  if (cap > max) return cli_error(cmd, "%s: '%.40s...' gives %zu values (at most %zu)", opt, s, cap, max);
  double *x = malloc(cap * sizeof *x);
  if (!x) return cli_fail(cmd, "out of memory (%zu values)", cap);
  size_t k = 0;
  for (const char *p = s;; k++) {
    size_t len = strcspn(p, ",");
    char item[128];
    if (len == 0 || len >= sizeof item || (memcpy(item, p, len), item[len] = '\0', vbi_parse_double(item, &x[k])) ||
        !isfinite(x[k])) {
      free(x);
      return cli_error(cmd, "%s: '%s' is not A:B:STEP or a comma-separated list of numbers", opt, s);
    }
    if (positive && !(x[k] > 0)) {
      double bad = x[k];
      free(x);
      return cli_error(cmd, "%s: the values must be > 0 (got %g)", opt, bad);
    }
    if (!p[len]) break;
    p += len + 1;
  }
  *v = x;
  *n = k + 1;
  return CLI_OK;
}

int cli_range(const char *cmd, const char *opt, const char *s, int positive, size_t max, double **v, size_t *n) {
  if (!strchr(s, ':')) return range_list(cmd, opt, s, positive, max, v, n);
  double x[3];
  const char *p = s;
  for (int i = 0; i < 3; i++) {
    size_t len = strcspn(p, ":");
    char item[64];
    if (len == 0 || len >= sizeof item || (i < 2 && p[len] != ':') || (i == 2 && p[len]))
      return cli_error(cmd, "%s: '%s' is not A:B:STEP", opt, s);
    memcpy(item, p, len);
    item[len] = '\0';
    if (vbi_parse_double(item, &x[i]) || !isfinite(x[i]))
      return cli_error(cmd, "%s: '%s' is not a number (in %s)", opt, item, s);
    p += len + 1;
  }
  if (positive && (!(x[0] > 0) || !(x[1] > 0)))
    return cli_error(cmd, "%s: the bounds must be > 0 (got %g:%g)", opt, x[0], x[1]);
  if (!(x[2] > 0)) return cli_error(cmd, "%s: the step must be > 0 (got %g)", opt, x[2]);
  if (!(x[1] >= x[0])) return cli_error(cmd, "%s: B must be >= A (got %g:%g)", opt, x[0], x[1]);
  double count = floor((x[1] - x[0]) / x[2] + 1e-9) + 1;
  if (!(count <= (double)max)) return cli_error(cmd, "%s: '%s' gives %.3g values (at most %zu)", opt, s, count, max);
  *v = malloc((size_t)count * sizeof **v);
  if (!*v) return cli_fail(cmd, "out of memory (%.0f values)", count);
  for (size_t k = 0; k < (size_t)count; k++) (*v)[k] = x[0] + (double)k * x[2];
  *n = (size_t)count;
  return CLI_OK;
}

int cli_ode_step_limit(const char *cmd, int given, const vbi_analytic_params *p) {
  size_t n = (size_t)given;
  if (!given) vbi_ode_default_steps(p, &n);
  return cli_fail(cmd,
                  "the record needs more steps than the integrator's step limit (--max-steps %zu): raise it, loosen "
                  "--tol, or take fewer --modes or road harmonics or a lighter, softer vehicle (--mv, --fv, --kv)",
                  n);
}
