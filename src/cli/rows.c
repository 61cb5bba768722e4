/* Streamed study rows (see rows.h): the CSV side, FILE.part and resume. */
#include "rows.h"

#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cmd.h"
#include "doc.h"

struct cli_rows {
  cli_rows_spec spec;
  FILE *f;      /* CSV */
  cli_h5 *h5;   /* or HDF5 */
  char *part;   /* FILE.part, NULL for standard output */
};

int cli_rows_is_h5(const char *path) {
  size_t n = path ? strlen(path) : 0;
  return (n > 3 && !strcmp(path + n - 3, ".h5")) || (n > 5 && !strcmp(path + n - 5, ".hdf5"));
}

char *cli_rows_header(const cli_rows_spec *s, const char *before, const char *after) {
  size_t len = strlen(before) + strlen(after) + 32;
  for (size_t j = 0; j < s->ncol; j++) len += strlen(s->names[j]) + 1;
  char *p = malloc(len);
  if (!p) return NULL;
  size_t at = (size_t)snprintf(p, len, "%s", before);
  for (size_t j = 0; j < s->ncol; j++) at += (size_t)snprintf(p + at, len - at, "%s,", s->names[j]);
  snprintf(p + at, len - at, "scenario,seed,status%s", after);
  return p;
}

/* The CSV's text before the rows: the metadata and the header. */
static char *preamble(const cli_rows_spec *s) { return cli_rows_header(s, s->meta, "\n"); }

/* --resume of a CSV: FILE.part must begin with this study's preamble;
 * its complete rows are kept (a line cut by the interruption is dropped). */
static int csv_resume(cli_rows *w, const char *pre, size_t *done) {
  const char *cmd = w->spec.cmd;
  FILE *f = fopen(w->part, "r+");
  if (!f) return cli_error(cmd, "--resume: %s: %s (nothing to resume)", w->part, strerror(errno));
  size_t n = strlen(pre), rows = 0;
  char *head = malloc(n + 1);
  if (!head) {
    fclose(f);
    return cli_fail(cmd, "out of memory");
  }
  int same = fread(head, 1, n, f) == n && memcmp(head, pre, n) == 0;
  free(head);
  if (!same) {
    fclose(f);
    return cli_error(cmd, "--resume: %s is not this study's (its metadata or columns differ)", w->part);
  }
  long keep = (long)n;
  int c;
  long at = (long)n;
  while ((c = fgetc(f)) != EOF) {
    at++;
    if (c == '\n') rows++, keep = at;
  }
  if (ferror(f) || fflush(f) || ftruncate(fileno(f), keep) || fseek(f, keep, SEEK_SET)) {
    int e = errno;
    fclose(f);
    return cli_fail(cmd, "--resume: %s: %s", w->part, strerror(e));
  }
  w->f = f;
  *done = rows;
  return CLI_OK;
}

int cli_rows_open(const cli_rows_spec *spec, cli_rows **out, size_t *done) {
  const char *cmd = spec->cmd;
  *done = 0;
  int h5 = cli_rows_is_h5(spec->path), std = !spec->path || !strcmp(spec->path, "-");
  if (std && spec->resume) return cli_error(cmd, "--resume: needs -o FILE (the rows written so far are in FILE.part)");
  if (!h5 && spec->hist_columns) return cli_error(cmd, "--histories: needs -o FILE.h5 (an HDF5 output)");
  cli_rows *w = calloc(1, sizeof *w);
  if (!w) return cli_fail(cmd, "out of memory");
  w->spec = *spec;
  if (!std) {
    size_t len = strlen(spec->path) + 6;
    if (!(w->part = malloc(len))) {
      free(w);
      return cli_fail(cmd, "out of memory");
    }
    cli_snprintf(w->part, len, "%s.part", spec->path);
  }
  int rc = CLI_OK;
  if (h5) rc = cli_h5_open(spec, w->part, &w->h5, done);
  else {
    char *pre = preamble(spec);
    if (!pre) rc = cli_fail(cmd, "out of memory");
    else if (std) {
      w->f = stdout;
      fputs(pre, stdout);
    } else if (spec->resume) rc = csv_resume(w, pre, done);
    else if (!(w->f = fopen(w->part, "w"))) rc = cli_error(cmd, "-o %s: cannot write %s: %s", spec->path, w->part, strerror(errno));
    else if (fputs(pre, w->f) < 0 || fflush(w->f)) rc = cli_fail(cmd, "-o %s: %s", spec->path, strerror(errno));
    free(pre);
  }
  if (rc) {
    if (w->f && w->f != stdout) fclose(w->f);
    free(w->part);
    free(w);
    return rc;
  }
  *out = w;
  return CLI_OK;
}

int cli_rows_put(cli_rows *w, const cli_row *rows, size_t m) {
  if (w->h5) return cli_h5_put(w->h5, rows, m);
  char cell[40];
  for (size_t i = 0; i < m; i++) {
    for (size_t j = 0; j < w->spec.ncol; j++) cli_fprintf(w->f, "%s,", cli_num(cell, sizeof cell, rows[i].v[j]));
    cli_fprintf(w->f, "%" PRIu64 ",%" PRIu64 ",%d\n", rows[i].scenario, rows[i].seed, rows[i].status);
  }
  if (fflush(w->f) || ferror(w->f))
    return cli_fail(w->spec.cmd, "-o %s: %s", w->spec.path ? w->spec.path : "-", strerror(errno ? errno : EIO));
  return CLI_OK;
}

int cli_rows_close(cli_rows *w, int ok) {
  if (!w) return CLI_OK;
  int rc = CLI_OK;
  if (w->h5) rc = cli_h5_close(w->h5);
  else if (w->f && w->f != stdout && fclose(w->f))
    rc = cli_fail(w->spec.cmd, "-o %s: %s", w->spec.path, strerror(errno));
  if (!rc && ok && w->part && rename(w->part, w->spec.path))
    rc = cli_fail(w->spec.cmd, "-o %s: cannot move %s onto it: %s", w->spec.path, w->part, strerror(errno));
  free(w->part);
  free(w);
  return rc;
}
