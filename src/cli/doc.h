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
/* Writes DIR/NAME.csv and DIR/NAME.md of every document, all or none:
 * each to a temporary file first, renamed into place when every one is
 * written.  CLI_OK or CLI_FAIL (message printed). */
int cli_docs_write(const char *cmd, const cli_doc *docs, size_t n, const char *dir);
void cli_doc_free(cli_doc *d);

/* A number in a cell: printf format, or empty for NaN/inf. */
const char *cli_cell(char *buf, size_t size, const char *fmt, double v);
/* %.17g of v, or empty when v is not finite (a CSV cell). */
const char *cli_num(char *buf, size_t size, double v);

#endif
