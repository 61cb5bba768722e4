/* A table written twice: CSV for machines ('#' notes, one header line of
 * column names with units) and Markdown for people.  Cells never contain
 * commas; an empty cell means "not applicable". */
#ifndef VBI_CLI_DOC_H
#define VBI_CLI_DOC_H

#include <stddef.h>

typedef struct {
  char *name, *title, *header;
  char **notes, **rows;
  size_t nnotes, nrows;
  int oom;
} cli_doc;

void cli_doc_init(cli_doc *d, const char *name, const char *title, const char *header);
void cli_doc_note(cli_doc *d, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void cli_doc_row(cli_doc *d, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Writes DIR/NAME.csv and DIR/NAME.md; CLI_OK or CLI_FAIL (message printed). */
int cli_doc_write(const char *cmd, const cli_doc *d, const char *dir);
void cli_doc_free(cli_doc *d);

/* A number in a cell: printf format, or empty for NaN/inf. */
const char *cli_cell(char *buf, size_t size, const char *fmt, double v);

#endif
