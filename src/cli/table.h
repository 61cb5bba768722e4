/* Reading numeric tables: CSV or whitespace separated, '#' comments, with
 * or without a header line.  Cells are checked only in the columns used,
 * so a text column elsewhere does no harm; every error names the file and
 * the line. */
#ifndef VBI_CLI_TABLE_H
#define VBI_CLI_TABLE_H

#include <stddef.h>

typedef struct {
  const char *path;
  size_t ncol, nrow;
  char **names;      /* ncol names (header, or "1", "2", ...) */
  double *data;      /* nrow x ncol, row-major; NaN where a cell is not a number */
  size_t *line;      /* nrow source line numbers */
  size_t *bad_line;  /* per column: first line with a non-numeric cell (0: none) */
  char **bad_text;   /* per column: that cell */
} cli_table;

/* Prints the error ("vbi CMD: FILE:LINE: ...") and returns CLI_USAGE on
 * failure. */
int cli_table_read(const char *cmd, const char *path, cli_table *t);
void cli_table_free(cli_table *t);
/* Column by name or 1-based number, with all its cells numeric. */
int cli_table_column(const char *cmd, const cli_table *t, const char *sel, size_t *col);

#endif
