/* vbi: command-line front end of libvbi.  One file per subcommand. */
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "commands.h"
#include "opts.h"
#include "vbi/common.h"

typedef struct {
  const char *name;
  int (*run)(int, char **);
  const char *summary;
} command;

static const command commands[] = {
    {"modes", cmd_modes, "roots, frequencies and damping of the bridge modes"},
    {"response", cmd_response, "exact vehicle and bridge time histories"},
    {"coupled", cmd_coupled, "the coupled equations integrated numerically (GSL odeiv2)"},
    {"decoupling", cmd_decoupling, "how far the decoupled solution is from the coupled one"},
    {"compare", cmd_compare, "check another solver's time history against the exact one"},
    {"terms", cmd_terms, "frequency content of the vehicle response, term by term"},
    {"spectrum", cmd_spectrum, "amplitude spectrum and PSD of a response or a file"},
    {"identify", cmd_identify, "bridge frequencies from a bridge or vehicle signal"},
    {"sweep", cmd_sweep, "parameter studies, one row per scenario, in parallel"},
    {"plot", cmd_plot, "PNG/SVG plots of responses, spectra and sweeps (gnuplot)"},
    {"tables", cmd_tables, "regenerate the paper's benchmark tables (CSV and Markdown)"},
};
#define NCOMMANDS (sizeof commands / sizeof commands[0])

static void usage(FILE *f) {
  fputs("Usage: vbi <command> [options]\n"
        "       vbi <command> --help\n"
        "       vbi --help | --version\n"
        "\n"
        "Exact solutions for a damped sprung mass crossing an Euler-Bernoulli beam\n"
        "(simply supported, fixed-fixed, fixed-simply supported or cantilever).\n"
        "\n"
        "Commands:\n",
        f);
  for (size_t i = 0; i < NCOMMANDS; i++) fprintf(f, "  %-10s %s\n", commands[i].name, commands[i].summary);
  fputs("\nOutput is CSV with '#' metadata lines, SI units.  Defaults reproduce the\n"
        "baseline of Shi & Uddin (see docs/).  Exit status: 0 ok, 1 failure, 2 bad usage.\n",
        f);
}

int main(int argc, char **argv) {
  gsl_set_error_handler_off(); /* the library checks every GSL status itself */
  if (argc < 2) {
    usage(stderr);
    return CLI_USAGE;
  }
  const char *c = argv[1];
  if (strcmp(c, "--help") == 0 || strcmp(c, "-h") == 0 || strcmp(c, "help") == 0) {
    usage(stdout);
    return CLI_OK;
  }
  if (strcmp(c, "--version") == 0) {
    printf("vbi %s\n", VBI_VERSION);
    return CLI_OK;
  }
  for (size_t i = 0; i < NCOMMANDS; i++)
    if (strcmp(c, commands[i].name) == 0) return commands[i].run(argc - 2, argv + 2);
  fprintf(stderr, "vbi: unknown command '%s' (see vbi --help)\n", c);
  return CLI_USAGE;
}
