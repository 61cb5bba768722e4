/* Texts of the shared options that come from library data. */
#include <stdio.h>

#include "options.h"

void cli_paper_sensors(char *buf, size_t size) {
  size_t k = (size_t)snprintf(buf, size, "the paper's:");
  const vbi_enum *e = vbi_bc_enum();
  for (int i = 0; i < e->count && k < size; i++)
    k += (size_t)snprintf(buf + k, size - k, "%s %s %g", i ? "," : "", e->items[i].name, vbi_paper_sensor((vbi_bc)i));
}
