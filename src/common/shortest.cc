// The shortest decimal that reads back as the same double: the digits are
// the C++ standard library's std::to_chars (libstdc++'s is Ulf Adams's Ryu,
// exact for every double); this shim only lays them out as %.17g would.
// A C shim: the toolkit is C.
#include <charconv>
#include <cmath>
#include <cstring>

#include "internal.h"

extern "C" int vbi__shortest(double x, char *buf, size_t size) {
  if (!buf || size < VBI__SHORTEST_MAX) return -1;
  if (std::isnan(x) || std::isinf(x)) { /* printf's spellings, NaN's sign aside */
    std::strcpy(buf, std::isnan(x) ? "nan" : x < 0 ? "-inf" : "inf");
    return 0;
  }
  // [-]d[.ddd]e(+|-)dd[d]: the shortest digits and their exponent
  char sci[40];
  std::to_chars_result r = std::to_chars(sci, sci + sizeof sci, x, std::chars_format::scientific);
  if (r.ec != std::errc()) return -1;
  const char *p = sci;
  char *o = buf;
  if (*p == '-') *o++ = *p++;
  char d[20];
  int nd = 0;
  d[nd++] = *p++;
  if (*p == '.')
    for (p++; *p != 'e' && nd < 17;) d[nd++] = *p++;
  if (*p++ != 'e') return -1;
  int neg = *p++ == '-', e = 0;
  while (p < r.ptr) e = 10 * e + (*p++ - '0');
  if (neg) e = -e;
  // %.17g's look: plain from 1e-4 up to 1e17, else an exponent with its
  // sign and no leading zeros ("1e-7", not printf's "1e-07")
  if (e < -4 || e >= 17) {
    *o++ = d[0];
    if (nd > 1) {
      *o++ = '.';
      std::memcpy(o, d + 1, (size_t)nd - 1);
      o += nd - 1;
    }
    *o++ = 'e';
    *o++ = e < 0 ? '-' : '+';
    int a = e < 0 ? -e : e, k = a >= 100 ? 3 : a >= 10 ? 2 : 1;
    for (int i = k - 1; i >= 0; i--, a /= 10) o[i] = (char)('0' + a % 10);
    o += k;
  } else if (e < 0) { /* 0.000ddd */
    *o++ = '0';
    *o++ = '.';
    for (int i = 1; i < -e; i++) *o++ = '0';
    std::memcpy(o, d, (size_t)nd);
    o += nd;
  } else if (e + 1 >= nd) { /* ddd000 */
    std::memcpy(o, d, (size_t)nd);
    o += nd;
    for (int i = nd; i <= e; i++) *o++ = '0';
  } else { /* dd.ddd */
    std::memcpy(o, d, (size_t)e + 1);
    o += e + 1;
    *o++ = '.';
    std::memcpy(o, d + e + 1, (size_t)(nd - e - 1));
    o += nd - e - 1;
  }
  *o = '\0';
  return 0;
}
