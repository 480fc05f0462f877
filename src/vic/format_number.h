#pragma once
// One number as text, for messages and reports: the one place a double is
// printed through a printf format, so every error message and report prints
// numbers the same way.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace vic {

/// `v` printed with `printf_format`, a format for one double ("%.4g",
/// "%+.4e", "%12.5g"). The default "%.6g" prints what `std::ostream << v`
/// prints. Infinities are "inf" and "-inf" whatever the format (no "+inf").
inline std::string FormatNumber(double v, const char* printf_format = "%.6g") {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, printf_format, v);
  return buffer;
}

/// `v` with as many significant digits as it needs to read back as the
/// same double, and at least the 6 of FormatNumber: 333.3 prints "333.3",
/// not "333.30000000000001", 500 prints "500", and 1/3 all 17 digits.
inline std::string FormatExact(double v) {
  if (!std::isfinite(v)) return FormatNumber(v);
  char buffer[320];  // "%.17g" needs at most 24; the rest quiets -Wformat-truncation
  for (int digits = 6; digits < 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    if (std::strtod(buffer, nullptr) == v) return buffer;
  }
  return FormatNumber(v, "%.17g");
}

}  // namespace vic
