#include "opts.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int cli_error(const char *cmd, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "vbi %s: ", cmd);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
  return CLI_USAGE;
}

int cli_strtod(const char *s, double *out) {
  if (!s || !*s) return 1;
  char *end;
  errno = 0;
  double v = strtod(s, &end);
  if (*end != '\0' || end == s) return 1;
  if (!isfinite(v)) return 2;
  *out = v;
  return 0;
}

int cli_strtoi(const char *s, int *out) {
  if (!s || !*s) return 1;
  char *end;
  errno = 0;
  long v = strtol(s, &end, 10);
  if (*end != '\0' || end == s) return 1;
  if (errno == ERANGE || v > INT_MAX || v < INT_MIN) return 2;
  *out = (int)v;
  return 0;
}

int cli_parse_list(const char *s, double **out, size_t *n) {
  size_t cap = 1;
  for (const char *p = s; *p; p++) cap += (*p == ',');
  double *v = malloc(cap * sizeof *v);
  char *copy = strdup(s);
  if (!v || !copy) {
    free(v);
    free(copy);
    return 3;
  }
  size_t k = 0;
  int rc = 0;
  char *save = NULL;
  for (char *tok = strtok_r(copy, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
    if ((rc = cli_strtod(tok, &v[k]))) break;
    k++;
  }
  if (!rc && (k == 0 || k != cap)) rc = 1; /* empty items */
  free(copy);
  if (rc) {
    free(v);
    return rc;
  }
  *out = v;
  *n = k;
  return 0;
}

static const cli_opt *find(const char *name, size_t len, const cli_opt *opts,
                           size_t nopts) {
  for (size_t i = 0; i < nopts; i++)
    if (strlen(opts[i].name) == len && strncmp(opts[i].name, name, len) == 0)
      return &opts[i];
  return NULL;
}

int cli_parse(const char *cmd, int argc, char **argv, const cli_opt *opts,
              size_t nopts) {
  for (int i = 0; i < argc; i++) {
    const char *arg = argv[i], *name, *value = NULL;
    size_t len;
    if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) return CLI_HELP;
    if (strncmp(arg, "--", 2) == 0 && arg[2]) {
      name = arg + 2;
      const char *eq = strchr(name, '=');
      len = eq ? (size_t)(eq - name) : strlen(name);
      if (eq) value = eq + 1;
    } else if (strcmp(arg, "-o") == 0) {
      name = "o";
      len = 1;
    } else {
      return cli_error(cmd, "unexpected argument '%s' (see vbi %s --help)", arg, cmd);
    }
    const cli_opt *o = find(name, len, opts, nopts);
    if (!o) {
      size_t shown = strcspn(arg, "=");
      return cli_error(cmd, "unknown option '%.*s' (see vbi %s --help)", (int)shown, arg, cmd);
    }
    const char *dash = (arg[1] == '-') ? "--" : "-";
    if (o->kind == CLI_FLAG) {
      if (value) return cli_error(cmd, "%s%s takes no value", dash, o->name);
      *(int *)o->dest = 1;
      if (o->seen) *o->seen = 1;
      continue;
    }
    if (!value) {
      if (i + 1 >= argc) return cli_error(cmd, "%s%s: missing value", dash, o->name);
      value = argv[++i];
    }
    int rc = 0;
    switch (o->kind) {
    case CLI_DOUBLE:
      rc = cli_strtod(value, (double *)o->dest);
      if (rc == 1) return cli_error(cmd, "%s%s: '%s' is not a number", dash, o->name, value);
      if (rc == 2) return cli_error(cmd, "%s%s: '%s' is not finite", dash, o->name, value);
      break;
    case CLI_INT:
      rc = cli_strtoi(value, (int *)o->dest);
      if (rc == 1) return cli_error(cmd, "%s%s: '%s' is not an integer", dash, o->name, value);
      if (rc == 2) return cli_error(cmd, "%s%s: '%s' is out of range", dash, o->name, value);
      break;
    case CLI_STRING:
      if (!*value) return cli_error(cmd, "%s%s: empty value", dash, o->name);
      *(const char **)o->dest = value;
      break;
    default: break;
    }
    if (o->seen) *o->seen = 1;
  }
  return CLI_OK;
}
