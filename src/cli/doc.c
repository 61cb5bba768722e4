#include "doc.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "out.h"

static char *vfmt(const char *fmt, va_list ap) {
  va_list aq;
  va_copy(aq, ap);
  int n = cli_vsnprintf(NULL, 0, fmt, aq);
  va_end(aq);
  char *s = n >= 0 ? malloc((size_t)n + 1) : NULL;
  if (s) cli_vsnprintf(s, (size_t)n + 1, fmt, ap);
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
  else cli_snprintf(buf, size, fmt, v);
  return buf;
}

const char *cli_num(char *buf, size_t size, double v) { return cli_cell(buf, size, "%.17g", v); }

/* "a,b,c" -> "| a | b | c |" */
static void md_line(FILE *f, const char *csv) {
  fputs("|", f);
  for (const char *p = csv;; p++) {
    const char *c = strchr(p, ',');
    size_t len = c ? (size_t)(c - p) : strlen(p);
    cli_fprintf(f, " %.*s |", (int)len, p);
    if (!c) break;
    p = c;
  }
  fputc('\n', f);
}

static void write_csv(FILE *f, const cli_doc *d) {
  cli_fprintf(f, "# %s\n", d->title);
  for (size_t i = 0; i < d->nnotes; i++) cli_fprintf(f, "# %s\n", d->notes[i]);
  cli_fprintf(f, "%s\n", d->header);
  for (size_t i = 0; i < d->nrows; i++) cli_fprintf(f, "%s\n", d->rows[i]);
}

static void write_md(FILE *f, const cli_doc *d) {
  cli_fprintf(f, "# %s\n\n", d->title);
  for (size_t i = 0; i < d->nnotes; i++) cli_fprintf(f, "%s\n", d->notes[i]);
  fputc('\n', f);
  md_line(f, d->header);
  fputs("|", f);
  for (const char *p = d->header; *p; p++)
    if (*p == ',') fputs("---|", f);
  fputs("---|\n", f);
  for (size_t i = 0; i < d->nrows; i++) md_line(f, d->rows[i]);
}

int cli_docs_write(const char *cmd, const cli_doc *docs, size_t n, const char *dir) {
  for (size_t i = 0; i < n; i++)
    if (docs[i].oom) return cli_fail(cmd, "out of memory");
  cli_out *o = calloc(2 * n + 1, sizeof *o);
  if (!o) return cli_fail(cmd, "out of memory");
  int rc = CLI_OK;
  size_t opened = 0;
  for (size_t i = 0; !rc && i < 2 * n; i++) {
    const cli_doc *d = &docs[i / 2];
    size_t len = strlen(dir) + strlen(d->name) + 8;
    char *path = malloc(len);
    if (!path) {
      rc = cli_fail(cmd, "out of memory");
      break;
    }
    cli_snprintf(path, len, "%s/%s.%s", dir, d->name, i % 2 ? "md" : "csv");
    rc = cli_out_open(cmd, path, &o[i]);
    free(path);
    if (rc) break;
    opened = i + 1;
    if (i % 2) write_md(o[i].f, d);
    else write_csv(o[i].f, d);
    if ((rc = cli_out_finish(cmd, &o[i]))) opened = i; /* finish discarded it */
  }
  for (size_t i = 0; i < opened; i++) {
    if (rc) cli_out_discard(&o[i]);
    else if (cli_out_commit(cmd, &o[i])) rc = CLI_FAIL;
  }
  free(o);
  return rc;
}
