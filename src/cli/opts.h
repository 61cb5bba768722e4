/* Command-line option parsing shared by the vbi subcommands.
 *
 * Options are "--name value" or "--name=value" (and "-o FILE").  Every
 * error is one line on stderr, "vbi CMD: --name: reason", and the command
 * exits with status 2 before writing anything on stdout. */
#ifndef VBI_CLI_OPTS_H
#define VBI_CLI_OPTS_H

#include <stddef.h>

typedef enum { CLI_DOUBLE, CLI_INT, CLI_STRING, CLI_FLAG } cli_kind;

typedef struct {
  const char *name; /* without the leading dashes; "o" is also "-o" */
  cli_kind kind;
  void *dest;       /* double*, int*, const char**, int* */
  int *seen;        /* set to 1 when given; may be NULL */
} cli_opt;

/* Exit statuses of the CLI. */
enum { CLI_OK = 0, CLI_FAIL = 1, CLI_USAGE = 2, CLI_HELP = -1 };

/* Parses argv[0..argc-1] (the words after the command name).  Returns CLI_OK,
 * CLI_HELP when --help/-h was given (the caller prints help), or CLI_USAGE
 * after printing the error. */
int cli_parse(const char *cmd, int argc, char **argv, const cli_opt *opts,
              size_t nopts);

/* Prints "vbi CMD: message" on stderr; returns CLI_USAGE. */
int cli_error(const char *cmd, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Strict number parsing: the whole string, finite.  0 on success. */
int cli_strtod(const char *s, double *out);
int cli_strtoi(const char *s, int *out);

/* Parses a comma-separated list of finite numbers into a malloc'd array. */
int cli_parse_list(const char *s, double **out, size_t *n);

#endif
