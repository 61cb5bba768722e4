/* Tests of src/common: status and enum tables, sample counts against a
 * direct count of k dt, the number grammar's edge cases, the shortest
 * round-trip form against glibc's printf and strtod. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "vbi/common.h"

static void test_tables(void) {
  th_check(strcmp(vbi_strerror(VBI_ENOTFINITE), "data not finite") == 0 &&
               strcmp(vbi_status_name(VBI_EMAXITER), "EMAXITER") == 0 &&
               strcmp(vbi_strerror(12345), "unknown error") == 0 && strcmp(vbi_status_name(-1), "?") == 0,
           "status names and texts from one table");
  int distinct = 1;
  for (int a = 0; a <= VBI_EMAXITER; a++)
    for (int b = a + 1; b <= VBI_EMAXITER; b++) distinct &= strcmp(vbi_strerror(a), vbi_strerror(b)) != 0;
  th_check(distinct, "every status has its own text");
  const vbi_enum *e = vbi_bc_enum();
  th_check(e && e->count == VBI_BC_COUNT && VBI_BC_COUNT == 4, "bc table: 4 supports");
  for (int i = 0; i < e->count; i++) {
    vbi_bc bc;
    th_check(vbi_bc_parse(e->items[i].name, &bc) == 0 && (int)bc == i && strcmp(vbi_bc_name(bc), e->items[i].name) == 0,
             "bc %s parses back", e->items[i].name);
  }
  vbi_bc bc = VBI_BC_FF;
  th_check(vbi_bc_parse("FF", &bc) == VBI_EINVAL && bc == VBI_BC_FF, "names are exact (FF refused, output untouched)");
  th_check(strcmp(vbi_bc_name((vbi_bc)7), "?") == 0 && strcmp(vbi_bc_describe((vbi_bc)-1), "?") == 0 &&
               vbi_enum_name(e, 4) == NULL,
           "out-of-table values have no name");
  /* the string parsed back into the three numbers, and the hex from them */
  unsigned maj = 99, min = 99, pat = 99;
  char tail = 0;
  int got = sscanf(vbi_version(), "%u.%u.%u%c", &maj, &min, &pat, &tail);
  th_check(got == 3 && maj == VBI_VERSION_MAJOR && min == VBI_VERSION_MINOR && pat == VBI_VERSION_PATCH,
           "version: vbi_version() \"%s\" is MAJOR.MINOR.PATCH", vbi_version());
  th_check((unsigned)VBI_VERSION_HEX == (maj << 16 | min << 8 | pat),
           "version: VBI_VERSION_HEX 0x%06x matches the string", (unsigned)VBI_VERSION_HEX);
}

/* Sample counts against counting k dt < T (or <= T) one by one. */
static void test_sample_count(void) {
  static const double dts[] = {1e-3, 0.1, 0.3, 1.0 / 3.0, 7e-4, 0.001 * 3};
  static const double Ts[] = {0, 1e-9, 0.3, 0.9, 1, 3.4093959731543624, 2.9999999999999996, 0.30000000000000004};
  int bad = 0;
  for (size_t i = 0; i < sizeof dts / sizeof dts[0]; i++)
    for (size_t j = 0; j < sizeof Ts / sizeof Ts[0]; j++)
      for (int rule = 0; rule < 2; rule++) {
        size_t n, direct = 0;
        while (rule ? (double)direct * dts[i] <= Ts[j] : (double)direct * dts[i] < Ts[j]) direct++;
        if (direct == 0) direct = 1;
        if (vbi_sample_count(Ts[j], dts[i], (vbi_sample_rule)rule, &n) || n != direct) {
          bad++;
          printf("      T %.17g dt %.17g rule %d: %zu vs %zu\n", Ts[j], dts[i], rule, n, direct);
        }
      }
  th_check(bad == 0, "sample counts equal a direct count of k dt (%d wrong)", bad);
  size_t n;
  th_check(vbi_sample_count(1, 0, VBI_SAMPLES_BEFORE, &n) == VBI_EINVAL &&
               vbi_sample_count(1, 1e-310, VBI_SAMPLES_BEFORE, &n) == VBI_EINVAL &&
               vbi_sample_count(-1, 1, VBI_SAMPLES_BEFORE, &n) == VBI_EINVAL &&
               vbi_sample_count(INFINITY, 1, VBI_SAMPLES_BEFORE, &n) == VBI_EINVAL &&
               vbi_sample_count(1, 1, (vbi_sample_rule)5, &n) == VBI_EINVAL,
           "bad spans, steps and rules refused");
  th_check(vbi_sample_count(1e300, 1e-3, VBI_SAMPLES_BEFORE, &n) == VBI_ENOMEM, "a count past VBI_SAMPLES_MAX: ENOMEM");
  th_check(vbi_sample_count(3.4094, 1e-3, VBI_SAMPLES_BEFORE, &n) == 0 && n == 3410, "the paper's record: 3410");
}

