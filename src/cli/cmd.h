/* The commands of vbi, as data: each is a name, its help text and option
 * table, an argument struct with its defaults, a check and a run.  main.c
 * dispatches; --help and the man page are generated from the same
 * entries (help.c, man.c). */
#ifndef VBI_CLI_CMD_H
#define VBI_CLI_CMD_H

#include <stddef.h>
#include <stdarg.h>
#include <stdio.h>

#include "opt.h"
#include "print.h"

typedef struct cli_command cli_command;
struct cli_command {
  const char *name;        /* "modes"; a subcommand: "plot response" */
  const char *summary;     /* one line for vbi --help */
  const char *usage;       /* what follows "vbi NAME " in the usage line */
  const char *description; /* paragraphs separated by blank lines; lines
                              starting with two spaces are kept as they are */
  void (*more)(FILE *f);   /* generated text after the description (lists
                              from library tables), or NULL */
  const cli_option *options;
  size_t args_size;
  void (*init)(void *args); /* the defaults */
  /* What the table cannot check (library validation, rules between
   * options): CLI_OK, or the status after printing one line. */
  int (*check)(const cli_command *c, void *args);
  int (*run)(const cli_command *c, void *args);
  void (*cleanup)(void *args);   /* frees what check or run left in args, or NULL */
  const cli_command *const *sub; /* subcommands, NULL-terminated (vbi plot) */
};

/* A command's name, usage and summary in one line. */
#define CLI_ABOUT(nm, use, sum) .name = nm, .usage = use, .summary = sum

/* The handlers of a command in one line: its table, argument struct and
 * functions. */
#define CLI_HANDLERS(T, opts, init_fn, check_fn, run_fn) \
  .options = opts, .args_size = sizeof(T), .init = init_fn, .check = check_fn, .run = run_fn

/* Every command, in the order --help lists them (NULL-terminated). */
extern const cli_command *const cli_commands[];
/* The command of list named name once its first skip characters are
 * dropped (a subcommand "plot response" is found as "response" with
 * skip 5), or NULL. */
const cli_command *cli_command_find(const cli_command *const *list, const char *name, size_t skip);

/* Parses argv for c and runs it: the exit status. */
int cli_command_main(const cli_command *c, int argc, char **argv);
/* Parses and checks argv for c without running it (the fuzz target). */
int cli_command_check_only(const cli_command *c, int argc, char **argv);
/* The help of c: usage, description, options with their defaults. */
void cli_command_help(FILE *f, const cli_command *c);
/* The manual page (roff) of every command. */
void cli_man(FILE *f);

/* One line on stderr, "vbi CMD: message", control characters escaped
 * (a value with a newline cannot forge another line).  cli_error returns
 * CLI_USAGE, cli_fail CLI_FAIL. */
int cli_error(const char *cmd, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

int cli_fail(const char *cmd, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* The same line, "vbi CMD: note: message", for what a user must know of a
 * run that goes on (the run's status is not changed). */
void cli_note(const char *cmd, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* A library message naming fields ("bridge.L: ..."), printed with the
 * options of c that fill them; CLI_USAGE. */
int cli_why(const cli_command *c, const char *msg);
/* A library failure status, with what was being done: CLI_FAIL (out of
 * memory, a step limit, no convergence) or CLI_USAGE (data not finite,
 * a result out of range for these parameters). */
int cli_status(const char *cmd, int status, const char *what);

/* The values of a library enum with their descriptions, one per line. */
void cli_enum_list(FILE *f, const vbi_enum *e);

/* Escapes control characters of s into out ("\n" -> "\\n"). */
void cli_escape(const char *s, char *out, size_t size);

#endif
