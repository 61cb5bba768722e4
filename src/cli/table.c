#include "table.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "opts.h"

static char *trim(char *s) {
  while (isspace((unsigned char)*s)) s++;
  char *e = s + strlen(s);
  while (e > s && isspace((unsigned char)e[-1])) *--e = '\0';
  return s;
}

/* Splits line in place into at most cap fields; returns the count. */
static size_t split(char *line, int csv, char **f, size_t cap) {
  size_t n = 0;
  if (csv) {
    for (char *p = line;; ) {
      char *c = strchr(p, ',');
      if (c) *c = '\0';
      if (n < cap) f[n] = trim(p);
      n++;
      if (!c) break;
      p = c + 1;
    }
  } else {
    char *save = NULL;
    for (char *tok = strtok_r(line, " \t", &save); tok; tok = strtok_r(NULL, " \t", &save)) {
      if (n < cap) f[n] = tok;
      n++;
    }
  }
  return n;
}

void cli_table_free(cli_table *t) {
  if (!t) return;
  for (size_t c = 0; c < t->ncol; c++) {
    if (t->names) free(t->names[c]);
    if (t->bad_text) free(t->bad_text[c]);
  }
  free(t->names);
  free(t->bad_text);
  free(t->bad_line);
  free(t->data);
  free(t->line);
  memset(t, 0, sizeof *t);
}

/* Releases everything read so far; returns CLI_USAGE (the error is printed
 * by the caller, or here when oom_cmd is given). */
static int fail(const char *oom_cmd, cli_table *t, FILE *f, char *buf, char **fields) {
  if (oom_cmd) cli_error(oom_cmd, "%s: out of memory", t->path);
  cli_table_free(t);
  if (f) fclose(f);
  free(buf);
  free(fields);
  return CLI_USAGE;
}

int cli_table_read(const char *cmd, const char *path, cli_table *t) {
  memset(t, 0, sizeof *t);
  t->path = path;
  FILE *f = fopen(path, "r");
  if (!f) return cli_error(cmd, "--input %s: %s", path, strerror(errno));
  char *buf = NULL, **fields = NULL;
  size_t bufcap = 0, lineno = 0, cap = 0, fcap = 0;
  int csv = -1;
  ssize_t len;
  while ((len = getline(&buf, &bufcap, f)) >= 0) {
    lineno++;
    char *s = trim(buf);
    if (*s == '\0' || *s == '#') continue;
    if (csv < 0) csv = strchr(s, ',') != NULL;
    char *copy = strdup(s);
    if (!copy) return fail(cmd, t, f, buf, fields);
    size_t nf = split(copy, csv, NULL, 0);
    free(copy);
    if (nf > fcap) {
      fcap = nf;
      char **nfld = realloc(fields, fcap * sizeof *nfld);
      if (!nfld) return fail(cmd, t, f, buf, fields);
      fields = nfld;
    }
    split(s, csv, fields, fcap);
    if (t->ncol == 0) { /* first line: header unless every field is a number */
      int numeric = 1;
      double d;
      for (size_t c = 0; c < nf; c++) numeric &= cli_strtod(fields[c], &d) == 0;
      t->ncol = nf;
      t->names = calloc(nf, sizeof *t->names);
      t->bad_line = calloc(nf, sizeof *t->bad_line);
      t->bad_text = calloc(nf, sizeof *t->bad_text);
      if (!t->names || !t->bad_line || !t->bad_text)
        return fail(cmd, t, f, buf, fields);
      for (size_t c = 0; c < nf; c++) {
        char num[24];
        snprintf(num, sizeof num, "%zu", c + 1);
        t->names[c] = strdup(numeric ? num : fields[c]);
        if (!t->names[c]) return fail(cmd, t, f, buf, fields);
      }
      if (!numeric) continue;
    }
    if (nf != t->ncol) {
      cli_error(cmd, "%s:%zu: %zu fields where the first line has %zu", path, lineno, nf, t->ncol);
      return fail(NULL, t, f, buf, fields);
    }
    if (t->nrow == cap) {
      cap = cap ? 2 * cap : 1024;
      double *nd = realloc(t->data, cap * t->ncol * sizeof *nd);
      size_t *nl = realloc(t->line, cap * sizeof *nl);
      if (nd) t->data = nd;
      if (nl) t->line = nl;
      if (!nd || !nl) return fail(cmd, t, f, buf, fields);
    }
    for (size_t c = 0; c < nf; c++) {
      double d;
      if (cli_strtod(fields[c], &d)) {
        d = NAN;
        if (!t->bad_line[c]) {
          t->bad_line[c] = lineno;
          t->bad_text[c] = strdup(fields[c]);
        }
      }
      t->data[t->nrow * t->ncol + c] = d;
    }
    t->line[t->nrow++] = lineno;
  }
  int rerr = ferror(f);
  fclose(f);
  free(buf);
  free(fields);
  if (rerr) {
    cli_table_free(t);
    return cli_error(cmd, "--input %s: read error", path);
  }
  if (t->ncol == 0) {
    cli_table_free(t);
    return cli_error(cmd, "--input %s: no data", path);
  }
  return 0;
}

int cli_table_column(const char *cmd, const cli_table *t, const char *sel, size_t *col) {
  size_t c = t->ncol;
  for (size_t k = 0; k < t->ncol; k++)
    if (strcmp(t->names[k], sel) == 0) c = k;
  int idx;
  if (c == t->ncol && cli_strtoi(sel, &idx) == 0 && idx >= 1 && (size_t)idx <= t->ncol)
    c = (size_t)idx - 1;
  if (c == t->ncol) return cli_error(cmd, "%s: no column '%s'", t->path, sel);
  if (t->bad_line[c])
    return cli_error(cmd, "%s:%zu: column '%s': '%s' is not a number", t->path, t->bad_line[c],
                     t->names[c], t->bad_text[c] ? t->bad_text[c] : "");
  *col = c;
  return 0;
}