static void test_numbers(void) {
  static const struct {
    const char *s;
    int st;
    double v;
  } c[] = {
      {"0", 0, 0},
      {"-0", 0, 0},
      {"1", 0, 1},
      {"1.5e3", 0, 1500},
      {"1.5E+3", 0, 1500},
      {"2.5e-3", 0, 2.5e-3},
      {".5", 0, 0.5},
      {"5.", 0, 5},
      {"-.5e-1", 0, -0.05},
      {"00012", 0, 12},
      {"1e308", 0, 1e308},
      {"2.2250738585072014e-308", 0, DBL_MIN},
      {"0e-999", 0, 0},
      {"", VBI_EFORMAT, 0},
      {" 1", VBI_EFORMAT, 0},
      {"1 ", VBI_EFORMAT, 0},
      {"+1", VBI_EFORMAT, 0},
      {"0x10", VBI_EFORMAT, 0},
      {"inf", VBI_EFORMAT, 0},
      {"-nan", VBI_EFORMAT, 0},
      {"1e", VBI_EFORMAT, 0},
      {"1e+", VBI_EFORMAT, 0},
      {"e5", VBI_EFORMAT, 0},
      {"1.2.3", VBI_EFORMAT, 0},
      {"1,5", VBI_EFORMAT, 0},
      {"--1", VBI_EFORMAT, 0},
      {"1e400", VBI_ERANGE, 0},
      {"-1e400", VBI_ERANGE, 0},
      {"1e-400", VBI_ERANGE, 0},
      {"4e-320", VBI_ERANGE, 0},
      {"2.2250738585072e-308", VBI_ERANGE, 0},
  };
  int bad = 0;
  for (size_t i = 0; i < sizeof c / sizeof c[0]; i++) {
    double v = -123;
    int st = vbi_parse_double(c[i].s, &v);
    if (st != c[i].st || (st == 0 && v != c[i].v) || (st != 0 && v != -123)) {
      bad++;
      printf("      '%s': status %d value %.17g\n", c[i].s, st, v);
    }
  }
  th_check(bad == 0, "the number grammar on %zu cases (%d wrong)", sizeof c / sizeof c[0], bad);
  char b[48];
  static const double rt[] = {0.1, 1.0 / 3.0, 5e-324, 1.7976931348623157e308, 123456789.0, -2.5e-5};
  int badr = 0;
  for (size_t i = 0; i < sizeof rt / sizeof rt[0]; i++) {
    vbi_format_shortest(rt[i], b, sizeof b);
    double back = 0;
    sscanf(b, "%lf", &back);
    badr += back != rt[i];
  }
  th_check(badr == 0, "shortest forms read back exactly");
}

/* Significant digits of a decimal: those of its mantissa, leading and
 * trailing zeros of the digit string aside. */
static int digits_of(const char *s) {
  char d[40];
  int n = 0;
  for (const char *p = s; *p && *p != 'e'; p++)
    if (*p >= '0' && *p <= '9' && n < 39) d[n++] = *p;
  int a = 0;
  while (a < n && d[a] == '0') a++;
  while (n > a && d[n - 1] == '0') n--;
  return n > a ? n - a : 1;
}

/* The layout a shortest form b must have, from its own digits and decimal
 * exponent (what it reads back to is checked apart): plain from 1e-4 up
 * to 1e17, else d.ddd with a signed exponent and no leading zeros, as %g
 * lays digits out. */
static int layout_ok(const char *b) {
  const char *p = b;
  int neg = *p == '-';
  p += neg;
  char d[40];
  int nd = 0, point = -1, E = 0;
  for (; *p && *p != 'e'; p++) {
    if (*p == '.') point = nd;
    else if (*p >= '0' && *p <= '9' && nd < 39) d[nd++] = *p;
    else return 0;
  }
  if (*p == 'e') E = atoi(p + 1);
  if (point < 0) point = nd;
  int lead = 0; /* the digits without their leading and trailing zeros, and the exponent of the first */
  while (lead < nd - 1 && d[lead] == '0') lead++;
  int e10 = E + point - lead - 1;
  while (nd > lead + 1 && d[nd - 1] == '0') nd--;
  d[nd] = '\0';
  const char *g = d + lead;
  int ng = nd - lead;
  if (ng == 1 && g[0] == '0') e10 = 0; /* zero */
  char want[64];
  if (e10 < -4 || e10 >= 17)
    snprintf(want, sizeof want, "%s%c%s%se%c%d", neg ? "-" : "", g[0], ng > 1 ? "." : "", g + 1, e10 < 0 ? '-' : '+',
             e10 < 0 ? -e10 : e10);
  else if (e10 < 0) snprintf(want, sizeof want, "%s0.%.*s%s", neg ? "-" : "", -e10 - 1, "0000", g);
  else if (e10 + 1 >= ng) snprintf(want, sizeof want, "%s%s%.*s", neg ? "-" : "", g, e10 + 1 - ng, "0000000000000000");
  else snprintf(want, sizeof want, "%s%.*s.%s", neg ? "-" : "", e10 + 1, g, g + e10 + 1);
  return !strcmp(b, want);
}

