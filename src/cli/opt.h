/* Declarative options (git's parse-options is the model): every option of
 * a command is one entry of a table that carries its name, value kind,
 * range or choices, argument name, help text and the library field it
 * fills; the table ends with CLI_OPT_END.  Parsing, validation of kinds
 * and ranges, --help and the man page all come from the tables.
 *
 * A table describes a struct (the command's arguments): each entry holds
 * the offset of its destination, so tables are static and const, and
 * CLI_OPT_INCLUDE nests another table at the offset of a member (the model
 * options in every command that evaluates the model).
 *
 * Values are "--name value", "--name=value" or "-o FILE".  Numbers follow
 * the library's grammar (vbi/common.h).  An option given twice is refused,
 * unless its entry says .repeat (a callback that collects its values).
 * Ranges are checked here only for what the CLI alone knows (an output
 * size, a time after the crossing); fields of library structs are checked
 * by the library, whose messages name the field, and cli_map_fields turns
 * "bridge.L: ..." into "--L: ...". */
#ifndef VBI_CLI_OPT_H
#define VBI_CLI_OPT_H

#include <stddef.h>
#include <stdio.h>

#include "vbi/common.h"

typedef enum {
  CLI_OPT_END_ = 0,
  CLI_OPT_GROUP_,   /* a heading in help */
  CLI_OPT_INCLUDE_, /* another table, at offset off */
  CLI_OPT_DOUBLE_,  /* double */
  CLI_OPT_INT_,     /* int */
  CLI_OPT_STRING_,  /* const char * (the argv string) */
  CLI_OPT_ENUM_,    /* an int-sized enum named in a library table */
  CLI_OPT_FLAG_,    /* int set to 1 */
  CLI_OPT_LIST_,    /* cli_list: comma-separated doubles */
  CLI_OPT_CALLBACK_ /* parsed by the entry's own function */
} cli_kind;

/* Range flags. */
enum { CLI_R_MIN = 1, CLI_R_MAX = 2, CLI_R_MIN_OPEN = 4, CLI_R_MAX_OPEN = 8 };
/* Group flags. */
enum { CLI_G_SHARED = 1 }; /* printed once in the man page, under its own heading */

typedef struct cli_option {
  cli_kind kind;
  const char *name; /* without dashes; "o" is -o */
  size_t off;       /* destination in the argument struct */
  const char *arg;  /* argument name in help ("s", "FILE"); enums: the choices */
  const char *help;
  double min, max; /* range, for DOUBLE, INT and LIST items */
  unsigned range;
  const vbi_enum *(*choices)(void);       /* ENUM */
  const vbi_enum *(*more)(void);          /* ENUM: a second table after the first (value count + index), or NULL */
  const char *field;                      /* the library field it fills: messages naming it name the option */
  const char *def;                        /* the default as help shows it; NULL: from the initial value, "": none */
  void (*defgen)(char *buf, size_t size); /* or the default written from data */
  size_t seen;                            /* 1 + offset of an int set to 1 when given; 0: none */
  unsigned flags;                         /* GROUP: CLI_G_* */
  int repeat;                   /* CALLBACK: may be given more than once, parsed in order (else "given twice") */
  const struct cli_option *sub; /* INCLUDE */
  /* CALLBACK: parses value into dest; CLI_OK, or CLI_USAGE with the
   * reason in err (without the option's name). */
  int (*parse)(const char *value, void *dest, char *err, size_t size);
  /* Frees what was loaded into dest (a file a check read), or NULL;
   * cli_args_free calls it, so every path of every command that takes
   * the option releases it.  Must leave dest safe to release again. */
  void (*release)(void *dest);
} cli_option;

/* A list option's value; n == 0 when not given and without a default. */
typedef struct {
  double *v;
  size_t n;
  int owned; /* v was allocated by the parser */
} cli_list;

/* Destination offsets, checked against the member's type. */
#define CLI_OFF(T, m, type) (offsetof(T, m) + 0 * sizeof((type *)0 == &((T *)0)->m))
#define CLI_OFF_ENUM(T, m) (offsetof(T, m) + 0 * sizeof(char[sizeof(((T *)0)->m) == sizeof(int) ? 1 : -1]))
#define CLI_SEEN(T, m) (1 + CLI_OFF(T, m, int))

#define CLI_OPT_END \
  { .kind = CLI_OPT_END_ }
#define CLI_OPT_GROUP(text, ...) \
  { .kind = CLI_OPT_GROUP_, .help = text, __VA_ARGS__ }
#define CLI_OPT_INCLUDE(T, m, table) \
  { .kind = CLI_OPT_INCLUDE_, .off = offsetof(T, m), .sub = table }
/* Another table of the same struct. */
#define CLI_OPT_ALSO(table) \
  { .kind = CLI_OPT_INCLUDE_, .off = 0, .sub = table }
