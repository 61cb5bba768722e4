/* libFuzzer target: the table reader (CSV or whitespace, header or not)
 * and the number grammar.  Any bytes must be read or refused with a line,
 * never crash, leak or hang. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vbi/io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  vbi_table t;
  vbi_io_error e;
  if (vbi_io_table_parse((const char *)data, size, &t, &e) == VBI_SUCCESS) {
    for (size_t c = 0; c < t.ncol; c++) {
      size_t col;
      vbi_io_table_column(&t, t.names[c], &col, &e);
      vbi_io_table_column_optional(&t, t.names[c], &col, &e);
      char num[24];
      snprintf(num, sizeof num, "%zu", c + 1);
      vbi_io_table_column(&t, num, &col, &e);
    }
    vbi_io_table_free(&t);
  } else if (e.msg[0] == '\0') {
    abort(); /* every refusal says why */
  }
  /* the first line as a number */
  char buf[256];
  size_t n = size < sizeof buf - 1 ? size : sizeof buf - 1;
  memcpy(buf, data, n);
  buf[n] = '\0';
  double d;
  int i;
  vbi_parse_double(buf, &d);
  vbi_parse_int(buf, &i);
  return 0;
}
