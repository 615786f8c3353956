#include "arena/core/error.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace arena {

namespace {

// The fewest significant digits that read back as `value` (as a T), printed without an exponent where the
// number has at most 17 digits before the point ("40", not "4e+01").
template <typename T>
std::string shortest(T value, int max_digits, T (*read)(const char*, char**)) {
  char text[32];  // at most 17 significant digits, a sign, a point and an exponent
  int digits = 1;
  for (; digits < max_digits; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, static_cast<double>(value));
    if (!std::isfinite(value) || read(text, nullptr) == value) break;
  }
  const bool finite_nonzero = value != 0 && std::isfinite(value);
  const int exponent = finite_nonzero ? static_cast<int>(std::floor(std::log10(std::abs(value)))) : 0;
  if (exponent >= digits && exponent < 17) digits = exponent + 1;
  std::snprintf(text, sizeof text, "%.*g", digits, static_cast<double>(value));
  return text;
}

}  // namespace

std::string shortestDecimal(double value) { return shortest<double>(value, 17, std::strtod); }
std::string shortestDecimal(float value) { return shortest<float>(value, 9, std::strtof); }

void requireFinite(double value, const std::string& field) {
  require(std::isfinite(value), field, value, "must be a finite number");
}

}  // namespace arena
