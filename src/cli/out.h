/* Output to stdout or, with -o FILE, atomically to a file: written to a
 * temporary file in the same folder and renamed over FILE only on success,
 * so no half-written file is ever left behind. */
#ifndef VBI_CLI_OUT_H
#define VBI_CLI_OUT_H

#include <stdio.h>

typedef struct {
  FILE *f;
  char *path; /* NULL for stdout */
  char *tmp;
} cli_out;

/* Returns CLI_OK or prints the error and returns CLI_FAIL. */
int cli_out_open(const char *cmd, const char *path, cli_out *o);
/* ok != 0: flush and rename into place; else discard.  Returns CLI_OK or
 * CLI_FAIL (after printing the error). */
int cli_out_close(const char *cmd, cli_out *o, int ok);

/* Gives a file made by mkstemp the permissions of a normal new file. */
void cli_out_permissions(int fd);

#endif
