#include "arena/core/error.hpp"

#include <cmath>

namespace arena {

void requireFinite(double value, const std::string& field) {
  require(std::isfinite(value), field, value, "must be a finite number");
}

}  // namespace arena
