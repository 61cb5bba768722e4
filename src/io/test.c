/* Tests of src/io: tables of every form the reader accepts, every refusal
 * with its line, column selection, and time series checks. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "harness.h"
#include "vbi/io.h"

static int parse(const char *text, vbi_table *t, vbi_io_error *e) {
  return vbi_io_table_parse(text, strlen(text), t, e);
}

static void accepted(const char *what, const char *text, size_t ncol, size_t nrow, int header, double last) {
  vbi_table t;
  vbi_io_error e;
  int st = parse(text, &t, &e);
  int ok = st == 0 && t.ncol == ncol && t.nrow == nrow && t.header == header &&
           (nrow == 0 || t.data[nrow * ncol - 1] == last || (isnan(last) && isnan(t.data[nrow * ncol - 1])));
  th_check(ok, "%s: read (status %d: %s; %zu x %zu)", what, st, e.msg, t.nrow, t.ncol);
  vbi_io_table_free(&t);
}

static void refused(const char *what, const char *text, size_t len, int status, size_t line, const char *msg) {
  vbi_table t;
  vbi_io_error e;
  int st = vbi_io_table_parse(text, len, &t, &e);
  th_check(st == status && e.line == line && strstr(e.msg, msg) && t.data == NULL && t.ncol == 0,
           "%s: refused at line %zu with '%s' (status %d, line %zu: %s)", what, line, msg, st, e.line, e.msg);
}

static void test_tables(void) {
  accepted("CSV with a header", "t,av\n0,1\n1,2\n", 2, 2, 1, 2);
  accepted("whitespace, no header", "0 1 2\n1\t2 3\n", 3, 2, 0, 3);
  accepted("comments and blank lines anywhere", "# c\n\nt,a\n# mid\n0,1\n\n1,5\n", 2, 2, 1, 5);
  accepted("CRLF line ends", "t,a\r\n0,1\r\n1,7\r\n", 2, 2, 1, 7);
  accepted("no final newline", "t,a\n0,1\n1,8", 2, 2, 1, 8);
  accepted("spaces around CSV cells", "t , a\n 0 , 1 \n1,  9\n", 2, 2, 1, 9);
  accepted("a BOM before the header", "\xef\xbb\xbft,a\n0,1\n", 2, 1, 1, 1);
  accepted("a BOM before a headerless first row",
           "\xef\xbb\xbf"
           "0,1\n1,3\n",
           2, 2, 0, 3);
  accepted("a text column", "t,a,note\n0,1,x\n1,2,y\n", 3, 2, 1, NAN);
  accepted("a header only", "t,a\n", 2, 0, 1, 0);
  accepted("exponents and signs", "t,a\n0,-1.5e-3\n1,2E+2\n", 2, 2, 1, 200);
  char big[4096] = "t,a\n";
  for (int i = 0; i < 200; i++) snprintf(big + strlen(big), sizeof big - strlen(big), "%d,%d\n", i, i * i);
  accepted("200 rows", big, 2, 200, 1, 199.0 * 199);

  refused("empty", "", 0, VBI_EFORMAT, 0, "no data");
  refused("only comments", "# x\n\n", 5, VBI_EFORMAT, 0, "no data");
  refused("a first row that mixes numbers and names", "0,nan\n1,2\n", 10, VBI_EFORMAT, 1, "'nan' is not a number");
  refused("a ragged row", "t,a\n0,1\n1,2,3\n", 14, VBI_EFORMAT, 3, "3 fields where the first line has 2");
  refused("a duplicated name", "t,a,a\n0,1,2\n", 12, VBI_EFORMAT, 1, "column name 'a' appears twice");
  /* the first repeat in line order, whichever name sorts first */
  refused("two repeated names", "t,b,a,b,a\n", 10, VBI_EFORMAT, 1, "column name 'b' appears twice");
  refused("a name three times", "z,a,a,a\n", 8, VBI_EFORMAT, 1, "column name 'a' appears twice");
  /* issue 29: the pairwise check of 100 000 names took 20 s (a sort now);
   * the repeat named is the last field, as before */
  enum { WIDE = 100000 };
  char *wide = malloc(WIDE * 8 + 16);
  if (wide) {
    size_t k = 0;
    for (int c = 0; c < WIDE - 1; c++) k += (size_t)sprintf(wide + k, "c%d,", c);
    k += (size_t)sprintf(wide + k, "c77\n");
    refused("a 100 000-column header with a repeat at its end", wide, k, VBI_EFORMAT, 1,
            "column name 'c77' appears twice");
    free(wide);
  }
  refused("a NUL byte", "t,a\n0,1\n\0\0\n", 12, VBI_EFORMAT, 3, "NUL byte");
  refused("a lone 0xEF",
          "\xef"
          "1,2\n",
          5, VBI_EFORMAT, 1, "byte-order mark");
  size_t n = VBI_IO_LINE_MAX * 3;
  char *huge = malloc(n);
  if (huge) {
    memset(huge, '1', n);
    refused("a line longer than the limit", huge, n, VBI_EFORMAT, 1, "longer than");
    free(huge);
  }
}

