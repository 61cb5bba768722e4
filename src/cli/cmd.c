/* Running a command from its table, its help, and the one-line error
 * funnel every failure goes through. */
#include "cmd.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "vbi/analytic.h"
#include "vbi/study.h"

void cli_escape(const char *s, char *out, size_t size) {
  static const char hex[] = "0123456789abcdef";
  size_t k = 0;
  for (; *s && k + 5 < size; s++) {
    unsigned char c = (unsigned char)*s;
    if (c >= 32 && c != 127) {
      out[k++] = (char)c;
    } else if (c == '\n' || c == '\t' || c == '\r') {
      out[k++] = '\\';
      out[k++] = c == '\n' ? 'n' : (c == '\t' ? 't' : 'r');
    } else {
      out[k++] = '\\';
      out[k++] = 'x';
      out[k++] = hex[c >> 4];
      out[k++] = hex[c & 15];
    }
  }
  if (*s && size > 4) { /* cut: say so */
    if (k + 4 > size) k = size - 4;
    memcpy(out + k, "...", 3);
    k += 3;
  }
  out[k < size ? k : size - 1] = '\0';
}

static void line(const char *cmd, const char *fmt, va_list ap) {
  char msg[1200], esc[1200];
  cli_vsnprintf(msg, sizeof msg, fmt, ap);
  cli_escape(msg, esc, sizeof esc);
  cli_fprintf(stderr, "vbi%s%s: %s\n", *cmd ? " " : "", cmd, esc);
}

int cli_error(const char *cmd, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  line(cmd, fmt, ap);
  va_end(ap);
  return CLI_USAGE;
}

int cli_fail(const char *cmd, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  line(cmd, fmt, ap);
  va_end(ap);
  return CLI_FAIL;
}

void cli_note(const char *cmd, const char *fmt, ...) {
  char msg[1100];
  va_list ap;
  va_start(ap, fmt);
  cli_vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  cli_fail(cmd, "note: %s", msg);
}

int cli_why(const cli_command *c, const char *msg) {
  char out[1000];
  cli_map_fields(c->options, msg, out, sizeof out);
  return cli_error(c->name, "%s", out);
}

int cli_status(const char *cmd, int st, const char *what) {
  switch (st) {
  case VBI_ENOTFINITE: return cli_error(cmd, "%s: the signal holds values that are not finite", what);
  case VBI_ERANGE: return cli_error(cmd, "%s: the result is out of the double range for these parameters", what);
  case VBI_EINVAL: return cli_error(cmd, "%s: invalid input (%s)", what, vbi_strerror(st));
  case VBI_ENOMEM: /* the library's caps are what a user meets first: say them and what sets them */
    return cli_fail(cmd,
                    "%s: out of memory, or past vbi's caps (a model's terms %zu MiB: --axles, --modes; a run's record "
                    "%zu MiB: --dt and the record's length)",
                    what, VBI_ANALYTIC_MAX_BYTES >> 20, VBI_STUDY_MAX_BYTES_DEFAULT >> 20);
  default: return cli_fail(cmd, "%s: %s", what, vbi_strerror(st));
  }
}

void cli_enum_list(FILE *f, const vbi_enum *e) {
  for (int i = 0; i < e->count; i++) cli_fprintf(f, "  %-16s %s\n", e->items[i].name, e->items[i].help);
}

/* Paragraphs of a description, as help shows them. */
static void paragraphs(FILE *f, const char *text) {
  fputs(text, f);
  if (*text && text[strlen(text) - 1] != '\n') fputc('\n', f);
}

void cli_command_help(FILE *f, const cli_command *c) {
  cli_fprintf(f, "Usage: vbi %s %s\n\n", c->name, c->usage);
  if (c->description) {
    paragraphs(f, c->description);
    if (c->more) c->more(f);
    fputc('\n', f);
  }
  if (c->sub) {
    fputs("Subcommands (vbi ", f);
    cli_fprintf(f, "%s SUBCOMMAND --help for their options):\n", c->name);
    for (const cli_command *const *s = c->sub; *s; s++)
      cli_fprintf(f, "  %-10s %s\n", strrchr((*s)->name, ' ') + 1, (*s)->summary);
    return;
  }
  void *args = calloc(1, c->args_size ? c->args_size : 1);
  if (!args) return;
  if (c->init) c->init(args);
  cli_help_options(f, c->options, args);
  cli_args_free(c->options, args);
  free(args);
}

static int main_of(const cli_command *c, int argc, char **argv, int run);

int cli_command_main(const cli_command *c, int argc, char **argv) { return main_of(c, argc, argv, 1); }
int cli_command_check_only(const cli_command *c, int argc, char **argv) { return main_of(c, argc, argv, 0); }

static int main_of(const cli_command *c, int argc, char **argv, int run) {
  void *args = calloc(1, c->args_size ? c->args_size : 1);
  if (!args) return cli_fail(c->name, "out of memory");
  if (c->init) c->init(args);
  char err[1000];
  int rc = cli_parse(c->options, args, argc, argv, err, sizeof err);
  if (rc == CLI_HELP) {
    if (run) cli_command_help(stdout, c);
    rc = fflush(stdout) ? cli_fail(c->name, "error writing standard output") : CLI_OK;
  } else if (rc == CLI_FAIL) {
    rc = cli_fail(c->name, "%s", err);
  } else if (rc) {
    int hint = strncmp(err, "unknown", 7) == 0 || strncmp(err, "unexpected", 10) == 0;
    rc = hint ? cli_error(c->name, "%s (see vbi %s --help)", err, c->name) : cli_error(c->name, "%s", err);
  } else if (!(c->check && (rc = c->check(c, args))) && run) {
    rc = c->run(c, args);
  }
  if (c->cleanup) c->cleanup(args);
  cli_args_free(c->options, args);
  free(args);
  return rc;
}
