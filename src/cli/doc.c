#include "doc.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "opts.h"
#include "out.h"

static char *vfmt(const char *fmt, va_list ap) {
  va_list aq;
  va_copy(aq, ap);
  int n = vsnprintf(NULL, 0, fmt, aq);
  va_end(aq);
  char *s = n >= 0 ? malloc((size_t)n + 1) : NULL;
  if (s) vsnprintf(s, (size_t)n + 1, fmt, ap);
  return s;
}

static void push(cli_doc *d, char ***arr, size_t *n, char *s) {
  char **na = s ? realloc(*arr, (*n + 1) * sizeof *na) : NULL;
  if (!na) {
    free(s);
    d->oom = 1;
    return;
  }
  na[(*n)++] = s;
  *arr = na;
}

void cli_doc_init(cli_doc *d, const char *name, const char *title, const char *header) {
  memset(d, 0, sizeof *d);
  d->name = strdup(name);
  d->title = strdup(title);
  d->header = strdup(header);
  d->oom = !d->name || !d->title || !d->header;
}

void cli_doc_note(cli_doc *d, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  push(d, &d->notes, &d->nnotes, vfmt(fmt, ap));
  va_end(ap);
}

void cli_doc_row(cli_doc *d, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  push(d, &d->rows, &d->nrows, vfmt(fmt, ap));
  va_end(ap);
}

void cli_doc_free(cli_doc *d) {
  for (size_t i = 0; i < d->nnotes; i++) free(d->notes[i]);
  for (size_t i = 0; i < d->nrows; i++) free(d->rows[i]);
  free(d->notes);
  free(d->rows);
  free(d->name);
  free(d->title);
  free(d->header);
  memset(d, 0, sizeof *d);
}

const char *cli_cell(char *buf, size_t size, const char *fmt, double v) {
  if (!isfinite(v)) buf[0] = '\0';
  else snprintf(buf, size, fmt, v);
  return buf;
}

/* "a,b,c" -> "| a | b | c |" */
static void md_line(FILE *f, const char *csv) {
  fputs("|", f);
  for (const char *p = csv;; p++) {
    const char *c = strchr(p, ',');
    size_t len = c ? (size_t)(c - p) : strlen(p);
    fprintf(f, " %.*s |", (int)len, p);
    if (!c) break;
    p = c;
  }
  fputc('\n', f);
}

int cli_doc_write(const char *cmd, const cli_doc *d, const char *dir) {
  if (d->oom) {
    fprintf(stderr, "vbi %s: out of memory\n", cmd);
    return CLI_FAIL;
  }
  size_t len = strlen(dir) + strlen(d->name) + 8;
  char *path = malloc(len);
  if (!path) return CLI_FAIL;
  cli_out o;
  snprintf(path, len, "%s/%s.csv", dir, d->name);
  if (cli_out_open(cmd, path, &o)) {
    free(path);
    return CLI_FAIL;
  }
  fprintf(o.f, "# %s\n", d->title);
  for (size_t i = 0; i < d->nnotes; i++) fprintf(o.f, "# %s\n", d->notes[i]);
  fprintf(o.f, "%s\n", d->header);
  for (size_t i = 0; i < d->nrows; i++) fprintf(o.f, "%s\n", d->rows[i]);
  int rc = cli_out_close(cmd, &o, 1);
  snprintf(path, len, "%s/%s.md", dir, d->name);
  if (!rc && !(rc = cli_out_open(cmd, path, &o))) {
    fprintf(o.f, "# %s\n\n", d->title);
    for (size_t i = 0; i < d->nnotes; i++) fprintf(o.f, "%s\n", d->notes[i]);
    fputc('\n', o.f);
    md_line(o.f, d->header);
    fputs("|", o.f);
    for (const char *p = d->header; *p; p++)
      if (*p == ',') fputs("---|", o.f);
    fputs("---|\n", o.f);
    for (size_t i = 0; i < d->nrows; i++) md_line(o.f, d->rows[i]);
    rc = cli_out_close(cmd, &o, 1);
  }
  free(path);
  return rc;
}
