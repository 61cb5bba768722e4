/* libFuzzer target: the option parser and the checks of every command.
 * The input is a command line, words separated by newlines: the first
 * word names the command (or "plot response" etc. as two words), the rest
 * are its arguments.  Parsing and checking must never crash, leak or hang;
 * nothing is run. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../../src/cli/cmd.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size > 4096) return 0;
  char *text = malloc(size + 1);
  if (!text) return 0;
  memcpy(text, data, size);
  text[size] = '\0';
  char *argv[64];
  int argc = 0;
  for (char *p = text; argc < 64;) {
    argv[argc++] = p;
    char *nl = memchr(p, '\n', (size_t)(text + size - p));
    if (!nl) break;
    *nl = '\0';
    p = nl + 1;
  }
  const cli_command *c = argc ? cli_command_find(cli_commands, argv[0], 0) : NULL;
  int skip = 1;
  if (c && c->sub) {
    c = argc > 1 ? cli_command_find(c->sub, argv[1], strlen(c->name) + 1) : NULL;
    skip = 2;
  }
  if (c) cli_command_check_only(c, argc - skip, argv + skip);
  free(text);
  return 0;
}
