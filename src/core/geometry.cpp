#include "arena/core/geometry.hpp"

#include <sstream>

namespace arena {

std::string toString(const Box3& box) {
  std::ostringstream out;
  out.precision(17);
  out << "[(" << box.min.x() << ", " << box.min.y() << ", " << box.min.z() << "), (" << box.max.x() << ", "
      << box.max.y() << ", " << box.max.z() << ")]";
  return out.str();
}

std::string toString(const Vec3& point) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << point.x() << ", " << point.y() << ", " << point.z() << ")";
  return out.str();
}

double polylineLength(const std::vector<Vec3>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace arena
