// The shortest decimal that reads back as the same double, by Google's
// double-conversion (Debian's libdouble-conversion): Grisu3 with a bignum
// fallback, exact for every double.  A C shim: the toolkit is C.
#include <double-conversion/double-to-string.h>

#include "internal.h"

extern "C" int vbi__shortest(double x, char *buf, size_t size) {
  using double_conversion::DoubleToStringConverter;
  using double_conversion::StringBuilder;
  // %.17g's look: the plain form from 1e-4 up to 1e17, else an exponent
  // with its sign ("1e-07" is "1e-7" here); inf and nan as printf spells them
  static const DoubleToStringConverter conv(DoubleToStringConverter::EMIT_POSITIVE_EXPONENT_SIGN, "inf", "nan", 'e',
                                            -4, 17, 0, 0);
  if (!buf || size < VBI__SHORTEST_MAX) return -1;
  StringBuilder sb(buf, (int)size);
  if (!conv.ToShortest(x, &sb)) return -1;
  return sb.position() >= 0 ? (sb.Finalize(), 0) : -1;
}