static void test_columns(void) {
  vbi_table t;
  vbi_io_error e;
  parse("t,av,note\n0,1,x\n1,2,y\n2,3,z\n", &t, &e);
  size_t c = 99;
  th_check(vbi_io_table_column(&t, "av", &c, &e) == 0 && c == 1, "a column by name");
  th_check(vbi_io_table_column(&t, "1", &c, &e) == 0 && c == 0, "a column by number");
  th_check(vbi_io_table_column(&t, "zz", &c, &e) == VBI_ENOTFOUND && strstr(e.msg, "no column 'zz'"),
           "a missing column");
  th_check(vbi_io_table_column(&t, "note", &c, &e) == VBI_EFORMAT && e.line == 2 &&
               strstr(e.msg, "'x' is not a number"),
           "a text column, used: refused at its first line (%zu: %s)", e.line, e.msg);
  th_check(vbi_io_table_column(&t, "4", &c, &e) == VBI_ENOTFOUND, "a number past the last column");
  vbi_io_table_free(&t);
  th_check(t.names == NULL && t.ncol == 0, "freed");

  /* optional values: empty cells read NaN, words are still refused */
  parse("# a comment\n\nd,m,w\n0,,x\n1,5,\n2,,y\n", &t, &e);
  th_check(t.header_line == 3 && t.line[0] == 4, "the header's line is kept (%zu)", t.header_line);
  th_check(vbi_io_table_column_optional(&t, "m", &c, &e) == 0 && c == 1 && isnan(t.data[1]) && t.data[4] == 5,
           "an optional column: empty cells are NaN (%s)", e.msg);
  th_check(vbi_io_table_column(&t, "m", &c, &e) == VBI_EFORMAT && e.line == 4, "... which a plain column refuses");
  th_check(vbi_io_table_column_optional(&t, "w", &c, &e) == VBI_EFORMAT && e.line == 4 && strstr(e.msg, "'x' is not"),
           "a word in an optional column: refused at its line (%zu: %s)", e.line, e.msg);
  th_check(vbi_io_table_column_optional(&t, "zz", &c, &e) == VBI_ENOTFOUND, "an optional column that is missing");
  vbi_io_table_free(&t);
  parse("0,1\n", &t, &e);
  th_check(t.header_line == 0, "no header: header_line 0");
  vbi_io_table_free(&t);
}

static void test_series(void) {
  char path[4200];
  th_scratch(path, sizeof path, "io-test.csv");
  FILE *f = fopen(path, "w");
  fputs("t,a\n", f);
  for (int i = 0; i < 20; i++) fprintf(f, "%.17g,%d\n", i * 0.1, i);
  fclose(f);
  vbi_io_series s;
  vbi_io_error e;
  double dt = 0;
  th_check(vbi_io_series_read(path, "t", "a", 16, 1, &s, &e) == 0 && s.n == 20 && s.x[19] == 19 && s.line[0] == 2 &&
               strcmp(s.column, "a") == 0,
           "a series (%s)", e.msg);
  th_check(vbi_io_series_uniform(&s, &dt) == 1 && fabs(dt - 0.1) < 1e-15, "uniform, step 0.1");
  s.t[7] += 0.01;
  th_check(vbi_io_series_uniform(&s, &dt) == 0, "a step off by 10 %%: not uniform");
  vbi_io_series_free(&s);
  th_check(vbi_io_series_read(path, "t", "a", 21, 1, &s, &e) == VBI_EFORMAT && strstr(e.msg, "20 samples, at least 21"),
           "too few samples");
  f = fopen(path, "w");
  fputs("t,a\n0,1\n1,1\n2,1\n1.5,1\n", f);
  fclose(f);
  th_check(vbi_io_series_read(path, "t", "a", 2, 0, &s, &e) == VBI_EFORMAT && e.line == 5 &&
               strstr(e.msg, "time does not increase"),
           "time going back: refused at its line");
  f = fopen(path, "w");
  fputs("t,a\n0,1\n1,1\n2.5,1\n3,1\n", f);
  fclose(f);
  th_check(vbi_io_series_read(path, "t", "a", 2, 1, &s, &e) == VBI_EFORMAT && e.line == 4 &&
               strstr(e.msg, "non-uniform"),
           "a non-uniform step where uniform is wanted");
  th_check(vbi_io_series_read(path, "t", "a", 2, 0, &s, &e) == 0 && s.n == 4, "... accepted where it is not");
  vbi_io_series_free(&s);
  unlink(path);
  th_check(vbi_io_series_read(path, "t", "a", 2, 0, &s, &e) == VBI_EIO && strstr(e.msg, "No such file"),
           "a missing file: EIO");
}

int main(void) {
  test_tables();
  test_columns();
  test_series();
  return th_summary("io");
}