/* vbi_format_shortest (std::to_chars) against glibc's printf and
 * strtod: every form reads back to the same bits, no form with one digit
 * fewer (%.*e, correctly rounded by glibc) does, and it is laid out as %g
 * lays digits out.  (Its digits are not always glibc's correctly rounded
 * ones: at a power of two the interval that reads back is lopsided, and a
 * shorter decimal inside it that is not the nearest is still the shortest:
 * 2^-24 is 5.960464477539063e-8, where %.16g's nearest does not read back.) */
static void shortest_case(double x, int *bad_back, int *bad_short, int *bad_len) {
  char b[48], f[48];
  if (vbi_format_shortest(x, b, sizeof b)) {
    (*bad_back)++;
    return;
  }
  double back = strtod(b, NULL);
  if (memcmp(&back, &x, sizeof x)) {
    if (!*bad_back) printf("      %.17g printed %s, read back %.17g\n", x, b, back);
    (*bad_back)++;
  }
  int n = digits_of(b);
  if (n > 1) {
    snprintf(f, sizeof f, "%.*e", n - 2, x);
    double y = strtod(f, NULL);
    if (!memcmp(&y, &x, sizeof x)) {
      if (!*bad_short) printf("      %s: %s has fewer digits and reads back too\n", b, f);
      (*bad_short)++;
    }
  }
  snprintf(f, sizeof f, "%.17g", x);
  if (strlen(b) > strlen(f) || !layout_ok(b)) {
    if (!*bad_len) printf("      %.17g printed %s: longer than %%.17g, or not laid out as %%g\n", x, b);
    (*bad_len)++;
  }
}

static void test_shortest(void) {
  static const double edge[] = {0.0,
                                0.1,
                                0.2,
                                0.3,
                                1.0 / 3.0,
                                2.0 / 3.0,
                                1e-4,
                                9.999999999999999e-5,
                                1e-5,
                                1e16,
                                1e17,
                                123456789012345678.0,
                                5e-324,
                                -5e-324,
                                2.2250738585072009e-308,
                                2.2250738585072014e-308,
                                1.7976931348623157e308,
                                -1.7976931348623157e308,
                                9007199254740993.0,
                                0.30000000000000004,
                                1877.9,
                                8.94,
                                4.35,
                                100,
                                1e300,
                                1e-300,
                                3.0517578125e-05,
                                0x1p-24,
                                0x1p-44,
                                0x1p+89,
                                0x1p-1017,
                                0x1p+60,
                                0x1p-1074,
                                0x1p+1023};
  int bb = 0, bs = 0, bl = 0;
  for (size_t i = 0; i < sizeof edge / sizeof edge[0]; i++) {
    shortest_case(edge[i], &bb, &bs, &bl);
    shortest_case(-edge[i], &bb, &bs, &bl);
  }
  /* random bits over every exponent, and random short decimals */
  uint64_t z = 0x2545F4914F6CDD1DULL;
  for (int i = 0; i < 150000; i++) {
    z ^= z << 13, z ^= z >> 7, z ^= z << 17; /* xorshift64 */
    double x;
    memcpy(&x, &z, sizeof x);
    if (!isfinite(x)) continue;
    shortest_case(x, &bb, &bs, &bl);
    shortest_case((double)(z % 1000000) / 1000.0, &bb, &bs, &bl);
  }
  th_check(bb == 0, "shortest: every form reads back to the same bits, -0 and subnormals too (%d did not)", bb);
  th_check(bs == 0, "shortest: no form one digit shorter reads back (%d did)", bs);
  th_check(bl == 0, "shortest: laid out as %%g lays digits out, never longer than %%.17g (%d were not)", bl);
  char b[48];
  th_check(!vbi_format_shortest(-0.0, b, sizeof b) && !strcmp(b, "-0") && !vbi_format_shortest(0.1, b, sizeof b) &&
               !strcmp(b, "0.1") && !vbi_format_shortest(1e-5, b, sizeof b) && !strcmp(b, "1e-5") &&
               !vbi_format_shortest(1e17, b, sizeof b) && !strcmp(b, "1e+17") &&
               !vbi_format_shortest(1e16, b, sizeof b) && !strcmp(b, "10000000000000000") &&
               !vbi_format_shortest(-INFINITY, b, sizeof b) && !strcmp(b, "-inf") &&
               !vbi_format_shortest(NAN, b, sizeof b) && !strcmp(b, "nan"),
           "shortest: -0, 0.1, 1e-5, 1e+17, 1e16, -inf and nan as %%g would write them");
  th_check(vbi_format_shortest(0.1, b, 31) == VBI_EINVAL && vbi_format_shortest(0.1, NULL, 64) == VBI_EINVAL,
           "shortest: a buffer under 32 bytes is refused");
}

int main(void) {
  test_tables();
  test_sample_count();
  test_numbers();
  test_shortest();
  return th_summary("common");
}
