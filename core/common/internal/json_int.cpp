#include "core/common/internal/json_int.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace semgrasp::json_io {

int wholeNumber(const nlohmann::json& v, const std::string& what) {
  constexpr int lo = std::numeric_limits<int>::min(), hi = std::numeric_limits<int>::max();
  const auto refuse = [&] { return std::runtime_error(what + " must be a whole number within ±2147483647, not " + v.dump()); };
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(hi)) throw refuse();
    return static_cast<int>(u);
  }
  if (v.is_number_integer()) {
    const auto i = v.get<std::int64_t>();
    if (i < lo || i > hi) throw refuse();
    return static_cast<int>(i);
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    // Compared as doubles first: only a value known to fit is cast.
    if (!std::isfinite(d) || d != std::floor(d) || d < lo || d > hi) throw refuse();
    return static_cast<int>(d);
  }
  throw refuse();
}

int wholeNumber(const nlohmann::json& object, const char* key, int fallback) {
  return object.contains(key) ? wholeNumber(object.at(key), key) : fallback;
}

}  // namespace semgrasp::json_io
