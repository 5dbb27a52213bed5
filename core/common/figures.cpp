#include "core/common/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace semgrasp {

std::string fixedFigure(double value, int decimals) {
  decimals = std::clamp(decimals, 0, 9);
  long long unit = 1;  // 10^decimals, exact as a double too
  for (int i = 0; i < decimals; ++i) unit *= 10;
  const double scale = static_cast<double>(unit), a = std::fabs(value);
  if (!std::isfinite(value) || a * scale >= 0x1p52) {  // no fraction left to round at this size
    std::string out(static_cast<size_t>(std::snprintf(nullptr, 0, "%.*f", decimals, value)), '\0');
    std::snprintf(out.data(), out.size() + 1, "%.*f", decimals, value);
    return out;
  }
  // a * scale = p + err exactly (fma), so the comparison with the half below is exact: p - whole
  // is exact, and the sign of a rounded sum is the sign of the exact one.
  const double p = a * scale, err = std::fma(a, scale, -p), whole = std::floor(p);
  const long long n = static_cast<long long>(whole) + ((p - whole - 0.5) + err >= 0.0 ? 1 : 0);
  const char* sign = value < 0.0 && n != 0 ? "-" : "";  // a figure that reads zero has no sign
  char buf[48];
  if (decimals == 0) {
    std::snprintf(buf, sizeof buf, "%s%lld", sign, n);
  } else {
    std::snprintf(buf, sizeof buf, "%s%lld.%0*lld", sign, n / unit, decimals, n % unit);
  }
  return buf;
}

std::string measuredFigure(double value, int decimals, const char* none) {
  return value >= 0.0 ? fixedFigure(value, decimals) : std::string(none);
}

}  // namespace semgrasp
