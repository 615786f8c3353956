#include "arena/core/geometry.hpp"

#include "arena/core/error.hpp"

namespace arena {

std::string toString(const Box3& box) { return "[" + toString(box.min) + ", " + toString(box.max) + "]"; }

std::string toString(const Vec3& point) {
  return "(" + shortestDecimal(point.x()) + ", " + shortestDecimal(point.y()) + ", " + shortestDecimal(point.z()) + ")";
}

double polylineLength(const std::vector<Vec3>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace arena