#define CLI_OPT_DOUBLE(T, m, nm, a, h, ...) \
  { .kind = CLI_OPT_DOUBLE_, .name = nm, .off = CLI_OFF(T, m, double), .arg = a, .help = h, __VA_ARGS__ }
#define CLI_OPT_INT(T, m, nm, a, h, ...) \
  { .kind = CLI_OPT_INT_, .name = nm, .off = CLI_OFF(T, m, int), .arg = a, .help = h, __VA_ARGS__ }
#define CLI_OPT_STRING(T, m, nm, a, h, ...) \
  { .kind = CLI_OPT_STRING_, .name = nm, .off = CLI_OFF(T, m, const char *), .arg = a, .help = h, __VA_ARGS__ }
#define CLI_OPT_ENUM(T, m, nm, table, h, ...) \
  { .kind = CLI_OPT_ENUM_, .name = nm, .off = CLI_OFF_ENUM(T, m), .choices = table, .help = h, __VA_ARGS__ }
#define CLI_OPT_FLAG(T, m, nm, h, ...) \
  { .kind = CLI_OPT_FLAG_, .name = nm, .off = CLI_OFF(T, m, int), .help = h, __VA_ARGS__ }
#define CLI_OPT_LIST(T, m, nm, a, h, ...) \
  { .kind = CLI_OPT_LIST_, .name = nm, .off = CLI_OFF(T, m, cli_list), .arg = a, .help = h, __VA_ARGS__ }

#define CLI_OPT_CALLBACK(T, m, type, nm, a, h, fn, ...) \
  { .kind = CLI_OPT_CALLBACK_, .name = nm, .off = CLI_OFF(T, m, type), .arg = a, .help = h, .parse = fn, __VA_ARGS__ }

/* Ranges (closed unless said). */
#define CLI_RANGE(lo, hi) .min = (lo), .max = (hi), .range = CLI_R_MIN | CLI_R_MAX
#define CLI_ABOVE(lo) .min = (lo), .range = CLI_R_MIN | CLI_R_MIN_OPEN
#define CLI_ATLEAST(lo) .min = (lo), .range = CLI_R_MIN

/* The options every command spells the same way, each defined once. */
#define CLI_OPT_OUTPUT(T, m) \
  CLI_OPT_STRING(T, m, "o", "FILE", "write to FILE (atomically) instead of standard output", .def = "")
/* A shared table, then -o, closing a command's table. */
#define CLI_OPT_WITH_OUTPUT(T, m, table, out) \
  CLI_OPT_INCLUDE(T, m, table), CLI_OPT_GROUP("Output"), CLI_OPT_OUTPUT(T, out), CLI_OPT_END

/* Results of cli_parse (and of the commands: exit statuses). */
enum { CLI_OK = 0, CLI_FAIL = 1, CLI_USAGE = 2, CLI_HELP = -1 };

/* One entry of a flattened table: the option and its offset from the base. */
typedef struct {
  const cli_option *o;
  size_t off;
  const cli_option *group; /* the heading it stands under, or NULL */
} cli_flat;

/* The options of a table with includes expanded, in order (GROUP entries
 * included); *n gets the count.  Returns a malloc'd array or NULL. */
cli_flat *cli_flatten(const cli_option *opts, size_t *n);

/* Parses argv[0..argc-1] into base.  CLI_OK; CLI_HELP when -h or --help
 * appears (anywhere: nothing is parsed then); CLI_USAGE with the reason in
 * err ("--dt: 'x' is not a number"). */
int cli_parse(const cli_option *opts, void *base, int argc, char **argv, char *err, size_t size);
/* Frees what cli_parse allocated in base (list values) and what the
 * options' release functions own. */
void cli_args_free(const cli_option *opts, void *base);

/* An ENUM option's choice i (from choices, then more) and their count. */
const char *cli_enum_choice(const cli_option *o, int i, const char **help);
int cli_enum_count(const cli_option *o);

/* "--name" for an option ("-o" for o). */
const char *cli_flag(const cli_option *o, char buf[64]);
/* The argument as help shows it: o->arg, or the enum's choices "a|b|c". */
const char *cli_argname(const cli_option *o, char *buf, size_t size);
/* The default of o in base as help shows it ("" for none). */
const char *cli_default(const cli_option *o, const void *base, size_t off, char *buf, size_t size);

/* Rewrites a library message "field[, field| and field]: text" with the
 * options that fill those fields ("--L: text"); fields no option fills
 * are dropped when another one is named, kept otherwise. */
void cli_map_fields(const cli_option *opts, const char *msg, char *out, size_t size);

/* Prints the options of a table as help: groups as headings, each option
 * with its argument, help and default, wrapped at 79 columns.  base holds
 * the defaults. */
void cli_help_options(FILE *f, const cli_option *opts, const void *base);

#endif
